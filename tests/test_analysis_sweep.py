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
