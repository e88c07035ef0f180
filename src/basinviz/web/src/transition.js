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
//   topo = {                      // frozen and shared (between calls and, for empty centroid arrays and
//                                 // back/front/kind holding one value, between topologies): never
//                                 // modify the arrays; they are views into shared slabs (.buffer is
//                                 // not the topology's own)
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
// The build runs on preallocated typed scratch (module-level, overwritten per call): flat vertex
// stores with start/length per item instead of arrays of arrays, so every function sees one shape.
const FP_CS = new Int8Array(24), FP_MID = new Int8Array(24), FP_C = new Int8Array(6);
for (let f = 0; f < 6; f++) {
  const { cs, mids, centre } = FACE_POINTS[f];
  for (let k = 0; k < 4; k++) { FP_CS[4 * f + k] = cs[k]; FP_MID[4 * f + k] = mids[k]; }
  FP_C[f] = centre;
}

const RANK = new Int16Array(27), PRESENT = new Uint8Array(27);
// face polygons: grid points PG / their label ranks PL, polygon p is [PS[p], PS[p+1])
const PG = new Int16Array(256), PL = new Int16Array(256), PS = new Int32Array(33);
let nPoly = 0;

function fail(msg) { throw new TransitionError(msg); }

/** transition._face_polygons: polygons (grid-point lists ccw from outside) of all 6 faces -> PG/PL/PS. */
function facePolygons() {
  let p = 0, o = 0;
  for (let f = 0; f < 6; f++) {
    const centre = FP_C[f], b = 4 * f;
    if (PRESENT[centre]) {
      for (let k = 0; k < 4; k++) {
        const m = FP_MID[b + k];
        if (!PRESENT[m]) fail(`transition pattern: face centre ${centre} is sampled but its edge midpoint ${m} is not`);
      }
      for (let k = 0; k < 4; k++) {
        PS[p++] = o;
        PG[o++] = FP_CS[b + k]; PG[o++] = FP_MID[b + k]; PG[o++] = centre; PG[o++] = FP_MID[b + ((k + 3) & 3)];
      }
    } else {
      PS[p++] = o;
      for (let k = 0; k < 4; k++) {
        PG[o++] = FP_CS[b + k];
        const m = FP_MID[b + k];
        if (PRESENT[m]) PG[o++] = m;
      }
    }
  }
  PS[p] = o;
  nPoly = p;
  for (let i = 0; i < o; i++) PL[i] = RANK[PG[i]];
}

/** transition.polygon_connected: `label` with several cyclic runs is connected across the polygon iff
 *  it is the smallest label that forms several runs (the face-ambiguity rule on a quad). */
const RUNS = new Int32Array(256); // scratch: runs per label (reset after use)
function polygonConnected(s, n, label) {
  let nRuns = 0;
  for (let k = 0; k < n; k++) if (PL[s + k] !== PL[s + ((k + n - 1) % n)]) { RUNS[PL[s + k]]++; nRuns++; }
  if (nRuns === 0) return false; // homogeneous: one run
  let min = 256;
  for (let k = 0; k < n; k++) { const x = PL[s + k]; if (RUNS[x] >= 2 && x < min) min = x; }
  const res = min !== 256 && label === min && RUNS[label] >= 2;
  for (let k = 0; k < n; k++) RUNS[PL[s + k]] = 0;
  return res;
}

/** construct.polygon_segments: directed segments [from, to] (pair codes) of polygon p, inside on the
 *  left, appended to SEG; returns the new segment word count. Inside of corner k is its label === L. */
const CK = new Int32Array(16), LEAVING = new Uint8Array(16);
const SEG = new Int16Array(1024);
function polygonSegments(p, L, nSeg) {
  const s = PS[p], n = PS[p + 1] - s;
  let nIn = 0;
  for (let k = 0; k < n; k++) if (PL[s + k] === L) nIn++;
  if (nIn === 0 || nIn === n) return nSeg;
  let m = 0;
  for (let k = 0; k < n; k++) {
    const a = PL[s + k] === L;
    if (a !== (PL[s + ((k + 1) % n)] === L)) { CK[m] = k; LEAVING[m++] = a ? 1 : 0; }
  }
  const connected = m > 2 && polygonConnected(s, n, L);
  const step = m === 2 || connected ? 1 : m - 1;
  for (let i = 0; i < m; i++) {
    if (!LEAVING[i]) continue;
    const j = (i + step) % m;
    if (LEAVING[j]) fail('polygon_segments: crossings do not alternate');
    const ki = CK[i], kj = CK[j];
    SEG[nSeg++] = pairCode(PG[s + ki], PG[s + ((ki + 1) % n)]);
    SEG[nSeg++] = pairCode(PG[s + kj], PG[s + ((kj + 1) % n)]);
  }
  return nSeg;
}

/** construct.chain_loops over SEG[0, nSeg): closed loops (pair codes), each from its smallest vertex,
 *  by start vertex, into CLV with loop c in [CLS[c], CLS[c+1]); returns the loop count. */
const NXT = new Int16Array(729).fill(-1), INC = new Int16Array(729).fill(-1), SEEN = new Uint8Array(729);
const STARTS = new Int16Array(512), CLV = new Int16Array(512), CLS = new Int32Array(513);
function chainLoops(nSeg) {
  try {
    let ns = 0;
    for (let i = 0; i < nSeg; i += 2) {
      const a = SEG[i], b = SEG[i + 1];
      if (NXT[a] >= 0 || INC[b] >= 0) fail(`surface vertex ${NXT[a] >= 0 ? a : b} used twice in one direction`);
      NXT[a] = b; INC[b] = a;
      STARTS[ns++] = a;
    }
    // as many starts as ends and none twice: the sets agree iff every start is also an end
    for (let i = 0; i < ns; i++) {
      if (INC[STARTS[i]] < 0) fail('open surface boundary: segments do not form closed loops');
    }
    STARTS.subarray(0, ns).sort();
    let nl = 0, o = 0;
    for (let i = 0; i < ns; i++) {
      const s = STARTS[i];
      if (SEEN[s]) continue;
      CLS[nl++] = o;
      CLV[o++] = s; SEEN[s] = 1;
      for (let v = NXT[s]; v !== s; v = NXT[v]) { CLV[o++] = v; SEEN[v] = 1; }
    }
    CLS[nl] = o;
    return nl;
  } finally {
    for (let i = 0; i < nSeg; i++) { const v = SEG[i]; NXT[v] = -1; INC[v] = -1; SEEN[v] = 0; }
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

// An item store (loops, then triangles): vertices V, item i is V[S[i] .. S[i]+N[i]), label B[i].
const MAXV = 16384, MAXI = 4096;
function store() {
  return { V: new Int16Array(MAXV), S: new Int32Array(MAXI), N: new Int32Array(MAXI), B: new Int16Array(MAXI),
    KH: new Int32Array(MAXI), RH: new Int32Array(MAXI), KF: new Int32Array(MAXI), RF: new Int32Array(MAXI),
    used: new Uint8Array(MAXI), n: 0, nv: 0 };
}
const LOOPS = store(), TRIS = store();

/** transition._loops_for: loops of dissection L as local vertex ids, appended to LOOPS. */
function loopsFor(L) {
  let nSeg = 0;
  for (let p = 0; p < nPoly; p++) nSeg = polygonSegments(p, L, nSeg);
  const nl = chainLoops(nSeg);
  const st = LOOPS, V = st.V;
  for (let c = 0; c < nl; c++) {
    const s = CLS[c], n = CLS[c + 1] - s;
    if (n < 3) continue;
    if (st.n >= MAXI || st.nv + 2 * n > MAXV) throw new Error('transition.js: loop store overflow');
    const i = st.n++, o0 = st.nv;
    let o = o0;
    for (let k = 0; k < n; k++) {
      const pc = CLV[s + k];
      const sub = SUB_OF_PAIR[pc];
      if (sub < 0) fail(`surface vertex ${pc} is not on a sub-edge`);
      V[o++] = sub;
      const g = degenerateThrough(pc, CLV[s + ((k + 1) % n)]);
      if (g >= 0) V[o++] = GRID_V + g;
    }
    st.S[i] = o0; st.N[i] = o - o0; st.B[i] = L; st.nv = o;
  }
}

/** transition._canon_loop for every item of a store: KF / RF the start of the rotation from the first
 *  minimum of the item / of the reversed item (an index into the reversed item), KH / RH their hashes. */
function canonAll(st) {
  const V = st.V;
  for (let i = 0; i < st.n; i++) {
    const s = st.S[i], n = st.N[i];
    let f = 0, l = 0;
    for (let k = 1; k < n; k++) { const x = V[s + k]; if (x < V[s + f]) f = k; if (x <= V[s + l]) l = k; }
    const r = n - 1 - l; // first minimum of the reversed item
    let hk = n, hr = n;
    for (let k = 0; k < n; k++) {
      hk = Math.imul(hk ^ V[s + ((f + k) % n)], 0x9e3779b1) ^ (hk >>> 15);
      hr = Math.imul(hr ^ V[s + n - 1 - ((r + k) % n)], 0x9e3779b1) ^ (hr >>> 15);
    }
    st.KF[i] = f; st.RF[i] = r; st.KH[i] = hk; st.RH[i] = hr; st.used[i] = 0;
  }
}

/** key(i) === key(j) (rev false) or reversed key(i) === key(j) (rev true). */
function keyEq(st, i, j, rev) {
  const n = st.N[i];
  if (st.N[j] !== n || (rev ? st.RH[i] : st.KH[i]) !== st.KH[j]) return false;
  const V = st.V, si = st.S[i], sj = st.S[j], fj = st.KF[j];
  if (rev) {
    const r = st.RF[i];
    for (let k = 0; k < n; k++) if (V[si + n - 1 - ((r + k) % n)] !== V[sj + ((fj + k) % n)]) return false;
  } else {
    const f = st.KF[i];
    for (let k = 0; k < n; k++) if (V[si + ((f + k) % n)] !== V[sj + ((fj + k) % n)]) return false;
  }
  return true;
}

/** transition._pair over a store whose items are grouped by label in dissection order: per item (in
 *  order) an item of L equal to the reversed item of M merged (front = M), unmatched items with front
 *  = UNDEFINED, kind 1. Writes PAIR_ITEM/PAIR_BACK/PAIR_FRONT/PAIR_KIND from `at`; returns the end. */
const PAIR_ITEM = new Int32Array(MAXI), PAIR_BACK = new Int16Array(MAXI), PAIR_FRONT = new Int16Array(MAXI);
const PAIR_KIND = new Uint8Array(MAXI);
function pairStore(st, at) {
  canonAll(st);
  const n = st.n, used = st.used, B = st.B;
  for (let i = 0; i < n; i++) {
    // avail[key].indexOf(L): the first unconsumed item with this key and label
    let j = -1;
    for (let q = 0; q < n; q++) if (!used[q] && B[q] === B[i] && keyEq(st, q, i, false)) { j = q; break; }
    if (j < 0) continue; // consumed as the partner of an earlier label
    used[j] = 1;
    let m = -1; // avail[rkey].shift(): the first unconsumed item equal to the reversed item
    for (let q = 0; q < n; q++) if (!used[q] && keyEq(st, i, q, true)) { m = q; break; }
    PAIR_ITEM[at] = i; PAIR_BACK[at] = B[i];
    if (m >= 0) { used[m] = 1; PAIR_FRONT[at] = B[m]; PAIR_KIND[at] = 0; } else { PAIR_FRONT[at] = UNDEFINED; PAIR_KIND[at] = 1; }
    at++;
  }
  return at;
}

/** transition._fan_root: index of the smallest loop vertex sharing no cube-face plane with any
 *  non-adjacent loop vertex, or -1 (the loop is REV[s .. s+k)). */
const REV = new Int16Array(MAXV), REV_S = new Int32Array(MAXI), ROOT = new Int32Array(MAXI);
function fanRoot(s, k) {
  if (k === 3) return 0;
  // candidates in ascending (vertex id, index) order, as Python's stable sort by vertex id
  let prevV = -1, prevI = -1;
  for (let n = 0; n < k; n++) {
    let r = -1;
    for (let i = 0; i < k; i++) {
      const v = REV[s + i];
      if ((v > prevV || (v === prevV && i > prevI)) && (r < 0 || v < REV[s + r])) r = i;
    }
    prevV = REV[s + r]; prevI = r;
    const pv = PLANES[REV[s + r]];
    let ok = true;
    for (let d = 2; d < k - 1; d++) if (pv & PLANES[REV[s + ((r + d) % k)]]) { ok = false; break; }
    if (ok) return r;
  }
  return -1;
}

const LABEL_SEEN = new Uint8Array(256); // scratch (all 0 between calls)
const LABELS = new Int16Array(256);
// output triangles (OT, 3 per triangle) with their back/front/kind; T2 the §2.2 triangles with labels
const MAXT = 16384;
const OT = new Int16Array(3 * MAXT), OB = new Int16Array(MAXT), OF = new Int16Array(MAXT), OK = new Uint8Array(MAXT);
const T2 = new Int16Array(3 * MAXT), T2B = new Int16Array(MAXT);
const CENT = new Int32Array(MAXI); // loop item (in LOOPS) per centroid, in numbering order
let nCent = 0, useRoots = true;

/** fan(j): triangles of paired loop j (normal out of its inside label) written to out[3t ..) as
 *  vertex triples: root fan, else centroid fan (centroid ids numbered in call order); returns t. */
function fan(j, out, t) {
  const it = PAIR_ITEM[j], k = LOOPS.N[it], s = REV_S[j];
  if (t + k > MAXT) throw new Error('transition.js: triangle store overflow');
  const r = useRoots || k === 3 ? ROOT[j] : -1;
  let o = 3 * t;
  if (r >= 0) {
    const r0 = REV[s + r];
    for (let i = 1; i < k - 1; i++) { out[o++] = r0; out[o++] = REV[s + ((r + i) % k)]; out[o++] = REV[s + ((r + i + 1) % k)]; }
    return t + k - 2;
  }
  const c = CENT_V + nCent;
  CENT[nCent++] = it;
  for (let i = 0; i < k; i++) { out[o++] = c; out[o++] = REV[s + i]; out[o++] = REV[s + ((i + 1) % k)]; }
  return t + k;
}

// shared by every topology without centroid fans (most): empty, read-only in spirit
const NO_CENTROID_START = new Int32Array(1), NO_VERTS = new Int16Array(0);
// empty, but with the elements kind (and so, frozen, the map) of the arrays of views built below
const NO_CENTROIDS = (() => { const a = [NO_VERTS]; a.pop(); return Object.freeze(a); })();
const USED_SUB = new Uint8Array(N_SUB);

// The arrays of a topology are views into a shared slab (one ArrayBuffer per SLAB bytes of topologies,
// not one per topology: fewer objects and external allocations to retain and collect).
const SLAB = 1 << 16;
let slab = new ArrayBuffer(SLAB), slabPos = SLAB; // full: the first allocation takes the refill path
const SLAB_AT = [null, 0]; // scratch return of slabAlloc: [buffer, byte offset]
function slabAlloc(nBytes) {
  if (nBytes > SLAB >> 3) { SLAB_AT[0] = new ArrayBuffer(nBytes); SLAB_AT[1] = 0; return SLAB_AT; }
  if (slabPos + nBytes > SLAB) { slab = new ArrayBuffer(SLAB); slabPos = 0; }
  SLAB_AT[0] = slab; SLAB_AT[1] = slabPos;
  slabPos = (slabPos + nBytes + 3) & ~3; // the next topology's Int32Array starts 4-aligned
  return SLAB_AT;
}

function makeTopology(nt, nc, cStart, cVerts, cOf, tris, back, front, kind, subedges) {
  return Object.freeze({ nTris: nt, tris, back, front, kind, subedges,
    nCentroids: nc, centroidOf: cOf, centroidStart: cStart, centroidVerts: cVerts });
}

/** transition.build_topology: the topology of one pattern (no memo). */
export function buildTopology(bytes, offset = 0) {
  if (!bytes || bytes.length < offset + N_PATTERN) {
    throw new TransitionError(`transition pattern needs ${N_PATTERN} bytes at offset ${offset}`);
  }
  RANK.fill(-1); PRESENT.fill(0);
  const seenLab = LABEL_SEEN;
  let maxLab = 0;
  let optional = false;
  for (let i = 0; i < N_PATTERN; i++) {
    const r = bytes[offset + i];
    if (!(r >= 0 && r <= 255 && r === (r | 0))) {
      seenLab.fill(0);
      throw new TransitionError(`transition pattern: byte ${i} is ${r}, not 0..255`);
    }
    if (r === ABSENT) {
      if (i < 8) {
        seenLab.fill(0);
        throw new TransitionError(`transition pattern: corner ${i} is absent (every corner is sampled)`);
      }
      continue;
    }
    const g = SAMPLE_G[i];
    RANK[g] = r; PRESENT[g] = 1; seenLab[r] = 1;
    if (r > maxLab) maxLab = r;
    if (i >= 8) optional = true;
  }
  let nLab = 0;
  for (let r = 0; r <= maxLab; r++) if (seenLab[r]) { LABELS[nLab++] = r; seenLab[r] = 0; }
  if (!optional) {
    throw new TransitionError('plain cells (only corner samples) use the Marching Cubes tables, not transition topology');
  }
  const nDis = nLab === 2 ? 1 : nLab; // the dissected labels: LABELS[0, nDis)
  facePolygons();
  LOOPS.n = 0; LOOPS.nv = 0;
  for (let d = 0; d < nDis; d++) loopsFor(LABELS[d]);
  let nPair;
  if (nLab === 2) {
    nPair = LOOPS.n;
    for (let i = 0; i < nPair; i++) { PAIR_ITEM[i] = i; PAIR_BACK[i] = LABELS[0]; PAIR_FRONT[i] = LABELS[1]; PAIR_KIND[i] = 0; }
  } else {
    nPair = pairStore(LOOPS, 0);
  }
  // reversed loops and their fan roots
  useRoots = true;
  let anyUndef = false;
  for (let j = 0, o = 0; j < nPair; j++) {
    const it = PAIR_ITEM[j], s = LOOPS.S[it], k = LOOPS.N[it];
    REV_S[j] = o;
    for (let i = 0; i < k; i++) REV[o + i] = LOOPS.V[s + k - 1 - i];
    const r = fanRoot(o, k);
    ROOT[j] = r;
    if (r < 0) useRoots = false;
    if (PAIR_FRONT[j] === UNDEFINED) anyUndef = true;
    o += k;
  }
  nCent = 0;
  let nt = 0;
  // identical loops of two labels: one triangulation, emitted once
  for (let j = 0; j < nPair; j++) {
    const fr = PAIR_FRONT[j];
    if (fr === UNDEFINED) continue;
    const t0 = nt;
    nt = fan(j, OT, nt);
    const b = PAIR_BACK[j], kd = PAIR_KIND[j];
    for (let t = t0; t < nt; t++) { OB[t] = b; OF[t] = fr; OK[t] = kd; }
  }
  // the other loops of a >= 3-label cell: triangulate, then pair equal triangles (§2.2)
  if (anyUndef) {
    let n2 = 0;
    for (let j = 0; j < nPair; j++) {
      if (PAIR_FRONT[j] !== UNDEFINED) continue;
      const t0 = n2;
      n2 = fan(j, T2, n2);
      const b = PAIR_BACK[j];
      for (let t = t0; t < n2; t++) T2B[t] = b;
    }
    // the triangles as items grouped by label in dissection order (stable)
    const st = TRIS, V = st.V;
    if (n2 > MAXI) throw new Error('transition.js: triangle item overflow');
    st.n = 0; st.nv = 0;
    for (let d = 0; d < nDis; d++) {
      const L = LABELS[d];
      for (let t = 0; t < n2; t++) {
        if (T2B[t] !== L) continue;
        const i = st.n++, o = st.nv;
        V[o] = T2[3 * t]; V[o + 1] = T2[3 * t + 1]; V[o + 2] = T2[3 * t + 2];
        st.S[i] = o; st.N[i] = 3; st.B[i] = L; st.nv = o + 3;
      }
    }
    const np = pairStore(st, 0);
    if (nt + np > MAXT) throw new Error('transition.js: triangle store overflow');
    for (let q = 0; q < np; q++) {
      const o = st.S[PAIR_ITEM[q]], t = nt++;
      OT[3 * t] = V[o]; OT[3 * t + 1] = V[o + 1]; OT[3 * t + 2] = V[o + 2];
      OB[t] = PAIR_BACK[q]; OF[t] = PAIR_FRONT[q]; OK[t] = PAIR_KIND[q];
    }
  }

  const used = USED_SUB;
  used.fill(0);
  for (let i = 0; i < 3 * nt; i++) { const v = OT[i]; if (v < N_SUB) used[v] = 1; }
  let nCv = 0;
  const nc = nCent;
  for (let j = 0; j < nc; j++) {
    const it = CENT[j], s = LOOPS.S[it], k = LOOPS.N[it];
    nCv += k;
    for (let i = 0; i < k; i++) { const v = LOOPS.V[s + i]; if (v < N_SUB) used[v] = 1; }
  }
  let nse = 0;
  for (let v = 0; v < N_SUB; v++) nse += used[v];
  // all arrays of one topology are views of one slab range
  // back / front / kind that hold one value (all of them in a 2-label cell) are shared constant views
  const bU = uniform16(OB, nt), fU = uniform16(OF, nt), kU = uniform8(OK, nt);
  const i16 = 3 * nt + (bU ? 0 : nt) + (fU ? 0 : nt) + nse + nCv;
  const nStart = nc ? nc + 1 : 0;
  slabAlloc(4 * nStart + 2 * i16 + (kU ? 0 : nt) + (nc ? 3 : 0));
  const buf = SLAB_AT[0];
  let o = SLAB_AT[1];
  const triArr = new Int16Array(buf, o, 3 * nt); o += 6 * nt;
  const subedges = new Int16Array(buf, o, nse); o += 2 * nse;
  let backArr = NO_VERTS, frontArr = NO_VERTS;
  if (bU) backArr = const16(OB[0], nt);
  else { backArr = new Int16Array(buf, o, nt); o += 2 * nt; backArr.set(OB.subarray(0, nt)); }
  if (fU) frontArr = const16(OF[0], nt);
  else { frontArr = new Int16Array(buf, o, nt); o += 2 * nt; frontArr.set(OF.subarray(0, nt)); }
  triArr.set(OT.subarray(0, 3 * nt));
  for (let v = 0, j = 0; v < N_SUB; v++) if (used[v]) subedges[j++] = v;
  if (nc === 0) {
    const kindArr = kU ? const8(OK[0], nt) : new Uint8Array(buf, o, nt);
    if (!kU) kindArr.set(OK.subarray(0, nt));
    return makeTopology(nt, 0, NO_CENTROID_START, NO_VERTS, NO_CENTROIDS, triArr, backArr, frontArr, kindArr, subedges);
  }
  const centroidVerts = new Int16Array(buf, o, nCv); o += 2 * nCv;
  const kindArr = kU ? const8(OK[0], nt) : new Uint8Array(buf, o, nt);
  if (!kU) { kindArr.set(OK.subarray(0, nt)); o += nt; }
  o = (o + 3) & ~3;
  const centroidStart = new Int32Array(buf, o, nStart); // slabAlloc reserved 3 bytes of alignment
  for (let j = 0; j < nc; j++) {
    const it = CENT[j], s = LOOPS.S[it], k = LOOPS.N[it];
    centroidVerts.set(LOOPS.V.subarray(s, s + k), centroidStart[j]);
    centroidStart[j + 1] = centroidStart[j] + k;
  }
  const cOf = [];
  for (let j = 0; j < nc; j++) cOf.push(centroidVerts.subarray(centroidStart[j], centroidStart[j + 1]));
  return makeTopology(nt, nc, centroidStart, centroidVerts, Object.freeze(cOf), triArr, backArr, frontArr, kindArr, subedges);
}

function uniform16(a, n) { for (let i = 1; i < n; i++) if (a[i] !== a[0]) return false; return n > 0; }
function uniform8(a, n) { for (let i = 1; i < n; i++) if (a[i] !== a[0]) return false; return n > 0; }
// constant views by (value, length), created once: shared read-only arrays like the empty ones
const CONST16 = new Map(), CONST8 = new Map();
function const16(v, n) {
  const key = (v + 8) * 65536 + n;
  let a = CONST16.get(key);
  if (a === undefined) { a = new Int16Array(n).fill(v); CONST16.set(key, a); }
  return a;
}
function const8(v, n) {
  const key = v * 65536 + n;
  let a = CONST8.get(key);
  if (a === undefined) { a = new Uint8Array(n).fill(v); CONST8.set(key, a); }
  return a;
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

const WARM_ROUNDS = 3;
// Feedback warm-up at load: a few patterns that take the rare paths (>= 3 labels with merged and
// UNDEFINED fronts, with and without centroid fans, degenerate grid vertices, a new slab), built once in the
// interpreter so the first optimised build has type feedback everywhere (fewer soft deopts and
// TurboFan recompiles on a fresh page), through a tiny memo that has to grow. Results are
// discarded: the memo is cleared afterwards.
// (Rounds: V8 allocates a function's feedback vector only after its first few calls.)
{
  const hexes = ['0101010102020100ffffffffffffffffffffffffff0201010102', '00010101010001000201ff000102ff00ff00ffff01ff00ff01ff',
    '04010300000004000003ffffff01ff00ffff01ffff02ffff03ff', '0001000100010001ff01ffffffffffffffffffffffffffffffff',
    '0101010202010102ffffff0200ffff00ffff02ff02ffffffffff'];
  const p = new Uint8Array(N_PATTERN * hexes.length);
  for (let i = 0; i < p.length; i++) p[i] = parseInt(hexes[(i / N_PATTERN) | 0].slice(2 * (i % N_PATTERN), 2 * (i % N_PATTERN) + 2), 16);
  for (let round = 0; round < WARM_ROUNDS; round++) {
    memoInit(4);
    for (let j = 0; j < hexes.length; j++) patternTopology(p, N_PATTERN * j);
  }
  memoInit(1 << 12);
}

export function memoSize() { return mCount; }
export function clearMemo() { memoInit(1 << 12); }
