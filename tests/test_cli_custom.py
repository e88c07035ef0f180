"""Custom systems everywhere on the command line (issue 13): compute / export / slice / classify /
mesh / analyze / sweep / systems take a system file or stdin, with --kind/--param/--domain, and a
.bvz of a custom system works without the original file."""
from __future__ import annotations

import json
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
import trimesh

import basinviz
from basinviz.cli import main
from basinviz.octree import bvz
from basinviz.systems.files import read_system

DATA = Path(__file__).parent / "data"
WELL = DATA / "double_well.txt"
EIGHT = DATA / "eight_wells.txt"


def cli(*argv, stdin=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "basinviz.cli", *map(str, argv)], input=stdin, capture_output=True,
                          text=True, cwd=cwd, timeout=600)


def test_compute_export_slice_preview_analyze_a_custom_system(tmp_path):
    """The acceptance commands, as a user types them, then the .bvz without its system file."""
    sysfile = tmp_path / "my_system.txt"
    sysfile.write_text(EIGHT.read_text())
    p = cli("compute", "my_system.txt", "--level", "7", "--out", "m.bvz", "--json", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    info = json.loads(p.stdout)
    assert info["system"] == "my_system" and info["level"] == 7 and info["done"]
    assert len(info["attractors"]) == 8 and abs(sum(info["fractions"].values()) - 1) < 1e-9
    sysfile.unlink()  # everything below reads the .bvz only
    p = cli("export", "m.bvz", "--out", "m.glb", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    scene = trimesh.load(tmp_path / "m.glb")
    assert scene.metadata["system"] == "my_system" and scene.metadata["parameters"] == {"h": 0.3, "a": 0.2}
    assert sorted(int(k) for k in scene.metadata["labels"] if int(k) >= 0) == list(range(8))
    r = bvz.load(tmp_path / "m.bvz")
    assert sum(len(g.faces) for g in scene.geometry.values()) >= info["surface_triangles"]
    p = cli("slice", "m.bvz", "--preview", "--axis", "z", "--at", "0.7", "--res", "33", "--out", "p.npy",
            cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert np.array_equal(np.load(tmp_path / "p.npy"), r.preview_slice("z", 0.7, 33))
    # the .bvz keeps the system's text: printed, it is a system file again
    p = cli("systems", "m.bvz", cwd=tmp_path)
    assert p.returncode == 0 and "# param h = 0.3 in [0.0, 1.0]" in p.stdout
    assert read_system(p.stdout).hash == r.spec.hash
    p = cli("analyze", "m.bvz", "--samples", "2000", "--pairs", "2000", "--json", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    rep = json.loads(p.stdout)
    assert rep["system"] == "my_system" and len(rep["attractors"]) == 8


def test_slice_of_a_custom_file_equals_the_python_api(tmp_path, capsys):
    out = tmp_path / "s.npy"
    assert main(["slice", str(WELL), "--axis", "z", "--at", "0", "--res", "24", "--param", "d=0.8",
                 "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    spec = read_system(WELL.read_text()).with_params(d=0.8)
    ref = basinviz.slice(spec, axis="z", at=0.0, res=24, progress=False)
    assert np.array_equal(np.load(out), ref.labels)
    assert d["system"] == "double_well" and d["params"] == {"d": 0.8} and set(d["fractions"]) == {"0", "1"}


def test_stdin_and_overrides_reach_every_command(tmp_path, capsys):
    # classify, stdin, --domain and --kind: the map iterated as a flow is another system
    pts = np.array([[0.9, 0.9, 0.9], [-0.9, -0.9, -0.9]])
    np.save(tmp_path / "p.npy", pts)
    p = cli("classify", "-", "--points", tmp_path / "p.npy", "--out", tmp_path / "l.npy", "--json",
            "--domain", "-2", "-2", "-2", "2", "2", "2", stdin=EIGHT.read_text())
    assert p.returncode == 0, p.stderr
    lab = np.load(tmp_path / "l.npy")
    att = {a["id"]: np.round(a["points"][0], 2).tolist() for a in json.loads(p.stdout)["attractors"]}
    assert lab[0] != lab[1] and att[int(lab[0])][0] > 0 > att[int(lab[1])][0]
    # mesh with a parameter given only on the command line (the expressions use d)
    sysfile = tmp_path / "k.txt"
    sysfile.write_text("".join(ln for ln in WELL.read_text().splitlines(True) if "# param" not in ln))
    assert main(["mesh", str(sysfile), "--res", "8", "--param", "d=0.5", "--out", str(tmp_path / "k.ply"),
                 "--json"]) == 0
    m = json.loads(capsys.readouterr().out)
    assert m["params"] == {"d": 0.5} and m["labels"] == [0, 1] and m["interface"] > 0
    # sweep a custom file's parameter (declared only through the sweep)
    assert main(["sweep", str(sysfile), "--param", "d=0.3:0.6:2", "--level", "4", "--no-store", "--json"]) == 0
    sw = json.loads(capsys.readouterr().out)
    assert [round(q["value"], 6) for q in sw["points"]] == [0.3, 0.6]
    assert all(abs(sum(q["fractions"].values()) - 1) < 1e-9 for q in sw["points"])


@pytest.mark.parametrize("args, stdin, needle", [
    (["slice", "{bad}", "--axis", "z", "--at", "0", "--res", "8", "--out", "x.npy"], None, "bad.txt:3:17: unknown name 'q'"),
    (["compute", "-", "--level", "4"], "# kind: flo\nx' = y\n", "<stdin>:1:9: # kind: must be one of"),
    (["compute", "{json}", "--level", "4"], None, "bad.json:2:19: malformed JSON: Expecting value"),
    (["compute", "{well}", "--level", "4", "--param", "dd=1"], None, "unknown parameter(s) 'dd'"),
    (["compute", "{well}", "--level", "4", "--param", "d=7"], None, "'d' = 7.0 outside its range [0.0, 2.0]"),
    (["compute", "{well}", "--level", "4", "--kind", "mapp"], None, "--kind must be one of map, flow, field"),
    (["compute", "{well}", "--level", "4", "--domain", "0", "0", "0", "0", "1", "1"], None, "--domain: lo must be < hi"),
    (["compute", "game3d", "--level", "4", "--param", "bogus=1"], None, "unknown parameter(s) 'bogus'"),
    (["compute", "nosuch", "--level", "4"], None, "unknown system 'nosuch'"),
    (["analyze", "{well}", "--param", "d=x"], None, "--param d: 'x' is not a number"),
])
def test_bad_files_and_overrides_exit_2_with_one_clear_line(tmp_path, args, stdin, needle):
    (tmp_path / "bad.txt").write_text("# kind: flow\nx' = y\ny' = x - x**3 - q*y\nz' = -z\n")
    (tmp_path / "bad.json").write_text('{"kind": "flow",\n "equations": [1, }\n')
    args = [a.format(bad="bad.txt", json="bad.json", well=WELL) for a in args]
    p = cli(*args, stdin=stdin, cwd=tmp_path)
    assert p.returncode == 2, p.stderr
    assert needle in p.stderr and "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr


def test_bvz_keeps_the_system_text_and_old_files_stay_readable(tmp_path):
    spec = read_system(WELL.read_text())
    res = basinviz.compute(spec, level=4, curvature=0, progress=False)
    path = Path(res.save(tmp_path / "w.bvz"))
    with zipfile.ZipFile(path) as z:
        header = json.loads(z.read("header.json"))
        members = {n: z.read(n) for n in z.namelist()}
    assert header["version"] == 1 and read_system(header["system_text"]).hash == spec.hash

    def rewrite(name, h):
        with zipfile.ZipFile(tmp_path / name, "w") as z:
            z.writestr("header.json", json.dumps(h))
            for n, b in members.items():
                if n != "header.json":
                    z.writestr(n, b)
        return tmp_path / name

    old = rewrite("old.bvz", {k: v for k, v in header.items() if k != "system_text"})  # written before the field
    assert bvz.load(old).spec == spec and read_system(bvz.load_system_text(old)).hash == spec.hash
    only_text = rewrite("text.bvz", {k: v for k, v in header.items() if k != "spec"})
    assert bvz.load_spec(only_text).hash == spec.hash
    bad = rewrite("bad.bvz", {**{k: v for k, v in header.items() if k != "spec"}, "system_text": "x' = \n"})
    with pytest.raises(bvz.BVZError, match="malformed spec"):
        bvz.load(bad)
