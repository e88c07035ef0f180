"""Octree surface vs the mesh engineer's uniform extraction; edge search; orientation; errors."""
from __future__ import annotations

import numpy as np
import pytest

from basinviz import lattice
from basinviz.mesh import extract
from basinviz.octree.surface import mesh_leaves
from test_octree_surface import (MiniForest, assert_closed_per_label, full_surface, sphere_field,
                                 surface_refined, voronoi_field)


def _uniform(N, fn):
    f = MiniForest(N, fn)
    while (f.level < N).any():
        f.subdivide(np.ones(f.origin.shape[0], bool))
    return f


def _tri_set(tri, front, back):
    """Canonical set of triangles: rotation-normalised vertex triples with their labels."""
    out = set()
    for t, fr, bk in zip(np.asarray(tri, np.int64).tolist(), front.tolist(), back.tolist()):
        t = [tuple(v) for v in t]
        i = t.index(min(t))
        out.add((tuple(t[i:] + t[:i]), fr, bk))
    return out


@pytest.mark.parametrize("smoothing", [0.0, 1.0])
def test_uniform_forest_equals_uniform_mesh(smoothing):
    """A uniformly refined forest gives exactly the triangles of mesh.extract on the same lattice."""
    N = 4
    sites = [(0.2, 0.3, 0.4), (0.8, 0.2, 0.6), (0.5, 0.9, 0.3), (0.45, 0.5, 0.5)]
    fn = voronoi_field(N, sites)
    f = _uniform(N, fn)
    n = 1 << N
    g = np.stack(np.meshgrid(*[np.arange(n + 1)] * 3, indexing="ij"), -1).reshape(-1, 3)
    vol = fn(g).reshape(n + 1, n + 1, n + 1)
    ref = extract(vol, lo=(0, 0, 0), hi=(n, n, n), smoothing=smoothing, boundary=False)
    mine = mesh_leaves(f.leaves(), cache=f.cache, max_level=N, smoothing=smoothing)
    rt = ref.fine[ref.faces]
    assert (rt % 1 == 0).all()
    assert _tri_set(mine.triangles, mine.front, mine.back) == _tri_set(rt, ref.front, ref.back)


def test_edge_search_moves_vertices_to_the_true_surface():
    N = 5
    centre, radius = np.array([0.5, 0.5, 0.5]), 0.29
    fn = sphere_field(N, centre, radius)
    rng = np.random.default_rng(3)
    f = surface_refined(N, fn, rounds=2, rng=rng, p=0.7)
    calls = []

    def sampler(fine):
        calls.append(len(fine))
        return fn(np.asarray(fine, np.float64) / lattice.FINE)

    c = centre * (1 << N)
    r = radius * (1 << N)

    def err(m):
        v = m.triangles.reshape(-1, 3).astype(float) / lattice.FINE
        on_edge = (m.triangles.reshape(-1, 3) % lattice.FINE != 0).sum(1) == 1
        return np.abs(np.linalg.norm(v[on_edge] - c, axis=1) - r)

    plain = mesh_leaves(f.leaves(), cache=f.cache, max_level=N)
    es = mesh_leaves(f.leaves(), cache=f.cache, max_level=N, edge_search=5, sampler=sampler)
    assert es.extra_classifications > 0 and len(calls) == 5  # one batch per bisection step
    assert err(es).mean() < 0.5 * err(plain).mean()
    # crossings within 1/32 of their (sub-)edge of the true crossing: largest edge here is 4 cells
    assert err(es).max() < 4 / 32 + 1e-9 + 0.05
    # still closed with the caps (same sampler on both)
    from basinviz.octree.boundary import boundary_faces
    b = boundary_faces(f.leaves(), cache=f.cache, max_level=N, edge_search=5, sampler=sampler)
    tri = np.concatenate([es.triangles, b.triangles]).astype(np.int64)
    assert_closed_per_label(tri, np.concatenate([es.front, b.front]), np.concatenate([es.back, b.back]))


def test_normals_point_into_front_on_a_sphere():
    N = 6
    centre = np.array([0.45, 0.5, 0.55])
    fn = sphere_field(N, centre, 0.33)  # inside = 1, outside = 0 → back 0, front 1: normals inward
    f = surface_refined(N, fn, rounds=3, rng=np.random.default_rng(5), p=0.7)
    m, b, tri, front, back = full_surface(f)
    t = m.triangles.astype(float)
    nrm = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    towards_centre = np.einsum("ij,ij->i", nrm, centre * (1 << N) * lattice.FINE - t.mean(1)) > 0
    assert (m.back == 0).all() and (m.front == 1).all()
    assert towards_centre.mean() > 0.995
    assert m.transition.sum() > 20
    # caps point out of the box
    cb = b.triangles.astype(float)
    n2 = np.cross(cb[:, 1] - cb[:, 0], cb[:, 2] - cb[:, 0])
    axis = b.tri_face // 2
    out = np.where(b.tri_face % 2 == 1, 1.0, -1.0)
    assert (n2[np.arange(len(n2)), axis] * out > 0).all()


def test_bad_input_is_reported():
    N = 4
    f = MiniForest(N, sphere_field(N, (0.5, 0.5, 0.5), 0.3))
    lv = f.leaves()
    with pytest.raises(ValueError, match="smoothing"):
        mesh_leaves(lv, cache=f.cache, max_level=N, smoothing=-1.0)
    with pytest.raises(ValueError, match="sampler"):
        mesh_leaves(lv, cache=f.cache, max_level=N, edge_search=3)
    lv.labels[0, 0] = f.cache.MISSING
    with pytest.raises(ValueError, match="corner"):
        mesh_leaves(lv, cache=f.cache, max_level=N)


def test_unbalanced_forest_is_refused():
    """A leaf beside a neighbour two levels finer (2:1 violated) is an error, not a crack."""
    N = 5
    f = MiniForest(N, sphere_field(N, (0.0, 0.0, 0.0), 4.2 / 32))  # crosses root (1,0,0)'s y-edge at x=4
    f.subdivide((f.origin == 0).all(axis=1))
    f.subdivide((f.origin == [2, 0, 0]).all(axis=1))  # level-5 leaves now touch the level-3 root (1,0,0)
    with pytest.raises(ValueError, match="2:1"):
        mesh_leaves(f.leaves(), cache=f.cache, max_level=N)
