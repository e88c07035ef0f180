"""The one process-wide transition-topology table (octree.topology_table, §3.1.2): its rows are the
constructive build's topologies, a table seeded from the disk cache equals one that built them, bad
cache files are replaced without losing rows, and the codec and the mesher can grow it concurrently."""
from __future__ import annotations

import hashlib
import threading

import numpy as np
import pytest

from basinviz.codec.transitions import FACE_MIDS
from basinviz.octree import pattern_cache as pc
from basinviz.octree import topology_table as tt
from basinviz.octree import transition as tr
from test_octree_pattern_cache import assert_same_topology, random_patterns


@pytest.fixture(autouse=True)
def _private_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("BASINVIZ_PATTERN_CACHE", str(tmp_path / "cache"))


PATS = random_patterns(7, 150)


def _invalid_patterns() -> list[bytes]:
    plain = np.zeros(26, np.uint8)
    plain[8:] = tr.ABSENT
    plain[0] = 1  # two labels, corners only: a table cell, not a transition cell
    centre = np.full(26, tr.ABSENT, np.uint8)
    centre[:8] = [0, 1, 0, 1, 0, 1, 0, 1]
    c = [i for i in range(8, 26) if FACE_MIDS[i, 0] >= 0][0]
    centre[c] = 0  # a face centre without its face's edge midpoints
    return [plain.tobytes(), centre.tobytes()]


def _cache(path, **kw):
    return pc.PatternCache(path, save_every=10**9, idle_seconds=None, **kw)


def test_rows_are_the_constructive_topologies():
    tab = tt.TopologyTable()
    bad = _invalid_patterns()
    ids = tab.ids(PATS + bad)
    a = tab.arrays
    assert sorted(ids.tolist()) == list(range(len(PATS) + 2)) and a.hdr.shape == (len(PATS) + 2, 6)
    for p, u in zip(PATS, ids.tolist()):
        t = tr.build_topology(np.frombuffer(p, np.uint8))
        assert_same_topology(tab.topology(p), t)
        nt, t0, nse, s0, nc, c0 = a.hdr[u]
        assert nt == t.tris.shape[0] and nse == t.subedges.size and nc == len(t.centroid_of)
        np.testing.assert_array_equal(a.tri[t0:t0 + nt], np.column_stack([t.tris, t.back, t.front, t.kind]))
        np.testing.assert_array_equal(a.se_local[u, t.subedges], np.arange(t.subedges.size))
        one_plain = bool((t.tris < tr.CENT_V).all(axis=1).any())
        assert a.check[u] == (len(t.centroid_of) >= 2 or (len(t.centroid_of) == 1 and one_plain))
        assert tt.pattern_find(a.hs, a.pats, np.frombuffer(p, np.uint8)) == u
    assert any(a.check) and (a.hdr[:, 0] > 64).any()  # the rare paths are exercised
    for p in bad:  # no topology: codec rows say so, the mesher gets the build's error
        assert a.hdr[tab.ids([p])[0], 0] == -1 and tab.topology(p) is None
        with pytest.raises(Exception) as own:  # the build's own error, as the constructive builder raises it
            tr.build_topology(np.frombuffer(p, np.uint8))
        with pytest.raises(own.type) as info:
            tab.ids([PATS[0], p], strict=True)
        assert info.type is own.type and str(info.value) == str(own.value), (info.value, own.value)
    assert tt.pattern_find(a.hs, a.pats, np.full(26, 3, np.uint8)) == -1


def test_seeded_table_equals_the_table_that_built_the_rows(tmp_path, monkeypatch):
    path = tmp_path / "p.npz"
    built = tt.TopologyTable(cache=_cache(path))
    built.ids(PATS[:100])
    assert built.dirty == 100
    assert built._disk.save() == 100 and built.dirty == 0
    calls = []
    real = tr.build_topology
    monkeypatch.setattr(tr, "build_topology", lambda r: calls.append(1) or real(r))
    seeded = tt.TopologyTable(cache=_cache(path))
    np.testing.assert_array_equal(seeded.ids(PATS[:100]), built.ids(PATS[:100]))
    assert not calls  # every row came from the file, none was rebuilt
    for name in tt.Tables._fields:
        x, y = getattr(seeded.arrays, name), getattr(built.arrays, name)
        assert x.dtype == y.dtype, name
        np.testing.assert_array_equal(x, y, err_msg=name)
    seeded.ids(PATS[100:])  # grows past the seeded rows
    assert len(calls) == 50 and seeded.dirty == 50
    assert seeded._disk.save() == 150
    assert len(_cache(path).load().index) == 150


def _old_layout(path):
    """A file of the previous kind: other arrays (e.g. a codec-style header table), another format."""
    np.savez(path, format=np.array(0, np.int64), hdr=np.zeros((3, 6), np.int64), tri=np.zeros((0, 5), np.int64))


@pytest.mark.parametrize("kind", ["old layout", "truncated", "garbage"])
def test_bad_file_is_ignored_rebuilt_and_replaced(tmp_path, kind):
    path = tmp_path / "p.npz"
    if kind == "old layout":
        _old_layout(path)
    else:
        good = tmp_path / "good.npz"
        t = tt.TopologyTable(cache=_cache(good))
        t.ids(PATS[:40])
        t._disk.save()
        data = good.read_bytes()
        path.write_bytes(data[: len(data) // 2] if kind == "truncated" else bytes(range(256)) * 8)
    tab = tt.TopologyTable(cache=_cache(path))
    with pytest.warns(RuntimeWarning, match="ignoring pattern cache"):
        ids = tab.ids(PATS[:20], strict=True)
    for p in PATS[:20]:
        assert_same_topology(tab.topology(p), tr.build_topology(np.frombuffer(p, np.uint8)))
    with pytest.warns(RuntimeWarning, match="replacing pattern cache"):
        assert tab._disk.save() == 20
    again = tt.TopologyTable(cache=_cache(path))
    np.testing.assert_array_equal(again.ids(PATS[:20]), ids)


def test_a_file_broken_after_seeding_loses_no_rows(tmp_path):
    path = tmp_path / "p.npz"
    first = tt.TopologyTable(cache=_cache(path))
    first.ids(PATS[:30])
    first._disk.save()
    tab = tt.TopologyTable(cache=_cache(path))
    tab.ids(PATS[:30] + PATS[30:35])  # 30 seeded + 5 built
    path.write_bytes(b"not a zip")  # another process (or the disk) broke the file meanwhile
    with pytest.warns(RuntimeWarning, match="replacing pattern cache"):
        assert tab._disk.save() == 35  # seeded and built rows alike
    assert set(_cache(path).load().index) == set(PATS[:35])


def _session(level=5):
    """Change sets of a Game3D session (curvature 20) in the server's schedule."""
    from basinviz import systems
    from basinviz.octree.refine import Refiner
    from basinviz.server import refiner_engine as E

    r = Refiner(systems.system("game3d"), max_level=level, curvature=20)
    out = []
    while not r.done:
        open_ = ~r.udone
        k = int(open_.sum()) if r.initialized else int(r.upass.shape[0])
        p = int(r.upass[open_].max()) if r.initialized and k else E.ROOT_PASS
        out.append(r.step(None, units=max(1, -(-k // (E.STEPS_PER_PASS if p >= E.SPLIT_FROM else 1))),
                          order=E.ORDER))
    return out


def _digest(css) -> str:
    h = hashlib.sha256()
    for cs in css:
        for f in ("removed", "ids", "kind", "labels", "offsets", "triangles", "front", "back", "optional"):
            h.update(np.ascontiguousarray(getattr(cs, f)).tobytes())
    return h.hexdigest()


def _messages(css) -> list[bytes]:
    from basinviz import codec

    enc = codec.ChangesEncoder()
    return [enc.encode(cs) for cs in css] + [codec.encode_changes(cs) for cs in css]


@pytest.mark.timeout(300)
def test_codec_and_mesher_grow_one_table_concurrently(monkeypatch):
    """Sessions mesh and encode in different threads on patterns new to the table: no errors, and the
    same change sets and messages as a serial run."""
    from basinviz import codec
    from basinviz.codec import transitions as ctr

    css = _session()
    want_mesh, want_msgs = _digest(css), _messages(css)
    serial = codec.ClientModel()
    for m in want_msgs[:len(css)]:
        serial.feed(m)
    want_tris = serial.n_triangles
    fresh = tt.TopologyTable()
    monkeypatch.setattr(tt, "TABLE", fresh)  # the mesher's table …
    monkeypatch.setattr(ctr, "TABLES", fresh)  # … is the codec's: both start cold
    start = threading.Barrier(4)
    got, errors = {}, []

    def mesher(k):
        try:
            start.wait()
            got[k] = _digest(_session())
        except Exception as e:  # noqa: BLE001 — reported below
            errors.append((k, repr(e)))

    def coder(k):
        try:
            start.wait()
            got[k] = msgs = _messages(css)
            client = codec.ClientModel()  # and the decoder side, on the same table
            for m in msgs[:len(css)]:
                client.feed(m)
            got[k + 10] = client.n_triangles
        except Exception as e:  # noqa: BLE001
            errors.append((k, repr(e)))

    ts = [threading.Thread(target=f, args=(k,)) for k, f in enumerate((mesher, coder, mesher, coder))]
    [t.start() for t in ts]
    [t.join() for t in ts]
    assert not errors, errors
    assert got[0] == got[2] == want_mesh
    assert got[1] == got[3] == want_msgs
    assert got[11] == got[13] == want_tris > 0
    assert sorted(fresh.index.values()) == list(range(len(fresh.index))) and len(fresh.index) > 200
    a = fresh.arrays
    for p in list(fresh.index)[::25]:
        u = fresh.index[p]
        assert_same_topology(fresh.topology(p), tr.build_topology(np.frombuffer(p, np.uint8)))
        assert tt.pattern_find(a.hs, a.pats, np.frombuffer(p, np.uint8)) == u
