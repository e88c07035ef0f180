"""Issue 14 reproductions: no message stalls the server, every reply is valid, origins and hosts
are checked, idle and greedy clients are bounded, memory is budgeted (real ``basinviz serve``
subprocesses from tests/conftest.py, plus the in-process app where headers must be forged)."""
from __future__ import annotations

import contextlib
import email.message
import json
import re
import socket
import threading
import time

import httpx
import numpy as np
import pytest
from websockets.sync.client import connect

from conftest import ServerProcess
from test_server_protocol import Client, drain

IDENTITY = "x' = x\ny' = y\nz' = z"  # every point is a fixed point
START_TIMEOUT = 6.0  # --start-timeout of the hardened server


def strict_json(text: str):
    """``json.loads`` as a browser's ``JSON.parse``: NaN / Infinity are not JSON."""
    def bad(c):
        raise ValueError(f"invalid JSON constant {c}")
    return json.loads(text, parse_constant=bad)


@pytest.fixture(scope="module")
def hserver(tmp_path_factory):
    d = tmp_path_factory.mktemp("bvhard") / "data"
    d.mkdir()
    s = ServerProcess(d, extra=["--start-timeout", str(START_TIMEOUT), "--max-per-client", "3"])
    s.warm()
    yield s
    s.stop()


def health(server) -> dict:
    return httpx.get(server.url + "/api/health", timeout=10).json()


def wait_idle(server, timeout: float) -> float:
    """Seconds until the server has no session and no session thread at work (fails after ``timeout``):
    the time the first request that found it idle was sent (the shared test machine answers slowly)."""
    t0 = time.time()
    while True:
        sent = time.time()
        h = health(server)
        if h["sessions"] == 0 and h["busy"] == 0:
            return sent - t0
        assert time.time() - t0 < timeout, h
        time.sleep(0.05)


def first_surface(c: Client, timeout: float = 60.0) -> float:
    """Seconds from now until ``c`` reports triangles (its first surface)."""
    t0 = time.time()
    c.next("progress", timeout=timeout, pred=lambda m: m["triangles"] > 0)
    return time.time() - t0


def surface_bound(server, lam: float) -> float:
    """The first-surface time a poisoned server must meet: 2 s (the acceptance target on an idle
    machine) plus twice what a lone level-4 session takes right now (the test machine is shared)."""
    c = Client(server)
    try:
        c.start(level=4, params={"lam": lam})
        return 2.0 + 2.0 * first_surface(c)
    finally:
        c.close()


def errors_until(c: Client, needle: str, timeout: float) -> dict:
    return c.next("error", timeout=timeout, pred=lambda m: needle in m["message"])


# ---- 1. one message must not stall the server ------------------------------------------------

def test_subnormal_domain_is_rejected_at_the_protocol(hserver):
    c = Client(hserver)
    try:
        c.send('{"type":"start","system":"game3d","domain":[[0,0,0],[5e-324,5e-324,5e-324]]}')
        e = c.next("error", timeout=10)
        assert "start.domain" in e["message"] and "extent" in e["message"]
        c.send({"type": "ping"})
        c.next("pong", timeout=5)
        assert health(hserver)["busy"] == 0
    finally:
        c.close()
    wait_idle(hserver, 2.0)


def test_every_point_fixed_is_a_clear_error_and_other_sessions_go_on(hserver):
    bound = surface_bound(hserver, 0.455)
    a, b = Client(hserver), Client(hserver)
    try:
        a.send({"type": "start", "custom": {"equations": IDENTITY, "name": "identity"}, "settings": {"max_level": 5}})
        time.sleep(0.5)  # a is preparing its system now
        b.start(level=4, params={"lam": 0.46})  # new parameters: b seeds its own catalog meanwhile
        assert first_surface(b) < bound
        e = errors_until(a, "every point is a fixed point", timeout=120)
        assert "no attractors to separate" in e["message"]
        t0 = time.time()  # asked again: the same answer at once, never a second seeding loop
        a.send({"type": "start", "custom": {"equations": IDENTITY, "name": "identity"}})
        errors_until(a, "every point is a fixed point", timeout=5)
        assert time.time() - t0 < 2.0
    finally:
        a.close()
        b.close()
    wait_idle(hserver, 2.0)


def test_a_client_leaving_during_a_poison_start_frees_its_slot_and_cpu_within_a_second(hserver):
    c = Client(hserver)
    # a system never compiled before (its kernels compile in a child process), then every point fixed
    eq = f"x' = x + 0*{time.time_ns() % 10**9}*y\ny' = y\nz' = z"
    c.send({"type": "start", "custom": {"equations": eq, "name": "fresh"}, "settings": {"max_level": 5}})
    time.sleep(1.5)
    assert health(hserver)["busy"] == 1  # it is at work
    c.close()
    assert wait_idle(hserver, 1.5) < 1.0


def test_compiling_a_new_custom_system_does_not_delay_other_sessions(hserver):
    """Issue 14 #2: a system never compiled before used to compile under the global seed lock
    (another session's first surface 0.4 s → 5.3 s); now it compiles in a child process while the
    other sessions go on."""
    bound = surface_bound(hserver, 0.475)
    a, b = Client(hserver), Client(hserver)
    try:
        k = time.time_ns() % 10**9  # a source no kernel cache holds yet
        eq = (f"x' = 0.5*x + y**2 - 0.3 + {k}e-18\ny' = 0.5*y + z**2 - 0.3\nz' = 0.5*z + x**2 - 0.3")
        a.send({"type": "start", "custom": {"equations": eq, "name": "fresh"}, "settings": {"max_level": 4}})
        t0 = time.time()
        while health(hserver)["busy"] == 0:  # a is compiling now
            assert time.time() - t0 < 30
            time.sleep(0.05)
        b.start(level=4, params={"lam": 0.48})
        assert first_surface(b) < bound
        assert all(m["type"] != "started" for m in drain(a, 0.2)), "the compilation ended before b's surface"
    finally:
        a.close()
        b.close()
    wait_idle(hserver, 2.0)


def test_the_kernel_cache_is_a_bounded_lru_set_by_the_server_limits(tmp_path):
    """Every distinct custom system used to stay loaded for the life of the process (≈ 0.4 MB
    each): loaded modules are a bounded LRU (``Limits.kernel_modules``), evicted ones leave
    ``sys.modules`` and are freed, and a system used again after its eviction still works."""
    import gc
    import sys
    import weakref

    from basinviz import systems
    from basinviz.server import Limits, create_app
    from basinviz.systems import codegen

    old = systems.module_cache_size()
    try:
        create_app(data_dir=tmp_path, limits=Limits(kernel_modules=3))
        assert systems.module_cache_size() == 3
        specs = [systems.system_from_expressions(f"x' = 0.5*x + {k + 1}e-9\ny' = 0.5*y\nz' = 0.5*z",
                                                 name=f"lru{k}") for k in range(5)]
        srcs = [systems.module_source(sp) for sp in specs]
        mods = [systems.load_module(srcs[0], tag="lru"), systems.load_module(srcs[1], tag="lru"),
                systems.load_module(srcs[2], tag="lru")]
        names = [m.__name__ for m in mods]
        assert systems.load_module(srcs[0], tag="lru") is mods[0]  # a hit: now the most recently used
        systems.load_module(srcs[3], tag="lru")  # evicts srcs[1], the least recently used
        assert systems.loaded_modules() == 3
        assert names[1] not in sys.modules and names[0] in sys.modules and names[2] in sys.modules
        systems.load_module(srcs[4], tag="lru")  # evicts srcs[2]
        assert names[2] not in sys.modules and names[0] in sys.modules
        gone = weakref.ref(mods[1])
        del mods
        gc.collect()
        assert gone() is None, "an evicted module is still referenced"
        # used again after eviction: loaded anew (from the disk cache), same results
        pts = np.array([[0.2, -0.4, 0.8]])
        np.testing.assert_allclose(systems.evaluate_rhs(specs[1], pts), [[0.1 + 2e-9, -0.2, 0.4]])
        assert systems.loaded_modules() == 3
        with pytest.raises(ValueError, match="at least 1"):
            systems.set_module_cache_size(0)
    finally:
        codegen.set_module_cache_size(None)
        assert systems.module_cache_size() == old


def test_long_picks_are_cancellable_and_do_not_starve_other_sessions(hserver):
    bound = surface_bound(hserver, 0.465)
    a = Client(hserver)
    a.start(level=3, system="lorenz84")
    b = Client(hserver)
    try:
        for _ in range(2):
            a.send({"type": "pick", "point": [0.1, 0.2, 0.3], "steps": 20000})
        b.start(level=4, params={"lam": 0.47})
        assert first_surface(b) < bound
        o = a.next("orbit", timeout=30)
        assert len(o["points"]) == 20001 and o["label"] >= -2
        a.send({"type": "pick", "point": [0.1, 0.2, 0.3], "steps": 20000})
    finally:
        a.close()
        b.close()
    assert wait_idle(hserver, 1.5) < 1.0


# ---- 4, 5. every reply valid JSON; start.view validated ------------------------------------

def test_picks_at_non_finite_or_huge_points_get_valid_json(hserver):
    c = Client(hserver)
    try:
        c.start(level=3)
        texts = []
        for raw in ('{"type":"pick","point":[NaN,NaN,NaN]}', '{"type":"pick","point":[1e308,1e308,1e308]}',
                    '{"type":"pick","point":[1e11,1e11,1e11],"steps":5}'):
            c.send(raw)
            t0 = time.time()
            while time.time() - t0 < 30:
                m = c.ws.recv(timeout=30)
                if isinstance(m, str):
                    texts.append(m)
                    if '"type":"orbit"' in m or '"type":"error"' in m:
                        break
        replies = [strict_json(t) for t in texts]  # raises on NaN / Infinity
        kinds = [r["type"] for r in replies if r["type"] in ("orbit", "error")]
        assert kinds == ["error", "error", "orbit"], kinds
        errs = [r["message"] for r in replies if r["type"] == "error"]
        assert "finite" in errs[0] and "within" in errs[1]
    finally:
        c.close()


def test_start_view_is_validated(hserver):
    c = Client(hserver)
    try:
        c.send('{"type":"start","system":"game3d","settings":{"max_level":3},"view":[NaN,NaN,NaN]}')
        assert "start.view" in c.next("error", timeout=10)["message"]
        c.send('{"type":"start","system":"game3d","settings":{"max_level":3},"view":[0,0,0]}')
        assert "non-zero" in c.next("error", timeout=10)["message"]
        c.send('{"type":"settings","max_level":"9"}')  # strict: a string is not a number
        assert "settings.max_level" in c.next("error", timeout=10)["message"]
        c.send('{"type":"pick","point":[true,0,0]}')
        assert "pick.point" in c.next("error", timeout=10)["message"]
        st = c.start(level=3, view=[0, 0, 1])
        assert st["generation"] == 1
        done = c.run_to_done(timeout=60)
        assert done["triangles"] > 0
    finally:
        c.close()


# ---- 6, 7. header decoding, Origin and Host --------------------------------------------------

def raw_status(port: int, head: bytes) -> int:
    """Status code of one raw HTTP/1.1 request (headers sent byte for byte, as no client library would)."""
    with socket.create_connection(("127.0.0.1", port), timeout=30) as sock:
        sock.sendall(head + b"\r\n")
        reply = b""
        while b"\r\n" not in reply:
            chunk = sock.recv(4096)
            if not chunk:
                break
            reply += chunk
    return int(reply.split(b" ", 2)[1])


class TokenServer(ServerProcess):
    """``basinviz serve --token sekrit`` (readiness probed with the token)."""

    def __init__(self, data_dir):
        super().__init__(data_dir, extra=["--token", "sekrit"])

    def wait_ready(self, timeout: float = 180.0) -> None:
        t0 = time.time()
        while time.time() - t0 < timeout:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited early: {self.read_log()}")
            try:
                if httpx.get(self.url + "/api/health", headers={"authorization": "Bearer sekrit"},
                             timeout=1.0).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        raise RuntimeError(f"server did not come up: {self.read_log()}")


def test_token_gate_answers_non_utf8_headers_without_a_500(tmp_path):
    d = tmp_path / "data"
    d.mkdir()
    s = TokenServer(d)
    try:
        host = f"Host: 127.0.0.1:{s.port}\r\n".encode()
        junk = b"X-Junk: \xff\xfe\x80 caf\xe9\r\nUser-Agent: \xc3\x28\r\n"
        assert raw_status(s.port, b"GET /api/health HTTP/1.1\r\n" + host + junk) == 401
        assert raw_status(s.port, b"GET /api/health HTTP/1.1\r\n" + host + junk
                          + b"Authorization: Bearer sekrit\r\n") == 200
        assert raw_status(s.port, b"GET /api/health?token=\xff HTTP/1.1\r\n" + host) in (400, 401)
    finally:
        s.stop()


def test_cross_origin_websockets_and_foreign_hosts_are_refused(hserver):
    from websockets.exceptions import InvalidStatus

    ws_url = hserver.url.replace("http", "ws") + "/ws"
    with pytest.raises(InvalidStatus) as e:
        with connect(ws_url, origin="http://evil.example", open_timeout=10) as ws:
            ws.recv(timeout=5)
    assert e.value.response.status_code == 403
    with connect(ws_url, origin=hserver.url, open_timeout=10) as ws:  # the page's own origin
        assert json.loads(ws.recv(timeout=10))["type"] == "hello"
    r = httpx.get(hserver.url + "/api/health", headers={"host": f"evil.example:{hserver.port}"})
    assert r.status_code == 421 and "host not allowed" in r.json()["error"]
    assert httpx.get(f"http://localhost:{hserver.port}/api/health").status_code == 200


def test_allow_origin_adds_an_origin_and_the_token_is_still_required(tmp_path):
    from fastapi.testclient import TestClient
    from starlette.websockets import WebSocketDisconnect

    from basinviz.server import create_app

    app = create_app(data_dir=tmp_path, token="sekrit", allow_origins=["https://lab.example"],
                     hosts=frozenset({"testserver"}))
    with TestClient(app) as tc:
        with tc.websocket_connect("/ws?token=sekrit", headers={"origin": "https://lab.example"}) as ws:
            assert ws.receive_json()["type"] == "hello"
        for origin, token in (("http://evil.example", "sekrit"), ("https://lab.example", "wrong")):
            with pytest.raises(WebSocketDisconnect) as e:
                with tc.websocket_connect(f"/ws?token={token}", headers={"origin": origin}) as ws:
                    ws.receive_json()
            assert e.value.code == 1008
        assert tc.get("/api/health", headers={"host": "evil.example", "authorization": "Bearer sekrit"}).status_code == 421


# ---- 8. Content-Disposition ----------------------------------------------------------------

def disposition_names(value: str) -> tuple[str, str]:
    """(``filename`` fallback, decoded ``filename*``) of a Content-Disposition value (RFC 6266 / 8187)."""
    from urllib.parse import unquote

    m = email.message.Message()
    m["content-disposition"] = value
    star = re.search(r"filename\*=UTF-8''([^;\s]+)", value)
    return m.get_param("filename", header="content-disposition"), unquote(star.group(1)) if star else None


def test_content_disposition_is_rfc6266_for_any_name():
    from basinviz.server.security import content_disposition

    for name, fallback in (("snow☃man.glb", "snow_man.glb"), ('a"b.glb', "a_b.glb"), ("cr\r\nlf.ply", "cr__lf.ply"),
                           ("plain.glb", "plain.glb")):
        value = content_disposition(name)
        assert value.isascii() and "\r" not in value and "\n" not in value and value.startswith("attachment;")
        assert disposition_names(value) == (fallback, name)


def test_export_of_a_custom_system_with_a_unicode_name(hserver):
    c = Client(hserver)
    try:
        eq = "x' = 0.5*x\ny' = 0.5*y\nz' = 0.5*z"
        c.send({"type": "start", "custom": {"equations": eq, "name": "a\r\nb"}})
        assert "control character" in c.next("error", timeout=10)["message"]
        c.start(level=3, system=None, custom={"equations": eq, "name": "snow☃man"})
        c.run_to_done(timeout=180)
        r = httpx.get(f"{hserver.url}/api/session/{c.sid}/model.glb", timeout=60)
        assert r.status_code == 200 and r.content[:4] == b"glTF"
        assert disposition_names(r.headers["content-disposition"]) == ("snow_man.glb", "snow☃man.glb")
    finally:
        c.close()


# ---- 9. idle sessions, per-client limit ----------------------------------------------------

def test_idle_sessions_time_out_and_one_client_cannot_take_every_slot(hserver):
    wait_idle(hserver, 5.0)
    url = hserver.url.replace("http", "ws") + "/ws"
    with contextlib.ExitStack() as stack:
        idle = [stack.enter_context(connect(url, open_timeout=10)) for _ in range(3)]
        for ws in idle:
            assert json.loads(ws.recv(timeout=10))["type"] == "hello"
        with connect(url, open_timeout=10) as fourth:
            m = json.loads(fourth.recv(timeout=10))
            assert m["type"] == "error" and m["fatal"] and "per-client limit is 3" in m["message"]
        t0 = time.time()
        for ws in idle:  # never sent 'start': told why, then closed
            m = json.loads(ws.recv(timeout=START_TIMEOUT + 10))
            assert m["type"] == "error" and "no 'start' message" in m["message"]
        assert time.time() - t0 < START_TIMEOUT + 5
        wait_idle(hserver, 2.0)
        c = Client(hserver)  # the slots are free again
        c.close()


# ---- 10. memory ------------------------------------------------------------------------------

def test_session_memory_budget_stops_refinement_with_a_clear_error(tmp_path):
    from fastapi.testclient import TestClient

    from basinviz.server import Limits, create_app

    app = create_app(data_dir=tmp_path, limits=Limits(session_memory_mb=4))
    with TestClient(app) as tc, tc.websocket_connect("/ws") as ws:
        assert ws.receive_json()["type"] == "hello"
        ws.send_text(json.dumps({"type": "start", "system": "game3d", "settings": {"max_level": 8}}))
        t0 = time.time()
        err = None
        while err is None and time.time() - t0 < 120:
            m = ws.receive()
            if m.get("text"):
                d = json.loads(m["text"])
                assert not (d["type"] == "progress" and d["done"]), "finished without reaching the budget"
                if d["type"] == "error":
                    err = d
        assert err is not None and "session memory budget" in err["message"] and "4 MB" in err["message"]
        sess = next(iter(app.state.sessions.values()))
        steps = sess.steps
        time.sleep(1.0)
        assert sess.steps == steps and sess.paused  # refinement stopped


def test_the_server_memory_ceiling_stops_the_largest_refining_session(tmp_path):
    """Past ``Limits.memory_ceiling_mb`` of resident memory (here 1 MB: always) the session that
    holds the most stops refining with an error naming the ceiling; its model stays and it still
    answers; the next session is stopped the same way."""
    from fastapi.testclient import TestClient

    from basinviz.server import Limits, create_app

    app = create_app(data_dir=tmp_path, limits=Limits(memory_ceiling_mb=1))
    with TestClient(app) as tc:
        for lam in (0.5, 0.51):
            with tc.websocket_connect("/ws") as ws:
                assert ws.receive_json()["type"] == "hello"
                ws.send_text(json.dumps({"type": "start", "system": "game3d", "params": {"lam": lam},
                                         "settings": {"max_level": 7}}))
                t0, err, tri = time.time(), None, 0
                while err is None and time.time() - t0 < 120:
                    m = ws.receive()
                    if m.get("text"):
                        d = json.loads(m["text"])
                        assert not (d["type"] == "progress" and d["done"]), "finished past the ceiling"
                        if d["type"] == "error":
                            err = d
                        elif d["type"] == "progress":
                            tri = d["triangles"]
                assert err is not None and err["limit"] == "memory_ceiling_mb", err
                assert "server memory ceiling reached" in err["message"] and "of 1 MB" in err["message"]
                sess = next(s for s in app.state.sessions.values() if not s.closed)
                steps = sess.steps
                time.sleep(1.0)
                assert sess.steps == steps and sess.paused
                ws.send_text('{"type":"ping"}')
                while json.loads(ws.receive().get("text") or "{}").get("type") != "pong":
                    pass


def test_the_server_tunes_malloc_unless_the_environment_does(tmp_path):
    """``basinviz serve`` fixes glibc's mmap threshold and bounds its arenas (memory.tune_malloc:
    measured in docs/PERFORMANCE.md "Server memory"); a setting in the environment wins."""
    import subprocess
    import sys

    code = "from basinviz.server.memory import tune_malloc; import json; print(json.dumps(tune_malloc()))"
    run = lambda env: json.loads(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                                                text=True, check=True).stdout)
    import os

    base = {k: v for k, v in os.environ.items() if not k.startswith("MALLOC_")}
    assert run(base) == {"MALLOC_MMAP_THRESHOLD_": 1 << 20, "MALLOC_ARENA_MAX": 2}
    assert run({**base, "MALLOC_ARENA_MAX": "4"}) == {"MALLOC_MMAP_THRESHOLD_": 1 << 20}


@contextlib.contextmanager
def small_buffer_server(app):
    """uvicorn serving ``app`` in a thread on a loopback socket whose connections have a 4 KiB send
    buffer (accepted sockets inherit it), so a client that stops reading blocks the server's sends
    after a few tens of KiB instead of the megabytes loopback buffers hold."""
    import uvicorn

    sock = socket.socket()
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, 4096)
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


def test_a_client_that_stops_reading_pauses_refinement(tmp_path):
    """A client that stops reading (tiny socket buffers, never read) blocks the server's sends: while
    a send is blocked refinement pauses — no step runs, the session's memory stays as it is — and the
    session still ends when the client goes. The cutting-plane preview it asked for (≈ 170 kB of JSON)
    fills the buffers at once, whatever the machine's load."""
    from basinviz.server import create_app

    app = create_app(data_dir=tmp_path)
    with small_buffer_server(app) as port:
        sock = socket.socket()
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # a tiny window, and never read
        sock.connect(("127.0.0.1", port))
        with connect(f"ws://127.0.0.1:{port}/ws", sock=sock, max_queue=1, open_timeout=20, ping_interval=None) as ws:
            ws.send(json.dumps({"type": "start", "system": "game3d", "settings": {"max_level": 10}}))
            t0 = time.time()
            while time.time() - t0 < 120 and not app.state.sessions:
                time.sleep(0.05)
            sess = next(iter(app.state.sessions.values()))
            while time.time() - t0 < 120 and sess.steps < 1:
                time.sleep(0.1)
            assert sess.steps >= 1, "no refinement step within 120 s"
            ws.send(json.dumps({"type": "slice_preview", "axis": 2, "at": 0.5, "res": 512}))
            while time.time() - t0 < 180 and not sess.client_stalled:
                assert not sess.engine.stats().done, "finished before the client's buffers filled"
                time.sleep(0.1)
            assert sess.client_stalled
            while time.time() - t0 < 240 and sess.busy:  # the step in flight ends
                time.sleep(0.1)
            steps, held = sess.steps, sess.session_nbytes()
            time.sleep(3.0)  # paused: no step, no thread at work, nothing piling up
            assert sess.client_stalled and sess.steps == steps and not sess.busy
            assert sess.session_nbytes() == held
            assert not sess.engine.stats().done
        t1 = time.time()
        while app.state.sessions and time.time() - t1 < 5:
            time.sleep(0.05)
        assert not app.state.sessions


def test_sigterm_stops_the_server_within_5_s_even_during_a_poison_start(tmp_path):
    import signal

    d = tmp_path / "data"
    d.mkdir()
    s = ServerProcess(d)
    c = Client(s)
    c.send({"type": "start", "custom": {"equations": IDENTITY, "name": "identity"}})
    t0 = time.time()
    while health(s)["busy"] == 0:  # the poison is being worked on
        assert time.time() - t0 < 60
        time.sleep(0.1)
    time.sleep(1.0)
    t0 = time.time()
    s.proc.send_signal(signal.SIGTERM)
    try:
        s.proc.wait(10)
    except Exception:
        pass
    stopped = time.time() - t0
    c.close()
    s.stop()
    assert stopped < 5.0


# ---- 11. expressions: flat sums -------------------------------------------------------------

def test_long_flat_sums_and_products_are_accepted_deep_nesting_is_not():
    import numpy as np

    from basinviz.systems import ExpressionError, evaluate_rhs, system_from_expressions

    terms = " + ".join(f"{(i % 5) + 1}*x" for i in range(300)) + " - 2*y"
    prod = " * ".join(["(1 + 0.001*z)"] * 120)
    spec = system_from_expressions(f"x' = {terms}\ny' = {prod}\nz' = x / y / 2 / 3", name="flat")
    pts = np.array([[0.5, 0.25, 0.1], [-1.0, 2.0, 0.3]])
    out = evaluate_rhs(spec, pts)
    x, y, z = pts.T
    np.testing.assert_allclose(out[:, 0], sum((i % 5) + 1 for i in range(300)) * x - 2 * y, rtol=1e-12)
    np.testing.assert_allclose(out[:, 1], (1 + 0.001 * z) ** 120, rtol=1e-12)
    np.testing.assert_allclose(out[:, 2], x / y / 6, rtol=1e-12)
    with pytest.raises(ExpressionError, match="nested too deeply"):
        system_from_expressions("x' = " + "1 + (" * 120 + "x" + ")" * 120 + "\ny' = y\nz' = z")


# ---- in the browser: a degenerate custom system is reported where the user started it --------

@pytest.mark.browser
def test_browser_shows_why_a_degenerate_custom_system_cannot_start(browser, server, bundle, tmp_path):
    from conftest import browser_page
    from test_browser import view_url, wait_for

    with browser_page(browser, width=1280, height=800) as page:
        page.goto(view_url(server, settings={"max_level": 4, "curvature": 20, "smoothing": 0, "edge_search": 0}))
        wait_for(page, lambda s: s["triangles"] > 0, what="a surface")
        page.click("#tabCustom")
        page.fill("#customEq", IDENTITY)
        page.click("#btnStart")
        err = page.locator("#startErr")
        err.wait_for(state="visible", timeout=120000)
        page.wait_for_function("document.querySelector('#startErr').textContent.includes('fixed point')",
                               timeout=120000)
        assert "every point is a fixed point: no attractors to separate" in err.inner_text()
        page.screenshot(path=str(tmp_path / "degenerate.png"))
        # the running model is untouched and the page keeps working: a valid system starts
        page.fill("#customEq", "x' = 0.5*x + y**2 - 0.3\ny' = 0.5*y + z**2 - 0.3\nz' = 0.5*z + x**2 - 0.3")
        page.click("#btnStart")
        wait_for(page, lambda s: s["generation"] >= 2 and s["triangles"] > 0, timeout=240,
                 what="the custom system's surface")
        assert page.errors == []


def test_progress_keeps_coming_during_long_steps(hserver):
    """Lorenz84 steps take seconds (flows: every classified point is integrated): progress messages
    arrive about every second meanwhile (at most 8 s apart on the shared test machine), with a growing classification count."""
    c = Client(hserver)
    try:
        c.start(level=6, system="lorenz84")
        t0 = time.time()
        times, counts = [], []
        while time.time() - t0 < 30:
            m = c.recv(timeout=30)
            if m["type"] == "progress":
                times.append(time.time())
                counts.append(m["new_classified"])
                if m["done"]:
                    break
        gaps = np.diff(times)
        # the bug was 30-40 s of silence; a single kernel call of the largest pass (or the
        # final frame) can still hold the interpreter for a few seconds on the shared 2-core machine
        assert len(times) >= 5 and gaps.max() < 8.0, gaps
        assert counts[-1] > counts[0]
    finally:
        c.close()
