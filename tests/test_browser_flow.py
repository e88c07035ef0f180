"""Flow control with the bundled client (docs/PROTOCOL.md "Flow control"): the page acknowledges every
frame its decode worker applied; while the worker is stalled the server's window fills and refinement
pauses, and the page still ends with the whole model once the worker runs again."""
from __future__ import annotations

import time

import httpx
import pytest

from conftest import ServerProcess, browser_page
from test_browser import view_url
from test_browser_worker import Relay, worker_of
from test_browser_worker import wait_for

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def server1(tmp_path_factory):
    """A server whose window is one frame: any frame the page has not applied yet fills it."""
    d = tmp_path_factory.mktemp("bvflow") / "data"
    d.mkdir()
    s = ServerProcess(d, extra=["--ack-window", "1"])
    s.warm()
    yield s
    s.stop()


@pytest.fixture
def page(browser, server1, bundle):
    with browser_page(browser, width=800, height=500) as pg:
        yield pg


def health(server) -> dict:
    return httpx.get(server.url + "/api/health", timeout=10).json()


def test_a_stalled_decode_worker_pauses_refinement_and_the_page_catches_up(page, server1):
    relay = Relay(page)
    # λ = 0.455 is new to the store: every level is refined live
    page.goto(view_url(server1, mode="builtin", system="game3d", params={"lam": 0.455},
                       settings={"max_level": 7, "curvature": 20, "smoothing": 0, "edge_search": 0}))
    s0 = wait_for(page, lambda s: s["triangles"] > 0, what="a first surface")
    assert not s0["done"]
    assert health(server1)["acking"] == 1  # the page acknowledged its first frames
    stall = 12.0
    worker_of(page).evaluate(f"() => {{ setTimeout(() => {{ const t = performance.now(); "
                             f"while (performance.now() - t < {stall * 1000}); }}, 0); }}")
    t0 = time.time()
    # the window fills (a frame not acknowledged) and the step in flight ends, no other starts; frames
    # the worker applied just before its stall began may still be acknowledged on the way (one more
    # frame then goes and fills the window again), so the state must hold for a second
    since, seen = None, None
    while True:
        h = health(server1)
        quiet = h["window_full"] == 1 and not h["busy"] and relay.binary == seen
        seen = relay.binary
        since = (since or time.time()) if quiet else None
        if since is not None and time.time() - since >= 1.0:
            break
        assert time.time() - t0 < stall - 4, h
        page.wait_for_timeout(100)
    frames = relay.binary
    page.wait_for_timeout(2000)
    h = health(server1)
    assert h["window_full"] == 1 and h["busy"] == 0 and relay.binary == frames, h
    assert time.time() - t0 < stall  # all of this while the worker was stalled
    done = wait_for(page, lambda s: s["done"], timeout=240, what="the model to finish")
    f = page.evaluate("window.basinviz.flow()")
    acks = [m for m in relay.client_json if m["type"] == "ack"]
    assert f["applied"] == f["streamFrames"] > 1 and f["acks"] == len(acks)
    assert acks[-1] == {"type": "ack", "generation": done["generation"], "stream": f["streamNo"],
                        "frames": f["streamFrames"]}
    prog = relay.last_progress(done["generation"])
    assert prog["done"] and done["triangles"] == done["drawn"] == prog["triangles"] > 0
    assert page.errors == []
