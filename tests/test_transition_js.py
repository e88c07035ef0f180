"""Cross-language: the JavaScript transition-cell port (src/basinviz/web/src/transition.js, run by node)
reproduces Python's ``octree.transition.pattern_topology`` exactly on a fresh random set of patterns
(new seed every run, printed on failure), and the committed vectors are current."""
from __future__ import annotations

import importlib.util
import json
import os
import random
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
JS_TEST = ROOT / "tests" / "js" / "transition.test.mjs"


def _maker():
    spec = importlib.util.spec_from_file_location("make_transition_vectors", ROOT / "tests" / "js" / "make_transition_vectors.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _node():
    node = shutil.which("node")
    assert node, "node (>= 20) is required: make test runs the JS transition-cell tests with it (apt-get install nodejs)"
    return node


@pytest.mark.timeout(300)
def test_js_transition_matches_python_on_fresh_random_patterns(tmp_path):
    node = _node()
    mk = _maker()
    seed = random.SystemRandom().randrange(2**32)
    meta = mk.write(tmp_path / "fresh", mk.random_tagged(seed, 1500), {"seed": seed})
    assert meta["count"] > 1000, meta
    # Python rejects some patterns that break the forest rule; the JS must reject exactly those
    assert meta["python_errors"]["random-iid"] == meta["python_errors"]["random-voronoi"] == 0
    assert meta["python_errors"]["random-any"] > 0
    env = dict(os.environ, BASINVIZ_TRANSITION_VECTORS=str(tmp_path / "fresh"))
    p = subprocess.run([node, "--test", str(JS_TEST)], env=env, cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert p.returncode == 0, f"seed {seed}:\n" + p.stdout[-6000:] + p.stderr[-2000:]
    assert re.search(rf"^ok \d+ - transition vectors fresh \({meta['count']} patterns", p.stdout, re.M), p.stdout[-3000:]
    assert "# fail 0" in p.stdout


def test_committed_vectors_are_current():
    """The committed set's Python topologies still equal Python's (regenerate them when
    octree/transition.py changes: ``python tests/js/make_transition_vectors.py``)."""
    mk = _maker()
    base = Path(mk.DEFAULT_OUT)
    meta = json.loads(Path(str(base) + ".json").read_text())
    assert meta["constants"] == mk.constants()
    import gzip
    import hashlib
    import struct

    data = gzip.decompress(Path(str(base) + ".bin.gz").read_bytes())
    assert hashlib.sha256(data).hexdigest() == meta["sha256"]
    assert data[:4] == mk.MAGIC and struct.unpack_from("<II", data, 4) == (mk.VERSION, meta["count"])
    assert meta["per_source"]["game3d-L7-c20"] > 1000
    o, n = 12, 0
    while o < len(data):  # re-encode every committed pattern with today's Python: same bytes
        pattern = data[o + 1:o + 27]
        rec = mk.encode_record(data[o], pattern)
        assert data[o:o + len(rec)] == rec, f"vector {n} ({pattern.hex()}) is stale"
        o += len(rec)
        n += 1
    assert n == meta["count"]
