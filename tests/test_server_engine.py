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


def test_selective_refinement_follows_the_view(tmp_path):
    """§3.2: with a view direction the units nearest the viewer are refined first.

    Curvature 0 keeps every surface unit refining to the max level, so the later passes are split
    over several steps (the engine's schedule: pass p in 2^(p-5) steps); the first step that takes
    only part of the open units must take those nearest the viewer.
    """
    from basinviz.lattice import cell_from_ids

    first_partial = {}
    for vz in (1.0, -1.0):
        eng = RefinerEngine(system("game3d"), settings=dict(SETTINGS, max_level=7, curvature=0.0),
                            store=Store(tmp_path / str(vz)))
        for _ in range(20):
            open_before = int((~eng.refiner.udone).sum()) if eng.refiner.initialized else -1
            r = eng.step(np.array([0.0, 0.0, vz]))
            assert r is not None, "refinement ended before any partial (selective) step"
            open_after = int((~eng.refiner.udone).sum())
            if 0 < open_after and open_before == 512 and open_after < open_before:
                lev, org = cell_from_ids(r.changes.ids, max_level=7)
                first_partial[vz] = float((org[:, 2] / 128.0).mean())
                break
    # looking along +z the viewer sits at low z: those units come first, and vice versa
    assert set(first_partial) == {1.0, -1.0}, first_partial
    assert first_partial[1.0] < first_partial[-1.0] - 0.2, first_partial
