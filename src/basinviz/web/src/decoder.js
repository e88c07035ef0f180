// basinviz wire-format decoder (docs/FORMAT.md, format version 2). ES module; its only import is
// ./transition.js (the port of octree.transition.pattern_topology, which rebuilds implied transition cells);
// runs in browsers and under node >= 20. Bit-exact port of the Python reference decoder
// (src/basinviz/codec/decode_kernel.py: decode_changes_kernel, decode_parts.py, kernel_primitives.py; tables_codec.py: _dec_kernel).
// Speed notes (benchmarks/js/decode_bench.mjs, docs/PERFORMANCE.md "JS decoder"): the hottest loops
// (cellCorners, impliedCell, decodeCellSet) inline the range coder with its state in locals; keep per-symbol
// work free of closures, allocations and Math.pow; the caches are memory-bound (8-byte slots, one cache line per
// lookup). A page's first messages run before TurboFan is done: keep functions small (compile time) and object
// fields' representations stable (a Smi field later holding a uint32 deprecates the map: mass deopt).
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
//                (front labels may be -4, the not-defined region of transition / general cells)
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
// in order, to one Decoder (after a resync, use a new Decoder). Stateless messages decode anywhere. The
// Decoder also keeps the stream's live cells (flag LIVE: removed cells are coded against them).
//
// Errors: every malformed input (bad magic, wrong version, truncated, CRC mismatch, impossible counts,
// out-of-range symbols) throws CodecError with a message naming the problem. Every read is bounds-checked and
// every loop is bounded by counts validated against the message length.

import {
  patternTopology, TransitionError, GRID as TR_GRID, SAMPLE_G as TR_SAMPLE_G, SUB_START as TR_SUB_START,
  SUB_AXIS as TR_SUB_AXIS, N_SUB as TR_N_SUB, GRID_V as TR_GRID_V,
} from './transition.js';

export const FORMAT_VERSION = 2;
export const T_TABLES = 1, T_CATALOG = 2, T_CHANGES = 3;

export class CodecError extends Error {
  constructor(msg) { super(msg); this.name = 'CodecError'; }
}

// ------------------------------------------------------------------ CRC-32 (IEEE, as zlib.crc32)
const CRC_TABLE = (() => { // int32 entries: the loop stays in int32 arithmetic
  const t = new Int32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c | 0;
  }
  return t;
})();

function crcLoop(bytes, start, end) { // nothing after the loop: its OSR code never lacks type feedback
  let c = -1;
  for (let i = start; i < end; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xFF] ^ (c >>> 8);
  return c;
}
export function crc32(bytes, start, end) { return (crcLoop(bytes, start, end) ^ -1) >>> 0; }
crc32(new Uint8Array(64), 0, 64); // type feedback for every operation before the first real message

// ------------------------------------------------------------------ context layout (models.py)
const UG = 1056; // uint group: 32 unary + 32*32 mantissa
const MAX_PALETTE = 4096;
const SIZES = [
  ['TREE_R', 1088], ['TREE_A', 1088], ['PAL', UG], ['CKNOWN', 3], ['CINLIST', 4], ['CLIDX', 64],
  ['CPAL', 2 * MAX_PALETTE], ['KIND', 96], ['MODE', 4], ['VSAME', 4], ['VDELTA', 18 * UG], ['NT', 4 * UG],
  ['VREF', 48], ['VIDX', 3 * 9 * 256], ['LINE', 4 * 27 * 32], ['MSEL', 96], ['FREE', 3 * UG], ['TLSAME', 4],
  ['TLIDX', 32], ['TLPAL', 2 * MAX_PALETTE], ['PLEVEL', 32], ['PMORTON', 2 * UG], ['PFACE', 16], ['PNT', UG],
  ['PREF', 48], ['PBACK', 3 * UG], ['PCOORD', 3 * UG], ['PBSAME', 1], ['PFOUT', 1], ['PLPAL', 2 * MAX_PALETTE],
  ['TREE_X', 153], ['TREE_S', 384], ['TREE_L', 204], ['CPRED', 16], ['CPRED2', 16], ['OPRES', 12], ['OPAL', MAX_PALETTE], ['CEQ', 1],
  ['CDELTA', 3 * UG], ['PGRAN', 16],
];
const O = {};
let N_PROBS = 0;
for (const [name, size] of SIZES) { O[name] = N_PROBS; N_PROBS += size; }
export const LAYOUT = { offsets: O, size: N_PROBS };
// the contexts of the hottest loop as plain constants
const O_CKNOWN = O.CKNOWN, O_CINLIST = O.CINLIST, O_CLIDX = O.CLIDX, O_CPAL = O.CPAL, O_KIND = O.KIND, O_MODE = O.MODE;
const O_VSAME = O.VSAME, O_VDELTA = O.VDELTA, O_CPRED = O.CPRED, O_CPRED2 = O.CPRED2;
const MAX_TRANSITION_TRIS = 64, O_TREE_X = O.TREE_X, O_TREE_S = O.TREE_S, O_TREE_L = O.TREE_L;

// implied transition cells (FORMAT.md §4.4): sample order, coding order of the optional samples, faces / edge
// midpoints, and the (line, segment) of every sub-edge — derived from transition.js's grid like the Python
const SAMPLE_X = new Int32Array(26), SAMPLE_Y = new Int32Array(26), SAMPLE_Z = new Int32Array(26);
const SAMPLE_ONES = new Int32Array(26);
for (let i = 0; i < 26; i++) {
  const g = TR_SAMPLE_G[i];
  SAMPLE_X[i] = TR_GRID[3 * g]; SAMPLE_Y[i] = TR_GRID[3 * g + 1]; SAMPLE_Z[i] = TR_GRID[3 * g + 2];
  SAMPLE_ONES[i] = (SAMPLE_X[i] === 1) + (SAMPLE_Y[i] === 1) + (SAMPLE_Z[i] === 1);
}
const OPT_ORDER = Int32Array.from([
  ...Array.from({ length: 18 }, (_, k) => k + 8).filter((i) => SAMPLE_ONES[i] === 2),
  ...Array.from({ length: 18 }, (_, k) => k + 8).filter((i) => SAMPLE_ONES[i] === 1)]);
const FACE_MIDS = new Int32Array(26 * 4).fill(-1), MID_FACES = new Int32Array(26 * 2).fill(-1);
(() => {
  const xyz = (i) => [SAMPLE_X[i], SAMPLE_Y[i], SAMPLE_Z[i]];
  for (let i = 8; i < 26; i++) {
    if (SAMPLE_ONES[i] !== 2) continue;
    const c = xyz(i), fa = [0, 1, 2].find((a) => c[a] !== 1);
    let n = 0;
    for (let j = 8; j < 26; j++) {
      const d = xyz(j);
      if (SAMPLE_ONES[j] === 1 && d[fa] === c[fa] && [0, 1, 2].filter((a) => a !== fa && d[a] === 1).length === 1) FACE_MIDS[4 * i + n++] = j;
    }
    if (n !== 4) throw new Error('decoder.js: a face centre needs 4 edge midpoints');
  }
  for (let i = 8; i < 26; i++) {
    if (SAMPLE_ONES[i] !== 1) continue;
    let n = 0;
    for (let j = 8; j < 26; j++) for (let q = 0; q < 4; q++) if (FACE_MIDS[4 * j + q] === i) MID_FACES[2 * i + n++] = j;
    if (n !== 2) throw new Error('decoder.js: an edge midpoint lies on 2 faces');
  }
})();
export const SUB_LINE = new Int32Array(TR_N_SUB), SUB_M = new Int32Array(TR_N_SUB);
for (let u = 0; u < TR_N_SUB; u++) {
  const g = TR_SUB_START[u], c = [TR_GRID[3 * g], TR_GRID[3 * g + 1], TR_GRID[3 * g + 2]], a = TR_SUB_AXIS[u];
  if (u < 12) { SUB_LINE[u] = u; SUB_M[u] = 0; continue; }
  const oth = [0, 1, 2].filter((x) => x !== a);
  if (oth.every((o) => c[o] === 0 || c[o] === 2)) SUB_LINE[u] = 4 * a + c[oth[0]] / 2 + 2 * (c[oth[1]] / 2);
  else {
    const fa = oth.find((o) => c[o] === 0 || c[o] === 2), f = 2 * fa + c[fa] / 2;
    const bc = [0, 1, 2].filter((x) => x !== fa);
    SUB_LINE[u] = 12 + 2 * f + (a === bc[0] ? 0 : 1);
  }
  SUB_M[u] = c[a] === 0 ? 1 : 2;
}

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
// One instance per stream. range and code are uint32 (int32 operations and `>>> 0`, no floating point);
// `pos` runs past `end` by the number of overrun bytes (read as 0). The hottest loop (decodeCells) keeps
// range / code / pos in locals and inlines the bit decoding (see BIT there); it syncs them back into this
// object around the rarer symbols, which use the methods below.
class RangeDecoder {
  constructor(buf, start, end, pr) {
    this.buf = buf; this.pos = start; this.end = end;
    // code starts as a non-Smi number: it holds uint32 values, and a Smi field turning double deprecates the
    // object's map (V8), which later deoptimises every function compiled against it
    this.range = 0xFFFFFFFF; this.code = 0xFFFFFFFF; this.pr = pr;
    const first = this.next();
    let code = 0;
    for (let k = 0; k < 4; k++) code = ((code << 8) | this.next()) >>> 0;
    this.code = code;
    if (first !== 0) throw new CodecError('corrupt message: range-coded stream does not start with a 0 byte');
  }
  next() {
    const b = this.pos < this.end ? this.buf[this.pos] : 0;
    this.pos++;
    return b;
  }
  check() {
    if (this.pos - this.end > 8) throw new CodecError(OVERRUN);
  }
  bit(i) {
    const pr = this.pr;
    const p = pr[i];
    let range = this.range;
    const code = this.code;
    const bound = Math.imul(range >>> 11, p) >>> 0;
    let bit = 0;
    if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); }
    else { this.code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); bit = 1; }
    if (range < 16777216) this.refill(range);
    else this.range = range;
    return bit;
  }
  refill(range) {
    let code = this.code, pos = this.pos;
    const buf = this.buf, end = this.end;
    do {
      range = (range << 8) >>> 0;
      code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0;
      pos++;
    } while (range < 16777216);
    this.range = range; this.code = code; this.pos = pos;
  }
  tree(base, nbits) {
    let m = 1;
    for (let k = 0; k < nbits; k++) m = (m << 1) | this.bit(base + m);
    return m - (1 << nbits);
  }
  uint(base) {
    if (this.bit(base) === 0) return 0; // the common case, one decision
    return this.uintRest(base);
  }
  uintRest(base) { // uint(base) after its first unary bit was 1
    let n = 1;
    while (n < 30 && this.bit(base + n) === 1) n++;
    let x = 1;
    const b = base + 32 + n * 32;
    for (let k = n - 1; k >= 0; k--) x = 2 * x + this.bit(b + k);
    return x - 1;
  }
  sint(base) {
    const z = this.uint(base);
    return (z & 1) === 1 ? -(z + 1) / 2 : z / 2;
  }
}
const OVERRUN = 'corrupt message: stream overrun (truncated or corrupt payload)';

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
  if (input instanceof Uint8Array && input.constructor === Uint8Array) return input; // (a Buffer is re-viewed: one map)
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
  const rc = new RangeDecoder(buf, pos, end, new Uint16Array(2 * UG + 50).fill(1024));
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
// fold6(a, b, c) = F(a) ^ F(b) << 1 ^ F(c) << 2 with F(v) = S6[v & 63] ^ S6[(v >> 6) & 63] ^ S6[v >> 12] (the
// XOR of the Morton codes of the 6-bit chunks): cells arrive in Morton order, so lookups hit nearby slots.
// FOLD12[v] = F(v) for v < 4096, so F(v) = FOLD12[v & 4095] ^ SPREAD6[v >> 12] (v < 2^18).
const FOLD12 = new Int32Array(4096);
for (let v = 0; v < 4096; v++) FOLD12[v] = SPREAD6[v & 63] ^ SPREAD6[v >> 6];
function fold1(v) { return FOLD12[v & 4095] ^ SPREAD6[(v >> 12) & 63]; }
function fold6(a, b, c) { return fold1(a) ^ (fold1(b) << 1) ^ (fold1(c) << 2); }

// ------------------------------------------------------------------ changes
const P2_48 = 281474976710656;
const POW8 = Array.from({ length: 18 }, (_, i) => Math.pow(8, i));
// cube edge e: start offset (units of the cell edge S) and axis
const EDGE_START = new Int32Array(36), EDGE_AXIS = new Int32Array(12);
for (let e = 0; e < 12; e++) {
  EDGE_AXIS[e] = LINE_AXIS[e];
  for (let a = 0; a < 3; a++) EDGE_START[3 * e + a] = LINE_START[3 * e + a] >> 1;
}

function decodeCellSet(rc, base, N, n, outLev, outMor, outOrg, rKey, rLev, pt) {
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
  const buf = rc.buf, end = rc.end, pr = rc.pr;
  let range = rc.range, code = rc.code, pos = rc.pos, p = 0, bound = 0, prevx = 0, prevx2 = 0;
  sj1[0] = R;
  src[0] = R === 0 ? 0 : (rKey[0] === 0 && rLev[0] === 0 ? 1 : 3);
  while (sp > 0) {
    if (pos - end > 8) throw new CodecError(OVERRUN);
    sp--;
    const L = sl[sp], Mc = sm[sp], x = sx[sp], y = sy[sp], z = sz[sp], j0 = sj0[sp], j1 = sj1[sp], r = src[sp];
    let iscell = 1;
    if (L < N) {
      const i = r === 1 ? O_TREE_X + (3 * L + prevx2) * 3 + prevx : base + L * 4 + r; // r = 1 only in TREE_A
      // BIT(i) -> iscell (the range decoder inlined, see decodeCells)
      p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
      if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); iscell = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); iscell = 1; }
      while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
      if (r === 1) { prevx2 = prevx; prevx = 1 + iscell; }
    }
    if (iscell) {
      if (got >= n) throw new CodecError('corrupt changes message: more cells in a cell tree than the header declares');
      outLev[got] = L; outMor[got] = Mc;
      outOrg[3 * got] = x << (N - L); outOrg[3 * got + 1] = y << (N - L); outOrg[3 * got + 2] = z << (N - L);
      got++;
      continue;
    }
    if (R === 0) {
      for (let c = 0; c < 8; c++) crc[c] = 0;
    } else {
      const span = POW8[N - L - 1];
      let q = j0;
      for (let c = 0; c < 8; c++) {
        const lo = (Mc * 8 + c) * span, hi = lo + span;
        cj0[c] = q;
        while (q < j1 && rKey[q] < hi) q++;
        cj1[c] = q;
        if (r === 1 || r === 2) crc[c] = 2;
        else if (q > cj0[c]) crc[c] = rKey[cj0[c]] === lo && rLev[cj0[c]] === L + 1 ? 1 : 3;
        else crc[c] = 0;
      }
    }
    let split = 0;
    if (r === 1) { // a removed cell split with all corners cached: child contexts from the corner-label pattern
      const sh = N - L, s1 = 1 << sh;
      let known = true;
      for (let c = 0; c < 8 && known; c++) {
        const px = (x << sh) + (c & 1) * s1, py = (y << sh) + ((c >> 1) & 1) * s1, pz = (z << sh) + (c >> 2) * s1;
        const slot = 2 * fold6(px, py, pz);
        if (pt[slot] !== ((px >> 6) * 1025 + (py >> 6)) * 1025 + (pz >> 6)) known = false;
        else plab[c] = pt[slot + 1];
      }
      if (known) {
        split = 1;
        for (let c = 0; c < 8; c++) {
          let q = 0;
          for (let j = 1; j < 8; j++) if (plab[c ^ j] !== plab[c]) q |= 1 << (j - 1);
          extra[c] = q;
        }
      }
    }
    let count = 0;
    const b0 = base + 68 + (L + 1) * 60;
    for (let c = 0; c < 8; c++) {
      let bit = 1;
      if (c !== 7 || count !== 0) {
        const i = split ? O_TREE_S + (count < 2 ? count : 2) * 128 + extra[c] : b0 + ((count < 2 ? count : 2) * 4 + crc[c]) * 5;
        // BIT(i) -> bit
        p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
        if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); bit = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); bit = 1; }
        while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
      }
      ne[c] = bit;
      count += bit;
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
  rc.range = range; rc.code = code; rc.pos = pos;
  if (got !== n) throw new CodecError('corrupt changes message: cell count does not match the header');
}

// ------------------------------------------------------------------ live cells of a stream (FORMAT.md §4.8)
/** Hash of cell (L, M) (M < 2^48) for open addressing with linear probing: Fibonacci hashing of the mixed
 *  words (Morton-consecutive cells must not fill consecutive slots: misses would walk long runs). */
function cellHash(L, M, shift) {
  const lo = M >>> 0, hi = (M / 4294967296) | 0;
  return Math.imul(lo ^ Math.imul(hi * 32 + L, 0x27d4eb2f) ^ (lo >>> 16), 0x9e3779b1) >>> shift;
}
/** Exact map node id (L·2^48 + M) → 2·(live cells equal to or inside the node) + (node is itself live).
 *  Open addressing (Float64 keys, -1 empty) in buckets of 8: node (L, M) lives at offset M & 7 of the buckets
 *  probed from cellHash(L, M >> 3), so siblings (consecutive in Morton order) share a cache line. Entries that
 *  drop to 0 are left until the next rehash. */
class LiveSet {
  constructor() { this.init(1 << 12); this.pendM = new Float64Array(17); this.pendC = new Int32Array(17); }
  init(cap) {
    this.keys = new Float64Array(cap).fill(-1); this.vals = new Int32Array(cap); this.used = 0; this.mask = cap - 1;
    this.shift = 32 - Math.log2(cap / 8);
    this.colUsed = new Int32Array(8); // entries per bucket offset: each offset is probed like its own table
  }
  // node (L, M) → key L·2^48 + M
  get(L, M) {
    const keys = this.keys, mask = this.mask, key = L * P2_48 + M, P = Math.floor(M / 8);
    let s = (cellHash(L, P, this.shift) << 3) | (M - 8 * P);
    for (;;) {
      const k = keys[s];
      if (k === key) return this.vals[s];
      if (k === -1) return 0;
      s = (s + 8) & mask;
    }
  }
  add(L, M, d) {
    const keys = this.keys, mask = this.mask, key = L * P2_48 + M, P = Math.floor(M / 8);
    let s = (cellHash(L, P, this.shift) << 3) | (M - 8 * P);
    for (;;) {
      const k = keys[s];
      if (k === key) break;
      if (k === -1) {
        keys[s] = key; this.vals[s] = d; this.used++;
        if (16 * ++this.colUsed[s & 7] > keys.length) this.grow(); // no offset more than half full
        return;
      }
      s = (s + 8) & mask;
    }
    this.vals[s] += d;
  }
  grow() { // rehash into a table 4x the live entries (entries at 0 are dropped)
    const ok = this.keys, ov = this.vals;
    let live = 0;
    for (let i = 0; i < ok.length; i++) if (ok[i] !== -1 && ov[i] !== 0) live++;
    let cap = 1 << 12;
    while (cap < 4 * live) cap *= 2;
    let col = 0;
    const cols = this.colUsed;
    for (let c = 0; c < 8; c++) if (cols[c] > col) col = cols[c];
    while (cap < 32 * col) cap *= 2; // the fullest offset ends at most a quarter full
    this.init(cap);
    for (let i = 0; i < ok.length; i++) {
      if (ok[i] === -1 || ov[i] === 0) continue;
      const L = Math.floor(ok[i] / P2_48);
      this.add(L, ok[i] - L * P2_48, ov[i]);
    }
  }
  /** After a message: remove its removed cells (not live: ignored), then add its cells (live: ignored). */
  apply(rLev, rMor, aLev, aMor) {
    this.update(rLev, rMor, -1);
    this.update(aLev, aMor, 1);
  }
  update(lev, mor, sign) {
    // the cells come in Morton order, so runs of them share ancestors: an ancestor's +-2 per cell is collected
    // per level (pendM / pendC) and written once when the level's ancestor changes (sums commute; ancestors are
    // not read during the update, a cell's own entry is written at once)
    const pendM = this.pendM, pendC = this.pendC;
    pendM.fill(-1);
    const fresh = this.used === 0; // an empty set: nothing is live yet (and a decoded cell set has no duplicates)
    for (let i = 0; i < lev.length; i++) {
      const L = lev[i];
      let M = mor[i];
      if (fresh ? sign < 0 : (this.get(L, M) & 1) === (sign > 0 ? 1 : 0)) continue; // already live / not live
      this.add(L, M, 3 * sign);
      for (let l = L - 1; l >= 0; l--) {
        M = Math.floor(M / 8);
        if (pendM[l] === M) pendC[l] += 2 * sign;
        else {
          if (pendM[l] !== -1) this.add(l, pendM[l], pendC[l]);
          pendM[l] = M; pendC[l] = 2 * sign;
        }
      }
    }
    for (let l = 0; l < pendM.length; l++) if (pendM[l] !== -1) this.add(l, pendM[l], pendC[l]);
  }
}

/** Removed cells against the live cells (flag LIVE, FORMAT.md §4.3): only nodes holding live cells are visited. */
function decodeRemovedLive(rc, N, n, outLev, outMor, live) {
  if (n === 0) return;
  const SZ = 8 * 20;
  const sl = new Int32Array(SZ), sm = new Float64Array(SZ), cl = new Int32Array(8), ne = new Int32Array(8);
  let sp = 1, got = 0;
  while (sp > 0) {
    rc.check();
    sp--;
    const L = sl[sp], Mc = sm[sp];
    const v = live.get(L, Mc);
    if (v & 1) {
      if (got >= n) throw new CodecError('corrupt changes message: more cells in the removed-cell tree than the header declares');
      outLev[got] = L; outMor[got] = Mc;
      got++;
      continue;
    }
    if (L >= N || v < 2) throw new CodecError('corrupt changes message: removed-cell tree leaves the live cells');
    let last = -1;
    for (let c = 0; c < 8; c++) {
      cl[c] = live.get(L + 1, Mc * 8 + c);
      if (cl[c] >= 2) last = c;
    }
    let count = 0, prev = 0;
    for (let c = 0; c < 8; c++) {
      ne[c] = 0;
      if (cl[c] < 2) continue;
      if (c === last && count === 0) ne[c] = 1;
      else ne[c] = rc.bit(O_TREE_L + (((L + 1) * 2 + (cl[c] & 1)) * 3 + (count < 2 ? count : 2)) * 2 + prev);
      count += ne[c];
      prev = ne[c];
    }
    for (let c = 7; c >= 0; c--) {
      if (ne[c]) { sl[sp] = L + 1; sm[sp] = Mc * 8 + c; sp++; }
    }
  }
  if (got !== n) throw new CodecError('corrupt changes message: cell count does not match the header');
}

function newState(N) {
  const NC = 1 << CACHE_BITS;
  const st = {
    N, pr: new Uint16Array(N_PROBS).fill(1024),
    seg: new Int32Array(2 * NC).fill(-1), pt: new Int32Array(2 * NC).fill(-1),
    segLog: new Int32Array(NC), segN: 0, ptLog: new Int32Array(NC), ptN: 0, // slots filled since the reset
    tvi: new Int32Array(768), // per-cell scratch (3 per triangle), grown on demand
    live: new LiveSet(),
    cmDirect: new Array(DIRECT_LEVELS).fill(null), cmLog: EMPTY_I32, cmN: 0, // ChildMasks' direct arrays (nAdded)
  };
  // the fields replaced later are stored twice here: V8 then tracks them as mutable from the start (a field
  // that turns from constant to mutable later deoptimises the code compiled against it, mid-session)
  st.cmLog = new Int32Array(1024); st.tvi = new Int32Array(768); st.live = new LiveSet();
  return st;
}

function resetState(st, N) {
  if (!st) return newState(N);
  st.N = N;
  st.pr.fill(1024);
  for (let i = 0; i < st.segN; i++) st.seg[st.segLog[i]] = -1;
  for (let i = 0; i < st.ptN; i++) st.pt[st.ptLog[i]] = -1;
  st.segN = 0; st.ptN = 0;
  st.live = new LiveSet();
  return st;
}

/** Everything the per-cell decoding functions share (one monomorphic object per message). */
class CellCtx {
  constructor(st, rc, flags, N, palette, tables, T, wantFine) {
    this.st = st; this.rc = rc;
    this.lexact = (flags & 2) !== 0; this.pexact = (flags & 4) !== 0; this.useTables = (flags & 1) !== 0;
    this.N = N; this.dom = 32 * Math.pow(2, N);
    this.palette = palette; this.NP = palette.length; this.pbits = palette.length > 1 ? bitlen(palette.length - 1) : 0;
    this.seg = st.seg; this.segLog = st.segLog; this.segN = st.segN;
    this.pt = st.pt; this.ptLog = st.ptLog; this.ptN = st.ptN;
    const t = tables || EMPTY_TABLES;
    this.tIndex = t.index; this.tOff = t.offsets; this.tEdges = t.edges;
    this.T = T; this.nT = 0;
    this.positions = new Float32Array(9 * T); this.front = new Int16Array(T); this.back = new Int16Array(T);
    this.fine = wantFine ? new Int32Array(9 * T) : null;
    this.run = new Int32Array(8); this.lst = new Int32Array(10);
    this.ev = new Int32Array(36); this.evf = new Float32Array(36); // implied cell: fine / lattice edge vertices
    this.vx = new Int32Array(256); this.vy = new Int32Array(256); this.vz = new Int32Array(256);
    this.vline = new Int32Array(256); this.vmark = new Int32Array(256);
    this.tvi = st.tvi;
    this.pred = 0; this.pred2 = 0; this.has2 = false; // parent prediction (predict())
    this.plabs = new Int32Array(8); this.pcnts = new Int32Array(8); this.podd = new Int32Array(3);
    this.aMor = EMPTY_F64; this.aLev = EMPTY_I32; this.added = null; this.lat = Math.pow(2, N); // nAdded()
    this.nbMask = new Int32Array(27); this.nl = 0; // cellCorners' label count
    this.present = new Uint8Array(26); this.slab = new Int32Array(26); this.dl = new Int32Array(26);
    this.pat = new Uint8Array(26); this.vp = new Int32Array(3 * 60); this.cp = new Int32Array(3 * 64);
  }
  finish() { this.st.segN = this.segN; this.st.ptN = this.ptN; this.st.tvi = this.tvi; }
}
const EMPTY_F64 = new Float64Array(0), EMPTY_I32 = new Int32Array(0);
const EMPTY_TABLES = { index: new Int32Array(0), offsets: new Int32Array(1), edges: new Uint8Array(0) };

// Segment cache layout. Slot s (FORMAT.md §4.7) = fold6(K / 16) ^ axis << 16 is stored at SEGLOC(s) =
// 2 * (((s & 0xFFFF) << 2) | s >> 16) (a bijection: the three axes of one place share a cache line), 2 words:
// K is a multiple of 8 and s fixes the low 6 bits of K / 16 given the higher ones and the axis, so (K, axis)
// is kept as the 13-bit X = (K_x >> 10) * 2 + bit 3 of K_x (likewise Y, Z):
// word 0 = (X & 63) << 26 | Y << 13 | Z, word 1 = X >> 6 | axis << 7 | absolute coordinate << 9 (-1: empty).
// Point cache: slot fold6(p) at 2 * slot, words (x >> 6) * 1025^2 + (y >> 6) * 1025 + (z >> 6) (p <= 2^16; -1:
// empty) and the label. Both hit exactly when the specification's caches do.

/** Offset t of a vertex on `line` of the cell with fine origin (ox, oy, oz) and edge S, segment m (§4.4). */
function lineVertex(cx, rc, line, m, ox, oy, oz, S, implied) {
  const a = LINE_AXIS[line];
  const h = S >> 1;
  const sx = ox + LINE_START[3 * line] * h, sy = oy + LINE_START[3 * line + 1] * h, sz = oz + LINE_START[3 * line + 2] * h;
  let base = h, segLen = S;
  if (m === 1) { base = S >> 2; segLen = h; } else if (m === 2) { base = 3 * (S >> 2); segLen = h; }
  let kx = sx, ky = sy, kz = sz, sa;
  if (a === 0) { kx += base; sa = sx; } else if (a === 1) { ky += base; sa = sy; } else { kz += base; sa = sz; }
  const X = ((kx >> 10) << 1) | ((kx >> 3) & 1);
  const k0 = ((X & 63) << 26) | ((((ky >> 10) << 1) | ((ky >> 3) & 1)) << 13) | (((kz >> 10) << 1) | ((kz >> 3) & 1));
  const k1 = (X >> 6) | (a << 7);
  const s18 = fold6(kx >> 4, ky >> 4, kz >> 4) ^ (a << 16);
  const s = 2 * (((s18 & 0xFFFF) << 2) | (s18 >> 16));
  const seg = cx.seg;
  const hv = seg[s + 1];
  let t = -1;
  if ((hv & 511) === k1 && seg[s] === k0 && hv !== -1) {
    if (cx.pexact || rc.bit(O.VSAME + implied * 2 + (m !== 0 ? 1 : 0))) t = (hv >> 9) - sa;
  }
  if (t < 0) {
    let g = bitlen(segLen) - 5;
    g = g < 0 ? 0 : (g > 17 ? 17 : g);
    t = base + rc.sint(O.VDELTA + g * UG);
  }
  if (t < 0 || t > S) throw new CodecError(BAD_OFFSET);
  if (hv === -1) cx.segLog[cx.segN++] = s + 1;
  seg[s] = k0; seg[s + 1] = k1 | ((sa + t) << 9);
  return t;
}
const BAD_OFFSET = 'corrupt changes message: vertex offset outside its line';

/** Explicit cell: triangles as references to the cell's surface lines, labels per triangle (§4.4). */
function decodeExplicit(cx, rc, s, k, nl, ox, oy, oz, S) {
  const nt = rc.uint(O.NT + k * UG);
  const nT = cx.nT;
  if (nT + nt > cx.T) throw new CodecError('corrupt changes message: more triangles than the header declares');
  if (cx.tvi.length < 3 * nt + 3) cx.tvi = new Int32Array(Math.max(3 * nt + 3, 2 * cx.tvi.length));
  const tvi = cx.tvi, vx = cx.vx, vy = cx.vy, vz = cx.vz, vline = cx.vline, vmark = cx.vmark, lst = cx.lst;
  const positions = cx.positions, fine = cx.fine, front = cx.front, back = cx.back, palette = cx.palette;
  const dom = cx.dom, NP = cx.NP, pbits = cx.pbits;
  let cnt = 0, ncent = 0, prevline = 26, pf = lst[nl - 1], pb = lst[0];
  for (let j = 0; j < nt; j++) {
    rc.check();
    const tb = 9 * (nT + j);
    for (let vv = 0; vv < 3; vv++) {
      let isnew = 1, px = 0, py = 0, pz = 0, q = -1;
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
          const t = lineVertex(cx, rc, line, m, ox, oy, oz, S, 0);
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
      const o = tb + 3 * vv;
      positions[o] = px * 0.03125; positions[o + 1] = py * 0.03125; positions[o + 2] = pz * 0.03125;
      if (fine !== null) { fine[o] = px; fine[o + 1] = py; fine[o + 2] = pz; }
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
  if (ncent) resolveFanCentres(cx, nt, cnt, ox, oy, oz, S);
  cx.nT = nT + nt;
}

/** Fan centres (line 25): rounded mean of the distinct line vertices sharing a triangle, inside the cell. */
function resolveFanCentres(cx, nt, cnt, ox, oy, oz, S) {
  const tvi = cx.tvi, vx = cx.vx, vy = cx.vy, vz = cx.vz, vline = cx.vline, vmark = cx.vmark;
  const positions = cx.positions, fine = cx.fine, nT = cx.nT;
  const cl = (v, o) => Math.min(Math.max(v, o + 1), o + S - 1);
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
    vx[q] = cl(Math.floor((2 * sx + nn) / (2 * nn)), ox);
    vy[q] = cl(Math.floor((2 * sy + nn) / (2 * nn)), oy);
    vz[q] = cl(Math.floor((2 * szz + nn) / (2 * nn)), oz);
  }
  for (let j = 0; j < nt; j++) {
    const tb = 9 * (nT + j);
    for (let vv = 0; vv < 3; vv++) {
      const q = tvi[3 * j + vv];
      if (vline[q] !== 25) continue;
      const o = tb + 3 * vv;
      positions[o] = vx[q] * 0.03125; positions[o + 1] = vy[q] * 0.03125; positions[o + 2] = vz[q] * 0.03125;
      if (fine !== null) { fine[o] = vx[q]; fine[o + 1] = vy[q]; fine[o + 2] = vz[q]; }
    }
  }
}

/** Corner cache lookup of lattice point p: slot index (2·fold6) if held, else -1. */
function ptFind(pt, px, py, pz) {
  const slot = 2 * fold6(px, py, pz);
  return pt[slot] === ((px >> 6) * 1025 + (py >> 6)) * 1025 + (pz >> 6) ? slot : -1;
}

// Corner-cache slot (2·fold6) and key of the cell's 3×3×3 half-grid points, from per-axis parts (fold6 and the
// key are sums / XORs of per-axis terms): HG_F[a·3 + x] and HG_K[a·3 + x] for coordinate x ∈ {0,1,2} on axis a.
const HG_F = new Int32Array(9), HG_K = new Int32Array(9);
function halfGrid(olx, oly, olz, hs) {
  for (let x = 0; x < 3; x++) {
    const px = olx + x * hs, py = oly + x * hs, pz = olz + x * hs;
    HG_F[x] = fold1(px); HG_F[3 + x] = fold1(py) << 1; HG_F[6 + x] = fold1(pz) << 2;
    HG_K[x] = (px >> 6) * 1050625; HG_K[3 + x] = (py >> 6) * 1025; HG_K[6 + x] = pz >> 6;
  }
}

/** 1 if the corner cache holds one of the 18 optional points of the cell (lattice origin, half size hs). */
function hasOptional(pt, olx, oly, olz, hs) {
  halfGrid(olx, oly, olz, hs);
  for (let i = 8; i < 26; i++) {
    const x = SAMPLE_X[i], y = 3 + SAMPLE_Y[i], z = 6 + SAMPLE_Z[i];
    if (pt[2 * (HG_F[x] ^ HG_F[y] ^ HG_F[z])] === HG_K[x] + HG_K[y] + HG_K[z]) return 1;
  }
  return 0;
}

/** Parent prediction of lattice point p (a multiple of h) (FORMAT.md §4.4): returns class (0: no prediction)
 *  and sets cx.pred, cx.pred2, cx.has2. */
function predict(cx, px, py, pz, h) {
  const pt = cx.pt, labs = cx.plabs, cnts = cx.pcnts, odd = cx.podd;
  let n = 0;
  if (((px / h) & 1) === 1) odd[n++] = 0;
  if (((py / h) & 1) === 1) odd[n++] = 1;
  if (((pz / h) & 1) === 1) odd[n++] = 2;
  if (n === 0) return 0;
  let nd = 0, nf = 0;
  for (let j = 0; j < 1 << n; j++) {
    let qx = px, qy = py, qz = pz;
    for (let i = 0; i < n; i++) {
      const d = (j >> i) & 1 ? h : -h, a = odd[i];
      if (a === 0) qx += d; else if (a === 1) qy += d; else qz += d;
    }
    const slot = ptFind(pt, qx, qy, qz);
    if (slot < 0) continue;
    const lab = pt[slot + 1];
    nf++;
    let k = 0;
    while (k < nd && labs[k] !== lab) k++;
    if (k === nd) { labs[nd] = lab; cnts[nd] = 0; nd++; }
    cnts[k]++;
  }
  if (nf === 0) return 0;
  let b1 = 0;
  for (let k = 1; k < nd; k++) if (cnts[k] > cnts[b1]) b1 = k;
  let b2 = -1;
  for (let k = 0; k < nd; k++) if (k !== b1 && (b2 < 0 || cnts[k] > cnts[b2])) b2 = k;
  cx.pred = labs[b1];
  cx.has2 = b2 >= 0;
  cx.pred2 = b2 >= 0 ? labs[b2] : 0;
  return 1 + 2 * (n - 1) + (nd === 1 && nf === 1 << n ? 0 : 1);
}

/** Added cells of a message by parent: (L - 1, M >> 3) → bit mask of the children (M & 7) that are added
 *  cells. Parents at levels <= 7 in direct Morton-indexed byte arrays (kept by the stream state, cleared by a
 *  log; neighbouring cells share cache lines), deeper ones in an open-addressing table (slots by cellHash). */
const DIRECT_LEVELS = 8;
class ChildMasks {
  constructor(st, lev, mor) {
    const direct = this.direct = st.cmDirect;
    let nDeep = 0;
    for (let i = 0; i < lev.length; i++) if (lev[i] > DIRECT_LEVELS) nDeep++;
    let cap = 16;
    while (cap < 2 * nDeep) cap *= 2;
    this.keys = new Float64Array(cap).fill(-1); this.vals = new Int32Array(cap);
    this.mask = cap - 1; this.shift = 32 - Math.log2(cap);
    let log = st.cmLog, nLog = 0;
    if (log.length < lev.length) log = st.cmLog = new Int32Array(lev.length);
    for (let i = 0; i < lev.length; i++) {
      const L = lev[i];
      if (L === 0) continue;
      const M = Math.floor(mor[i] / 8), bit = 1 << (mor[i] - 8 * M);
      if (L <= DIRECT_LEVELS) {
        let a = direct[L - 1];
        if (a === null) a = direct[L - 1] = new Uint8Array(POW8[L - 1]);
        if (a[M] === 0) log[nLog++] = (L - 1) * 2097152 + M; // 8^7 = 2^21 entries at most
        a[M] |= bit;
      } else this.or(L - 1, M, bit);
    }
    this.st = st; st.cmN = nLog;
  }
  /** Clear the direct arrays (after the message). */
  clear() {
    const log = this.st.cmLog, direct = this.direct;
    for (let i = 0; i < this.st.cmN; i++) { const l = (log[i] / 2097152) | 0; direct[l][log[i] - l * 2097152] = 0; }
    this.st.cmN = 0;
  }
  or(L, M, bits) {
    const keys = this.keys, mask = this.mask, key = L * P2_48 + M;
    let s = cellHash(L, M, this.shift);
    while (keys[s] !== -1 && keys[s] !== key) s = (s + 1) & mask;
    keys[s] = key; this.vals[s] |= bits;
  }
  get(L, M) {
    if (L < DIRECT_LEVELS) { const a = this.direct[L]; return a === null ? 0 : a[M] | 0; }
    const keys = this.keys, mask = this.mask, key = L * P2_48 + M;
    let s = cellHash(L, M, this.shift);
    for (;;) {
      const k = keys[s];
      if (k === key) return this.vals[s];
      if (k === -1) return 0;
      s = (s + 1) & mask;
    }
  }
}

/** predict() for a corner (FORMAT.md §4.4): its class when all 2^n parents are held with one label (odd class,
 *  cx.pred = that label, no second candidate), else 0 (not predicted) — stops at the first missing or other label. */
function predictAgreed(pt, cx, px, py, pz, h) {
  const ox = (px / h) & 1, oy = (py / h) & 1, oz = (pz / h) & 1, n = ox + oy + oz;
  if (n === 0) return 0;
  let lab = 0;
  for (let j = 0; j < 8; j++) {
    if (((j & 1) && !ox) || ((j & 2) && !oy) || ((j & 4) && !oz)) continue; // enumerate the parents' sign patterns
    const qx = ox ? px + ((j & 1) ? h : -h) : px, qy = oy ? py + ((j & 2) ? h : -h) : py;
    const qz = oz ? pz + ((j & 4) ? h : -h) : pz;
    const slot = ptFind(pt, qx, qy, qz);
    if (slot < 0) return 0;
    const v = pt[slot + 1];
    if (j === 0) lab = v; else if (v !== lab) return 0;
  }
  cx.pred = lab; cx.has2 = false;
  return 2 * n - 1; // 1 + 2(n - 1) + u with u = 0
}

// nAdded: the level-(l+1) cells with optional point i of a level-l cell (origin K in level-l cell units) as a
// corner are, in level-(l+1) units, C = 2K + g_i - offset(c); their parent is the level-l neighbour K + n,
// n_a = floor(d_a / 2) for d = g_i - offset(c), and they are its child d mod 2. NB_LIST[8i + k] = neighbour
// index (n + 1 in base 3) * 8 + child, for the candidates outside the cell (n != 0; an added cell holds no other).
const NB_LIST = new Int32Array(26 * 8), NB_COUNT = new Int32Array(26);
const NB_X = new Int32Array(27), NB_Y = new Int32Array(27), NB_Z = new Int32Array(27);
for (let nb = 0; nb < 27; nb++) { NB_X[nb] = (nb % 3) - 1; NB_Y[nb] = (((nb / 3) | 0) % 3) - 1; NB_Z[nb] = ((nb / 9) | 0) - 1; }
for (let i = 8; i < 26; i++) {
  const g = [SAMPLE_X[i], SAMPLE_Y[i], SAMPLE_Z[i]];
  for (let c = 0; c < 8; c++) {
    const d = [0, 1, 2].map((a) => g[a] - ((c >> a) & 1));
    const n = d.map((v) => Math.floor(v / 2)), ch = d.map((v, a) => v - 2 * n[a]);
    const nb = (n[0] + 1) + 3 * (n[1] + 1) + 9 * (n[2] + 1);
    if (nb === 13) continue;
    NB_LIST[8 * i + NB_COUNT[i]++] = nb * 8 + (ch[0] | (ch[1] << 1) | (ch[2] << 2));
  }
}

/** How many of the 8 level-(L+1) cells with optional point i of the current level-L cell (coordinates K in
 *  level-L cell units) as a corner are added cells of this message (cx.added: ChildMasks of the added cells,
 *  built on first use; cx.nbMask: the neighbours' child masks, per cell, -1 until looked up). */
function nAdded(cx, i, L, kx, ky, kz) {
  let set = cx.added;
  if (set === null) set = cx.added = new ChildMasks(cx.st, cx.aLev, cx.aMor);
  const nbm = cx.nbMask, lim = 1 << L, b = 8 * i, cnt = NB_COUNT[i];
  let n = 0;
  for (let k = 0; k < cnt; k++) {
    const e = NB_LIST[b + k], nb = e >> 3;
    let m = nbm[nb];
    if (m < 0) {
      const x = kx + NB_X[nb], y = ky + NB_Y[nb], z = kz + NB_Z[nb];
      m = x < 0 || y < 0 || z < 0 || x >= lim || y >= lim || z >= lim ? 0 : set.get(L, morton3(x, y, z));
      nbm[nb] = m;
    }
    if ((m >> (e & 7)) & 1) n++;
  }
  return n;
}
const SPREAD8 = new Int32Array(256);
for (let v = 0; v < 256; v++) for (let i = 0; i < 8; i++) SPREAD8[v] |= ((v >> i) & 1) << (3 * i);
/** Morton code (x in bit 0) of a lattice point with coordinates < 2^16, as an exact double. */
function morton3(x, y, z) {
  const lo = SPREAD8[x & 255] | (SPREAD8[y & 255] << 1) | (SPREAD8[z & 255] << 2);
  const hi = SPREAD8[(x >> 8) & 255] | (SPREAD8[(y >> 8) & 255] << 1) | (SPREAD8[(z >> 8) & 255] << 2);
  return hi * 16777216 + lo;
}

const BAD_PATTERN = 'corrupt changes message: invalid transition pattern (implied transition cell)';

/** Implied transition cell, step 1: its 26 samples (8 corners, 18 optional points from the corner cache or
 *  coded: presence, parent prediction, palette) into cx.present / cx.slab. */
function transitionSamples(cx, rc, labels, s, L, olx, oly, olz, sz) {
  const pt = cx.pt, present = cx.present, slab = cx.slab, palette = cx.palette, NP = cx.NP, pbits = cx.pbits;
  const hs = sz >> 1;
  cx.nbMask.fill(-1); // nAdded's neighbour child masks for this cell
  halfGrid(olx, oly, olz, hs);
  const kx = olx / sz, ky = oly / sz, kz = olz / sz;
  for (let i = 0; i < 8; i++) { present[i] = 1; slab[i] = labels[8 * s + i]; }
  let npm = 0, npc = 0;
  for (let idx = 0; idx < 18; idx++) {
    const i = OPT_ORDER[idx];
    const px = olx + SAMPLE_X[i] * hs, py = oly + SAMPLE_Y[i] * hs, pz = olz + SAMPLE_Z[i] * hs;
    const gx = SAMPLE_X[i], gy = 3 + SAMPLE_Y[i], gz = 6 + SAMPLE_Z[i];
    const slot = 2 * (HG_F[gx] ^ HG_F[gy] ^ HG_F[gz]), key = HG_K[gx] + HG_K[gy] + HG_K[gz];
    const hk = pt[slot];
    let held = hk === key ? 1 : 0, v = held ? pt[slot + 1] : 0;
    if (!held) {
      let ctx;
      if (FACE_MIDS[4 * i] >= 0) ctx = Math.min(nAdded(cx, i, L, kx, ky, kz), 2) + 3 * Math.min(npc, 1);
      else if (present[MID_FACES[2 * i]] || present[MID_FACES[2 * i + 1]]) ctx = -1;
      else ctx = 6 + 2 * Math.min(nAdded(cx, i, L, kx, ky, kz), 2) + Math.min(npm, 1);
      if (ctx < 0 || rc.bit(O.OPRES + ctx)) {
        held = 1;
        const cls = predict(cx, px, py, pz, hs);
        let got = 0;
        if (cls > 0) {
          if (rc.bit(O_CPRED + 8 + cls)) { v = cx.pred; got = 1; } else if (cx.has2 && rc.bit(O_CPRED2 + 8 + cls)) { v = cx.pred2; got = 1; }
        }
        if (!got) {
          const q = rc.tree(O.OPAL, pbits);
          if (q >= NP) throw new CodecError('corrupt changes message: palette index out of range');
          v = palette[q];
        }
        if (hk === -1) cx.ptLog[cx.ptN++] = slot;
        pt[slot] = key; pt[slot + 1] = v;
      }
    }
    present[i] = held;
    slab[i] = held ? v : 0;
    if (held) { if (SAMPLE_ONES[i] === 1) npm++; else npc++; }
  }
}

/** Implied transition cell, step 2: the pattern (cx.pat: ranks of the present samples' labels among their
 *  sorted distinct labels cx.dl, 255 absent). */
function transitionPattern(cx) {
  const present = cx.present, slab = cx.slab;
  // pattern: ranks of the present samples' labels among their sorted distinct labels (dl), 255 absent
  let anyOpt = 0;
  for (let i = 8; i < 26; i++) {
    if (!present[i]) continue;
    anyOpt = 1;
    if (FACE_MIDS[4 * i] >= 0) for (let q = 0; q < 4; q++) if (!present[FACE_MIDS[4 * i + q]]) throw new CodecError(BAD_PATTERN);
  }
  if (!anyOpt) throw new CodecError(BAD_PATTERN);
  const dl = cx.dl, pat = cx.pat;
  let nd = 0;
  for (let j = 0; j < 26; j++) {
    if (!present[j]) continue;
    const v = slab[j];
    let k = 0;
    while (k < nd && dl[k] < v) k++;
    if (k < nd && dl[k] === v) continue;
    for (let m = nd; m > k; m--) dl[m] = dl[m - 1];
    dl[k] = v;
    nd++;
  }
  for (let j = 0; j < 26; j++) {
    if (!present[j]) { pat[j] = 255; continue; }
    let k = 0;
    while (dl[k] !== slab[j]) k++;
    pat[j] = k;
  }
}

/** patternTopology with its TransitionError as a CodecError (the try/catch kept out of the cell loop). */
function topologyOf(pat) {
  try { return patternTopology(pat); } catch (e) {
    if (e instanceof TransitionError) throw new CodecError(`${BAD_PATTERN}: ${e.message}`);
    throw e;
  }
}

/** Implied transition cell (FORMAT.md §4.4 steps 1–5): samples, pattern → transition.js topology, sub-edge
 *  vertices, centroids, triangles. */
function decodeTransition(cx, rc, labels, s, L, olx, oly, olz, sz, ox, oy, oz, S) {
  if (sz < 2) throw new CodecError(BAD_PATTERN);
  transitionSamples(cx, rc, labels, s, L, olx, oly, olz, sz);
  rc.check();
  transitionPattern(cx);
  const dl = cx.dl, pat = cx.pat;
  const topo = topologyOf(pat);
  const nt = topo.nTris;
  if (nt > MAX_TRANSITION_TRIS) throw new CodecError(BAD_PATTERN);
  const nT = cx.nT;
  if (nT + nt > cx.T) throw new CodecError('corrupt changes message: more triangles than the header declares');
  // sub-edge vertices (segment cache, like binary cells' edges)
  const vp = cx.vp, se = topo.subedges, h = S >> 1;
  for (let q = 0; q < se.length; q++) {
    const w = se[q], line = SUB_LINE[w];
    const t = lineVertex(cx, rc, line, SUB_M[w], ox, oy, oz, S, 1);
    let px = ox + LINE_START[3 * line] * h, py = oy + LINE_START[3 * line + 1] * h, pz = oz + LINE_START[3 * line + 2] * h;
    const a = LINE_AXIS[line];
    if (a === 0) px += t; else if (a === 1) py += t; else pz += t;
    vp[3 * w] = px; vp[3 * w + 1] = py; vp[3 * w + 2] = pz;
  }
  // centroids: the mesher's rule, or the rule + a correction
  const nc = topo.nCentroids, cs = topo.centroidStart, cv = topo.centroidVerts, cp = cx.cp;
  for (let j = 0; j < nc; j++) {
    let sx = 0, sy = 0, szz = 0;
    const n = cs[j + 1] - cs[j];
    for (let q = cs[j]; q < cs[j + 1]; q++) {
      const v = cv[q];
      if (v < TR_GRID_V) { sx += vp[3 * v]; sy += vp[3 * v + 1]; szz += vp[3 * v + 2]; } else {
        const g = v - TR_GRID_V;
        sx += ox + TR_GRID[3 * g] * h; sy += oy + TR_GRID[3 * g + 1] * h; szz += oz + TR_GRID[3 * g + 2] * h;
      }
    }
    let cxx = Math.min(Math.max(Math.floor((2 * sx + n) / (2 * n)), ox + 1), ox + S - 1);
    let cyy = Math.min(Math.max(Math.floor((2 * sy + n) / (2 * n)), oy + 1), oy + S - 1);
    let czz = Math.min(Math.max(Math.floor((2 * szz + n) / (2 * n)), oz + 1), oz + S - 1);
    if (rc.bit(O.CEQ) === 0) {
      cxx += rc.sint(O.CDELTA); cyy += rc.sint(O.CDELTA + UG); czz += rc.sint(O.CDELTA + 2 * UG);
      if (cxx < ox || cxx > ox + S || cyy < oy || cyy > oy + S || czz < oz || czz > oz + S) throw new CodecError(BAD_OFFSET);
    }
    cp[3 * j] = cxx; cp[3 * j + 1] = cyy; cp[3 * j + 2] = czz;
  }
  // triangles
  const tris = topo.tris, tb = topo.back, tf = topo.front;
  const positions = cx.positions, fine = cx.fine, front = cx.front, back = cx.back;
  for (let j = 0; j < nt; j++) {
    let o = 9 * (nT + j);
    for (let w = 0; w < 3; w++) {
      const v = tris[3 * j + w];
      let px, py, pz;
      if (v < TR_GRID_V) { px = vp[3 * v]; py = vp[3 * v + 1]; pz = vp[3 * v + 2]; } else if (v < TR_GRID_V + 27) {
        const g = v - TR_GRID_V;
        px = ox + TR_GRID[3 * g] * h; py = oy + TR_GRID[3 * g + 1] * h; pz = oz + TR_GRID[3 * g + 2] * h;
      } else {
        const c = v - TR_GRID_V - 27;
        if (c >= nc) throw new CodecError(BAD_PATTERN);
        px = cp[3 * c]; py = cp[3 * c + 1]; pz = cp[3 * c + 2];
      }
      positions[o] = px * 0.03125; positions[o + 1] = py * 0.03125; positions[o + 2] = pz * 0.03125;
      if (fine !== null) { fine[o] = px; fine[o + 1] = py; fine[o + 2] = pz; }
      o += 3;
    }
    back[nT + j] = dl[tb[j]];
    front[nT + j] = tf[j] < 0 ? -4 : dl[tf[j]];
  }
  cx.nT = nT + nt;
}

/** Corner labels of added cell s (§4.4): point cache (fold6 is an XOR of per-axis parts), then run / palette
 *  coding (fills cx.run in first-use order, cx.lst sorted then -4, -3, cx.nl the label count), then the kind and
 *  mode symbols: returns mode * 4 + kind. The range
 *  decoder's state lives in locals here (every `BIT(ctx) -> b` block is the inlined RangeDecoder.bit) and is synced
 *  back into `rc` on return. Kept apart from decodeCells: smaller functions tier up sooner and compile faster
 *  (a cold page decodes its first messages while TurboFan compiles them).*/
function cellCorners(cx, rc, s, olx, oly, olz, sz, labels, prevKind) {
  const lexact = cx.lexact, pt = cx.pt, ptLog = cx.ptLog, run = cx.run, lst = cx.lst, palette = cx.palette;
  const NP = cx.NP, pbits = cx.pbits;
  const buf = rc.buf, end = rc.end, pr = rc.pr;
  let range = rc.range, code = rc.code, pos = rc.pos, ptN = cx.ptN, p = 0, bound = 0, b = 0;
  // ---- corner labels: point cache (fold6 is an XOR of per-axis parts), then run / palette coding
  const fx0 = fold1(olx), fx1 = fold1(olx + sz), fy0 = fold1(oly) << 1, fy1 = fold1(oly + sz) << 1;
  const fz0 = fold1(olz) << 2, fz1 = fold1(olz + sz) << 2;
  const kx0 = (olx >> 6) * 1050625, kx1 = ((olx + sz) >> 6) * 1050625, ky0 = (oly >> 6) * 1025, ky1 = ((oly + sz) >> 6) * 1025;
  const kz0 = olz >> 6, kz1 = (olz + sz) >> 6;
  let kk = 0;
  for (let c = 0; c < 8; c++) {
    const bx = c & 1, by = (c >> 1) & 1, bz = c >> 2;
    const key = (bx ? kx1 : kx0) + (by ? ky1 : ky0) + (bz ? kz1 : kz0);
    const slot = 2 * ((bx ? fx1 : fx0) ^ (by ? fy1 : fy0) ^ (bz ? fz1 : fz0));
    const hk = pt[slot];
    let v = 0, known = 0;
    if (hk === key) {
      if (lexact) known = 1;
      else {
        const i = O_CKNOWN + (kk < 2 ? kk : 2);
        // BIT(i) -> b
        p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
        if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); b = 1; }
        while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
        known = b;
      }
    }
    let got = known;
    if (known) v = pt[slot + 1];
    else { // parent prediction (type 0): only when all parents are held and agree (odd class)
      const cls = predictAgreed(pt, cx, olx + bx * sz, oly + by * sz, olz + bz * sz, sz);
      if (cls > 0) {
        const i = O_CPRED + cls;
        // BIT(i) -> b
        p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
        if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); b = 1; }
        while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
        if (b) { v = cx.pred; got = 1; } else if (cx.has2) {
          const i2 = O_CPRED2 + cls;
          // BIT(i2) -> b
          p = pr[i2]; bound = Math.imul(range >>> 11, p) >>> 0;
          if (code < bound) { range = bound; pr[i2] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i2] = p - (p >> 5); b = 1; }
          while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
          if (b) { v = cx.pred2; got = 1; }
        }
      }
    }
    if (!got) {
      b = 0;
      if (kk > 0) {
        const i = O_CINLIST + (kk < 4 ? kk : 4) - 1;
        // BIT(i) -> b
        p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
        if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); b = 1; }
        while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
      }
      // tree(base, nb): q = index into run (b = 1) or into the palette
      const base = b ? O_CLIDX + (kk - 1) * 8 : O_CPAL + (kk > 0 ? MAX_PALETTE : 0);
      const nb = b ? 3 : pbits;
      let m = 1;
      for (let k = 0; k < nb; k++) {
        const i = base + m;
        // BIT(i) -> m
        p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
        if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); m = m << 1; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); m = (m << 1) | 1; }
        while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
      }
      const q = m - (1 << nb);
      if (b) {
        if (q >= kk) throw new CodecError('corrupt changes message: corner label index out of range');
        v = run[q];
      } else {
        if (q >= NP) throw new CodecError('corrupt changes message: palette index out of range');
        v = palette[q];
      }
    }
    let u = 0;
    while (u < kk && run[u] !== v) u++;
    if (u === kk) run[kk++] = v;
    if (hk === -1) ptLog[ptN++] = slot;
    pt[slot] = key; pt[slot + 1] = v;
    labels[8 * s + c] = v;
  }
  for (let q = 0; q < kk; q++) { // lst = run sorted ascending, then -4, -3
    const v = run[q];
    let u = q;
    while (u > 0 && lst[u - 1] > v) { lst[u] = lst[u - 1]; u--; }
    lst[u] = v;
  }
  lst[kk] = -4; lst[kk + 1] = -3;
  const nl = kk;
  cx.nl = nl;
  // ---- kind: tree(KIND + ..., 2), context hopt (an optional point of the cell is in the corner cache)
  const hopt = sz >= 2 ? hasOptional(pt, olx, oly, olz, sz >> 1) : 0;
  let m = 1;
  const kbase = O_KIND + ((hopt * 3 + (nl < 3 ? nl : 3) - 1) * 4 + prevKind) * 4;
  for (let k = 0; k < 2; k++) {
    const i = kbase + m;
    // BIT(i) -> m
    p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
    if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); m = m << 1; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); m = (m << 1) | 1; }
    while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
  }
  const kd = m - 4;
  // ---- mode: 0 explicit, 1 implied (table) cell, 2 implied transition cell
  b = 0;
  let mode = 0;
  if (cx.useTables && (kd === 3 || nl === 2)) {
    const i = O_MODE + kd;
    // BIT(i) -> b
    p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
    if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); b = 1; }
    while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
    mode = b === 0 ? 0 : (kd === 3 ? 2 : 1);
  }
  rc.range = range; rc.code = code; rc.pos = pos; cx.ptN = ptN;
  return mode * 4 + kd;
}

/** Implied (table) cell s (§4.4): the table entry of the case (corners labelled A = lst[0]), front B, back A;
 *  the edges' vertices from the segment cache or coded offsets (range decoder state in locals, as cellCorners). */
function impliedCell(cx, rc, s, sh, ox, oy, oz, S, h, labels) {
  const pexact = cx.pexact, seg = cx.seg, segLog = cx.segLog, lst = cx.lst;
  const tIndex = cx.tIndex, tOff = cx.tOff, tEdges = cx.tEdges, T = cx.T;
  const positions = cx.positions, fine = cx.fine, front = cx.front, back = cx.back, ev = cx.ev, evf = cx.evf;
  const buf = rc.buf, end = rc.end, pr = rc.pr;
  let range = rc.range, code = rc.code, pos = rc.pos, segN = cx.segN, nT = cx.nT, p = 0, bound = 0, b = 0;
  const A = lst[0], B = lst[1];
  let cs = 0;
  for (let c = 0; c < 8; c++) if (labels[8 * s + c] === A) cs |= 1 << c;
  const u = tIndex[cs * 64 + 63];
  const e0 = 3 * tOff[u], nt = tOff[u + 1] - tOff[u];
  if (nT + nt > T) throw new CodecError('corrupt changes message: more triangles than the header declares');
  const g = 1 + sh; // VDELTA group of a whole edge (segment length S = 32 << sh)
  let seen = 0;
  for (let j = 0; j < nt; j++) {
    let o = 9 * (nT + j);
    for (let vv = 0; vv < 3; vv++) {
      const e = tEdges[e0 + 3 * j + vv], e3 = 3 * e;
      if (((seen >> e) & 1) === 0) { // first use of edge e: vertex(line = e, m = 0, implied = 1)
        seen |= 1 << e;
        const a = EDGE_AXIS[e];
        const sx = ox + EDGE_START[e3] * S, sy = oy + EDGE_START[e3 + 1] * S, szz = oz + EDGE_START[e3 + 2] * S;
        const kx = a === 0 ? sx + h : sx, ky = a === 1 ? sy + h : sy, kz = a === 2 ? szz + h : szz;
        const sa = a === 0 ? sx : (a === 1 ? sy : szz);
        const X = ((kx >> 10) << 1) | ((kx >> 3) & 1);
        const k0 = ((X & 63) << 26) | ((((ky >> 10) << 1) | ((ky >> 3) & 1)) << 13) | (((kz >> 10) << 1) | ((kz >> 3) & 1));
        const k1 = (X >> 6) | (a << 7);
        const s18 = fold6(kx >> 4, ky >> 4, kz >> 4) ^ (a << 16);
        const sl = 2 * (((s18 & 0xFFFF) << 2) | (s18 >> 16));
        const hv = seg[sl + 1];
        let t = -1;
        if ((hv & 511) === k1 && seg[sl] === k0 && hv !== -1) {
          b = 1;
          if (!pexact) {
            const i = O_VSAME + 2;
            // BIT(i) -> b
            p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
            if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); b = 1; }
            while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
          }
          if (b) t = (hv >> 9) - sa;
        }
        if (t < 0) { // t = S/2 + sint(VDELTA + g)
          const i = O_VDELTA + g * UG;
          // BIT(i) -> b
          p = pr[i]; bound = Math.imul(range >>> 11, p) >>> 0;
          if (code < bound) { range = bound; pr[i] = p + ((2048 - p) >> 5); b = 0; } else { code = (code - bound) >>> 0; range = (range - bound) >>> 0; pr[i] = p - (p >> 5); b = 1; }
          while (range < 16777216) { range = (range << 8) >>> 0; code = ((code << 8) | (pos < end ? buf[pos] : 0)) >>> 0; pos++; }
          t = h;
          if (b) {
            rc.range = range; rc.code = code; rc.pos = pos;
            const z = rc.uintRest(i);
            range = rc.range; code = rc.code; pos = rc.pos;
            t += (z & 1) === 1 ? -(z + 1) / 2 : z / 2;
          }
        }
        if (t < 0 || t > S) throw new CodecError(BAD_OFFSET);
        if (hv === -1) segLog[segN++] = sl + 1;
        seg[sl] = k0; seg[sl + 1] = k1 | ((sa + t) << 9);
        const px = a === 0 ? sx + t : sx, py = a === 1 ? sy + t : sy, pz = a === 2 ? szz + t : szz;
        ev[e3] = px; ev[e3 + 1] = py; ev[e3 + 2] = pz;
        evf[e3] = px * 0.03125; evf[e3 + 1] = py * 0.03125; evf[e3 + 2] = pz * 0.03125;
      }
      positions[o] = evf[e3]; positions[o + 1] = evf[e3 + 1]; positions[o + 2] = evf[e3 + 2];
      if (fine !== null) { fine[o] = ev[e3]; fine[o + 1] = ev[e3 + 1]; fine[o + 2] = ev[e3 + 2]; }
      o += 3;
    }
    front[nT + j] = B; back[nT + j] = A;
  }
  nT += nt;
  rc.range = range; rc.code = code; rc.pos = pos; cx.segN = segN; cx.nT = nT;
}

/** The added cells' payloads, in set order (§4.4): corner labels (cellCorners), kind, mode, then an implied
 *  cell's table triangles (impliedCell), an implied transition cell (decodeTransition) or an explicit cell's
 *  coded triangles (decodeExplicit). */
function decodeCells(cx, rc, C, aLev, aOrg, kind, labels, triStart) {
  const N = cx.N;
  let prevKind = 0;
  for (let s = 0; s < C; s++) {
    if (rc.pos - rc.end > 8) throw new CodecError(OVERRUN);
    const sh = N - aLev[s];
    const olx = aOrg[3 * s], oly = aOrg[3 * s + 1], olz = aOrg[3 * s + 2], sz = 1 << sh;
    const km = cellCorners(cx, rc, s, olx, oly, olz, sz, labels, prevKind); // corner labels, kind, mode
    const kd = km & 3, mode = km >> 2, nl = cx.nl;
    kind[s] = kd;
    prevKind = kd;
    const ox = olx * 32, oy = oly * 32, oz = olz * 32, S = 32 << sh, h = 16 << sh;
    if (mode === 2) decodeTransition(cx, rc, labels, s, aLev[s], olx, oly, olz, sz, ox, oy, oz, S);
    else if (mode === 0) decodeExplicit(cx, rc, s, kd, nl, ox, oy, oz, S);
    else impliedCell(cx, rc, s, sh, ox, oy, oz, S, h, labels);
    triStart[s + 1] = cx.nT;
  }
  if (cx.nT !== cx.T) throw new CodecError('corrupt changes message: triangle count does not match the header');
}

/** Domain-boundary patches: ids, then triangles (§4.5). */
function decodePatches(cx, rc, P, BT, wantFine) {
  const N = cx.N, dom = cx.dom, palette = cx.palette, NP = cx.NP, pbits = cx.pbits;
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
    const unit = nt > 0 ? 1 << rc.tree(O.PGRAN, 4) : 1; // coordinates are multiples of 2^gran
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
          px = qx + rc.sint(O.PCOORD) * unit;
          py = qy + rc.sint(O.PCOORD + UG) * unit;
          pz = qz + rc.sint(O.PCOORD + 2 * UG) * unit;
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
  return { count: P, ids: pIds, triStart: pStart, positions: pPos, fine: wantFine ? pFine : null, front: pFront, back: pBack };
}

const COUNT_NAMES = ['step', 'level', 'removed count', 'cell count', 'triangle count', 'patch count', 'patch triangle count', 'palette size'];

/** Decode a changes body; on success the decoder's stream state is the one this message leaves. */
function decodeChanges(dec, buf, start, end, wantFine) {
  const tables = dec.tables, stream = dec.stream;
  const n = end - start;
  if (n < 2) throw new CodecError('truncated changes message');
  const N = buf[start], flags = buf[start + 1];
  if (N > 16) throw new CodecError(`changes: max_level ${N} > 16`);
  if (flags & ~31) throw new CodecError(`changes: unknown flags 0x${flags.toString(16)}`);
  const cont = (flags & 8) !== 0;
  if ((flags & 16) !== 0 && !cont) throw new CodecError('changes: flag LIVE without CONTINUE');
  if (cont && (!stream || stream.N !== N)) {
    throw new CodecError('changes message continues a stream: decode every message of the connection in order with one Decoder');
  }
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
  const vals = [0, 0, 0, 0, 0, 0, 0, 0];
  for (let i = 0; i < 8; i++) {
    let v;
    [v, pos] = readVarint(buf, pos, end, COUNT_NAMES[i]);
    vals[i] = v;
  }
  const [step, level, R, C, T, P, BT, NP] = vals;
  const rcLen = end - pos;
  const budget = 400 * (rcLen + 8);
  const mt = useTables ? Math.max(MAX_TRANSITION_TRIS, tables.maxTris) : 0;
  if (R > budget || C > budget || P > budget || NP > MAX_PALETTE || T > mt * C + 100 * (rcLen + 8) || BT > 100 * (rcLen + 8)) {
    throw new CodecError(`corrupt changes message: counts (${R}, ${C}, ${T}, ${P}, ${BT}) impossible for ${rcLen} coded bytes`);
  }
  dec.stream = null; // a failed message leaves no usable stream state
  // fresh state: reuse the connection's arrays, clearing only the slots filled since the last reset
  const st = cont ? stream : resetState(dec.pool, N);
  dec.pool = st;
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
  // cell trees
  const rLev = new Int32Array(R), rMor = new Float64Array(R), rOrg = new Int32Array(3 * R);
  if ((flags & 16) !== 0) decodeRemovedLive(rc, N, R, rLev, rMor, st.live);
  else decodeCellSet(rc, O.TREE_R, N, R, rLev, rMor, rOrg, new Float64Array(0), new Int32Array(0), st.pt);
  const rKey = new Float64Array(R);
  for (let i = 0; i < R; i++) rKey[i] = rMor[i] * POW8[N - rLev[i]];
  const aLev = new Int32Array(C), aMor = new Float64Array(C), aOrg = new Int32Array(3 * C);
  decodeCellSet(rc, O.TREE_A, N, C, aLev, aMor, aOrg, rKey, rLev, st.pt);
  const removed = new Float64Array(R);
  for (let i = 0; i < R; i++) removed[i] = rLev[i] * P2_48 + rMor[i];
  const ids = new Float64Array(C), levelArr = new Uint8Array(C);
  for (let i = 0; i < C; i++) { ids[i] = aLev[i] * P2_48 + aMor[i]; levelArr[i] = aLev[i]; }
  // cells
  const cx = new CellCtx(st, rc, flags, N, palette, useTables ? tables : null, T, wantFine);
  const kind = new Uint8Array(C), labels = new Int16Array(8 * C), triStart = new Uint32Array(C + 1);
  cx.aMor = aMor; cx.aLev = aLev;
  try {
    decodeCells(cx, rc, C, aLev, aOrg, kind, labels, triStart);
  } finally {
    cx.finish(); // the cache logs must stay complete even after an error (the arrays are reused)
    if (cx.added !== null) cx.added.clear();
  }
  const patches = decodePatches(cx, rc, P, BT, wantFine);
  st.live.apply(rLev, rMor, aLev, aMor);
  dec.stream = st;
  return {
    type: 'changes', step, level, maxLevel: N, removed,
    cells: { count: C, ids, level: levelArr, origin: aOrg, kind, labels, triStart },
    triangles: { count: T, positions: cx.positions, fine: cx.fine, front: cx.front, back: cx.back },
    patches,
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
    else msg = decodeChanges(this, buf, start, end, fine);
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
