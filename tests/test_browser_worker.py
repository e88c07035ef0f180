"""The client's decode worker (web/src/decode_worker.js) in Debian's chromium against a real server
(tests/conftest.py): frames are decoded and label groups built off the main thread, a corrupt frame
resynchronises, and a restart drops the old stream's results."""
from __future__ import annotations

import json
import time

import pytest

from conftest import browser_page
from test_browser import view_url, wait_for as _wait_for

pytestmark = pytest.mark.browser

SETTINGS = {"curvature": 20, "smoothing": 0, "edge_search": 0}

# Main-thread cost of the page's own handlers, measured from outside main.js: the time spent in every
# WebSocket 'message' handler on a binary frame (decoding, with the old client), in Worker 'message'
# handlers, and in scene.setModel (label groups built from the whole model, with the old client). Each
# received ArrayBuffer is checked after its handler: detached = transferred to the worker, not decoded here.
PROBE = """
window.__probe = { binary: [], json: [], worker: [], setModel: [], frames: 0, bytes: 0, detached: 0 };
(() => {
  const P = window.__probe;
  const wrap = (proto, pick) => {
    const d = Object.getOwnPropertyDescriptor(proto, 'onmessage');
    Object.defineProperty(proto, 'onmessage', { configurable: true, get() { return d.get.call(this); },
      set(fn) { d.set.call(this, (ev) => { const bin = ev.data instanceof ArrayBuffer;
        if (bin) { P.frames++; P.bytes += ev.data.byteLength; }
        const t = performance.now(); try { return fn.call(this, ev); }
        finally { pick(ev).push(performance.now() - t); if (bin && ev.data.byteLength === 0) P.detached++; } }); } });
  };
  wrap(WebSocket.prototype, (ev) => (typeof ev.data === 'string' ? P.json : P.binary));
  wrap(Worker.prototype, () => P.worker);
  // every worker message of an older stream than the page's current one: the page state before and after it
  const d = Object.getOwnPropertyDescriptor(Worker.prototype, 'onmessage');
  P.stale = [];
  Object.defineProperty(Worker.prototype, 'onmessage', { configurable: true, get() { return d.get.call(this); },
    set(fn) { d.set.call(this, (ev) => { const b = window.basinviz;
      if (!b || !b.worker || ev.data.stream === b.worker().stream) return fn.call(this, ev);
      const snap = () => { const s = b.stats(), w = b.worker(); return [s.triangles, s.drawn, w.changesSeq, w.builtSeq, w.pending, w.inFlight]; };
      const before = snap(); try { return fn.call(this, ev); } finally { P.stale.push([ev.data.type, before, snap()]); } }); } });
  const hook = setInterval(() => {
    const s = window.basinviz && window.basinviz.scene;
    if (!s) return;
    clearInterval(hook);
    const f = s.setModel.bind(s);
    s.setModel = (m) => { const t = performance.now(); f(m); P.setModel.push([performance.now() - t,
      m.generation === undefined ? null : m.generation, window.basinviz.stats().generation, s.triangles]); };
  }, 1);
})();
"""


@pytest.fixture
def page(browser, server, bundle):  # bundle: main and worker (conftest)
    with browser_page(browser, width=800, height=500, init_script=PROBE) as pg:
        yield pg


def wait_for(pg, cond, timeout=90.0, what="condition"):
    return _wait_for(pg, cond, timeout=timeout, what=what)


class Relay:
    """The page's WebSocket through Playwright (route_web_socket): forwards every message both ways,
    records the server's JSON messages and the client's, and can corrupt one binary frame."""

    def __init__(self, pg, *, corrupt_changes: int | None = None):
        self.server_json, self.client_json, self.binary = [], [], 0
        self.changes = 0
        self.corrupt_changes = corrupt_changes
        self.corrupted = False
        pg.route_web_socket("**/ws*", self._route)

    def _route(self, ws):
        srv = ws.connect_to_server()

        def from_server(m):
            if isinstance(m, str):
                self.server_json.append(json.loads(m))
            else:
                self.binary += 1
                if m[3] == 3:  # a changes message (docs/FORMAT.md §1)
                    self.changes += 1
                    if self.changes == self.corrupt_changes and not self.corrupted:
                        b = bytearray(m)
                        b[len(b) // 2] ^= 0x5A  # one byte of the body: the CRC no longer matches
                        m, self.corrupted = bytes(b), True
            ws.send(m)

        def from_client(m):
            if isinstance(m, str):
                self.client_json.append(json.loads(m))
            srv.send(m)

        srv.on_message(from_server)
        ws.on_message(from_client)

    def last_progress(self, generation):
        ps = [m for m in self.server_json if m["type"] == "progress" and m.get("generation") == generation]
        return ps[-1] if ps else None


def probe(pg):
    return pg.evaluate("window.__probe")


def worker_of(pg):
    ws = [w for w in pg.workers if w.url.endswith("/decode_worker.js")]
    assert len(ws) == 1, [w.url for w in pg.workers]
    return ws[0]


def test_frames_are_decoded_in_the_worker_not_on_the_main_thread(page, server):
    page.goto(view_url(server, settings={"max_level": 5, **SETTINGS}))
    s = wait_for(page, lambda s: s["done"], what="a level-5 model")
    assert s["decoder"] == "worker"
    p = probe(page)
    assert p["frames"] > 3 and p["bytes"] == s["bytesReceived"]
    # every binary frame left the main thread as a transferred buffer (detached after its handler) ...
    assert p["detached"] == p["frames"]
    # ... and the worker decoded every one of them (tables, catalog, changes) into the model that is drawn
    c = worker_of(page).evaluate("self.basinvizWorker.counters")
    assert c["frames"] == p["frames"] and c["dropped"] == 0 and c["errors"] == 0
    assert c["changes"] >= 1 and c["decodeMs"] > 0 and c["builds"] >= 1
    assert worker_of(page).evaluate("self.basinvizWorker.triangles()") == s["triangles"] == s["drawn"] > 0
    # the scene received prebuilt groups of this generation (not model arrays to split here)
    assert p["setModel"] and all(g == s["generation"] for _, g, _, _ in p["setModel"])
    assert page.errors == []


def test_main_thread_stays_free_while_a_model_streams(page, server):
    """Main-thread time in the page's binary-frame and worker-message handlers and in scene.setModel, over a
    level-7 session (cold page: the JS decoder is not compiled yet), against the decode and build work the
    worker did for the same page. Wall-clock task lengths on this shared 2-core machine are dominated by
    software WebGL and by CPU contention (a handler preempted for 50 ms under load 16), so the bounds are
    relative: the longest handler must stay under 0.25x of the worker's longest decode/build step, and
    all handlers together under 0.15x of the worker's total. The old client (decode in the WebSocket
    handler, label groups split in setModel) had its longest handler at 200-620 ms here and a handler sum
    of about 1.2x the worker's decode+build time (1.7 s at level 7): it fails both; this one measured
    0.02-0.05x and 0.02x (docs/PERFORMANCE.md, "Client main thread")."""
    page.goto(view_url(server, settings={"max_level": 7, **SETTINGS}))
    s = wait_for(page, lambda s: s["done"], timeout=120, what="a level-7 model")
    p = probe(page)
    w = page.evaluate("window.basinviz.worker()")
    c = worker_of(page).evaluate("self.basinvizWorker.counters")
    binary, worker, setm = p["binary"], p["worker"], [d for d, *_ in p["setModel"]]
    assert len(binary) == p["frames"] > 3 and setm
    longest = max(binary + worker + setm)
    total = sum(binary) + sum(worker) + sum(setm)
    work, step = c["decodeMs"] + c["buildMs"], max(w["decodeMaxMs"], w["buildMaxMs"])
    print(f"\nlevel 7: {s['triangles']} triangles, {p['frames']} frames; main thread: longest handler {longest:.1f} ms, "
          f"total {total:.1f} ms (binary {sum(binary):.1f}, worker msgs {sum(worker):.1f}, setModel {sum(setm):.1f}); "
          f"worker: decode {c['decodeMs']:.0f} ms, build {c['buildMs']:.0f} ms ({c['builds']} builds), longest step {step:.0f} ms")
    assert s["triangles"] > 30000
    assert longest < 0.25 * step, f"a main-thread handler took {longest:.1f} ms, the worker's longest step {step:.1f} ms"
    assert total < 0.15 * work, f"main thread {total:.1f} ms vs {work:.1f} ms of decode/build work in the worker"
    assert page.errors == []


def test_corrupt_frame_resyncs_and_recovers_the_full_model(page, server):
    relay = Relay(page, corrupt_changes=2)
    page.goto(view_url(server, settings={"max_level": 6, **SETTINGS}))
    s = wait_for(page, lambda s: s["done"], timeout=120, what="the model after the resync")
    assert relay.corrupted
    # the worker reported the CRC mismatch, the page asked for the whole model again, the server reset
    assert any("lost sync" in w and "CRC" in w for w in page.warnings), page.warnings
    assert [m["type"] for m in relay.client_json].count("resync") == 1
    assert any(m["type"] == "reset" for m in relay.server_json)
    w = page.evaluate("window.basinviz.worker()")
    assert w["errors"] == 1 and w["stream"] >= 3  # initial, 'started', 'reset'
    # the toast tells the user; the model is whole again: the server's triangle count, all of it drawn
    assert "lost sync" in page.locator("#toast").text_content()
    prog = relay.last_progress(s["generation"])
    assert prog and prog["done"]
    assert s["triangles"] == s["drawn"] == prog["triangles"] > 0
    c = worker_of(page).evaluate("self.basinvizWorker.counters")
    assert c["errors"] == 1
    assert page.errors == []


def test_restart_drops_the_old_streams_worker_results(page, server):
    relay = Relay(page)
    # λ = 0.46 is new to the store: every level is refined live, so the stream lasts a few seconds
    page.goto(view_url(server, mode="builtin", system="game3d", params={"lam": 0.46},
                       settings={"max_level": 6, **SETTINGS}))
    s0 = wait_for(page, lambda s: s["triangles"] > 0, what="a first surface")
    assert not s0["done"]
    g0 = s0["generation"]
    # stall the worker; once a frame of this generation is queued behind it, restart (max level 5: a new
    # generation): the old stream's frames and build answers come back only after the page has switched
    stall = 8.0
    posted0 = page.evaluate("window.basinviz.worker().posted")
    worker_of(page).evaluate(f"() => {{ setTimeout(() => {{ const t = performance.now(); while (performance.now() - t < {stall * 1000}); }}, 0); }}")
    t0 = time.time()
    page.wait_for_function(f"window.basinviz.worker().posted > {posted0}", timeout=stall * 1000 / 2, polling=50)
    page.locator("#inLevel").fill("5")  # input + change: the page sends the new settings
    page.wait_for_function(f"window.basinviz.stats().generation > {g0}", timeout=30000, polling=50)
    switched = time.time() - t0
    s = wait_for(page, lambda s: s["generation"] > g0 and s["done"], timeout=120, what="the new generation's model")
    g1 = s["generation"]
    assert [m["type"] for m in relay.client_json].count("settings") == g1 - g0 == 1
    w = page.evaluate("window.basinviz.worker()")
    assert switched < stall, f"the restart took {switched:.1f} s, longer than the worker stall"
    assert w["stale"] >= 1  # messages of the old stream came back after the restart ...
    # ... and none of them changed the page (counts shown, what is drawn or due to be built) ...
    stale = probe(page)["stale"]
    assert len(stale) == w["stale"] and all(before == after for _, before, after in stale), stale
    # ... or reached the scene: every model drawn after the restart belongs to the new generation
    calls = probe(page)["setModel"]
    after = [c for c in calls if c[2] == g1]
    assert after and all(gen == g1 for _, gen, _, _ in after), after
    prog = relay.last_progress(g1)
    assert prog and prog["done"] and prog["level"] == 5
    assert s["triangles"] == s["drawn"] == prog["triangles"] > 0
    assert page.errors == []


def test_a_worker_that_cannot_load_is_reported(page, server):
    """No worker script (e.g. the bundle was not built): the page says so (console error and toast)."""
    page.route("**/static/decode_worker.js", lambda r: r.fulfill(status=404, body="not found"))
    page.goto(view_url(server, settings={"max_level": 4, **SETTINGS}))
    page.wait_for_function("document.querySelector('#toast') && !document.querySelector('#toast').hidden", timeout=20000)
    assert "decode worker" in page.locator("#toast").text_content()
    assert any("decode worker" in e for e in page.errors), page.errors
    assert not page.evaluate("window.basinviz.stats().done")
