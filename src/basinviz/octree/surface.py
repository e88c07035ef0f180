"""Surface of the current octree leaves, crack-free across cell sizes (§2, §3.1.2, §2.3).

Public face: :func:`mesh_leaves` → :class:`LeafMesh`; the octree calls::

    res = mesh_leaves(forest.leaves(slots), cache=forest.cache, max_level=N,
                      smoothing=0.0, edge_search=0, sampler=None)
    res.offsets int64[M+1], res.triangles int32[T,3,3] (fine units), res.front/back int16[T],
    res.kind uint8[T] (0 interface, 1 junction), res.cell_kind uint8[M] (0 empty, 1 binary,
    2 general, 3 transition), res.extra_classifications (edge search)

Per leaf the samples are its 8 corners plus the edge midpoints / face centres that are in
the label cache (corners of finer neighbours; forest invariants 1–2). A leaf with only its
corners is a plain Marching Cubes cell, triangulated by the mesh engineer's numba kernel
:func:`basinviz.mesh.cells.triangulate_cells` (generated tables, binary §2.1 / general §2.2
dissection with ``-4`` junction faces); a non-empty leaf with more samples is a transition
cell (§3.1.2, Fig. 4) built in :mod:`basinviz.octree.transition`.
Both decide each face from that face's samples alone, with the rule the cell on the other
side uses, and place each vertex once per global sub-edge
(:mod:`basinviz.octree.surface_edges`), so the union over all leaves is closed per label and
free of cracks and T-junctions.

Speed: transition leaves are grouped by their normalised sample pattern (label ranks, 26
bytes); the topology of each pattern is built once per process (or read from the disk cache)
into the process-wide :data:`basinviz.octree.topology_table.TABLE` the codec shares, positions
are gathered with numpy. A crossing sub-edge with a cached point inside (a
neighbour two levels finer) raises ``ValueError`` instead of cracking.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .. import lattice
from . import topology_table as _tt
from . import transition as tr
from ..mesh import cells as _cells
from ..mesh import tables as T
from .surface_edges import crossing_shifts, edge_keys

FINE = lattice.FINE

#: per-leaf ``cell_kind``
EMPTY, BINARY, GENERAL, TRANSITION = 0, 1, 2, 3


@dataclass(frozen=True)
class LeafMesh:
    """Triangles of a batch of leaves; leaf ``k`` owns ``offsets[k]:offsets[k+1]``.

    ``triangles int32[T,3,3]`` fine units (``lattice.FINE`` per lattice unit), right-hand
    normal into ``front``; ``front/back int16[T]``; ``kind uint8[T]`` (0 interface, 1
    junction = one side ``-4``); ``cell_kind uint8[M]`` (0 empty, 1 binary, 2 general,
    3 transition); ``extra_classifications``: points edge search sent to the sampler;
    ``samples int16[M,26]``: the labels each leaf was triangulated from (``transition.SAMPLE_G``
    order, ``cache.MISSING`` where absent), ``None`` from meshers that do not give them.
    """

    offsets: np.ndarray
    triangles: np.ndarray
    front: np.ndarray
    back: np.ndarray
    kind: np.ndarray
    cell_kind: np.ndarray
    extra_classifications: int = 0  #: points edge search asked the sampler for
    samples: np.ndarray | None = None  #: int16[M,26] labels of the 26 samples per leaf

    @property
    def transition(self) -> np.ndarray:
        return self.cell_kind == TRANSITION


def leaf_samples(origin: np.ndarray, level: np.ndarray, corner_labels: np.ndarray, *, cache,
                 max_level: int) -> np.ndarray:
    """Labels of the 26 samples (``transition.SAMPLE_G`` order) per leaf: int16[M,26], MISSING absent."""
    origin = np.asarray(origin, np.int64).reshape(-1, 3)
    M = origin.shape[0]
    size = np.left_shift(np.int64(1), max_level - np.asarray(level, np.int64))
    out = np.full((M, 26), cache.MISSING, np.int16)
    out[:, :8] = corner_labels
    even = size >= 2
    if even.any():
        o = origin[even]
        h = (size[even] // 2)[:, None, None]
        pts = o[:, None, :] + tr.SAMPLE_HALF[None, 8:, :] * h
        out[even, 8:] = cache.get(lattice.point_keys(pts.reshape(-1, 3))).reshape(-1, 18)
    return out


def label_ranks(samples: np.ndarray, missing: int):
    """Dense label ranks per row (uint8, ``ABSENT`` where missing), labels per rank, label count."""
    return _ranks_kernel(np.ascontiguousarray(samples, np.int16), np.int16(missing), np.uint8(tr.ABSENT))


@njit(cache=True)
def _ranks_kernel(samples, missing, absent):
    M, W = samples.shape
    ranks = np.empty((M, W), np.uint8)
    labmap = np.zeros((M, W), np.int16)
    nlab = np.zeros(M, np.int64)
    d = np.empty(W, np.int16)
    for i in range(M):
        n = 0
        for j in range(W):  # sorted distinct labels (insertion)
            v = samples[i, j]
            if v == missing:
                continue
            k = 0
            while k < n and d[k] < v:
                k += 1
            if k < n and d[k] == v:
                continue
            for m in range(n, k, -1):
                d[m] = d[m - 1]
            d[k] = v
            n += 1
        for j in range(W):
            v = samples[i, j]
            if v == missing:
                ranks[i, j] = absent
            else:
                k = 0
                while d[k] != v:
                    k += 1
                ranks[i, j] = k
        for k in range(n):
            labmap[i, k] = d[k]
        nlab[i] = n
    return ranks, labmap, nlab


def mesh_leaves(leaves, *, cache, max_level: int, smoothing: float = 0.0, edge_search: int = 0,
                sampler=None) -> LeafMesh:
    """Triangulate a batch of leaves (``forest.leaves(idx)``: ``origin``, ``level``, ``labels``).

    ``cache``: the forest's :class:`~basinviz.octree.cache.LabelCache` (corners of current
    leaves). ``smoothing``: §2.3 factor (0 = off). ``edge_search``: bisection steps per
    intersected sub-edge (needs ``sampler(fine int64[n,3]) -> int16[n]``).
    """
    if not 0.0 <= float(smoothing) <= 4.0:
        raise ValueError(f"smoothing factor must be in [0, 4], got {smoothing}")
    origin = np.ascontiguousarray(leaves.origin, np.int64).reshape(-1, 3)
    level = np.ascontiguousarray(leaves.level, np.int64)
    M = origin.shape[0]
    size = np.left_shift(np.int64(1), max_level - level)
    samples = leaf_samples(origin, level, leaves.labels, cache=cache, max_level=max_level)
    if (samples[:, :8] == cache.MISSING).any():
        raise ValueError("a leaf corner is not classified (corner label MISSING)")
    present = samples != cache.MISSING
    first = samples[:, :1]
    mixed = ((samples != first) & present).any(axis=1)
    has_opt = present[:, 8:].any(axis=1)
    cell_kind = np.zeros(M, np.uint8)
    plain = np.flatnonzero(mixed & ~has_opt)
    trans = np.flatnonzero(mixed & has_opt)
    if plain.size:
        srt = np.sort(samples[plain, :8], axis=1)
        nl = 1 + (srt[:, 1:] != srt[:, :-1]).sum(axis=1)
        cell_kind[plain] = np.where(nl == 2, BINARY, GENERAL)
    cell_kind[trans] = TRANSITION
    if plain.size == 0 and trans.size == 0:
        return _empty(M, cell_kind, samples)
    vertex_moves = bool(smoothing) or bool(edge_search)
    # --- global sub-edges needing a vertex (one batch: edge search classifies once per step)
    parts_p, parts_ax, parts_ln = [], [], []
    if plain.size and vertex_moves:
        lab8 = samples[plain, :8]
        ec = T.EDGE_CORNERS.astype(np.int64)
        cut = lab8[:, ec[:, 0]] != lab8[:, ec[:, 1]]  # (P,12) intersected edges
        pl_own, pl_e = np.nonzero(cut)
        parts_p.append(origin[plain][pl_own] + T.CORNER_OFFSETS[ec[pl_e, 0]] * size[plain][pl_own][:, None])
        parts_ax.append(T.EDGE_AXIS.astype(np.int64)[pl_e])
        parts_ln.append(size[plain][pl_own])
    if trans.size:
        ranks, labmap, nlab = label_ranks(samples[trans], cache.MISSING)
        first_i, inv = _unique_rows(ranks)
        inv = _tt.TABLE.ids([ranks[i].tobytes() for i in first_i], strict=True)[inv]  # pattern id per leaf
        tab = _tt.TABLE.arrays  # read after ids(): holds every id above
        o_l, s_l = origin[trans], size[trans]
        own, k = _tt.expand(tab.hdr[inv, _tt.NSE])
        se = tab.se[tab.hdr[inv[own], _tt.SE_OFF] + k]
        parts_p.append(o_l[own] + (tr.GRID[tr.SUB_START[se]] * s_l[own][:, None]) // 2)
        parts_ax.append(tr.SUB_AXIS[se])
        parts_ln.append((tr.SUB_LEN[se] * s_l[own]) // 2)
        _check_sampling(parts_p[-1], parts_ax[-1], parts_ln[-1], cache)
    extra = 0
    if parts_p:
        p = np.concatenate(parts_p)
        ax = np.concatenate(parts_ax)
        ln = np.concatenate(parts_ln)
        ukeys, ufirst, uinv = np.unique(edge_keys(p, ax), return_index=True, return_inverse=True)
        sh_u, extra = crossing_shifts(p[ufirst], ax[ufirst], ln[ufirst], cache=cache, max_level=max_level,
                                      smoothing=smoothing, edge_search=edge_search, sampler=sampler)
        shift = sh_u[uinv.ravel()].astype(np.int64)
    counts = np.zeros(M, np.int64)
    pieces = []
    n_pl_entries = 0
    if plain.size:
        shifts = None
        if vertex_moves:
            shifts = np.full((plain.size, 12), 16, np.int16)
            n_pl_entries = pl_own.size
            shifts[pl_own, pl_e] = shift[:n_pl_entries]
        ct = _cells.triangulate_cells(samples[plain, :8], origin[plain], size[plain], shifts=shifts)
        counts[plain] = np.diff(ct.offsets)
        pieces.append((plain, ct.offsets, ct.tris, ct.front, ct.back, ct.kind))
    if trans.size:
        sh_tr = shift[n_pl_entries:]
        pos_entry = p[n_pl_entries:] * FINE
        pos_entry[np.arange(pos_entry.shape[0]), ax[n_pl_entries:]] += sh_tr * ln[n_pl_entries:] * (FINE // 32)
        t_off, t_tris, t_front, t_back, t_kind = _assemble(tab, inv, labmap, o_l, s_l, pos_entry)
        counts[trans] = np.diff(t_off)
        pieces.append((trans, t_off, t_tris, t_front, t_back, t_kind))
    offsets = np.zeros(M + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    Tn = int(offsets[-1])
    tris = np.empty((Tn, 3, 3), np.int32)
    front = np.empty(Tn, np.int16)
    back = np.empty(Tn, np.int16)
    kind = np.empty(Tn, np.uint8)
    for leaves_i, off, tt, fr, bk, kd in pieces:
        o2, j = _tt.expand(np.diff(off))
        dest = offsets[leaves_i[o2]] + j
        tris[dest] = tt
        front[dest] = fr
        back[dest] = bk
        kind[dest] = kd
    return LeafMesh(offsets=offsets, triangles=tris, front=front, back=back, kind=kind, cell_kind=cell_kind,
                    extra_classifications=int(extra), samples=samples)


def _check_sampling(p, ax, ln, cache):
    """A crossing sub-edge must be a *global* sub-edge (no cached point inside it); otherwise a
    neighbour is more than one level finer (forest invariant 2) and the surface would crack."""
    long = ln >= 2
    if not long.any():
        return
    mid = p[long].copy()
    mid[np.arange(mid.shape[0]), ax[long]] += ln[long] // 2
    bad = cache.get(lattice.point_keys(mid)) != cache.MISSING
    if bad.any():
        q = mid[np.flatnonzero(bad)[0]]
        raise ValueError(f"leaf sampled finer than its 3×3 face grids at lattice point {q.tolist()}: a neighbour "
                         "is more than one level finer (2:1 balance, forest invariant 2)")


_NUDGE = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1), (1, 1, 0), (0, 1, 1),
                   (1, 0, 1), (-1, -1, 0), (0, -1, -1), (-1, 0, -1)], np.int64)


def _separate_centroids(cand, toff, ntri, ncent, cent_base, P, V, cpos, o_l, s_l):
    """In a leaf with several loops, a centroid vertex must not lie on another triangle's edge
    nor on another vertex (a T-junction inside the cell): nudge it by one fine unit until it
    does not (rare; the leaves here are few)."""
    for l in cand.tolist():
        a, b = int(toff[l]), int(toff[l] + ntri[l])
        lo = o_l[l] * FINE + 1
        hi = (o_l[l] + s_l[l]) * FINE - 1
        for j in range(int(ncent[l])):
            cid = tr.CENT_V + j
            g = int(cent_base[l] + j)
            ids = V[a:b]
            own = (ids == cid)
            others = ~own.any(axis=1)
            for attempt in range(len(_NUDGE) + 1):
                c = cpos[g]
                T3 = P[a:b][others]
                u = T3.reshape(-1, 3)
                hit = (u == c).all(axis=1).any()
                if not hit and T3.size:
                    e0 = np.concatenate([T3[:, 0], T3[:, 1], T3[:, 2]])
                    e1 = np.concatenate([T3[:, 1], T3[:, 2], T3[:, 0]])
                    d = e1 - e0
                    q = c - e0
                    col = (np.cross(d, q) == 0).all(axis=1)
                    t = (q * d).sum(axis=1)
                    hit = (col & (t > 0) & (t < (d * d).sum(axis=1))).any()
                if not hit or attempt == len(_NUDGE):
                    break
                cpos[g] = np.clip(cpos[g] + _NUDGE[attempt], lo, hi)
                blk = P[a:b]
                blk[own] = cpos[g]
                P[a:b] = blk


def _assemble(tab, inv, labmap, o_l, s_l, pos_entry):
    """Triangles of transition leaves from their pattern topologies (vectorised gathers on a
    :class:`~basinviz.octree.topology_table.Tables` snapshot)."""
    h = tab.hdr[inv]
    nse, ntri, ncent = h[:, _tt.NSE], h[:, _tt.NTRI], h[:, _tt.NCENT]
    entry_base = np.cumsum(nse) - nse

    def vpos(leaf, vid):
        """Fine positions of local vertices ``vid < CENT_V`` of leaves ``leaf``."""
        out = np.empty((vid.shape[0], 3), np.int64)
        cr = vid < tr.N_SUB
        if cr.any():
            lf = leaf[cr]
            out[cr] = pos_entry[entry_base[lf] + tab.se_local[inv[lf], vid[cr]]]
        gp = ~cr
        if gp.any():
            lf = leaf[gp]
            out[gp] = o_l[lf] * FINE + tr.GRID[vid[gp] - tr.GRID_V] * (s_l[lf][:, None] * (FINE // 2))
        return out

    # loop centroids
    c_own, c_j = _tt.expand(ncent)
    cid = h[c_own, _tt.CENT_OFF] + c_j  # global centroid template id
    cent_base = np.cumsum(ncent) - ncent
    if cid.size:
        nmem = tab.cent[cid, 0]
        m_own, m_k = _tt.expand(nmem)
        mv = tab.mem[tab.cent[cid[m_own], 1] + m_k]
        mp = vpos(c_own[m_own], mv)
        starts = np.cumsum(nmem) - nmem
        csum = np.add.reduceat(mp, starts, axis=0)
        n = nmem[:, None]
        cpos = (2 * csum + n) // (2 * n)  # round half up, exact integers (docs/FORMAT.md fan centre)
        lo = o_l[c_own] * FINE + 1
        hi = (o_l[c_own] + s_l[c_own][:, None]) * FINE - 1
        cpos = np.clip(cpos, lo, hi)
    else:
        cpos = np.zeros((0, 3), np.int64)
    # triangles
    t_own, t_j = _tt.expand(ntri)
    rows = tab.tri[h[t_own, _tt.TRI_OFF] + t_j]  # v0 v1 v2 back front kind
    v = rows[:, :3].ravel()
    lf3 = np.repeat(t_own, 3)
    pos = np.empty((v.shape[0], 3), np.int64)
    isc = v >= tr.CENT_V
    pos[~isc] = vpos(lf3[~isc], v[~isc])
    if isc.any():
        pos[isc] = cpos[cent_base[lf3[isc]] + (v[isc] - tr.CENT_V)]
    cand = np.flatnonzero(tab.check[inv])
    if cand.size:
        toff = np.cumsum(ntri) - ntri
        _separate_centroids(cand, toff, ntri, ncent, cent_base, pos.reshape(-1, 3, 3), rows[:, :3], cpos, o_l, s_l)
    lm = labmap[t_own]
    rr = np.arange(t_own.size)
    back = lm[rr, rows[:, 3]]
    fr = rows[:, 4]
    front = np.where(fr < 0, fr, lm[rr, np.maximum(fr, 0)]).astype(np.int16)
    offsets = np.zeros(inv.size + 1, np.int64)
    np.cumsum(ntri, out=offsets[1:])
    return offsets, pos.reshape(-1, 3, 3), front, back.astype(np.int16), rows[:, 5].astype(np.uint8)


def _unique_rows(ranks: np.ndarray):
    """(index of the first row of each distinct pattern, pattern index per row)."""
    r = np.ascontiguousarray(ranks)
    h = np.zeros(r.shape[0], np.uint64)
    for j in range(r.shape[1]):  # FNV-style hash of the 26 bytes
        h = (h ^ r[:, j].astype(np.uint64)) * np.uint64(0x100000001B3)
    _, first_i, inv = np.unique(h, return_index=True, return_inverse=True)
    inv = inv.ravel()
    if not np.array_equal(r[first_i][inv], r):  # a hash collision: exact (slower) path
        rows = r.view(np.dtype((np.void, r.shape[1]))).ravel()
        _, first_i, inv = np.unique(rows, return_index=True, return_inverse=True)
        inv = inv.ravel()
    return first_i, inv


def _empty(M, cell_kind, samples=None):
    return LeafMesh(offsets=np.zeros(M + 1, np.int64), triangles=np.zeros((0, 3, 3), np.int32),
                    front=np.zeros(0, np.int16), back=np.zeros(0, np.int16), kind=np.zeros(0, np.uint8),
                    cell_kind=cell_kind, samples=samples)
