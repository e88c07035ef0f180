"""Cutting-plane preview from the octree's stored classifications (§4) — zero new classifications.

Each pixel of the plane ``axis = at`` takes the label of the nearest classified vertex of the leaf
containing it: its 8 corners and whichever of its half-step boundary points are classified (corners
of finer neighbours). A classification therefore covers more of the plane in large (homogeneous)
cells than in small ones, as §4 describes. Grid conventions follow :func:`basinviz.classify.slice`:
``res × res_v`` points, both range ends included, ``labels[i, j]`` at ``(u[j], v[i])`` with (u, v) the
two other axes in x, y, z order.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..classify.slices import plane_grid
from .cache import hash_get
from .forest import locate_one


@njit(cache=True)
def _preview(P, N, org, lev, nk, nv, ck, cv, out):
    top = np.int64(1) << N
    for i in range(P.shape[0]):
        px = min(max(P[i, 0], 0.0), float(top))
        py = min(max(P[i, 1], 0.0), float(top))
        pz = min(max(P[i, 2], 0.0), float(top))
        j = locate_one(min(np.int64(px), top - 1), min(np.int64(py), top - 1), min(np.int64(pz), top - 1), N, nk, nv)
        if j < 0:
            out[i] = -3
            continue
        s = np.int64(1) << (N - lev[j])
        h = s // 2 if s > 1 else s
        step = 2 if s > 1 else 1  # half-grid index step of the corners
        best = 1e300
        lab = np.int16(-2)
        n = 3 if s > 1 else 2
        for a in range(n):
            for b in range(n):
                for c in range(n):
                    if s > 1 and a == 1 and b == 1 and c == 1:
                        continue
                    x = org[j, 0] + a * h
                    y = org[j, 1] + b * h
                    z = org[j, 2] + c * h
                    v = hash_get(ck, cv, (np.int64(x) << 34) | (np.int64(y) << 17) | np.int64(z), np.int16(-32768))
                    if v == -32768:
                        continue
                    d = (px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2
                    if d < best:
                        best = d
                        lab = v
        out[i] = lab


def preview_slice(forest, domain, *, axis, at, res, res_v=None, extent=None):
    """Preview labels ``int16[res_v, res]`` of the plane ``axis = at`` (domain coordinates)."""
    lo, hi = (np.asarray(x, np.float64) for x in domain)
    _, _, u, v, X = plane_grid(axis=axis, at=at, res=res, res_v=res_v, extent=extent, lo=lo, hi=hi, inside=True)
    res, res_v = len(u), len(v)
    N = forest.max_level
    P = ((X - lo) / (hi - lo)) * float(1 << N)
    out = np.empty(P.shape[0], np.int16)
    _preview(np.ascontiguousarray(P), N, forest.org, forest.lev, forest.nodes.keys_arr, forest.nodes.vals_arr,
             forest.cache.keys_arr, forest.cache.vals_arr, out)
    return out.reshape(res_v, res)
