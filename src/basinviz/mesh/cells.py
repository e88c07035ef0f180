"""Cell-local surface kernels: binary cells (§2.1) and general cells (§2.2), numba-vectorised.

One cell = 8 corner labels (corner ``i`` at offset ``(i&1, i>>1&1, i>>2&1)``), a lattice
origin and an edge length in lattice units. The triangles of a cell come from the generated
table of :mod:`basinviz.mesh.tables`:

* **binary cell** (two labels ``A < B``): ``case = corners == A``, all ambiguous faces
  connected for ``A`` (``face_bits = 63``); ``back = A``, ``front = B``.
* **general cell** (three or more labels): for each label ``L`` present, the dissection
  "``L`` inside, rest outside" with face bits from the face-ambiguity rule evaluated on the
  full labels of each face (docs/ARCHITECTURE.md); every duplicate pair (the same edge
  triple from two dissections, necessarily of opposite orientation) is merged into one
  triangle with ``back = min(L, M)``, ``front = max``; unmatched triangles keep ``back = L``
  and get ``front = -4`` (``labels.UNDEFINED``, kind 1 "junction").

Vertices sit on cell edges at ``shift/32`` of the edge from the edge's start corner
(``shift`` 1..31, default 16 = midpoint, §3.3); in fine units (``lattice * 32``) a vertex is
``origin*32 + corner_offset*size*32`` plus ``shift*size`` along the edge axis.

Public API: :func:`triangulate_cells` (vectorised over cells, the octree's entry point),
:func:`cell_triangle_edges` (one cell, edge ids only), :func:`face_bits_for` (the rule).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from ..labels import UNDEFINED
from . import tables as T

MAX_CELL_TRIS = 96  # 8 dissections × ≤ 10 triangles, with room
FINE = 32

_FACE_CORNERS = np.ascontiguousarray(T.FACE_CORNERS)
_FACE_EDGES = np.ascontiguousarray(T.FACE_EDGES)
_EDGE_CORNERS = np.ascontiguousarray(T.EDGE_CORNERS)
_EDGE_AXIS = np.ascontiguousarray(T.EDGE_AXIS)
_CORNER_OFF = np.ascontiguousarray(T.CORNER_OFFSETS)
_TRI_COUNT = np.ascontiguousarray(T.TRI_COUNT)
_TRI_EDGES = np.ascontiguousarray(T.TRI_EDGES)


@njit(cache=True, inline="always")
def _face_bits(lab, L, face_corners):
    """Face bits of the dissection ``L`` inside: bit f set when L is connected across face f."""
    fb = 0
    for f in range(6):
        l0 = lab[face_corners[f, 0]]
        l1 = lab[face_corners[f, 1]]
        l2 = lab[face_corners[f, 2]]
        l3 = lab[face_corners[f, 3]]
        if l0 == L and l2 == L and l1 != L and l3 != L:
            p, q = l1, l3
        elif l1 == L and l3 == L and l0 != L and l2 != L:
            p, q = l0, l2
        else:
            continue
        if p != q or L < p:
            fb |= 1 << f
    return fb


@njit(cache=True)
def cell_tris(lab, face_corners, tri_count, tri_edges, out_e, out_back, out_front, out_kind):
    """Triangles of one cell into the output buffers; returns their number (§2.1, §2.2).

    ``out_e`` int8[K,3] edge ids; kind 0 interface, 1 junction (front = -4).
    """
    a = lab[0]
    b = a
    nd = 1
    distinct = np.empty(8, np.int16)
    distinct[0] = a
    for i in range(1, 8):
        v = lab[i]
        seen = False
        for j in range(nd):
            if distinct[j] == v:
                seen = True
                break
        if not seen:
            distinct[nd] = v
            nd += 1
    if nd == 1:
        return 0
    if nd == 2:
        a = min(distinct[0], distinct[1])
        b = max(distinct[0], distinct[1])
        case = 0
        for i in range(8):
            if lab[i] == a:
                case |= 1 << i
        idx = case * 64 + 63
        n = tri_count[idx]
        for t in range(n):
            out_e[t, 0] = tri_edges[idx, t, 0]
            out_e[t, 1] = tri_edges[idx, t, 1]
            out_e[t, 2] = tri_edges[idx, t, 2]
            out_back[t] = a
            out_front[t] = b
            out_kind[t] = 0
        return n
    # general cell: one dissection per label
    ne = 0
    tmp_e = np.empty((MAX_CELL_TRIS, 3), np.int8)
    owner = np.empty(MAX_CELL_TRIS, np.int16)
    mask = np.empty(MAX_CELL_TRIS, np.int32)
    for d in range(nd):
        L = distinct[d]
        case = 0
        for i in range(8):
            if lab[i] == L:
                case |= 1 << i
        idx = case * 64 + _face_bits(lab, L, face_corners)
        for t in range(tri_count[idx]):
            e0 = tri_edges[idx, t, 0]
            e1 = tri_edges[idx, t, 1]
            e2 = tri_edges[idx, t, 2]
            tmp_e[ne, 0] = e0
            tmp_e[ne, 1] = e1
            tmp_e[ne, 2] = e2
            owner[ne] = L
            mask[ne] = (1 << e0) | (1 << e1) | (1 << e2)
            ne += 1
    matched = np.full(ne, -1, np.int32)
    for i in range(ne):
        if matched[i] >= 0:
            continue
        for j in range(i + 1, ne):
            if matched[j] < 0 and mask[j] == mask[i] and owner[j] != owner[i]:
                matched[i] = j
                matched[j] = i
                break
    n = 0
    for i in range(ne):
        j = matched[i]
        if j >= 0:
            if owner[i] > owner[j]:
                continue  # emitted from the smaller label's dissection
            out_back[n] = owner[i]
            out_front[n] = owner[j]
            out_kind[n] = 0
        else:
            out_back[n] = owner[i]
            out_front[n] = UNDEFINED
            out_kind[n] = 1
        out_e[n, 0] = tmp_e[i, 0]
        out_e[n, 1] = tmp_e[i, 1]
        out_e[n, 2] = tmp_e[i, 2]
        n += 1
    return n


_CHUNK = 512  # cells per parallel chunk: the per-cell scratch is allocated once per chunk


@njit(cache=True, parallel=True)
def _count_cells(labels, face_corners, tri_count, tri_edges):
    m = labels.shape[0]
    counts = np.zeros(m, np.int64)
    for ch in prange((m + _CHUNK - 1) // _CHUNK):
        e = np.empty((MAX_CELL_TRIS, 3), np.int8)
        bk = np.empty(MAX_CELL_TRIS, np.int16)
        fr = np.empty(MAX_CELL_TRIS, np.int16)
        kd = np.empty(MAX_CELL_TRIS, np.uint8)
        for c in range(ch * _CHUNK, min(m, (ch + 1) * _CHUNK)):
            counts[c] = cell_tris(labels[c], face_corners, tri_count, tri_edges, e, bk, fr, kd)
    return counts


@njit(cache=True, parallel=True)
def _emit_cells(labels, origins, sizes, shifts, offsets, face_corners, tri_count, tri_edges, edge_corners,
                edge_axis, corner_off, tris, edges, back, front, kind, cell):
    m = labels.shape[0]
    for ch in prange((m + _CHUNK - 1) // _CHUNK):
        e = np.empty((MAX_CELL_TRIS, 3), np.int8)
        bk = np.empty(MAX_CELL_TRIS, np.int16)
        fr = np.empty(MAX_CELL_TRIS, np.int16)
        kd = np.empty(MAX_CELL_TRIS, np.uint8)
        for c in range(ch * _CHUNK, min(m, (ch + 1) * _CHUNK)):
            o = offsets[c]
            n = offsets[c + 1] - o
            if n == 0:
                continue
            cell_tris(labels[c], face_corners, tri_count, tri_edges, e, bk, fr, kd)
            s = sizes[c]
            for t in range(n):
                for k in range(3):
                    ed = e[t, k]
                    sc = edge_corners[ed, 0]
                    ax = edge_axis[ed]
                    for d in range(3):
                        tris[o + t, k, d] = origins[c, d] * FINE + corner_off[sc, d] * s * FINE
                    tris[o + t, k, ax] += shifts[c, ed] * s
                    edges[o + t, k] = ed
                back[o + t] = bk[t]
                front[o + t] = fr[t]
                kind[o + t] = kd[t]
                cell[o + t] = c


@dataclass(frozen=True)
class CellTriangles:
    """Triangles of a batch of cells (fine units, ARCHITECTURE.md "Seams").

    ``tris int64[T,3,3]`` vertex coordinates in fine units; ``edges int8[T,3]`` the cell edge of
    each vertex (for the §3.3 symbolic encoding: 4-bit edge id + 5-bit shift; 12 = the apex of a
    ``junctions="split"`` cell, an arbitrary fine position inside it); ``front/back
    int16[T]``; ``kind uint8[T]`` (0 interface, 1 junction); ``cell int64[T]`` owning cell
    index; ``offsets int64[M+1]`` so cell ``c`` owns ``offsets[c]:offsets[c+1]``.
    """

    tris: np.ndarray
    edges: np.ndarray
    front: np.ndarray
    back: np.ndarray
    kind: np.ndarray
    cell: np.ndarray
    offsets: np.ndarray


def triangulate_cells(labels, origins, sizes, *, shifts=None, junctions: str = "undefined") -> CellTriangles:
    """Triangulate many cells at once (§2.1 binary, §2.2 general), cell-locally.

    ``labels int16[M,8]`` corner labels, ``origins int64[M,3]`` lattice origins, ``sizes
    int64[M]`` edge lengths in lattice units, ``shifts`` optional ``int[M,12]``: vertex
    position on each cell edge in 1/32 of the edge from its start corner (1..31; default 16,
    the midpoint; use :func:`basinviz.mesh.smoothing.smooth_shifts` or edge search to fill it).
    ``junctions="split"`` resolves general cells as cones from an apex vertex
    (:mod:`basinviz.mesh.junctions`, no -4 faces); the apex has edge id 12 in ``edges``.
    """
    if junctions not in ("undefined", "split"):
        raise ValueError(f"junctions must be 'undefined' or 'split', got {junctions!r}")
    labels = np.ascontiguousarray(labels, np.int16)
    if labels.ndim != 2 or labels.shape[1] != 8:
        raise ValueError(f"labels must have shape (M, 8), got {labels.shape}")
    m = labels.shape[0]
    origins = np.ascontiguousarray(origins, np.int64).reshape(m, 3)
    sizes = np.ascontiguousarray(np.broadcast_to(np.asarray(sizes, np.int64), (m,)))
    if np.any(sizes <= 0):
        raise ValueError("cell sizes must be positive")
    if shifts is None:
        shifts = np.full((m, 12), 16, np.int16)
    else:
        shifts = np.ascontiguousarray(shifts, np.int16).reshape(m, 12)
        if np.any((shifts < 1) | (shifts > 31)):
            raise ValueError("edge shifts must lie in 1..31 (1/32 of the edge, strictly inside)")
    if junctions == "split":
        srt = np.sort(labels, axis=1)
        general = np.flatnonzero((np.diff(srt, axis=1) != 0).sum(axis=1) >= 2)
        if general.size:
            plain = labels.copy()
            plain[general] = plain[general, :1]  # handled below
            base = triangulate_cells(plain, origins, sizes, shifts=shifts)
            return _merge_split(base, _split_cells(labels, origins, sizes, shifts, general), m)
    counts = _count_cells(labels, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES)
    offsets = np.zeros(m + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    t = int(offsets[-1])
    tris = np.empty((t, 3, 3), np.int64)
    edges = np.empty((t, 3), np.int8)
    back = np.empty(t, np.int16)
    front = np.empty(t, np.int16)
    kind = np.empty(t, np.uint8)
    cell = np.empty(t, np.int64)
    _emit_cells(labels, origins, sizes, shifts, offsets, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES, _EDGE_CORNERS,
                _EDGE_AXIS, _CORNER_OFF, tris, edges, back, front, kind, cell)
    return CellTriangles(tris, edges, front, back, kind, cell, offsets)


def cell_triangle_edges(labels8):
    """One cell: ``(edges int8[n,3], back int16[n], front int16[n], kind uint8[n])``."""
    lab = np.ascontiguousarray(labels8, np.int16).reshape(8)
    e = np.empty((MAX_CELL_TRIS, 3), np.int8)
    bk = np.empty(MAX_CELL_TRIS, np.int16)
    fr = np.empty(MAX_CELL_TRIS, np.int16)
    kd = np.empty(MAX_CELL_TRIS, np.uint8)
    n = cell_tris(lab, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES, e, bk, fr, kd)
    return e[:n].copy(), bk[:n].copy(), fr[:n].copy(), kd[:n].copy()


def face_bits_for(labels8, label) -> int:
    """Face bits of the dissection ``label`` inside (the face-ambiguity rule of ARCHITECTURE.md)."""
    lab = np.ascontiguousarray(labels8, np.int16).reshape(8)
    return int(_face_bits(lab, np.int16(label), _FACE_CORNERS))


def _split_cells(labels, origins, sizes, shifts, general):
    """junctions="split" triangles of the general cells (see :mod:`basinviz.mesh.junctions`)."""
    from .junctions import face_interfaces

    tris, edges, back, front, cell = [], [], [], [], []
    for c in general.tolist():
        l8 = labels[c]
        o = origins[c] * FINE
        s = int(sizes[c])
        pos = o + _CORNER_OFF[_EDGE_CORNERS[:, 0]] * s * FINE
        pos[np.arange(12), _EDGE_AXIS] += shifts[c] * s
        local = []
        for f in range(6):
            l4 = tuple(int(l8[k]) for k in _FACE_CORNERS[f])
            if len(set(l4)) == 1:
                continue
            for p_, q_, a, b in face_interfaces(l4):
                local.append((int(_FACE_EDGES[f][q_ - 4]), int(_FACE_EDGES[f][p_ - 4]), a, b))
        used = sorted({e for t in local for e in t[:2]})
        apex = np.clip(np.rint(pos[used].mean(axis=0)).astype(np.int64), o + s, o + (FINE - 1) * s)
        for eq, ep, a, b in local:
            tris.append([apex, pos[eq], pos[ep]])
            edges.append([12, eq, ep])
            back.append(a)
            front.append(b)
            cell.append(c)
    return (np.array(tris, np.int64).reshape(-1, 3, 3), np.array(edges, np.int8).reshape(-1, 3),
            np.array(back, np.int16), np.array(front, np.int16), np.array(cell, np.int64))


def _merge_split(base, extra, m):
    tris, edges, back, front, cell = extra
    allcell = np.concatenate([base.cell, cell])
    order = np.argsort(allcell, kind="stable")
    offsets = np.zeros(m + 1, np.int64)
    np.cumsum(np.bincount(allcell, minlength=m), out=offsets[1:])
    return CellTriangles(np.concatenate([base.tris, tris])[order], np.concatenate([base.edges, edges])[order],
                         np.concatenate([base.front, front])[order], np.concatenate([base.back, back])[order],
                         np.concatenate([base.kind, np.zeros(len(back), np.uint8)])[order], allcell[order], offsets)
