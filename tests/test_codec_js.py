"""Cross-language: the JavaScript decoder (node) reproduces the Python decoder's arrays exactly on
freshly generated real and random vectors, and survives random mutations of them."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from basinviz import codec, systems
from basinviz.codec.vectors import write_vectors
from basinviz.octree.refine import Refiner

from test_codec import random_change_set

ROOT = Path(__file__).resolve().parents[1]


def _session(name, *, stream=False, **kw):
    r = Refiner(systems.system(name), **kw)
    css = []
    if stream:  # the server's schedule: several small steps per pass, one continuing stream
        while not r.done:
            p = int(r.upass[~r.udone].min()) if r.initialized and (~r.udone).any() else 3
            css.append(r.step(None, units=max(1, 64 >> max(0, p - 4))))
        enc = codec.ChangesEncoder()
        return [codec.encode_catalog(r.catalog)] + [enc.encode(cs) for cs in css]
    r.run(on_change=css.append)
    return [codec.encode_catalog(r.catalog)] + [codec.encode_changes(cs) for cs in css]


@pytest.mark.timeout(600)
def test_js_decoder_matches_python(tmp_path):
    node = shutil.which("node")
    assert node, "node (>= 20) is required: make test runs the JS decoder tests with it"
    tables = codec.encode_tables()
    sessions = {
        "game3d": [tables] + _session("game3d", max_level=5),
        "voronoi": [tables] + _session("voronoi", max_level=4, smoothing=1.0, curvature=20.0),
        "spheresStream": [tables] + _session("spheres", stream=True, max_level=5, smoothing=1.0, curvature=20.0),
        # format v2: implied transition cells, removed cells against the live cells (flag LIVE)
        "game3dC20Stream": [tables] + _session("game3d", stream=True, max_level=6, curvature=20.0),
        "randomA": [tables] + [codec.encode_changes(random_change_set(s), implied=bool(s % 3))
                               for s in range(100, 140)],
    }
    files = write_vectors(tmp_path, sessions)
    assert len(files) > 45
    env = dict(os.environ, BASINVIZ_CODEC_VECTORS=str(tmp_path))
    p = subprocess.run([node, "--test", str(ROOT / "tests" / "js" / "decoder.test.mjs")], env=env, cwd=ROOT,
                       capture_output=True, text=True, timeout=500)
    assert p.returncode == 0, p.stdout[-4000:] + p.stderr[-2000:]
    # every generated session was exercised (exact decode + mutation fuzz)
    for name in sessions:
        assert f"vectors {name} (" in p.stdout
        assert f"vectors {name}: mutated" in p.stdout
