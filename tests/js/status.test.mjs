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
