"""WebSocket protocol of ``basinviz serve`` against a real server subprocess (tests/conftest.py)."""
from __future__ import annotations

import base64
import io
import json
import threading
import time

import httpx
import numpy as np
import pytest
from websockets.sync.client import connect

from basinviz.codec import ClientModel

LEVEL = 5  # small models keep the suite fast


class Client:
    """A scripted session: JSON messages as dicts, binary frames fed to the codec's ClientModel."""

    def __init__(self, server):
        self.server = server
        self._cm = connect(server.url.replace("http", "ws") + "/ws", max_size=None, open_timeout=20)
        self.ws = self._cm.__enter__()
        self.model = ClientModel()
        self.binary = 0
        self.hello = self.next("hello")
        self.sid = self.hello["session"]

    def recv(self, timeout=30.0):
        m = self.ws.recv(timeout=timeout)
        if isinstance(m, bytes):
            self.binary += len(m)
            self.model.feed(m)
            return {"type": "_binary", "bytes": len(m)}
        d = json.loads(m)
        if d["type"] in ("started", "reset"):  # a new generation / a resync: the client starts a new model
            self.model = ClientModel()
            self.binary = 0
        return d

    def next(self, type_, timeout=60.0, pred=lambda m: True):
        t0 = time.time()
        while True:
            left = timeout - (time.time() - t0)
            if left <= 0:
                raise TimeoutError(f"no {type_!r} message within {timeout} s")
            m = self.recv(timeout=left)
            if m["type"] == type_ and pred(m):
                return m

    def send(self, obj):
        self.ws.send(obj if isinstance(obj, str) else json.dumps(obj))

    def start(self, level=LEVEL, **kw):
        self.send({"type": "start", "system": kw.pop("system", "game3d"), "settings": {"max_level": level}, **kw})
        return self.next("started")

    def run_to_done(self, timeout=120.0):
        return self.next("progress", timeout=timeout, pred=lambda m: m["done"])

    def close(self):
        self._cm.__exit__(None, None, None)


@pytest.fixture
def client(server):
    c = Client(server)
    yield c
    c.close()


def test_health_and_systems(server):
    h = httpx.get(server.url + "/api/health").json()
    assert h["status"] == "ok"
    systems = httpx.get(server.url + "/api/systems").json()["systems"]
    names = [s["name"] for s in systems]
    assert "game3d" in names and "lorenz" in names
    g = systems[names.index("game3d")]
    assert {p["name"] for p in g["params"]} >= {"mu1", "lam1"}
    assert ["mu", ["mu1", "mu2", "mu3"]] in g["aliases"]


def test_session_streams_a_growing_closed_model_in_codec_format(client):
    st = client.start()
    assert st["system"] == "game3d" and st["max_level"] == LEVEL
    first = client.next("progress", pred=lambda m: m["triangles"] > 0)
    done = client.run_to_done()
    assert done["level"] == LEVEL and done["triangles"] >= first["triangles"]
    # the client-side model built only from the binary frames matches the server's count
    assert client.model.n_triangles == done["triangles"] > 1000
    assert done["bytes"] == client.binary
    tris, front, back, kind = client.model.arrays()
    labels = set(np.unique(np.concatenate([front, back])).tolist())
    assert {0, 1, 2, 3, -1, -3} <= labels  # the five Game3D regions and the domain boundary
    fr = {int(k): v for k, v in done["fractions"].items()}
    assert abs(sum(fr.values()) - 1) < 1e-9 and fr[-1] > 0.3


def test_resync_sends_the_whole_model_again(client):
    client.start(level=5)
    client.next("progress", pred=lambda m: m["triangles"] > 0)
    client.send({"type": "resync"})
    client.next("reset")
    done = client.run_to_done()
    assert client.model.n_triangles == done["triangles"] > 0  # snapshot + later changes = the model


def test_catalog_message_lists_attractors(client):
    client.send({"type": "start", "system": "game3d", "settings": {"max_level": 4}})
    cat = client.next("catalog")
    kinds = {a["kind"] for a in cat["attractors"]}
    assert kinds == {"fixed point"} and len(cat["attractors"]) == 4
    nash = [a for a in cat["attractors"] if np.allclose(a["points"][0], 0.7436, atol=1e-3)]
    assert len(nash) == 1 and nash[0]["color"].startswith("#")


def drain(client, seconds):
    """Messages arriving within ``seconds``."""
    out, t0 = [], time.time()
    while (left := seconds - (time.time() - t0)) > 0:
        try:
            out.append(client.recv(timeout=left))
        except TimeoutError:
            break
    return out


def test_view_pause_resume_ping_settings(client):
    client.start(level=6)
    client.send({"type": "view", "dir": [0, 0, -1]})
    client.next("progress")
    client.send({"type": "pause"})
    assert client.next("state")["paused"] is True
    drain(client, 1.0)  # the step in flight may still report
    later = [m for m in drain(client, 1.2) if m["type"] in ("progress", "_binary")]
    assert later == []  # no refinement while paused
    client.send({"type": "ping"})
    client.next("pong")
    client.send({"type": "resume"})
    assert client.next("state")["paused"] is False
    client.next("progress", pred=lambda m: not m["paused"])
    # settings restart the refinement with the new values (a new generation)
    client.send({"type": "settings", "max_level": 4, "curvature": 10, "smoothing": 0.5, "edge_search": 1})
    st = client.next("started")
    assert st["generation"] == 2 and st["max_level"] == 4
    assert st["settings"]["smoothing"] == 0.5 and st["settings"]["edge_search"] == 1
    done = client.run_to_done()
    assert done["generation"] == 2 and done["level"] == 4


def test_parameter_change_restarts(client):
    a = client.start(level=4)
    client.run_to_done()
    b = client.start(level=4, params={"mu": 2.1})
    assert b["generation"] == a["generation"] + 1
    assert b["hash"] != a["hash"] and b["params"]["mu1"] == 2.1
    done = client.run_to_done()
    assert done["generation"] == b["generation"]


def test_slice_preview_and_full_slice(client):
    client.start()
    client.run_to_done()
    client.send({"type": "slice_preview", "axis": 2, "at": 0.5, "res": 64})
    m = client.next("slice")
    assert m["preview"] and m["res"] == 64
    lab = np.frombuffer(base64.b64decode(m["labels"]), "<i2").reshape(64, 64)
    assert {-1, 0}.issubset(set(np.unique(lab).tolist()))
    client.send({"type": "slice_full", "axis": 2, "at": 0.5, "res": 64})
    parts = []
    while True:
        s = client.next("slice")
        if not s["preview"]:
            parts.append(s)
            if s["complete"]:
                break
    full = np.frombuffer(base64.b64decode(parts[-1]["labels"]), "<i2").reshape(64, 64)
    assert len(parts) > 1 and (full != -2).all()
    agree = (full == lab).mean()
    # the octree preview resembles the exact slice: achieved 0.952 (Game3D level 5, curvature 20,
    # deterministic); 2 % margin for the schedule. Taking any classified vertex of the leaf instead
    # of the nearest gives 0.910
    assert agree > 0.93, agree
    r = httpx.get(client.server.url + f"/api/session/{client.sid}/slice.npy")
    assert r.status_code == 200 and np.array_equal(np.load(io.BytesIO(r.content)), full)
    r = httpx.get(client.server.url + f"/api/session/{client.sid}/slice.png")
    assert r.status_code == 200 and r.content[:8] == b"\x89PNG\r\n\x1a\n"


def test_pick_returns_orbit(client):
    client.start(level=4)
    client.send({"type": "pick", "point": [0.7, 0.7, 0.7], "steps": 200})
    m = client.next("orbit")
    pts = np.array(m["points"])
    assert pts.shape[1] == 3 and len(pts) > 10
    assert np.allclose(pts[-1], 0.7436, atol=1e-3)  # converges to the Nash point
    assert m["label"] >= 0


@pytest.mark.parametrize("raw, needle", [
    ("{not json", "invalid JSON"),
    ("[1, 2]", "object"),
    ('{"type": "teleport"}', "teleport"),
    ('{"type": "view"}', "dir"),
    ('{"type": "view", "dir": [1, 2]}', "dir"),
    ('{"type": "view", "dir": [0, 0, 0]}', "non-zero"),
    ('{"type": "settings", "max_level": 99}', "max_level"),
    ('{"type": "slice_preview", "axis": 5, "at": 0.5}', "axis"),
    ('{"type": "slice_preview", "axis": 1, "at": 2}', "at"),
    ('{"type": "pick", "point": [0, 0, "x"]}', "point"),
    ('{"type": "pause", "extra": 1}', "extra"),
    ('{"type": "start", "system": "nosuch"}', "nosuch"),
    ('{"type": "start", "system": "game3d", "params": {"mu": 9}}', "outside its range"),
    ('{"type": "start", "system": "game3d", "params": {"zeta": 1}}', "zeta"),
])
def test_malformed_messages_get_an_error_and_the_session_goes_on(client, raw, needle):
    client.send(raw)
    err = client.next("error")
    assert needle.lower() in err["message"].lower(), err
    client.send({"type": "ping"})
    client.next("pong")


def test_binary_oversize_and_limits(client):
    client.ws.send(b"\x00\x01")
    assert "binary" in client.next("error")["message"]
    client.send(json.dumps({"type": "ping", "pad": "x" * (70 * 1024)}))
    assert "exceeds the limit" in client.next("error")["message"]
    limit = client.hello["limits"]["max_level"]
    client.send({"type": "start", "system": "game3d", "settings": {"max_level": limit + 1}})
    assert f"server limit {limit}" in client.next("error")["message"]
    client.send({"type": "start", "system": "game3d", "settings": {"max_level": 4, "max_iter": 10**9}})
    assert "max_iter" in client.next("error")["message"]
    client.send({"type": "slice_preview", "axis": 0, "at": 0.5})
    assert "start" in client.next("error")["message"]
    client.send({"type": "pick", "point": [0, 0, 0], "steps": 20000})
    assert "start" in client.next("error")["message"]
    client.send({"type": "ping"})
    client.next("pong")


def test_custom_system_and_expression_errors(client):
    bad = "x' = y\ny' = z + foo(x)\nz' = x"
    client.send({"type": "start", "custom": {"equations": bad}})
    err = client.next("error")
    assert err["field"] == "custom.equations" and err["line"] == 2 and err["col"] >= 5
    assert "foo" in err["message"]
    client.send({"type": "start", "custom": {"equations": "x' = __import__('os')\ny' = y\nz' = z"}})
    assert client.next("error")["line"] == 1
    good = "x' = x + h*(x - x**3)\ny' = y + h*(y - y**3)\nz' = z + h*(z - z**3)"
    client.send({"type": "start", "custom": {"equations": good, "params": {"h": 0.3},
                                            "domain": [[-1.5, -1.5, -1.5], [1.5, 1.5, 1.5]]},
                 "settings": {"max_level": 4}})
    st = client.next("started")
    assert st["system"] == "custom"
    cat = client.next("catalog")
    assert len(cat["attractors"]) == 8  # (±1, ±1, ±1)
    client.run_to_done()


def test_export_glb_and_ply(client):
    import trimesh

    client.start(level=4)
    done = client.run_to_done()
    r = httpx.get(client.server.url + f"/api/session/{client.sid}/model.glb", timeout=60)
    assert r.status_code == 200 and r.content[:4] == b"glTF"
    scene = trimesh.load(io.BytesIO(r.content), file_type="glb")
    nf = sum(len(g.faces) for g in scene.geometry.values()) if hasattr(scene, "geometry") else len(scene.faces)
    assert nf > 0.5 * done["triangles"]
    r = httpx.get(client.server.url + f"/api/session/{client.sid}/model.ply", timeout=60)
    assert r.status_code == 200 and r.content.startswith(b"ply")
    assert httpx.get(client.server.url + f"/api/session/{client.sid}/model.stl").status_code == 400
    assert httpx.get(client.server.url + "/api/session/nosuch/model.glb").status_code == 404


def test_two_concurrent_sessions_both_progress(server):
    a, b = Client(server), Client(server)
    try:
        a.start(level=6)
        b.start(level=6, params={"lam": 0.45})
        seen = {"a": 0, "b": 0}
        done = {"a": False, "b": False}
        errors = []

        def watch(c, k):
            # a session makes progress: 3 progress messages with triangles, or it finishes (the
            # schedule takes few, large steps, so a level-6 session may finish after 2)
            t0 = time.time()
            while time.time() - t0 < 30 and seen[k] < 3 and not done[k]:
                try:
                    m = c.recv(timeout=5)
                except TimeoutError:
                    continue
                if m["type"] == "error":
                    errors.append((k, m["message"]))
                if m["type"] == "progress" and m["triangles"] > 0:
                    seen[k] += 1
                    done[k] = bool(m["done"])

        ts = [threading.Thread(target=watch, args=(a, "a")), threading.Thread(target=watch, args=(b, "b"))]
        [t.start() for t in ts]
        [t.join() for t in ts]
        assert not errors, errors
        for k in "ab":
            assert seen[k] >= 1 and (seen[k] >= 3 or done[k]), (k, seen, done)
    finally:
        a.close()
        b.close()


def test_disconnect_stops_work_within_a_second(server):
    c = Client(server)
    c.start(level=7)
    c.next("progress", pred=lambda m: m["triangles"] > 0)
    c.close()
    t0 = time.time()
    while True:
        h = httpx.get(server.url + "/api/health").json()
        if h["sessions"] == 0 and h["busy"] == 0:
            break
        assert time.time() - t0 < 1.5, h
        time.sleep(0.05)


def test_token_gate_http_and_websocket(tmp_path):
    from fastapi.testclient import TestClient
    from starlette.websockets import WebSocketDisconnect

    from basinviz.server import create_app, is_loopback, resolve_token, token_ok

    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1") and is_loopback("127.3.4.5")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.4") and not is_loopback("example.org")
    assert resolve_token("127.0.0.1", None) is None
    t = resolve_token("0.0.0.0", None)
    assert t and len(t) >= 24 and resolve_token("0.0.0.0", None) != t
    assert resolve_token("10.0.0.1", "given") == "given"
    assert token_ok(None) and token_ok("s", query="s") and token_ok("s", header="Bearer s")
    assert not token_ok("s") and not token_ok("s", query="x") and not token_ok("s", cookie="")

    app = create_app(data_dir=tmp_path, token="sekrit")
    with TestClient(app) as tc:
        r = tc.get("/api/health")
        assert r.status_code == 401 and "token" in r.json()["error"]
        assert tc.get("/").status_code == 401
        assert tc.get("/api/health", headers={"authorization": "Bearer wrong"}).status_code == 401
        assert tc.get("/api/health", headers={"authorization": "Bearer sekrit"}).status_code == 200
        r = tc.get("/?token=sekrit")
        assert r.status_code == 200 and "basinviz_token=sekrit" in r.headers["set-cookie"]
        tc.cookies.clear()
        with pytest.raises(WebSocketDisconnect) as e:
            with tc.websocket_connect("/ws") as ws:
                ws.receive_json()
        assert e.value.code == 1008
        with tc.websocket_connect("/ws?token=sekrit") as ws:
            assert ws.receive_json()["type"] == "hello"
        tc.cookies.set("basinviz_token", "sekrit")
        with tc.websocket_connect("/ws") as ws:
            assert ws.receive_json()["type"] == "hello"


def test_concurrent_session_limit(tmp_path):
    from fastapi.testclient import TestClient

    from basinviz.server import Limits, create_app

    app = create_app(data_dir=tmp_path, limits=Limits(max_sessions=1))
    with TestClient(app) as tc:
        with tc.websocket_connect("/ws") as first:
            assert first.receive_json()["type"] == "hello"
            with tc.websocket_connect("/ws") as second:
                m = second.receive_json()
                assert m["type"] == "error" and m["fatal"] and "server limit is 1" in m["message"]
        with tc.websocket_connect("/ws") as third:  # the slot is free again
            assert third.receive_json()["type"] == "hello"


def test_scheduler_option_classifies_on_dask(tmp_path):
    """``basinviz serve --scheduler tcp://…``: the session's classifications run on the Dask cluster."""
    from distributed import LocalCluster
    from fastapi.testclient import TestClient

    from basinviz.server import create_app

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        app = create_app(data_dir=tmp_path, scheduler=cluster.scheduler_address)
        with TestClient(app) as tc, tc.websocket_connect("/ws") as ws:
            assert ws.receive_json()["type"] == "hello"
            ws.send_text(json.dumps({"type": "start", "system": "game3d", "settings": {"max_level": 4}}))
            while True:
                m = ws.receive()
                if m.get("text") and '"done":true' in m["text"]:
                    done = json.loads(m["text"])
                    break
            assert done["new_classified"] > 500 and done["triangles"] > 0
        tasks = cluster.scheduler.task_prefixes if hasattr(cluster.scheduler, "task_prefixes") else {}
        assert any("dask_task" in k for k in tasks), list(tasks)
