"""Public face: ``basinviz.classify`` is callable both before and after the subpackage
``basinviz.classify`` has been imported (it is the function and the module at once)."""
from __future__ import annotations

import subprocess
import sys

import numpy as np

from basinviz import systems
from basinviz.classify import classify

_CHILD = """
import sys, numpy as np
import basinviz
pts = np.load(sys.argv[1])
a = basinviz.classify(basinviz.system('game3d'), pts, threads=1)   # first access: lazy attribute
import basinviz.classify.kernels                                     # subpackage now imported
from basinviz.classify import classify, AttractorCatalog
assert isinstance(a.catalog, AttractorCatalog)
b = basinviz.classify(basinviz.system('game3d'), pts, threads=1)   # the module object, called
c = classify(basinviz.system('game3d'), pts, threads=1)
assert b.labels.dtype == np.int16 and b.labels.shape == (len(pts),)
assert (a.labels == b.labels).all() and (b.labels == c.labels).all()
np.save(sys.argv[2], b.labels)
"""

_CHILD_SUBPACKAGE_FIRST = """
import sys, numpy as np
import basinviz.classify
import basinviz
pts = np.load(sys.argv[1])
np.save(sys.argv[2], basinviz.classify(basinviz.system('game3d'), pts, threads=1).labels)
"""


def _run(child, tmp_path, pts):
    np.save(tmp_path / "p.npy", pts)
    out = subprocess.run([sys.executable, "-c", child, str(tmp_path / "p.npy"), str(tmp_path / "l.npy")],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    return np.load(tmp_path / "l.npy")


def _pts(n=300):
    spec = systems.system("game3d")
    lo, hi = np.array(spec.domain)
    return lo + np.random.default_rng(11).random((n, 3)) * (hi - lo)


def test_basinviz_classify_callable_in_fresh_process(tmp_path):
    pts = _pts()
    labels = _run(_CHILD, tmp_path, pts)
    ref = classify(systems.system("game3d"), pts, threads=1).labels
    assert np.array_equal(labels, ref)
    assert len(set(labels.tolist()) & {0, 1, 2, 3}) >= 2  # real attractor labels, not a constant


def test_basinviz_classify_callable_when_subpackage_imported_first(tmp_path):
    pts = _pts(200)
    labels = _run(_CHILD_SUBPACKAGE_FIRST, tmp_path, pts)
    assert np.array_equal(labels, classify(systems.system("game3d"), pts, threads=1).labels)


def test_module_call_forwards_keyword_options():
    import basinviz
    import basinviz.classify as mod

    pts = _pts(100)
    assert callable(mod) and basinviz.classify is mod
    r = basinviz.classify(basinviz.system("game3d"), pts, threads=1, batch_size=7)
    assert np.array_equal(r.labels, classify(systems.system("game3d"), pts).labels)
