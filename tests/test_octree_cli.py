"""`basinviz compute | export | slice --preview` on the octree."""
from __future__ import annotations

import json

import numpy as np

from basinviz.cli import main


def test_compute_export_preview(tmp_path, capsys):
    out = tmp_path / "s.bvz"
    assert main(["compute", "spheres", "--level", "5", "--param", "ra=0.45", "--out", str(out), "--json"]) == 0
    info = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    for k in ("classified_points", "leaves", "triangles", "seconds", "peak_memory_bytes"):
        assert k in info
    assert info["done"] and 0 < info["classified_points"] < 33 ** 3 and info["triangles"] > 0
    ply = tmp_path / "s.ply"
    assert main(["export", str(out), "--out", str(ply)]) == 0
    import trimesh

    m = trimesh.load(ply, process=False)
    assert len(m.faces) == info["triangles"]
    npy = tmp_path / "p.npy"
    assert main(["slice", str(out), "--preview", "--axis", "y", "--at", "0.0", "--res", "40", "--out", str(npy)]) == 0
    lab = np.load(npy)
    assert lab.shape == (40, 40) and {0, 1, 3} <= set(np.unique(lab).tolist())


def test_bad_inputs_exit_2_with_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.bvz"
    bad.write_bytes(b"PK\x03\x04 not really")
    assert main(["export", str(bad), "--out", str(tmp_path / "x.ply")]) == 2
    err = capsys.readouterr().err
    assert "not a readable .bvz" in err and len(err.strip().splitlines()) == 1
    assert main(["compute", "torus", "--level", "20"]) == 2
    assert "max_level" in capsys.readouterr().err
    assert main(["compute", "torus", "--level", "5", "--out", str(tmp_path / "x.txt")]) == 2
    assert "unsupported file type" in capsys.readouterr().err


def test_compute_resume_continues_and_checks_the_system(tmp_path, capsys):
    from basinviz.octree import Refiner, bvz
    from basinviz.systems import system

    part = tmp_path / "part.bvz"
    bvz.save(Refiner(system("torus"), max_level=5).run(until_level=4, emit=False), part)
    assert main(["compute", "torus", "--level", "5", "--resume", str(part), "--json"]) == 0
    resumed = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert main(["compute", "torus", "--level", "5", "--json"]) == 0
    fresh = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert resumed["done"] and resumed["classified_points"] == fresh["classified_points"]
    assert resumed["triangles"] == fresh["triangles"]
    assert main(["compute", "torus", "--level", "5", "--param", "R=0.5", "--resume", str(part)]) == 2
    assert "saved for torus" in capsys.readouterr().err
