"""Acknowledgement-based flow control (server/flow.py, docs/PROTOCOL.md "Flow control"): a client that
stops acknowledging the frames it applied pauses refinement — no step, no CPU, a bounded window — until
it acknowledges again; one that never acknowledges again is disconnected after ``stall_seconds``; a
client that never acks at all is not windowed. In-process app (the test reads the session's state)."""
from __future__ import annotations

import contextlib
import json
import threading
import time

import pytest
from websockets.sync.client import connect

from basinviz.server import create_app
from basinviz.server.flow import AckWindow
from basinviz.server.limits import Limits

WINDOW = 2  # frames an acking client may have unacknowledged


@contextlib.contextmanager
def serving(app):
    """uvicorn serving ``app`` in a thread on a free loopback port."""
    import socket

    import uvicorn

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning", ws_ping_interval=None))
    t = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    t.start()
    while not server.started:
        time.sleep(0.05)
    try:
        yield sock.getsockname()[1]
    finally:
        server.should_exit = True
        t.join(10)


class Acker:
    """A scripted client that counts the binary frames of its current stream and acknowledges them
    (as applied) while ``acking`` is set."""

    def __init__(self, port: int):
        self._cm = connect(f"ws://127.0.0.1:{port}/ws", max_size=None, open_timeout=20, ping_interval=None)
        self.ws = self._cm.__enter__()
        self.generation = self.stream = self.frames = self.acked = 0
        self.acking = True
        self.json: list[dict] = []
        self.closed = None

    def start(self, **settings):
        self.ws.send(json.dumps({"type": "start", "system": "game3d", "settings": settings}))

    def ack(self):
        self.ws.send(json.dumps({"type": "ack", "generation": self.generation, "stream": self.stream,
                                 "frames": self.frames}))
        self.acked = self.frames

    def pump(self, seconds: float) -> None:
        """Read (and acknowledge, while acking) for ``seconds``."""
        end = time.time() + seconds
        while (left := end - time.time()) > 0 and self.closed is None:
            try:
                m = self.ws.recv(timeout=min(left, 0.2))
            except TimeoutError:
                continue
            except Exception as e:  # noqa: BLE001 - the server closed the connection
                self.closed = e
                return
            if isinstance(m, bytes):
                self.frames += 1
                if self.acking:
                    self.ack()
                continue
            d = json.loads(m)
            self.json.append(d)
            if d["type"] in ("started", "reset"):
                self.generation, self.stream, self.frames, self.acked = d["generation"], d["stream"], 0, 0

    def until(self, cond, timeout: float, what: str) -> None:
        end = time.time() + timeout
        while not cond():
            assert time.time() < end, f"timed out waiting for {what}; frames {self.frames}, last {self.json[-3:]}"
            self.pump(0.1)

    def close(self):
        with contextlib.suppress(Exception):
            self._cm.__exit__(None, None, None)


def the_session(app, timeout=60.0):
    t0 = time.time()
    while not app.state.sessions:
        assert time.time() - t0 < timeout, "no session"
        time.sleep(0.05)
    return next(iter(app.state.sessions.values()))


def test_window_bookkeeping():
    w = AckWindow(frames=2, nbytes=1000)
    w.sent(10)
    w.sent(10)
    w.sent(10)
    assert not w.full  # no ack yet: an older client, not windowed
    w.ack(0, 1)
    assert w.active and w.in_flight_frames == 2 and w.in_flight_bytes == 20 and w.full
    assert w.ack(0, 3) and not w.full and w.in_flight_bytes == 0
    assert not w.ack(0, 2)  # an older count moves nothing
    assert not w.ack(7, 1)  # another stream's ack is ignored
    with pytest.raises(ValueError, match="exceeds the 3 frames sent"):
        w.ack(0, 4)
    w.sent(5000)  # one frame larger than the byte bound goes when nothing is in flight …
    assert w.full  # … and fills the window
    w.new_stream(1)
    assert w.active and not w.full and w.in_flight_frames == 0


def test_a_client_that_stops_acking_pauses_refinement_until_it_acks(tmp_path):
    app = create_app(data_dir=tmp_path, limits=Limits(ack_window_frames=WINDOW, ack_window_mb=64.0))
    with serving(app) as port:
        c = Acker(port)
        try:
            c.pump(0.5)
            c.start(max_level=10)
            sess = the_session(app)
            # acknowledge the first frames (the window now applies), then stop
            c.until(lambda: c.acked >= 3, 180, "three frames")
            c.acking = False
            c.until(lambda: sess.window.full, 180, "the window to fill")
            assert not sess.engine.stats().done, "finished before the window filled"
            c.until(lambda: not sess.busy, 120, "the step in flight to end")
            steps, frames, level = sess.steps, c.frames, sess.engine.stats().level
            cpu0, t0 = time.process_time(), time.time()
            c.pump(3.0)  # the client keeps reading, it only does not acknowledge
            cpu = (time.process_time() - cpu0) / (time.time() - t0)
            # paused: no step, no thread at work, nothing more sent than the window allows
            assert sess.steps == steps and not sess.busy and sess.engine.stats().level == level
            assert c.frames == frames and c.frames - c.acked <= WINDOW
            assert sess.window.in_flight_frames <= WINDOW
            assert cpu < 0.15, f"{cpu:.0%} CPU while the window is full"
            assert sess.session_nbytes() > 0 and not sess.engine.stats().done
            # a change set made outside refinement (smoothing applied in place: a remesh) waits for the window too
            c.ws.send(json.dumps({"type": "settings", "smoothing": 0.5}))
            c.until(lambda: any(m["type"] == "state" and m.get("settings", {}).get("smoothing") == 0.5 for m in c.json),
                    120, "the remesh")
            c.pump(1.0)
            assert c.frames == frames and sess.pending and sess.steps == steps
            # acknowledging resumes refinement and sending at once
            c.ack()
            c.until(lambda: sess.steps > steps and c.frames > frames, 120, "refinement to resume")
            c.acking = True
            c.until(lambda: any(m["type"] == "progress" and m.get("level", 0) > level for m in c.json),
                    240, "a deeper level")
        finally:
            c.close()


def test_a_client_that_never_acks_again_is_disconnected_after_stall_seconds(tmp_path):
    app = create_app(data_dir=tmp_path, limits=Limits(ack_window_frames=WINDOW, stall_seconds=3.0))
    with serving(app) as port:
        c = Acker(port)
        try:
            c.pump(0.5)
            c.start(max_level=10)
            sess = the_session(app)
            c.until(lambda: c.acked >= 1, 180, "a first frame")
            c.acking = False
            c.until(lambda: sess.window.full, 180, "the window to fill")
            c.until(lambda: c.closed is not None, 30, "the server to close the connection")
            err = [m for m in c.json if m["type"] == "error"]
            assert err and err[-1]["limit"] == "stall_seconds" and err[-1]["fatal"], err
            assert "acknowledged no geometry frame" in err[-1]["message"]
            t0 = time.time()
            while app.state.sessions:
                assert time.time() - t0 < 5
                time.sleep(0.05)
            assert sess.closed
        finally:
            c.close()


def test_a_client_that_never_acks_is_not_windowed_and_a_bad_ack_is_refused(tmp_path):
    app = create_app(data_dir=tmp_path, limits=Limits(ack_window_frames=1))
    with serving(app) as port:
        c = Acker(port)
        try:
            c.acking = False
            c.pump(0.5)
            c.start(max_level=6)
            sess = the_session(app)
            c.until(lambda: any(m["type"] == "progress" and m["done"] for m in c.json), 240, "done")
            assert c.frames > 2 and not sess.window.active  # older clients: TCP alone throttles them
            c.ws.send(json.dumps({"type": "ack", "generation": c.generation, "stream": c.stream,
                                  "frames": c.frames + 5}))
            c.ws.send(json.dumps({"type": "ack", "generation": c.generation, "stream": c.stream, "frames": "3"}))
            c.until(lambda: sum(m["type"] == "error" for m in c.json) >= 2, 30, "two errors")
            errs = [m["message"] for m in c.json if m["type"] == "error"]
            assert f"ack.frames {c.frames + 5} exceeds the {c.frames} frames sent" in errs[0]
            assert "frames" in errs[1] and "integer" in errs[1]
        finally:
            c.close()
