// Cross-language tests: the JavaScript transition-cell port (src/basinviz/web/src/transition.js) reproduces
// Python's basinviz.octree.transition.pattern_topology exactly (triangles and their order, vertex order,
// back/front/kind, sub-edges, centroid loops; rejects what Python rejects).
// Vectors (tests/js/make_transition_vectors.py): the committed tests/js/vectors/transition_patterns.* and,
// when set, $BASINVIZ_TRANSITION_VECTORS (a path without extension, written by tests/test_transition_js.py).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import { gunzipSync } from 'node:zlib';
import { createHash } from 'node:crypto';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as TR from '../../src/basinviz/web/src/transition.js';

const here = dirname(fileURLToPath(import.meta.url));
const sets = [join(here, 'vectors', 'transition_patterns')];
if (process.env.BASINVIZ_TRANSITION_VECTORS) sets.push(process.env.BASINVIZ_TRANSITION_VECTORS);

/** Parse a vector set: { meta, vectors: [{source, pattern, ok, tris, back, front, kind, subedges, cents}] }. */
function load(base) {
  const meta = JSON.parse(readFileSync(base + '.json', 'utf8'));
  const data = gunzipSync(readFileSync(base + '.bin.gz'));
  assert.equal(createHash('sha256').update(data).digest('hex'), meta.sha256, `${base}: data checksum`);
  assert.equal(data.subarray(0, 4).toString('latin1'), 'BVTP', `${base}: magic`);
  const dv = new DataView(data.buffer, data.byteOffset, data.byteLength);
  assert.equal(dv.getUint32(4, true), 1, `${base}: version`);
  const n = dv.getUint32(8, true);
  let o = 12;
  const take = (k, T = Uint8Array) => { const a = T.from(new T(data.buffer, data.byteOffset + o, k)); o += k; return a; };
  const vectors = [];
  for (let i = 0; i < n; i++) {
    const source = meta.sources[data[o++]];
    const pattern = take(26);
    const ok = data[o++] === 0;
    const v = { source, pattern, ok };
    if (ok) {
      const t = dv.getUint16(o, true); o += 2;
      v.tris = take(3 * t); v.back = take(t, Int8Array); v.front = take(t, Int8Array); v.kind = take(t);
      v.subedges = take(data[o++]);
      const c = data[o++];
      v.cents = [];
      for (let j = 0; j < c; j++) v.cents.push(take(data[o++]));
    }
    vectors.push(v);
  }
  assert.equal(o, data.length, `${base}: trailing bytes`);
  assert.equal(vectors.length, meta.count);
  return { meta, vectors };
}

const hex = (p) => Array.from(p, (x) => x.toString(16).padStart(2, '0')).join('');

/** First difference between JS topology and the Python vector, or null. */
function diff(topo, v) {
  const arr = (name, a, b) => {
    if (a.length !== b.length) return `${name}: length ${a.length} vs Python ${b.length} ([${a}] vs [${b}])`;
    for (let i = 0; i < b.length; i++) if (a[i] !== b[i]) return `${name}[${i}]: ${a[i]} vs Python ${b[i]} ([${a}] vs [${b}])`;
    return null;
  };
  if (topo.nTris !== v.back.length) return `nTris ${topo.nTris} vs Python ${v.back.length}`;
  const d = arr('tris', topo.tris, v.tris) || arr('back', topo.back, v.back) || arr('front', topo.front, v.front)
    || arr('kind', topo.kind, v.kind) || arr('subedges', topo.subedges, v.subedges);
  if (d) return d;
  if (topo.nCentroids !== v.cents.length || topo.centroidOf.length !== v.cents.length) {
    return `centroids: ${topo.nCentroids} vs Python ${v.cents.length}`;
  }
  for (let j = 0; j < v.cents.length; j++) {
    const e = arr(`centroidOf[${j}]`, topo.centroidOf[j], v.cents[j])
      || arr(`centroidVerts[${j}]`, topo.centroidVerts.subarray(topo.centroidStart[j], topo.centroidStart[j + 1]), v.cents[j]);
    if (e) return e;
  }
  return null;
}

/** Invariants of any topology, independent of Python (null or the first violation). */
function invariants(topo, pattern) {
  const ranks = new Set(Array.from(pattern).filter((r) => r !== TR.ABSENT));
  const nV = TR.CENT_V + topo.nCentroids;
  const used = new Set();
  for (let t = 0; t < topo.nTris; t++) {
    const [a, b, c] = topo.tris.subarray(3 * t, 3 * t + 3);
    if (a === b || b === c || a === c) return `triangle ${t} repeats a vertex`;
    for (const v of [a, b, c]) {
      if (v < 0 || v >= nV) return `triangle ${t}: vertex ${v} out of range`;
      if (v < TR.N_SUB) used.add(v);
    }
    if (!ranks.has(topo.back[t])) return `triangle ${t}: back ${topo.back[t]} is not a rank of the pattern`;
    if (topo.front[t] !== TR.UNDEFINED && !ranks.has(topo.front[t])) return `triangle ${t}: bad front`;
    if (topo.front[t] === topo.back[t]) return `triangle ${t}: front = back`;
    if ((topo.kind[t] === 1) !== (topo.front[t] === TR.UNDEFINED)) return `triangle ${t}: kind 1 iff front = -4`;
  }
  for (const c of topo.centroidOf) for (const v of c) if (v < TR.N_SUB) used.add(v);
  const se = [...used].sort((p, q) => p - q);
  if (se.join() !== Array.from(topo.subedges).join()) return 'subedges are not the sorted used sub-edges';
  // per label (inside = back as is, front flipped) the surface inside the cell is closed up to
  // segments in the cell's faces: every unbalanced directed edge joins two vertices of one cube face
  const planes = (v) => {
    if (v >= TR.CENT_V) return 0;
    const [ga, gb] = v < TR.N_SUB ? [TR.SUB_START[v], TR.SUB_END[v]] : [v - TR.GRID_V, v - TR.GRID_V];
    let m = 0;
    for (let a = 0; a < 3; a++) {
      const x = TR.GRID[3 * ga + a];
      if (x === TR.GRID[3 * gb + a] && x !== 1) m |= 1 << (2 * a + x / 2);
    }
    return m;
  };
  for (const L of ranks) {
    const net = new Map();
    const add = (a, b) => { net.set(a * 256 + b, (net.get(a * 256 + b) || 0) + 1); net.set(b * 256 + a, (net.get(b * 256 + a) || 0) - 1); };
    for (let t = 0; t < topo.nTris; t++) {
      const [a, b, c] = topo.tris.subarray(3 * t, 3 * t + 3);
      if (topo.back[t] === L) { add(a, b); add(b, c); add(c, a); }
      if (topo.front[t] === L) { add(a, c); add(c, b); add(b, a); }
    }
    for (const [k, n] of net) {
      const a = Math.floor(k / 256), b = k % 256;
      if (n !== 0 && !(planes(a) & planes(b))) return `label ${L}: open edge ${a}-${b} inside the cell`;
    }
  }
  return null;
}

for (const base of sets) {
  if (!existsSync(base + '.json')) {
    test(`transition vectors ${base}`, () => assert.fail(`missing vector set ${base}.json (run tests/js/make_transition_vectors.py)`));
    continue;
  }
  const { meta, vectors } = load(base);
  const label = base.split('/').pop();

  test(`transition constants ${label} match Python`, () => {
    for (const [k, val] of Object.entries(meta.constants)) {
      assert.ok(k in TR, `transition.js exports ${k}`);
      if (Array.isArray(val)) assert.deepEqual(Array.from(TR[k]), val, k);
      else assert.equal(TR[k], val, k);
    }
  });

  test(`transition vectors ${label} (${meta.count} patterns: ${JSON.stringify(meta.per_source)})`, () => {
    const bad = [];
    const seen = Object.fromEntries(meta.sources.map((s) => [s, 0]));
    for (const v of vectors) {
      seen[v.source] = (seen[v.source] || 0) + 1;
      let topo = null, err = null;
      try { topo = TR.buildTopology(v.pattern); } catch (e) { err = e; }
      let why = null;
      if (!v.ok) {
        if (!err) why = 'Python rejects the pattern, JS built a topology';
        else if (!(err instanceof TR.TransitionError)) why = `JS threw ${err}, not a TransitionError`;
      } else if (err) why = `JS threw: ${err.message}`;
      else why = diff(topo, v) || invariants(topo, v.pattern);
      // the memoised path (cold then hot) gives the same result, the hot one the very same object
      if (!why && v.ok) {
        const m1 = TR.patternTopology(v.pattern), m2 = TR.patternTopology(Uint8Array.from(v.pattern));
        why = diff(m1, v) || (m1 === m2 ? null : 'memo miss on a repeated pattern');
      } else if (!why) {
        assert.throws(() => TR.patternTopology(v.pattern), TR.TransitionError);
      }
      if (why) bad.push(`${v.source} ${hex(v.pattern)}: ${why}`);
    }
    assert.deepEqual(seen, meta.per_source);
    assert.equal(bad.length, 0, `${bad.length}/${vectors.length} patterns differ:\n${bad.slice(0, 10).join('\n')}`);
  });
}

test('memo: offsets into a larger buffer, many entries (growth), same objects on re-query', () => {
  const { vectors } = load(sets[0]);
  const ok = vectors.filter((v) => v.ok);
  TR.clearMemo();
  const buf = new Uint8Array(3 + 26 * ok.length);
  ok.forEach((v, i) => buf.set(v.pattern, 3 + 26 * i));
  const first = ok.map((_, i) => TR.patternTopology(buf, 3 + 26 * i));
  assert.equal(TR.memoSize(), ok.length);
  ok.forEach((v, i) => {
    assert.equal(TR.patternTopology(v.pattern), first[i]);
    assert.equal(diff(first[i], v), null);
  });
  assert.equal(TR.memoSize(), ok.length);
});

test('bad input: short pattern, absent corner, plain cell throw TransitionError', () => {
  const plain = new Uint8Array(26).fill(255);
  plain.set([0, 1, 0, 1, 0, 1, 0, 1]);
  assert.throws(() => TR.patternTopology(plain), /plain cells/);
  assert.throws(() => TR.patternTopology(new Uint8Array(25)), /26 bytes/);
  assert.throws(() => TR.patternTopology(new Uint8Array(26), 1), /26 bytes/);
  const noCorner = plain.slice();
  noCorner[3] = 255; noCorner[10] = 0;
  assert.throws(() => TR.patternTopology(noCorner), /corner 3 is absent/);
  const before = TR.memoSize();
  assert.throws(() => TR.patternTopology(plain), TR.TransitionError);
  assert.equal(TR.memoSize(), before, 'nothing memoised for a rejected pattern');
});
