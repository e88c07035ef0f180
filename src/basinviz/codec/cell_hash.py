"""Per-cell content hashes for the stream encoder's "skip unchanged re-adds" (``ChangesEncoder``)."""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _mix(h, v, m):
    h = (h ^ np.uint64(v & 0xFFFFFFFF)) * m
    return h ^ (h >> np.uint64(29))


@njit(cache=True)
def cell_hash_kernel(kind, labels, offsets, tris, front, back, out):
    """Two independent 64-bit hashes per cell of (kind, labels, triangles, front, back)."""
    m1 = np.uint64(0x100000001B3)
    m2 = np.uint64(0x9E3779B97F4A7C15)
    for k in range(kind.shape[0]):
        a = offsets[k]
        b = offsets[k + 1]
        h1 = np.uint64(0xCBF29CE484222325)
        h2 = np.uint64(0x84222325CBF29CE4)
        h1 = _mix(h1, np.int64(kind[k]), m1)
        h2 = _mix(h2, np.int64(kind[k]) + 7, m2)
        h1 = _mix(h1, b - a, m1)
        h2 = _mix(h2, b - a, m2)
        for c in range(8):
            h1 = _mix(h1, np.int64(labels[k, c]), m1)
            h2 = _mix(h2, np.int64(labels[k, c]), m2)
        for t in range(a, b):
            for j in range(9):
                h1 = _mix(h1, np.int64(tris[t, j]), m1)
                h2 = _mix(h2, np.int64(tris[t, j]), m2)
            h1 = _mix(h1, (np.int64(front[t]) << 16) ^ np.int64(back[t]), m1)
            h2 = _mix(h2, (np.int64(back[t]) << 16) ^ np.int64(front[t]), m2)
        out[k, 0] = h1
        out[k, 1] = h2
