"""Leaf sets of progressive units (§3.2): the leaves under one cell, through the forest's node hash,
or those of many units at once, by one scan of the slot arrays."""
from __future__ import annotations

import numpy as np
from numba import njit

from ..lattice import spread3
from .cache import hash_get
from .forest import cell_key, locate_one


@njit(cache=True)
def subtree_leaves(level, ox, oy, oz, N, nk, nv):
    """Leaf slots inside the cell (level, origin) — DFS through the node hash."""
    out = np.empty(64, np.int64)
    n = 0
    st_l = np.empty(8 * 17, np.int64)
    st_o = np.empty((8 * 17, 3), np.int64)
    sp = 0
    st_l[0] = level
    st_o[0, 0] = ox
    st_o[0, 1] = oy
    st_o[0, 2] = oz
    sp = 1
    while sp > 0:
        sp -= 1
        l = st_l[sp]
        x = st_o[sp, 0]
        y = st_o[sp, 1]
        z = st_o[sp, 2]
        sh = N - l
        v = hash_get(nk, nv, cell_key(l, x, y, z, N), np.int32(-2))
        if v == -2:
            if l == level:  # the unit lies inside a coarser leaf: it belongs to the unit of its origin
                j = locate_one(x, y, z, N, nk, nv)
                if j >= 0:
                    out[n] = j
                    n += 1
            continue
        if v >= 0:
            if n == out.shape[0]:
                out2 = np.empty(2 * n, np.int64)
                out2[:n] = out
                out = out2
            out[n] = v
            n += 1
            continue
        h = np.int64(1) << (sh - 1)
        for c in range(8):
            st_l[sp] = l + 1
            st_o[sp, 0] = x + (c & 1) * h
            st_o[sp, 1] = y + ((c >> 1) & 1) * h
            st_o[sp, 2] = z + ((c >> 2) & 1) * h
            sp += 1
    return out[:n]


@njit(cache=True)
def unit_slots(n, alive, org, sh, want):
    """Live slots whose unit (Morton code of ``org >> sh``) has ``want[unit] >= 0``, in slot order,
    with that value (the unit's pass level) per slot: one sequential scan, no hash probes."""
    out = np.empty(n, np.int64)
    ps = np.empty(n, np.int64)
    m = 0
    for i in range(n):
        if alive[i]:
            u = spread3(np.int64(org[i, 0]) >> sh) | (spread3(np.int64(org[i, 1]) >> sh) << 1) | (
                spread3(np.int64(org[i, 2]) >> sh) << 2)
            if want[u] >= 0:
                out[m] = i
                ps[m] = want[u]
                m += 1
    return out[:m].copy(), ps[:m].copy()
