"""Parameter sweeps: range parsing, attractor matching, the store (resume), JSON/CSV/PNG outputs."""
from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from PIL import Image

import basinviz
from basinviz.analysis.sweep import match, parse_range, sweep
from basinviz.store import Store


def test_parse_range():
    name, v = parse_range("mu=1.8:2.1:31")
    assert name == "mu" and len(v) == 31 and v[0] == 1.8 and v[-1] == 2.1
    assert np.allclose(np.diff(v), 0.01)
    for bad in ("mu=1.8:2.1", "mu", "=1:2:3", "mu=a:2:3", "mu=1:2:0"):
        with pytest.raises(ValueError, match="--param"):
            parse_range(bad)


def test_match_nearest_below_threshold():
    prev = {0: np.array([[0.0, 0.0, 0.0]]), 1: np.array([[1.0, 0.0, 0.0]])}
    cur = {0: np.array([[1.02, 0.0, 0.0]]), 1: np.array([[0.01, 0.0, 0.0]]), 2: np.array([[5.0, 5.0, 5.0]])}
    assert match(prev, cur, threshold=0.1) == {0: 1, 1: 0}  # label 2 is new: left to the caller
    assert match(prev, cur, threshold=0.001) == {}


def test_sweep_game3d_births_vanishings_and_resume(tmp_path):
    spec = basinviz.system("game3d")
    store = Store(tmp_path / "data")
    sw = sweep(spec, "mu", [1.8, 1.95, 2.1], level=4, store=store)
    p18, p195, p21 = sw.points
    assert [a["kind"] for a in p18.attractors] == ["fixed point"]  # only the Nash point
    nash = p18.attractors[0]["id"]
    assert p195.born == (1, 2, 3) and p195.vanished == ()
    assert nash in {a["id"] for a in p195.attractors}  # matched across the values
    assert p21.vanished == (nash,) and {a["id"] for a in p21.attractors} == {1, 2, 3}
    for p in sw.points:
        assert sum(p.fractions.values()) == pytest.approx(1.0) and not p.cached
    assert [c[0] for c in sw.changes()] == [1.95, 2.1]
    again = sweep(spec, "mu", [1.8, 1.95, 2.1], level=4, store=store)  # resumed: nothing recomputed
    assert all(p.cached for p in again.points)
    assert [p.fractions for p in again.points] == [p.fractions for p in sw.points]
    # outputs
    sw.write_json(tmp_path / "s.json")
    d = json.loads((tmp_path / "s.json").read_text())
    assert d["param"] == "mu" and [c["value"] for c in d["changes"]] == [1.95, 2.1]
    sw.write_csv(tmp_path / "s.csv")
    rows = list(csv.reader(open(tmp_path / "s.csv")))
    assert rows[0] == ["mu", "basin_-1", "basin_0", "basin_1", "basin_2", "basin_3"] and len(rows) == 4
    assert float(rows[1][2]) == pytest.approx(p18.fractions[nash]) and float(rows[3][2]) == 0.0
    sw.plot(tmp_path / "s.png")
    im = Image.open(tmp_path / "s.png")
    assert im.format == "PNG" and im.size == (800, 450)


def test_sweep_keep_puts_models_in_the_store(tmp_path):
    spec = basinviz.system("game3d")
    store = Store(tmp_path / "data")
    sweep(spec, "mu", [2.0], level=3, store=store, keep=True)
    ds = store.dataset(spec.with_params(mu=2.0).hash)
    assert ds.count() > 0 and ds.load_catalog() is not None


def test_sweep_rejects_bad_parameters():
    with pytest.raises(ValueError, match="outside its range"):
        sweep(basinviz.system("game3d"), "mu", [1.9, 9.0], level=3)
    with pytest.raises(ValueError, match="unknown parameter"):
        sweep(basinviz.system("game3d"), "nope", [1.0], level=3)


@pytest.fixture(scope="module")
def dask_cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        yield cluster, client


def _tasks_done(cluster) -> int:
    """Classification tasks the cluster has finished so far (transitions into memory)."""
    return sum(v.state_counts.get("memory", 0) for k, v in cluster.scheduler.task_prefixes.items() if "dask_task" in k)


def test_sweep_on_a_dask_cluster_equals_the_local_sweep(dask_cluster):
    from basinviz.classify import DaskExecutor

    cluster, client = dask_cluster
    spec = basinviz.system("game3d")
    values = [1.8, 1.95, 2.1]
    n0 = _tasks_done(cluster)
    dist = sweep(spec, "mu", values, level=4, executor=DaskExecutor(client=client))
    assert _tasks_done(cluster) > n0  # the classifications ran as tasks of the cluster
    local = sweep(spec, "mu", values, level=4)
    assert [p.fractions for p in dist.points] == [p.fractions for p in local.points]
    assert dist.changes() == local.changes() and [c[0] for c in dist.changes()] == [1.95, 2.1]
    assert [[a["id"] for a in p.attractors] for p in dist.points] == [[a["id"] for a in p.attractors]
                                                                      for p in local.points]


def test_sweep_cli_and_server_route_use_the_scheduler(dask_cluster, tmp_path, capsys):
    from fastapi.testclient import TestClient

    from basinviz.cli import main
    from basinviz.server.app import create_app

    cluster, _ = dask_cluster
    addr = cluster.scheduler_address
    n0 = _tasks_done(cluster)
    assert main(["sweep", "game3d", "--param", "mu=1.9:2.0:2", "--level", "3", "--no-store", "--json",
                 "--scheduler", addr]) == 0
    d = json.loads(capsys.readouterr().out)
    n1 = _tasks_done(cluster)
    assert n1 > n0
    local = sweep(basinviz.system("game3d"), "mu", [1.9, 2.0], level=3).to_dict()
    assert [p["fractions"] for p in d["points"]] == [p["fractions"] for p in local["points"]]
    with TestClient(create_app(data_dir=tmp_path / "d", scheduler=addr)) as tc:
        body = {"start": {"type": "start", "system": "game3d"}, "param": "mu", "lo": 1.9, "hi": 2.0, "count": 2,
                "level": 3}
        r = tc.post("/api/sweep", json=body)
        assert r.status_code == 200, r.text
        assert [p["fractions"] for p in r.json()["points"]] == [p["fractions"] for p in local["points"]]
    assert _tasks_done(cluster) > n1  # the web sweep classified on the cluster too


@pytest.mark.slow
def test_game3d_acceptance_sweep_keeps_ids_consistent(tmp_path):
    """The issue's sweep: Game3D, mu in [1.8, 2.1], 31 values, level 6. The set of attractors changes
    twice — the three off-diagonal points appear between 1.91 and 1.92, the Nash point (id 0)
    vanishes between 2.00 and 2.01 (docs/ANALYSIS.md) — and no id is reassigned or comes back.
    The issue's bound: it completes within 10 minutes on this machine (no store: every value computed)."""
    import time

    from basinviz.analysis.sweep import parse_range

    _, values = parse_range("mu=1.8:2.1:31")
    t0 = time.monotonic()
    sw = sweep(basinviz.system("game3d"), "mu", values, level=6)
    elapsed = time.monotonic() - t0
    assert elapsed < 600.0, f"the sweep took {elapsed:.0f} s (the issue's bound: 10 minutes)"
    assert not any(p.cached for p in sw.points)  # the time is that of 31 computed values
    ch = sw.changes()
    assert [(round(v, 2), b, g, r) for v, b, g, r in ch] == [(1.92, (1, 2, 3), (), ()), (2.01, (), (0,), ())]
    for p in sw.points:
        ids = {a["id"] for a in p.attractors}
        assert ids == ({0} if p.value < 1.915 else {0, 1, 2, 3} if p.value < 2.005 else {1, 2, 3})
        assert sum(p.fractions.values()) == pytest.approx(1.0)
