"""``junctions="split"``: exact resolution of general cells (§2.2) without "not defined" faces.

The paper's dissection leaves a not-defined region (-4) where three or more labels meet in a
cell. Here a general cell (≥ 3 labels) is instead partitioned into one cone per label from
the **cell centre**: on every face the table's segments split the face into label regions
(face-ambiguity rule as everywhere); a not-defined polygon left on a face (three or four
labels cut off at its corners) is given to the smallest of those labels
(:func:`boundary.split_square` with ``split=True``; a face-centre vertex would be collinear
with opposite edge mid-points). Every segment between two label regions on the cell
boundary becomes one triangle with the cell centre, ``back`` = smaller label, normal towards
the larger.

Both cells sharing a face see the same labels, so they split it alike (binary neighbours
only meet faces with ≤ 2 labels, which have no not-defined polygon); the domain-box caps
use the same split. Every label's surface stays closed, and no face has a -4 side.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import tables as T
from .boundary import split_square
from .volume import general_cells

FINE = 32


@lru_cache(maxsize=65536)
def face_interfaces(l4: tuple) -> tuple:
    """Interface segments of one face (labels ccw seen from outside the cell):
    ``((p, q, A, B), …)`` with A < B, A on the left of p→q; code 4+k = mid-point of face edge k."""
    edges = {}
    for lab, poly in split_square(np.array(l4, np.int16), split=True):
        n = len(poly)
        for i in range(n):
            edges[(poly[i], poly[(i + 1) % n])] = lab
    out = []
    for (p, q), a in edges.items():
        b = edges.get((q, p))
        if b is not None and a < b:
            out.append((p, q, a, b))
    return tuple(sorted(out))


def split_cell(l8, origin, size: int = 1) -> list:
    """Triangles of one general cell as ``(v0, v1, v2, back, front)`` with vertex keys
    ``("e", (x, y, z), axis)`` (the cell edge starting at lattice point (x, y, z)) or
    ``("c", origin)``, the cell's apex vertex (placed by :func:`apex_position`). Cell-local:
    the octree can call it per general leaf (``size`` in lattice units)."""
    o = np.asarray(origin, np.int64)
    centre = ("c", tuple(int(v) for v in o))
    tris = []
    for f in range(6):
        cs = [int(c) for c in T.FACE_CORNERS[f]]
        l4 = tuple(int(l8[c]) for c in cs)
        if len(set(l4)) == 1:
            continue
        def key(code):
            e = int(T.FACE_EDGES[f][code - 4])
            start = o + size * T.CORNER_OFFSETS[T.EDGE_CORNERS[e, 0]]
            return ("e", tuple(int(v) for v in start), int(T.EDGE_AXIS[e]))

        for p, q, A, B in face_interfaces(l4):
            tris.append((centre, key(q), key(p), A, B))
    return tris


def apex_position(origin, size, vertex_fine):
    """The apex of a split cell: the mean of its surface vertices (fine units), rounded and
    clamped 1/32 of the edge inside the cell, so no cone triangle is degenerate or lies in a
    face. Near the junction line, the cones then follow the surfaces closely."""
    o = np.asarray(origin, np.int64) * FINE
    m = np.rint(np.asarray(vertex_fine, np.float64).mean(axis=0)).astype(np.int64)
    return np.clip(m, o + size, o + (FINE - 1) * size)


def split_junction_cells(lab, bits, numbering, fine):
    """All general cells of a uniform volume, split (see module doc). Returns ``(refs
    int64[T,3], extras int64[E,3] fine coords, back int16[T], front int16[T], n_cells)``;
    ``refs >= 0`` are interior (lattice-edge) vertex ids, ``refs < 0`` extra vertex ``-1 - ref``."""
    from .extract import edge_vertex_ids

    origins, labs = general_cells(lab, bits)
    edge_pts, edge_ax = [], []
    refs, back, front = [], [], []
    for ci, (o, l8) in enumerate(zip(origins, labs)):
        for tri in split_cell(l8, o):
            r = []
            for k in tri[:3]:
                if k[0] == "e":
                    r.append(len(edge_pts))
                    edge_pts.append(k[1])
                    edge_ax.append(k[2])
                else:
                    r.append(-1 - ci)  # apex of cell ci
            refs.append(r)
            back.append(tri[3])
            front.append(tri[4])
    if not refs:
        z = np.zeros((0, 3), np.int64)
        return z, z.copy(), np.zeros(0, np.int16), np.zeros(0, np.int16), len(origins)
    refs = np.array(refs, np.int64)
    vids = edge_vertex_ids(np.array(edge_pts, np.int64), np.array(edge_ax, np.int64), bits, numbering)
    pos = refs >= 0
    refs[pos] = vids[refs[pos]]
    # apex per cell: mean of the cell's distinct surface vertices (every triangle has the apex first)
    cell = -1 - refs[:, 0]
    pairs = np.unique(np.concatenate([np.stack([cell, refs[:, 1]], 1), np.stack([cell, refs[:, 2]], 1)]), axis=0)
    sums = np.zeros((len(origins), 3), np.float64)
    np.add.at(sums, pairs[:, 0], fine[pairs[:, 1]])
    cnt = np.bincount(pairs[:, 0], minlength=len(origins))
    mean = np.rint(sums / np.maximum(cnt, 1)[:, None]).astype(np.int64)
    o = origins * FINE
    ext = np.clip(mean, o + 1, o + FINE - 1)
    return refs, ext, np.array(back, np.int16), np.array(front, np.int16), len(origins)
