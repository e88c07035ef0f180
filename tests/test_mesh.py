"""Property tests of multi-label surface extraction (§2.1, §2.2, §2.3, §4)."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from basinviz.labels import OUTSIDE, UNDEFINED
from basinviz.mesh import KIND_BOUNDARY, KIND_INTERFACE, KIND_JUNCTION, extract

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def grid(shape):
    nx, ny, nz = shape
    x, y, z = np.meshgrid(np.linspace(0, 1, nx), np.linspace(0, 1, ny), np.linspace(0, 1, nz), indexing="ij")
    return np.stack([x, y, z], axis=-1)


def spheres(shape, rng, k):
    p = grid(shape)
    lab = np.zeros(shape, np.int16)
    for i in range(1, k):
        c = rng.uniform(0.2, 0.8, 3)
        r = rng.uniform(0.1, 0.35)
        lab[np.linalg.norm(p - c, axis=-1) < r] = i
    return lab


def tori(shape, rng, k):
    p = grid(shape) - rng.uniform(0.4, 0.6, 3)
    R, r = rng.uniform(0.2, 0.3), rng.uniform(0.06, 0.12)
    q = np.sqrt(p[..., 0] ** 2 + p[..., 1] ** 2) - R
    lab = (np.sqrt(q ** 2 + p[..., 2] ** 2) < r).astype(np.int16)
    if k > 2:
        lab[p[..., 2] > rng.uniform(-0.1, 0.1)] += 2
    return lab


def planes(shape, rng, k):
    p = grid(shape)
    lab = np.zeros(shape, np.int16)
    for i in range(k - 1):
        n = rng.normal(size=3)
        lab += (p @ n > rng.uniform(-0.3, 0.3) + 0.5 * n.sum()).astype(np.int16)
    return lab


def voronoi(shape, rng, k):
    p = grid(shape).reshape(-1, 3)
    seeds = rng.random((k, 3))
    d = ((p[:, None, :] - seeds[None]) ** 2).sum(-1)
    return np.argmin(d, axis=1).astype(np.int16).reshape(shape) - rng.integers(0, 3)


def random_labels(shape, rng, k):
    return rng.integers(-2, k - 2, shape).astype(np.int16)


KINDS = {"spheres": spheres, "tori": tori, "planes": planes, "voronoi": voronoi, "random": random_labels}


def check_mesh(m, lab, *, boundary=True):
    present = np.unique(lab)
    f = m.faces.astype(np.int64)
    # no degenerate faces: distinct vertices, non-zero area in exact fine units
    assert np.all((f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2]))
    p = m.fine[f]
    cr = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.all(np.abs(cr).sum(axis=1) > 0)
    # no duplicate faces (each interface emitted once), no face with equal sides
    s = np.sort(f, axis=1)
    assert np.unique(s, axis=0).shape[0] == f.shape[0]
    assert np.all(m.front != m.back)
    # welding: no two vertices share a fine position
    assert np.unique(m.fine, axis=0).shape[0] == m.fine.shape[0]
    assert set(np.unique(m.back)) <= set(present) | {UNDEFINED}
    assert set(np.unique(m.front)) <= set(present) | {UNDEFINED, OUTSIDE}
    assert np.all((m.kind == KIND_JUNCTION) == (m.front == UNDEFINED))
    assert np.all((m.kind == KIND_BOUNDARY) == (m.front == OUTSIDE))
    if boundary:
        for L in present:
            bad = m.boundary_edges_of(int(L))
            assert bad.shape[0] == 0, f"label {L} open at {m.fine[bad[:3]] / 32}"
        assert m.is_closed_for(OUTSIDE)
        assert m.is_closed_for(UNDEFINED)  # the not-defined regions are closed too
    if len(present) == 1:
        assert not np.any(m.kind != KIND_BOUNDARY)


@SETTINGS
@given(kind=st.sampled_from(sorted(KINDS)), k=st.integers(2, 6),
       shape=st.tuples(st.integers(2, 9), st.integers(2, 9), st.integers(2, 9)),
       smoothing=st.sampled_from([0.0, 0.5, 1.0]), seed=st.integers(0, 2 ** 32 - 1),
       junctions=st.sampled_from(["undefined", "split"]))
def test_every_label_closed_and_oriented(kind, k, shape, smoothing, seed, junctions):
    rng = np.random.default_rng(seed)
    lab = KINDS[kind](shape, rng, k)
    m = extract(lab, smoothing=smoothing, junctions=junctions)
    check_mesh(m, lab)
    if junctions == "split":  # junctions resolved: no not-defined faces at all
        assert not np.any(m.front == UNDEFINED) and not np.any(m.back == UNDEFINED)
        assert not np.any(m.kind == KIND_JUNCTION)


@settings(max_examples=8, deadline=None)
@given(kind=st.sampled_from(["spheres", "voronoi", "tori"]), seed=st.integers(0, 2 ** 32 - 1),
       smoothing=st.sampled_from([0.0, 1.0]))
def test_structured_larger_volumes(kind, seed, smoothing):
    rng = np.random.default_rng(seed)
    lab = KINDS[kind]((21, 18, 24), rng, 5)
    m = extract(lab, smoothing=smoothing, lo=(-1, 0, 2), hi=(1, 3, 2.5))
    check_mesh(m, lab)
    np.testing.assert_allclose(m.vertices.min(axis=0), [-1, 0, 2], atol=1e-5)  # caps span the box
    np.testing.assert_allclose(m.vertices.max(axis=0), [1, 3, 2.5], atol=1e-5)


def test_voronoi_has_junctions_and_quadruple_points():
    rng = np.random.default_rng(7)
    lab = voronoi((25, 25, 25), rng, 6)
    m = extract(lab)
    check_mesh(m, lab)
    assert np.any(m.kind == KIND_JUNCTION) and np.any(m.kind == KIND_INTERFACE)
    # interfaces between all neighbouring pairs exist, with back < front
    inter = m.kind == KIND_INTERFACE
    assert np.all(m.back[inter] < m.front[inter])
    corners = np.stack([lab[i:24 + i, j:24 + j, k:24 + k] for k in (0, 1) for j in (0, 1) for i in (0, 1)],
                       -1).reshape(-1, 8)
    n_lab = np.array([len(set(r)) for r in corners.tolist()])
    pairs = set(zip(m.back[inter].tolist(), m.front[inter].tolist()))
    # every pair meeting in a binary cell has its interface; no interface between labels that never
    # neighbour on the lattice (a pair meeting only inside general cells may be parted by -4)
    binary = {tuple(sorted(set(r))) for r in corners[n_lab == 2].tolist()}
    near = set()
    for ax in range(3):
        a = np.moveaxis(lab, ax, 0)
        u, v = a[:-1].ravel(), a[1:].ravel()
        d = u != v
        near |= set(zip(np.minimum(u[d], v[d]).tolist(), np.maximum(u[d], v[d]).tolist()))
    assert binary <= pairs <= near, (binary - pairs, pairs - near)
    # quadruple points: each cell with >= 4 labels holds junction faces that part every one of its
    # labels from the not-defined region (triangles assigned to cells by their centroids)
    quad = np.flatnonzero(n_lab >= 4)
    assert quad.size >= 3, quad.size  # this volume has 5
    cell = np.floor(m.vertices[m.faces].mean(axis=1) * 24).astype(int).clip(0, 23)
    cell = cell[:, 0] + 24 * (cell[:, 1] + 24 * cell[:, 2])
    cell_index = np.arange(24 ** 3).reshape(24, 24, 24).transpose(2, 1, 0).ravel()  # corners' order: x fastest
    jn = m.kind == KIND_JUNCTION
    for q in quad.tolist():
        here = jn & (cell == cell_index[q])
        got = set(m.back[here].tolist())
        assert got == set(corners[q].tolist()), (q, got, corners[q])


def _ball(n, r, c=(0.5, 0.5, 0.5)):
    p = grid((n + 1,) * 3)
    return (np.linalg.norm(p - np.array(c), axis=-1) < r).astype(np.int16)


def test_topology_ball_and_torus():
    m = extract(_ball(24, 0.3, (0.51, 0.49, 0.5)), boundary=False)
    assert m.euler_characteristic(1) == 2
    assert m.is_closed_for(1)
    p = grid((33,) * 3) - 0.5
    q = np.sqrt(p[..., 0] ** 2 + p[..., 1] ** 2) - 0.25
    torus = (np.sqrt(q ** 2 + p[..., 2] ** 2) < 0.1).astype(np.int16)
    m = extract(torus)
    assert m.euler_characteristic(1) == 0 and m.is_closed_for(1)
    # label 0: the box (sphere) plus the torus surface: 2 + 0
    assert m.euler_characteristic(0) == 2 and m.is_closed_for(0)
    for s in (0.5, 1.0):
        ms = extract(torus, smoothing=s)
        assert ms.euler_characteristic(1) == 0 and ms.is_closed_for(1)


def _field(p, balls, plane):
    """Analytic labels: plane splits 0/1, balls (centre, radius, label) on top."""
    lab = (p @ plane[0] > plane[1]).astype(np.int16)
    for c, r, L in balls:
        lab[np.linalg.norm(p - c, axis=-1) < r] = L
    return lab


@pytest.mark.parametrize("junctions", ["undefined", "split"])
@pytest.mark.parametrize("field", ["spheres", "spheres+plane"])
def test_orientation_probe_analytic_fields(field, junctions):
    """A small step along each face normal lies in ``front``, the step back in ``back``
    (interfaces: 0.1 cell, >= 99.9 %; box caps: every outward step leaves the box, a tiny
    inward step lies in the cap's label)."""
    n = 40
    lo, hi = np.array([-1.0, -1.0, -1.0]), np.array([1.0, 1.5, 1.0])
    if field == "spheres":
        balls = [(np.array([0.1, 0.3, -0.2]), 0.55, 2), (np.array([0.1, 0.3, -0.2]), 0.25, 3),
                 (np.array([-0.6, -0.6, 0.5]), 0.3, 4)]
        plane = (np.array([0.3, -0.5, 0.8]), 5.0)
    else:
        balls = [(np.array([0.1, 0.3, -0.2]), 0.55, 2), (np.array([-0.5, -0.4, 0.4]), 0.3, 3),
                 (np.array([0.45, 0.9, 0.5]), 0.35, 4)]
        plane = (np.array([0.3, -0.5, 0.8]), 0.1)
    ax = [np.linspace(lo[i], hi[i], n + 1) for i in range(3)]
    pts = np.stack(np.meshgrid(*ax, indexing="ij"), axis=-1)
    lab = _field(pts, balls, plane)

    def classify_points(q):
        return _field(q, balls, plane)

    m = extract(lab, lo=lo, hi=hi, edge_search=5, classify_points=classify_points, junctions=junctions)
    check_mesh(m, lab)
    assert m.stats["extra_classifications"] > 0
    cen, nrm = m.centroids(), m.normals()
    cell = (hi - lo).min() / n
    inter = m.kind == KIND_INTERFACE
    if junctions == "split":  # the cones of split junction cells approximate within a cell
        a, b = m.stats["split_faces"]
        assert (b > a) == (field != "spheres")
        inter[a:b] = False
    h = 0.1 * cell
    ok = (_field(cen + h * nrm, balls, plane) == m.front) & (_field(cen - h * nrm, balls, plane) == m.back)
    assert np.mean(ok[inter]) >= 0.999, np.mean(ok[inter])
    cap = m.kind == KIND_BOUNDARY
    out = cen[cap] + h * nrm[cap]
    assert np.all(np.any((out > hi) | (out < lo), axis=1))  # normal out of the box
    cap &= m.back != UNDEFINED  # the not-defined caps at triple points have no field label
    ok_cap = _field(cen[cap] - 1e-3 * cell * nrm[cap], balls, plane) == m.back[cap]
    # caps cut by a curve keep slivers at lattice points closer than 1/32 cell to the true
    # curve (the 5-bit shift cannot reach the corner): ~0.5 % of the caps of a tilted plane
    assert np.mean(ok_cap) >= (0.999 if field == "spheres" else 0.99), np.mean(ok_cap)


def test_extract_rejects_bad_input():
    with pytest.raises(ValueError, match="3D"):
        extract(np.zeros((3, 3), np.int16))
    with pytest.raises(ValueError, match="integer"):
        extract(np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match="lo < hi"):
        extract(np.zeros((3, 3, 3), np.int16), lo=(0, 0, 0), hi=(1, 0, 1))
    with pytest.raises(ValueError, match="classify_points"):
        extract(np.zeros((3, 3, 3), np.int16), edge_search=2)
    with pytest.raises(ValueError, match="reserved"):
        extract(np.full((3, 3, 3), -3, np.int16))
    with pytest.raises(ValueError, match="junctions"):
        extract(np.zeros((3, 3, 3), np.int16), junctions="bogus")
    with pytest.raises(ValueError, match="0..5"):
        extract(_ball(6, 0.3), edge_search=7, classify_points=lambda p: np.zeros(len(p), np.int16))


def test_thread_counts_give_identical_meshes():
    lab = voronoi((30, 31, 29), np.random.default_rng(3), 5)
    a = extract(lab, threads=1)
    b = extract(lab, threads=2)
    assert np.array_equal(a.faces, b.faces) and np.array_equal(a.fine, b.fine)
    assert np.array_equal(a.front, b.front) and np.array_equal(a.back, b.back)
