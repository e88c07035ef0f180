"""REST routes of the Analysis panel: results, and bad input answered with 400 naming the problem."""
from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from basinviz.server.app import create_app


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    with TestClient(create_app(data_dir=tmp_path_factory.mktemp("data"))) as c:
        yield c


def test_analysis_route(client):
    r = client.post("/api/analysis", json={"start": {"type": "start", "system": "voronoi"}, "level": 5,
                                           "samples": 2000, "pairs": 5000})
    assert r.status_code == 200, r.text
    d = r.json()
    assert d["system"] == "voronoi" and len(d["wada"]) == 10
    assert len(d["general_cells"]) > 0 and all(-1 <= v <= 1 for c in d["general_cells"] for v in c)


def test_sweep_route_and_store(client):
    body = {"start": {"type": "start", "system": "game3d"}, "param": "mu", "lo": 1.8, "hi": 2.1, "count": 3,
            "level": 3}
    d = client.post("/api/sweep", json=body).json()
    assert [round(p["value"], 6) for p in d["points"]] == [1.8, 1.95, 2.1]
    again = client.post("/api/sweep", json=body).json()
    assert all(p["cached"] for p in again["points"])


@pytest.mark.parametrize("body, message", [
    ({"start": {"type": "start", "system": "nope"}}, "unknown system 'nope'"),
    ({"start": {"type": "start", "system": "game3d"}, "level": 12}, "less than or equal to 7"),
])
def test_analysis_bad_input(client, body, message):
    r = client.post("/api/analysis", json=body)
    assert r.status_code in (400, 422) and message in r.text


def test_sweep_bad_parameter(client):
    r = client.post("/api/sweep", json={"start": {"type": "start", "system": "game3d"}, "param": "mu", "lo": 1.0,
                                        "hi": 9.0, "count": 2, "level": 3})
    assert r.status_code == 400 and "outside its range" in r.json()["detail"]


def test_analysis_route_region_and_levels(client):
    body = {"start": {"type": "start", "system": "torus"}, "level": 6, "samples": 1000, "pairs": 5000,
            "region": [[0.1, -0.3, 0.0], [0.9, 1.0, 0.26]], "min_level": 3, "box_level": 4}
    r = client.post("/api/analysis", json=body)
    assert r.status_code == 200, r.text
    d = r.json()
    assert d["region"] == [[0.25, -0.25, 0.0], [0.75, 1.0, 0.25]]  # rounded inward to whole level-3 boxes
    assert d["entropy"]["box_level"] == 4 and d["dimension"]["box counting"]["all"]["scales"][0] == 3
    assert d["entropy"]["pairs"]["0,1"]["boundary_boxes"] == d["entropy"]["boundary_boxes"]


@pytest.mark.parametrize("extra, message", [
    ({"region": [[0, 0, 0], [2, 1, 1]]}, "not inside the domain"),
    ({"region": [[0, 0, 0], [1, -1, 1]]}, "must exceed the lower one"),
    ({"region": [[0, 0, 0], [0.2, 0.2, 0.2]]}, "no whole box of level 3"),
    ({"region": [[0, 0, 0], [1, 1]]}, "region"),
    ({"region": [[0, 0, "a"], [1, 1, 1]]}, "region"),
    ({"min_level": 4}, "min_level 4: box counting needs at least 4 levels"),
    ({"box_level": 7}, "box_level 7: the entropy boxes cannot be finer"),
])
def test_analysis_route_bad_region_or_levels_fail_before_refining(client, monkeypatch, extra, message):
    from basinviz.octree import Refiner

    def refuse(self, *a, **k):
        raise AssertionError("refined before the options were checked")

    monkeypatch.setattr(Refiner, "run", refuse)
    r = client.post("/api/analysis", json={"start": {"type": "start", "system": "torus"}, "level": 6, **extra})
    assert r.status_code in (400, 422) and message in r.text, r.text
