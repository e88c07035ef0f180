"""The session engine: change-set coalescing is exact, store-backed classification, snapshots."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from basinviz.codec import ClientModel, encode_changes, encode_tables
from basinviz.octree.changes import Model
from basinviz.server.refiner_engine import RefinerEngine
from basinviz.store import Store
from basinviz.systems import system

SETTINGS = dict(max_level=5, curvature=20.0, smoothing=0.0, edge_search=0)


@pytest.fixture(scope="module")
def history(tmp_path_factory):
    eng = RefinerEngine(system("game3d"), settings=SETTINGS, store=Store(tmp_path_factory.mktemp("s")))
    out = []
    while (r := eng.step(None)) is not None:
        out.append(r.changes)
    return eng, out


def _soup(model):
    t, f, b, k = model.soup()
    key = np.concatenate([t.reshape(len(t), -1), f[:, None], b[:, None], k[:, None]], axis=1)
    return key[np.lexsort(key.T[::-1])]


@settings(max_examples=8, deadline=None)
@given(cuts=st.sets(st.integers(1, 200), max_size=12))
def test_coalesced_change_sets_give_the_same_model(history, cuts):
    eng, sets = history
    bounds = [0] + sorted(c for c in cuts if c < len(sets)) + [len(sets)]
    seq, merged = Model(), Model()
    for cs in sets:
        seq.apply(cs)
    for a, b in zip(bounds[:-1], bounds[1:]):
        merged.apply(eng.merge(sets[a:b]))
    assert np.array_equal(_soup(seq), _soup(merged))


def test_merged_change_sets_encode_and_decode(history):
    eng, sets = history
    client = ClientModel()
    client.feed(encode_tables())
    half = len(sets) // 2
    for part in (sets[:half], sets[half:]):
        client.feed(encode_changes(eng.merge(part), max_level=eng.max_level))
    assert client.n_triangles == eng.stats().triangles > 0


def test_snapshot_is_the_whole_model(history):
    eng, sets = history
    client = ClientModel()
    client.feed(encode_tables())
    eng.reset_stream()  # a fresh client: a fresh codec stream
    for frame in eng.encode(eng.snapshot()):
        client.feed(frame)
    assert client.n_triangles == eng.stats().triangles


def test_stats_fractions_and_catalog(history):
    eng, _ = history
    s = eng.stats()
    assert s.done and s.level == 5
    assert abs(sum(s.fractions.values()) - 1) < 1e-9
    assert set(s.fractions) >= {-1, 0, 1, 2, 3}
    cat = eng.catalog()
    assert [a["id"] for a in cat] == [0, 1, 2, 3] and all(a["kind"] == "fixed point" for a in cat)
    # the three permuted fixed points have equal basins (the map is symmetric under permutations)
    small = sorted(s.fractions[k] for k in (0, 1, 3))
    assert small[-1] - small[0] < 0.01


def test_store_prefills_the_next_engine(tmp_path):
    store = Store(tmp_path)
    a = RefinerEngine(system("game3d"), settings=dict(SETTINGS, max_level=4), store=store)
    while a.step(None) is not None:
        pass
    assert a.new_classified > 500
    b = RefinerEngine(system("game3d"), settings=dict(SETTINGS, max_level=4), store=store)
    assert b.stats().reused == a.stats().classified
    while b.step(None) is not None:
        pass
    assert b.new_classified == 0
    assert b.stats().triangles == a.stats().triangles
    # other parameters are another dataset
    c = RefinerEngine(system("game3d", mu=2.0), settings=dict(SETTINGS, max_level=4), store=store)
    assert c.stats().reused == 0


def test_preview_slice_uses_known_labels_only(history):
    eng, _ = history
    before = eng.new_classified
    img = eng.preview_slice(2, 0.5, 64)
    assert img.shape == (64, 64) and img.dtype == np.int16
    assert eng.new_classified == before
    assert {-1, 0}.issubset(set(np.unique(img).tolist()))


def test_selective_refinement_follows_the_view():
    """§3.2 at the server's default settings (curvature 20°, the session schedule; max level 6 to
    stay fast): a step takes the open units of the lowest pass nearest the viewer, so the half of
    the model facing the viewer is refined first, and turning the view mid-session turns the order.
    Deterministic (no timing): it checks which units each step refined."""
    from basinviz.server import refiner_engine as RE
    from basinviz.server.session import DEFAULTS

    settings = dict(DEFAULTS, max_level=6)
    assert settings["curvature"] == 20.0 and RE.STEPS_PER_PASS >= 2

    def zc(units):  # unit centres along z (unit level 3: 8 units per axis), in [0, 1]
        from basinviz.lattice import morton_decode

        return (morton_decode(np.asarray(units, np.int64))[:, 2] + 0.5) / 8.0

    def first_group(eng, view, pass_level):
        """Units of the first step that refines ``pass_level`` (after ``view`` is set)."""
        r = eng.refiner
        for _ in range(400):
            h0 = len(r.history)
            open_at = np.flatnonzero(~r.udone & (r.upass == pass_level)) if r.initialized else None
            assert eng.step(view) is not None, "refinement ended before the pass was reached"
            got = [u for u, p in r.history[h0:] if p == pass_level]
            if got:
                return np.array(got), open_at
        raise AssertionError("pass not reached")

    up, down = np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])
    means = {}
    for name, views in (("steady", (up, up)), ("turned", (up, down))):
        eng = RefinerEngine(system("game3d"), settings=settings, store=None)
        eng.step(views[0])  # initial model
        g4, open4 = first_group(eng, views[0], 4)
        # the viewer looks along +z: the first pass-4 step is the nearer (low-z) half of the open units
        order = eng.refiner.unit_order(views[0])
        near = [u for u in order if u in set(open4.tolist())][: len(g4)]
        assert sorted(g4.tolist()) == sorted(near) and len(g4) < len(open4)
        assert zc(g4).mean() < 0.5 < zc(np.setdiff1d(open4, g4)).mean()
        g5, open5 = first_group(eng, views[1], 5)  # after the (possibly turned) view
        order = eng.refiner.unit_order(views[1])
        near = [u for u in order if u in set(open5.tolist())][: len(g5)]
        assert sorted(g5.tolist()) == sorted(near) and len(g5) < len(open5)
        means[name] = zc(g5).mean()
    # looking along -z the viewer sits at high z: those units come first once the view turned
    assert means["steady"] < 0.5 < means["turned"], means


def test_work_fraction_grows_to_one(tmp_path):
    # the progress bar's estimate: in [0, 1], never decreasing, strictly inside while refining, 1 when done
    eng = RefinerEngine(system("game3d"), settings=dict(SETTINGS, max_level=6), store=Store(tmp_path))
    works, levels = [], []
    while (r := eng.step(None)) is not None:
        s = eng.stats()
        works.append(s.work)
        levels.append(s.level)
        if s.done:
            break
    assert works[-1] == 1.0 and eng.stats().done
    assert all(0.0 <= w <= 1.0 for w in works)
    assert all(b >= a for a, b in zip(works, works[1:]))
    mid = [w for w, lv in zip(works, levels) if lv < 6]
    assert mid and all(w < 1.0 for w in mid)
    # weighted by level: after the first pass of every unit only a small share is done
    assert works[0] < 0.2
    assert len(set(works)) >= 3
