"""Surface smoothing (§2.3) and edge search (§2.1, "checking the classifications along an edge").

**Smoothing.** A vertex on an intersected edge is moved along its edge by ``factor`` times the
signed count ``n`` of intersected edges orthogonal to it at its two ends (the 8 edges of the
4 cells around the edge: ``+`` at the far end, ``−`` at the near end), quantised to 1/32 of
the edge (the 5 bits of §3.3) and clamped strictly inside the edge::

    shift = clamp(round(16 + 8 * factor * n), 1, 31)        # in 1/32 of the edge

i.e. a quarter edge per net orthogonal crossing, towards the end with more crossings. Sign
and scale were chosen by measurement on an analytic sphere (radius 12.4 cells; docs/PERFORMANCE.md
"Mesh accuracy", ``benchmarks/bench_mesh_accuracy.py``): mean vertex distance to the true surface
0.165 cells unsmoothed, 0.104 at factor 0.5, 0.087 at factor 1 (the optimum; 0.093 at 1.5); the
opposite sign makes it worse. ``factor = 0`` is off. On tilted planes the face normals are best at
0.5–0.75 (mean normal error 22.7° unsmoothed, 11.1° at 0.5, 8.4° at 0.75), while 1.0 starts to
ripple them (11.5°): 0.5 is a good visual default. See
tests/test_mesh_smoothing.py and docs/PERFORMANCE.md.

**Edge search.** ``k`` bisection steps on every intersected edge with extra classifications
(``classify_points(points float64[n,3]) -> int16[n]`` in domain coordinates), cached by
fine-unit point key so nothing is classified twice; the crossing is known to ``2^-k`` of the
edge and the vertex is put at the middle of the final interval (rounded to 1/32).
"""
from __future__ import annotations

import numpy as np

FINE = 32


def smooth_shifts(signed_counts, factor: float) -> np.ndarray:
    """Cell-local smoothing: shifts (1..31, in 1/32 of the edge) from the signed counts of §2.3.

    ``signed_counts`` int[...] = (# intersected orthogonal edges at the edge's end) − (# at its
    start), each side over the ≤ 4 cells around the edge. The octree computes the counts with
    its neighbour information and passes the result as ``shifts`` to ``triangulate_cells``.
    """
    n = np.asarray(signed_counts, np.float64)
    s = np.rint(16.0 + 8.0 * float(factor) * n)
    return np.clip(s, 1, 31).astype(np.int16)


class PointCache:
    """Labels of extra classification points keyed by fine-unit position (int64 key)."""

    def __init__(self):
        self._d: dict[int, int] = {}

    def __len__(self):
        return len(self._d)

    @staticmethod
    def keys(fine_points: np.ndarray) -> np.ndarray:
        p = np.asarray(fine_points, np.int64)
        return (p[:, 0] << 42) | (p[:, 1] << 21) | p[:, 2]

    def lookup(self, keys):
        out = np.empty(len(keys), np.int64)
        hit = np.zeros(len(keys), bool)
        d = self._d
        for i, k in enumerate(keys.tolist()):
            v = d.get(k)
            if v is not None:
                out[i] = v
                hit[i] = True
        return out, hit

    def store(self, keys, labels):
        self._d.update(zip(keys.tolist(), np.asarray(labels).tolist()))


def edge_search(start_fine, axis, edge_len_fine, label_start, k: int, classify_fine, *, cache=None):
    """Bisection along edges (§2.1): returns (shifts int16[n] in 1/32 of the edge, extra count).

    ``start_fine int64[n,3]`` edge start points (fine units), ``axis int[n]``, ``edge_len_fine``
    (int or int[n], fine units; must be divisible by 2**k), ``label_start int16[n]`` the label at
    each start; ``classify_fine(fine_points int64[m,3]) -> int16[m]`` classifies points given in
    fine units. The crossing followed is the first change away from ``label_start``.
    """
    if not 0 <= k <= 5:
        raise ValueError(f"edge_search steps must be in 0..5 (1/32 of the edge), got {k}")
    n = len(axis)
    cache = PointCache() if cache is None else cache
    length = np.broadcast_to(np.asarray(edge_len_fine, np.int64), (n,))
    lo = np.zeros(n, np.int64)
    hi = length.copy()
    extra = 0
    ax = np.asarray(axis, np.int64)
    rows = np.arange(n)
    for _ in range(k):
        mid = (lo + hi) // 2
        pts = np.array(start_fine, np.int64, copy=True)
        pts[rows, ax] += mid
        keys = PointCache.keys(pts)
        lab, hit = cache.lookup(keys)
        miss = np.flatnonzero(~hit)
        if miss.size:
            uk, first, inv = np.unique(keys[miss], return_index=True, return_inverse=True)
            got = np.asarray(classify_fine(pts[miss[first]]), np.int64)
            if got.shape != (uk.size,):
                raise ValueError("classify_points returned the wrong number of labels")
            extra += uk.size
            cache.store(uk, got)
            lab[miss] = got[inv]
        same = lab == np.asarray(label_start, np.int64)
        lo = np.where(same, mid, lo)
        hi = np.where(same, hi, mid)
    pos = (lo + hi) / 2.0
    shifts = np.clip(np.floor(pos * FINE / length + 0.5), 1, 31).astype(np.int16)
    return shifts, extra
