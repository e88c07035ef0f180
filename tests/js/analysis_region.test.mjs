// The Analysis panel's region fields (web/src/analysis.js parseRegion): two corners "x, y, z" → the
// request's region, or an error naming the problem and the field at fault (the server checks again).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseRegion } from '../../src/basinviz/web/src/analysis.js';

const D = [[-1, -1, -1], [1, 1, 1]];

test('commas and/or spaces, inside the domain', () => {
  assert.deepEqual(parseRegion('0.1 -0.3 0', '0.9, 1,0.26', D), [[0.1, -0.3, 0], [0.9, 1, 0.26]]);
  assert.deepEqual(parseRegion('-1,-1,-1', '1 1 1', D), D);
  assert.deepEqual(parseRegion('5, 5, 5', '6, 6, 6'), [[5, 5, 5], [6, 6, 6]]);  // no domain known: the server checks
});

test('bad corners are named with the field at fault', () => {
  const cases = [
    ['0, 0', '1, 1, 1', /lower corner needs three numbers/, ['lo']],
    ['0, 0, 0', '1, 1, x', /upper corner needs three numbers/, ['hi']],
    ['0, 0, 0', '', /upper corner needs three numbers/, ['hi']],
    ['0, 0, 0', '1, 1, 1, 1', /upper corner needs three numbers/, ['hi']],
    ['0, 0, 0', '1, -1, 1', /lower corner must be below the upper one on y/, ['lo', 'hi']],
    ['0, 0, 0', '0, 1, 1', /below the upper one on q1/, ['lo', 'hi'], ['q1', 'q2', 'q3']],
    ['0, 0, 0', '2, 1, 1', /x from 0 to 2 is not inside the domain \[-1, 1\]/, ['hi']],
    ['0, -3, 0', '1, 1, 1', /y from -3 to 1 is not inside the domain/, ['lo']],
    ['0, 0, Infinity', '1, 1, 1', /lower corner needs three numbers/, ['lo']],
  ];
  for (const [lo, hi, msg, fields, names] of cases) {
    const r = parseRegion(lo, hi, D, names);
    assert.ok(r instanceof Error, `${lo} / ${hi}`);
    assert.match(r.message, msg);
    assert.deepEqual(r.fields, fields);
  }
});
