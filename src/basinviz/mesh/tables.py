"""Marching Cubes tables, generated at import by the constructive builder (§2.1).

Nothing here is pasted: every table is derived from the cube numbering of
docs/ARCHITECTURE.md by :mod:`basinviz.mesh.construct` (face segments → loops → fan).

Index of the triangle table: ``case * 64 + face_bits`` where bit ``i`` of ``case`` means
corner ``i`` is *inside* and bit ``f`` of ``face_bits`` means the inside corners are
*connected* across face ``f`` when that face is ambiguous (inside on exactly one diagonal).
Bits of non-ambiguous faces are ignored (all 64 variants hold the same triangles). A binary
cell ``A < B`` uses ``case = corners == A`` and ``face_bits = 63`` (A connected everywhere).

Arrays (numpy, read-only):

* ``CORNER_OFFSETS int64[8,3]``, ``EDGE_CORNERS int8[12,2]`` (start, end corner),
  ``EDGE_AXIS int8[12]``, ``FACE_CORNERS int8[6,4]`` (ccw seen from outside),
  ``FACE_EDGES int8[6,4]`` (``FACE_EDGES[f,k]`` joins ``FACE_CORNERS[f,k]`` and ``[f,k+1]``).
* ``EDGE_MASK uint16[256]`` — intersected edges per case.
* ``AMBIGUOUS_MASK uint8[256]`` — faces ambiguous for the inside label of a case.
* ``TRI_COUNT uint8[16384]``, ``TRI_EDGES int8[16384, MAX_TRIS, 3]`` — triangles as edge ids,
  right-hand normal out of the inside region (unused slots = -1).
* ``FACE_SEG_COUNT uint8[256, 6, 2]``, ``FACE_SEGS int8[256, 6, 2, 2, 2]`` — per case, face and
  connected bit: directed segments ``(edge_from, edge_to)``, inside on the left seen from outside.

:func:`tables_as_data` gives the plain-int form for the browser client.
"""
from __future__ import annotations

import hashlib

import numpy as np

from .construct import surface_from_polygons

TABLES_VERSION = 1

CORNER_OFFSETS = np.array([(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)], np.int64)


def _corner(off):
    return int(off[0] + 2 * off[1] + 4 * off[2])


def _make_edges():
    corners = []
    for e in range(12):
        a = e // 4
        b, c = [ax for ax in range(3) if ax != a]
        j = e % 4
        off = [0, 0, 0]
        off[b] = j & 1
        off[c] = j >> 1
        start = _corner(off)
        off[a] = 1
        corners.append((start, _corner(off)))
    return np.array(corners, np.int8)


EDGE_CORNERS = _make_edges()
EDGE_AXIS = np.array([e // 4 for e in range(12)], np.int8)
_EDGE_OF_PAIR = {frozenset(map(int, p)): e for e, p in enumerate(EDGE_CORNERS)}


def _make_faces():
    fc = np.zeros((6, 4), np.int8)
    fe = np.zeros((6, 4), np.int8)
    for f in range(6):
        a, side = f // 2, f % 2
        cs = [i for i in range(8) if CORNER_OFFSETS[i, a] == side]
        normal = np.zeros(3)
        normal[a] = 1.0 if side else -1.0
        centre = CORNER_OFFSETS[cs].mean(axis=0)
        u = CORNER_OFFSETS[cs[0]] - centre
        v = np.cross(normal, u)  # u rotated +90° about the outward normal

        def ang(i):
            d = CORNER_OFFSETS[i] - centre
            return np.arctan2(d @ v, d @ u)

        cs.sort(key=ang)  # counter-clockwise seen from outside
        fc[f] = cs
        fe[f] = [_EDGE_OF_PAIR[frozenset((cs[k], cs[(k + 1) % 4]))] for k in range(4)]
    return fc, fe


FACE_CORNERS, FACE_EDGES = _make_faces()


def face_is_ambiguous(case: int, f: int) -> bool:
    """Inside corners of ``case`` on face ``f`` are exactly one diagonal."""
    ins = [(case >> int(c)) & 1 for c in FACE_CORNERS[f]]
    return ins in ([1, 0, 1, 0], [0, 1, 0, 1])


def _cell_polygons(case: int, face_bits: int):
    polys = []
    for f in range(6):
        cs = [int(c) for c in FACE_CORNERS[f]]
        polys.append((cs, [bool((case >> c) & 1) for c in cs], bool((face_bits >> f) & 1)))
    return polys


def _edge_id(v) -> int:
    return _EDGE_OF_PAIR[frozenset(v)]


def _midpoints():
    pos = {}
    for e in range(12):
        s, t = (int(c) for c in EDGE_CORNERS[e])
        pos[(s, t)] = tuple((CORNER_OFFSETS[s] + CORNER_OFFSETS[t]) / 2.0)
    return pos


_MIDPOINTS = _midpoints()


def build_case(case: int, face_bits: int):
    """Triangles (edge-id triples), loops (edge-id lists) and per-face segments for one entry."""
    tris, loops, per_face = surface_from_polygons(_cell_polygons(case, face_bits), positions=_MIDPOINTS)
    tris = [tuple(_edge_id(v) for v in t) for t in tris]
    loops = [[_edge_id(v) for v in lp] for lp in loops]
    segs = [[(_edge_id(a), _edge_id(b)) for a, b in fs] for fs in per_face]
    return tris, loops, segs


def _generate():
    amb = np.zeros(256, np.uint8)
    emask = np.zeros(256, np.uint16)
    for case in range(256):
        for f in range(6):
            if face_is_ambiguous(case, f):
                amb[case] |= 1 << f
        for e in range(12):
            s, t = EDGE_CORNERS[e]
            if ((case >> int(s)) & 1) != ((case >> int(t)) & 1):
                emask[case] |= 1 << e
    memo = {}
    for case in range(256):
        for fb in range(64):
            key = (case, fb & int(amb[case]))
            if key not in memo:
                memo[key] = build_case(*key)
    max_t = max(len(v[0]) for v in memo.values())
    tri_count = np.zeros(256 * 64, np.uint8)
    tri_edges = np.full((256 * 64, max_t, 3), -1, np.int8)
    seg_count = np.zeros((256, 6, 2), np.uint8)
    segs_arr = np.full((256, 6, 2, 2, 2), -1, np.int8)
    for case in range(256):
        for fb in range(64):
            tris = memo[(case, fb & int(amb[case]))][0]
            idx = case * 64 + fb
            tri_count[idx] = len(tris)
            if tris:
                tri_edges[idx, : len(tris)] = tris
        for conn in (0, 1):
            segs = memo[(case, (63 if conn else 0) & int(amb[case]))][2]
            for f in range(6):
                seg_count[case, f, conn] = len(segs[f])
                for k, s in enumerate(segs[f]):
                    segs_arr[case, f, conn, k] = s
    return amb, emask, tri_count, tri_edges, seg_count, segs_arr, max_t


(AMBIGUOUS_MASK, EDGE_MASK, TRI_COUNT, TRI_EDGES, FACE_SEG_COUNT, FACE_SEGS, MAX_TRIS) = _generate()
for _a in (CORNER_OFFSETS, EDGE_CORNERS, EDGE_AXIS, FACE_CORNERS, FACE_EDGES, AMBIGUOUS_MASK, EDGE_MASK,
           TRI_COUNT, TRI_EDGES, FACE_SEG_COUNT, FACE_SEGS):
    _a.setflags(write=False)

TABLES_HASH = hashlib.sha256(b"".join(np.ascontiguousarray(a).tobytes() for a in (
    EDGE_CORNERS, FACE_CORNERS, FACE_EDGES, TRI_COUNT, TRI_EDGES))).hexdigest()[:16]


def table_index(case: int, face_bits: int = 63) -> int:
    """Row of ``TRI_EDGES`` for an inside-corner case and face bits."""
    return int(case) * 64 + (int(face_bits) & 63)


def tables_as_data() -> dict:
    """Plain-data form (lists of ints) for the wire/client (`tables` message).

    The triangle table is de-duplicated: ``index[case*64 + face_bits]`` gives an entry ``u``
    whose triangles are ``edges[3*offsets[u] : 3*offsets[u+1]]`` (edge-id triples, normal out
    of the inside corners). ``hash`` changes whenever any table changes.
    """
    entries: dict = {}
    index = []
    offsets = [0]
    flat: list[int] = []
    for i in range(256 * 64):
        key = TRI_EDGES[i, : TRI_COUNT[i]].tobytes()
        if key not in entries:
            entries[key] = len(entries)
            flat.extend(int(x) for x in TRI_EDGES[i, : TRI_COUNT[i]].ravel())
            offsets.append(len(flat) // 3)
        index.append(entries[key])
    return {
        "version": TABLES_VERSION,
        "hash": TABLES_HASH,
        "corner_offsets": CORNER_OFFSETS.ravel().tolist(),
        "edge_corners": EDGE_CORNERS.astype(int).ravel().tolist(),
        "face_corners": FACE_CORNERS.astype(int).ravel().tolist(),
        "face_edges": FACE_EDGES.astype(int).ravel().tolist(),
        "edge_mask": EDGE_MASK.astype(int).tolist(),
        "ambiguous_mask": AMBIGUOUS_MASK.astype(int).tolist(),
        "index": index,
        "offsets": offsets,
        "edges": flat,
    }
