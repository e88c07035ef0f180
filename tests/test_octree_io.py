"""Cutting-plane preview (§4) and the .bvz saved state."""
from __future__ import annotations

import zipfile

import numpy as np
import pytest

from basinviz.octree import Refiner, bvz
from basinviz.systems import system


@pytest.fixture(scope="module")
def refined():
    return Refiner(system("spheres"), max_level=6).run(until_level=5)


def test_preview_uses_no_classifications_and_agrees_with_full_slice(refined):
    from basinviz.classify import slice as full_slice

    r = refined
    before = r.stats()["classified_points"]
    calls = []
    orig = r._classify_domain
    r._classify_domain = lambda X: calls.append(len(X)) or orig(X)
    try:
        pv = r.preview_slice("x", 0.1, 128)
    finally:
        r._classify_domain = orig
    assert calls == [] and r.stats()["classified_points"] == before
    full = full_slice(r.spec, axis="x", at=0.1, res=128, catalog=r.catalog)
    assert pv.shape == full.labels.shape == (128, 128)
    assert set(np.unique(pv)) == set(np.unique(full.labels))
    # agreement with the exact slice on three planes: achieved 0.984 / 0.983 / 0.974 (deterministic;
    # the misses are pixels nearer a boundary than the leaf's vertex spacing). The bound leaves ~1 %
    # for a different but valid refinement; taking any classified vertex instead of the nearest one
    # gives 0.978 / 0.939 / 0.938
    agree = [(pv == full.labels).mean()]
    for axis, at in (("y", 0.3), ("z", -0.2)):
        full_b = full_slice(r.spec, axis=axis, at=at, res=128, catalog=r.catalog)
        agree.append((r.preview_slice(axis, at, 128) == full_b.labels).mean())
    assert min(agree) > 0.965, agree
    with pytest.raises(ValueError, match="outside the domain"):
        r.preview_slice("x", 5.0, 16)
    with pytest.raises(ValueError, match="axis"):
        r.preview_slice("w", 0.0, 16)


def test_bvz_round_trip_continues_identically(tmp_path, refined):
    r = refined
    p = tmp_path / "s.bvz"
    bvz.save(r, p)
    q = bvz.load(p)
    assert q.stats()["leaves"] == r.stats()["leaves"]
    assert q.spec == r.spec and q.settings == r.settings
    a, b = r.current_model().soup(), q.current_model().soup()
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert np.array_equal(r.preview_slice("z", 0.0, 64), q.preview_slice("z", 0.0, 64))
    r2 = Refiner(r.spec, max_level=6).run()
    q.run()
    assert q.forest.cache.items()[0].shape == r2.forest.cache.items()[0].shape
    assert np.array_equal(np.sort(q.forest.cid[q.forest.live()]), np.sort(r2.forest.cid[r2.forest.live()]))


def test_bvz_corrupt_and_truncated_files_give_clear_errors(tmp_path, refined):
    p = tmp_path / "s.bvz"
    bvz.save(refined, p)
    data = p.read_bytes()
    t = tmp_path / "t.bvz"
    t.write_bytes(data[: len(data) // 2])
    with pytest.raises(bvz.BVZError, match="truncated|corrupt"):
        bvz.load(t)
    n = tmp_path / "n.bvz"
    n.write_bytes(b"hello")
    with pytest.raises(bvz.BVZError, match="not a readable"):
        bvz.load(n)
    # flip bytes inside a stored member: the checksum catches it
    c = tmp_path / "c.bvz"
    with zipfile.ZipFile(p) as zin, zipfile.ZipFile(c, "w", compression=zipfile.ZIP_STORED) as zout:
        for item in zin.infolist():
            b = zin.read(item.filename)
            if item.filename == "corner_labels.npy":
                b = b[:-4] + bytes(x ^ 0xFF for x in b[-4:])
            zout.writestr(item.filename, b)
    with pytest.raises(bvz.BVZError, match="corner_labels.npy is corrupt"):
        bvz.load(c)
    with pytest.raises(FileNotFoundError):
        bvz.load(tmp_path / "missing.bvz")
