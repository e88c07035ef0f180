// The glyphs' inside / outside rule (web/src/geometry.js): a point on a face is inside up to round-off;
// the leader of an outside glyph ends at the nearest point of the box.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { nearestInDomain, outsideDomain } from '../../src/basinviz/web/src/geometry.js';

const SIERPINSKI = [[0.0031415, 0.0031415, -0.5], [1.0031415, 1.0031415, 0.5]];

test('Sierpinski fixed points at z = ±0.8 are outside; points in the box or on a face are inside', () => {
  assert.equal(outsideDomain([0, 0, 0.8], SIERPINSKI), true);
  assert.equal(outsideDomain([0.5, 0.5, -0.8], SIERPINSKI), true);
  assert.equal(outsideDomain([0.5, 0.5, 0], SIERPINSKI), false);
  assert.equal(outsideDomain([0.5, 0.5, 0.5 + 1e-12], SIERPINSKI), false);  // on the top face up to round-off
  assert.equal(outsideDomain([0.5, 0.5, 0.5 + 1e-6], SIERPINSKI), true);
  assert.equal(outsideDomain([1.0031415, 0.0031415, -0.5], SIERPINSKI), false);  // a corner
});

test('the leader ends on the box, at the nearest point', () => {
  assert.deepEqual(nearestInDomain([0.5, 0.5, 0.8], SIERPINSKI), [0.5, 0.5, 0.5]);
  assert.deepEqual(nearestInDomain([0, 0, -0.8], SIERPINSKI), [0.0031415, 0.0031415, -0.5]);
  assert.deepEqual(nearestInDomain([0.2, 0.3, 0.1], SIERPINSKI), [0.2, 0.3, 0.1]);
});
