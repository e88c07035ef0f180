// The page's honest-status rule (web/src/status.js) against the Python rule's threshold and wording
// (basinviz.classify.status): more than 1 % unresolved warns, naming the cause and the settings.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { unresolvedNotice, WARN_FRACTION } from '../../src/basinviz/web/src/status.js';

test('no notice at or below 1 % unresolved', () => {
  assert.equal(WARN_FRACTION, 0.01);
  assert.equal(unresolvedNotice({ fractions: { '0': 0.99, '-2': 0.01 }, kind: 'map', attractors: 1 }), null);
  assert.equal(unresolvedNotice({ fractions: { '0': 1 }, kind: 'flow', attractors: 1 }), null);
  assert.equal(unresolvedNotice({ fractions: undefined, kind: 'flow', attractors: null }), null);
});

test('a flow with attractors: slow convergence, max_iter / check_every / dt with the values typed in', () => {
  const n = unresolvedNotice({ fractions: { '0': 0.6, '-2': 0.4 }, kind: 'flow', attractors: 2,
    classifier: { max_iter: 3000 } });
  assert.equal(n.short, '40.0 % unresolved');
  assert.match(n.text, /^40\.0 % of the domain is unresolved \(label -2, drawn white\): its orbits settled on no attractor within max_iter samples\./);
  assert.match(n.text, /Likely cause: slowly converging orbits/);
  assert.match(n.text, /Raise max_iter \(now 3000\), or check_every \(now the system's default\), or dt \(now the system's default; a longer sample\)/);
});

test('a map without any attractor: says none was found, no dt', () => {
  const n = unresolvedNotice({ fractions: { '-2': 0.0105, '-1': 0.9895 }, kind: 'map', attractors: 0 });
  assert.equal(n.short, '1.1 % unresolved');
  assert.match(n.text, /No attractor was found at all/);
  assert.match(n.text, /iterations/);
  assert.doesNotMatch(n.text, /dt \(/);
});

import { progressLine } from '../../src/basinviz/web/src/status.js';

test('the widget progress line: refining with the share of work, done only when done, stopped says why', () => {
  const r = progressLine({ level: 5, max_level: 7, triangles: 12345, work: 0.42, done: false, fractions: { 0: 1 } });
  assert.equal(r.state, 'refining');
  assert.equal(r.share, 0.42);
  assert.match(r.text, /^refining level 5 \/ 7 · 12,345 triangles · 42 % of the work$/);
  const d = progressLine({ level: 7, max_level: 7, triangles: 9, work: 0.9, done: true, fractions: { 0: 1 } });
  assert.deepEqual([d.state, d.share], ['done', 1]);
  assert.match(d.text, /^done · level 7 \/ 7/);
  const b = progressLine({ level: 6, max_level: 8, triangles: 3e6, work: 0.5, done: false, stopped: 'budget',
    budget: 3000000, next_level: 7 });
  assert.equal(b.state, 'stopped');
  assert.match(b.text, /^stopped by the triangle budget \(3,000,000\) before level 7 · level 6 \/ 8/);
  assert.doesNotMatch(b.text, /done/);
  assert.match(b.text, /turn the view to refine the side facing you$/);  // the widget refines on when the view turns
  assert.equal(progressLine({ level: 4, max_level: 7, work: 0.2, stopped: 'user' }).state, 'stopped');
  const u = progressLine({ level: 7, max_level: 7, done: true, fractions: { 0: 0.9, '-2': 0.1 } }, { attractors: 1 });
  assert.equal(u.state, 'warn');
  assert.match(u.text, /10\.0 % unresolved: raise max_iter or check_every/);
  const f = progressLine({ level: 3, max_level: 7, triangles: 10 }, { error: 'refinement failed: ValueError: x' });
  assert.equal(f.state, 'failed');
  assert.match(f.text, /^refinement failed: ValueError: x — level 3 \/ 7, 10 triangles kept$/);
});
