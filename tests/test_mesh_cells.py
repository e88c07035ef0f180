"""Cell kernels (§2.1 binary, §2.2 general) — the octree's entry point."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from basinviz.labels import UNDEFINED
from basinviz.mesh import cell_triangle_edges, extract, face_bits_for, tables as T, triangulate_cells


def _rule_bits(lab, L):
    """Face-ambiguity rule of ARCHITECTURE.md, written independently of the kernel."""
    fb = 0
    for f in range(6):
        c = [int(lab[i]) for i in T.FACE_CORNERS[f]]
        for d, o in (((0, 2), (1, 3)), ((1, 3), (0, 2))):
            if c[d[0]] == L and c[d[1]] == L and c[o[0]] != L and c[o[1]] != L:
                p, q = c[o[0]], c[o[1]]
                if p != q or L < p:
                    fb |= 1 << f
    return fb


def _reference(lab):
    """Dissect, triangulate, merge duplicate pairs (§2.2) in plain Python."""
    tris = []
    for L in sorted(set(int(v) for v in lab)):
        case = sum(1 << i for i in range(8) if lab[i] == L)
        idx = T.table_index(case, _rule_bits(lab, L))
        tris += [(tuple(int(e) for e in t), L) for t in T.TRI_EDGES[idx, : T.TRI_COUNT[idx]]]
    out = set()
    used = [False] * len(tris)
    for i, (t, L) in enumerate(tris):
        if used[i]:
            continue
        for j in range(i + 1, len(tris)):
            u, M = tris[j]
            if not used[j] and set(u) == set(t) and M != L:
                used[i] = used[j] = True
                # opposite orientation: u is a rotation of reversed t
                assert tuple(u) in {tuple(reversed(t))[k:] + tuple(reversed(t))[:k] for k in range(3)}
                keep, lo, hi = (t, L, M) if L < M else (u, M, L)
                out.add((_canon(keep), lo, hi))
                break
        else:
            if len(set(int(v) for v in lab)) > 1:
                out.add((_canon(t), L, UNDEFINED))
    return out


def _canon(t):
    k = t.index(min(t))
    return t[k:] + t[:k]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.integers(-2, 5), min_size=8, max_size=8))
def test_cell_kernel_matches_reference(labels):
    lab = np.array(labels, np.int16)
    e, back, front, kind = cell_triangle_edges(lab)
    got = {(_canon(tuple(int(x) for x in t)), int(b), int(f)) for t, b, f in zip(e, back, front)}
    assert len(got) == len(e)
    assert got == _reference(lab)
    assert np.all((kind == 1) == (front == UNDEFINED))
    if len(set(labels)) == 2:  # binary cells: one interface, no junction faces
        assert np.all(kind == 0) and np.all(back == min(labels)) and np.all(front == max(labels))
    for L in set(labels):
        assert face_bits_for(lab, L) == _rule_bits(lab, L)


def test_binary_rule_connects_smaller_label():
    # face z=0 (face 4) has label 0 on one diagonal and 1 on the other
    lab = np.array([0, 1, 1, 0, 1, 1, 1, 1], np.int16)
    assert face_bits_for(lab, 0) & (1 << 4)
    assert not face_bits_for(lab, 1) & (1 << 4)
    lab3 = np.array([0, 1, 2, 0, 2, 2, 2, 2], np.int16)  # other diagonal has two labels
    assert face_bits_for(lab3, 0) & (1 << 4)


def _cells_of(lab, size=1):
    X, Y, Z = (np.array(lab.shape) - 1) // size
    o = np.stack(np.meshgrid(np.arange(X), np.arange(Y), np.arange(Z), indexing="ij"), -1).reshape(-1, 3) * size
    c8 = np.stack([lab[o[:, 0] + size * (i & 1), o[:, 1] + size * (i >> 1 & 1), o[:, 2] + size * (i >> 2 & 1)]
                   for i in range(8)], axis=1)
    return c8, o


def test_triangulate_cells_equals_extract():
    rng = np.random.default_rng(5)
    lab = rng.integers(0, 4, (7, 6, 8)).astype(np.int16)
    c8, o = _cells_of(lab)
    ct = triangulate_cells(c8, o, np.ones(len(o), np.int64))
    m = extract(lab, boundary=False)
    a = {(tuple(sorted(map(tuple, t))), b, f) for t, b, f in zip(ct.tris.tolist(), ct.back.tolist(), ct.front.tolist())}
    tri = m.fine[m.faces]
    b = {(tuple(sorted(map(tuple, t))), bb, ff) for t, bb, ff in zip(tri.tolist(), m.back.tolist(), m.front.tolist())}
    assert a == b
    assert ct.offsets[-1] == len(ct.tris) and np.all(np.diff(ct.offsets) >= 0)
    assert np.all(ct.cell[ct.offsets[:-1][np.diff(ct.offsets) > 0]] == np.flatnonzero(np.diff(ct.offsets) > 0))
    # edge ids reproduce the vertex positions (for the §3.3 symbolic encoding)
    k = 0
    start = T.CORNER_OFFSETS[T.EDGE_CORNERS[ct.edges[:, k], 0]]
    pos = (o[ct.cell] + start) * 32
    pos[np.arange(len(pos)), T.EDGE_AXIS[ct.edges[:, k]]] += 16
    assert np.array_equal(pos, ct.tris[:, k])


def test_coarse_cells_and_shifts():
    lab = np.zeros((9, 9, 9), np.int16)
    lab[:5, :, :] = 1
    lab[:, 6:, 6:] = 2
    c8, o = _cells_of(lab, size=4)
    shifts = np.full((len(o), 12), 8, np.int16)
    ct = triangulate_cells(c8, o, np.full(len(o), 4), shifts=shifts)
    assert len(ct.tris) > 0
    # every vertex lies on a cell edge of size 4 at 8/32 of it: fine offset 8*4 = 32 from the start
    along = ct.tris % (4 * 32)
    assert np.all(np.isin(along, [0, 32]))
    try:
        triangulate_cells(c8, o, np.full(len(o), 4), shifts=np.zeros((len(o), 12), np.int16))
    except ValueError as e:
        assert "1..31" in str(e)
    else:
        raise AssertionError("shift 0 accepted")


def test_triangulate_cells_split_matches_extract():
    rng = np.random.default_rng(11)
    lab = rng.integers(0, 4, (6, 7, 5)).astype(np.int16)
    c8, o = _cells_of(lab)
    ct = triangulate_cells(c8, o, np.ones(len(o), np.int64), junctions="split")
    m = extract(lab, boundary=False, junctions="split")
    a = {(tuple(sorted(map(tuple, t))), b, f) for t, b, f in zip(ct.tris.tolist(), ct.back.tolist(), ct.front.tolist())}
    tri = m.fine[m.faces]
    b = {(tuple(sorted(map(tuple, t))), bb, ff) for t, bb, ff in zip(tri.tolist(), m.back.tolist(), m.front.tolist())}
    assert a == b and not np.any(ct.front == UNDEFINED)
    assert np.all(np.diff(ct.cell) >= 0) and ct.offsets[-1] == len(ct.cell)
    assert np.all(ct.cell[ct.offsets[:-1][np.diff(ct.offsets) > 0]] == np.flatnonzero(np.diff(ct.offsets) > 0))
    assert np.any(ct.edges == 12)  # apex vertices of split cells
