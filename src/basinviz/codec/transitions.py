"""Implied transition cells (docs/FORMAT.md §4.4): static tables and the memoised topologies.

A transition cell (§3.1.2, Fig. 4) is sent as its samples; both ends re-run the octree's own
triangulation :func:`basinviz.octree.transition.pattern_topology` (the normative definition;
``web/src/transition.js`` is its port). :class:`TopologyTables` keeps every topology seen so far,
flattened into arrays the numba kernels read, with an open-addressing pattern → id table.
"""
from __future__ import annotations

import threading

import numpy as np
from numba import njit

from ..octree import transition as tr
from ..octree.cache import hash_get, hash_put
from .errors import CodecError
from .models import MAX_TRANSITION_TRIS

GRID = np.ascontiguousarray(tr.GRID, np.int64)  # half-step coordinates of g = x + 3y + 9z
SAMPLE_G = np.ascontiguousarray(tr.SAMPLE_G, np.int64)
N_SUB = tr.N_SUB  # 60
GRID_V = tr.GRID_V  # 60
CENT_V = tr.CENT_V  # 87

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
        c = GRID[tr.SUB_START[u]]
        a = int(tr.SUB_AXIS[u])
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


@njit(cache=True)
def pattern_hash(pat, mask):
    h = np.uint64(0xCBF29CE484222325)
    for j in range(26):
        h = (h ^ np.uint64(pat[j])) * np.uint64(0x100000001B3)
    return np.int64(h >> np.uint64(11)) & mask


@njit(cache=True)
def pattern_find(hs, pats, pat):
    """Id of pattern ``pat`` (uint8[26]) in the table, or -1."""
    mask = hs.shape[0] - 1
    s = pattern_hash(pat, mask)
    while hs[s] != -1:
        u = hs[s]
        same = True
        for j in range(26):
            if pats[u, j] != pat[j]:
                same = False
                break
        if same:
            return u
        s = (s + 1) & mask
    return -1


@njit(cache=True)
def _insert(hs, pats, u0, u1):
    mask = hs.shape[0] - 1
    for u in range(u0, u1):
        s = pattern_hash(pats[u], mask)
        while hs[s] != -1:
            s = (s + 1) & mask
        hs[s] = u


class TopologyTables:
    """Every transition topology seen so far, flattened (process-wide, grows as patterns appear).

    ``hdr int64[n,6]``: ntri, tri_off, nse, se_off, ncent, cent_off; ``tri int64[K,5]``: v0 v1 v2
    back front (local vertex ids, ranks, front -4 = undefined); ``se``: sub-edge ids (ascending per
    topology); ``cent int64[J,2]``: nmem, mem_off; ``mem``: member vertex ids; ``pats uint8[n,26]``,
    ``hs``: pattern hash table (-1 empty). A topology that cannot be built (``pattern_topology``
    raised) or has more than 64 triangles has ``ntri = -1``.
    """

    def __init__(self):
        self.index: dict = {}
        self._lock = threading.Lock()  # sessions encode in several threads
        #: one tuple, replaced whole on growth: (hdr, tri, se, cent, mem, pats, hs); a reader takes it
        #: once and gets a consistent snapshot (old ids keep their rows: the tables only grow)
        self.arrays = (np.zeros((0, 6), np.int64), np.zeros((0, 5), np.int64), np.zeros(0, np.int64),
                       np.zeros((0, 2), np.int64), np.zeros(0, np.int64), np.zeros((0, 26), np.uint8),
                       np.full(64, -1, np.int64))

    hdr = property(lambda self: self.arrays[0])
    tri = property(lambda self: self.arrays[1])
    se = property(lambda self: self.arrays[2])
    cent = property(lambda self: self.arrays[3])
    mem = property(lambda self: self.arrays[4])
    pats = property(lambda self: self.arrays[5])
    hs = property(lambda self: self.arrays[6])

    def ids(self, patterns) -> np.ndarray:
        with self._lock:
            new = [p for p in dict.fromkeys(patterns) if p not in self.index]
            if new:
                self._extend(new)
            return np.array([self.index[p] for p in patterns], np.int64)

    def _extend(self, patterns):
        hdr, tri, se, cent, mem = [], [], [], [], []
        n0 = len(self.index)
        o_hdr, o_tri, o_se, o_cent, o_mem, o_pats, o_hs = self.arrays
        t_off, s_off, c_off, m_off = o_tri.shape[0], o_se.shape[0], o_cent.shape[0], o_mem.shape[0]
        for p in patterns:
            try:
                topo = tr.pattern_topology(p)
            except Exception:  # noqa: BLE001 — not a valid pattern (corrupt input): marked unusable
                topo = None
            if topo is None or topo.tris.shape[0] > MAX_TRANSITION_TRIS:
                hdr.append((-1, t_off, 0, s_off, 0, c_off))
                continue
            nt = topo.tris.shape[0]
            hdr.append((nt, t_off, topo.subedges.size, s_off, len(topo.centroid_of), c_off))
            tri.append(np.column_stack([topo.tris.reshape(-1, 3), topo.back, topo.front]).astype(np.int64))
            se.append(topo.subedges.astype(np.int64))
            for c in topo.centroid_of:
                cent.append((c.size, m_off))
                mem.append(np.asarray(c, np.int64))
                m_off += c.size
            t_off += nt
            s_off += topo.subedges.size
            c_off += len(topo.centroid_of)
        cat = np.concatenate
        n_hdr = cat([o_hdr, np.array(hdr, np.int64).reshape(-1, 6)])
        n_tri = cat([o_tri] + [t.reshape(-1, 5) for t in tri])
        n_se = cat([o_se] + se)
        n_cent = cat([o_cent, np.array(cent, np.int64).reshape(-1, 2)])
        n_mem = cat([o_mem] + mem)
        n_pats = cat([o_pats, np.frombuffer(b"".join(patterns), np.uint8).reshape(-1, 26)])
        n = n0 + len(patterns)
        if 2 * n > o_hs.shape[0]:
            size = o_hs.shape[0]
            while 2 * n > size:
                size *= 4
            n_hs = np.full(size, -1, np.int64)
            _insert(n_hs, n_pats, 0, n)
        else:
            n_hs = o_hs.copy()  # never mutate a table a reader may hold
            _insert(n_hs, n_pats, n0, n)
        self.arrays = (n_hdr, n_tri, n_se, n_cent, n_mem, n_pats, n_hs)
        for i, p in enumerate(patterns):
            self.index[p] = n0 + i


TABLES = TopologyTables()


def topology_id(pattern: bytes) -> int:
    """Id of ``pattern`` in :data:`TABLES` (built on first use); CodecError if it is unusable."""
    u = int(TABLES.ids([bytes(pattern)])[0])
    if TABLES.hdr[u, 0] < 0:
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
