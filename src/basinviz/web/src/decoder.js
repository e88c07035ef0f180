// basinviz wire-format decoder (docs/FORMAT.md, format version 1). ES module, no dependencies;
// runs in browsers and under node >= 20. Bit-exact port of the Python reference decoder
// (src/basinviz/codec/kernels.py: decode_changes_kernel; tables_codec.py: _dec_kernel).
//
// API
// ---
//   import { Decoder, MeshModel, CodecError, FORMAT_VERSION } from './decoder.js';
//   const dec = new Decoder();          // one per connection (it keeps the MC tables)
//   const msg = dec.decode(arrayBufferOrUint8Array);
//   msg.type === 'tables'  -> { version, hash, index: Int32Array(16384), offsets: Int32Array, edges: Uint8Array }
//                              (kept by the decoder; must arrive before any 'changes' that uses it)
//   msg.type === 'catalog' -> { catalog: { attractors: [{id, kind, period, points, color, description?}],
//                                          special: [{label, name, color}], ...extra } }
//   msg.type === 'changes' -> {
//       step, level, maxLevel,
//       removed:  Float64Array(R)   cell ids to delete first (ids are exact integers < 2^53)
//       cells: { count, ids: Float64Array(C), level: Uint8Array(C), origin: Int32Array(3C) (lattice units),
//                kind: Uint8Array(C) (1 binary, 2 general, 3 transition), labels: Int16Array(8C) corner labels,
//                triStart: Uint32Array(C+1) (cell k owns triangles triStart[k]..triStart[k+1]) },
//       triangles: { count, positions: Float32Array(9T), fine: Int32Array(9T) | null (option fine), front: Int16Array(T), back: Int16Array(T) },
//       patches: { count, ids: Float64Array(P) ((root cell id << 3) | face), triStart: Uint32Array(P+1),
//                  positions: Float32Array(9B), fine: Int32Array(9B) | null, front: Int16Array(B), back: Int16Array(B) },
//       bytes }
//     Triangles are non-indexed (3 vertices each, right-hand normal points into `front`; a face seen from its
//     front side shows the `back` label's colour). `positions` are LATTICE coordinates (fine / 32, exact in
//     float32): domain = lo + positions / 2^maxLevel * (hi - lo) — apply it as a three.js matrix. Normals are
//     not transmitted: compute flat normals from positions. A patch with 0 triangles means "patch removed".
//   new MeshModel() : .apply(changesMsg) applies removed/added cells and patches; .arrays() returns
//     { positions: Float32Array(9T), front: Int16Array(T), back: Int16Array(T), boundary: Uint8Array(T) }
//     (cells in id order, then patches); .triangleCount.
//
// Streams: a changes message with flag CONTINUE (server: codec.ChangesEncoder) continues the adaptive models
// and caches of the previous changes message decoded by the same Decoder — feed every message of a connection,
// in order, to one Decoder (after a resync, use a new Decoder). Stateless messages decode anywhere.
//
// Errors: every malformed input (bad magic, wrong version, truncated, CRC mismatch, impossible counts,
// out-of-range symbols) throws CodecError with a message naming the problem. Every read is bounds-checked and
// every loop is bounded by counts validated against the message length.

export const FORMAT_VERSION = 1;
export const T_TABLES = 1, T_CATALOG = 2, T_CHANGES = 3;

export class CodecError extends Error {
  constructor(msg) { super(msg); this.name = 'CodecError'; }
}

// ------------------------------------------------------------------ CRC-32 (IEEE, as zlib.crc32)
const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

export function crc32(bytes, start, end) {
  let c = 0xFFFFFFFF;
  for (let i = start; i < end; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xFF] ^ (c >>> 8);
  return (c ^ 0xFFFFFFFF) >>> 0;
}

// ------------------------------------------------------------------ context layout (models.py)
const UG = 1056; // uint group: 32 unary + 32*32 mantissa
const MAX_PALETTE = 4096;
const SIZES = [
  ['TREE_R', 1088], ['TREE_A', 1088], ['PAL', UG], ['CKNOWN', 3], ['CINLIST', 4], ['CLIDX', 64],
  ['CPAL', 2 * MAX_PALETTE], ['KIND', 48], ['MODE', 4], ['VSAME', 4], ['VDELTA', 18 * UG], ['NT', 4 * UG],
  ['VREF', 48], ['VIDX', 3 * 9 * 256], ['LINE', 4 * 27 * 32], ['MSEL', 96], ['FREE', 3 * UG], ['TLSAME', 4],
  ['TLIDX', 32], ['TLPAL', 2 * MAX_PALETTE], ['PLEVEL', 32], ['PMORTON', 2 * UG], ['PFACE', 16], ['PNT', UG],
  ['PREF', 48], ['PBACK', 3 * UG], ['PCOORD', 3 * UG], ['PBSAME', 1], ['PFOUT', 1], ['PLPAL', 2 * MAX_PALETTE],
];
const O = {};
let N_PROBS = 0;
for (const [name, size] of SIZES) { O[name] = N_PROBS; N_PROBS += size; }
export const LAYOUT = { offsets: O, size: N_PROBS };

// lines of the cell surface half-grid: 12 edges, then per face 2 cross lines
const LINE_AXIS = new Int32Array(24);
const LINE_START = new Int32Array(72); // half-edge units
(() => {
  for (let e = 0; e < 12; e++) {
    const a = (e / 4) | 0;
    const [b, c] = [0, 1, 2].filter((x) => x !== a);
    const j = e % 4;
    LINE_AXIS[e] = a;
    LINE_START[3 * e + b] = (j & 1) * 2;
    LINE_START[3 * e + c] = (j >> 1) * 2;
  }
  for (let f = 0; f < 6; f++) {
    const fa = (f / 2) | 0, fs = f % 2;
    const [b, c] = [0, 1, 2].filter((x) => x !== fa);
    for (let k = 0; k < 2; k++) {
      const ln = 12 + 2 * f + k;
      LINE_START[3 * ln + fa] = 2 * fs;
      if (k === 0) { LINE_AXIS[ln] = b; LINE_START[3 * ln + c] = 1; } else { LINE_AXIS[ln] = c; LINE_START[3 * ln + b] = 1; }
    }
  }
})();

// ------------------------------------------------------------------ range decoder
class RangeDecoder {
  constructor(buf, start, end, probs) { // probs: a count (fresh model) or a Uint16Array to continue
    this.buf = buf; this.pos = start; this.end = end; this.overrun = 0;
    this.range = 0xFFFFFFFF; this.code = 0;
    this.pr = typeof probs === 'number' ? new Uint16Array(probs).fill(1024) : probs;
    const first = this.next();
    for (let k = 0; k < 4; k++) this.code = this.code * 256 + this.next();
    if (first !== 0) throw new CodecError('corrupt message: range-coded stream does not start with a 0 byte');
  }
  next() {
    if (this.pos < this.end) return this.buf[this.pos++];
    this.pos++;
    this.overrun++;
    return 0;
  }
  check() {
    if (this.overrun > 8) throw new CodecError('corrupt message: stream overrun (truncated or corrupt payload)');
  }
  bit(i) {
    const pr = this.pr;
    const p = pr[i];
    let range = this.range, code = this.code, bit;
    const bound = (range >>> 11) * p;
    if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); bit = 0; }
    else { code -= bound; range -= bound; pr[i] = p - (p >> 5); bit = 1; }
    while (range < 16777216) {
      range *= 256;
      let b = 0;
      if (this.pos < this.end) b = this.buf[this.pos]; else this.overrun++;
      this.pos++;
      code = code * 256 + b;
    }
    this.range = range; this.code = code;
    return bit;
  }
  tree(base, nbits) {
    let m = 1;
    for (let k = 0; k < nbits; k++) m = 2 * m + this.bit(base + m);
    return m - (1 << nbits);
  }
  uint(base) {
    let n = 0;
    while (n < 30 && this.bit(base + n) === 1) n++;
    let x = 1;
    for (let k = n - 1; k >= 0; k--) x = 2 * x + this.bit(base + 32 + n * 32 + k);
    return x - 1;
  }
  sint(base) {
    const z = this.uint(base);
    return z % 2 === 1 ? -(z + 1) / 2 : z / 2;
  }
}

function bitlen(x) { return 32 - Math.clz32(x); } // x < 2^32

// ------------------------------------------------------------------ framing
function readVarint(buf, pos, end, what) {
  let v = 0, mul = 1;
  for (let k = 0; k < 7; k++) {
    if (pos >= end) throw new CodecError(`truncated message: ${what} runs past the end`);
    const b = buf[pos++];
    v += (b & 0x7F) * mul;
    mul *= 128;
    if (!(b & 0x80)) return [v, pos];
  }
  throw new CodecError(`corrupt message: ${what} varint longer than 7 bytes`);
}

const TYPE_NAMES = { 1: 'tables', 2: 'catalog', 3: 'changes' };

function asBytes(input) {
  if (input instanceof Uint8Array) return input;
  if (input instanceof ArrayBuffer) return new Uint8Array(input);
  if (ArrayBuffer.isView(input)) return new Uint8Array(input.buffer, input.byteOffset, input.byteLength);
  throw new CodecError('message must be an ArrayBuffer or a typed array');
}

export function unframe(input) {
  const buf = asBytes(input);
  const n = buf.length;
  if (n < 2 || buf[0] !== 0x42 || buf[1] !== 0x56) throw new CodecError("not a basinviz message (bad magic; expected 'BV')");
  if (n < 4) throw new CodecError('truncated message: header shorter than 4 bytes');
  if (buf[2] !== FORMAT_VERSION) throw new CodecError(`unsupported format version ${buf[2]} (this decoder reads version ${FORMAT_VERSION})`);
  const type = buf[3];
  if (!TYPE_NAMES[type]) throw new CodecError(`unknown message type ${type}`);
  const [len, pos] = readVarint(buf, 4, n, 'body length');
  if (pos + len + 4 > n) throw new CodecError(`truncated message: ${TYPE_NAMES[type]} body needs ${pos + len + 4} bytes, got ${n}`);
  if (pos + len + 4 < n) throw new CodecError(`corrupt message: ${n - pos - len - 4} trailing bytes after the checksum`);
  const e = pos + len;
  const crc = (buf[e] | (buf[e + 1] << 8) | (buf[e + 2] << 16) | (buf[e + 3] << 24)) >>> 0;
  if (crc32(buf, 0, e) !== crc) throw new CodecError(`corrupt message: CRC-32 mismatch in ${TYPE_NAMES[type]} message`);
  return { type, buf, start: pos, end: e };
}

// ------------------------------------------------------------------ tables
const N_INDEX = 16384;
function decodeTables(buf, start, end) {
  if (end - start < 9) throw new CodecError('truncated tables message');
  const version = buf[start];
  let hash = '';
  for (let i = 1; i < 9; i++) hash += buf[start + i].toString(16).padStart(2, '0');
  let pos = start + 9, nEntries, nTris;
  [nEntries, pos] = readVarint(buf, pos, end, 'tables entry count');
  [nTris, pos] = readVarint(buf, pos, end, 'tables triangle count');
  if (nEntries > N_INDEX || nTris > 64 * N_INDEX) throw new CodecError(`tables: implausible sizes (${nEntries} entries, ${nTris} triangles)`);
  const TNT = 0, TEDGE = UG, TPRED = UG + 48, TNEW = UG + 49, TIDX = UG + 50;
  const rc = new RangeDecoder(buf, pos, end, 2 * UG + 50);
  const offsets = new Int32Array(nEntries + 1);
  const edges = new Uint8Array(3 * nTris);
  for (let u = 0; u < nEntries; u++) {
    const nt = rc.uint(TNT);
    if (offsets[u] + nt > nTris) throw new CodecError('corrupt tables message: triangle count mismatch');
    offsets[u + 1] = offsets[u] + nt;
    for (let k = 3 * offsets[u]; k < 3 * offsets[u + 1]; k++) {
      const e = rc.tree(TEDGE + (k % 3) * 16, 4);
      if (e > 11) throw new CodecError('corrupt tables message: edge id > 11');
      edges[k] = e;
    }
    rc.check();
  }
  if (offsets[nEntries] !== nTris) throw new CodecError('corrupt tables message: triangle count mismatch');
  const index = new Int32Array(N_INDEX);
  let nseen = 0;
  for (let i = 0; i < N_INDEX; i++) {
    const fb = i & 63;
    if (fb !== 0 && rc.bit(TPRED)) { index[i] = index[i & ~(fb & -fb)]; continue; }
    if (rc.bit(TNEW)) {
      if (nseen >= nEntries) throw new CodecError('corrupt tables message: entry index out of range');
      index[i] = nseen++;
    } else {
      const v = rc.uint(TIDX);
      if (v >= nseen) throw new CodecError('corrupt tables message: entry index out of range');
      index[i] = v;
    }
    rc.check();
  }
  if (nseen !== nEntries) throw new CodecError('corrupt tables message: entry index out of range');
  rc.check();
  let maxTris = 0;
  for (let u = 0; u < nEntries; u++) maxTris = Math.max(maxTris, offsets[u + 1] - offsets[u]);
  return { type: 'tables', version, hash, index, offsets, edges, maxTris };
}

// ------------------------------------------------------------------ catalog
function decodeCatalog(buf, start, end) {
  let d;
  try {
    d = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(buf.subarray(start, end)));
  } catch (e) {
    throw new CodecError(`corrupt catalog message: ${e.message}`);
  }
  if (d === null || typeof d !== 'object' || !Array.isArray(d.attractors) || !Array.isArray(d.special)) {
    throw new CodecError("corrupt catalog message: expected an object with 'attractors' and 'special' lists");
  }
  return { type: 'catalog', catalog: d };
}

// ------------------------------------------------------------------ direct-mapped caches (FORMAT.md "Caches")
const CACHE_BITS = 18;
const SPREAD6 = new Int32Array(64);
for (let v = 0; v < 64; v++) for (let i = 0; i < 6; i++) SPREAD6[v] |= ((v >> i) & 1) << (3 * i);
// slot = XOR of the 18-bit Morton codes of the 6-bit chunks of (a, b, c), each < 2^18: cells arrive in Morton
// order, so consecutive lookups hit nearby slots (cache friendly).
function fold6(a, b, c) {
  let h = 0;
  for (let k = 0; k < 3; k++) {
    h ^= SPREAD6[a & 63] | (SPREAD6[b & 63] << 1) | (SPREAD6[c & 63] << 2);
    a >>= 6; b >>= 6; c >>= 6;
  }
  return h;
}

// ------------------------------------------------------------------ changes
const P2_48 = 281474976710656;
const POW8 = Array.from({ length: 18 }, (_, i) => Math.pow(8, i));

function decodeCellSet(rc, base, N, n, outLev, outMor, outOrg, rKey, rLev, ptK, ptV) {
  // Octree-coded cell set (FORMAT.md §4.3). Context rctx of a node: 0 no removed cell overlaps it, 1 it is a
  // removed cell, 2 it lies inside one, 3 it contains some; computed from the removed cells (ascending keys)
  // whose keys fall in the node's range, carried down the DFS stack as an index range.
  if (n === 0) return;
  const SZ = 8 * 20;
  const sl = new Int32Array(SZ), sm = new Float64Array(SZ), sx = new Int32Array(SZ), sy = new Int32Array(SZ), sz = new Int32Array(SZ);
  const sj0 = new Int32Array(SZ), sj1 = new Int32Array(SZ), src = new Int32Array(SZ);
  const ne = new Int32Array(8), cj0 = new Int32Array(8), cj1 = new Int32Array(8), crc = new Int32Array(8);
  const extra = new Int32Array(8), plab = new Int32Array(8);
  let sp = 1, got = 0;
  const R = rKey.length;
  sj1[0] = R;
  src[0] = R === 0 ? 0 : (rKey[0] === 0 && rLev[0] === 0 ? 1 : 3);
  while (sp > 0) {
    rc.check();
    sp--;
    const L = sl[sp], Mc = sm[sp], x = sx[sp], y = sy[sp], z = sz[sp], j0 = sj0[sp], j1 = sj1[sp], r = src[sp];
    let iscell = 1;
    if (L < N) iscell = rc.bit(base + L * 4 + r);
    if (iscell) {
      if (got >= n) throw new CodecError('corrupt changes message: more cells in a cell tree than the header declares');
      outLev[got] = L; outMor[got] = Mc;
      outOrg[3 * got] = x << (N - L); outOrg[3 * got + 1] = y << (N - L); outOrg[3 * got + 2] = z << (N - L);
      got++;
      continue;
    }
    const span = POW8[N - L - 1];
    let p = j0;
    for (let c = 0; c < 8; c++) {
      const lo = (Mc * 8 + c) * span, hi = lo + span;
      cj0[c] = p;
      while (p < j1 && rKey[p] < hi) p++;
      cj1[c] = p;
      if (r === 1 || r === 2) crc[c] = 2;
      else if (p > cj0[c]) crc[c] = rKey[cj0[c]] === lo && rLev[cj0[c]] === L + 1 ? 1 : 3;
      else crc[c] = 0;
    }
    extra.fill(0);
    if (r === 1) { // a removed cell split: children near its intersected edges are likely non-empty
      const sh = N - L, s1 = 1 << sh;
      let known = true;
      for (let c = 0; c < 8 && known; c++) {
        const px = (x << sh) + (c & 1) * s1, py = (y << sh) + ((c >> 1) & 1) * s1, pz = (z << sh) + (c >> 2) * s1;
        const slot = fold6(px, py, pz);
        if (ptK[slot] !== (px * 131072 + py) * 131072 + pz) known = false;
        else plab[c] = ptV[slot];
      }
      if (known) {
        for (let c = 0; c < 8; c++) extra[c] = 1 + (plab[c] !== plab[c ^ 1]) + (plab[c] !== plab[c ^ 2]) + (plab[c] !== plab[c ^ 4]);
      }
    }
    let count = 0;
    for (let c = 0; c < 8; c++) {
      if (c === 7 && count === 0) ne[c] = 1;
      else ne[c] = rc.bit(base + 68 + ((((L + 1) * 3 + Math.min(count, 2)) * 4 + crc[c]) * 5 + extra[c]));
      count += ne[c];
    }
    for (let c = 7; c >= 0; c--) {
      if (ne[c]) {
        sl[sp] = L + 1; sm[sp] = Mc * 8 + c;
        sx[sp] = 2 * x + (c & 1); sy[sp] = 2 * y + ((c >> 1) & 1); sz[sp] = 2 * z + ((c >> 2) & 1);
        sj0[sp] = cj0[c]; sj1[sp] = cj1[c]; src[sp] = crc[c];
        sp++;
      }
    }
  }
  if (got !== n) throw new CodecError('corrupt changes message: cell count does not match the header');
}

function newState(N) {
  const NC = 1 << CACHE_BITS;
  return {
    N, pr: new Uint16Array(N_PROBS).fill(1024),
    segK1: new Float64Array(NC).fill(-1), segK2: new Int32Array(NC), segV: new Int32Array(NC),
    ptK: new Float64Array(NC).fill(-1), ptV: new Int16Array(NC),
    segLog: new Int32Array(NC), segN: 0, ptLog: new Int32Array(NC), ptN: 0, // slots filled since the reset
  };
}

function resetState(st, N) {
  if (!st) return newState(N);
  st.N = N;
  st.pr.fill(1024);
  for (let i = 0; i < st.segN; i++) st.segK1[st.segLog[i]] = -1;
  for (let i = 0; i < st.ptN; i++) st.ptK[st.ptLog[i]] = -1;
  st.segN = 0; st.ptN = 0;
  return st;
}

function decodeChanges(buf, start, end, tables, wantFine, stream, pool) {
  const n = end - start;
  if (n < 2) throw new CodecError('truncated changes message');
  const N = buf[start], flags = buf[start + 1];
  if (N > 16) throw new CodecError(`changes: max_level ${N} > 16`);
  if (flags & ~15) throw new CodecError(`changes: unknown flags 0x${flags.toString(16)}`);
  const cont = (flags & 8) !== 0;
  if (cont && (!stream || stream.N !== N)) {
    throw new CodecError('changes message continues a stream: decode every message of the connection in order with one Decoder');
  }
  const lexact = (flags & 2) !== 0, pexact = (flags & 4) !== 0;
  let pos = start + 2;
  const useTables = (flags & 1) === 1;
  if (useTables) {
    if (pos + 4 > end) throw new CodecError('truncated changes message (tables hash)');
    let hp = '';
    for (let i = 0; i < 4; i++) hp += buf[pos + i].toString(16).padStart(2, '0');
    pos += 4;
    if (!tables) throw new CodecError('changes message needs the MC tables: send the tables message first');
    if (tables.hash.slice(0, 8) !== hp) throw new CodecError(`changes message needs MC tables ${hp}…, decoder has ${tables.hash.slice(0, 8)}…`);
  }
  const vals = [];
  for (const what of ['step', 'level', 'removed count', 'cell count', 'triangle count', 'patch count', 'patch triangle count', 'palette size']) {
    let v;
    [v, pos] = readVarint(buf, pos, end, what);
    vals.push(v);
  }
  const [step, level, R, C, T, P, BT, NP] = vals;
  const rcLen = end - pos;
  const budget = 400 * (rcLen + 8);
  const mt = useTables ? tables.maxTris : 0;
  if (R > budget || C > budget || P > budget || NP > MAX_PALETTE || T > mt * C + 100 * (rcLen + 8) || BT > 100 * (rcLen + 8)) {
    throw new CodecError(`corrupt changes message: counts (${R}, ${C}, ${T}, ${P}, ${BT}) impossible for ${rcLen} coded bytes`);
  }
  const NC = 1 << CACHE_BITS;
  // fresh state: reuse the connection's arrays, clearing only the slots filled since the last reset
  const st = cont ? stream : resetState(pool, N);
  const rc = new RangeDecoder(buf, pos, end, st.pr);
  // palette
  const Pn = rc.uint(O.PAL);
  if (Pn !== NP) throw new CodecError('corrupt changes message: palette is not strictly increasing or leaves the int16 range');
  const palette = new Int32Array(NP);
  for (let i = 0; i < NP; i++) {
    const v = i === 0 ? rc.sint(O.PAL) : palette[i - 1] + 1 + rc.uint(O.PAL);
    if (v < -32768 || v > 32767) throw new CodecError('corrupt changes message: palette is not strictly increasing or leaves the int16 range');
    palette[i] = v;
    rc.check();
  }
  const pbits = NP > 1 ? bitlen(NP - 1) : 0;
  // cell trees
  const rLev = new Int32Array(R), rMor = new Float64Array(R), rOrg = new Int32Array(3 * R);
  decodeCellSet(rc, O.TREE_R, N, R, rLev, rMor, rOrg, new Float64Array(0), new Int32Array(0), st.ptK, st.ptV);
  const rKey = new Float64Array(R);
  for (let i = 0; i < R; i++) rKey[i] = rMor[i] * POW8[N - rLev[i]];
  const aLev = new Int32Array(C), aMor = new Float64Array(C), aOrg = new Int32Array(3 * C);
  decodeCellSet(rc, O.TREE_A, N, C, aLev, aMor, aOrg, rKey, rLev, st.ptK, st.ptV);
  const removed = new Float64Array(R);
  for (let i = 0; i < R; i++) removed[i] = rLev[i] * P2_48 + rMor[i];
  const ids = new Float64Array(C), levelArr = new Uint8Array(C);
  for (let i = 0; i < C; i++) { ids[i] = aLev[i] * P2_48 + aMor[i]; levelArr[i] = aLev[i]; }
  // cells
  const { segK1, segK2, segV, ptK, ptV, segLog, ptLog } = st;
  const kind = new Uint8Array(C), labels = new Int16Array(8 * C), triStart = new Uint32Array(C + 1);
  const positions = new Float32Array(9 * T), front = new Int16Array(T), back = new Int16Array(T);
  const fine = wantFine ? new Int32Array(9 * T) : null;
  const run = new Int32Array(8), lst = new Int32Array(10), edgeT = new Int32Array(12);
  const vx = new Int32Array(256), vy = new Int32Array(256), vz = new Int32Array(256);
  const vline = new Int32Array(256), vmark = new Int32Array(256), tvi = new Int32Array(3 * T + 3);
  const dom = 32 * Math.pow(2, N);
  const tIndex = useTables ? tables.index : null, tOff = useTables ? tables.offsets : null, tEdges = useTables ? tables.edges : null;
  let prevKind = 0, nT = 0;

  // decode the offset t of a vertex on `line` with segment selector m (returns t, throws on range errors)
  const lineVertex = (line, m, ox, oy, oz, S, implied) => {
    const a = LINE_AXIS[line];
    const h = S >> 1;
    const sx = ox + LINE_START[3 * line] * h, sy = oy + LINE_START[3 * line + 1] * h, sz = oz + LINE_START[3 * line + 2] * h;
    let base, segLen;
    if (m === 0) { base = S >> 1; segLen = S; } else if (m === 1) { base = S >> 2; segLen = S >> 1; } else { base = 3 * (S >> 2); segLen = S >> 1; }
    let kx = sx, ky = sy, kz = sz, sa;
    if (a === 0) { kx += base; sa = sx; } else if (a === 1) { ky += base; sa = sy; } else { kz += base; sa = sz; }
    const k1 = (kx >> 3) * 524288 + (ky >> 3), k2 = (kz >> 3) * 4 + a;
    const s = fold6(kx >> 4, ky >> 4, kz >> 4) ^ (a << 16);
    let t = -1;
    if (segK1[s] === k1 && segK2[s] === k2) {
      if (pexact || rc.bit(O.VSAME + implied * 2 + (m !== 0 ? 1 : 0))) t = segV[s] - sa;
    }
    if (t < 0) {
      const g = Math.min(Math.max(bitlen(segLen) - 1 - 4, 0), 17);
      t = base + rc.sint(O.VDELTA + g * UG);
    }
    if (t < 0 || t > S) throw new CodecError('corrupt changes message: vertex offset outside its line');
    if (segK1[s] === -1) segLog[st.segN++] = s;
    segK1[s] = k1; segK2[s] = k2; segV[s] = sa + t;
    return t;
  };

  for (let s = 0; s < C; s++) {
    rc.check();
    const L = aLev[s], sh = N - L;
    const olx = aOrg[3 * s], oly = aOrg[3 * s + 1], olz = aOrg[3 * s + 2];
    const ox = olx * 32, oy = oly * 32, oz = olz * 32;
    const S = 32 << sh, sz = 1 << sh;
    // corner labels
    let kk = 0;
    // fold6 is an XOR of per-axis parts: fold6(x, y, z) = F(x) ^ F(y) << 1 ^ F(z) << 2
    const fx0 = fold6(olx, 0, 0), fx1 = fold6(olx + sz, 0, 0), fy0 = fold6(0, oly, 0), fy1 = fold6(0, oly + sz, 0);
    const fz0 = fold6(0, 0, olz), fz1 = fold6(0, 0, olz + sz);
    const kxy0 = (olx * 131072 + oly) * 131072, kx1 = sz * 17179869184, ky1 = sz * 131072;
    for (let c = 0; c < 8; c++) {
      const bx = c & 1, by = (c >> 1) & 1, bz = c >> 2;
      const key = kxy0 + bx * kx1 + by * ky1 + olz + bz * sz;
      const slot = (bx ? fx1 : fx0) ^ (by ? fy1 : fy0) ^ (bz ? fz1 : fz0);
      let done = false, v = 0;
      if (ptK[slot] === key && (lexact || rc.bit(O.CKNOWN + Math.min(kk, 2)))) { v = ptV[slot]; done = true; }
      if (!done) {
        let inl = 0;
        if (kk > 0) inl = rc.bit(O.CINLIST + Math.min(kk, 4) - 1);
        if (inl) {
          const q = rc.tree(O.CLIDX + (kk - 1) * 8, 3);
          if (q >= kk) throw new CodecError('corrupt changes message: corner label index out of range');
          v = run[q];
        } else {
          const q = rc.tree(O.CPAL + (kk > 0 ? 1 : 0) * MAX_PALETTE, pbits);
          if (q >= NP) throw new CodecError('corrupt changes message: palette index out of range');
          v = palette[q];
        }
      }
      let isnew = true;
      for (let u = 0; u < kk; u++) if (run[u] === v) { isnew = false; break; }
      if (isnew) run[kk++] = v;
      if (ptK[slot] === -1) ptLog[st.ptN++] = slot;
      ptK[slot] = key; ptV[slot] = v;
      labels[8 * s + c] = v;
    }
    const nl = kk;
    for (let q = 0; q < nl; q++) lst[q] = run[q];
    for (let q = 1; q < nl; q++) {
      let u = q;
      while (u > 0 && lst[u - 1] > lst[u]) { const tmp = lst[u]; lst[u] = lst[u - 1]; lst[u - 1] = tmp; u--; }
    }
    lst[nl] = -4; lst[nl + 1] = -3;
    const k = rc.tree(O.KIND + ((Math.min(nl, 3) - 1) * 4 + prevKind) * 4, 2);
    kind[s] = k;
    prevKind = k;
    let implied = 0;
    if (useTables && nl === 2) implied = rc.bit(O.MODE + k);
    if (implied) {
      const A = lst[0], B = lst[1];
      let cs = 0;
      for (let c = 0; c < 8; c++) if (labels[8 * s + c] === A) cs |= 1 << c;
      const u = tIndex[cs * 64 + 63];
      const e0 = 3 * tOff[u], nt = tOff[u + 1] - tOff[u];
      if (nT + nt > T) throw new CodecError('corrupt changes message: more triangles than the header declares');
      let seen = 0;
      for (let j = 0; j < nt; j++) {
        const tb = 9 * (nT + j);
        for (let vv = 0; vv < 3; vv++) {
          const e = tEdges[e0 + 3 * j + vv];
          if (((seen >> e) & 1) === 0) {
            seen |= 1 << e;
            edgeT[e] = lineVertex(e, 0, ox, oy, oz, S, 1);
          }
          const a = (e / 4) | 0, jj = e & 3;
          let px = ox, py = oy, pz = oz;
          if (a === 0) { px += edgeT[e]; py += (jj & 1) * S; pz += (jj >> 1) * S; }
          else if (a === 1) { py += edgeT[e]; px += (jj & 1) * S; pz += (jj >> 1) * S; }
          else { pz += edgeT[e]; px += (jj & 1) * S; py += (jj >> 1) * S; }
          positions[tb + 3 * vv] = px * 0.03125; positions[tb + 3 * vv + 1] = py * 0.03125; positions[tb + 3 * vv + 2] = pz * 0.03125;
          if (fine) { fine[tb + 3 * vv] = px; fine[tb + 3 * vv + 1] = py; fine[tb + 3 * vv + 2] = pz; }
        }
        front[nT + j] = B; back[nT + j] = A;
      }
      nT += nt;
    } else {
      const nt = rc.uint(O.NT + k * UG);
      if (nT + nt > T) throw new CodecError('corrupt changes message: more triangles than the header declares');
      let cnt = 0, ncent = 0, prevline = 26, pf = lst[nl - 1], pb = lst[0];
      for (let j = 0; j < nt; j++) {
        rc.check();
        const tb = 9 * (nT + j);
        for (let vv = 0; vv < 3; vv++) {
          let isnew = 1, px, py, pz, q = -1;
          if (cnt > 0) {
            const sym = rc.tree(O.VREF + (vv + (j > 0 ? 3 : 0)) * 8, 3);
            if (sym > 4 || (j === 0 && sym >= 1 && sym <= 3)) throw new CodecError('corrupt changes message: vertex index out of range');
            if (sym !== 0) {
              isnew = 0;
              if (sym === 4) {
                const nb = bitlen(cnt - 1);
                q = rc.tree(O.VIDX + (vv * 9 + nb) * 256, nb);
                if (q >= cnt) throw new CodecError('corrupt changes message: vertex index out of range');
              } else q = tvi[3 * (j - 1) + sym - 1];
            }
          }
          if (isnew === 0) {
            px = vx[q]; py = vy[q]; pz = vz[q];
          } else {
            if (cnt === 256) throw new CodecError('corrupt changes message: too many vertices in one cell');
            const line = rc.tree(O.LINE + (k * 27 + prevline) * 32, 5);
            prevline = line;
            if (line > 25) throw new CodecError('corrupt changes message: invalid line id');
            if (line < 24) {
              const m = rc.tree(O.MSEL + line * 4, 2);
              if (m > 2) throw new CodecError('corrupt changes message: invalid segment selector');
              const t = lineVertex(line, m, ox, oy, oz, S, 0);
              const h = S >> 1;
              px = ox + LINE_START[3 * line] * h; py = oy + LINE_START[3 * line + 1] * h; pz = oz + LINE_START[3 * line + 2] * h;
              const a = LINE_AXIS[line];
              if (a === 0) px += t; else if (a === 1) py += t; else pz += t;
            } else if (line === 24) {
              px = ox + (S >> 1) + rc.sint(O.FREE);
              py = oy + (S >> 1) + rc.sint(O.FREE + UG);
              pz = oz + (S >> 1) + rc.sint(O.FREE + 2 * UG);
              if (px < 0 || px > dom || py < 0 || py > dom || pz < 0 || pz > dom) throw new CodecError('corrupt changes message: vertex outside the domain');
            } else { px = ox; py = oy; pz = oz; ncent++; } // fan centre, resolved after the cell
            q = cnt;
            vx[cnt] = px; vy[cnt] = py; vz[cnt] = pz; vline[cnt] = line; cnt++;
          }
          tvi[3 * j + vv] = q;
          positions[tb + 3 * vv] = px * 0.03125; positions[tb + 3 * vv + 1] = py * 0.03125; positions[tb + 3 * vv + 2] = pz * 0.03125;
          if (fine) { fine[tb + 3 * vv] = px; fine[tb + 3 * vv + 1] = py; fine[tb + 3 * vv + 2] = pz; }
        }
        if (rc.bit(O.TLSAME + k) === 0) {
          for (let w = 0; w < 2; w++) {
            const q = rc.tree(O.TLIDX + w * 16, 4);
            let v;
            if (q === 15) {
              const q2 = rc.tree(O.TLPAL + w * MAX_PALETTE, pbits);
              if (q2 >= NP) throw new CodecError('corrupt changes message: triangle label index out of range');
              v = palette[q2];
            } else if (q < nl + 2) v = lst[q];
            else throw new CodecError('corrupt changes message: triangle label index out of range');
            if (w === 0) pf = v; else pb = v;
          }
        }
        front[nT + j] = pf; back[nT + j] = pb;
      }
      if (ncent) { // fan centres: rounded mean of the distinct line vertices sharing a triangle, inside the cell
        for (let q = 0; q < cnt; q++) {
          if (vline[q] !== 25) continue;
          let sx = 0, sy = 0, szz = 0, nn = 0;
          for (let j = 0; j < nt; j++) {
            if (tvi[3 * j] !== q && tvi[3 * j + 1] !== q && tvi[3 * j + 2] !== q) continue;
            for (let w = 0; w < 3; w++) {
              const r = tvi[3 * j + w];
              if (r !== q && vline[r] < 24 && vmark[r] !== q + 1) { vmark[r] = q + 1; sx += vx[r]; sy += vy[r]; szz += vz[r]; nn++; }
            }
          }
          for (let j = 0; j < 3 * nt; j++) vmark[tvi[j]] = 0;
          if (nn === 0) throw new CodecError('corrupt changes message: fan centre without line vertices');
          const cl = (v, o) => Math.min(Math.max(v, o + 1), o + S - 1);
          vx[q] = cl(Math.floor((2 * sx + nn) / (2 * nn)), ox);
          vy[q] = cl(Math.floor((2 * sy + nn) / (2 * nn)), oy);
          vz[q] = cl(Math.floor((2 * szz + nn) / (2 * nn)), oz);
        }
        for (let j = 0; j < nt; j++) {
          const tb = 9 * (nT + j);
          for (let vv = 0; vv < 3; vv++) {
            const q = tvi[3 * j + vv];
            if (vline[q] !== 25) continue;
            positions[tb + 3 * vv] = vx[q] * 0.03125; positions[tb + 3 * vv + 1] = vy[q] * 0.03125; positions[tb + 3 * vv + 2] = vz[q] * 0.03125;
            if (fine) { fine[tb + 3 * vv] = vx[q]; fine[tb + 3 * vv + 1] = vy[q]; fine[tb + 3 * vv + 2] = vz[q]; }
          }
        }
      }
      nT += nt;
    }
    triStart[s + 1] = nT;
  }
  if (nT !== T) throw new CodecError('corrupt changes message: triangle count does not match the header');
  // boundary patches: ids
  const pLev = new Int32Array(P), pMor = new Float64Array(P), pFace = new Int32Array(P);
  {
    let prevL = -1, prevM = 0, prevF = 0;
    for (let i = 0; i < P; i++) {
      rc.check();
      const lv = rc.tree(O.PLEVEL, 5);
      if (lv > N || lv < prevL) throw new CodecError('corrupt changes message: patch id out of range or not increasing');
      let mo, f;
      if (lv === prevL) {
        const d = rc.uint(O.PMORTON);
        mo = prevM + d;
        f = rc.tree(O.PFACE + (d === 0 ? 8 : 0), 3);
        if (d === 0 && f <= prevF) throw new CodecError('corrupt changes message: patch id out of range or not increasing');
      } else {
        mo = rc.uint(O.PMORTON + UG);
        f = rc.tree(O.PFACE, 3);
      }
      if (f > 5 || mo >= Math.pow(8, lv)) throw new CodecError('corrupt changes message: patch id out of range or not increasing');
      pLev[i] = lv; pMor[i] = mo; pFace[i] = f;
      prevL = lv; prevM = mo; prevF = f;
    }
  }
  // boundary patches: triangles
  const pIds = new Float64Array(P), pStart = new Uint32Array(P + 1);
  const pFine = new Int32Array(9 * BT), pFront = new Int16Array(BT), pBack = new Int16Array(BT);
  const pv = new Int32Array(3 * (3 * BT + 3));
  let PT = 0;
  for (let i = 0; i < P; i++) {
    const L = pLev[i];
    pIds[i] = (L * P2_48 + pMor[i]) * 8 + pFace[i];
    // root origin from the Morton code (level L <= 16: 3L <= 48 bits)
    let mo = pMor[i], x = 0, y = 0, z = 0;
    for (let b = 0; b < L; b++) {
      const d = mo % 8; mo = Math.floor(mo / 8);
      x += (d & 1) << b; y += ((d >> 1) & 1) << b; z += ((d >> 2) & 1) << b;
    }
    let lx = (x << (N - L)) * 32, ly = (y << (N - L)) * 32, lz = (z << (N - L)) * 32;
    const nt = rc.uint(O.PNT);
    if (PT + nt > BT) throw new CodecError('corrupt changes message: patch counts do not match the header');
    let cnt = 0, pb = 0;
    for (let j = 0; j < nt; j++) {
      rc.check();
      let qx = lx, qy = ly, qz = lz;
      const tb = 9 * (PT + j);
      for (let vv = 0; vv < 3; vv++) {
        let sym = 0, px, py, pz;
        if (cnt > 0) {
          sym = rc.tree(O.PREF + (vv + (j > 0 ? 3 : 0)) * 8, 3);
          if (sym > 4 || (j === 0 && sym >= 1 && sym <= 3)) throw new CodecError('corrupt changes message: patch vertex back-reference out of range');
        }
        if (sym >= 1 && sym <= 3) {
          const pb9 = tb - 9 + 3 * (sym - 1);
          px = pFine[pb9]; py = pFine[pb9 + 1]; pz = pFine[pb9 + 2];
        } else if (sym === 4) {
          const d = rc.uint(O.PBACK + vv * UG);
          if (d >= cnt) throw new CodecError('corrupt changes message: patch vertex back-reference out of range');
          const q = cnt - 1 - d;
          px = pv[3 * q]; py = pv[3 * q + 1]; pz = pv[3 * q + 2];
        } else {
          px = qx + rc.sint(O.PCOORD);
          py = qy + rc.sint(O.PCOORD + UG);
          pz = qz + rc.sint(O.PCOORD + 2 * UG);
          if (px < 0 || px > dom || py < 0 || py > dom || pz < 0 || pz > dom) throw new CodecError('corrupt changes message: vertex outside the domain');
          pv[3 * cnt] = px; pv[3 * cnt + 1] = py; pv[3 * cnt + 2] = pz;
          cnt++;
          lx = px; ly = py; lz = pz;
        }
        pFine[tb + 3 * vv] = px; pFine[tb + 3 * vv + 1] = py; pFine[tb + 3 * vv + 2] = pz;
        qx = px; qy = py; qz = pz;
      }
      let bs = 0;
      if (j > 0) bs = rc.bit(O.PBSAME);
      if (bs === 0) {
        const q2 = rc.tree(O.PLPAL + MAX_PALETTE, pbits);
        if (q2 >= NP) throw new CodecError('corrupt changes message: triangle label index out of range');
        pb = palette[q2];
      }
      pBack[PT + j] = pb;
      if (rc.bit(O.PFOUT)) pFront[PT + j] = -3;
      else {
        const q2 = rc.tree(O.PLPAL, pbits);
        if (q2 >= NP) throw new CodecError('corrupt changes message: triangle label index out of range');
        pFront[PT + j] = palette[q2];
      }
    }
    PT += nt;
    pStart[i + 1] = PT;
  }
  if (PT !== BT) throw new CodecError('corrupt changes message: patch counts do not match the header');
  rc.check();
  const pPos = new Float32Array(9 * BT);
  for (let i = 0; i < 9 * BT; i++) pPos[i] = pFine[i] * 0.03125;
  return {
    stream: st,
    type: 'changes', step, level, maxLevel: N, removed,
    cells: { count: C, ids, level: levelArr, origin: aOrg, kind, labels, triStart },
    triangles: { count: T, positions, fine, front, back },
    patches: { count: P, ids: pIds, triStart: pStart, positions: pPos, fine: wantFine ? pFine : null, front: pFront, back: pBack },
  };
}

// ------------------------------------------------------------------ public
export class Decoder {
  constructor() { this.tables = null; this.stream = null; this.pool = null; }

  /** Decode one binary message (ArrayBuffer / Uint8Array); see the module header for the result.
   *  Option `fine: true` also returns the exact integer fine-unit coordinates (Int32Array) next to `positions`. */
  decode(input, { fine = false } = {}) {
    const { type, buf, start, end } = unframe(input);
    let msg;
    if (type === T_TABLES) { msg = decodeTables(buf, start, end); this.tables = msg; }
    else if (type === T_CATALOG) msg = decodeCatalog(buf, start, end);
    else {
      const stream = this.stream;
      this.stream = null; // a failed message leaves no usable stream state
      msg = decodeChanges(buf, start, end, this.tables, fine, stream, this.pool);
      this.stream = msg.stream;
      this.pool = msg.stream;
      delete msg.stream;
    }
    msg.bytes = buf.length;
    return msg;
  }
}

/** The current model on the client: cells and boundary patches keyed by id. */
export class MeshModel {
  constructor() { this.cells = new Map(); this.patches = new Map(); this.triangleCount = 0; }

  apply(msg) {
    if (msg.type !== 'changes') throw new CodecError(`MeshModel.apply needs a changes message, got ${msg.type}`);
    for (const id of msg.removed) {
      const c = this.cells.get(id);
      if (!c) throw new CodecError(`change set ${msg.step} removes unknown cell id ${id}`);
      this.triangleCount -= c.front.length;
      this.cells.delete(id);
    }
    const { cells, triangles: t, patches: p } = msg;
    for (let k = 0; k < cells.count; k++) {
      const id = cells.ids[k];
      if (this.cells.has(id)) throw new CodecError(`change set ${msg.step} adds cell id ${id} that is already present`);
      const a = cells.triStart[k], b = cells.triStart[k + 1];
      this.cells.set(id, { positions: t.positions.subarray(9 * a, 9 * b), front: t.front.subarray(a, b), back: t.back.subarray(a, b) });
      this.triangleCount += b - a;
    }
    for (let k = 0; k < p.count; k++) {
      const id = p.ids[k];
      const old = this.patches.get(id);
      if (old) { this.triangleCount -= old.front.length; this.patches.delete(id); }
      const a = p.triStart[k], b = p.triStart[k + 1];
      if (b > a) {
        this.patches.set(id, { positions: p.positions.subarray(9 * a, 9 * b), front: p.front.subarray(a, b), back: p.back.subarray(a, b) });
        this.triangleCount += b - a;
      }
    }
  }

  /** Concatenated arrays: cells in id order, then patches in id order. */
  arrays() {
    const T = this.triangleCount;
    const positions = new Float32Array(9 * T), front = new Int16Array(T), back = new Int16Array(T), boundary = new Uint8Array(T);
    let o = 0;
    const put = (m, isB) => {
      for (const id of [...m.keys()].sort((x, y) => x - y)) {
        const c = m.get(id);
        positions.set(c.positions, 9 * o); front.set(c.front, o); back.set(c.back, o);
        if (isB) boundary.fill(1, o, o + c.front.length);
        o += c.front.length;
      }
    };
    put(this.cells, false);
    put(this.patches, true);
    return { positions, front, back, boundary };
  }
}
