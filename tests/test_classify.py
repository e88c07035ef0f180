"""Classification engine: integrator accuracy, symmetry, determinism, executors, special labels,
the saddle trap (Game3D at mu=2.1), catalog round trips."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from basinviz import systems
from basinviz.classify import AttractorCatalog, LocalExecutor, classify, slice
from basinviz.classify.catalog import DIVERGED_COLOR, PALETTE, UNRESOLVED_COLOR
from basinviz.classify.engine import Prepared


def _points(spec, n, seed=3):
    lo, hi = np.array(spec.domain)
    return lo + np.random.default_rng(seed).random((n, 3)) * (hi - lo)


def test_rk4_matches_solve_ivp_on_lorenz():
    spec = systems.system("lorenz")
    prep = Prepared(spec)
    st = prep.settings
    x0 = np.array([1.0, 2.0, 20.0])
    n = 20  # 20 samples of 10 RK4 steps of dt=0.01: t = 2
    out = np.empty((n, 3))
    assert prep.mod.trajectory(*x0, prep.p, st.dt, st.sample_steps, out) == n
    s, r, b = prep.p

    def f(t, u):
        return [s * (u[1] - u[0]), u[0] * (r - u[2]) - u[1], u[0] * u[1] - b * u[2]]

    t = st.dt * st.sample_steps * np.arange(1, n + 1)
    ref = solve_ivp(f, (0, t[-1]), x0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=t).y.T
    err = np.abs(out - ref).max() / np.abs(ref).max()
    assert err < 1e-5, err  # measured 2.4e-6 (docs/CLASSIFY.md)
    # and the error is the RK4 one: halving dt shrinks it ~16x
    out2 = np.empty((n, 3))
    prep.mod.trajectory(*x0, prep.p, st.dt / 2, st.sample_steps * 2, out2)
    err2 = np.abs(out2 - ref).max() / np.abs(ref).max()
    assert 8 < err / err2 < 32


def _swap_ids(catalog, perm):
    """Attractor id map induced by permuting coordinates of the representative points."""
    out = {}
    for a in catalog.attractors:
        q = a.points[0][list(perm)]
        d = [np.abs(b.points - q).sum(1).min() for b in catalog.attractors]
        out[a.id] = int(np.argmin(d))
    return out


def test_game3d_slice_symmetric_q1_q2():
    mu = 1.95
    res = slice(systems.system("game3d"), axis="z", at=1 - 1 / (2 * mu), res=201)
    L = res.labels
    assert set(np.unique(L)) == {-1, 0, 1, 2, 3}  # five regions
    m = _swap_ids(res.catalog, (1, 0, 2))
    assert sorted(m.values()) == [0, 1, 2, 3] and sum(k != v for k, v in m.items()) == 2
    T = L.T.copy()
    pos = T >= 0
    T[pos] = np.array([m[i] for i in range(4)])[T[pos]]
    assert np.array_equal(T, L)


def test_lorenz_rho20_two_symmetric_basins():
    spec = systems.system("lorenz")
    pts = _points(spec, 1500)
    c = classify(spec, pts)
    assert len(c.catalog) == 2 and set(np.unique(c.labels)) == {0, 1}
    mirrored = pts * np.array([-1.0, -1.0, 1.0])
    c2 = classify(spec, mirrored, catalog=c.catalog)
    m = _swap_ids(c.catalog, (0, 1, 2))  # identity on coordinates: find the mirrored attractor below
    a0 = c.catalog[0].points[0] * np.array([-1, -1, 1])
    assert np.allclose(a0, c.catalog[1].points[0], atol=1e-4)
    assert m == {0: 0, 1: 1}
    assert np.array_equal(c2.labels, 1 - c.labels)
    b = 8 / 3
    cpm = np.array([[np.sqrt(b * 19), np.sqrt(b * 19), 19], [-np.sqrt(b * 19), -np.sqrt(b * 19), 19]])
    lab = classify(spec, cpm, catalog=c.catalog).labels
    assert lab[0] != lab[1] and set(lab) == {0, 1}


def test_determinism_threads_batches():
    spec = systems.system("lorenz84")
    pts = _points(spec, 600, seed=11)
    ref = classify(spec, pts, threads=1).labels
    assert np.array_equal(classify(spec, pts, threads=2).labels, ref)
    for bs in (1, 97, 500):
        assert np.array_equal(classify(spec, pts, batch_size=bs, threads=2).labels, ref), bs
    # reversed order of the points gives the reversed labels
    assert np.array_equal(classify(spec, pts[::-1].copy()).labels, ref[::-1])


_CHILD = """
import sys, json, numpy as np
from basinviz import systems
from basinviz.classify import classify
pts = np.load(sys.argv[1])
c = classify(systems.system(sys.argv[2]), pts, threads=1)
np.save(sys.argv[3], c.labels)
print(json.dumps([a.points[0].tolist() for a in c.catalog.attractors]))
"""


@pytest.mark.parametrize("name", ["game3d", "lorenz84"])
def test_determinism_fresh_process(tmp_path, name):
    spec = systems.system(name)
    pts = _points(spec, 1000, seed=5)
    np.save(tmp_path / "p.npy", pts)
    env = dict(os.environ, BASINVIZ_NO_CATALOG_CACHE="1")  # seed from scratch in the child
    out = subprocess.run([sys.executable, "-c", _CHILD, str(tmp_path / "p.npy"), name, str(tmp_path / "l.npy")],
                         env=env, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    c = classify(spec, pts, threads=2)
    assert np.array_equal(np.load(tmp_path / "l.npy"), c.labels)
    assert np.allclose(json.loads(out.stdout), [a.points[0].tolist() for a in c.catalog.attractors])


@pytest.mark.slow
def test_dask_local_cluster_equals_local():
    distributed = pytest.importorskip("distributed")
    from basinviz.classify import DaskExecutor

    spec = systems.system("game3d")
    pts = _points(spec, 20000, seed=8)
    local = classify(spec, pts, batch_size=4096)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl, \
            distributed.Client(cl) as client:
        ex = DaskExecutor(client=client)
        done = []
        dist = classify(spec, pts, executor=ex, batch_size=4096, progress=lambda d, t: done.append((d, t)))
        pids = set(client.run(os.getpid).values())
    assert os.getpid() not in pids and len(pids) == 2
    assert np.array_equal(dist.labels, local.labels)
    assert done[-1] == (20000, 20000) and [d for d, _ in done] == sorted(d for d, _ in done)


def test_nan_overflow_and_singular_orbits_diverge():
    g = systems.system("game3d")
    pts = np.array([[100.0, 100.0, 100.0], [np.nan, 0.5, 0.5], [np.inf, 0.0, 0.0], [0.7436, 0.7436, 0.7436]])
    lab = classify(g, pts).labels
    assert list(lab[:3]) == [-1, -1, -1] and lab[3] >= 0
    n = systems.system("newton3d")
    # 8xyz = 1: the Newton step divides by zero -> non-finite -> diverged
    lab = classify(n, np.array([[0.5, 0.5, 0.5], [1.0, 0.25, 0.5]])).labels
    assert list(lab) == [-1, -1]


def test_unresolved_when_budget_too_small():
    spec = systems.system("lorenz").with_settings(max_iter=16)
    prep = Prepared(spec)
    cat = prep.empty_catalog()
    cat.seeded = True  # an empty, "seeded" catalog: nothing known, so nothing can be confirmed...
    lab, *_ = prep.run(cat, np.array([[1.0, 1.0, 1.0]]))
    assert lab[0] == -2  # ...within 16 samples


def test_game3d_mu21_saddle_on_diagonal_is_not_an_attractor():
    mu = 2.1
    spec = systems.system("game3d", mu=mu)
    nash = 1 - 1 / (2 * mu)
    t = np.linspace(0.3, 1.05, 61)
    diag = np.stack([t, t, t], 1)  # the invariant diagonal: orbits converge to the Nash saddle
    c = classify(spec, diag)
    for a in c.catalog.attractors:
        assert not np.any(np.abs(a.points - nash).max(1) < 1e-3), "saddle accepted as attractor"
    assert any(np.abs(p - nash).max() < 1e-6 for pts, _ in c.catalog.saddles for p in pts)
    assert np.all(c.labels >= -1)  # never unresolved: restarted off the diagonal and settled
    inside = (t > 0.4) & (t < 1.0)
    assert np.all(c.labels[inside] >= 0)
    # the perturbed restarts land in the basins of genuine attractors nearby
    rho = []
    prep = Prepared(spec)
    from basinviz.classify.detect import spectral_radius

    for a in c.catalog.attractors:
        if a.kind != "chaotic/other":
            rho.append(spectral_radius(prep.mod, a.points[0].copy(), prep.p, prep.settings, a.period))
    assert rho and max(rho) < 1


def test_catalog_json_roundtrip_and_colours():
    spec = systems.system("game3d")
    c = classify(spec, _points(spec, 500))
    cat = c.catalog
    again = AttractorCatalog.from_json(cat.to_json())
    assert again.to_json() == cat.to_json()
    assert [a.kind for a in again.attractors] == ["fixed point"] * 4
    keys = [a.sort_key() for a in cat.attractors]
    assert keys == sorted(keys)
    cols = [a.color for a in cat.attractors] + [DIVERGED_COLOR, UNRESOLVED_COLOR]
    assert len(set(cols)) == len(cols) and cols[0] == PALETTE[0]
    lab2 = classify(spec, _points(spec, 500), catalog=again).labels
    assert np.array_equal(lab2, c.labels)
    with pytest.raises(ValueError, match="different system"):
        classify(systems.system("game3d", mu=1.9), _points(spec, 10), catalog=again)
    with pytest.raises(ValueError, match="malformed"):
        AttractorCatalog.from_json("{}")


def test_bad_points_rejected():
    spec = systems.system("game3d")
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        classify(spec, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="numeric"):
        classify(spec, [["a", "b", "c"]])
    assert classify(spec, np.zeros((0, 3))).labels.shape == (0,)


def test_field_kind_matches_systems_evaluation():
    spec = systems.system("voronoi")
    pts = _points(spec, 3000)
    c = classify(spec, pts, threads=2)
    assert c.labels.dtype == np.int16
    assert np.array_equal(c.labels, systems.evaluate_field(spec, pts))
    assert c.catalog.labels_present == sorted(set(c.labels.tolist()))


def test_progress_and_local_executor():
    spec = systems.system("game3d")
    pts = _points(spec, 5000)
    seen = []
    c = classify(spec, pts, executor=LocalExecutor(threads=1), batch_size=1000, progress=lambda d, t: seen.append(d))
    assert seen == [0, 1000, 2000, 3000, 4000, 5000]
    assert c.iterations > 0 and c.labels.shape == (5000,)


def _recurrent_run_slow(cells, k):
    first, run = set(), 0
    for i, c in enumerate(cells):
        if c in first:
            run += 1
            if run >= k:
                return i
        else:
            first.add(c)
            run = 0
    return -1


from hypothesis import given, settings, strategies as hst  # noqa: E402


@settings(max_examples=150, deadline=None)
@given(hst.lists(hst.integers(0, 40), max_size=300), hst.integers(1, 40))
def test_recurrence_run_matches_sequential_definition(cells, k):
    from basinviz.classify.detect import _first_recurrent_run

    assert _first_recurrent_run(np.array(cells, np.int64), k) == _recurrent_run_slow(cells, k)
