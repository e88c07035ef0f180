"""The ``basinviz`` command line: slice / classify / systems, outputs and clear errors."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from basinviz import systems
from basinviz.classify import slice
from basinviz.cli import main


def test_slice_npy_shape_dtype_orientation(tmp_path, capsys):
    out = tmp_path / "s.npy"
    rc = main(["slice", "game3d", "--axis", "y", "--at", "0.6", "--extent", "-0.4", "1.5", "0", "1.7",
               "--res", "31", "--res-v", "19", "--param", "mu=2.0", "--out", str(out)])
    assert rc == 0
    a = np.load(out)
    assert a.shape == (19, 31) and a.dtype == np.int16
    ref = slice(systems.system("game3d", mu=2.0), axis="y", at=0.6, extent=(-0.4, 1.5, 0, 1.7), res=31, res_v=19)
    assert np.array_equal(a, ref.labels)


def test_slice_png_and_json(tmp_path, capsys):
    out = tmp_path / "s.png"
    rc = main(["slice", "game3d", "--axis", "z", "--at", str(1 - 1 / 3.9), "--res", "64", "--out", str(out), "--json"])
    assert rc == 0
    d = json.loads(capsys.readouterr().out)
    assert d["system"] == "game3d" and d["shape"] == [64, 64]
    assert set(d["fractions"]) == {"-1", "0", "1", "2", "3"}
    assert abs(sum(d["fractions"].values()) - 1) < 1e-9
    assert [a["kind"] for a in d["attractors"]] == ["fixed point"] * 4
    assert Image.open(out).format == "PNG"


def test_classify_points(tmp_path, capsys):
    pts = np.array([[0.7436, 0.7436, 0.7436], [5.0, 5.0, 5.0], [0.55, 0.55, 0.97]])
    np.save(tmp_path / "p.npy", pts)
    assert main(["classify", "game3d", "--points", str(tmp_path / "p.npy"), "--out", str(tmp_path / "l.npy"),
                 "--json"]) == 0
    lab = np.load(tmp_path / "l.npy")
    d = json.loads(capsys.readouterr().out)
    nash = [a["id"] for a in d["attractors"] if np.allclose(a["points"][0], 0.74359, atol=1e-4)]
    assert lab.dtype == np.int16 and lab[0] == nash[0] and lab[1] == -1 and lab[2] >= 0


@pytest.mark.parametrize("argv, msg", [
    (["slice", "game3d", "--axis", "z", "--at", "0.5", "--res", "8", "--param", "mu=9", "--out", "X.npy"], "outside"),
    (["slice", "game3d", "--axis", "z", "--at", "0.5", "--res", "8", "--param", "bogus=1", "--out", "X.npy"],
     "unknown parameter"),
    (["slice", "game3d", "--axis", "z", "--at", "0.5", "--res", "8", "--param", "mu", "--out", "X.npy"], "NAME=VALUE"),
    (["slice", "game3d", "--axis", "z", "--at", "0.5", "--res", "8", "--out", "X.txt"], "unsupported file type"),
    (["slice", "nosuch", "--axis", "z", "--at", "0.5", "--res", "8", "--out", "X.npy"], "unknown system"),
    (["slice", "game3d", "--axis", "z", "--at", "0.5", "--res", "1", "--out", "X.npy"], "resolution"),
    (["classify", "game3d", "--points", "missing.npy", "--out", "L.npy"], "no such file"),
    (["classify", "game3d", "--points", "bad.npy", "--out", "L.npy"], "not a readable"),
    (["classify", "game3d", "--points", "flat.npy", "--out", "L.npy"], "(N, 3)"),
])
def test_errors_are_one_clear_line(tmp_path, monkeypatch, capsys, argv, msg):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bad.npy").write_bytes(b"not numpy")
    np.save(tmp_path / "flat.npy", np.zeros(5))
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert msg in err and "Traceback" not in err and err.count("\n") == 1
    assert not (tmp_path / "X.npy").exists() and not (tmp_path / "L.npy").exists()


def test_console_script_help_and_error_exit_code(tmp_path):
    exe = [sys.executable, "-m", "basinviz.cli"]
    r = subprocess.run(exe + ["--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "slice" in r.stdout and "classify" in r.stdout
    r = subprocess.run(exe + ["slice", "game3d", "--axis", "q", "--at", "0", "--res", "4", "--out", "x.npy"],
                       capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    r = subprocess.run(exe + ["systems", "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0
    names = [s["name"] for s in json.loads(r.stdout)]
    assert {"game3d", "lorenz"} <= set(names)


def test_help_does_not_import_heavy_modules():
    code = ("import sys; from basinviz.cli import build_parser; build_parser(['--help']); "
            "print(sorted(m for m in ('numba', 'fastapi', 'scipy', 'dask') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stdout + r.stderr
