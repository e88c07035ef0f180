"""The persistent transition-topology memo (octree.pattern_cache): round trips give the same
topologies as fresh builds, bad files are ignored with a warning, concurrent writers merge."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from basinviz.codec.transitions import FACE_MIDS
from basinviz.octree import pattern_cache as pc
from basinviz.octree import transition as tr


@pytest.fixture(autouse=True)
def _private_cache(tmp_path, monkeypatch):
    """Never touch the user's cache dir."""
    monkeypatch.setenv("BASINVIZ_PATTERN_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("BASINVIZ_CACHE", str(tmp_path / "kernels"))


def random_patterns(seed: int, n: int) -> list[bytes]:
    """Valid normalised patterns: finer faces (centre + its 4 midpoints), extra edge midpoints,
    2–4 labels ranked in order."""
    rng = np.random.default_rng(seed)
    centres = [i for i in range(8, 26) if FACE_MIDS[i, 0] >= 0]
    mids = [i for i in range(8, 26) if FACE_MIDS[i, 0] < 0]
    out: dict = {}
    while len(out) < n:
        present = np.zeros(26, bool)
        present[:8] = True
        for c in centres:
            if rng.random() < 0.3:
                present[c] = True
                present[FACE_MIDS[c]] = True
        present[[m for m in mids if rng.random() < 0.2]] = True
        lab = rng.integers(0, int(rng.integers(2, 5)), 26)
        u = np.unique(lab[present])
        if not present[8:].any() or u.size < 2:
            continue
        r = np.full(26, tr.ABSENT, np.uint8)
        r[present] = np.searchsorted(u, lab[present])
        out[r.tobytes()] = None
    return list(out)


def assert_same_topology(a: tr.Topology, b: tr.Topology):
    for f in ("tris", "back", "front", "kind", "subedges"):
        x, y = getattr(a, f), getattr(b, f)
        assert x.dtype == y.dtype and x.shape == y.shape, f
        np.testing.assert_array_equal(x, y, err_msg=f)
    assert len(a.centroid_of) == len(b.centroid_of)
    for x, y in zip(a.centroid_of, b.centroid_of):
        assert x.dtype == y.dtype
        np.testing.assert_array_equal(x, y)


def filled(path: Path, patterns) -> pc.PatternCache:
    c = pc.PatternCache(path, save_every=10**9, idle_seconds=None)
    for p in patterns:
        assert c.get(p) is None
        c.add(p, tr.build_topology(np.frombuffer(p, np.uint8)))
    assert c.save() == len(set(patterns))
    return c


PATS = random_patterns(0, 120)


def test_round_trip_equals_fresh_builds(tmp_path):
    path = tmp_path / "p.npz"
    filled(path, PATS)
    c = pc.PatternCache(path)
    assert c.get(PATS[0]) is not None and len(c.index) == len(PATS)
    assert any(len(c.get(p).centroid_of) for p in PATS)  # the centroid fans are exercised
    for p in PATS:
        assert_same_topology(c.get(p), tr.build_topology(np.frombuffer(p, np.uint8)))
    assert c.get(b"\x00" * 26) is None


def test_pattern_topology_is_served_from_disk(tmp_path, monkeypatch):
    path = tmp_path / "p.npz"
    filled(path, PATS[:30])
    fresh = {p: tr.build_topology(np.frombuffer(p, np.uint8)) for p in PATS[:31]}
    monkeypatch.setattr(tr, "_DISK", pc.PatternCache(path, save_every=10**9, idle_seconds=None))
    monkeypatch.setattr(tr, "_MEMO", {})
    built = []
    real_build = tr.build_topology
    monkeypatch.setattr(tr, "build_topology", lambda r: built.append(1) or real_build(r))
    for p in PATS[:31]:
        assert_same_topology(tr.pattern_topology(p), fresh[p])
    assert len(built) == 1  # only the pattern not in the file was built
    assert tr._DISK.save() == 31
    assert len(pc.PatternCache(path).load().index) == 31


def test_cache_location_follows_the_env_overrides(tmp_path, monkeypatch):
    f = pc.cache_file()
    assert f.parent == tmp_path / "cache" and f.name.startswith("patterns-")
    monkeypatch.delenv("BASINVIZ_PATTERN_CACHE")
    assert pc.cache_file().parent == tmp_path / "kernels"  # next to the kernel cache
    monkeypatch.setenv("BASINVIZ_PATTERN_CACHE", "off")
    assert pc.cache_file() is None
    c = pc.PatternCache()
    c.add(PATS[0], tr.build_topology(np.frombuffer(PATS[0], np.uint8)))
    assert c.save() == 0 and not list(tmp_path.rglob("patterns-*"))


def test_key_changes_with_the_sources(tmp_path, monkeypatch):
    k = pc.source_key()
    pkg = tmp_path / "pkg"
    for rel in pc._SOURCES:
        (pkg / rel).parent.mkdir(parents=True, exist_ok=True)
        (pkg / rel).write_bytes((pc._PKG / rel).read_bytes())
    monkeypatch.setattr(pc, "_PKG", pkg)
    assert pc.source_key() == k
    (pkg / "mesh/tables.py").write_bytes((pkg / "mesh/tables.py").read_bytes() + b"\n# changed\n")
    assert pc.source_key() != k


def _corrupt_variants(good: bytes, path: Path):
    yield "truncated", good[: len(good) // 2]
    yield "empty", b""
    yield "garbage", os.urandom(2000)
    for off in (len(good) // 3, len(good) // 2, len(good) - 400):
        b = bytearray(good)
        b[off] ^= 0x5A
        yield f"flipped byte {off}", bytes(b)


def test_corrupt_or_truncated_files_are_ignored(tmp_path):
    path = tmp_path / "p.npz"
    filled(path, PATS[:40])
    good = path.read_bytes()
    for name, data in _corrupt_variants(good, path):
        path.write_bytes(data)
        c = pc.PatternCache(path)
        try:
            with pytest.warns(RuntimeWarning, match="ignoring pattern cache"):
                hit = c.get(PATS[0])
        except pytest.fail.Exception:
            # a flip in zip padding that changes nothing we read is harmless — but then the
            # topologies must be exactly right
            hit = c.get(PATS[0])
            assert hit is not None, name
            for p in PATS[:40]:
                assert_same_topology(c.get(p), tr.build_topology(np.frombuffer(p, np.uint8)))
            continue
        assert hit is None and not c.index, name
        # the next save replaces the bad file with a good one
        c.add(PATS[0], tr.build_topology(np.frombuffer(PATS[0], np.uint8)))
        with pytest.warns(RuntimeWarning, match="replacing pattern cache"):
            assert c.save() == 1
        assert len(pc.PatternCache(path).load().index) == 1
        path.write_bytes(good)


def _rewrite(path: Path, **changes):
    with np.load(path) as z:
        arrs = {n: z[n] for n in z.files}
    arrs.update(changes)
    with open(path, "wb") as fh:
        np.savez(fh, **arrs)


def test_wrong_format_key_digest_or_shapes_are_ignored(tmp_path):
    path = tmp_path / "p.npz"
    filled(path, PATS[:40])
    good = path.read_bytes()
    key = pc.source_key()
    with np.load(path) as z:
        arrs = {n: z[n] for n, _, _ in pc._FIELDS}
    bad_tris = arrs["tris"].copy()
    bad_tris[0, 0] = 200  # out of range vertex id
    short = dict(arrs, ntri=arrs["ntri"][:-1])
    cases = {
        "format": dict(format=np.array(pc.FORMAT + 1, np.int64)),
        "other sources": dict(key=np.frombuffer(("0" * 64).encode(), np.uint8)),
        "digest": dict(tris=np.ascontiguousarray(arrs["tris"][::-1])),  # content changed, digest not
        "range": dict(tris=bad_tris, digest=pc._digest(dict(arrs, tris=bad_tris), key)),  # self-consistent digest
        "counts": dict(ntri=short["ntri"], digest=pc._digest(short, key)),
        "dtype": dict(pats=arrs["pats"].astype(np.int64)),
    }
    for name, ch in cases.items():
        path.write_bytes(good)
        _rewrite(path, **ch)
        c = pc.PatternCache(path)
        with pytest.warns(RuntimeWarning, match="ignoring pattern cache"):
            assert c.get(PATS[0]) is None, name
    # missing arrays
    path.write_bytes(good)
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("pats.npy", b"")
    with pytest.warns(RuntimeWarning, match="ignoring pattern cache"):
        assert pc.PatternCache(path).get(PATS[0]) is None


WRITER = textwrap.dedent("""
    import sys
    import numpy as np
    from basinviz.octree import pattern_cache as pc, transition as tr
    sys.path.insert(0, sys.argv[1])
    from test_octree_pattern_cache import random_patterns
    c = pc.PatternCache(sys.argv[2], save_every=7, idle_seconds=None)  # a save every 7 new patterns
    for p in random_patterns(int(sys.argv[3]), 60) + random_patterns(99, 20):
        if c.get(p) is None:
            c.add(p, tr.build_topology(np.frombuffer(p, np.uint8)))
    c.save()
""")


def test_concurrent_writers_merge_without_corruption(tmp_path):
    path = tmp_path / "shared.npz"
    env = dict(os.environ, PYTHONWARNINGS="error::RuntimeWarning")
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, str(Path(__file__).parent), str(path), str(s)], env=env,
                              stderr=subprocess.PIPE) for s in (1, 2, 3)]
    for p in procs:
        _, err = p.communicate(timeout=240)
        assert p.returncode == 0, err.decode()
    c = pc.PatternCache(path).load()
    want = set(random_patterns(1, 60) + random_patterns(2, 60) + random_patterns(3, 60) + random_patterns(99, 20))
    assert set(c.index) == want  # nobody's patterns lost
    for p in sorted(want)[:60]:
        assert_same_topology(c.get(p), tr.build_topology(np.frombuffer(p, np.uint8)))
    assert not list(tmp_path.glob("*.tmp"))


def test_idle_saver_writes_after_a_burst(tmp_path):
    """A server ends by a signal (no atexit): the daemon saver writes once additions pause."""
    path = tmp_path / "idle.npz"
    c = pc.PatternCache(path, save_every=10**9, idle_seconds=0.2)
    for p in PATS[:15]:
        c.add(p, tr.build_topology(np.frombuffer(p, np.uint8)))
    for _ in range(100):
        if c._saver is None and path.exists():
            break
        time.sleep(0.05)
    assert len(pc.PatternCache(path).load().index) == 15 and not c.new


def test_unwritable_cache_dir_warns_and_goes_on(tmp_path):
    d = tmp_path / "ro"
    d.mkdir()
    c = pc.PatternCache(d / "sub" / "p.npz", save_every=10**9, idle_seconds=None)  # parent missing: save fails
    c.add(PATS[0], tr.build_topology(np.frombuffer(PATS[0], np.uint8)))
    with pytest.warns(RuntimeWarning, match="could not save"):
        assert c._save_at_exit() is False
    assert c.get(PATS[0]) is not None  # the memo itself still serves
    c.new.clear()  # (nothing left for the atexit save to warn about)


def test_attached_table_holds_the_rows_and_serves_pattern_topology(tmp_path, monkeypatch):
    """With the process table attached, the file seeds the table, ``get`` (under ``pattern_topology``)
    is served from the table's rows and the cache keeps no copy of them."""
    from basinviz.octree import topology_table as tt

    path = tmp_path / "p.npz"
    filled(path, PATS[:30])
    c = pc.PatternCache(path, save_every=10**9, idle_seconds=None)
    tab = tt.TopologyTable(cache=c)
    assert c.table is tab
    monkeypatch.setattr(tr, "_DISK", c)
    monkeypatch.setattr(tr, "_MEMO", {})
    built = []
    real_build = tr.build_topology
    monkeypatch.setattr(tr, "build_topology", lambda r: built.append(1) or real_build(r))
    for p in PATS[:31]:
        assert_same_topology(tr.pattern_topology(p), real_build(np.frombuffer(p, np.uint8)))
    assert len(built) == 1 and len(tab.index) == 30 and not c.index  # rows live in the table only
    tab.ids(PATS[31:40])  # built by the table
    assert c.save() == 40  # the table's 39 rows + the one pattern_topology built
    assert set(pc.PatternCache(path).load().index) == set(PATS[:40])


def test_table_rows_are_saved_by_the_idle_saver(tmp_path):
    from basinviz.octree import topology_table as tt

    path = tmp_path / "idle.npz"
    c = pc.PatternCache(path, save_every=10**9, idle_seconds=0.2)
    tab = tt.TopologyTable(cache=c)
    tab.ids(PATS[:25])
    for _ in range(100):
        if c._saver is None and path.exists():
            break
        time.sleep(0.05)
    assert len(pc.PatternCache(path).load().index) == 25 and tab.dirty == 0
