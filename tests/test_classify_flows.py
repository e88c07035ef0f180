"""Flow-specific stopping rules of the blocked kernel: the early trap (validated fast-trap radius of
stable fixed points, tested every ``sub_every`` samples) and the overlap hold (cells shared by two
cell-set attractors) must give the labels of the plain confirmation rule, with fewer samples; the
vectorised RK4 lockstep must equal the single-lane integrator bit for bit."""
from __future__ import annotations

import numpy as np
import pytest

import basinviz
from basinviz import systems
from basinviz.classify import classify
from basinviz.classify._spec import sub_every
from basinviz.classify.catalog import AttractorCatalog
from basinviz.classify.engine import Prepared, seeded_catalog
from basinviz.classify.kernels import I_HOLD, I_NATTR, thread_count
from basinviz.labels import DIVERGED, UNRESOLVED


def _pts(spec, n, seed):
    lo, hi = np.array(spec.domain)
    return lo + np.random.default_rng(seed).random((n, 3)) * (hi - lo)


def _kernel(prep, cat, pts, *, trap=True, hold=True, max_iter=None):
    n = len(pts)
    grid, epts, eper, erad2, n_attr, ecoff, ecells = cat.kernel_arrays()
    iset = prep.settings.iset(max_iter)
    iset[I_NATTR] = n_attr
    iset[I_HOLD] = 1 if hold else 0
    trap2 = cat.trap_radii2() if trap else np.zeros_like(cat.trap_radii2())
    lab, state, it, tr = np.empty(n, np.int16), np.empty((n, 3)), np.empty(n, np.int64), np.empty(n, np.int64)
    with thread_count(1):
        prep.mod.run_points(pts, pts, np.zeros(n, np.int64), prep.p, iset, prep.settings.fset(), grid, epts, eper,
                            erad2, ecoff, ecells, cat.exclusive_entries(), trap2, lab, state, it, tr)
    return lab, it


def test_sub_every_divides_check_and_maps_are_unchanged():
    assert sub_every("map", 16, 1) == 16 and sub_every("map", 8, 1) == 8
    for check in (1, 6, 16, 25):
        for steps in (1, 5, 10, 80):
            s = sub_every("flow", check, steps)
            assert check % s == 0 and 1 <= s <= max(1, 32 // steps)
    assert [Prepared(systems.system(n)).settings.sub_every for n in ("lorenz84", "lorenz", "thomas", "game3d")] == \
        [1, 2, 2, 16]


@pytest.mark.parametrize("name", ["thomas", "lorenz84"])
def test_early_trap_same_labels_fewer_samples(name):
    spec = systems.system(name)
    prep = Prepared(spec)
    cat = seeded_catalog(prep)
    assert cat.trap_radii2().any(), "no fixed point with a fast-trap radius: the rule is not exercised"
    pts = _pts(spec, 400 if name == "thomas" else 200, seed=7)
    lab_a, it_a = _kernel(prep, cat, pts, trap=True)
    lab_b, it_b = _kernel(prep, cat, pts, trap=False)
    assert np.array_equal(lab_a, lab_b)
    fp = [a.id for a in cat.attractors if a.kind == "fixed point"]
    on_fp = np.isin(lab_a, fp)
    assert on_fp.any() and np.all(it_a <= it_b) and it_a[on_fp].sum() < 0.9 * it_b[on_fp].sum()


def test_fast_trap_radius_is_inside_and_holds_on_random_starts():
    """Independent check of the validation: orbits from random points of the fast-trap ball (not
    the validation's directions) stay within the trapping radius and converge."""
    spec = systems.system("thomas")
    prep = Prepared(spec)
    cat = seeded_catalog(prep)
    st = prep.settings
    m = 2 * st.confirm * st.check_every
    buf = np.empty((m, 3))
    rng = np.random.default_rng(0)
    for a in cat.attractors:
        assert 0.0 < a.trap <= 0.5 * a.radius
        fp = a.points[0]
        for _ in range(40):
            d = rng.normal(size=3)
            q = fp + a.trap * rng.random() ** (1 / 3) * d / np.linalg.norm(d)
            assert prep.mod.trajectory(q[0], q[1], q[2], prep.p, st.dt, st.sample_steps, buf) == m
            dist = np.sqrt(((buf - fp) ** 2).sum(1))
            assert dist.max() <= a.radius and dist[-1] < a.trap


def test_overlap_hold_same_labels_fewer_samples():
    spec = systems.system("lorenz84")
    prep = Prepared(spec)
    cat = seeded_catalog(prep)
    sets = [a.id for a in cat.attractors if a.kind == "chaotic/other"]
    assert len(sets) >= 2
    pts = _pts(spec, 160, seed=3)
    lab_a, it_a = _kernel(prep, cat, pts, hold=True)
    lab_b, it_b = _kernel(prep, cat, pts, hold=False)
    assert np.array_equal(lab_a, lab_b)
    later = lab_a == sets[1]  # the set that shares cells with the first one
    assert later.sum() >= 10 and it_a[later].sum() < 0.7 * it_b[later].sum()


def test_vectorised_lockstep_equals_single_lane_integrator():
    """A lane's final state after the kernel gave up (-2) equals ``trajectory`` from its start."""
    spec = systems.system("lorenz")
    prep = Prepared(spec)
    cat = prep.empty_catalog()  # nothing known: every lane runs to max_iter
    pts = _pts(spec, 37, seed=1)
    st = prep.settings
    lab, state, it, _ = prep.run(cat, pts, max_iter=32)
    assert np.all(lab == UNRESOLVED) and np.all(it == 32)
    buf = np.empty((32, 3))
    for p, s in zip(pts, state):
        prep.mod.trajectory(p[0], p[1], p[2], prep.p, st.dt, st.sample_steps, buf)
        assert np.array_equal(buf[-1], s)


def test_early_trap_leaves_diverged_alone(monkeypatch):
    # flow with a stable fixed point c (mid-cell of the catalog grid) for |u| < 1, u = x - c, and
    # escape to infinity beyond
    defs = "u = x - 0.06\nv = y - 0.07\nw = z - 0.05\nq = u**2 + v**2 + w**2 - 1\n"
    spec = basinviz.system_from_expressions(
        defs + "x' = u * q\ny' = v * q\nz' = w * q", kind="flow", domain=((-2, -2, -2), (2, 2, 2)), name="escape",
        settings={"max_iter": 400, "dt": 0.01, "sample_steps": 10, "diverge_norm": 1e3, "tol": 1e-7})
    pts = _pts(spec, 300, seed=2)
    res = classify(spec, pts, threads=1)
    r = np.linalg.norm(pts - (0.06, 0.07, 0.05), axis=1)
    assert np.all(res.labels[(r > 1.05)] == DIVERGED) and np.all(res.labels[r < 0.95] == 0)
    assert (r < 0.95).sum() >= 10 and res.catalog.trap_radii2()[0] > 0.0
    monkeypatch.setattr(AttractorCatalog, "trap_radii2", lambda self: np.zeros(len(self) + len(self.saddles)))
    plain = classify(spec, pts, threads=1)
    assert np.array_equal(plain.labels, res.labels) and plain.iterations > res.iterations


def test_catalog_json_keeps_trap_and_old_json_has_none():
    spec = systems.system("thomas")
    cat = seeded_catalog(Prepared(spec))
    back = AttractorCatalog.from_json(cat.to_json())
    assert [a.trap for a in back.attractors] == [a.trap for a in cat.attractors]
    assert np.array_equal(back.trap_radii2(), cat.trap_radii2())
    d = cat.to_dict()
    for a in d["attractors"]:
        del a["trap"]  # a catalog saved before the early trap existed: no early trap, old rule
    assert not AttractorCatalog.from_json(d).trap_radii2().any()
