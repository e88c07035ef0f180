"""Codec (docs/FORMAT.md): lossless round trips on real and random change sets, all cell kinds,
message framing, clear errors, and fuzzing of the decoder (only CodecError, never a hang)."""
from __future__ import annotations

import dataclasses
import zlib

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from basinviz import codec, lattice, systems
from basinviz.codec import CodecError
from basinviz.mesh import tables as mt
from basinviz.octree.changes import ChangeSet, Model
from basinviz.octree.refine import Refiner


# ---------------------------------------------------------------- helpers

def assert_same(cs, d, *, everything=True):
    """The decoded change set equals the source exactly (cells as a set, triangles in order).
    ``everything=False``: decoded cells / removals / patches are subsets (a stream leaves out what
    the client holds identically; such tests compare the models as well)."""
    src = {int(i): k for k, i in enumerate(cs.ids)}
    if everything:
        assert sorted(cs.removed.tolist()) == sorted(d.removed.tolist())
        assert sorted(src) == sorted(d.ids.tolist())
    else:
        skipped = set(src) - set(d.ids.tolist())
        assert set(d.ids.tolist()) <= set(src)
        assert set(d.removed.tolist()) == set(cs.removed.tolist()) - skipped  # left out: removed + re-added
    for k, cid in enumerate(d.ids.tolist()):
        j = src[cid]
        a, b = cs.offsets[j], cs.offsets[j + 1]
        a2, b2 = d.offsets[k], d.offsets[k + 1]
        np.testing.assert_array_equal(cs.triangles[a:b], d.triangles[a2:b2])
        np.testing.assert_array_equal(cs.front[a:b], d.front[a2:b2])
        np.testing.assert_array_equal(cs.back[a:b], d.back[a2:b2])
        np.testing.assert_array_equal(cs.labels[j], d.labels[k])
        assert int(cs.kind[j]) == int(d.kind[k])
    bs = {int(i): k for k, i in enumerate(cs.boundary_ids)}
    if everything:
        assert sorted(bs) == sorted(d.boundary_ids.tolist())
    else:
        assert set(d.boundary_ids.tolist()) <= set(bs)
    for k, pid in enumerate(d.boundary_ids.tolist()):
        j = bs[pid]
        a, b = cs.boundary_offsets[j], cs.boundary_offsets[j + 1]
        a2, b2 = d.boundary_offsets[k], d.boundary_offsets[k + 1]
        np.testing.assert_array_equal(cs.boundary_triangles[a:b], d.boundary_triangles[a2:b2])
        np.testing.assert_array_equal(cs.boundary_back[a:b], d.boundary_back[a2:b2])
        assert (d.boundary_front[a2:b2] == -3).all()
    assert d.step == cs.step and d.level == cs.level


def session(name, *, stream=False, **kw):
    """A refinement run's change sets: one per pass (``run``), or the server's schedule (several
    steps per pass: transition cells next to finer units, removed cells re-added)."""
    r = Refiner(systems.system(name), **kw)
    css = []
    if stream:
        while not r.done:
            open_ = ~r.udone
            p = int(r.upass[open_].min()) if r.initialized and open_.any() else 3
            css.append(r.step(None, units=max(1, -(-int(open_.sum()) // (1 << max(0, p - 5))))))
    else:
        r.run(on_change=css.append)
    return r, css


@pytest.fixture(scope="module")
def sessions():
    return {
        "game3d": session("game3d", max_level=5),
        "voronoi": session("voronoi", max_level=4, smoothing=1.0, curvature=20.0),
        "spheres": session("spheres", max_level=5, smoothing=0.5, curvature=30.0),
        "game3d_c20": session("game3d", stream=True, max_level=6, curvature=20.0),
        "game3d_c20_smooth_es": session("game3d", stream=True, max_level=5, curvature=20.0, smoothing=1.0,
                                        edge_search=2),
        "spheres_c0_smooth": session("spheres", stream=True, max_level=5, smoothing=0.5),
    }


# ---------------------------------------------------------------- real change sets

NAMES = ["game3d", "voronoi", "spheres", "game3d_c20", "game3d_c20_smooth_es", "spheres_c0_smooth"]


@pytest.mark.parametrize("stream", [False, True])
@pytest.mark.parametrize("name", NAMES)
def test_real_session_round_trip_and_replay(sessions, name, stream):
    r, css = sessions[name]
    client = codec.ClientModel()
    client.feed(codec.encode_tables())
    client.feed(codec.encode_catalog(r.catalog))
    replay = Model()
    enc = codec.ChangesEncoder()  # leaves unchanged patches out: compared through the models below
    for cs in css:
        msg = enc.encode(cs) if stream else codec.encode_changes(cs)
        d = client.feed(msg)
        assert_same(cs, d, everything=not stream)
        replay.apply(cs)
    # the client's model equals the octree's own replay, triangle for triangle
    t1, f1, b1, k1 = client.arrays()
    t2, f2, b2, k2 = replay.soup()
    np.testing.assert_array_equal(t1, t2)
    np.testing.assert_array_equal(f1, f2)
    np.testing.assert_array_equal(b1, b2)
    np.testing.assert_array_equal(k1, k2)
    assert client.catalog["attractors"] == codec.decode(codec.encode_catalog(r.catalog))["attractors"]


def test_real_sessions_cover_every_cell_kind_and_path(sessions):
    kinds = set()
    paths = {"implied": 0, "explicit": 0, "implied_transition": 0, "centroid_explicit": 0, "live": 0}
    for _, css in sessions.values():
        enc = codec.ChangesEncoder()
        for cs in css:
            kinds |= set(np.unique(cs.kind).tolist())
            _, s = enc.encode(cs, return_stats=True)
            paths["implied"] += s["implied_cells"]
            paths["explicit"] += s["explicit_cells"]
            paths["implied_transition"] += s["implied_transition_cells"]
            paths["live"] += bool(s["flags"] & 16)
            assert s["transition_fallbacks"] == 0, s  # the octree's transition cells all verify
            if (cs.kind == 3).any():  # without the samples a transition cell is sent explicitly
                _, s2 = codec.encode_changes(dataclasses.replace(cs, optional=None), return_stats=True)
                assert s2["implied_transition_cells"] == 0 and s2["transition_candidates"] == 0
                paths["centroid_explicit"] += s2["centroid_vertices"]
    assert kinds >= {1, 2, 3}
    assert all(v > 0 for v in paths.values()), paths
    # free vertices (not on a line, not a fan centre) are exercised by the random change sets
    assert sum(codec.encode_changes(random_change_set(i), return_stats=True)[1]["free_vertices"]
               for i in range(20)) > 0


def test_implied_cells_are_much_smaller_than_explicit(sessions):
    _, css = sessions["game3d"]
    cs = css[-1]
    a = codec.encode_changes(cs)
    b = codec.encode_changes(cs, implied=False)
    assert_same(cs, codec.decode(b))
    assert len(a) < 0.6 * len(b), (len(a), len(b))


def test_whole_game3d_session_is_compact(sessions):
    """Bytes over the whole progressive session per final triangle (target 0.5 at level 8; level 5
    here has proportionally more boundary and small-message overhead)."""
    r, css = sessions["game3d"]
    total = len(codec.encode_tables()) + sum(len(codec.encode_changes(cs)) for cs in css)
    n = r.current_model().n_triangles
    assert total / n < 1.5, total / n
    raw = 36 * n  # float32 xyz per vertex, 3 vertices: even without indices or labels
    assert total < raw / 20


# ---------------------------------------------------------------- random change sets

def _cell_tris_table(rng, o, S, labels):
    A, B = np.unique(labels)[:2]
    case = int(sum(1 << i for i in range(8) if labels[i] == A))
    idx = case * 64 + 63
    nt = int(mt.TRI_COUNT[idx])
    tvals = {}
    tris = np.zeros((nt, 3, 3), np.int64)
    for j in range(nt):
        for v in range(3):
            e = int(mt.TRI_EDGES[idx, j, v])
            if e not in tvals:
                tvals[e] = S // 2 if rng.random() < 0.5 else int(rng.integers(1, S))
            a = e // 4
            b, c = [x for x in range(3) if x != a]
            p = np.array(o, np.int64)
            p[b] += (e % 4 & 1) * S
            p[c] += (e % 4 >> 1) * S
            p[a] += tvals[e]
            tris[j, v] = p
    return tris, np.full(nt, B, np.int16), np.full(nt, A, np.int16)


def random_change_set(seed: int, *, N=None) -> ChangeSet:
    rng = np.random.default_rng(seed)
    N = int(N if N is not None else rng.integers(3, 7))
    pal = np.array([-4, -3, -2, -1, 0, 1, 2, 7, 300, -300], np.int16)[: int(rng.integers(2, 11))]

    def antichain(n):
        lev = rng.integers(0, N + 1, n)
        org = (rng.integers(0, 1 << 16, (n, 3)) >> (16 - lev[:, None])) << (N - lev[:, None])
        ids = np.unique(lattice.cell_ids(lev, org, max_level=N))
        lv, og = lattice.cell_from_ids(ids, max_level=N)
        keep = []
        for k in range(len(ids)):  # drop cells containing / contained in a kept one
            lo, sz = og[k], 1 << (N - lv[k])
            ok = True
            for j in keep:
                lo2, sz2 = og[j], 1 << (N - lv[j])
                if np.all(lo < lo2 + sz2) and np.all(lo2 < lo + sz):
                    ok = False
                    break
            if ok:
                keep.append(k)
        return ids[keep], lv[keep], og[keep]

    removed, _, _ = antichain(int(rng.integers(0, 30)))
    ids, lv, og = antichain(int(rng.integers(0, 40)))
    C = len(ids)
    kind = rng.integers(0, 4, C).astype(np.uint8)
    labels = np.zeros((C, 8), np.int16)
    tris, fr, bk, off = [], [], [], [0]
    for k in range(C):
        S = 32 << (N - int(lv[k]))
        o = og[k] * 32
        nl = int(rng.integers(1, min(len(pal), 4) + 1))
        labs = rng.choice(pal, nl, replace=False)
        labels[k] = labs[rng.integers(0, nl, 8)]
        if len(np.unique(labels[k])) == 2 and rng.random() < 0.6:
            t, f, b = _cell_tris_table(rng, o, S, labels[k])
        else:
            nt = int(rng.integers(0, 7))
            pts = []
            for _ in range(int(rng.integers(1, 8))):
                r = rng.random()
                if r < 0.5:  # on a cube edge
                    e = int(rng.integers(0, 12))
                    a = e // 4
                    b_, c_ = [x for x in range(3) if x != a]
                    p = o.copy()
                    p[b_] += (e % 4 & 1) * S
                    p[c_] += (e % 4 >> 1) * S
                    p[a] += int(rng.integers(0, S + 1))
                elif r < 0.75:  # on a face cross line
                    p = o + rng.integers(0, S + 1, 3)
                    ax = rng.permutation(3)
                    p[ax[0]] = o[ax[0]] + S * int(rng.integers(0, 2))
                    p[ax[1]] = o[ax[1]] + S // 2
                else:  # free, possibly outside the cell but inside the domain
                    p = np.clip(o + rng.integers(-S, 2 * S, 3), 0, 32 << N)
                pts.append(p)
            pts = np.array(pts)
            t = pts[rng.integers(0, len(pts), (nt, 3))]
            cand = np.concatenate([np.unique(labels[k]), pal])
            f = cand[rng.integers(0, len(cand), nt)].astype(np.int16)
            b = cand[rng.integers(0, len(cand), nt)].astype(np.int16)
        tris.append(t.reshape(-1, 3, 3))
        fr.append(f)
        bk.append(b)
        off.append(off[-1] + len(f))
    # patches: a few root faces with random triangle soups (some empty = removed)
    roots = rng.choice(512, int(rng.integers(0, 6)), replace=False)
    pids, poff, ptri, pback = [], [0], [], []
    for rt in roots:
        x, y, z = rt & 7, (rt >> 3) & 7, rt >> 6
        rid = int(lattice.cell_ids([3], [[x << (N - 3), y << (N - 3), z << (N - 3)]], max_level=N)[0])
        f = int(rng.integers(0, 6))
        pids.append((rid << 3) | f)
        nt = int(rng.integers(0, 9))
        base = rng.integers(0, (32 << N) + 1, (max(nt, 1) + 2, 3))
        ptri.append(base[rng.integers(0, len(base), (nt, 3))])
        pback.append(pal[rng.integers(0, len(pal), nt)])
        poff.append(poff[-1] + nt)
    return ChangeSet(
        step=int(rng.integers(0, 1000)), level=int(rng.integers(0, N + 1)), unit=-1, max_level=N,
        removed=removed.astype(np.int64), ids=ids.astype(np.int64), kind=kind, labels=labels,
        offsets=np.array(off, np.int64),
        triangles=np.concatenate(tris).astype(np.int32) if tris else np.zeros((0, 3, 3), np.int32),
        front=np.concatenate(fr).astype(np.int16) if fr else np.zeros(0, np.int16),
        back=np.concatenate(bk).astype(np.int16) if bk else np.zeros(0, np.int16),
        boundary_ids=np.array(pids, np.int64), boundary_offsets=np.array(poff, np.int64),
        boundary_triangles=(np.concatenate(ptri).reshape(-1, 3, 3).astype(np.int32) if ptri
                            else np.zeros((0, 3, 3), np.int32)),
        boundary_back=(np.concatenate(pback).astype(np.int16) if pback else np.zeros(0, np.int16)))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1))
def test_random_change_sets_round_trip(seed):
    cs = random_change_set(seed)
    for implied in (True, False):
        msg = codec.encode_changes(cs, implied=implied)
        assert_same(cs, codec.decode(msg))


def test_inconsistent_labels_and_positions_still_lossless():
    """Two cells claiming different labels for one lattice point / different vertices on one edge
    are legal input: the encoder drops the exact-repeat flags and stays lossless."""
    N = 4
    o1, o2 = np.array([0, 0, 0]), np.array([1, 0, 0])
    ids = lattice.cell_ids([N, N], np.stack([o1, o2]), max_level=N)
    labels = np.array([[0, 1, 0, 1, 0, 1, 0, 1], [0, 1, 0, 1, 0, 1, 0, 1]], np.int16)  # corner (1,0,0) differs
    tri = np.array([[[16, 0, 0], [16, 32, 0], [16, 0, 32]], [[48, 0, 0], [48, 32, 0], [48, 0, 32]],
                    [[32, 0, 10], [32, 32, 20], [32, 20, 32]], [[32, 0, 11], [32, 32, 20], [32, 20, 32]]], np.int32)
    cs = ChangeSet(step=1, level=4, unit=-1, max_level=N, removed=np.zeros(0, np.int64), ids=ids,
                   kind=np.array([1, 1], np.uint8), labels=labels, offsets=np.array([0, 2, 4]), triangles=tri,
                   front=np.array([1, 1, 1, 1], np.int16), back=np.array([0, 0, 0, 0], np.int16))
    msg, stats = codec.encode_changes(cs, return_stats=True)
    assert stats["flags"] & 2 == 0 and stats["flags"] & 4 == 0
    assert_same(cs, codec.decode(msg))


def test_empty_change_set():
    cs = random_change_set(0)
    z = ChangeSet(step=3, level=2, unit=-1, max_level=cs.max_level, removed=np.zeros(0, np.int64),
                  ids=np.zeros(0, np.int64), kind=np.zeros(0, np.uint8), labels=np.zeros((0, 8), np.int16),
                  offsets=np.zeros(1, np.int64), triangles=np.zeros((0, 3, 3), np.int32),
                  front=np.zeros(0, np.int16), back=np.zeros(0, np.int16))
    msg = codec.encode_changes(z)
    assert len(msg) < 40
    d = codec.decode(msg)
    assert d.ids.size == 0 and d.removed.size == 0 and d.step == 3


# ---------------------------------------------------------------- tables and catalog

def test_tables_message_round_trip_and_size():
    msg = codec.encode_tables()
    t = codec.decode(msg)
    d = codec.default_tables()
    assert t.hash == mt.TABLES_HASH
    np.testing.assert_array_equal(t.tri_count, mt.TRI_COUNT)
    np.testing.assert_array_equal(t.tri_edges[:, : mt.MAX_TRIS], mt.TRI_EDGES)
    np.testing.assert_array_equal(t.index, d.index)
    assert len(msg) < 16000


def test_changes_need_matching_tables(sessions):
    _, css = sessions["game3d"]
    msg = codec.encode_changes(css[-1])
    data = mt.tables_as_data()
    data["hash"] = "0" * 16
    other = codec.Tables.from_data(data)
    with pytest.raises(CodecError, match="needs MC tables"):
        codec.decode(msg, tables=other)


def test_catalog_round_trip(sessions):
    r, _ = sessions["game3d"]
    d = codec.decode(codec.encode_catalog(r.catalog, extra={"domain": {"lo": [-1, -1, -1], "hi": [1, 1, 1]}}))
    assert [a["id"] for a in d["attractors"]] == list(range(len(r.catalog)))
    for a, src in zip(d["attractors"], r.catalog.attractors):
        assert a["points"] == src.points.tolist() and a["color"] == src.color and a["kind"] == src.kind
    assert {s["label"] for s in d["special"]} == {-1, -2, -3, -4}
    assert d["domain"]["lo"] == [-1, -1, -1]
    with pytest.raises(CodecError, match="non-finite"):
        codec.encode_catalog({"attractors": [{"id": 0, "points": [[float("nan"), 0, 0]]}], "special": []})


# ---------------------------------------------------------------- errors and fuzzing

def test_encoder_rejects_bad_input():
    cs = random_change_set(5, N=4)
    with pytest.raises(CodecError, match="offsets"):
        codec.encode_changes(_with(cs, offsets=cs.offsets + 1))
    bad = cs.triangles.copy()
    if bad.size:
        bad[0, 0, 0] = (32 << 4) + 1
        with pytest.raises(CodecError, match="outside the domain"):
            codec.encode_changes(_with(cs, triangles=bad))
    dup = np.concatenate([cs.ids, cs.ids[:1]]) if cs.ids.size else None
    if dup is not None:
        with pytest.raises(CodecError, match="antichain"):
            codec.encode_changes(_with(cs, ids=dup, kind=np.concatenate([cs.kind, cs.kind[:1]]),
                                       labels=np.concatenate([cs.labels, cs.labels[:1]]),
                                       offsets=np.concatenate([cs.offsets, cs.offsets[-1:]])))


class _with:
    """A duck-typed change set with some fields replaced (bypasses ChangeSet's own checks)."""

    def __init__(self, cs, **kw):
        self.__dict__.update({k: getattr(cs, k) for k in cs.__dataclass_fields__})
        self.__dict__.update(kw)


def test_framing_errors_are_clear():
    msg = codec.encode_changes(random_change_set(1))
    with pytest.raises(CodecError, match="bad magic"):
        codec.decode(b"XX" + msg[2:])
    assert msg[2] == 2 == codec.VERSION
    with pytest.raises(CodecError, match="unsupported format version 1"):
        codec.decode(msg[:2] + b"\x01" + msg[3:])
    with pytest.raises(CodecError, match="unknown message type"):
        codec.decode(msg[:3] + b"\x09" + msg[4:])
    with pytest.raises(CodecError, match="truncated"):
        codec.decode(msg[:-1])
    with pytest.raises(CodecError, match="trailing"):
        codec.decode(msg + b"\0")
    with pytest.raises(CodecError, match="CRC"):
        codec.decode(msg[:-5] + bytes([msg[-5] ^ 1]) + msg[-4:])
    with pytest.raises(CodecError):
        codec.decode("not bytes")
    assert issubclass(CodecError, ValueError)


def _refresh_crc(b: bytearray) -> bytes:
    """Recompute the checksum so a mutation reaches the body decoder (when the framing survived)."""
    b = bytearray(b)
    if len(b) >= 9:
        b[-4:] = zlib.crc32(b[:-4]).to_bytes(4, "little")
    return bytes(b)


_FUZZ_BASE = None


def _fuzz_messages():
    global _FUZZ_BASE
    if _FUZZ_BASE is None:
        _FUZZ_BASE = [codec.encode_tables(), codec.encode_catalog({"attractors": [], "special": []})] + [
            codec.encode_changes(random_change_set(s)) for s in (11, 12, 13)]
    return _FUZZ_BASE


@pytest.mark.timeout(120)
@settings(max_examples=250, deadline=2000, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_fuzz_decoder_only_raises_codec_error(data):
    msgs = _fuzz_messages()
    m = bytearray(msgs[data.draw(st.integers(0, len(msgs) - 1))])
    op = data.draw(st.sampled_from(["truncate", "flip", "bytes", "random"]))
    if op == "truncate":
        m = m[: data.draw(st.integers(0, len(m) - 1))]
    elif op == "flip":
        for _ in range(data.draw(st.integers(1, 4))):
            i = data.draw(st.integers(0, len(m) - 1))
            m[i] ^= 1 << data.draw(st.integers(0, 7))
    elif op == "bytes":
        i = data.draw(st.integers(0, len(m) - 1))
        m[i:i + 4] = data.draw(st.binary(min_size=1, max_size=4))
    else:
        m = bytearray(data.draw(st.binary(max_size=200)))
    for candidate in (bytes(m), _refresh_crc(m)):
        try:
            codec.decode(candidate)
        except CodecError:
            pass


# ---------------------------------------------------------------- streams (flag CONTINUE)

def test_stream_encoder_is_lossless_smaller_and_needs_order():
    r = Refiner(systems.system("spheres"), max_level=5, smoothing=1.0, curvature=20.0)
    css = []
    while not r.done:  # the server's schedule: several small steps per pass
        p = int(r.upass[~r.udone].min()) if r.initialized and (~r.udone).any() else 3
        css.append(r.step(None, units=max(1, 64 >> max(0, p - 4))))
    enc = codec.ChangesEncoder(skip_unchanged=False)
    stream = [enc.encode(cs) for cs in css]
    client = codec.ClientModel()
    client.feed(codec.encode_tables())
    for cs, m in zip(css, stream):
        assert_same(cs, client.feed(m))
    stateless = sum(len(codec.encode_changes(cs)) for cs in css)
    assert sum(len(m) for m in stream) < 0.95 * stateless
    # a continuing message cannot be decoded alone, nor after its predecessor was skipped
    with pytest.raises(CodecError, match="continues a stream"):
        codec.decode(stream[2])
    st = codec.StreamState()
    codec.decode(stream[0], state=st)
    from basinviz.codec.framing import get_varint

    bad = bytearray(stream[1])
    _, body = get_varint(bad, 4, len(bad), "length")
    bad[body] = 17  # max_level out of range
    with pytest.raises(CodecError, match="max_level"):
        codec.decode(_refresh_crc(bad), state=st)
    with pytest.raises(CodecError, match="continues a stream"):  # the failure invalidated the state
        codec.decode(stream[2], state=st)
    enc.reset()
    first = enc.encode(css[3])
    assert_same(css[3], codec.decode(first))  # after reset the next message stands alone


# ---------------------------------------------------------------- implied transition cells (format v2)

def _transition_set(sessions):
    """The change set of the c20 session with the most transition cells."""
    _, css = sessions["game3d_c20"]
    return max(css, key=lambda cs: int((cs.kind == 3).sum()))


def test_implied_transition_cells_are_much_smaller(sessions):
    cs = _transition_set(sessions)
    n_tr = int((cs.kind == 3).sum())
    assert n_tr > 200
    a, sa = codec.encode_changes(cs, return_stats=True)
    b, sb = codec.encode_changes(dataclasses.replace(cs, optional=None), return_stats=True)
    assert sa["implied_transition_cells"] == n_tr and sb["implied_transition_cells"] == 0
    assert_same(cs, codec.decode(b))
    d = codec.decode(a)
    assert_same(cs, d)
    # the decoder recovers the samples the transition cells were triangulated from
    src = {int(i): k for k, i in enumerate(cs.ids)}
    for k, cid in enumerate(d.ids.tolist()):
        if d.kind[k] == 3:
            np.testing.assert_array_equal(d.optional[k], cs.optional[src[cid]])
    assert len(a) < 0.8 * len(b), (len(a), len(b))


def _reordered(cs, cells):
    """``cs`` with the triangles of the given cells in reverse order (not what the topology gives)."""
    tris, fr, bk = cs.triangles.copy(), cs.front.copy(), cs.back.copy()
    for k in cells:
        a, b = int(cs.offsets[k]), int(cs.offsets[k + 1])
        tris[a:b], fr[a:b], bk[a:b] = tris[a:b][::-1], fr[a:b][::-1], bk[a:b][::-1]
    return dataclasses.replace(cs, triangles=tris, front=fr, back=bk)


def test_transition_mismatch_falls_back_to_explicit(sessions):
    """A transition cell whose triangles the decoder would not rebuild exactly (here: another
    triangle order; also: a moved vertex, wrong optional samples) is sent explicitly, losslessly."""
    cs = _transition_set(sessions)
    tr = np.flatnonzero((cs.kind == 3) & (np.diff(cs.offsets) >= 2))
    bad = [int(k) for k in tr[:5]
           if len({tuple(t.ravel()) for t in cs.triangles[cs.offsets[k]:cs.offsets[k + 1]]}) > 1][:3]
    assert bad
    cs2 = _reordered(cs, bad)
    opt = cs2.optional.copy()
    k3 = int(tr[-1])
    opt[k3] = -32768  # samples that do not give this cell's triangles (no optional point at all)
    tris = cs2.triangles.copy()
    k4 = int(tr[-2])
    tris[cs.offsets[k4], 0, 0] += 1  # a vertex off its sub-edge
    cs2 = dataclasses.replace(cs2, optional=opt, triangles=tris)
    msg, s = codec.encode_changes(cs2, return_stats=True)
    assert s["transition_fallbacks"] == len(bad) + 2, s
    assert s["implied_transition_cells"] == int((cs.kind == 3).sum()) - len(bad) - 2
    assert_same(cs2, codec.decode(msg))
    enc = codec.ChangesEncoder(skip_unchanged=False)  # and inside a stream (flag LIVE from message 2)
    client = codec.ClientModel()
    _, css = sessions["game3d_c20"]
    for c in css:
        c = cs2 if c is cs else c
        assert_same(c, client.feed(enc.encode(c)))


def test_cached_samples_must_match_or_the_cell_is_explicit():
    """The dry run of step 1: a cached optional point must be a present sample with the cached
    label; the check leaves the corner cache as it was."""
    from basinviz.codec.encode_parts import tr_cache_ok
    from basinviz.codec.kernel_primitives import slot3

    ck = np.full(1 << 18, -1, np.int64)
    cv = np.zeros(1 << 18, np.int64)
    o, s = (8, 16, 0), 4  # lattice origin and size; optional sample 8 (g = 1) is o + (2, 0, 0)
    p = (10, 16, 0)
    slot = slot3(*p)
    ck[slot] = (p[0] << 34) | (p[1] << 17) | p[2]
    cv[slot] = 5
    row = np.full(18, -32768, np.int16)
    row[1] = 7  # another sample (g = 3) present, not cached: written during the dry run, then undone
    save = [np.zeros(18, np.int64) for _ in range(3)]
    ck0, cv0 = ck.copy(), cv.copy()
    assert not tr_cache_ok(ck, cv, *o, s, row, *save)  # cached but absent
    row[0] = 3
    assert not tr_cache_ok(ck, cv, *o, s, row, *save)  # cached with another label
    row[0] = 5
    assert tr_cache_ok(ck, cv, *o, s, row, *save)
    np.testing.assert_array_equal(ck, ck0)
    np.testing.assert_array_equal(cv, cv0)


def test_topology_tables_match_pattern_topology():
    """The flattened tables the kernels read are pattern_topology's output, pattern for pattern."""
    from basinviz.codec import transitions as T
    from basinviz.octree import transition as otr

    rng = np.random.default_rng(3)
    pats = []
    while len(pats) < 40:
        lab = rng.integers(0, 3, 26)
        present = np.concatenate([np.ones(8, bool), rng.random(18) < 0.4])
        for i in range(8, 26):  # a present face centre comes with its face's midpoints (octree rule)
            if present[i] and T.FACE_MIDS[i, 0] >= 0:
                present[T.FACE_MIDS[i]] = True
        if not present[8:].any():
            continue
        dl = np.unique(lab[present])
        r = np.where(present, np.searchsorted(dl, lab), 255).astype(np.uint8)
        pats.append(r.tobytes())
    ids = T.TABLES.ids(pats)
    for p, u in zip(pats, ids.tolist()):
        try:
            topo = otr.pattern_topology(p)
        except Exception:  # noqa: BLE001
            assert T.TABLES.hdr[u, 0] == -1
            continue
        nt, t0, nse, s0, nc, c0 = T.TABLES.hdr[u]
        if topo.tris.shape[0] > 64:
            assert nt == topo.tris.shape[0]  # the shared table keeps it (mesher); the kernels never imply it
            continue
        np.testing.assert_array_equal(T.TABLES.tri[t0:t0 + nt, :3], topo.tris)
        np.testing.assert_array_equal(T.TABLES.tri[t0:t0 + nt, 3], topo.back)
        np.testing.assert_array_equal(T.TABLES.tri[t0:t0 + nt, 4], topo.front)
        np.testing.assert_array_equal(T.TABLES.se[s0:s0 + nse], topo.subedges)
        assert nc == len(topo.centroid_of)
        from basinviz.codec.transitions import pattern_find

        assert pattern_find(T.TABLES.hs, T.TABLES.pats, np.frombuffer(p, np.uint8)) == u


def test_live_flag_needs_a_stream(sessions):
    _, css = sessions["game3d_c20"]
    enc = codec.ChangesEncoder()
    msgs = [enc.encode(cs) for cs in css]
    from basinviz.codec.framing import get_varint

    live = [m for m in msgs if _flags(m) & 16]
    assert live, "the stream codes removed cells against the live cells"
    bad = bytearray(live[0])
    _, body = get_varint(bad, 4, len(bad), "length")
    bad[body + 1] &= ~8  # LIVE without CONTINUE
    with pytest.raises(CodecError, match="LIVE without CONTINUE"):
        codec.decode(_refresh_crc(bad))
    # stateless messages never need the live cells and are larger
    assert sum(len(codec.encode_changes(cs)) for cs in css) > sum(len(m) for m in msgs)


def _flags(msg):
    from basinviz.codec.framing import get_varint

    _, body = get_varint(msg, 4, len(msg), "length")
    return msg[body + 1]


_STREAM_FUZZ = None


def _stream_fuzz_base():
    """A short level-5 c20 stream: (state after message 0, message 1 (flag LIVE, transition cells))."""
    global _STREAM_FUZZ
    if _STREAM_FUZZ is None:
        _, css = session("game3d", stream=True, max_level=5, curvature=20.0)
        enc = codec.ChangesEncoder()
        msgs = [enc.encode(cs) for cs in css[:4]]
        st = codec.StreamState()
        for m in msgs[:-1]:
            codec.decode(m, state=st)
        assert _flags(msgs[-1]) & 16
        _STREAM_FUZZ = (st, msgs[-1], codec.encode_changes(css[-1]))
    return _STREAM_FUZZ


def _copy_state(st):
    c = codec.StreamState()
    c.valid, c.max_level = st.valid, st.max_level
    c.arrays = [a.copy() for a in st.arrays]
    c.live = st.live.copy()
    return c


@pytest.fixture(scope="module")
def stream_fuzz_base():
    return _stream_fuzz_base()  # built once, outside the examples' deadline


@pytest.mark.timeout(120)
@settings(max_examples=120, deadline=2000, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_fuzz_stream_and_transition_messages(stream_fuzz_base, data):
    """Mutated v2 messages (implied transition cells, LIVE-coded removed cells) only raise CodecError."""
    state, live_msg, tr_msg = stream_fuzz_base
    which = data.draw(st.booleans())
    m = bytearray(live_msg if which else tr_msg)
    for _ in range(data.draw(st.integers(1, 3))):
        i = data.draw(st.integers(0, len(m) - 1))
        m[i] ^= 1 << data.draw(st.integers(0, 7))
    if data.draw(st.booleans()):
        m = m[: data.draw(st.integers(0, len(m) - 1))]
    for candidate in (bytes(m), _refresh_crc(m)):
        try:
            codec.decode(candidate, state=_copy_state(state) if which else None)
        except CodecError:
            pass


def test_topology_tables_are_safe_across_threads(sessions, monkeypatch):
    """Server sessions encode in several threads: tables growing under one thread never give
    another thread an inconsistent snapshot (every round trip stays exact)."""
    import threading

    from basinviz.codec import transitions as T
    from basinviz.octree.topology_table import TopologyTable

    monkeypatch.setattr(T, "TABLES", TopologyTable())  # start cold: every thread adds patterns
    _, css = sessions["game3d_c20"]
    errors = []

    def work(order):
        try:
            enc, client = codec.ChangesEncoder(skip_unchanged=False), codec.ClientModel()
            for cs in (css if order else css[::-1]):
                if order:
                    assert_same(cs, client.feed(enc.encode(cs)))
                else:
                    assert_same(cs, codec.decode(codec.encode_changes(cs)))
        except Exception as e:  # noqa: BLE001
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i % 2,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert len(T.TABLES.index) > 50


def test_server_merge_keeps_optional_samples(sessions):
    """The engine coalesces change sets into one frame; the optional samples survive, so merged
    frames still send transition cells implied (and stay lossless on a LIVE stream)."""
    from basinviz.server.refiner_engine import RefinerEngine

    _, css = sessions["game3d_c20"]
    merged = RefinerEngine.merge(None, list(css[2:5]))  # merge uses no engine state
    assert merged.optional is not None and merged.optional.shape == (len(merged.ids), 18)
    last = {}
    for cs in css[2:5]:
        for k, cid in enumerate(cs.ids.tolist()):
            last[cid] = cs.optional[k]
    for k, cid in enumerate(merged.ids.tolist()):
        np.testing.assert_array_equal(merged.optional[k], last[cid])
    enc, client = codec.ChangesEncoder(skip_unchanged=False), codec.ClientModel()
    for cs in [css[0], css[1], merged]:
        d = client.feed(enc.encode(cs))
        assert_same(cs, d)
    _, s = codec.ChangesEncoder().encode(merged, return_stats=True)
    assert s["transition_cells"] > 0 and s["transition_fallbacks"] == 0
    none = RefinerEngine.merge(None, [css[2], dataclasses.replace(css[3], optional=None)])
    assert none.optional is None  # unknown for some cell: the encoder sends transition cells explicitly


def test_stream_leaves_unchanged_cells_and_patches_out(sessions):
    """The refiner re-meshes every neighbour of a refined cell (and re-lists the caps of every root
    a refined leaf's face square touches); the stream sends only what changed since it last sent
    it: fewer bytes, the client's model is the same."""
    _, css = sessions["game3d_c20"]
    full, skip = codec.ChangesEncoder(skip_unchanged=False), codec.ChangesEncoder()
    c_full, c_skip, replay = codec.ClientModel(), codec.ClientModel(), Model()
    n_full = n_skip = skipped = cskipped = 0
    for cs in css:
        m1 = full.encode(cs)
        m2, s = skip.encode(cs, return_stats=True)
        skipped += s["patches_skipped_unchanged"]
        cskipped += s["cells_skipped_unchanged"]
        n_full += len(m1)
        n_skip += len(m2)
        c_full.feed(m1)
        c_skip.feed(m2)
        replay.apply(cs)
    # 0.91 of the bytes since the refiner stopped re-listing caps a step cannot change (0.79 before)
    assert skipped > 0 and cskipped > 0 and n_skip < 0.94 * n_full
    for a, b, c in zip(c_skip.arrays(), c_full.arrays(), replay.soup()):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)
    skip.reset()  # a fresh stream sends everything again
    m, s = skip.encode(css[-1], return_stats=True)
    assert s["patches_skipped_unchanged"] == 0 and s["cells_skipped_unchanged"] == 0
    # a re-added cell that did change is sent (and replaces the client's version)
    enc, client = codec.ChangesEncoder(), codec.ClientModel()
    client.feed(enc.encode(css[0]))
    cs = css[0]
    k = int(np.flatnonzero(np.diff(cs.offsets) > 0)[0])
    tris = cs.triangles.copy()
    tris[cs.offsets[k], 0, 0] += 1
    again = dataclasses.replace(cs, step=cs.step + 1, removed=cs.ids.copy(), triangles=tris)
    d, s = None, None
    m, s = enc.encode(again, return_stats=True)
    d = client.feed(m)
    assert s["cells_skipped_unchanged"] == len(cs.ids) - 1
    assert d.ids.tolist() == [int(cs.ids[k])]
    np.testing.assert_array_equal(client.cells[int(cs.ids[k])][2], tris[cs.offsets[k]:cs.offsets[k + 1]])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1))
def test_random_change_sets_with_random_samples_round_trip(seed):
    """Garbage optional samples (any labels, any presence) never break the encoder: a transition
    cell whose samples do not rebuild its triangles goes explicit; the round trip stays exact."""
    cs = random_change_set(seed)
    rng = np.random.default_rng(seed)
    C = len(cs.ids)
    opt = rng.choice(np.array([-32768, -32768, -3, 0, 1, 2, 77], np.int16), (C, 18))
    cs = dataclasses.replace(cs, optional=opt)
    msg, s = codec.encode_changes(cs, return_stats=True)
    assert s["transition_candidates"] == int((cs.kind == 3).sum())
    assert_same(cs, codec.decode(msg))
    enc = codec.ChangesEncoder(skip_unchanged=False)
    st_ = codec.StreamState()
    for c in (cs, dataclasses.replace(cs, step=cs.step + 1, removed=cs.ids.copy())):
        assert_same(c, codec.decode(enc.encode(c), state=st_))
