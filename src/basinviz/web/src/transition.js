// Transition-cell topology for the browser: a bit-exact JavaScript port of the Python
// `basinviz.octree.transition.pattern_topology` (octree/transition.py, using mesh/construct.py's
// polygon_segments / chain_loops / edge_vertex and mesh/tables.py's cube numbering). ES module, no
// dependencies; runs in browsers and under node >= 20. Paper: §2.1, §2.2, §3.1.2 (Fig. 4).
//
// A transition cell is an octree leaf sampled at more than its 8 corners: its 26 possible samples
// are the points of the 3x3x3 half-step grid except the centre (g = x + 3y + 9z, x, y, z in
// {0, 1, 2} half edges), listed in SAMPLE_G order (the 8 corners in corner order, then the 18
// optional border-edge midpoints and face centres). A *normalised pattern* is 26 bytes: the rank of
// each sample's label among the cell's labels, 255 (ABSENT) where the sample does not exist — the
// very bytes Python's `pattern_topology(pattern: bytes)` takes. The topology is rebuilt exactly as
// the server builds it (same triangles in the same order, same vertex order, same centroid ids).
//
// API
// ---
//   import { patternTopology, buildTopology, ... } from './transition.js';
//   const topo = patternTopology(bytes, offset = 0);   // memoised (~50-100 ns per hit); the pattern is
//                                 // bytes[offset .. offset+26), bytes a Uint8Array (or any array of 0..255)
//   topo = {                      // frozen and shared (between calls and, for empty centroid arrays,
//                                 // between topologies): never modify the arrays
//     nTris,                      // t
//     tris:   Int16Array(3t)      // local vertex ids, 3 per triangle (Python Topology.tris, row-major)
//     back:   Int16Array(t)       // label rank of the back side
//     front:  Int16Array(t)       // label rank, or UNDEFINED (-4) for the not-defined region (§2.2)
//     kind:   Uint8Array(t)       // 0 interface, 1 junction
//     subedges: Int16Array        // sorted unique sub-edge ids used (by triangles or centroids)
//     nCentroids,                 // n = Python len(Topology.centroid_of)
//     centroidOf: Int16Array[n]   // vertex ids of the loop whose centroid is vertex CENT_V + j
//     centroidStart: Int32Array(n+1), centroidVerts: Int16Array   // the same, flattened (CSR)
//   }
//   Local vertex ids: v < N_SUB is the crossing on sub-edge v (from grid point SUB_START[v] to
//   SUB_END[v] along axis SUB_AXIS[v], SUB_LEN[v] half edges long; full cube edges 0-11 first, numbered
//   like the MC tables' edges); GRID_V + g is grid point g itself; CENT_V + j is the centroid of loop
//   centroidOf[j] (the server rounds it to fine units; see octree/surface.py).
//   buildTopology(bytes, offset = 0) builds without the memo (same result, a fresh object).
//   memoSize(), clearMemo().
//   Errors: a pattern Python rejects throws TransitionError (a plain cell with only its 8 corners, a
//   missing corner, a face centre without its 4 edge midpoints, a wrong length, a boundary description
//   that does not close); nothing is memoised then.
//
// Constants (generated at load from the same rules as the Python; tests/js/transition.test.mjs checks
// them against Python's): CORNER_OFFSETS Int8Array(8*3), EDGE_CORNERS Int8Array(12*2), EDGE_AXIS,
// FACE_CORNERS Int8Array(6*4), GRID Int8Array(27*3) (half-step coords of g), CORNER_G, OPTIONAL_G,
// SAMPLE_G (Int8Array 26), SAMPLE_HALF Int8Array(26*3), SUB_START, SUB_END, SUB_AXIS, SUB_LEN
// (Int8Array 60), N_SUB = 60, GRID_V = 60, CENT_V = 87, ABSENT = 255, UNDEFINED = -4.

export const ABSENT = 255;
export const UNDEFINED = -4;
export const N_PATTERN = 26;

export class TransitionError extends Error {
  constructor(msg) { super(msg); this.name = 'TransitionError'; }
}

// ------------------------------------------------------------------ cube numbering (mesh/tables.py)
const corner = (x, y, z) => x + 2 * y + 4 * z;

/** Corner i at offset (i&1, (i>>1)&1, (i>>2)&1). */
export const CORNER_OFFSETS = Int8Array.from({ length: 24 }, (_, k) => ((k / 3 | 0) >> (k % 3)) & 1);

/** Edge e: axis a = e>>2, the other axes b < c; starts at off[b] = j&1, off[c] = j>>1 (j = e&3). */
export const EDGE_CORNERS = (() => {
  const out = new Int8Array(24);
  for (let e = 0; e < 12; e++) {
    const a = e >> 2, [b, c] = [0, 1, 2].filter((x) => x !== a), j = e & 3;
    const off = [0, 0, 0];
    off[b] = j & 1; off[c] = j >> 1;
    out[2 * e] = corner(...off);
    off[a] = 1;
    out[2 * e + 1] = corner(...off);
  }
  return out;
})();
export const EDGE_AXIS = Int8Array.from({ length: 12 }, (_, e) => e >> 2);

/** Face f: axis f>>1, side f&1; corners counter-clockwise seen from outside, ordered by the angle
 *  atan2 in (-pi, pi] about the outward normal from the first corner (in index order) of the face. */
export const FACE_CORNERS = (() => {
  const out = new Int8Array(24);
  for (let f = 0; f < 6; f++) {
    const a = f >> 1, side = f & 1;
    const cs = [];
    for (let i = 0; i < 8; i++) if (CORNER_OFFSETS[3 * i + a] === side) cs.push(i);
    const n = [0, 0, 0];
    n[a] = side ? 1 : -1;
    // offsets doubled about the face centre: exact small integers
    const d = (i) => [0, 1, 2].map((x) => 2 * CORNER_OFFSETS[3 * i + x] - 1);
    const u = d(cs[0]);
    const v = [n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]];
    const dot = (p, q) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
    const ang = (i) => { const y = dot(d(i), v); return Math.atan2(y === 0 ? 0 : y, dot(d(i), u)); };
    cs.sort((p, q) => ang(p) - ang(q));
    for (let k = 0; k < 4; k++) out[4 * f + k] = cs[k];
  }
  return out;
})();

// ------------------------------------------------------------------ half-step grid (octree/transition.py)
/** GRID[3g + a]: half-step coordinate a of grid point g. */
export const GRID = Int8Array.from({ length: 81 }, (_, k) => {
  const g = (k / 3) | 0, a = k % 3;
  return a === 0 ? g % 3 : a === 1 ? ((g / 3) | 0) % 3 : (g / 9) | 0;
});
const gOf = (x, y, z) => x + 3 * y + 9 * z;

export const CORNER_G = Int8Array.from({ length: 8 }, (_, c) =>
  2 * gOf(CORNER_OFFSETS[3 * c], CORNER_OFFSETS[3 * c + 1], CORNER_OFFSETS[3 * c + 2]));
export const OPTIONAL_G = Int8Array.from(
  Array.from({ length: 27 }, (_, g) => g).filter((g) => {
    const ones = (GRID[3 * g] === 1) + (GRID[3 * g + 1] === 1) + (GRID[3 * g + 2] === 1);
    return ones === 1 || ones === 2;
  }));
export const SAMPLE_G = Int8Array.from([...CORNER_G, ...OPTIONAL_G]);
export const SAMPLE_HALF = Int8Array.from({ length: 78 }, (_, k) => GRID[3 * SAMPLE_G[(k / 3) | 0] + (k % 3)]);
if (SAMPLE_G.length !== N_PATTERN) throw new Error('transition.js: SAMPLE_G must have 26 points');

/** Sub-edges: the 12 full cube edges (table numbering), then every half edge on the cube surface. */
const [subStart, subEnd, subAxis, subLen] = (() => {
  const s = [], e = [], ax = [], ln = [];
  for (let k = 0; k < 12; k++) {
    s.push(CORNER_G[EDGE_CORNERS[2 * k]]); e.push(CORNER_G[EDGE_CORNERS[2 * k + 1]]);
    ax.push(EDGE_AXIS[k]); ln.push(2);
  }
  for (let g = 0; g < 27; g++) {
    const c = [GRID[3 * g], GRID[3 * g + 1], GRID[3 * g + 2]];
    for (let a = 0; a < 3; a++) {
      if (c[a] === 2) continue;
      const d = c.slice(); d[a] += 1;
      const others = [0, 1, 2].filter((o) => o !== a);
      if (!others.some((o) => c[o] === 0 || c[o] === 2)) continue;
      s.push(g); e.push(gOf(...d)); ax.push(a); ln.push(1);
    }
  }
  return [s, e, ax, ln].map((x) => Int8Array.from(x));
})();
export const SUB_START = subStart, SUB_END = subEnd, SUB_AXIS = subAxis, SUB_LEN = subLen;
export const N_SUB = SUB_START.length;
if (N_SUB !== 60) throw new Error('transition.js: expected 60 sub-edges');
export const GRID_V = N_SUB; // vertex id of grid point g is GRID_V + g
export const CENT_V = GRID_V + 27; // vertex id of the centroid of loop j is CENT_V + j

// A surface vertex of the constructive builder is a polygon edge, named by its sorted grid-point pair
// (a, b), a < b (construct.edge_vertex); here coded a * 27 + b, which sorts like the Python tuples.
const pairCode = (a, b) => (a < b ? a * 27 + b : b * 27 + a);
const SUB_OF_PAIR = (() => {
  const t = new Int16Array(27 * 27).fill(-1);
  for (let i = 0; i < N_SUB; i++) t[pairCode(SUB_START[i], SUB_END[i])] = i;
  return t;
})();

/** Cube-face planes containing local vertex v wherever it slides on its sub-edge, as a 6-bit mask
 *  (bit 2*axis + (coordinate == 2)); transition.py _planes (a frozenset there). */
const PLANES = (() => {
  const t = new Uint8Array(CENT_V);
  for (let v = 0; v < CENT_V; v++) {
    const ga = v < N_SUB ? SUB_START[v] : v - GRID_V, gb = v < N_SUB ? SUB_END[v] : v - GRID_V;
    let m = 0;
    for (let ax = 0; ax < 3; ax++) {
      const a = GRID[3 * ga + ax], b = GRID[3 * gb + ax];
      if (a === b && (a === 0 || a === 2)) m |= 1 << (2 * ax + (a === 2 ? 1 : 0));
    }
    t[v] = m;
  }
  return t;
})();

/** Per face: its 4 corner grid points (ccw from outside), its 4 border midpoints (k: between corner k
 *  and k+1) and its centre. */
const FACE_POINTS = (() => {
  const out = [];
  for (let f = 0; f < 6; f++) {
    const cs = [0, 1, 2, 3].map((k) => CORNER_G[FACE_CORNERS[4 * f + k]]);
    const mid = (p, q) => gOf(...[0, 1, 2].map((a) => (GRID[3 * p + a] + GRID[3 * q + a]) >> 1));
    const mids = [0, 1, 2, 3].map((k) => mid(cs[k], cs[(k + 1) % 4]));
    const centre = gOf(...[0, 1, 2].map((a) => (cs.reduce((s, c) => s + GRID[3 * c + a], 0) / 4) | 0));
    out.push({ cs, mids, centre });
  }
  return out;
})();

// ------------------------------------------------------------------ the constructive builder
/** transition._face_polygons: polygons (grid-point lists ccw from outside) of all 6 faces. */
function facePolygons(present) {
  const out = [];
  for (const { cs, mids, centre } of FACE_POINTS) {
    if (present[centre]) {
      for (const m of mids) {
        if (!present[m]) throw new TransitionError(`transition pattern: face centre ${centre} is sampled but its edge midpoint ${m} is not`);
      }
      for (let k = 0; k < 4; k++) out.push([cs[k], mids[k], centre, mids[(k + 3) % 4]]);
    } else {
      const poly = [];
      for (let k = 0; k < 4; k++) {
        poly.push(cs[k]);
        if (present[mids[k]]) poly.push(mids[k]);
      }
      out.push(poly);
    }
  }
  return out;
}

/** transition.polygon_connected: `label` with several cyclic runs is connected across the polygon iff
 *  it is the smallest label that forms several runs (the face-ambiguity rule on a quad). */
const RUNS = new Int32Array(256); // scratch: runs per label (reset after use)
function polygonConnected(labs, label) {
  const n = labs.length;
  let nRuns = 0;
  for (let k = 0; k < n; k++) if (labs[k] !== labs[(k + n - 1) % n]) { RUNS[labs[k]]++; nRuns++; }
  if (nRuns === 0) return false; // homogeneous: one run
  let min = 256;
  for (let k = 0; k < n; k++) if (RUNS[labs[k]] >= 2 && labs[k] < min) min = labs[k];
  const res = min !== 256 && label === min && RUNS[label] >= 2;
  for (let k = 0; k < n; k++) RUNS[labs[k]] = 0;
  return res;
}

/** construct.polygon_segments: directed segments [from, to] (pair codes), inside on the left. */
// `inside` of corner k is labs[k] === L (the dissection of label L).
const CK = new Int32Array(16), LEAVING = new Uint8Array(16);
function polygonSegments(corners, labs, L, segs) {
  const n = corners.length;
  let nIn = 0;
  for (let k = 0; k < n; k++) if (labs[k] === L) nIn++;
  if (nIn === 0 || nIn === n) return;
  let m = 0;
  for (let k = 0; k < n; k++) {
    const a = labs[k] === L;
    if (a !== (labs[(k + 1) % n] === L)) { CK[m] = k; LEAVING[m++] = a ? 1 : 0; }
  }
  const ck = CK, leaving = LEAVING, connected = m > 2 && polygonConnected(labs, L);
  const vert = (k) => pairCode(corners[k], corners[(k + 1) % n]);
  const step = m === 2 || connected ? 1 : m - 1;
  for (let i = 0; i < m; i++) {
    if (!leaving[i]) continue;
    const j = (i + step) % m;
    if (leaving[j]) throw new TransitionError('polygon_segments: crossings do not alternate');
    segs.push(vert(ck[i]), vert(ck[j]));
  }
}

/** construct.chain_loops: closed loops (pair codes), each from its smallest vertex, by start vertex. */
const NXT = new Int16Array(729).fill(-1), INC = new Int16Array(729).fill(-1), SEEN = new Uint8Array(729);
function chainLoops(segs) {
  try {
    const starts = [];
    for (let i = 0; i < segs.length; i += 2) {
      const a = segs[i], b = segs[i + 1];
      if (NXT[a] >= 0 || INC[b] >= 0) {
        throw new TransitionError(`surface vertex ${NXT[a] >= 0 ? a : b} used twice in one direction`);
      }
      NXT[a] = b; INC[b] = a;
      starts.push(a);
    }
    // as many starts as ends and none twice: the sets agree iff every start is also an end
    for (const a of starts) {
      if (INC[a] < 0) throw new TransitionError('open surface boundary: segments do not form closed loops');
    }
    starts.sort((p, q) => p - q);
    const loops = [];
    for (const s of starts) {
      if (SEEN[s]) continue;
      const loop = [s];
      SEEN[s] = 1;
      for (let v = NXT[s]; v !== s; v = NXT[v]) { loop.push(v); SEEN[v] = 1; }
      loops.push(loop);
    }
    return loops;
  } finally {
    for (let i = 0; i < segs.length; i++) { NXT[segs[i]] = -1; INC[segs[i]] = -1; SEEN[segs[i]] = 0; }
  }
}

/** transition.degenerate_through: grid point g if crossings v, w (pair codes) lie on a straight
 *  polygon side through g (a one-point run cut off), else -1. */
function degenerateThrough(v, w) {
  const v0 = (v / 27) | 0, v1 = v % 27, w0 = (w / 27) | 0, w1 = w % 27;
  const c0 = v0 === w0 || v0 === w1, c1 = v1 === w0 || v1 === w1; // v0 < v1, w0 < w1
  if (c0 === c1) return -1; // not exactly one common grid point
  const g = c0 ? v0 : v1;
  const x = v1 === g ? v0 : v1, y = w1 === g ? w0 : w1;
  for (let a = 0; a < 3; a++) if (GRID[3 * x + a] + GRID[3 * y + a] !== 2 * GRID[3 * g + a]) return -1;
  return g;
}

/** transition._loops_for: loops of dissection L as local vertex ids. */
function loopsFor(polys, polyLabs, L) {
  const segs = [];
  for (let i = 0; i < polys.length; i++) polygonSegments(polys[i], polyLabs[i], L, segs);
  const out = [];
  for (const lp of chainLoops(segs)) {
    if (lp.length < 3) continue;
    const ids = [];
    for (let k = 0; k < lp.length; k++) {
      const sub = SUB_OF_PAIR[lp[k]];
      if (sub < 0) throw new TransitionError(`surface vertex ${lp[k]} is not on a sub-edge`);
      ids.push(sub);
      const g = degenerateThrough(lp[k], lp[(k + 1) % lp.length]);
      if (g >= 0) ids.push(GRID_V + g);
    }
    out.push(ids);
  }
  return out;
}

/** transition._canon_loop: [key, key of the reversed loop] (rotation starting at the first minimum). */
function canonKeys(lp) {
  if (lp.length === 3) { // a triangle: the rotations packed into numbers (vertex ids < 256)
    const [a, b, c] = lp; // rotation from the first minimum, of (a, b, c) and of (c, b, a)
    const key = a <= b && a <= c ? (a << 16) | (b << 8) | c : b <= c ? (b << 16) | (c << 8) | a : (c << 16) | (a << 8) | b;
    const rkey = c <= b && c <= a ? (c << 16) | (b << 8) | a : b <= a ? (b << 16) | (a << 8) | c : (a << 16) | (c << 8) | b;
    return [key, rkey];
  }
  const canon = (x) => {
    let i = 0;
    for (let k = 1; k < x.length; k++) if (x[k] < x[i]) i = k;
    let key = '';
    for (let k = i; k < x.length; k++) key += String.fromCharCode(x[k]);
    for (let k = 0; k < i; k++) key += String.fromCharCode(x[k]);
    return key;
  };
  return [canon(lp), canon(lp.slice().reverse())];
}

/** transition._pair: [item, back, front, kind] per item, an item of L equal to the reversed item of M
 *  merged (front = M), unmatched items of a >= 3-label cell with front = UNDEFINED, kind 1. */
function pair(perLabel, labelsHere, dissect) {
  if (labelsHere.length === 2) return perLabel.get(dissect[0]).map((it) => [it, labelsHere[0], labelsHere[1], 0]);
  const avail = new Map();
  for (const L of dissect) {
    for (const it of perLabel.get(L)) {
      const key = canonKeys(it)[0];
      let a = avail.get(key);
      if (!a) avail.set(key, (a = []));
      a.push(L);
    }
  }
  const out = [];
  for (const L of dissect) {
    for (const it of perLabel.get(L)) {
      const [key, rkey] = canonKeys(it);
      const a = avail.get(key);
      const at = a ? a.indexOf(L) : -1;
      if (at < 0) continue; // consumed as the partner of an earlier label
      a.splice(at, 1);
      const partners = avail.get(rkey);
      if (partners && partners.length) out.push([it, L, partners.shift(), 0]);
      else out.push([it, L, UNDEFINED, 1]);
    }
  }
  return out;
}

/** transition._fan_root: index of the smallest loop vertex sharing no cube-face plane with any
 *  non-adjacent loop vertex, or -1. */
function fanRoot(loop) {
  const k = loop.length;
  if (k === 3) return 0;
  // candidates in ascending (vertex id, index) order, as Python's stable sort by vertex id
  let prevV = -1, prevI = -1;
  for (let n = 0; n < k; n++) {
    let r = -1;
    for (let i = 0; i < k; i++) {
      const v = loop[i];
      if ((v > prevV || (v === prevV && i > prevI)) && (r < 0 || v < loop[r])) r = i;
    }
    prevV = loop[r]; prevI = r;
    const pv = PLANES[loop[r]];
    let ok = true;
    for (let d = 2; d < k - 1; d++) if (pv & PLANES[loop[(r + d) % k]]) { ok = false; break; }
    if (ok) return r;
  }
  return -1;
}

const LABEL_SEEN = new Uint8Array(256); // scratch (all 0 between calls)

// shared by every topology without centroid fans (most): empty, read-only in spirit
const NO_CENTROIDS = Object.freeze([]), NO_CENTROID_START = new Int32Array(1), NO_VERTS = new Int16Array(0);

/** transition._build: the topology of one pattern (no memo). */
export function buildTopology(bytes, offset = 0) {
  if (!bytes || bytes.length < offset + N_PATTERN) {
    throw new TransitionError(`transition pattern needs ${N_PATTERN} bytes at offset ${offset}`);
  }
  const rankOfG = new Int16Array(27).fill(-1);
  const present = new Uint8Array(27);
  const seenLab = LABEL_SEEN;
  let maxLab = 0;
  let optional = false;
  for (let i = 0; i < N_PATTERN; i++) {
    const r = bytes[offset + i];
    if (!(r >= 0 && r <= 255 && r === (r | 0))) {
      LABEL_SEEN.fill(0);
      throw new TransitionError(`transition pattern: byte ${i} is ${r}, not 0..255`);
    }
    if (r === ABSENT) {
      if (i < 8) {
        LABEL_SEEN.fill(0);
        throw new TransitionError(`transition pattern: corner ${i} is absent (every corner is sampled)`);
      }
      continue;
    }
    const g = SAMPLE_G[i];
    rankOfG[g] = r; present[g] = 1; seenLab[r] = 1;
    if (r > maxLab) maxLab = r;
    if (i >= 8) optional = true;
  }
  const labelsHere = [];
  for (let r = 0; r <= maxLab; r++) if (seenLab[r]) { labelsHere.push(r); seenLab[r] = 0; }
  if (!optional) {
    throw new TransitionError('plain cells (only corner samples) use the Marching Cubes tables, not transition topology');
  }
  const dissect = labelsHere.length === 2 ? labelsHere.slice(0, 1) : labelsHere;
  const polys = facePolygons(present);
  const polyLabs = polys.map((poly) => poly.map((g) => rankOfG[g]));
  const perLabel = new Map();
  for (const L of dissect) perLabel.set(L, loopsFor(polys, polyLabs, L));
  const loops = pair(perLabel, labelsHere, dissect);
  const revs = loops.map(([lp]) => lp.slice().reverse());
  const roots = revs.map(fanRoot);
  const useRoots = roots.every((r) => r >= 0);

  // fan(j, out): triangles of loop j (normal out of its inside label) appended to `out` as vertex
  // triples: root fan, else centroid fan (centroid ids numbered in call order)
  const cents = [];
  const fan = (j, out) => {
    const lp = loops[j][0], rev = revs[j], k = lp.length;
    const r = useRoots || k === 3 ? roots[j] : -1;
    if (r >= 0) {
      const r0 = rev[r];
      for (let i = 1; i < k - 1; i++) out.push(r0, rev[(r + i) % k], rev[(r + i + 1) % k]);
      return;
    }
    const c = CENT_V + cents.length;
    cents.push(lp);
    for (let i = 0; i < k; i++) out.push(c, rev[i], rev[(i + 1) % k]);
  };
  const tris = [], back = [], front = [], kind = [];
  // identical loops of two labels: one triangulation, emitted once
  for (let j = 0; j < loops.length; j++) {
    const [, b, fr, kd] = loops[j];
    if (fr === UNDEFINED) continue;
    const t0 = tris.length;
    fan(j, tris);
    for (let t = t0; t < tris.length; t += 3) { back.push(b); front.push(fr); kind.push(kd); }
  }
  // the other loops of a >= 3-label cell: triangulate, then pair equal triangles (§2.2)
  if (loops.length && loops.some((x) => x[2] === UNDEFINED)) {
    const rest = new Map(dissect.map((L) => [L, []]));
    const flat = [];
    for (let j = 0; j < loops.length; j++) {
      const [, b, fr] = loops[j];
      if (fr !== UNDEFINED) continue;
      flat.length = 0;
      fan(j, flat);
      const items = rest.get(b);
      for (let t = 0; t < flat.length; t += 3) items.push([flat[t], flat[t + 1], flat[t + 2]]);
    }
    for (const [t, b, fr, kd] of pair(rest, labelsHere, dissect)) {
      tris.push(t[0], t[1], t[2]); back.push(b); front.push(fr); kind.push(kd);
    }
  }

  const used = new Uint8Array(N_SUB);
  for (const v of tris) if (v < N_SUB) used[v] = 1;
  let nCv = 0;
  for (const c of cents) { nCv += c.length; for (const v of c) if (v < N_SUB) used[v] = 1; }
  let nse = 0;
  for (let v = 0; v < N_SUB; v++) nse += used[v];
  // all arrays of one topology share one buffer
  const nt = back.length, nc = cents.length;
  const i16 = 3 * nt + 2 * nt + nse + nCv;
  const nStart = nc ? nc + 1 : 0;
  const buf = new ArrayBuffer(4 * nStart + 2 * i16 + nt);
  const centroidStart = new Int32Array(buf, 0, nStart);
  let o = 4 * nStart;
  const view16 = (n) => { const a = new Int16Array(buf, o, n); o += 2 * n; return a; };
  const triArr = view16(3 * nt), backArr = view16(nt), frontArr = view16(nt);
  const subedges = view16(nse), centroidVerts = view16(nCv);
  const kindArr = new Uint8Array(buf, o, nt);
  triArr.set(tris); backArr.set(back); frontArr.set(front); kindArr.set(kind);
  for (let v = 0, j = 0; v < N_SUB; v++) if (used[v]) subedges[j++] = v;
  for (let j = 0; j < nc; j++) {
    centroidVerts.set(cents[j], centroidStart[j]);
    centroidStart[j + 1] = centroidStart[j] + cents[j].length;
  }
  if (nc === 0) {
    return Object.freeze({ nTris: nt, tris: triArr, back: backArr, front: frontArr, kind: kindArr, subedges,
      nCentroids: 0, centroidOf: NO_CENTROIDS, centroidStart: NO_CENTROID_START, centroidVerts: NO_VERTS });
  }
  const centroidOf = Object.freeze(cents.map((_, j) => centroidVerts.subarray(centroidStart[j], centroidStart[j + 1])));
  return Object.freeze({
    nTris: nt,
    tris: triArr,
    back: backArr,
    front: frontArr,
    kind: kindArr,
    subedges,
    nCentroids: nc,
    centroidOf,
    centroidStart,
    centroidVerts,
  });
}

// ------------------------------------------------------------------ memo
// Open-addressing hash table keyed by the 26 pattern bytes packed into 7 little-endian int32 words
// (the last one holds 2 bytes); the words are stored per entry and compared on a hash match.
const KW = 7;
let mCap = 0, mMask = 0, mCount = 0;
let mSlots = new Int32Array(0); // entry index + 1, 0 = empty
let mHash = new Int32Array(0); // per entry: its hash
let mKeys = new Int32Array(0); // per entry: KW key words
let mTopo = []; // per entry: the topology

function memoInit(cap) {
  mCap = cap; mMask = cap - 1; mCount = 0;
  mSlots = new Int32Array(cap);
  mHash = new Int32Array(cap >> 1);
  mKeys = new Int32Array((cap >> 1) * KW);
  mTopo = [];
}
memoInit(1 << 12);

function memoGrow() {
  const oldHash = mHash, oldKeys = mKeys, oldTopo = mTopo, n = mCount;
  memoInit(mCap * 2);
  mKeys.set(oldKeys.subarray(0, n * KW));
  mHash.set(oldHash.subarray(0, n));
  mTopo = oldTopo;
  mCount = n;
  for (let e = 0; e < n; e++) {
    let s = mHash[e] & mMask;
    while (mSlots[s] !== 0) s = (s + 1) & mMask;
    mSlots[s] = e + 1;
  }
}

/** Memoised topology of the 26-byte pattern bytes[offset .. offset+26) (see the module header). */
export function patternTopology(bytes, offset = 0) {
  const b = bytes, o = offset;
  if (!b || !(o >= 0 && b.length >= o + N_PATTERN)) {
    throw new TransitionError(`transition pattern needs ${N_PATTERN} bytes at offset ${offset}`);
  }
  const w0 = b[o] | (b[o + 1] << 8) | (b[o + 2] << 16) | (b[o + 3] << 24);
  const w1 = b[o + 4] | (b[o + 5] << 8) | (b[o + 6] << 16) | (b[o + 7] << 24);
  const w2 = b[o + 8] | (b[o + 9] << 8) | (b[o + 10] << 16) | (b[o + 11] << 24);
  const w3 = b[o + 12] | (b[o + 13] << 8) | (b[o + 14] << 16) | (b[o + 15] << 24);
  const w4 = b[o + 16] | (b[o + 17] << 8) | (b[o + 18] << 16) | (b[o + 19] << 24);
  const w5 = b[o + 20] | (b[o + 21] << 8) | (b[o + 22] << 16) | (b[o + 23] << 24);
  const w6 = b[o + 24] | (b[o + 25] << 8);
  let h = Math.imul(w0 ^ 0x2545f491, 0x9e3779b1);
  h = Math.imul(h ^ (h >>> 15) ^ w1, 0x85ebca77);
  h = Math.imul(h ^ (h >>> 13) ^ w2, 0xc2b2ae3d);
  h = Math.imul(h ^ (h >>> 16) ^ w3, 0x27d4eb2f);
  h = Math.imul(h ^ (h >>> 15) ^ w4, 0x165667b1);
  h = Math.imul(h ^ (h >>> 13) ^ w5, 0x9e3779b1);
  h = Math.imul(h ^ (h >>> 16) ^ w6, 0x85ebca77);
  h ^= h >>> 15;
  let s = h & mMask;
  for (;;) {
    const e1 = mSlots[s];
    if (e1 === 0) break;
    const e = e1 - 1, k = e * KW;
    if (mHash[e] === h && mKeys[k] === w0 && mKeys[k + 1] === w1 && mKeys[k + 2] === w2 && mKeys[k + 3] === w3
        && mKeys[k + 4] === w4 && mKeys[k + 5] === w5 && mKeys[k + 6] === w6) return mTopo[e];
    s = (s + 1) & mMask;
  }
  const topo = buildTopology(bytes, offset); // throws on an invalid pattern (nothing memoised)
  const e = mCount++, k = e * KW;
  mHash[e] = h;
  mKeys[k] = w0; mKeys[k + 1] = w1; mKeys[k + 2] = w2; mKeys[k + 3] = w3; mKeys[k + 4] = w4; mKeys[k + 5] = w5; mKeys[k + 6] = w6;
  mTopo.push(topo);
  mSlots[s] = e + 1;
  if (2 * mCount >= mCap) memoGrow();
  return topo;
}

export function memoSize() { return mCount; }
export function clearMemo() { memoInit(1 << 12); }
