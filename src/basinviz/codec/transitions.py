"""Implied transition cells (docs/FORMAT.md §4.4): static tables and the memoised topologies.

A transition cell (§3.1.2, Fig. 4) is sent as its samples; both ends re-run the octree's own
triangulation :func:`basinviz.octree.transition.pattern_topology` (the normative definition;
``web/src/transition.js`` is its port). The kernels read its topologies from the octree's
process-wide table (:mod:`basinviz.octree.topology_table`, one snapshot ``TABLES.arrays``: ``hdr``,
``tri``, ``se``, ``cent``, ``mem``, ``pats``, ``hs``); a topology with more than
``MAX_TRANSITION_TRIS`` triangles is never implied.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..octree import half_grid as hg
from ..octree.cache import hash_get, hash_put
from ..octree.topology_table import TABLE as TABLES, pattern_find  # noqa: F401
from .errors import CodecError
from .models import MAX_TRANSITION_TRIS

GRID = np.ascontiguousarray(hg.GRID, np.int64)  # half-step coordinates of g = x + 3y + 9z
SAMPLE_G = np.ascontiguousarray(hg.SAMPLE_G, np.int64)
N_SUB = hg.N_SUB  # 60
GRID_V = hg.GRID_V  # 60
CENT_V = hg.CENT_V  # 87

_ones = (GRID[SAMPLE_G] == 1).sum(axis=1)
#: sample indices (8…25) in coding order: the 6 face centres, then the 12 edge midpoints (ascending g each)
OPT_ORDER = np.array([i for i in range(8, 26) if _ones[i] == 2] + [i for i in range(8, 26) if _ones[i] == 1], np.int64)
assert OPT_ORDER.shape == (18,)
#: per face centre (sample index): the sample indices of its face's 4 edge midpoints (-1 for midpoints)
FACE_MIDS = np.full((26, 4), -1, np.int64)
for _i in range(8, 26):
    if _ones[_i] == 2:
        _c = GRID[SAMPLE_G[_i]]
        _fa = [a for a in range(3) if _c[a] != 1][0]
        _m = [j for j in range(8, 26) if _ones[j] == 1 and GRID[SAMPLE_G[j], _fa] == _c[_fa]
              and sum(int(GRID[SAMPLE_G[j], a] == 1) for a in range(3) if a != _fa) == 1]
        assert len(_m) == 4
        FACE_MIDS[_i] = _m
#: per edge midpoint (sample index): the sample indices of the centres of the 2 faces holding its edge
MID_FACES = np.full((26, 2), -1, np.int64)
for _i in range(8, 26):
    if _ones[_i] == 1:
        _f = [j for j in range(8, 26) if _i in FACE_MIDS[j]]
        assert len(_f) == 2
        MID_FACES[_i] = _f


def _sublines():
    line = np.zeros(N_SUB, np.int64)
    m = np.zeros(N_SUB, np.int64)
    for u in range(N_SUB):
        c = GRID[hg.SUB_START[u]]
        a = int(hg.SUB_AXIS[u])
        if u < 12:
            line[u], m[u] = u, 0
            continue
        oth = [x for x in range(3) if x != a]
        if all(c[o] in (0, 2) for o in oth):
            line[u] = 4 * a + c[oth[0]] // 2 + 2 * (c[oth[1]] // 2)
        else:
            fa = [o for o in oth if c[o] in (0, 2)][0]
            f = 2 * fa + c[fa] // 2
            bc = [x for x in range(3) if x != fa]
            line[u] = 12 + 2 * f + (0 if a == bc[0] else 1)
        m[u] = 1 if c[a] == 0 else 2
    assert len(set(zip(line.tolist(), m.tolist()))) == N_SUB
    return line, m


SUB_LINE, SUB_M = _sublines()  #: (line, segment) of every sub-edge (FORMAT.md "SUBLINE")


def topology_id(pattern: bytes) -> int:
    """Id of ``pattern`` in :data:`TABLES` (built on first use); CodecError if no implied cell can
    use it (no topology, or more than ``MAX_TRANSITION_TRIS`` triangles)."""
    u = int(TABLES.ids([bytes(pattern)])[0])
    if not 0 <= TABLES.arrays.hdr[u, 0] <= MAX_TRANSITION_TRIS:
        raise CodecError("corrupt changes message: invalid transition pattern")
    return u


# ------------------------------------------------------------------ live cells of a stream (FORMAT.md 4.8)

@njit(cache=True)
def _live_add(lk, lv, key, d):
    """Add ``d`` to node ``key``'s entry; 1 if the entry is new."""
    return hash_put(lk, lv, key, hash_get(lk, lv, key, 0) + d)


@njit(cache=True)
def _live_update(lk, lv, ids, sign, N):
    """Remove (sign -1) or add (+1) the given cells and count them in all their ancestors."""
    used = 0
    for i in range(ids.shape[0]):
        cid = ids[i]
        L = cid >> 48
        M = cid & ((np.int64(1) << 48) - 1)
        v = hash_get(lk, lv, cid, 0)
        if (v & 1) == (1 if sign > 0 else 0):
            continue  # already live / not live: nothing changes
        used += _live_add(lk, lv, cid, 3 * sign)
        for l in range(L - 1, -1, -1):
            M >>= 3
            used += _live_add(lk, lv, (np.int64(l) << 48) | M, 2 * sign)
    return used


class LiveSet:
    """The cells a stream has added and not removed, with per-node counts (an exact map: its
    layout is not part of the format, only its answers). ``hash_get(keys, vals, node, 0)``
    (:mod:`basinviz.octree.cache`) = 2·(live cells equal to or inside the node) + (node is itself
    live); 0 if unknown."""

    def __init__(self):
        self.keys = np.full(1 << 12, -1, np.int64)
        self.vals = np.zeros(1 << 12, np.int64)
        self.used = 0

    def apply(self, removed, added, N: int) -> None:
        removed = np.ascontiguousarray(removed, np.int64)
        added = np.ascontiguousarray(added, np.int64)
        need = self.used + (added.size + 1) * (N + 1)
        if 2 * need > self.keys.shape[0]:
            size = self.keys.shape[0]
            while 2 * need > size:
                size *= 4
            old_k, old_v = self.keys, self.vals
            self.keys = np.full(size, -1, np.int64)
            self.vals = np.zeros(size, np.int64)
            self.used = _rehash(old_k, old_v, self.keys, self.vals)
        self.used += _live_update(self.keys, self.vals, removed, -1, N)
        self.used += _live_update(self.keys, self.vals, added, 1, N)

    def copy(self):
        c = LiveSet()
        c.keys, c.vals, c.used = self.keys.copy(), self.vals.copy(), self.used
        return c


@njit(cache=True)
def _rehash(ok, ov, nk, nv):
    n = 0
    for i in range(ok.shape[0]):
        if ok[i] != -1 and ov[i] != 0:
            n += _live_add(nk, nv, ok[i], ov[i])
    return n
