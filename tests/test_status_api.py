"""Issue 15: the honest status (unresolved share) in the Python API and the CLI, the public
``basinviz`` names, ``basinviz.compute`` and the CLI's rough edges."""
from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
import trimesh

import basinviz
from basinviz import systems
from basinviz.classify import UnresolvedWarning, slice as classify_slice
from basinviz.cli import main


def drift():
    """A map whose orbits creep off without ever settling: every point is unresolved (-2)."""
    return systems.system_from_expressions("x' = x + 1e-3\ny' = y\nz' = z", kind="map",
                                           domain=((-1, -1, -1), (1, 1, 1)), name="drift")


def _pts(spec, n=300):
    lo, hi = np.array(spec.domain)
    return lo + np.random.default_rng(0).random((n, 3)) * (hi - lo)


# ------------------------------------------------------------------ Python API
def test_dir_lists_the_public_names_and_each_resolves():
    names = dir(basinviz)
    for n in ("system", "system_from_expressions", "list_systems", "classify", "slice", "compute", "ComputeResult",
              "SystemSpec", "ClassifierSettings", "UnresolvedWarning"):
        assert n in names
        assert getattr(basinviz, n) is not None
    assert set(basinviz.__all__) <= set(names)
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        basinviz.nope


def test_classify_warns_and_reports_the_unresolved_share():
    spec = drift()
    with pytest.warns(UnresolvedWarning, match=r"100\.0 % .* unresolved.*max_iter = 2000.*with_settings\(max_iter"):
        c = basinviz.classify(spec, _pts(spec))
    assert c.unresolved == 1.0
    assert c.status.count == 300 and c.status.total == 300 and c.status.warn
    assert "No attractor was found" in c.status.message


def test_no_warning_when_everything_resolves():
    spec = systems.system("game3d")
    with warnings.catch_warnings():
        warnings.simplefilter("error", UnresolvedWarning)
        c = basinviz.classify(spec, _pts(spec, 200))
        s = basinviz.slice(spec, axis="z", at=0.7436, res=16)
    assert c.unresolved == 0.0 and not c.status.warn and c.status.message == ""
    assert s.status is not None and s.status.fraction == 0.0


def test_slice_warns_too():
    with pytest.warns(UnresolvedWarning):
        s = basinviz.slice(drift(), axis="x", at=0.0, res=8)
    assert s.status.fraction == 1.0


def test_compute_returns_mesh_fractions_catalog_and_saves_bvz(tmp_path):
    spec = systems.system("game3d")
    with warnings.catch_warnings():
        warnings.simplefilter("error", UnresolvedWarning)
        res = basinviz.compute(spec, level=4, curvature=20)
    assert isinstance(res, basinviz.ComputeResult)
    fr = res.fractions
    assert abs(sum(fr.values()) - 1) < 1e-9
    assert set(fr) == {-1, 0, 1, 2, 3}
    assert len(res.catalog) == 4 and res.unresolved == 0.0
    m = res.mesh()
    assert isinstance(m, trimesh.Trimesh) and len(m.faces) > 100
    assert set(np.unique(m.face_attributes["back"])) >= {0, 1, 2, 3}
    lo, hi = np.array(spec.domain)
    assert np.all(m.vertices >= lo - 1e-6) and np.all(m.vertices <= hi + 1e-6)
    out = res.save(tmp_path / "g.bvz")
    from basinviz.octree import bvz

    r2 = bvz.load(out)
    assert r2.spec == spec and r2.max_level == 4
    assert main(["export", out, "--out", str(tmp_path / "g.ply")]) == 0
    with pytest.raises(ValueError, match="must end in .bvz"):
        res.save(tmp_path / "g.ply")
    with pytest.raises(TypeError, match="level must be an integer"):
        basinviz.compute(spec, level=4.5)


def test_compute_warns_on_an_unresolved_system(tmp_path):
    with pytest.warns(UnresolvedWarning):
        res = basinviz.compute(drift(), level=3)
    assert res.unresolved == 1.0 and res.fractions == {-2: 1.0}


# ------------------------------------------------------------------ CLI
def test_cli_systems_shows_domains(capsys):
    assert main(["systems"]) == 0
    out = capsys.readouterr().out
    assert "domain   q1 [-0.5, 1.8] x q2 [-0.5, 1.8] x q3 [-0.5, 1.8]" in out
    spec = systems.system("lorenz")
    (lo, hi), v = spec.domain, spec.variables
    assert f"{v[2]} [{lo[2]:g}, {hi[2]:g}]" in out


def test_cli_compute_json_has_fractions_attractors_and_status(capsys):
    assert main(["compute", "game3d", "--level", "4", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert abs(sum(d["fractions"].values()) - 1) < 1e-9 and set(d["fractions"]) == {"-1", "0", "1", "2", "3"}
    assert [a["kind"] for a in d["attractors"]] == ["fixed point"] * 4
    assert all(a["description"].startswith("fixed point (") for a in d["attractors"])
    assert d["unresolved"]["fraction"] == 0.0 and d["unresolved"]["warning"] is None


def test_cli_slice_outside_the_domain_is_a_clear_error(tmp_path, capsys):
    out = tmp_path / "s.png"
    assert main(["slice", "game3d", "--axis", "z", "--at", "5", "--res", "16", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--at 5: outside the domain of game3d on z (q3): [-0.5, 1.8]" in err
    assert not out.exists()


def test_cli_slice_of_a_bvz_without_preview_classifies_its_system(tmp_path, capsys):
    spec = systems.system("game3d")
    path = basinviz.compute(spec, level=3).save(tmp_path / "g.bvz")
    out = tmp_path / "s.npy"
    assert main(["slice", path, "--axis", "z", "--at", "0.7", "--res", "12", "--out", str(out)]) == 0
    assert np.array_equal(np.load(out), classify_slice(spec, axis="z", at=0.7, res=12).labels)
    # --preview of something that is not a .bvz names the problem (not "unknown system")
    assert main(["slice", "game3d", "--preview", "--axis", "z", "--at", "0.7", "--res", "8", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "is not a FILE.bvz" in err and "unknown system" not in err
    assert main(["slice", str(tmp_path / "missing.bvz"), "--axis", "z", "--at", "0.7", "--res", "8",
                 "--out", str(out)]) == 2
    assert "no such file" in capsys.readouterr().err


def test_cli_preview_title_names_variables_like_the_legend(tmp_path, monkeypatch):
    path = basinviz.compute(systems.system("game3d"), level=3).save(tmp_path / "g.bvz")
    seen = {}
    import basinviz.render as render

    def capture(res, out, *, title=None):
        seen.update(title=title, axis_name=res.name_axis)

    monkeypatch.setattr(render, "save_slice_png", capture)
    assert main(["slice", path, "--preview", "--axis", "z", "--at", "0.7", "--res", "8",
                 "--out", str(tmp_path / "p.png")]) == 0
    assert seen["axis_name"] == "q3" and "q3 = 0.7" in seen["title"] and " z = " not in seen["title"]


def test_cli_warns_on_unresolved_and_reports_it_in_json(tmp_path, capsys):
    with pytest.warns(UnresolvedWarning):
        path = basinviz.compute(drift(), level=3).save(tmp_path / "d.bvz")
    out = tmp_path / "s.npy"
    assert main(["slice", path, "--axis", "x", "--at", "0", "--res", "8", "--out", str(out), "--json"]) == 0
    cap = capsys.readouterr()
    assert "basinviz slice: warning: 100.0 % of the 64 classified points are unresolved" in cap.err
    assert "--set max_iter=… (now 2000)" in cap.err
    assert json.loads(cap.out)["unresolved"]["fraction"] == 1.0


def test_cli_set_changes_classifier_settings(tmp_path, capsys):
    pts = tmp_path / "p.npy"
    np.save(pts, _pts(systems.system("game3d"), 50))
    out = tmp_path / "l.npy"
    assert main(["classify", "game3d", "--points", str(pts), "--out", str(out), "--set", "check_every=8",
                 "--set", "tol=1e-9", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["unresolved"]["total"] == 50
    assert main(["classify", "game3d", "--points", str(pts), "--out", str(out), "--set", "bogus=1"]) == 2
    assert "unknown classifier setting(s) ['bogus']" in capsys.readouterr().err
    assert main(["classify", "game3d", "--points", str(pts), "--out", str(out), "--set", "max_iter"]) == 2
    assert "--set expects NAME=VALUE" in capsys.readouterr().err


# ------------------------------------------------------------------ the rule itself
def test_status_threshold_and_wording_per_front_end():
    from basinviz.classify.status import WARN_FRACTION, unresolved_status

    spec = systems.system("lorenz")
    lab = np.zeros(1000, np.int16)
    lab[:10] = -2  # exactly 1 %: no warning
    st = unresolved_status(spec, lab, n_attractors=2)
    assert WARN_FRACTION == 0.01 and st.fraction == 0.01 and not st.warn and st.message == ""
    lab[:11] = -2
    st = unresolved_status(spec, lab, n_attractors=2, how="cli")
    assert st.warn and st.count == 11 and st.total == 1000
    assert st.message.startswith("1.1 % of the 1,000 classified points are unresolved")
    assert f"max_iter = {spec.settings.max_iter} samples" in st.message
    assert "Likely cause: slowly converging orbits" in st.message
    assert f"--set dt=… (now {spec.settings.dt}" in st.message  # a flow: the step too
    api = unresolved_status(spec, lab, n_attractors=2).message
    assert "spec.with_settings(check_every=…)" in api
    assert st.to_dict() == {"fraction": 0.011, "count": 11, "total": 1000, "warning": st.message}


def test_cli_compute_classify_and_mesh_warn_too(tmp_path, capsys):
    with pytest.warns(UnresolvedWarning):
        path = basinviz.compute(drift(), level=3).save(tmp_path / "d.bvz")
    capsys.readouterr()
    pts = tmp_path / "p.npy"
    np.save(pts, _pts(drift(), 40))
    for argv in (["compute", path, "--level", "3", "--json"],
                 ["classify", path, "--points", str(pts), "--out", str(tmp_path / "l.npy"), "--json"],
                 ["mesh", path, "--res", "4", "--out", str(tmp_path / "m.ply"), "--json"]):
        assert main(argv) == 0, argv
        cap = capsys.readouterr()
        assert f"basinviz {argv[0]}: warning: 100.0 % of the" in cap.err and "--set check_every=…" in cap.err, argv
        assert json.loads(cap.out)["unresolved"]["fraction"] == 1.0, argv
    # the preview of the saved run reports its classified points
    assert main(["slice", path, "--preview", "--axis", "x", "--at", "0", "--res", "8",
                 "--out", str(tmp_path / "p.npy"), "--json"]) == 0
    cap = capsys.readouterr()
    assert "basinviz slice: warning: 100.0 % of the 729 classified points" in cap.err
    assert json.loads(cap.out)["unresolved"]["total"] == 729
