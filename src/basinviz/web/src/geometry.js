// Per-label triangle groups under the rendering rule (docs/ARCHITECTURE.md "Triangles"):
// a face seen from its front side shows the `back` label, seen from behind shows `front`.
// So label L's group holds the faces with back = L as they are plus the faces with front = L
// flipped, all drawn front-side only: hiding L hides exactly the faces that show its colour.
// Domain-boundary faces (front = -3, outside) get their own groups so they can be toggled (§4).

const OUTSIDE = -3;

/** arrays: {positions Float32Array(9T), front Int16Array(T), back Int16Array(T), boundary Uint8Array(T)}
 *  -> [{label, boundary, positions Float32Array}] */
export function buildLabelGroups(arrays) {
  const { positions, front, back, boundary } = arrays;
  const T = front.length;
  const count = new Map();
  const key = (l, b) => l * 2 + b;
  const bump = (k) => count.set(k, (count.get(k) || 0) + 1);
  for (let t = 0; t < T; t++) {
    const b = boundary[t] ? 1 : 0;
    if (back[t] !== OUTSIDE) bump(key(back[t], b));
    if (front[t] !== OUTSIDE && !b) bump(key(front[t], 0));
  }
  const out = new Map();
  for (const [k, n] of count) out.set(k, { arr: new Float32Array(9 * n), o: 0 });
  for (let t = 0; t < T; t++) {
    const b = boundary[t] ? 1 : 0;
    const s = 9 * t;
    if (back[t] !== OUTSIDE) {
      const g = out.get(key(back[t], b));
      g.arr.set(positions.subarray(s, s + 9), g.o);
      g.o += 9;
    }
    if (front[t] !== OUTSIDE && !b) {
      const g = out.get(key(front[t], 0));
      const a = g.arr, o = g.o;
      // reversed winding: vertices 0, 2, 1
      a[o] = positions[s]; a[o + 1] = positions[s + 1]; a[o + 2] = positions[s + 2];
      a[o + 3] = positions[s + 6]; a[o + 4] = positions[s + 7]; a[o + 5] = positions[s + 8];
      a[o + 6] = positions[s + 3]; a[o + 7] = positions[s + 4]; a[o + 8] = positions[s + 5];
      g.o += 9;
    }
  }
  const groups = [];
  for (const [k, g] of out) {
    const b = ((k % 2) + 2) % 2;
    groups.push({ label: (k - b) / 2, boundary: b === 1, positions: g.arr });
  }
  return groups;
}

/** Whether point `p` lies outside the domain box `[lo, hi]` (a point on a face, up to round-off, is inside). */
export function outsideDomain(p, [lo, hi]) {
  for (let i = 0; i < 3; i++) {
    const tol = 1e-9 * Math.max(1, Math.abs(hi[i] - lo[i]));
    if (p[i] < lo[i] - tol || p[i] > hi[i] + tol) return true;
  }
  return false;
}

/** The point of the domain box nearest to `p` (where a leader from an outside glyph meets the box). */
export function nearestInDomain(p, [lo, hi]) {
  return p.map((v, i) => Math.min(hi[i], Math.max(lo[i], v)));
}
