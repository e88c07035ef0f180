"""Surface of the current octree leaves, crack-free across cell sizes (§2, §3.1.2, §2.3).

Public face: :func:`mesh_leaves` → :class:`LeafMesh`.

Per leaf the samples are its 8 corners plus the edge midpoints / face centres that are in
the label cache (corners of finer neighbours; forest invariants 1–2). A leaf with only its
corners is a plain Marching Cubes cell (generated tables of :mod:`basinviz.mesh.tables`,
binary §2.1 / general §2.2 dissection with ``-4`` junction faces); a non-empty leaf with more
samples is a transition cell (§3.1.2, Fig. 4) built in :mod:`basinviz.octree.transition`.
Both decide each face from that face's samples alone, with the rule the cell on the other
side uses, and place each vertex once per global sub-edge
(:mod:`basinviz.octree.surface_edges`), so the union over all leaves is closed per label and
free of cracks and T-junctions.

Speed: leaves are grouped by their normalised sample pattern (label ranks, 26 bytes); the
topology of each pattern is built once and memoised, positions are assembled with numpy per
group.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import lattice
from . import transition as tr
from .surface_edges import crossing_positions, edge_keys

FINE = lattice.FINE

#: per-leaf ``cell_kind``
EMPTY, BINARY, GENERAL, TRANSITION = 0, 1, 2, 3


@dataclass(frozen=True)
class LeafMesh:
    """Triangles of a batch of leaves; leaf ``k`` owns ``offsets[k]:offsets[k+1]``.

    ``triangles int32[T,3,3]`` fine units (``lattice.FINE`` per lattice unit), right-hand
    normal into ``front``; ``front/back int16[T]``; ``kind uint8[T]`` (0 interface, 1
    junction = one side ``-4``); ``cell_kind uint8[M]`` (0 empty, 1 binary, 2 general,
    3 transition).
    """

    offsets: np.ndarray
    triangles: np.ndarray
    front: np.ndarray
    back: np.ndarray
    kind: np.ndarray
    cell_kind: np.ndarray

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


def _ranks(samples: np.ndarray, missing: int):
    """Dense label ranks per row (uint8, ``ABSENT`` where missing), labels per rank, label count."""
    M, W = samples.shape
    big = np.int32(1 << 20)
    s = np.where(samples == missing, big, samples.astype(np.int32))
    order = np.argsort(s, axis=1, kind="stable")
    srt = np.take_along_axis(s, order, axis=1)
    new = np.ones_like(srt, bool)
    new[:, 1:] = srt[:, 1:] != srt[:, :-1]
    rk = np.cumsum(new, axis=1) - 1
    ranks = np.empty_like(rk)
    np.put_along_axis(ranks, order, rk, axis=1)
    absent = s == big
    ranks[absent] = tr.ABSENT
    labmap = np.zeros((M, W), np.int16)
    rows = np.repeat(np.arange(M), W)
    labmap[rows, rk.ravel()] = np.where(srt == big, 0, srt).ravel().astype(np.int16)
    nlab = np.where(absent, -1, ranks).max(axis=1) + 1
    return ranks.astype(np.uint8), labmap, nlab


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
    ranks, labmap, nlab = _ranks(samples, cache.MISSING)
    has_opt = (samples[:, 8:] != cache.MISSING).any(axis=1)
    cell_kind = np.where(nlab <= 1, EMPTY, np.where(has_opt, TRANSITION, np.where(nlab == 2, BINARY, GENERAL)))
    cell_kind = cell_kind.astype(np.uint8)
    live = np.flatnonzero(nlab >= 2)
    counts = np.zeros(M, np.int64)
    if live.size == 0:
        return _empty(M, cell_kind)
    pats, inv = np.unique(ranks[live], axis=0, return_inverse=True)
    inv = inv.ravel()
    groups = []
    # pass 1: topologies and the global sub-edges they need
    e_p, e_ax, e_len = [], [], []
    for u in range(pats.shape[0]):
        topo = tr.pattern_topology(pats[u].tobytes())
        members = live[inv == u]
        groups.append((topo, members))
        counts[members] = topo.tris.shape[0]
        se = topo.subedges
        if se.size:
            p, ax, ln = tr.global_subedges(origin[members], size[members], se)
            e_p.append(p.reshape(-1, 3))
            e_ax.append(ax.ravel())
            e_len.append(ln.ravel())
    p_all = np.concatenate(e_p) if e_p else np.zeros((0, 3), np.int64)
    ax_all = np.concatenate(e_ax) if e_ax else np.zeros(0, np.int64)
    len_all = np.concatenate(e_len) if e_len else np.zeros(0, np.int64)
    keys = edge_keys(p_all, ax_all)
    ukeys, first, back_idx = np.unique(keys, return_index=True, return_inverse=True)
    pos_u = crossing_positions(p_all[first], ax_all[first], len_all[first], cache=cache, max_level=max_level,
                               smoothing=smoothing, edge_search=edge_search, sampler=sampler)
    pos_all = pos_u[back_idx.ravel()]
    # pass 2: assemble
    offsets = np.zeros(M + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    Tn = int(offsets[-1])
    tris = np.zeros((Tn, 3, 3), np.int64)
    front = np.zeros(Tn, np.int16)
    back = np.zeros(Tn, np.int16)
    kind = np.zeros(Tn, np.uint8)
    cursor = 0
    for topo, members in groups:
        t = topo.tris.shape[0]
        se = topo.subedges
        G = members.size
        if t == 0:
            continue
        nv = tr.CENT_V + len(topo.centroid_of)
        verts = np.zeros((G, nv, 3), np.int64)
        verts[:, se, :] = pos_all[cursor: cursor + G * se.size].reshape(G, se.size, 3)
        cursor += G * se.size
        verts[:, tr.GRID_V:tr.CENT_V, :] = (origin[members][:, None, :] * FINE
                                            + tr.GRID[None] * (size[members][:, None, None] * (FINE // 2)))
        for j, loop in enumerate(topo.centroid_of):
            verts[:, tr.CENT_V + j, :] = _centroid(verts[:, loop, :], origin[members], size[members])
        dest = offsets[members][:, None] + np.arange(t)[None, :]
        tris[dest] = verts[:, topo.tris, :]
        lm = labmap[members]
        back[dest] = lm[:, topo.back]
        fr = np.where(topo.front[None, :] < 0, topo.front[None, :], lm[:, np.maximum(topo.front, 0)])
        front[dest] = fr
        kind[dest] = topo.kind[None, :]
    return LeafMesh(offsets=offsets, triangles=tris.astype(np.int32), front=front, back=back, kind=kind,
                    cell_kind=cell_kind)


def _centroid(pts: np.ndarray, origin: np.ndarray, size: np.ndarray) -> np.ndarray:
    """Rounded mean of loop vertices (G, k, 3) kept strictly inside the leaf (fine units)."""
    c = np.floor(pts.mean(axis=1) + 0.5).astype(np.int64)
    lo = origin * FINE + 1
    hi = (origin + size[:, None]) * FINE - 1
    return np.clip(c, lo, hi)


def _empty(M, cell_kind):
    return LeafMesh(offsets=np.zeros(M + 1, np.int64), triangles=np.zeros((0, 3, 3), np.int32),
                    front=np.zeros(0, np.int16), back=np.zeros(0, np.int16), kind=np.zeros(0, np.uint8),
                    cell_kind=cell_kind)
