"""The 3×3×3 half-step grid of a leaf and its local sub-edges (§3.1.2): the numbering that the
transition cells (:mod:`.transition`), the per-leaf mesher (:mod:`.surface`), the domain caps
(:mod:`.boundary`) and the codec's implied transition cells share.

Grid point ``g = x + 3y + 9z`` (``x, y, z ∈ {0, 1, 2}`` in half edges; ``g = 13``, the centre,
is never sampled); the 26 samples in a fixed order (:data:`SAMPLE_G`: the 8 corners in corner
order, then the 18 optional points); sub-edges (:data:`SUB_START`, :data:`SUB_END`: grid
points, full cube edges 0–11 first, numbered like the tables' edges, then the half edges on
the cube surface); local vertex ids of a topology (``< N_SUB`` sub-edge crossings,
``GRID_V + g`` sample points, ``CENT_V + j`` loop centroids).
"""
from __future__ import annotations

import numpy as np

from ..mesh import tables as T
from ..mesh.construct import edge_vertex

ABSENT = 255  # rank of a grid point that is not sampled

GRID = np.array([(g % 3, (g // 3) % 3, g // 9) for g in range(27)], np.int64)  # half-step coords
CORNER_G = np.array([2 * (int(o[0]) + 3 * int(o[1]) + 9 * int(o[2])) for o in T.CORNER_OFFSETS], np.int64)
#: the 26 sample points in a fixed order: the 8 corners (corner order) then the 18 optional ones
_ones = (GRID == 1).sum(axis=1)
OPTIONAL_G = np.array([g for g in range(27) if _ones[g] in (1, 2)], np.int64)
SAMPLE_G = np.concatenate([CORNER_G, OPTIONAL_G])
assert SAMPLE_G.shape == (26,)
SAMPLE_OF_G = {int(g): i for i, g in enumerate(SAMPLE_G)}
SAMPLE_HALF = GRID[SAMPLE_G]  # int64[26,3] half-step offsets of the samples


def grid_index(c) -> int:
    """Grid point ``g`` of half-step coordinates ``c``."""
    return int(c[0]) + 3 * int(c[1]) + 9 * int(c[2])


def _make_subedges():
    start, end, axis, length = [], [], [], []
    # full cube edges first, numbered like the tables
    for e in range(12):
        a, b = (int(x) for x in T.EDGE_CORNERS[e])
        start.append(int(CORNER_G[a])); end.append(int(CORNER_G[b]))
        axis.append(int(T.EDGE_AXIS[e])); length.append(2)
    # half edges on the cube surface (both on border edges and inside faces)
    for g in range(27):
        c = GRID[g]
        for a in range(3):
            if c[a] == 2:
                continue
            d = c.copy(); d[a] += 1
            h = grid_index(d)
            # both endpoints on the surface, and the segment not through the interior
            others = [ax for ax in range(3) if ax != a]
            if not any(c[o] in (0, 2) for o in others):
                continue
            start.append(g); end.append(h); axis.append(a); length.append(1)
    return (np.array(start, np.int64), np.array(end, np.int64), np.array(axis, np.int64),
            np.array(length, np.int64))


SUB_START, SUB_END, SUB_AXIS, SUB_LEN = _make_subedges()
N_SUB = SUB_START.shape[0]
assert N_SUB == 60
GRID_V = N_SUB  #: vertex id of grid point g is GRID_V + g (sample points inserted on degenerate segments)
CENT_V = GRID_V + 27  #: vertex id of the centroid of loop j is CENT_V + j
SUB_OF_PAIR = {  #: local sub-edge of a crossing (mesh.construct.edge_vertex of its grid points)
    edge_vertex(int(a), int(b)): i for i, (a, b) in enumerate(zip(SUB_START, SUB_END))}


def global_subedges(origin: np.ndarray, size: np.ndarray, se: np.ndarray):
    """Lattice start ``int64[G,k,3]``, axis ``int64[G,k]``, length ``int64[G,k]`` of local sub-edges
    ``se`` of leaves (origin, size). Half-length sub-edges only occur on leaves of even size."""
    origin = np.asarray(origin, np.int64).reshape(-1, 3)
    size = np.asarray(size, np.int64)
    start2 = GRID[SUB_START[se]]
    p = origin[:, None, :] + (start2[None] * size[:, None, None]) // 2
    ax = np.broadcast_to(SUB_AXIS[se], (origin.shape[0], len(se)))
    ln = (SUB_LEN[se][None, :] * size[:, None]) // 2
    return p, ax, ln
