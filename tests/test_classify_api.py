"""Public face: ``basinviz.classify`` is callable both before and after the subpackage
``basinviz.classify`` has been imported (it is the function and the module at once)."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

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
    spec = basinviz.system("game3d")
    ref = classify(systems.system("game3d"), pts)
    seen = []
    r = basinviz.classify(spec, pts, threads=1, batch_size=7, catalog=ref.catalog,
                          progress=lambda done, total: seen.append((done, total)))
    assert np.array_equal(r.labels, ref.labels)
    # batch_size and progress reach the engine: one progress call per batch of 7 (labels cannot show it)
    assert seen == [(0, 100)] + [(min(100, k), 100) for k in range(7, 107, 7)], seen
    assert r.catalog is ref.catalog  # the catalog is forwarded, not re-seeded
    with pytest.raises(ValueError, match="batch_size must be positive"):
        basinviz.classify(spec, pts, batch_size=-1)


def _run_kernel(prep, cat, pts, excl, trap2=None):
    from basinviz.classify.kernels import I_NATTR, thread_count

    n = len(pts)
    grid, epts, eper, erad2, n_attr, ecoff, ecells = cat.kernel_arrays()
    iset = prep.settings.iset(None)
    iset[I_NATTR] = n_attr
    out = (np.empty(n, np.int16), np.empty((n, 3)), np.empty(n, np.int64), np.empty(n, np.int64))
    with thread_count(1):
        prep.mod.run_points(pts, pts, np.zeros(n, np.int64), prep.p, iset, prep.settings.fset(), grid, epts, eper,
                            erad2, ecoff, ecells, excl, cat.trap_radii2() if trap2 is None else trap2, *out)
    return out[0], out[2]


def test_nearest_entry_shortcut_is_exact():
    """The kernel skips the grid lookup for a lane still within the radius of the (exclusive) entry
    it was near at its previous check; labels and sample counts must equal the plain grid test."""
    from basinviz.classify.engine import Prepared, seeded_catalog

    for name in ("game3d", "newton3d", "lorenz84"):
        spec = systems.system(name)
        prep = Prepared(spec)
        cat = seeded_catalog(prep)
        excl = cat.exclusive_entries()
        assert excl.any(), name  # the shortcut is actually exercised
        lo, hi = np.array(spec.domain)
        pts = lo + np.random.default_rng(2).random((3000 if spec.kind == "map" else 300, 3)) * (hi - lo)
        lab_a, it_a = _run_kernel(prep, cat, pts, excl)
        lab_b, it_b = _run_kernel(prep, cat, pts, np.zeros_like(excl))
        assert np.array_equal(lab_a, lab_b) and np.array_equal(it_a, it_b), name


def test_exclusive_entries_conservative():
    from basinviz.classify.catalog import AttractorCatalog

    cat = AttractorCatalog(spec_hash="x", grid_lo=(0, 0, 0), grid_hi=(1, 1, 1), grid_res=(10, 10, 10))
    cat.add("fixed point", 1, [[0.55, 0.55, 0.55]], radius=0.1)
    cat.add("fixed point", 1, [[0.25, 0.25, 0.25]], radius=0.1)   # far apart: both exclusive
    cat.add("fixed point", 1, [[0.40, 0.55, 0.55]], radius=0.1)   # ball meets entry 0's ball
    cat.add("fixed point", 1, [[0.05, 0.5, 0.5]], radius=0.1)     # ball reaches the grid border
    cat.add("fixed point", 1, [[0.8, 0.8, 0.2]], radius=0.3)      # ball beyond its 3x3x3 cells
    assert cat.exclusive_entries().tolist() == [1, 1, 0, 0, 0]


def test_attractor_description_prints_round_off_zeros_as_zero():
    from basinviz.classify.catalog import Attractor

    a = Attractor(id=0, kind="fixed point", period=1, points=np.array([[-0.9, -8.975e-266, -0.0]]), color="#123456")
    assert a.describe() == "fixed point (-0.9, 0, 0)"
    b = Attractor(id=1, kind="cycle", period=2, points=np.array([[1e-12, 2e-3, 3.14159]]), color="#123456")
    assert b.describe() == "2-cycle through (0, 0.002, 3.142)"  # small but real values stay
