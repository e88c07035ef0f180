"""Geometry frames as one codec stream per session (``codec.ChangesEncoder``, §3.3): many frames,
a resync in the middle, and the client's decoded model equal to the server's, bit for bit."""
from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from basinviz.codec import ClientModel, CodecError, encode_tables
from basinviz.octree.changes import Model
from basinviz.server import session as session_mod
from basinviz.server.app import create_app
from basinviz.server.refiner_engine import RefinerEngine
from basinviz.systems import system

SETTINGS = dict(max_level=5, curvature=20.0, smoothing=0.0, edge_search=0)


@pytest.fixture(scope="module")
def history():
    eng = RefinerEngine(system("game3d"), settings=SETTINGS)
    out = []
    while (r := eng.step(None)) is not None:
        out.append(r.changes)
    return eng, out


def _same(client: ClientModel, model_arrays) -> None:
    got = client.arrays()
    for a, b in zip(got, model_arrays):
        assert a.shape == b.shape and np.array_equal(a, b)


@settings(max_examples=6, deadline=None)
@given(cuts=st.sets(st.integers(1, 60), max_size=10), resync_at=st.integers(0, 60))
def test_stream_with_a_resync_decodes_to_the_model(history, cuts, resync_at):
    """Frames = merged groups of consecutive change sets on one stream; at one frame the client
    starts over (new decoder, the encoder reset, the merged history as the snapshot)."""
    eng, sets = history
    bounds = sorted({0, len(sets)} | {c for c in cuts if c < len(sets)})
    groups = list(zip(bounds[:-1], bounds[1:]))
    r = min(resync_at, len(groups) - 1)
    eng.reset_stream()
    truth = Model()
    client = ClientModel()
    client.feed(encode_tables())
    for k, (a, b) in enumerate(groups):
        for cs in sets[a:b]:
            truth.apply(cs)
        if k == r:  # resync: the snapshot of everything so far on a fresh stream
            eng.reset_stream()
            client = ClientModel()
            client.feed(encode_tables())
            client.feed(eng.encode(eng.merge(sets[:b]))[0])
        else:
            client.feed(eng.encode(eng.merge(sets[a:b]))[0])
    _same(client, truth.soup())


def test_stream_frames_are_smaller_and_need_their_predecessors(history):
    eng, sets = history
    eng.reset_stream()
    stream = [eng.encode(cs)[0] for cs in sets]
    from basinviz.codec import encode_changes

    stateless = [encode_changes(cs, max_level=eng.max_level) for cs in sets]
    assert sum(map(len, stream)) < 0.95 * sum(map(len, stateless))
    # a continuing frame decoded without the stream's earlier frames is rejected (or decodes
    # to something else), never silently taken for the right model: a client must resync
    fresh = ClientModel()
    fresh.feed(encode_tables())
    k = int(np.argmax([len(f) for f in stream[1:]])) + 1
    try:
        fresh.feed(stream[k])
    except CodecError:
        return
    ref = ClientModel()
    ref.feed(encode_tables())
    for f in stream[:k + 1]:
        ref.feed(f)
    assert not all(np.array_equal(a, b) for a, b in zip(fresh.arrays(), ref.arrays()))


def test_session_stream_with_resync_equals_the_server_model(tmp_path, monkeypatch):
    """In-process server, one geometry frame per step (pacing off): many frames, a resync in the
    middle; the model decoded from the frames after the reset equals the server's model exactly."""
    from starlette.testclient import TestClient

    monkeypatch.setattr(session_mod, "GEOM_MAX_INTERVAL", 0.0)
    app = create_app(data_dir=tmp_path / "data")
    with TestClient(app) as tc, tc.websocket_connect("/ws") as ws:
        assert ws.receive_json()["type"] == "hello"
        ws.send_text(json.dumps({"type": "start", "system": "game3d", "settings": dict(SETTINGS, max_level=6)}))
        client, frames, after_reset, resynced, done = ClientModel(), 0, 0, False, None
        while done is None:
            msg = ws.receive()
            if msg.get("bytes") is not None:
                client.feed(msg["bytes"])
                frames += 1
                after_reset += resynced
                if frames == 6 and not resynced:
                    ws.send_text(json.dumps({"type": "resync"}))
                continue
            d = json.loads(msg["text"])
            assert d["type"] != "error", d
            if d["type"] in ("started", "reset"):
                client = ClientModel()
                resynced = resynced or d["type"] == "reset"
            elif d["type"] == "progress" and d["done"] and resynced:
                done = d
        sess = next(iter(app.state.sessions.values()))
        server_model = sess.engine.refiner.current_model().soup()
        assert frames >= 10 and after_reset >= 3  # tables + snapshot + continuing frames
        assert client.n_triangles == done["triangles"] > 1000
        _same(client, server_model)
