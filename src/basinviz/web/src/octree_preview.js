// Cutting-plane preview from stored classifications (§4), in the page: a port of octree/preview.py for pages with
// no server (the one-file figure). Each pixel takes the label of the nearest classified sample of the leaf that
// holds it — its corners and whichever half-step points of it are classified — exactly as the server's preview.
//
// Data (written by basinviz/octree/preview_data.py, both members zlib-compressed):
//   levels:  uint8 per live leaf, leaves in Morton order of their origins (x in bit 0): each leaf's level
//   samples: uint8 per distinct sample point, in the order the points are first met walking the leaves in that
//            order, each leaf's points in (a, b, c) order (x outer, z inner; the centre skipped): label + 4, or
//            255 when the point was never classified

const ABSENT = 255;

/** Inflate zlib bytes (DecompressionStream: every current browser, also from file:// pages). */
export async function inflate(bytes) {
  const ds = new DecompressionStream('deflate');
  const out = new Blob([bytes]).stream().pipeThrough(ds);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

/** Bytes of a base64 string. */
export function b64bytes(s) {
  const raw = atob(s);
  const b = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) b[i] = raw.charCodeAt(i);
  return b;
}

/** Open-addressing hash of lattice points (x, y, z < 2^16) -> int32 value. */
class PointHash {
  constructor(n) {
    let cap = 16;
    while (cap < 2 * n + 16) cap *= 2;
    this.mask = cap - 1;
    this.keys = new Float64Array(cap).fill(-1);
    this.vals = new Int32Array(cap);
  }

  /** The slot of (x, y, z): where it is, or the free slot where it would go. */
  slot(x, y, z, key) {
    let h = Math.imul(x, 0x9E3779B1) ^ Math.imul(y, 0x85EBCA77) ^ Math.imul(z, 0xC2B2AE3D);
    h ^= h >>> 15; h = Math.imul(h, 0x2C1B3C6D); h ^= h >>> 12;
    const keys = this.keys, mask = this.mask;
    h &= mask;
    for (;;) {
      const k = keys[h];
      if (k === key || k === -1) return h;
      h = (h + 1) & mask;
    }
  }

  get(x, y, z, missing) {
    const key = x * 17179869184 + y * 131072 + z;  // (x << 34) | (y << 17) | z
    const h = this.slot(x, y, z, key);
    return this.keys[h] === key ? this.vals[h] : missing;
  }

  /** Put if absent; returns whether it was absent. */
  add(x, y, z, v) {
    const key = x * 17179869184 + y * 131072 + z;
    const h = this.slot(x, y, z, key);
    if (this.keys[h] === key) return false;
    this.keys[h] = key; this.vals[h] = v;
    return true;
  }
}

/** The stored octree: leaves (origin, level) and the labels of their sample points. */
export class OctreePreview {
  /** levels, samples: the inflated members; maxLevel N; domain [[lo], [hi]]. */
  constructor({ levels, samples, maxLevel, domain }) {
    const N = maxLevel, n = levels.length;
    this.N = N; this.domain = domain;
    this.org = new Int32Array(3 * n);
    this.lev = levels;
    this.leaves = new PointHash(n);
    let M = 0;  // Morton index of the next leaf's origin at level N
    const total = 2 ** (3 * N);
    for (let i = 0; i < n; i++) {
      const L = levels[i];
      if (L < 3 || L > N || M >= total) throw new Error(`preview data: leaf ${i} has level ${L} or lies outside the domain`);
      const lo = M % 16777216, hi = Math.floor(M / 16777216);  // bits 0-23, 24-47
      let x = 0, y = 0, z = 0;
      for (let b = 0; b < 8; b++) {
        x |= ((lo >> (3 * b)) & 1) << b; y |= ((lo >> (3 * b + 1)) & 1) << b; z |= ((lo >> (3 * b + 2)) & 1) << b;
        x |= ((hi >> (3 * b)) & 1) << (b + 8); y |= ((hi >> (3 * b + 1)) & 1) << (b + 8); z |= ((hi >> (3 * b + 2)) & 1) << (b + 8);
      }
      this.org[3 * i] = x; this.org[3 * i + 1] = y; this.org[3 * i + 2] = z;
      this.leaves.add(x, y, z, i);
      M += 2 ** (3 * (N - L));
    }
    if (M !== total) throw new Error('preview data: the leaves do not tile the domain');
    // sample labels, first met in leaf order (the loops of eachSample, inlined: this runs once per point visit)
    const H = new PointHash(samples.length);
    this.samples = H;
    const org = this.org, keys = H.keys, vals = H.vals;
    let k = 0;
    for (let i = 0; i < n; i++) {
      const s = 2 ** (N - levels[i]), h = s > 1 ? s / 2 : s, m = s > 1 ? 3 : 2;
      const ox = org[3 * i], oy = org[3 * i + 1], oz = org[3 * i + 2];
      for (let a = 0; a < m; a++) for (let b = 0; b < m; b++) for (let c = 0; c < m; c++) {
        if (s > 1 && a === 1 && b === 1 && c === 1) continue;
        const x = ox + a * h, y = oy + b * h, z = oz + c * h, key = x * 17179869184 + y * 131072 + z;
        const slot = H.slot(x, y, z, key);
        if (keys[slot] === key) continue;  // met before
        if (k >= samples.length) throw new Error('preview data: fewer sample labels than sample points');
        const v = samples[k++];
        keys[slot] = key; vals[slot] = v === ABSENT ? -32768 : v - 4;
      }
    }
    if (k !== samples.length) throw new Error('preview data: more sample labels than sample points');
  }

  /** fn(x, y, z) for every leaf's sample points in the stored order. */
  eachSample(fn) {
    const { org, lev, N } = this;
    for (let i = 0; i < lev.length; i++) {
      const s = 2 ** (N - lev[i]), h = s > 1 ? s / 2 : s, n = s > 1 ? 3 : 2;
      const ox = org[3 * i], oy = org[3 * i + 1], oz = org[3 * i + 2];
      for (let a = 0; a < n; a++) for (let b = 0; b < n; b++) for (let c = 0; c < n; c++) {
        if (s > 1 && a === 1 && b === 1 && c === 1) continue;
        fn(ox + a * h, oy + b * h, oz + c * h);
      }
    }
  }

  /** Leaf index holding lattice point (x, y, z) (half-open cells), or -1. */
  locate(x, y, z) {
    const N = this.N;
    for (let L = 3; L <= N; L++) {
      const sh = 2 ** (N - L);
      const ox = x - (x % sh), oy = y - (y % sh), oz = z - (z % sh);
      const j = this.leaves.get(ox, oy, oz, -1);
      if (j >= 0 && this.lev[j] === L) return j;
    }
    return -1;
  }

  /** Preview labels Int16Array(res * res) of the plane `axis` at fraction `at` of the domain, sampled at pixel
   *  centres, rows along the second in-plane axis (as the server's 'slice' message). */
  slice(axis, at, res) {
    const [lo, hi] = this.domain, N = this.N, top = 2 ** N;
    const [ua, va] = [0, 1, 2].filter((k) => k !== axis);
    const du = (hi[ua] - lo[ua]) / res, dv = (hi[va] - lo[va]) / res;
    const ext = [lo[ua] + du / 2, hi[ua] - du / 2, lo[va] + dv / 2, hi[va] - dv / 2];
    const atD = lo[axis] + at * (hi[axis] - lo[axis]);
    const lin = (a, b, i) => (i === res - 1 ? b : i * ((b - a) / (res - 1)) + a);  // numpy.linspace
    const P = [0, 0, 0];
    const scaled = (k, v) => ((v - lo[k]) / (hi[k] - lo[k])) * top;
    const out = new Int16Array(res * res);
    const pa = Math.min(Math.max(scaled(axis, atD), 0), top);
    for (let i = 0; i < res; i++) {
      const pv = Math.min(Math.max(scaled(va, lin(ext[2], ext[3], i)), 0), top);
      for (let j = 0; j < res; j++) {
        P[axis] = pa; P[va] = pv;
        P[ua] = Math.min(Math.max(scaled(ua, lin(ext[0], ext[1], j)), 0), top);
        out[i * res + j] = this.labelAt(P[0], P[1], P[2]);
      }
    }
    return out;
  }

  /** Label of the nearest classified sample of the leaf holding the lattice point (px, py, pz). */
  labelAt(px, py, pz) {
    const N = this.N, top = 2 ** N;
    const j = this.locate(Math.min(Math.trunc(px), top - 1), Math.min(Math.trunc(py), top - 1), Math.min(Math.trunc(pz), top - 1));
    if (j < 0) return -3;
    const s = 2 ** (N - this.lev[j]), h = s > 1 ? s / 2 : s, n = s > 1 ? 3 : 2;
    const ox = this.org[3 * j], oy = this.org[3 * j + 1], oz = this.org[3 * j + 2];
    let best = 1e300, lab = -2;
    for (let a = 0; a < n; a++) for (let b = 0; b < n; b++) for (let c = 0; c < n; c++) {
      if (s > 1 && a === 1 && b === 1 && c === 1) continue;
      const x = ox + a * h, y = oy + b * h, z = oz + c * h;
      const v = this.samples.get(x, y, z, -32768);
      if (v === -32768) continue;
      const d = (px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2;
      if (d < best) { best = d; lab = v; }
    }
    return lab;
  }
}
