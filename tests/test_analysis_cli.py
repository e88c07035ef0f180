"""``basinviz analyze`` / ``basinviz sweep`` on the command line."""
from __future__ import annotations

import json

from PIL import Image

from basinviz.cli import main


def test_analyze_json_has_every_estimator_with_an_interval(capsys):
    assert main(["analyze", "torus", "--level", "6", "--samples", "5000", "--pairs", "20000", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["system"] == "torus" and d["max_level"] == 6
    for method in ("box counting", "uncertainty exponent"):
        e = d["dimension"][method]["all"]
        lo, hi = e["interval"]
        assert lo < e["value"] < hi and 1.7 < e["value"] < 2.3
    assert d["dimension_agree"] is True
    assert {b["label"] for b in d["fractions"]["basins"]} == {0, 1}
    assert d["entropy"]["S_bb"] < d["entropy"]["ln2"] and d["entropy"]["box_level"] == 3
    (pair,) = d["entropy"]["pairs"].values()  # two basins: their pair's boxes are every boundary box
    assert pair["pair"] == [0, 1] and pair["boundary_boxes"] == d["entropy"]["boundary_boxes"]
    assert main(["analyze", "torus", "--level", "6", "--samples", "500", "--pairs", "20000", "--json",
                 "--box-level", "4"]) == 0
    e = json.loads(capsys.readouterr().out)["entropy"]
    assert e["box_level"] == 4 and e["boundary_boxes"] > d["entropy"]["boundary_boxes"]
    assert main(["analyze", "torus", "--level", "6", "--box-level", "9"]) == 2
    assert "box_level" in capsys.readouterr().err


def test_analyze_a_bvz_file_prints_tables(tmp_path, capsys):
    f = tmp_path / "t.bvz"
    assert main(["compute", "torus", "--level", "6", "--out", str(f)]) == 0
    capsys.readouterr()
    assert main(["analyze", str(f), "--samples", "2000", "--pairs", "20000"]) == 0
    out = capsys.readouterr().out
    assert "basin fractions" in out and "boundary dimension" in out and "basin entropy" in out
    assert "entropy per pair" in out and "0–1" in out


def test_analyze_errors_are_one_line(tmp_path, capsys):
    assert main(["analyze", "nosuchsystem"]) == 2
    assert "unknown system 'nosuchsystem'" in capsys.readouterr().err
    assert main(["analyze", str(tmp_path / "missing.json")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_sweep_cli_writes_csv_and_plot(tmp_path, capsys):
    out, png = tmp_path / "s.csv", tmp_path / "s.png"
    rc = main(["sweep", "game3d", "--param", "mu=1.9:2.0:2", "--level", "3", "--out", str(out), "--plot", str(png),
               "--data-dir", str(tmp_path / "d")])
    assert rc == 0
    assert out.read_text().startswith("mu,") and Image.open(png).format == "PNG"
    assert main(["sweep", "game3d", "--param", "mu=1.9", "--level", "3", "--no-store"]) == 2
    assert "NAME=START:STOP:COUNT" in capsys.readouterr().err


def test_analyze_region_option_measures_the_dimension_in_that_box(capsys):
    argv = ["analyze", "torus", "--level", "6", "--samples", "2000", "--pairs", "20000", "--json"]
    assert main(argv + ["--region", "0", "0", "0", "1", "1", "1"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["region"] == [[0, 0, 0], [1, 1, 1]]
    box = d["dimension"]["box counting"]["all"]
    assert box["interval"][0] <= 2.0 <= box["interval"][1]
    assert main(argv) == 0  # the whole domain: about 8 times the boxes at the finest level
    whole = json.loads(capsys.readouterr().out)["dimension"]["box counting"]["all"]["counts"]
    assert whole[-1] > 6 * box["counts"][-1] and whole[-1] < 10 * box["counts"][-1]
    assert main(argv + ["--region", "0", "0", "0", "0.1", "0.1", "0.1"]) == 2
    assert "no whole box of level 3" in capsys.readouterr().err
    assert main(argv + ["--region", "0", "0", "0", "2", "1", "1"]) == 2
    assert "not inside the domain" in capsys.readouterr().err
