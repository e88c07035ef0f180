"""Octree forest over the integer lattice (§3) — structure of arrays, no Python object per node.

SEAM with the octree-surface engineer (``surface*.py``, ``transition*.py``, ``boundary*.py``)
============================================================================================

The forest is 8×8×8 roots (level 3) over ``[0, 2^N]^3`` (``N = max_level ≤ 16``), refined by
binary subdivision. All leaves together tile the box. A leaf's corners are always classified.

``forest.leaves(idx) -> Leaves`` returns a frozen batch (numpy, C-contiguous) for leaf indices
``idx`` (``idx=None``: all live leaves):

* ``index  int64[M]``     leaf slot in the forest (stable until the leaf is subdivided)
* ``id     int64[M]``     cell id, ``lattice.cell_ids(level, origin, max_level=N)``
* ``origin int64[M,3]``   lattice origin; edge ``size = 1 << (N - level)``
* ``level  int64[M]``
* ``kind   uint8[M]``     from the 8 corner labels: 0 simple, 1 binary, 2 general
* ``labels int16[M,8]``   corner labels, corner ``i`` at offset ``(i&1, (i>>1)&1, (i>>2)&1)``

(The forest itself stores labels compactly as in §3: one label for simple leaves, two labels +
the 8-bit MC case for binary leaves, eight labels only for general leaves; ``labels`` is derived.)

``forest.cache`` is a :class:`~basinviz.octree.cache.LabelCache`: ``cache.get(keys int64[n]) ->
int16[n]`` with keys from ``lattice.point_keys`` (lattice points) and ``cache.MISSING = -32768``
for a point that is not there. Numba kernels may use ``cache.keys_arr, cache.vals_arr`` with
``basinviz.octree.cache.hash_get(keys_arr, vals_arr, key) -> int16`` (open addressing).

Invariants the surface code may rely on (after ``Forest`` construction and after every
``Refiner.step``):

1. The cache holds **exactly the corners of current leaves** (probe points of the missed-parts
   guard live in a separate cache, edge-search points too). So a lattice point on a leaf's
   boundary is in the cache ⇔ some leaf has a corner there ⇔ a finer neighbour touches it.
2. **Boundary samples.** For a leaf ``L`` call *S(L)* the cached points on its closed boundary.
   ``L`` is *non-empty* when S(L) holds more than one label. Every non-empty leaf has no
   neighbour more than one level finer, so S(L) ⊆ the 3×3×3 half-step grid of L: each face is
   sampled at most at 3×3 points (corners, edge midpoints, face centre; a face centre is present
   ⇔ all 4 of that face's edge midpoints are present).
3. A non-empty leaf with any sample besides its 8 corners (a *transition* leaf) has exactly
   two labels in S(L) and passes :func:`basinviz.octree.validity.mc_valid` or
   :func:`basinviz.octree.validity.adaptive_valid` (§3.1.2); general leaves (≥ 3 labels) never
   have finer neighbours. ``validity.face_samples(leaves, cache, max_level) -> int16[M,6,3,3]``
   gives the per-face sample grids (``MISSING`` where absent) in a fixed (u, v) order: for face
   axis ``a`` the in-face axes are ``b < c``; grid ``[i, j]`` sits at ``b = i/2, c = j/2`` of the
   edge.
4. A leaf whose corners are one label and whose S(L) is one label has no surface; leaves that
   are simple by their corners but non-empty by S(L) never exist (they are subdivided).

What the octree needs from the surface side (proposed; the surface engineer owns it):

``surface.mesh_leaves(leaves: Leaves, *, cache, max_level, smoothing=0.0, edge_search=0,
sampler=None) -> LeafMesh`` with ``offsets int64[M+1]`` (triangles of leaf ``k`` are
``offsets[k]:offsets[k+1]``), ``triangles int32[T,3,3]`` (fine units, ``lattice.FINE``),
``front int16[T]``, ``back int16[T]``, ``cell_kind uint8[M]`` (0 empty, 1 binary, 2 general,
3 transition). ``sampler(fine int64[n,3]) -> int16[n]`` classifies fine-unit points for edge
search (the octree provides it, with its own cache; it is batched per call).

Domain boundary (§4): the boundary is cut into *patches*: one per (level-3 root touching the box,
box face ``f``), patch id ``(root cell id << 3) | f``. When any leaf of a patch changes, the
octree asks ``boundary.boundary_patch(leaves_of_patch: Leaves, *, face, cache, max_level) ->
(triangles int32[T,3,3], back int16[T])`` (front is -3, quadtree-merged inside the patch) and
re-emits that whole patch in the change set.

Neighbour access: leaves and their ancestors live in one open-addressing hash ``cell id → slot``
(ancestors map to -1); point location walks down from the root (≤ 13 probes). See
:meth:`Forest.locate`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .. import lattice
from ..lattice import ROOT_LEVEL, spread3
from .cache import MISSING, HashTable, LabelCache, hash_get

INTERNAL = -1  # node-hash value of a cell that has been subdivided
_NOT_FOUND = -2

# 27 half-grid offsets (x fastest) and, for child c / corner i, the half-grid index of that corner
_G = np.array([(a, b, c) for c in range(3) for b in range(3) for a in range(3)], np.int64)
_BITS = np.array([(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)], np.int64)
_CHILD_CORNER = np.array([[(_BITS[c] + _BITS[i]) @ np.array([1, 3, 9]) for i in range(8)] for c in range(8)],
                         np.int64)  # [child, corner] -> index into the 27-grid


@dataclass(frozen=True)
class Leaves:
    """A batch of leaves (see the module docstring for the fields)."""

    index: np.ndarray
    id: np.ndarray
    origin: np.ndarray
    level: np.ndarray
    kind: np.ndarray
    labels: np.ndarray

    def __len__(self) -> int:
        return int(self.index.shape[0])


@njit(cache=True, inline="always")
def cell_key(level, x, y, z, N):
    sh = N - level
    return (np.int64(level) << 48) | spread3(np.int64(x) >> sh) | (spread3(np.int64(y) >> sh) << 1) | (
        spread3(np.int64(z) >> sh) << 2)


@njit(cache=True)
def locate_one(x, y, z, N, nk, nv):
    """Leaf slot containing lattice point (x, y, z) (half-open cells), -2 if outside the box."""
    top = np.int64(1) << N
    if x < 0 or y < 0 or z < 0 or x >= top or y >= top or z >= top:
        return -2
    for lev in range(3, N + 1):
        v = hash_get(nk, nv, cell_key(lev, x, y, z, N), np.int32(-2))
        if v >= 0:
            return v
        if v == -2:
            return -2
    return -2


@njit(cache=True)
def locate_near(x, y, z, start, N, nk, nv):
    """Like :func:`locate_one` but probing from level ``start`` (1–2 hash probes near a 2:1 tree):
    the leaf slot if its level ≤ ``start``, ``-3`` if the leaf there is finer than ``start``,
    ``-2`` outside the box."""
    top = np.int64(1) << N
    if x < 0 or y < 0 or z < 0 or x >= top or y >= top or z >= top:
        return -2
    st = min(max(start, 3), N)
    v = hash_get(nk, nv, cell_key(st, x, y, z, N), np.int32(-2))
    if v >= 0:
        return v
    if v == -1:
        return -3
    for lev in range(st - 1, 2, -1):
        v = hash_get(nk, nv, cell_key(lev, x, y, z, N), np.int32(-2))
        if v >= 0:
            return v
    return -2


@njit(cache=True)
def locate_adjacent(x, y, z, level, N, nk, nv):
    """Slot of the leaf containing (x, y, z) if its level is ≤ ``level + 1``, else ``-1`` (also
    outside the box). Same answer as ``locate_near(x, y, z, level + 1, …)`` for neighbours of a
    level-``level`` leaf, but probes ``level`` first: most neighbours of a surface leaf have its
    level (one probe), the rest are one level coarser or finer (two probes)."""
    top = np.int64(1) << N
    if x < 0 or y < 0 or z < 0 or x >= top or y >= top or z >= top:
        return -1
    v = hash_get(nk, nv, cell_key(level, x, y, z, N), np.int32(-2))
    if v >= 0:
        return v
    if v == INTERNAL:
        if level + 1 > N:
            return -1
        v = hash_get(nk, nv, cell_key(level + 1, x, y, z, N), np.int32(-2))
        return v if v >= 0 else -1
    for lev in range(level - 1, 2, -1):
        v = hash_get(nk, nv, cell_key(lev, x, y, z, N), np.int32(-2))
        if v >= 0:
            return v
    return -1


@njit(cache=True)
def _locate_many(pts, N, nk, nv):
    out = np.empty(pts.shape[0], np.int64)
    for i in range(pts.shape[0]):
        out[i] = locate_one(pts[i, 0], pts[i, 1], pts[i, 2], N, nk, nv)
    return out


@njit(cache=True)
def _touching(slots, org, lev, N, nk, nv, max_dlev, mask):
    """Mark (in ``mask``) the leaves touching each given leaf (closed boxes share a point) with
    level ≤ own + max_dlev. Queries the 56 points around the leaf at offsets {-1, 0, h, s} per axis."""
    for k in range(slots.shape[0]):
        i = slots[k]
        s = np.int64(1) << (N - lev[i])
        h = s // 2
        for ax in range(4):
            for ay in range(4):
                for az in range(4):
                    if 0 < ax < 3 and 0 < ay < 3 and 0 < az < 3:
                        continue
                    if h == 0 and (ax == 2 or ay == 2 or az == 2):
                        continue
                    ox = (-1, 0, h, s)[ax]
                    oy = (-1, 0, h, s)[ay]
                    oz = (-1, 0, h, s)[az]
                    j = locate_near(org[i, 0] + ox, org[i, 1] + oy, org[i, 2] + oz, lev[i] + max_dlev, N, nk, nv)
                    if j >= 0 and j != i:
                        mask[j] = True


@njit(cache=True)
def _touching1(slots, org, lev, N, nk, nv, mask):
    """:func:`_touching` with ``max_dlev = 1`` by cells, not points: per face, edge and corner
    direction one probe of the same-level cell there — a leaf; internal (its children at the next
    level that touch the leaf: 4, 2 or 1 probes); or no node (one coarser leaf covers it)."""
    top = np.int64(1) << N
    for k in range(slots.shape[0]):
        i = slots[k]
        l = np.int64(lev[i])
        s = np.int64(1) << (N - l)
        h = s // 2
        for dx in range(-1, 2):
            for dy in range(-1, 2):
                for dz in range(-1, 2):
                    if dx == 0 and dy == 0 and dz == 0:
                        continue
                    x = np.int64(org[i, 0]) + dx * s
                    y = np.int64(org[i, 1]) + dy * s
                    z = np.int64(org[i, 2]) + dz * s
                    if x < 0 or y < 0 or z < 0 or x >= top or y >= top or z >= top:
                        continue
                    v = hash_get(nk, nv, cell_key(l, x, y, z, N), np.int32(-2))
                    if v >= 0:
                        mask[v] = True
                    elif v == INTERNAL:
                        if h == 0:
                            continue
                        for c in range(8):  # children on the side facing the leaf
                            bx = c & 1
                            by = (c >> 1) & 1
                            bz = (c >> 2) & 1
                            if (dx == -1 and bx == 0) or (dx == 1 and bx == 1):
                                continue
                            if (dy == -1 and by == 0) or (dy == 1 and by == 1):
                                continue
                            if (dz == -1 and bz == 0) or (dz == 1 and bz == 1):
                                continue
                            w = hash_get(nk, nv, cell_key(l + 1, x + bx * h, y + by * h, z + bz * h, N), np.int32(-2))
                            if w >= 0:
                                mask[w] = True
                    else:
                        for lv in range(l - 1, 2, -1):
                            w = hash_get(nk, nv, cell_key(lv, x, y, z, N), np.int32(-2))
                            if w >= 0:
                                mask[w] = True
                                break


@njit(cache=True)
def _compact_labels(lab):
    n = lab.shape[0]
    kind = np.zeros(n, np.uint8)
    lo = np.empty(n, np.int16)
    hi = np.empty(n, np.int16)
    case = np.zeros(n, np.uint8)
    for i in range(n):
        a = lab[i, 0]
        b = a
        third = False
        for c in range(1, 8):
            v = lab[i, c]
            if v != a and v != b:
                if a == b:
                    b = v
                else:
                    third = True
        l0 = min(a, b)
        l1 = max(a, b)
        lo[i] = l0
        hi[i] = l1
        if third:
            kind[i] = 2
        elif l0 != l1:
            kind[i] = 1
            cs = 0
            for c in range(8):
                if lab[i, c] == l1:
                    cs |= 1 << c
            case[i] = cs
    return kind, lo, hi, case


@njit(cache=True)
def finest_near(ox, oy, oz, s, N, root_max):
    """Finest level of any leaf ever placed in a root whose closed box meets the closed box
    ``[o, o + s]`` (``Forest.root_max``): no cached sample in that box is finer."""
    rs = N - 3
    best = np.int64(0)
    for rx in range(max(ox - 1, 0) >> rs, min((ox + s) >> rs, 7) + 1):
        for ry in range(max(oy - 1, 0) >> rs, min((oy + s) >> rs, 7) + 1):
            for rz in range(max(oz - 1, 0) >> rs, min((oz + s) >> rs, 7) + 1):
                best = max(best, np.int64(root_max[(rx << 6) | (ry << 3) | rz]))
    return best


@njit(cache=True)
def _half_grids(slots, org, lev, N, kind, lab, mcase, gidx, glab, ck, cv, root_max):
    """The 3×3×3 half-step grid labels of each leaf (``int16[m, 27]``, index ``a + 3b + 9c``
    along x, y, z; MISSING where not cached; corners from the compact labels), the unique keys of
    its missing points (first-seen order) and, per grid entry, the index of its missing key
    (``int32[m, 27]``, -1 where the label is known). A half-step point is a corner of leaves one
    level finer only, so where none was ever placed near the leaf (``root_max``) the cache is not
    asked: the point is new."""
    m = slots.shape[0]
    grid = np.empty((m, 27), np.int16)
    where = np.full((m, 27), -1, np.int32)
    cap = 16
    while cap < 2 * 19 * m:
        cap *= 2
    seen = np.full(cap, -1, np.int64)
    seen_at = np.empty(cap, np.int32)
    mask = cap - 1
    out = np.empty(19 * m, np.int64)
    n = 0
    for k in range(m):
        i = slots[k]
        s = np.int64(1) << (N - lev[i])
        h = s // 2
        ox = np.int64(org[i, 0])
        oy = np.int64(org[i, 1])
        oz = np.int64(org[i, 2])
        finer = finest_near(ox, oy, oz, s, N, root_max) > lev[i]
        for c in range(3):
            for b in range(3):
                for a in range(3):
                    if a != 1 and b != 1 and c != 1:
                        ci = (a >> 1) | ((b >> 1) << 1) | ((c >> 1) << 2)
                        if kind[i] == 0:
                            grid[k, a + 3 * b + 9 * c] = lab[i, 0]
                        elif kind[i] == 1:
                            grid[k, a + 3 * b + 9 * c] = lab[i, 1] if (mcase[i] >> ci) & 1 else lab[i, 0]
                        else:
                            grid[k, a + 3 * b + 9 * c] = glab[gidx[i], ci]
                        continue
                    key = ((ox + a * h) << 34) | ((oy + b * h) << 17) | (oz + c * h)
                    v = hash_get(ck, cv, key, np.int16(-32768)) if finer else np.int16(-32768)
                    grid[k, a + 3 * b + 9 * c] = v
                    if v != -32768:
                        continue
                    hh = np.uint64(key) * np.uint64(0x9E3779B97F4A7C15)
                    j = np.int64((hh >> np.uint64(29)) ^ hh) & mask
                    while True:
                        if seen[j] == key:
                            where[k, a + 3 * b + 9 * c] = seen_at[j]
                            break
                        if seen[j] == -1:
                            seen[j] = key
                            seen_at[j] = n
                            where[k, a + 3 * b + 9 * c] = n
                            out[n] = key
                            n += 1
                            break
                        j = (j + 1) & mask
    return grid, out[:n], where


@njit(cache=True)
def _fill_grids(grid, where, labels):
    """Fill the MISSING entries of :func:`_half_grids`' grids with the new points' labels."""
    for k in range(grid.shape[0]):
        for e in range(27):
            w = where[k, e]
            if w >= 0:
                grid[k, e] = labels[w]


@njit(cache=True)
def _place_geometry(slots, origins, levels, N, org, lev, alive, cid):
    for k in range(slots.shape[0]):
        i = slots[k]
        org[i, 0] = origins[k, 0]
        org[i, 1] = origins[k, 1]
        org[i, 2] = origins[k, 2]
        lev[i] = levels[k]
        alive[i] = True
        cid[i] = cell_key(levels[k], origins[k, 0], origins[k, 1], origins[k, 2], N)


@njit(cache=True)
def _place_kernel(slots, origins, levels, N, org, lev, alive, cid, ck, cv, lab):
    for k in range(slots.shape[0]):
        i = slots[k]
        l = levels[k]
        x = origins[k, 0]
        y = origins[k, 1]
        z = origins[k, 2]
        org[i, 0] = x
        org[i, 1] = y
        org[i, 2] = z
        lev[i] = l
        alive[i] = True
        cid[i] = cell_key(l, x, y, z, N)
        s = np.int64(1) << (N - l)
        for c in range(8):
            key = ((x + (c & 1) * s) << 34) | ((y + ((c >> 1) & 1) * s) << 17) | (z + ((c >> 2) & 1) * s)
            lab[k, c] = hash_get(ck, cv, key, np.int16(-32768))


@njit(cache=True)
def _label_volumes(n, alive, lev, kind, lab, mcase, gidx, glab, N):
    """Volume per label (index ``label + 4``) with each leaf's volume shared by its 8 corners."""
    top = np.int64(-4)
    for i in range(n):
        if alive[i]:
            top = max(top, np.int64(lab[i, 0]), np.int64(lab[i, 1]))
            if kind[i] == 2:
                for c in range(8):
                    top = max(top, np.int64(glab[gidx[i], c]))
    out = np.zeros(top + 5)
    for i in range(n):
        if not alive[i]:
            continue
        s = np.float64(np.int64(1) << (N - lev[i]))
        v = s * s * s / 8.0
        if kind[i] == 0:
            out[lab[i, 0] + 4] += 8 * v
        elif kind[i] == 1:
            k = 0
            m = mcase[i]
            for c in range(8):
                k += (m >> c) & 1
            out[lab[i, 1] + 4] += k * v
            out[lab[i, 0] + 4] += (8 - k) * v
        else:
            for c in range(8):
                out[glab[gidx[i], c] + 4] += v
    return out


class Forest:
    """Leaves of the octree forest in structure-of-arrays form (§3).

    Per leaf slot: ``cid`` (cell id), ``org`` int32[·,3], ``lev`` int8, ``alive`` bool, ``kind`` uint8,
    compact labels ``lab`` int16[·,2] (simple: ``lab[0]``; binary: low, high), ``mcase`` uint8 (bit i
    set ⇔ corner i has the high label), ``gidx`` int32 → ``glab`` int16[G,8] (general leaves only).
    A subdivided leaf's slot is reused by its child 0, so slots stay dense.
    """

    def __init__(self, max_level: int, *, capacity: int = 4096):
        if not (ROOT_LEVEL <= int(max_level) <= lattice.MAX_LEVEL):
            raise ValueError(f"max_level must be in [{ROOT_LEVEL}, {lattice.MAX_LEVEL}], got {max_level}")
        self.max_level = N = int(max_level)
        self.n = 0
        self._alloc(capacity)
        self.ng = 0
        self.glab = np.zeros((64, 8), np.int16)
        self.nodes = HashTable(np.int32, _NOT_FOUND, capacity * 2)
        self.cache = LabelCache(capacity * 2)
        self.subdivisions = 0
        self._N = N
        # finest level of any leaf ever placed in each root (x*64 + y*8 + z): a lattice point is in
        # ``cache`` only as a corner of such a leaf, so no sample finer than this exists in a root
        self.root_max = np.zeros(512, np.int8)

    # ---------------------------------------------------------------- storage
    def _alloc(self, cap):
        self.cid = np.zeros(cap, np.int64)
        self.org = np.zeros((cap, 3), np.int32)
        self.lev = np.zeros(cap, np.int8)
        self.alive = np.zeros(cap, bool)
        self.kind = np.zeros(cap, np.uint8)
        self.lab = np.zeros((cap, 2), np.int16)
        self.mcase = np.zeros(cap, np.uint8)
        self.gidx = np.full(cap, -1, np.int32)

    def _grow(self, need):
        cap = self.cid.shape[0]
        if need <= cap:
            return
        new = max(need, int(cap * 1.5) + 16)
        for name in ("cid", "org", "lev", "alive", "kind", "lab", "mcase", "gidx"):
            old = getattr(self, name)
            arr = np.zeros((new,) + old.shape[1:], old.dtype)
            if name == "gidx":
                arr[:] = -1
            arr[: old.shape[0]] = old
            setattr(self, name, arr)

    @property
    def nbytes(self) -> int:
        arrs = (self.cid, self.org, self.lev, self.alive, self.kind, self.lab, self.mcase, self.gidx, self.glab)
        return sum(a.nbytes for a in arrs) + self.nodes.nbytes + self.cache.nbytes

    def live(self) -> np.ndarray:
        return np.flatnonzero(self.alive[: self.n])

    def __len__(self) -> int:
        return int(self.alive[: self.n].sum())

    def size_of(self, slots) -> np.ndarray:
        return np.int64(1) << (self.max_level - self.lev[slots].astype(np.int64))

    # ---------------------------------------------------------------- labels
    def _set_labels(self, slots, labels):
        labels = np.ascontiguousarray(labels, np.int16)
        slots = np.asarray(slots, np.int64)
        kind, lo, hi, case = _compact_labels(labels)
        self.kind[slots] = kind
        self.lab[slots, 0] = lo
        self.lab[slots, 1] = hi
        self.mcase[slots] = case
        g = kind == 2
        self.gidx[slots] = -1
        if g.any():
            k = int(g.sum())
            while self.ng + k > self.glab.shape[0]:
                self.glab = np.concatenate([self.glab, np.zeros_like(self.glab)])
            self.glab[self.ng: self.ng + k] = labels[g]
            self.gidx[slots[g]] = np.arange(self.ng, self.ng + k, dtype=np.int32)
            self.ng += k

    def labels_of(self, slots) -> np.ndarray:
        """Corner labels ``int16[k,8]`` (derived from the compact storage)."""
        slots = np.asarray(slots, np.int64)
        bits = ((self.mcase[slots][:, None] >> np.arange(8, dtype=np.uint8)) & 1).astype(bool)
        out = np.where(bits, self.lab[slots, 1][:, None], self.lab[slots, 0][:, None]).astype(np.int16)
        g = self.gidx[slots] >= 0
        if g.any():
            out[g] = self.glab[self.gidx[slots][g]]
        return out

    def leaves(self, idx=None) -> Leaves:
        idx = self.live() if idx is None else np.asarray(idx, np.int64)
        return Leaves(index=idx, id=self.cid[idx].copy(), origin=self.org[idx].astype(np.int64),
                      level=self.lev[idx].astype(np.int64), kind=self.kind[idx].copy(),
                      labels=self.labels_of(idx))

    # ---------------------------------------------------------------- building
    def init_uniform(self, start_level: int, classify_points) -> None:
        """Create the leaves of a uniform level-``start_level`` grid (``≥ 3``, the roots' level)."""
        N = self.max_level
        if not (ROOT_LEVEL <= start_level <= N):
            raise ValueError(f"start_level must be in [{ROOT_LEVEL}, {N}], got {start_level}")
        if self.n:
            raise RuntimeError("forest already initialised")
        s = 1 << (N - start_level)
        k = 1 << start_level
        ax = np.arange(k + 1, dtype=np.int64) * s
        P = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1).reshape(-1, 3)
        keys = lattice.point_keys(P)
        self.cache.put(keys, classify_points(P))
        c = np.arange(k, dtype=np.int64) * s
        O = np.stack(np.meshgrid(c, c, c, indexing="ij"), -1).reshape(-1, 3)
        m = O.shape[0]
        self._grow(m)
        slots = np.arange(m)
        self.n = m
        self._place(slots, O, np.full(m, start_level, np.int64))
        # ancestors (levels 3 .. start_level-1) are internal nodes
        for lev in range(ROOT_LEVEL, start_level):
            cs = 1 << (N - lev)
            a = np.arange(1 << lev, dtype=np.int64) * cs
            A = np.stack(np.meshgrid(a, a, a, indexing="ij"), -1).reshape(-1, 3)
            self.nodes.put(lattice.cell_ids(np.full(len(A), lev), A, max_level=N), INTERNAL)

    def _place(self, slots, origins, levels, labels=None):
        """Put leaves into ``slots``; corner ``labels`` int16[k,8] looked up in the cache if not given."""
        N = self.max_level
        slots = np.ascontiguousarray(slots, np.int64)
        if labels is None:
            lab = np.empty((slots.shape[0], 8), np.int16)
            _place_kernel(slots, np.ascontiguousarray(origins, np.int64), np.ascontiguousarray(levels, np.int64), N,
                          self.org, self.lev, self.alive, self.cid, self.cache.keys_arr, self.cache.vals_arr, lab)
        else:
            lab = labels
            _place_geometry(slots, np.ascontiguousarray(origins, np.int64), np.ascontiguousarray(levels, np.int64),
                            N, self.org, self.lev, self.alive, self.cid)
        if (lab == MISSING).any():
            raise RuntimeError("leaf corner without a classification (forest invariant broken)")
        self._set_labels(slots, lab)
        self.nodes.put(self.cid[slots], slots.astype(np.int32))
        r = np.asarray(origins, np.int64) >> (N - ROOT_LEVEL)
        np.maximum.at(self.root_max, (r[:, 0] << 6) | (r[:, 1] << 3) | r[:, 2], np.asarray(levels, np.int8))

    def subdivide(self, slots, classify_points) -> np.ndarray:
        """Replace leaves by their 8 children; new corner points go to ``classify_points`` in one
        batch (lattice points ``int64[n,3]`` → ``int16[n]``). Returns the children's slots [P*8]."""
        slots = np.asarray(slots, np.int64)
        if slots.size == 0:
            return slots
        if np.unique(slots).size != slots.size:
            raise ValueError("duplicate slots in subdivide")
        if (self.lev[slots] >= self.max_level).any():
            raise ValueError("cannot subdivide a leaf at max_level")
        if not self.alive[slots].all():
            raise ValueError("cannot subdivide a dead slot")
        N = self.max_level
        grid, keys, where = _half_grids(slots, self.org, self.lev, N, self.kind, self.lab, self.mcase, self.gidx,
                                        self.glab, self.cache.keys_arr, self.cache.vals_arr, self.root_max)
        if len(keys):
            lab = np.asarray(classify_points(lattice.keys_to_points(keys)), np.int16)
            if lab.shape != (len(keys),):
                raise ValueError("classify_points returned the wrong shape")
            self.cache.put(keys, lab)
            _fill_grids(grid, where, np.ascontiguousarray(lab))
        m = slots.size
        h = (self.size_of(slots) // 2)
        org = self.org[slots].astype(np.int64)
        lev = self.lev[slots].astype(np.int64) + 1
        self.nodes.put(self.cid[slots], INTERNAL)
        child_org = (org[:, None, :] + _BITS[None] * h[:, None, None]).reshape(-1, 3)
        base = self.n
        self._grow(base + 7 * m)
        new = np.arange(base, base + 7 * m).reshape(m, 7)
        cs = np.concatenate([slots[:, None], new], axis=1).reshape(-1)
        self.n = base + 7 * m
        self._place(cs, child_org, np.repeat(lev, 8), grid[:, _CHILD_CORNER].reshape(-1, 8))
        self.subdivisions += m
        return cs

    # ---------------------------------------------------------------- queries
    def locate(self, points) -> np.ndarray:
        """Slots of the leaves containing lattice points (half-open cells; -2 outside the box)."""
        p = np.ascontiguousarray(points, np.int64).reshape(-1, 3)
        return _locate_many(p, self.max_level, self.nodes.keys_arr, self.nodes.vals_arr)

    def touching(self, slots, *, max_dlev: int = 1) -> np.ndarray:
        """Unique live leaves touching the given leaves, at most ``max_dlev`` levels finer."""
        s = np.ascontiguousarray(slots, np.int64)
        if s.size == 0:
            return s
        m = np.zeros(self.n, np.bool_)
        if max_dlev == 1:
            _touching1(s, self.org, self.lev, self.max_level, self.nodes.keys_arr, self.nodes.vals_arr, m)
        else:
            _touching(s, self.org, self.lev, self.max_level, self.nodes.keys_arr, self.nodes.vals_arr, max_dlev, m)
        return np.flatnonzero(m)

    def unique_slots(self, *arrays) -> np.ndarray:
        """Sorted union of slot arrays (mask-based, O(n))."""
        m = np.zeros(self.n, bool)
        for a in arrays:
            m[a] = True
        return np.flatnonzero(m)

    def label_volumes(self) -> dict:
        """Volume fraction per label, each leaf's volume shared equally by its 8 corners (one
        pass over the leaf arrays, no per-leaf label expansion)."""
        if self.n == 0:
            return {}
        v = _label_volumes(self.n, self.alive, self.lev, self.kind, self.lab, self.mcase, self.gidx, self.glab,
                           self.max_level)
        tot = v.sum()
        return {int(k) - 4: float(v[k] / tot) for k in np.flatnonzero(v)}

    def kind_counts(self) -> dict:
        live = self.live()
        k = np.bincount(self.kind[live], minlength=3)
        return {"simple": int(k[0]), "binary": int(k[1]), "general": int(k[2])}
