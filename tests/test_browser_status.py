"""Issue 15 in the browser: the honest-status banner, classifier settings in the custom tab and in links
(every control round-trips through "Copy link"), Pause on a finished run, variable names in the domain
error, and a dropped WebSocket that the page reports."""
from __future__ import annotations

import json
import os
import re

import pytest

import conftest
from test_browser import stats, view_url, wait_for

pytestmark = pytest.mark.browser

L4 = {"max_level": 4, "curvature": 20, "smoothing": 0, "edge_search": 0}
DRIFT = "# orbits creep off and never settle\nx' = x + 1e-3\ny' = y\nz' = z"
SPIRAL = "x' = y\ny' = x - x**3 - d*y\nz' = -z + c*x"
HENON = "x' = a - y**2 - b*z\ny' = x\nz' = y"
SHOTS = os.environ.get("BASINVIZ_SHOTS")  # a directory: save screenshots there (to look at them)


@pytest.fixture
def page(browser, server, bundle):
    with conftest.browser_page(browser, width=1100, height=720, accept_downloads=True) as pg:
        pg.sent = []
        pg.on("websocket", lambda ws: ws.on("framesent", lambda f: pg.sent.append(f) if isinstance(f, str) else None))
        yield pg


def starts(pg) -> list[dict]:
    """The 'start' messages the page sent."""
    return [m for m in (json.loads(f) for f in pg.sent) if m.get("type") == "start"]


def run_custom(pg, eq, *, kind="map", params="", domain=None, classifier=None, timeout=120):
    g0 = stats(pg)["generation"]
    pg.click("#tabCustom")
    pg.select_option("#customKind", kind)
    pg.fill("#customEq", eq)
    pg.fill("#customParams", params)
    if domain is not None:
        pg.click("#domainBox summary")
        for side in (0, 1):
            for axis in range(3):
                pg.fill(f'#domainInputs input[data-axis="{axis}"][data-side="{side}"]', str(domain[side][axis]))
    if classifier:
        if not pg.locator("#classifierBox").get_attribute("open"):
            pg.click("#classifierBox summary")
        for sel, v in classifier.items():
            pg.fill(sel, str(v))
    pg.click("#btnStart")
    return wait_for(pg, lambda s: s["generation"] > g0 and s["done"] and s["drawn"] > 0, timeout=timeout,
                    what="the custom model")


def shot(pg, name):
    if SHOTS:
        pg.screenshot(path=os.path.join(SHOTS, name))


def test_unresolved_banner_beside_done_and_none_when_resolved(page, server):
    page.goto(view_url(server, settings=L4))
    wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="Game3D")
    page.wait_for_function("document.querySelector('#sStatus').textContent === 'done'", timeout=10000)
    assert page.locator("#statusWarn").is_hidden()
    run_custom(page, DRIFT)
    page.wait_for_function("document.querySelector('#sStatus').textContent.startsWith('done')", timeout=10000)
    status = page.locator("#sStatus").inner_text()
    assert status == "done · 100.0 % unresolved", status
    banner = page.locator("#statusWarn")
    assert banner.is_visible()
    assert page.locator("#statusWarnHead").inner_text() == "done · 100.0 % unresolved:"
    text = page.locator("#statusWarnText").inner_text()
    assert text.startswith("100.0 % of the domain is unresolved (label -2")
    assert "No attractor was found at all" in text
    assert 'Raise max_iter (now the system\'s default), or check_every' in text and '"Classifier settings"' in text
    assert "dt (" not in text  # a map: no integration step to change
    shot(page, "status_unresolved.png")
    # the weakly damped spiral flow of the issue: both foci at the defaults, no banner
    run_custom(page, SPIRAL, kind="flow", params="d = 0.15, c = 0.5", domain=[[-2, -2, -1], [2, 2, 1]], timeout=240)
    page.wait_for_function("document.querySelectorAll('#legend tbody tr').length >= 2", timeout=10000)
    names = page.locator("#legend tbody td.name").all_inner_texts()
    assert sum("fixed point (1, " in n or "fixed point (-1, " in n for n in names) == 2, names
    assert page.locator("#sStatus").inner_text() == "done"
    assert page.locator("#statusWarn").is_hidden() and page.evaluate("window.basinviz.notice()") is None
    shot(page, "status_spiral.png")
    assert page.errors == []


def test_classifier_settings_are_sent_and_every_control_round_trips_through_copy_link(page, server):
    page.context.grant_permissions(["clipboard-read", "clipboard-write"], origin=server.url)
    page.goto(view_url(server, settings=L4))
    wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="Game3D")
    # the Hénon map of the issue on ±2 with classifier settings of our own
    cls = {"#inMaxIter": 3000, "#inCheckEvery": 32, "#inTol": "1e-7", "#inDt": 0.005}
    run_custom(page, HENON, params="a = 1.76, b = 0.1", domain=[[-2] * 3, [2] * 3], classifier=cls, timeout=180)
    m = starts(page)[-1]
    assert m["custom"]["domain"] == [[-2] * 3, [2] * 3]
    assert {k: m["settings"][k] for k in ("max_iter", "check_every", "tol", "dt")} == \
        {"max_iter": 3000, "check_every": 32, "tol": 1e-7, "dt": 0.005}
    # every other control away from its default
    g1 = stats(page)["generation"]
    for sel, v in (("#inCurv", "25"), ("#inSmooth", "0.25"), ("#inEdge", "1")):  # one restart, on the last
        page.eval_on_selector(sel, "(e, v) => { e.value = v; e.dispatchEvent(new Event('input')); }", v)
    page.eval_on_selector("#inEdge", "e => e.dispatchEvent(new Event('change'))")
    wait_for(page, lambda s: s["generation"] > g1 and s["done"] and s["drawn"] > 0, timeout=180,
             what="the run with the new refinement settings")
    page.select_option("#sliceAxis", "0")
    page.eval_on_selector("#inSlice", "e => { e.value = '0.3'; e.dispatchEvent(new Event('input')); }")
    page.check("#sliceOn")
    page.check("#clipOn")
    page.select_option("#sliceRes", "512")
    page.select_option("#boundaryMode", "transparent")
    page.uncheck("#showGlyphs")
    page.fill("#customParams", "a = 1.76, b = 0.1")  # typed, as the user left it
    controls = """() => [...document.querySelectorAll('#left input, #left select, #left textarea, #right select,'
        + ' #right input[type=checkbox]:not(#legend input), #right input[type=range]')]
        .map(e => [e.id || `${e.dataset.axis}/${e.dataset.side}`, e.type === 'checkbox' ? e.checked : e.value])"""
    before = page.evaluate(controls)
    assert ["inMaxIter", "3000"] in before and ["inDt", "0.005"] in before and ["1/1", "2"] in before
    page.click("#btnLink")
    page.wait_for_function("document.querySelector('#toast').textContent === 'link copied'", timeout=5000)
    link = page.evaluate("navigator.clipboard.readText()")
    fr0 = page.locator("#legend tbody td.vol").all_inner_texts()
    p2 = page.context.new_page()
    p2.sent = []
    p2.on("websocket", lambda ws: ws.on("framesent", lambda f: p2.sent.append(f) if isinstance(f, str) else None))
    p2.goto(link)
    wait_for(p2, lambda s: s["done"] and s["drawn"] > 0, timeout=180, what="the linked view")
    after = p2.evaluate(controls)
    assert after == before, [(a, b) for a, b in zip(before, after) if a != b]
    m2 = starts(p2)[0]
    assert m2["custom"]["domain"] == [[-2] * 3, [2] * 3]  # the Hénon bug: the link kept ±1.5
    assert {k: m2["settings"][k] for k in ("max_iter", "check_every", "tol", "dt", "curvature", "smoothing")} == \
        {"max_iter": 3000, "check_every": 32, "tol": 1e-7, "dt": 0.005, "curvature": 25, "smoothing": 0.25}
    assert p2.evaluate("window.basinviz.scene.domain") == [[-2] * 3, [2] * 3]
    assert p2.locator("#legend tbody td.vol").all_inner_texts() == fr0
    p2.close()
    assert page.errors == []


def test_bad_classifier_setting_is_refused_naming_it(page, server):
    page.goto(view_url(server, settings=L4))
    wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="Game3D")
    g0 = stats(page)["generation"]
    page.click("#tabCustom")
    page.click("#classifierBox summary")
    page.fill("#inMaxIter", "2.5")
    assert "classifier setting max_iter must be a positive integer" in page.locator("#startErr").inner_text()
    assert page.locator("#btnStart").is_disabled() and "bad" in page.locator("#inMaxIter").get_attribute("class")
    page.fill("#inMaxIter", "")
    page.fill("#inDt", "-1")
    assert "classifier setting dt must be a positive number" in page.locator("#startErr").inner_text()
    page.fill("#inDt", "")
    assert page.locator("#btnStart").is_enabled() and page.locator("#startErr").is_hidden()
    assert stats(page)["generation"] == g0 and stats(page)["drawn"] > 0  # nothing computed is lost
    # the domain error names the system's variable
    page.click("#tabBuiltin")
    page.click("#domainBox summary")
    page.fill('#domainInputs input[data-axis="0"][data-side="0"]', "3")
    assert "domain: lo < hi needed on q1" in page.locator("#startErr").inner_text()
    assert page.errors == []


def test_pause_stays_pause_on_a_finished_run(page, server):
    page.goto(view_url(server, settings=L4))
    wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="Game3D")
    btn = page.locator("#btnPause")
    page.wait_for_function("document.querySelector('#btnPause').disabled", timeout=10000)
    assert btn.inner_text() == "Pause"
    btn.click(force=True)  # a click on the disabled button changes nothing
    page.wait_for_timeout(300)
    assert btn.inner_text() == "Pause" and page.locator("#sStatus").inner_text() == "done"
    assert not any(json.loads(f).get("type") == "pause" for f in page.sent)


def test_a_dropped_websocket_the_server_cannot_resume_is_reported_and_the_view_computed_again(page, server):
    """A drop the server can resume goes on where it was (test_browser_budget.py); one it cannot (a server
    restarted, a key it does not know) starts the view again, reusing the store's classifications."""
    page.goto(view_url(server, settings=L4))
    wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="Game3D")
    sid = page.evaluate("window.basinviz.session()")
    g = stats(page)["generation"]
    page.evaluate("window.basinviz.spoilResume()")  # the server will not know this session's key
    page.evaluate("window.basinviz.socket().close()")  # a silent drop: no message from the server
    page.wait_for_function("document.querySelector('#toast').textContent.startsWith('connection to the server lost')",
                           timeout=5000)
    page.wait_for_function(f"window.basinviz.session() !== {json.dumps(sid)}", timeout=30000)
    page.wait_for_function("document.querySelector('#toast').textContent.startsWith('reconnected')", timeout=30000)
    assert "reused from its store" in page.locator("#toast").inner_text()
    s = wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="the view after the drop")
    assert s["level"] == 4
    m = starts(page)[-1]
    assert m.get("system") == "game3d" and m["settings"]["max_level"] == 4
    assert page.errors == []
