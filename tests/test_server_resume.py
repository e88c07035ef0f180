"""Issue 15: a dropped connection resumes its session; budget and surface settings apply in place."""
from __future__ import annotations

import json
import time

import httpx
import pytest
from websockets.sync.client import connect

from basinviz.codec import ClientModel
from test_server_protocol import Client


class Resumable(Client):
    """A client that counts the frames of its codec stream (what the page sends when it resumes)."""

    def __init__(self, server, query: str = "", model: ClientModel | None = None):
        self.server = server
        self._cm = connect(server.url.replace("http", "ws") + "/ws" + query, max_size=None, open_timeout=20)
        self.ws = self._cm.__enter__()
        self.model = model or ClientModel()
        self.binary = 0
        self.stream = self.frames = self.generation = 0
        self.seen: list[dict] = []
        self.hello = self.next("hello")
        self.sid = self.hello["session"]

    def recv(self, timeout=30.0):
        m = self.ws.recv(timeout=timeout)
        if isinstance(m, bytes):
            self.frames += 1
            self.model.feed(m)
            return {"type": "_binary", "bytes": len(m)}
        d = json.loads(m)
        self.seen.append(d)
        if d["type"] in ("started", "reset"):
            self.model = ClientModel()
            self.stream, self.frames, self.generation = d["stream"], 0, d["generation"]
        return d

    def drop(self):
        """End the TCP connection without a close frame (a network failure: the server sees 1006)."""
        self.ws.socket.close()

    def resume_query(self) -> str:
        return (f"?resume={self.sid}&key={self.hello['resume_key']}&generation={self.generation}"
                f"&stream={self.stream}&frames={self.frames}")


def health(server) -> dict:
    return httpx.get(server.url + "/api/health", timeout=10).json()


def test_a_dropped_connection_resumes_the_session_without_computing_again(server):
    a = Resumable(server)
    # parameters no other test uses: no kept model or stored labels (a replay is done at once)
    a.start(level=7, view=[0.3, 0.5, -0.8], params={"lam1": 0.4987})
    p = a.next("progress", timeout=180, pred=lambda m: m["triangles"] > 0 and not m["done"])
    assert a.frames >= 2  # tables + a first surface
    a.drop()
    t0 = time.time()
    while health(server)["detached"] != 1:
        assert time.time() - t0 < 10, health(server)
        time.sleep(0.05)
    assert health(server)["sessions"] == 0
    assert "connection dropped" in server.read_log()
    time.sleep(0.5)
    b = Resumable(server, a.resume_query(), model=a.model)  # the page keeps its decoder and model
    try:
        assert b.hello["resumed"] is True and b.sid == a.sid
        b.stream, b.frames, b.generation = a.stream, a.frames, a.generation
        done = b.run_to_done(timeout=300)
        assert not any(m["type"] in ("started", "reset") for m in b.seen)  # the same stream went on
        assert done["generation"] == p["generation"]
        # the session went on: classification counter only grew, none came from the store again
        assert done["new_classified"] >= p["new_classified"] and done["reused"] == p["reused"]
        assert b.model.n_triangles == done["triangles"] > p["triangles"]
        assert "resumed" in server.read_log()
    finally:
        b.close()


def test_a_wrong_resume_key_starts_a_new_session(server):
    a = Resumable(server)
    try:
        a.start(level=4)
        q = a.resume_query().replace(a.hello["resume_key"], "x" + a.hello["resume_key"][1:])
        b = Resumable(server, q)
        assert "resumed" not in b.hello and b.sid != a.sid
        b.close()
    finally:
        a.close()


def test_a_deliberate_close_ends_the_session_at_once(server):
    a = Resumable(server)
    a.start(level=6)
    a.next("progress", pred=lambda m: m["triangles"] > 0)
    a.close()  # close code 1000: the client left on purpose
    t0 = time.time()
    while (h := health(server))["sessions"] + h["detached"] > 0:
        assert time.time() - t0 < 2, h
        time.sleep(0.05)


def test_smoothing_and_edge_search_change_the_surface_without_classifying_again(server):
    c = Resumable(server)
    try:
        c.start(level=5)
        done = c.run_to_done()
        before = c.model.arrays()[0].copy()
        n0 = done["new_classified"]
        c.send({"type": "settings", "smoothing": 0.75})
        st = c.next("state", pred=lambda m: "settings" in m)
        assert st["settings"]["smoothing"] == 0.75
        p = c.next("progress", pred=lambda m: m["done"] and m["triangles"] > 0)
        time.sleep(0.5)
        while True:  # everything sent for the change
            try:
                c.recv(timeout=1.0)
            except TimeoutError:
                break
        after = c.model.arrays()[0]
        assert p["new_classified"] == n0  # not one point classified again
        assert sum(m["type"] == "started" for m in c.seen) == 1  # no restart
        # vertices moved (a loop's min-area triangulation may pick other diagonals: counts differ a little)
        assert abs(len(after) - len(before)) < 0.05 * len(before)
        assert len(after) != len(before) or not (after == before).all()
        c.send({"type": "settings", "smoothing": 0.0})
        c.next("state", pred=lambda m: "settings" in m)
        p = c.next("progress", pred=lambda m: m["done"])
        assert p["new_classified"] == n0
        # edge search classifies its new bisection samples once; back and forth nothing more
        c.send({"type": "settings", "edge_search": 2})
        c.next("state", pred=lambda m: "settings" in m)
        p2 = c.next("progress", pred=lambda m: m["done"])
        for v in (0, 2):
            c.send({"type": "settings", "edge_search": v})
            c.next("state", pred=lambda m: "settings" in m)
            p3 = c.next("progress", pred=lambda m: m["done"])
            assert p3["new_classified"] == p2["new_classified"]
    finally:
        c.close()


def test_a_triangle_budget_stops_with_a_reason_and_a_new_budget_goes_on(server):
    c = Resumable(server)
    try:
        c.send({"type": "start", "system": "lorenz", "settings": {"max_level": 7, "triangle_budget": 40_000},
                "view": [0.3, 0.5, -0.8]})
        c.next("started", timeout=120)
        etas = []
        while True:
            m = c.next("progress", timeout=300)
            if m.get("eta") is not None and not m["done"] and not m["stopped"]:
                etas.append(m["eta"])
            assert m["triangles"] <= 40_000
            if m["stopped"] or m["done"]:
                break
        assert m["stopped"] == "budget" and not m["done"]
        assert m["budget"] == 40_000 and m["needed"] > 40_000 and m["next_level"] > 0
        assert m["projected"] > m["triangles"]
        assert etas, "no time estimate while refining"
        n = m["new_classified"]
        c.send({"type": "settings", "triangle_budget": 400_000})
        st = c.next("state", pred=lambda m: "settings" in m)
        assert st["settings"]["triangle_budget"] == 400_000
        m2 = c.next("progress", timeout=300, pred=lambda m: m["new_classified"] > n)  # it went on, no restart
        assert m2["generation"] == m["generation"]
        assert sum(x["type"] == "started" for x in c.seen) == 1
    finally:
        c.close()


def test_budget_is_validated():
    from basinviz.server.protocol import ProtocolError, parse_message

    with pytest.raises(ProtocolError, match="triangle_budget"):
        parse_message('{"type":"settings","triangle_budget":10}')
    with pytest.raises(ProtocolError, match="triangle_budget"):
        parse_message('{"type":"settings","triangle_budget":1e12}')
