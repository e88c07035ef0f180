"""A finished model is kept in the store and replayed by a later session with the same settings."""
from __future__ import annotations

import sqlite3

import numpy as np

from basinviz.codec import ClientModel
from basinviz.server.refiner_engine import RefinerEngine
from basinviz.store import Store
from basinviz.systems import system

SETTINGS = dict(max_level=5, curvature=20.0, smoothing=0.0, edge_search=0)


def _session(store, spec, settings=SETTINGS, view=(1.0, 0.5, 0.2)):
    """Run an engine as the session does (merge per 3 steps, encode); returns (engine, frames)."""
    eng = RefinerEngine(spec, settings=settings, store=store)
    frames = list(eng.prologue())
    pending = []
    while True:
        r = eng.step(view)
        if r is not None:
            pending.append(r.changes)
        if pending and (len(pending) == 3 or r is None or eng.stats().done):
            frames += eng.encode(eng.merge(pending))
            pending = []
        if r is None or eng.stats().done:
            break
    eng.close()  # the session ends: a finished model is kept
    if getattr(eng, "_keeper", None) is not None:
        eng._keeper.join(30)
    return eng, frames


def _decoded(frames):
    c = ClientModel()
    for f in frames:
        c.feed(f)
    t, fr, bk, kd = c.arrays()
    return c, np.concatenate([t.reshape(len(t), -1), fr[:, None], bk[:, None], kd[:, None]], axis=1)


def test_revisit_replays_the_kept_model(tmp_path):
    store = Store(tmp_path)
    a, fa = _session(store, system("game3d"))
    assert a.stats().done and a.new_classified > 500
    b, fb = _session(store, system("game3d"), view=(-1.0, 0.0, 0.3))  # another view: same kept model
    assert b.stats().done and b.new_classified == 0
    assert fb == fa  # the same stream: tables + the first session's change frames
    ca, ka = _decoded(fa)
    cb, kb = _decoded(fb)
    assert np.array_equal(ka, kb) and cb.n_triangles == a.stats().triangles == b.stats().triangles
    # the restored refiner is the finished one: its model is what the frames decode to
    m = b.refiner.current_model()
    t, fr, bk, kd = m.soup()
    key = np.concatenate([t.reshape(len(t), -1), fr[:, None], bk[:, None], kd[:, None]], axis=1)
    order = lambda k: k[np.lexsort(k.T[::-1])]  # noqa: E731
    assert np.array_equal(order(key), order(kb))
    assert b.fractions() == a.fractions()
    # a resync after the replay starts a fresh stream with the whole model
    b.reset_stream()
    snap = b.prologue() + b.encode(b.snapshot())
    _, ks = _decoded(snap)
    assert np.array_equal(order(ks), order(kb))


def test_remesh_after_a_replay_replaces_what_the_client_holds(tmp_path):
    """The replayed stream's cells are what the client holds: a smoothing change removes exactly those
    (the CI failure of 2026-12-20: a restored refiner thought it had sent nothing, so the client got
    every cell added a second time), and the triangle count is that of the new model."""
    store = Store(tmp_path)
    _session(store, system("game3d"))
    b = RefinerEngine(system("game3d"), settings=SETTINGS, store=store)
    frames = list(b.prologue())
    assert b.refiner.done and len(frames) > 1  # replayed
    c, _ = _decoded(frames)
    held = set(c.cells)
    cs = b.remesh(smoothing=0.75, edge_search=0)
    assert set(cs.removed.tolist()) == held
    for f in b.encode(cs):
        c.feed(f)  # raises CodecError on a cell added twice or an unknown removal
    assert c.n_triangles == b.stats().triangles
    t, fr, bk, kd = b.refiner.current_model().soup()
    assert c.n_triangles == len(t)


def test_other_settings_or_parameters_refine_anew(tmp_path):
    store = Store(tmp_path)
    _session(store, system("game3d"))
    c, _ = _session(store, system("game3d"), settings=dict(SETTINGS, curvature=10.0))
    assert c.new_classified > 0 and c.refiner.steps > 1  # labels reused, model refined again
    d = RefinerEngine(system("game3d", mu=2.0), settings=SETTINGS, store=store)
    assert d.stats().reused == 0 and not d.refiner.initialized


def test_damaged_kept_model_is_ignored(tmp_path):
    store = Store(tmp_path)
    a, fa = _session(store, system("game3d"))
    con = sqlite3.connect(store.path)
    with con:
        n = con.execute("UPDATE models SET state = ?", (b"PK\x03\x04 not a zip",)).rowcount
    con.close()
    assert n == 1
    b, fb = _session(store, system("game3d"))
    assert b.stats().done and b.new_classified == 0  # labels from the store, model refined again
    assert b.refiner.steps > 1
    assert _decoded(fb)[0].n_triangles == a.stats().triangles


STOP = dict(max_level=6, curvature=20.0, smoothing=0.0, edge_search=0, triangle_budget=12_000)
VIEW = (0.3, 0.5, -0.8)


def test_a_model_the_budget_stopped_is_kept_and_replayed_as_stopped(tmp_path):
    """Lorenz stopped by a small budget: the revisit with the same settings and budget replays the
    stream, classifies nothing and says 'stopped' (never 'done'); another budget refines anew; a
    larger budget refines on (three steps) from the replayed model with counts that match what the client holds."""
    store = Store(tmp_path)
    a, fa = _session(store, system("lorenz"), settings=STOP, view=VIEW)
    sa = a.stats()
    assert not sa.done and sa.stopped == "budget" and sa.triangles <= 12_000
    b = RefinerEngine(system("lorenz"), settings=STOP, store=store)
    sb = b.stats()  # before any step: the kept model's state
    assert not sb.done and sb.stopped == "budget" and sb.triangles == sa.triangles
    assert (sb.next_level, sb.needed, sb.deepest) == (sa.next_level, sa.needed, sa.deepest)
    fb = b.prologue()
    assert fb == fa and len(fb) > 1  # the same stream: tables + the first session's change frames
    assert b.step(VIEW) is None  # the same view: nothing more fits
    sb = b.stats()
    assert not sb.done and sb.stopped == "budget" and b.new_classified == 0
    assert np.array_equal(b.unit_tri, a.unit_tri)
    # a finished model is what the done key holds; a stopped one is never replayed as done
    assert store.dataset(system("lorenz").hash).load_model(a.model_key()) is None
    other = RefinerEngine(system("lorenz"), settings=dict(STOP, triangle_budget=15_000), store=store)
    assert len(other.prologue()) == 1 and not other.refiner.initialized  # not this budget's model
    # refining on from the replayed model: the counts are rebuilt from the stream
    b.set_budget(10_000_000)
    for _ in range(3):
        fb += b.encode(b.step(VIEW).changes)
    c, _ = _decoded(fb)  # raises CodecError on a cell added twice or an unknown removal
    s = b.stats()
    assert not s.stopped and b.new_classified > 0 and s.triangles > sa.triangles
    assert c.n_triangles == s.triangles == int(b.unit_tri.sum())
    assert len(b.refiner.current_model().soup()[0]) == s.triangles
