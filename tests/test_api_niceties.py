"""Python niceties (issue 13): ComputeResult.to_trimesh / to_pyvista / fractions_frame / load,
pandas tables of analysis results, rich progress bars and the progress= hook."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import basinviz
from basinviz import palette
from basinviz.systems.files import read_system

import pandas  # noqa: F401  (both in the test extra: installed by `make test`)
import pyvista  # noqa: F401

WELL = read_system((Path(__file__).parent / "data" / "double_well.txt").read_text())


@pytest.fixture(scope="module")
def result():
    return basinviz.compute(WELL, level=5, curvature=0, progress=False)


def test_to_trimesh_and_to_pyvista_hold_the_same_surfaces(result):
    tm = result.to_trimesh()
    poly = result.to_pyvista()
    assert poly.n_cells == len(tm.faces) > 0 and poly.n_points == len(tm.vertices)
    assert np.allclose(poly.points, tm.vertices)
    assert np.array_equal(poly.regular_faces, tm.faces)
    for k in ("front", "back", "kind"):
        assert np.array_equal(poly.cell_data[k], tm.face_attributes[k])
    # each face shows its back label's colour (the catalog's, which is the palette's)
    back = poly.cell_data["back"]
    want = np.array([palette.rgb(int(b)) for b in back], np.uint8)
    assert np.array_equal(poly.cell_data["rgb"], want)
    assert np.array_equal(result.mesh().faces, tm.faces)  # the earlier name still works


def test_to_pyvista_by_label_gives_closed_named_surfaces(result):
    blocks = result.to_pyvista(by_label=True)
    names = list(blocks.keys())
    assert names == ["0: " + result.catalog.describe(0), "1: " + result.catalog.describe(1)]
    for b in blocks:
        assert b.n_cells > 0 and b.n_open_edges == 0  # each basin's skin is closed (domain caps included)
        assert (b.cell_data["rgb"] == np.array(palette.rgb(int(b.field_data["label"][0])), np.uint8)).all()
    # the two skins together cover both sides of every interface face plus each basin's caps
    assert sum(b.n_cells for b in blocks) == sum(int(((result.to_trimesh().face_attributes["back"] == L) |
                                                      (result.to_trimesh().face_attributes["front"] == L)).sum())
                                                 for L in (0, 1))


def test_fractions_frame(result):
    df = result.fractions_frame()
    assert list(df.index) == sorted(result.fractions) == [0, 1]
    assert np.allclose(df["fraction"].to_numpy(), [result.fractions[k] for k in df.index])
    assert abs(df["fraction"].sum() - 1) < 1e-12
    assert df.loc[0, "name"] == result.catalog.describe(0) and df.loc[1, "kind"] == "fixed point"
    assert df.loc[0, "color"] == palette.color(0)
    # special labels get their names
    from basinviz.frames import fractions_frame

    f = fractions_frame({-1: 0.25, -2: 0.05, 0: 0.7}, result.catalog)
    assert f.loc[-1, "name"] == "diverged" and f.loc[-2, "name"] == "unresolved" and f.loc[-1, "kind"] == "special"


def test_analysis_tables_as_frames(result):
    from basinviz.analysis import analyze
    from basinviz.analysis.sweep import sweep

    rep = analyze(result.refiner, samples=500, pairs=500)
    f = rep.fractions.to_frame()
    assert list(f.index) == [b.label for b in rep.fractions.basins]
    assert np.allclose(f["mc"], [b.mc for b in rep.fractions.basins]) and f["inside"].dtype == bool
    sw = sweep(WELL, "d", [0.4, 0.6], level=4)
    s = sw.to_frame()
    assert s.index.name == "d" and list(s.index) == [0.4, 0.6]
    assert list(s.columns) == [f"basin_{i}" for i in sw.ids()]
    assert np.allclose(s.sum(axis=1), 1.0)


def test_load_reopens_a_saved_result(tmp_path, result):
    p = result.save(tmp_path / "w.bvz")
    again = basinviz.ComputeResult.load(p)
    assert again.fractions == result.fractions and again.spec == result.spec
    assert len(again.to_trimesh().faces) == len(result.to_trimesh().faces)


def test_progress_hook_and_forced_bar(capfd):
    seen = []
    basinviz.compute(WELL, level=4, curvature=0, progress=lambda r: seen.append(r.stats()["pass_level"]))
    assert seen and seen == sorted(seen) and seen[-1] == 4
    calls = []
    basinviz.classify(WELL, np.zeros((100, 3)) + 0.5, progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1] == (100, 100)
    capfd.readouterr()
    basinviz.slice(WELL, axis="z", at=0.0, res=16, progress=True)  # forced: drawn even off a terminal
    err = capfd.readouterr().err
    assert "double_well slice" in err and "points" in err
    basinviz.slice(WELL, axis="z", at=0.0, res=16)  # default: no terminal here, so no bar
    assert capfd.readouterr().err == ""


def test_missing_optional_packages_say_how_to_install(monkeypatch, result):
    import builtins

    real = builtins.__import__

    def no(name, *a, **k):
        if name in ("pyvista", "pandas"):
            raise ImportError(name)
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no)
    with pytest.raises(ImportError, match=r"basinviz\[pyvista\]"):
        result.to_pyvista()
    with pytest.raises(ImportError, match=r"basinviz\[pandas\]"):
        result.fractions_frame()


def test_the_api_takes_a_built_in_name_as_well_as_a_spec():
    """``basinviz.compute('game3d', …)`` (and classify, slice) as the README's readers type it; a
    name that is no built-in, or another type, is refused with the reason."""
    import numpy as np

    import basinviz
    from basinviz.systems import SpecError, system

    by_name = basinviz.compute("game3d", level=4, progress=False)
    by_spec = basinviz.compute(system("game3d"), level=4, progress=False)
    assert by_name.fractions == by_spec.fractions and len(by_name.mesh().faces) == len(by_spec.mesh().faces) > 0
    pts = np.array([[0.1, 0.2, 0.3], [0.6, 0.6, 0.6]])
    assert np.array_equal(basinviz.classify("game3d", pts, progress=False).labels,
                          basinviz.classify(system("game3d"), pts, progress=False).labels)
    s = basinviz.slice("game3d", axis="z", at=0.5, res=16, progress=False)
    assert s.labels.shape == (16, 16)
    with pytest.raises(SpecError, match="unknown system 'gamme3d'"):
        basinviz.compute("gamme3d", level=4)
    with pytest.raises(TypeError, match="SystemSpec or a built-in system's name"):
        basinviz.compute(42, level=4)
