"""`basinviz mesh` subcommand (classify the uniform lattice, mesh, export)."""
from __future__ import annotations

import json
import re

import numpy as np
import trimesh

from basinviz.cli import main


def test_cli_mesh_writes_ply_with_labels(tmp_path, capsys):
    out = tmp_path / "g.ply"
    rc = main(["mesh", "game3d", "--res", "12", "--smoothing", "0.5", "--out", str(out), "--json"])
    assert rc == 0
    info = json.loads(capsys.readouterr().out)
    assert info["triangles"] > 0 and info["res"] == 12 and len(info["labels"]) >= 2
    t = trimesh.load(out, process=False)
    raw = t.metadata["_ply_raw"]["face"]["data"]
    assert len(t.faces) == info["triangles"]
    assert set(np.unique(raw["back"])) <= set(info["labels"]) | {-4}
    assert info["boundary"] == int(np.sum(raw["front"] == -3))


def test_cli_mesh_edge_search_and_glb(tmp_path, capsys, monkeypatch):
    import basinviz.classify as classify_mod

    # count the points the command classifies: the (8+1)^3 lattice, then the edge search's extra ones
    calls = []
    real = classify_mod.classify
    monkeypatch.setattr(classify_mod, "classify", lambda spec, pts, **kw: calls.append(len(pts)) or real(spec, pts, **kw))
    out = tmp_path / "g.glb"
    rc = main(["mesh", "game3d", "--res", "8", "--edge-search", "2", "--param", "mu=2.0", "--out", str(out)])
    assert rc == 0
    text = capsys.readouterr().out
    extra = int(re.search(r"([\d,]+) extra classifications", text).group(1).replace(",", ""))
    assert calls[0] == 9 ** 3 and extra > 0 and sum(calls[1:]) == extra, (calls, extra)
    # 2 bisection steps per intersected edge: each step classifies one new point per edge
    nv = int(re.search(r"([\d,]+) vertices", text).group(1).replace(",", ""))
    assert len(calls) == 3 and calls[1] == calls[2] <= nv, calls
    assert len(trimesh.load(out).geometry) >= 2
    # the GLB names the system, its parameters and attractors in the scene's glTF extras
    from test_mesh_export import glb_json

    ex = glb_json(out.read_bytes())["scenes"][0]["extras"]
    assert ex["system"] == "game3d" and ex["parameters"]["mu1"] == 2.0 and ex["variables"] == ["q1", "q2", "q3"]
    assert ex["attractors"] and all(a["name"] for a in ex["attractors"])


def test_cli_mesh_errors(tmp_path, capsys):
    assert main(["mesh", "game3d", "--res", "8", "--out", str(tmp_path / "g.stl")]) == 2
    assert "unsupported file type" in capsys.readouterr().err
    assert main(["mesh", "game3d", "--res", "8", "--edge-search", "9", "--out", str(tmp_path / "g.ply")]) == 2
    assert "0..5" in capsys.readouterr().err
    assert main(["mesh", "game3d", "--res", "0", "--out", str(tmp_path / "g.ply")]) == 2
    assert main(["mesh", "nosuch", "--res", "4", "--out", str(tmp_path / "g.ply")]) == 2
    assert "nosuch" in capsys.readouterr().err
