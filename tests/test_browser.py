"""The client in Debian's chromium (Playwright, headless) against a real server (tests/conftest.py)."""
from __future__ import annotations

import base64
import io
import json
import time
import urllib.parse

import numpy as np
import pytest
from PIL import Image

from conftest import browser_page

pytestmark = pytest.mark.browser


def view_url(server, **state):
    """The app URL with a view state in the fragment (the format of web/src/urlstate.js)."""
    if not state:
        return server.url + "/"
    s = base64.b64encode(urllib.parse.quote(json.dumps(state)).encode()).decode()
    return f"{server.url}/#s={s}"


@pytest.fixture
def page(browser, server, bundle):
    with browser_page(browser, width=1280, height=800, accept_downloads=True) as pg:
        yield pg


def stats(pg):
    return pg.evaluate("window.basinviz.stats()")


def wait_for(pg, cond, timeout=60.0, what="condition"):
    """Poll stats() until ``cond`` holds, with the page's event loop running (Playwright handlers of
    routed WebSockets and of captured frames need it)."""
    t0, s = time.time(), None
    while time.time() - t0 < timeout:
        s = pg.evaluate("window.basinviz ? window.basinviz.stats() : null")
        if s and cond(s):
            return s
        pg.wait_for_timeout(100)
    raise AssertionError(f"timed out waiting for {what}; last stats {s}")


def test_loads_without_errors_first_surface_fast_and_grows(page, server):
    # λ = 0.47 is known to the store only at level 3 (conftest warm-up): levels 4-6 must be refined
    page.goto(view_url(server, mode="builtin", system="game3d", params={"lam": 0.47},
                       settings={"max_level": 6, "curvature": 20, "smoothing": 0, "edge_search": 0}))
    page.wait_for_function("window.basinviz && window.basinviz.timing().firstSurfaceMs !== null", timeout=20000)
    first = page.evaluate("window.basinviz.timing().firstSurfaceMs")
    assert first < 2000, f"first surface after {first:.0f} ms"
    s1 = stats(page)
    s2 = wait_for(page, lambda s: s["triangles"] > s1["triangles"] * 1.5 or s["done"], what="triangles to grow")
    assert not s1["done"]
    assert s2["triangles"] > s1["triangles"]
    assert s2["level"] >= s1["level"]
    done = wait_for(page, lambda s: s["done"], timeout=120, what="refinement to finish")
    assert done["level"] == 6 and done["classified"] > 0
    # progressive: the first surface was drawn before the rest of the model arrived (the drawn count and
    # the received bytes are sampled apart — the worker decodes and builds behind the socket — so
    # compare against the end, not against the next sample)
    assert done["bytesReceived"] > s1["bytesReceived"] and done["triangles"] > s1["triangles"]
    # the canvas shows a surface: many distinct colours, not just the background
    img = np.asarray(Image.open(io.BytesIO(page.locator("#gl").screenshot())).convert("RGB"))
    bg = np.array([14, 17, 22])
    lit = (np.abs(img.astype(int) - bg).sum(axis=2) > 30).mean()
    assert lit > 0.05, lit
    assert len(np.unique(img.reshape(-1, 3) // 16, axis=0)) > 20
    # the legend lists the four attractors and the diverged region with volume fractions
    rows = page.locator("#legend tbody tr")
    assert rows.count() == 5
    assert "fixed point" in page.locator("#legend").inner_text()
    assert page.errors == []


def test_parameter_change_restarts_refinement(page, server):
    page.goto(view_url(server, settings={"max_level": 5, "curvature": 20, "smoothing": 0, "edge_search": 0}))
    first = wait_for(page, lambda s: s["done"], what="first run")
    g0 = stats(page)["generation"]
    mu = page.locator('#paramBox input[data-name="mu"]')
    mu.fill("2.1")
    mu.dispatch_event("change")
    wait_for(page, lambda s: s["generation"] == g0 + 1, what="restart")
    second = wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"] and s["triangles"] > 0, what="second run")
    assert "mu1=2.1" in page.locator("#sysTitle").inner_text()
    # the restarted model is mu = 2.1's alone: the same triangles as a page opened at mu = 2.1 (the
    # refinement is deterministic), and not the first model's (nothing of it is kept)
    assert second["triangles"] != first["triangles"], (first, second)
    # an out-of-range value is refused in the page, with the reason
    mu.fill("7")
    mu.dispatch_event("input")
    assert "must be a number in [0, 4]" in page.locator("#startErr").inner_text()
    assert page.locator("#btnStart").is_disabled()
    assert page.errors == []
    page.goto("about:blank")  # a new document: the next URL differs only in its #fragment, which
    # would navigate within the page while the old session's scripts still run
    page.goto(view_url(server, params={"mu": 2.1}, settings={"max_level": 5, "curvature": 20, "smoothing": 0,
                                                              "edge_search": 0}))
    fresh = wait_for(page, lambda s: s["done"] and s["triangles"] > 0, what="a fresh run at mu = 2.1")
    assert fresh["triangles"] == second["triangles"], (fresh, second)
    assert page.errors == []


def test_slice_preview_appears_and_orbit_pick(page, server):
    page.goto(view_url(server, settings={"max_level": 5, "curvature": 20, "smoothing": 0, "edge_search": 0}))
    wait_for(page, lambda s: s["triangles"] > 0, what="a surface")
    page.check("#sliceOn")
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('preview')", timeout=10000)
    px = page.evaluate("""() => { const c = document.querySelector('#slice2d');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; const s = new Set();
        for (let i = 0; i < d.length; i += 4) s.add(d[i] * 65536 + d[i + 1] * 256 + d[i + 2]); return s.size; }""")
    assert px >= 3  # several basins in the preview
    assert page.evaluate("window.basinviz.scene.slicePlane.visible")
    box = page.locator("#slice2d").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.55, box["y"] + box["height"] * 0.45)
    page.wait_for_function("window.basinviz.scene.orbitGroup.children.length > 0", timeout=10000)
    # the drawn orbit is a real orbit: many distinct, finite points
    pts = np.array(page.evaluate("""() => { const out = [];
        window.basinviz.scene.orbitGroup.traverse(o => { const p = o.geometry && o.geometry.attributes.position;
          if (p) for (let i = 0; i < p.count; i++) out.push([p.getX(i), p.getY(i), p.getZ(i)]); }); return out; }"""))
    assert len(pts) >= 10 and np.isfinite(pts).all() and len(np.unique(pts.round(5), axis=0)) >= 5, pts[:5]
    page.click("#btnFullSlice")
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('computed')", timeout=60000)
    # the panel shows the server's full slice pixel for pixel: one palette colour per label, the same
    # partition as the labels of /api/session/<id>/slice.npy (row 0 at the bottom)
    import httpx

    sid = page.evaluate("window.basinviz.session()")
    r = httpx.get(server.url + f"/api/session/{sid}/slice.npy")
    assert r.status_code == 200, r.text
    labels = np.load(io.BytesIO(r.content))
    rgba = np.array(page.evaluate("""() => { const c = document.querySelector('#slice2d');
        return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data); }"""), np.int64)
    n = labels.shape[0]
    col = rgba.reshape(n, n, 4)[::-1, :, :3]
    key = col[..., 0] * 65536 + col[..., 1] * 256 + col[..., 2]
    pairs = set(zip(labels.ravel().tolist(), key.ravel().tolist()))
    assert len(pairs) == len(np.unique(labels)) == len(np.unique(key)) >= 3, pairs
    assert page.errors == []


def test_bad_custom_expression_shows_inline_error(page, server):
    page.goto(view_url(server, settings={"max_level": 4, "curvature": 20, "smoothing": 0, "edge_search": 0}))
    wait_for(page, lambda s: s["triangles"] > 0, what="a surface")
    page.click("#tabCustom")
    page.fill("#customEq", "x' = y\ny' = z + open(x)\nz' = x")
    page.click("#btnStart")
    err = page.locator("#customErr")
    err.wait_for(state="visible", timeout=10000)
    text = err.inner_text()
    assert "line 2" in text and "open" in text and "^" in text
    assert "bad" in page.locator("#customEq").get_attribute("class")
    assert page.errors == []


def test_export_downloads_a_valid_glb(page, server, tmp_path):
    import trimesh

    page.goto(view_url(server, settings={"max_level": 4, "curvature": 20, "smoothing": 0, "edge_search": 0}))
    wait_for(page, lambda s: s["done"], what="a model")
    with page.expect_download(timeout=60000) as dl:
        page.click("#btnGlb")
    path = tmp_path / "m.glb"
    dl.value.save_as(path)
    assert path.read_bytes()[:4] == b"glTF"
    scene = trimesh.load(path)
    nf = sum(len(g.faces) for g in scene.geometry.values()) if hasattr(scene, "geometry") else len(scene.faces)
    assert nf > 0.5 * stats(page)["triangles"]
    with page.expect_download(timeout=30000) as dl:
        page.click("#btnShot")
    shot = tmp_path / "s.png"
    dl.value.save_as(shot)
    # the screenshot is the 3D view at the canvas' size, with the surface on it
    im = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    assert im.shape[1] == page.evaluate("document.querySelector('#gl').width"), im.shape
    assert im.shape[0] == page.evaluate("document.querySelector('#gl').height"), im.shape
    assert (np.abs(im - np.array([14, 17, 22])).sum(axis=2) > 30).mean() > 0.05
    assert len(np.unique(im.reshape(-1, 3) // 16, axis=0)) > 20
    assert page.errors == []


def test_url_carries_the_view_state(page, server):
    page.goto(view_url(server, settings={"max_level": 4, "curvature": 20, "smoothing": 0, "edge_search": 0},
                       boundary="off", cam=[3, 0.2, 0.4, 0.65, 0.65, 0.65]))
    wait_for(page, lambda s: s["triangles"] > 0, what="a surface")
    assert page.locator("#boundaryMode").input_value() == "off"
    pos = page.evaluate("window.basinviz.scene.camera.position.toArray()")
    assert np.allclose(pos, [3, 0.2, 0.4], atol=1e-3)
    page.select_option("#boundaryMode", "transparent")
    page.wait_for_timeout(300)
    url = page.url
    p2 = page.context.new_page()
    p2.goto(url)
    p2.wait_for_function("window.basinviz && window.basinviz.stats().triangles > 0", timeout=20000)
    assert p2.locator("#boundaryMode").input_value() == "transparent"
    assert p2.locator("#inLevel").input_value() == "4"
