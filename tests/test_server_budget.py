"""The session's triangle budget (server/budget.py) and in-place remeshing, on the engine in-process."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from basinviz import lattice
from basinviz.codec import ClientModel
from basinviz.server.budget import eta_seconds, units_of_cells, units_of_patches
from basinviz.server.refiner_engine import RefinerEngine
from basinviz.systems import system

VIEW = (0.3, 0.5, -0.8)


@settings(max_examples=60, deadline=None)
@given(level=st.integers(3, 9), data=st.data())
def test_units_of_cells_are_the_level3_roots_holding_them(level, data):
    N = 9
    n = 1 << level
    o = np.array(data.draw(st.lists(st.tuples(*[st.integers(0, n - 1)] * 3), min_size=1, max_size=20)), np.int64)
    org = o << (N - level)
    ids = lattice.cell_ids(np.full(len(o), level), org, max_level=N)
    root = org >> (N - 3)
    want = lattice.morton_encode(root[:, 0], root[:, 1], root[:, 2])
    assert np.array_equal(units_of_cells(ids), want)
    rid = lattice.cell_ids(np.full(len(o), 3), root << (N - 3), max_level=N)
    assert np.array_equal(units_of_patches((rid << 3) | 5), want)


def run(eng, view=VIEW):
    frames = list(eng.prologue())
    while (r := eng.step(view)) is not None:
        frames += eng.encode(r.changes)
    return frames


def test_lorenz_stops_within_the_budget_with_a_reason_and_per_unit_counts_add_up():
    eng = RefinerEngine(system("lorenz"), settings=dict(max_level=6, curvature=20.0, triangle_budget=12_000))
    frames = run(eng)
    s = eng.stats()
    assert not s.done and s.stopped == "budget" and s.triangles <= 12_000
    assert s.needed > 12_000 and s.next_level > 0 and s.projected > s.triangles
    assert eng.unit_tri.sum() == s.triangles  # per-unit bookkeeping = the total
    c = ClientModel()
    for f in frames:
        c.feed(f)
    assert c.n_triangles == s.triangles  # what the client draws is what was counted
    # a larger budget goes on from there, no point classified twice
    n0 = eng.new_classified
    eng.set_budget(10_000_000)
    run(eng)
    assert eng.stats().done and eng.new_classified > n0
    assert eng.known.count == eng.stats().classified


def test_game3d_is_not_limited_by_the_default_budget():
    eng = RefinerEngine(system("game3d"), settings=dict(max_level=6, curvature=20.0))
    run(eng)
    s = eng.stats()
    assert s.done and not s.stopped and s.budget == 3_000_000 and s.budget_mode == "full"


def test_remesh_moves_vertices_classifies_nothing_and_keeps_the_cells():
    eng = RefinerEngine(system("game3d"), settings=dict(max_level=5, curvature=20.0))
    frames = run(eng)
    c = ClientModel()
    for f in frames:
        c.feed(f)
    cells0 = set(eng.ntri)
    t0 = c.arrays()[0].copy()
    n0, k0 = eng.new_classified, eng.known.count
    cs = eng.remesh(smoothing=0.75, edge_search=0)
    for f in eng.encode(cs):
        c.feed(f)
    assert eng.new_classified == n0 and eng.known.count == k0  # nothing classified
    assert set(eng.ntri) == cells0  # the same octree cells, triangulated anew
    t1 = c.arrays()[0]
    assert c.n_triangles == eng.stats().triangles
    assert len(t1) != len(t0) or not np.array_equal(t1, t0)
    # edge search classifies its new bisection samples only (some fall on finer lattice points the
    # octree never had); back and forth nothing more
    eng.remesh(smoothing=0.0, edge_search=2)
    n1 = eng.new_classified
    assert n1 > n0
    eng.remesh(smoothing=0.0, edge_search=0)
    eng.remesh(smoothing=0.0, edge_search=2)
    assert eng.new_classified == n1


def test_eta():
    assert eta_seconds(elapsed=10, triangles=100, target=400, done=False) == 30
    assert eta_seconds(elapsed=10, triangles=0, target=400, done=False) is None
    assert eta_seconds(elapsed=10, triangles=400, target=400, done=True) == 0
