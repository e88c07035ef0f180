"""Curvature-driven adaptive refinement (§3.1.1): curved surfaces reach the finest level, flat ones
stay coarse, and the estimate does not depend on how a cell's surface piece is triangulated."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from basinviz.octree import Refiner
from basinviz.octree.curvature import vector_areas as _vector_areas
from basinviz.systems import system, system_from_expressions

BOX = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))


def _field(expr):
    return system_from_expressions(f"label = {expr}", kind="field", domain=BOX)


def _surface_levels(r):
    f = r.forest
    live = f.live()
    return f.lev[live[f.kind[live] > 0]].astype(int)


@pytest.mark.parametrize("smoothing", [0.0, 1.0])
@pytest.mark.parametrize("name", ["torus", "sphere"])
def test_curved_surfaces_reach_the_finest_level(name, smoothing):
    # tube radius 0.25 / sphere radius 0.4 in a box of 2: a level-5 cell (0.0625) turns the normal by
    # more than 20° between neighbours, so a 20° threshold must refine on to level 6 nearly everywhere
    spec = system("torus") if name == "torus" else _field("where(x**2 + y**2 + z**2 < 0.4**2, 1, 0)")
    N = 6
    r = Refiner(spec, max_level=N, curvature=20.0, smoothing=smoothing).run()
    lev = _surface_levels(r)
    assert lev.min() >= N - 1, np.bincount(lev)
    assert (lev == N).mean() > 0.6, np.bincount(lev)
    # …and the threshold still saves work compared with refining every surface cell
    full = Refiner(spec, max_level=N, curvature=0.0, smoothing=smoothing).run()
    assert r.stats()["classified_points"] < full.stats()["classified_points"]


@pytest.mark.parametrize("smoothing", [0.0, 1.0])
@pytest.mark.parametrize("expr", ["where(x + 0.3*y < 0.1, 0, 1)", "where(x + 0.37*y + 0.21*z < 0.05, 0, 1)"])
def test_flat_surfaces_stay_coarse(expr, smoothing):
    r = Refiner(_field(expr), max_level=6, curvature=20.0, smoothing=smoothing).run()
    lev = _surface_levels(r)
    assert lev.size > 0 and lev.max() <= 4, np.bincount(lev)


def test_curvature_estimate_is_larger_on_the_tube_than_on_a_plane():
    tor = Refiner(system("torus"), max_level=5, start_level=4, curvature=1.0)
    tor.step()
    pla = Refiner(_field("where(x + 0.3*y < 0.1, 0, 1)"), max_level=5, start_level=4, curvature=1.0)
    pla.step()
    ct = tor.curvature_of(tor.forest.live()[tor.forest.kind[tor.forest.live()] == 1])
    cp = pla.curvature_of(pla.forest.live()[pla.forest.kind[pla.forest.live()] == 1])
    assert np.isfinite(ct).all() and np.isfinite(cp).all()
    assert np.median(ct) > 20.0 > np.percentile(cp, 90)


def _fan(loop, root):
    k = len(loop)
    return np.array([[loop[root], loop[(root + i) % k], loop[(root + i + 1) % k]] for i in range(1, k - 1)],
                    np.int32)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(*[st.integers(-40, 40)] * 3), min_size=3, max_size=9, unique=True),
       st.integers(0, 8), st.integers(0, 8))
def test_vector_area_ignores_the_triangulation(pts, r1, r2):
    """Fanning a loop from any root (or from an added centre) gives the same vector area: the
    estimate cannot react to how transition cells are triangulated."""
    loop = np.array(pts, np.int32)
    k = len(loop)
    a, b = _fan(loop, r1 % k), _fan(loop, r2 % k)
    c = np.round(loop.mean(axis=0)).astype(np.int32)
    cen = np.array([[c, loop[i], loop[(i + 1) % k]] for i in range(k)], np.int32)
    out = []
    for t in (a, b, cen):
        o = np.zeros((1, 3))
        n = len(t)
        _vector_areas(t, np.array([0, n], np.int64), np.ones(n, np.int16), np.zeros(n, np.int16), o)
        out.append(o[0])
    assert np.allclose(out[0], out[1]) and np.allclose(out[0], out[2])
    # orientation follows the labels: swapping front/back flips it
    o = np.zeros((1, 3))
    _vector_areas(a, np.array([0, len(a)], np.int64), np.zeros(len(a), np.int16), np.ones(len(a), np.int16), o)
    assert np.allclose(o[0], -out[0])


@pytest.mark.parametrize("name", ["game3d", "torus"])
def test_estimates_kept_across_steps_equal_fresh_ones(name):
    """Normals and neighbour lists kept between steps (modification grid, :mod:`.curvature`) give
    the estimate a memo-free computation gives, after every step of a view-ordered run (a stale
    list or normal — a neighbour subdivided since — changes some leaf's angle)."""
    from basinviz.octree.curvature import curvature

    r = Refiner(system(name), max_level=6, curvature=20.0)
    view = (1.0, 0.8, 0.6)
    checked = 0
    while not r.done:
        r.step(view)
        f = r.forest
        live = f.live()
        b = np.ascontiguousarray(live[f.kind[live] == 1], np.int64)
        kept = r.curvature_of(b)
        n = r.normal.shape[0]
        fresh_memo = (np.zeros(n, np.int32), np.zeros_like(r._gmod), np.int64(r._gsh), np.int32(1),
                      np.full(n, -1, np.int64), np.zeros(n, np.int8), np.zeros(1 << 16, np.int32),
                      np.zeros(1, np.int64))
        fresh = curvature(b, f.org, f.lev, f.kind, f.lab, r.normal, r.max_level, f.nodes.keys_arr,
                          f.nodes.vals_arr, np.zeros((n, 3), np.float32), np.zeros(n, np.int32), 1, fresh_memo)
        np.testing.assert_array_equal(kept, fresh)
        checked += len(b)
    assert checked > 1000
