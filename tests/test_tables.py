"""Exhaustive tests of the generated Marching Cubes tables (mesh/tables.py, §2.1)."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from basinviz.mesh import construct, tables as T

MID = np.array([(T.CORNER_OFFSETS[a] + T.CORNER_OFFSETS[b]) / 2.0 for a, b in T.EDGE_CORNERS])
CORNERS = T.CORNER_OFFSETS.astype(float)


def _variants():
    """(case, face_bits) for every case and every subset of its ambiguous faces."""
    for case in range(256):
        amb = int(T.AMBIGUOUS_MASK[case])
        bits = [f for f in range(6) if amb >> f & 1]
        for k in range(len(bits) + 1):
            for sub in itertools.combinations(bits, k):
                yield case, sum(1 << f for f in sub)


VARIANTS = list(_variants())


def _tris(case, fb):
    i = T.table_index(case, fb)
    return [tuple(int(v) for v in t) for t in T.TRI_EDGES[i, : T.TRI_COUNT[i]]]


def _segs(case, f, conn):
    return [tuple(int(v) for v in s) for s in T.FACE_SEGS[case, f, conn, : T.FACE_SEG_COUNT[case, f, conn]]]


def _face_regions(case, fb):
    """Inside region of every cube face as convex polygons (points), ccw seen from outside."""
    polys = []
    for f in range(6):
        cs = [int(c) for c in T.FACE_CORNERS[f]]
        es = [int(e) for e in T.FACE_EDGES[f]]
        ins = [bool(case >> c & 1) for c in cs]
        if all(ins):
            polys.append([CORNERS[c] for c in cs])
            continue
        seg = dict(_segs(case, f, fb >> f & 1))  # leaving edge -> entering edge
        used = set()
        for start in seg.values():
            if start in used:
                continue
            poly, k = [], es.index(start)
            while True:
                used.add(es[k])
                poly.append(MID[es[k]])
                j = (k + 1) % 4
                while ins[j]:
                    poly.append(CORNERS[cs[j]])
                    j = (j + 1) % 4
                leave = es[(j - 1) % 4]
                poly.append(MID[leave])
                used.add(leave)
                k = es.index(seg[leave])
                if es[k] == start:
                    break
            polys.append(poly)
    return polys


def _solid_angles(points, tri_pts):
    """Sum of signed solid angles of triangles (n,3,3) seen from points (m,3) / 4π."""
    a = tri_pts[None, :, 0] - points[:, None]
    b = tri_pts[None, :, 1] - points[:, None]
    c = tri_pts[None, :, 2] - points[:, None]
    la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
    num = np.einsum("mij,mij->mi", a, np.cross(b, c))
    den = la * lb * lc + np.einsum("mij,mij->mi", a, b) * lc + np.einsum("mij,mij->mi", a, c) * lb \
        + np.einsum("mij,mij->mi", b, c) * la
    return (2 * np.arctan2(num, den)).sum(axis=1) / (4 * np.pi)


def test_cube_numbering_matches_architecture():
    for e in range(12):
        s, t = T.EDGE_CORNERS[e]
        d = T.CORNER_OFFSETS[t] - T.CORNER_OFFSETS[s]
        assert list(d) == [int(i == e // 4) for i in range(3)]
    assert T.EDGE_CORNERS[0].tolist() == [0, 1] and T.EDGE_CORNERS[5].tolist() == [1, 3]
    assert T.EDGE_CORNERS[11].tolist() == [3, 7]
    for f in range(6):
        a, side = divmod(f, 2)
        assert all(T.CORNER_OFFSETS[c, a] == side for c in T.FACE_CORNERS[f])
        p = CORNERS[T.FACE_CORNERS[f]]
        n = np.cross(p[1] - p[0], p[2] - p[1])
        assert n[a] * (1 if side else -1) > 0  # ccw seen from outside


@pytest.mark.parametrize("case,fb", VARIANTS)
def test_entry_closed_oriented_nondegenerate(case, fb):
    tris = _tris(case, fb)
    used = {e for t in tris for e in t}
    assert used == {e for e in range(12) if T.EDGE_MASK[case] >> e & 1}
    assert len({frozenset(t) for t in tris}) == len(tris)  # no duplicates
    for t in tris:
        assert len(set(t)) == 3
        assert np.linalg.norm(np.cross(MID[t[1]] - MID[t[0]], MID[t[2]] - MID[t[0]])) > 1e-9
    # boundary of the triangle fan == reversed face segments (loops closed on the cube faces)
    directed = [(t[i], t[(i + 1) % 3]) for t in tris for i in range(3)]
    dset = set(directed)
    assert len(dset) == len(directed)
    boundary = {d for d in directed if (d[1], d[0]) not in dset}
    segs = {s for f in range(6) for s in _segs(case, f, fb >> f & 1)}
    assert boundary == {(b, a) for a, b in segs}
    for f in range(6):  # each face segment lies on its face, inside on the left seen from outside
        a, side = divmod(f, 2)
        n = np.zeros(3)
        n[a] = 1 if side else -1
        for s, t in _segs(case, f, fb >> f & 1):
            assert s in T.FACE_EDGES[f] and t in T.FACE_EDGES[f]
            left = np.cross(n, MID[t] - MID[s])
            for c in T.FACE_CORNERS[f]:
                side_c = np.dot(left, CORNERS[c] - MID[s])
                if abs(side_c) > 1e-9 and not (T.AMBIGUOUS_MASK[case] >> f & 1):
                    assert (side_c > 0) == bool(case >> int(c) & 1)


def _check_orientation(case, fb):
    tris = _tris(case, fb)
    if not tris:
        return
    tp = MID[np.array(tris)]
    polys = _face_regions(case, fb)
    cap = np.array([[p[0], p[i], p[i + 1]] for p in polys for i in range(1, len(p) - 1)]).reshape(-1, 3, 3)
    closed = np.concatenate([tp, cap])
    centre = np.full(3, 0.5)
    probes = CORNERS + 0.1 * (centre - CORNERS)
    w = _solid_angles(probes, closed)
    expect = np.array([case >> i & 1 for i in range(8)], float)
    np.testing.assert_allclose(w, expect, atol=1e-6)
    n = np.cross(tp[:, 1] - tp[:, 0], tp[:, 2] - tp[:, 0])
    n /= np.linalg.norm(n, axis=1)[:, None]
    cen = tp.mean(axis=1)
    w_front = _solid_angles(cen + 1e-3 * n, closed)
    w_back = _solid_angles(cen - 1e-3 * n, closed)
    np.testing.assert_allclose(w_front, 0.0, atol=1e-6)  # normal points out of the inside
    np.testing.assert_allclose(w_back, 1.0, atol=1e-6)


def test_orientation_winding_all_variants():
    """Triangles + inside parts of the cube faces enclose exactly the inside corners, and a
    step along each triangle normal leaves the inside region (generalised winding number)."""
    for case, fb in VARIANTS:
        _check_orientation(case, fb)


def test_ignored_face_bits_are_canonical():
    for case in range(256):
        amb = int(T.AMBIGUOUS_MASK[case])
        for fb in range(64):
            assert _tris(case, fb) == _tris(case, fb & amb)


def test_shared_face_segments_match_between_neighbours():
    """For every pair of face-adjacent cells (all 256 cases × 16 far sides, each axis, both
    connection decisions — the rule decides alike for both cells), the shared face's segments
    coincide with opposite direction, and so do the table triangles' edges on that face."""
    for axis in range(3):
        fa, fb_ = 2 * axis + 1, 2 * axis  # face of A (high side) == face of B (low side)
        shift = 1 << axis
        far = [c for c in range(8) if c >> axis & 1]  # B's corners not on the shared face
        for case_a in range(256):
            shared = 0  # B's low-side corners = A's high-side corners
            for c in range(8):
                if c >> axis & 1 and case_a >> c & 1:
                    shared |= 1 << (c - shift)
            for k in range(16):
                case_b = shared | sum(1 << c for j, c in enumerate(far) if k >> j & 1)
                for conn in (0, 1):
                    sa = {_gseg(s, None) for s in _segs(case_a, fa, conn)}
                    sb = {_gseg(s, axis) for s in _segs(case_b, fb_, conn)}
                    assert sa == {(t, s) for s, t in sb}
                    fbits = 63 if conn else 0
                    ta = {_gseg(s, None) for s in _face_boundary(case_a, fbits, fa)}
                    tb = {_gseg(s, axis) for s in _face_boundary(case_b, fbits, fb_)}
                    assert ta == {(t, s) for s, t in tb} == {(t, s) for s, t in sa}


def _gedge(e, shift_axis):
    """Global key of cell edge e for a cell at the origin (None) or shifted +1 along an axis."""
    off = T.CORNER_OFFSETS[T.EDGE_CORNERS[e, 0]].copy()
    if shift_axis is not None:
        off[shift_axis] += 1
    return tuple(int(v) for v in off), int(T.EDGE_AXIS[e])


def _gseg(seg, shift_axis):
    return tuple(_gedge(e, shift_axis) for e in seg)


def _face_boundary(case, fb, f):
    """Directed triangle edges lying on face f that have no reverse (the patch boundary)."""
    fe = {int(e) for e in T.FACE_EDGES[f]}
    d = {(t[i], t[(i + 1) % 3]) for t in _tris(case, fb) for i in range(3)}
    return {x for x in d if x[0] in fe and x[1] in fe and (x[1], x[0]) not in d}


def test_construct_transition_face_example():
    """The reusable builder handles a 2×2×2 cell whose +z face is split into 4 sub-squares
    (3×3 points, as next to a finer neighbour, §3.1.2): closed single loop, every vertex on an
    edge that changes inside/outside, no triangle in a face plane, normals out of the inside."""
    def inside(p):
        return p[0] + p[1] + p[2] <= 2.5

    centre = np.array([1.0, 1.0, 1.0])

    def poly(ps, plane):
        ps = list(ps)
        p = np.array(ps, float)
        n = np.cross(p[1] - p[0], p[2] - p[1])
        if np.dot(n, p.mean(axis=0) - centre) < 0:
            ps = ps[::-1]
        return (ps, [inside(q) for q in ps], True), plane

    faces = [
        poly([(0, 0, 0), (0, 2, 0), (0, 2, 2), (0, 1, 2), (0, 0, 2)], "x0"),
        poly([(2, 0, 0), (2, 2, 0), (2, 2, 2), (2, 1, 2), (2, 0, 2)], "x1"),
        poly([(0, 0, 0), (2, 0, 0), (2, 0, 2), (1, 0, 2), (0, 0, 2)], "y0"),
        poly([(0, 2, 0), (2, 2, 0), (2, 2, 2), (1, 2, 2), (0, 2, 2)], "y1"),
        poly([(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)], "z0"),
    ]
    for i in range(4):
        x0, y0 = (i & 1), (i >> 1)
        faces.append(poly([(x0, y0, 2), (x0 + 1, y0, 2), (x0 + 1, y0 + 1, 2), (x0, y0 + 1, 2)], "z1"))
    polys = [f for f, _ in faces]
    pos = {}
    for corners, _, _ in polys:
        for k in range(len(corners)):
            v = construct.edge_vertex(corners[k], corners[(k + 1) % len(corners)])
            pos[v] = tuple((np.array(v[0]) + np.array(v[1])) / 2.0)
    tris, loops, _ = construct.surface_from_polygons(polys, positions=pos, plane_ids=[p for _, p in faces])
    assert len(loops) == 1 and len(tris) == len(loops[0]) - 2
    assert any(v[0][2] == 2 and v[1][2] == 2 and v[0][:2] != v[1][:2] and 1 in v[0] + v[1] for v in loops[0])
    directed = {(t[i], t[(i + 1) % 3]) for t in tris for i in range(3)}
    boundary = {d for d in directed if (d[1], d[0]) not in directed}
    assert {v for d in boundary for v in d} == set(loops[0])
    for v in loops[0]:
        assert inside(v[0]) != inside(v[1])
    for t in tris:
        p = np.array([pos[v] for v in t])
        assert not any(np.all(p[:, a] == s) for a in range(3) for s in (0, 2))
        n = np.cross(p[1] - p[0], p[2] - p[0])
        assert np.dot(n, [1, 1, 1]) > 0  # out of the inside (the half-space x+y+z <= 2.5)


def test_tables_as_data_roundtrip():
    import json

    d = T.tables_as_data()
    json.dumps(d)  # plain ints and strings only
    assert d["hash"] == T.TABLES_HASH and d["version"] == T.TABLES_VERSION
    assert len(d["index"]) == 256 * 64
    for i in range(256 * 64):
        u = d["index"][i]
        tris = np.array(d["edges"][3 * d["offsets"][u]: 3 * d["offsets"][u + 1]]).reshape(-1, 3)
        assert np.array_equal(tris, T.TRI_EDGES[i, : T.TRI_COUNT[i]])
    assert d["edge_corners"] == T.EDGE_CORNERS.ravel().tolist()
    assert d["edge_mask"][1] == (1 << 0) | (1 << 4) | (1 << 8)


def test_generator_is_deterministic():
    a = T._generate()
    for x, y in zip(a, (T.AMBIGUOUS_MASK, T.EDGE_MASK, T.TRI_COUNT, T.TRI_EDGES, T.FACE_SEG_COUNT, T.FACE_SEGS)):
        assert np.array_equal(x, y)
