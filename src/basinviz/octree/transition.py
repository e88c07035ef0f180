"""Local surface topology of one leaf from its boundary samples (§2.1, §2.2, §3.1.2 Fig. 4).

A leaf is described by the labels at the points of its **3×3×3 half-step grid** that exist
(``g = x + 3y + 9z``, ``x, y, z ∈ {0, 1, 2}`` in half edges; ``g = 13``, the centre, never
exists): the 8 corners always, an edge midpoint or face centre iff it is a corner of a finer
neighbour (docs: ``forest.py`` invariant 2). A leaf with only its 8 corners is a plain
Marching Cubes cell (:func:`basinviz.mesh.cells.triangulate_cells`, the generated tables); any
other non-empty leaf is a **transition cell** built constructively with
:mod:`basinviz.mesh.construct` (face polygons → directed segments → closed loops):

* every face is cut into the polygons both leaves sharing it see alike: one polygon (its 4
  corners plus the present edge midpoints, ccw from outside) when the face centre is absent,
  else the 4 quads of the 3×3 grid;
* per polygon and label ``L`` (``L`` inside vs the rest, like the §2.2 dissection) the
  **polygon rule**: when ``L`` forms several runs around the polygon it is *connected* iff
  ``L`` is the smallest label that forms several runs. On a plain quad this is exactly the
  face-ambiguity rule of docs/ARCHITECTURE.md, so a transition cell agrees with a table cell,
  and on any polygon the two labels of a binary polygon decide alike;
* a loop is fanned from its smallest vertex that shares no cube-face plane with any
  non-adjacent loop vertex (so every chord runs strictly inside the cell and no fan triangle
  can degenerate, whatever the smoothing shifts); when some loop of the cell has no such
  vertex, every loop of that cell is fanned from a **centroid vertex** (rounded to fine
  units, strictly inside the cell) instead, so an interior vertex never lies on a chord.
  Either way no triangle edge lies in a cell face except the face segments themselves — no
  T-junctions with the finer neighbours;
* with ≥ 3 labels every label is dissected; a loop of ``L`` equal to the reversed loop of
  ``M`` is emitted once (``back = L``, ``front = M``), unmatched loops get ``front = -4``.

Surface vertices are named by **local sub-edges** (:mod:`.half_grid`: :data:`SUB_START`, :data:`SUB_END`: grid
points, full cube edges 0–11 first, numbered like the tables' edges); the crossing sits on
the sub-edge (its midpoint unless smoothed / edge-searched), which is the finer neighbour's
own cell edge, so both cells place the vertex alike.

:func:`pattern_topology` maps a normalised pattern (rank of each sample's label, 255 where
absent) to a :class:`Topology`; it is memoised (transition patterns repeat a lot), per process
and across processes on disk (:mod:`basinviz.octree.pattern_cache`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..mesh import tables as T
from ..mesh.construct import chain_loops, polygon_segments
from .half_grid import (ABSENT, CENT_V, CORNER_G, GRID, GRID_V, N_SUB, OPTIONAL_G, SAMPLE_G, SAMPLE_HALF,  # noqa: F401
                        SUB_AXIS, SUB_END, SUB_LEN, SUB_OF_PAIR, SUB_START, global_subedges, grid_index)
from .pattern_cache import CACHE as _DISK


def _face_polygons(present: np.ndarray):
    """Per face: list of polygons (grid-point lists ccw from outside) for a presence mask[27]."""
    out = []
    for f in range(6):
        cs = [int(CORNER_G[c]) for c in T.FACE_CORNERS[f]]
        mids = [grid_index((GRID[cs[k]] + GRID[cs[(k + 1) % 4]]) // 2) for k in range(4)]
        centre = grid_index(sum(GRID[c] for c in cs) // 4)
        if present[centre]:
            polys = [[cs[k], mids[k], centre, mids[(k - 1) % 4]] for k in range(4)]
        else:
            poly = []
            for k in range(4):
                poly.append(cs[k])
                if present[mids[k]]:
                    poly.append(mids[k])
            polys = [poly]
        out.append(polys)
    return out


def _runs(labels: list) -> dict:
    """Number of maximal cyclic runs of each label around a polygon."""
    n = len(labels)
    runs: dict = {}
    for k in range(n):
        if labels[k] != labels[k - 1]:
            runs[labels[k]] = runs.get(labels[k], 0) + 1
    if not runs:  # homogeneous
        runs[labels[0]] = 1
    return runs


def polygon_connected(labels: list, label) -> bool:
    """The polygon rule: ``label`` with several runs is connected iff it is the smallest such label.

    On a quad this is the face-ambiguity rule of docs/ARCHITECTURE.md (other diagonal of two
    labels → connected; of one label ``Q`` → the smaller of ``label``, ``Q``)."""
    runs = _runs(labels)
    multi = [q for q, r in runs.items() if r >= 2]
    return bool(multi) and label == min(multi) and runs.get(label, 0) >= 2


@dataclass(frozen=True)
class Topology:
    """Triangles of one pattern in local vertex ids.

    Vertex ids ``< N_SUB`` are sub-edge crossings, ``GRID_V + g`` the sample point ``g``,
    ``CENT_V + j`` the centroid of loop ``j`` (``centroid_of[j]``: vertex ids of that loop). ``back``/``front`` are label ranks
    (``-4`` = not-defined region); ``kind`` 0 interface, 1 junction.
    """

    tris: np.ndarray  # int64[t,3]
    back: np.ndarray  # int64[t]
    front: np.ndarray  # int64[t] (rank, or labels.UNDEFINED)
    kind: np.ndarray  # uint8[t]
    centroid_of: tuple  # tuple of int64 arrays
    subedges: np.ndarray  # sorted unique sub-edge ids used


UNDEFINED = -4
_MEMO: dict = {}


def memo_size(*, clear: bool = False) -> int:
    """Topologies memoised by :func:`pattern_topology` (``clear``: drop them first; the table and
    the disk cache keep every row, so dropping costs a rebuild of the Python objects only)."""
    if clear:
        _MEMO.clear()
    return len(_MEMO)


def degenerate_through(v, w):
    """Grid point ``g`` if the segment between crossings ``v``, ``w`` (corner-id pairs) runs along a
    straight polygon side through the sample point ``g`` (a one-point run cut off), else None."""
    common = set(v) & set(w)
    if len(common) != 1:
        return None
    g = common.pop()
    x = v[0] if v[1] == g else v[1]
    y = w[0] if w[1] == g else w[1]
    if (GRID[x] + GRID[y] == 2 * GRID[g]).all():
        return g
    return None


def _loops_for(polys, rank_of_g, L):
    """Loops of dissection ``L`` as local vertex ids. A segment along a straight side through a
    one-point run gets that sample point as a vertex (so caps / neighbours meet it without a
    T-junction); a loop of only such segments (2 crossings) bounds nothing and is dropped."""
    segs = []
    for poly in polys:
        labs = [rank_of_g[g] for g in poly]
        ins = [lab == L for lab in labs]
        segs.extend(polygon_segments(poly, ins, polygon_connected(labs, L)))
    out = []
    for lp in chain_loops(segs):
        if len(lp) < 3:
            continue
        ids = []
        for k, v in enumerate(lp):
            ids.append(SUB_OF_PAIR[v])
            g = degenerate_through(v, lp[(k + 1) % len(lp)])
            if g is not None:
                ids.append(GRID_V + g)
        out.append(ids)
    return out


def _canon_loop(lp):
    """(key of the loop, key of the same loop reversed) — cyclic sequences of vertex ids."""
    def canon(x):
        i = x.index(min(x))
        return tuple(x[i:] + x[:i])
    lp = list(lp)
    return canon(lp), canon(lp[::-1])


def _pair(per_label, labels_here, dissect, canon):
    """Emit each item once: (item, back, front, kind); an item of ``L`` equal to the reversed item
    of ``M`` is merged (front = M), unmatched items of a ≥3-label cell get front = -4 (§2.2)."""
    if len(labels_here) == 2:
        return [(it, labels_here[0], labels_here[1], 0) for it in per_label[dissect[0]]]
    avail: dict = {}
    for L in dissect:
        for it in per_label[L]:
            avail.setdefault(canon(it)[0], []).append(L)
    out = []
    for L in dissect:
        for it in per_label[L]:
            key, rkey = canon(it)
            if L not in avail.get(key, ()):
                continue  # consumed as the partner of an earlier label
            avail[key].remove(L)
            partners = avail.get(rkey, [])
            if partners:
                M = partners.pop(0)
                out.append((it, L, M, 0))
            else:
                out.append((it, L, UNDEFINED, 1))
    return out


def _planes(v: int) -> frozenset:
    """Cube-face planes ``(axis, 0|2)`` that contain local vertex ``v`` wherever it slides on
    its sub-edge (a grid point: the planes through it)."""
    if v < N_SUB:
        a, b = GRID[SUB_START[v]], GRID[SUB_END[v]]
    else:
        a = b = GRID[v - GRID_V]
    return frozenset((ax, int(a[ax])) for ax in range(3) if a[ax] == b[ax] and a[ax] in (0, 2))


_PLANES = [_planes(v) for v in range(CENT_V)]


def _fan_root(loop):
    """Index of the smallest loop vertex that shares no cube-face plane with any vertex not
    adjacent to it in the loop, or None. Fanning from it puts every chord strictly inside the
    cell (no chord in a face: no T-junction, no triangle in a face) and no fan triangle can be
    degenerate whatever the vertices' shifts along their sub-edges (each triangle has a face
    segment and an apex off that face's plane)."""
    k = len(loop)
    if k == 3:
        return 0
    for r in sorted(range(k), key=lambda i: loop[i]):
        pv = _PLANES[loop[r]]
        if all(not (pv & _PLANES[loop[(r + d) % k]]) for d in range(2, k - 1)):
            return r
    return None


def pattern_topology(pattern: bytes) -> Topology:
    """Topology of a leaf whose 26 samples (``SAMPLE_G`` order) have label ranks ``pattern``."""
    topo = _MEMO.get(pattern)
    if topo is None:
        pattern = bytes(pattern)
        topo = _DISK.get(pattern)
        if topo is None:
            topo = build_topology(np.frombuffer(pattern, np.uint8))
            _DISK.add(pattern, topo)
        _MEMO[pattern] = topo
    return topo


def build_topology(ranks: np.ndarray) -> Topology:
    """The topology of ``ranks`` (26 label ranks, ``SAMPLE_G`` order) built afresh, no memo (§3.1.2)."""
    rank_of_g = {int(g): int(r) for g, r in zip(SAMPLE_G, ranks) if r != ABSENT}
    present = np.zeros(27, bool)
    present[list(rank_of_g)] = True
    labels_here = sorted(set(rank_of_g.values()))
    plain = not present[OPTIONAL_G].any()
    dissect = labels_here[:1] if len(labels_here) == 2 else labels_here
    tris, back, front, kind = [], [], [], []
    if plain:
        raise ValueError("plain cells (only corner samples) use basinviz.mesh.cells.triangulate_cells")
    polys = [p for fp in _face_polygons(present) for p in fp]
    per_label = {L: _loops_for(polys, rank_of_g, L) for L in dissect}
    cents = []
    loops = _pair(per_label, labels_here, dissect, _canon_loop)
    # root fans only when every loop of the cell has a root: then the cell has no interior
    # vertex, and its chords (strictly inside the cell) cannot pass through any vertex
    use_roots = all(_fan_root(list(reversed(lp))) is not None for lp, *_ in loops)

    def fan(lp):
        """Triangles of one loop (normal out of its inside label): root fan, else centroid fan."""
        rev = list(reversed(lp))
        r = _fan_root(rev) if (use_roots or len(rev) == 3) else None
        if r is not None:
            o = rev[r:] + rev[:r]
            return [(o[0], o[i], o[i + 1]) for i in range(1, len(o) - 1)]
        c = CENT_V + len(cents)
        cents.append(np.array(lp, np.int64))
        return [(c, rev[i], rev[(i + 1) % len(rev)]) for i in range(len(rev))]

    def emit(vt, b, fr, kd):
        tris.extend(vt)
        back.extend([b] * len(vt)); front.extend([fr] * len(vt)); kind.extend([kd] * len(vt))

    # identical loops of two labels: one triangulation, emitted once
    for lp, b, fr, kd in loops:
        if fr != UNDEFINED:
            emit(fan(lp), b, fr, kd)
    # the other loops of a ≥ 3-label cell: triangulate, then pair equal triangles (§2.2)
    rest = {L: [] for L in dissect}
    for lp, b, fr, kd in loops:
        if fr == UNDEFINED:
            rest[b].extend(fan(lp))
    for t, b, fr, kd in _pair(rest, labels_here, dissect, _canon_loop):
        emit([t], b, fr, kd)
    used_sub = sorted({v for t in tris for v in t if v < N_SUB} | {v for c in cents for v in c if v < N_SUB})
    return Topology(
        tris=np.array(tris, np.int64).reshape(-1, 3),
        back=np.array(back, np.int64),
        front=np.array(front, np.int64),
        kind=np.array(kind, np.uint8),
        centroid_of=tuple(cents),
        subedges=np.array(used_sub, np.int64),
    )
