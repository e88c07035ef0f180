"""One browser test per user-visible feature not covered by tests/test_browser.py.

Each test drives the page as a user does (clicks, drags, selects) against a real server and checks the
*effect*: canvas pixels, downloaded files, messages the server answered, the model it streamed; not the
DOM state the test itself has just set. Levels stay at 4-5 so the file runs in a few minutes.
"""
from __future__ import annotations

import base64
import io
import json
import re
import time

import numpy as np
import pytest
from PIL import Image

import conftest
from test_browser import stats, view_url, wait_for

pytestmark = pytest.mark.browser

L4 = {"max_level": 4, "curvature": 20, "smoothing": 0, "edge_search": 0}
BG = np.array([14, 17, 22])  # the renderer's clear colour


@pytest.fixture
def page(browser, server, bundle):
    """As tests/test_browser.py's, in a smaller window: software WebGL renders every frame on the CPU
    the server needs."""
    with conftest.browser_page(browser, width=1040, height=680, accept_downloads=True) as pg:
        yield pg


# ----------------------------------------------------------------------------- helpers
def gl_image(pg) -> np.ndarray:
    """The 3D view as an int RGB array (after two animation frames, so the last change is drawn)."""
    pg.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    return np.asarray(Image.open(io.BytesIO(pg.locator("#gl").screenshot())).convert("RGB")).astype(int)


def lit(img) -> np.ndarray:
    """Pixels that are not background."""
    return np.abs(img - BG).sum(axis=2) > 30


def _hsv(img):
    x = np.asarray(img, float) / 255
    mx, mn = x.max(axis=2), x.min(axis=2)
    d = mx - mn + 1e-9
    r, g, b = x[..., 0], x[..., 1], x[..., 2]
    h = np.where(mx == r, ((g - b) / d) % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4)) * 60
    return h, (mx - mn) / (mx + 1e-9), mx


def _hue(hexcol: str) -> float:
    return float(_hsv(np.array([[[int(hexcol[i:i + 2], 16) for i in (1, 3, 5)]]]))[0][0, 0])


def hue_pixels(img, hexcol: str, tol: float = 18) -> int:
    """Pixels whose hue is that of a legend colour (shading changes brightness, not hue)."""
    h, s, v = _hsv(img)
    return int(((np.abs((h - _hue(hexcol) + 180) % 360 - 180) < tol) & (s > 0.2) & (v > 0.15)).sum())


def legend_colours(pg) -> dict[int, str]:
    """label -> '#rrggbb' of the legend swatches."""
    rows = pg.evaluate("""[...document.querySelectorAll('#legend tbody tr')].map(tr =>
        [+tr.dataset.label, getComputedStyle(tr.querySelector('.swatch')).backgroundColor])""")
    out = {}
    for label, rgb in rows:
        r, g, b = (int(v) for v in re.findall(r"\d+", rgb)[:3])
        out[label] = f"#{r:02x}{g:02x}{b:02x}"
    return out


def distinct_basin(pg, img, colours: dict[int, str]) -> int:
    """An opaque attractor basin whose hue is far from the background's and the diverged region's,
    the one covering most pixels."""
    opaque = [k for k in colours if k >= 0 and
              pg.locator(f'#legend tbody tr[data-label="{k}"] input[type=range]').input_value() == "1"]
    far = [k for k in opaque if min(abs((_hue(colours[k]) - h + 180) % 360 - 180) for h in (_hue("#0e1116"), 220.0)) > 40]
    assert far, colours
    return max(far, key=lambda k: hue_pixels(img, colours[k]))


def settle(pg, timeout=10.0):
    """Wait until the drawn model stops changing (no new triangles for 0.6 s)."""
    last, t_last, t0 = None, time.time(), time.time()
    while time.time() - t0 < timeout:
        s = stats(pg)
        key = (s["triangles"], s["drawn"], s["bytesReceived"])
        if key != last:
            last, t_last = key, time.time()
        elif time.time() - t_last > 0.6:
            return s
        time.sleep(0.1)
    return stats(pg)


def open_done(pg, server, *, timeout=90, **state):
    state.setdefault("settings", L4)
    pg.goto(view_url(server, **state))
    s = wait_for(pg, lambda s: s["done"] and s["drawn"] > 0, timeout=timeout, what="a finished model")
    pg.wait_for_function("document.querySelectorAll('#legend tbody tr').length > 0", timeout=10000)
    return s


def ws_log(pg):
    """Capture the JSON messages of the page's WebSocket: {'sent': [...], 'recv': [...]} (call before goto)."""
    log = {"sent": [], "recv": []}

    def on_ws(ws):
        def keep(kind):
            def f(payload):
                if isinstance(payload, str):
                    try:
                        log[kind].append(json.loads(payload))
                    except ValueError:
                        pass
            return f
        ws.on("framesent", keep("sent"))
        ws.on("framereceived", keep("recv"))
    pg.on("websocket", on_ws)
    return log


def camera_still(pg, timeout=30.0):
    """Wait until the orbit controls' damping has stopped moving the camera."""
    t0, last, n = time.time(), None, 0
    while time.time() - t0 < timeout:
        c = pg.evaluate("window.basinviz.scene.camera.position.toArray()")
        n = n + 1 if last is not None and np.allclose(c, last, atol=1e-3) else 0
        if n >= 3:
            return c
        last = c
        time.sleep(0.1)
    raise AssertionError("the camera kept moving")


def url_state(pg) -> dict:
    return pg.evaluate("""(() => { const s = new URLSearchParams(location.hash.slice(1)).get('s');
        return s ? JSON.parse(decodeURIComponent(atob(s))) : {}; })()""")


def slice_pixels(pg):
    """The 2D slice canvas as an RGB array."""
    url = pg.evaluate("document.querySelector('#slice2d').toDataURL('image/png')")
    return np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB")).astype(int)


def solid(mask, k=5) -> int:
    """Pixels whose k×k neighbourhood is all set: filled surfaces count, thin lines (the box) do not."""
    from scipy.ndimage import binary_erosion

    return int(binary_erosion(mask, structure=np.ones((k, k), bool)).sum())


# ----------------------------------------------------------------------------- legend
def test_hiding_a_basin_or_zero_opacity_removes_its_colour_and_the_url_keeps_it(page, server):
    open_done(page, server)
    page.uncheck("#showGlyphs")  # the glyphs carry the basin colours too
    colours = legend_colours(page)
    assert len([k for k in colours if k >= 0]) == 4
    base = gl_image(page)
    label = distinct_basin(page, base, colours)
    col = colours[label]
    n0 = hue_pixels(base, col)
    others = {k: c for k, c in colours.items() if k >= 0 and k != label and abs((_hue(c) - _hue(col) + 180) % 360 - 180) > 40
              and hue_pixels(base, c) > 1000}
    o0 = {k: hue_pixels(base, c) for k, c in others.items()}
    assert n0 > 2000, f"basin {label} ({col}) covers only {n0} pixels"
    row = page.locator(f'#legend tbody tr[data-label="{label}"]')
    # hide: its colour leaves the canvas, the other basins stay
    row.locator(".swatch").click()
    hidden = gl_image(page)
    assert hue_pixels(hidden, col) < 0.05 * n0
    for k, c in others.items():
        assert hue_pixels(hidden, c) >= 0.8 * o0[k], f"basin {k} vanished with {label}"
    # the slice preview dims it too, and the URL remembers it
    page.wait_for_function(f"(() => {{ const s = new URLSearchParams(location.hash.slice(1)).get('s');"
                           f" const st = JSON.parse(decodeURIComponent(atob(s)));"
                           f" return st.legend && st.legend['{label}'] && st.legend['{label}'].visible === false; }})()",
                           timeout=5000)
    # show again
    row.locator(".swatch").click()
    assert hue_pixels(gl_image(page), col) > 0.8 * n0
    # opacity 0 has the same effect as hiding
    row.locator("input[type=range]").fill("0")
    assert hue_pixels(gl_image(page), col) < 0.05 * n0
    page.wait_for_function(f"(() => {{ const s = new URLSearchParams(location.hash.slice(1)).get('s');"
                           f" const st = JSON.parse(decodeURIComponent(atob(s)));"
                           f" return st.legend && st.legend['{label}'] && st.legend['{label}'].opacity === 0; }})()",
                           timeout=5000)
    # a reload of that URL keeps the basin invisible
    url = page.url
    p2 = page.context.new_page()
    p2.goto(url)
    wait_for(p2, lambda s: s["done"] and s["drawn"] > 0, what="the reloaded model")
    p2.uncheck("#showGlyphs")
    assert hue_pixels(gl_image(p2), col) < 0.05 * n0
    assert p2.locator(f'#legend tbody tr[data-label="{label}"] input[type=range]').input_value() == "0"
    p2.close()
    assert page.errors == []


def test_every_drawn_surface_has_a_legend_row_that_hides_it(page, server):
    # Game3D's junction cells leave not-defined (-4) regions whose faces are drawn too
    open_done(page, server, boundary="off")
    page.uncheck("#showGlyphs")
    page.wait_for_function("document.querySelector('#legend tfoot tr[data-label=\"-4\"]') !== null", timeout=5000)
    assert "not defined" in page.locator('#legend tfoot tr[data-label="-4"]').inner_text()
    assert page.locator("#legend tbody tr").count() == 5  # the basins: four attractors and the diverged region
    page.uncheck("#showAxes")  # tick labels and axis names are no surfaces
    full = solid(lit(gl_image(page)))
    for sw in page.locator("#legend tr[data-label] .swatch").all():
        sw.click()
    box_only = solid(lit(gl_image(page)))  # the domain box's lines are all that is left
    assert box_only < 50 and full > 5000, (box_only, full)
    assert page.errors == []


LEGEND_RECORDER = """
window.__legendStates = [];
document.addEventListener('DOMContentLoaded', () => {
  const rec = () => {
    const rows = [...document.querySelectorAll('#legend tbody tr[data-label]')];
    const st = Object.fromEntries(rows.map(tr => [tr.dataset.label, tr.querySelector('td.vol').textContent]));
    const last = window.__legendStates[window.__legendStates.length - 1];
    if (rows.length && JSON.stringify(st) !== JSON.stringify(last)) window.__legendStates.push(st);
  };
  new MutationObserver(rec).observe(document.body, {subtree: true, childList: true, characterData: true});
});
"""


def _vol(text: str) -> float | None:
    """A legend cell's percentage ('12.3 %'), None for '–' (no fraction yet)."""
    t = text.replace("%", "").strip()
    return None if t in ("", "–") else float(t)


def _shows(state: dict, fractions: dict) -> bool:
    """Whether a legend state displays these fractions (1 decimal, 2 below 1 %: within half a unit)."""
    want = {k: v for k, v in fractions.items() if k != "-3"}
    if set(state) != set(want):
        return False
    return all(_vol(state[k]) is not None and abs(_vol(state[k]) - 100 * f) <= (0.005 if f < 0.01 else 0.05) + 1e-9
               for k, f in want.items())


def _as_state(fractions: dict) -> dict:
    """The legend's cells for these fractions, formatted as legend.js does."""
    return {k: f"{100 * f:.{2 if f < 0.01 else 1}f} %" for k, f in fractions.items() if k != "-3"}


def test_legend_volume_fractions_sum_to_one_and_follow_refinement(page, server):
    # λ = 0.48 is in no other test's store, so the session refines levels 3 → 5 and the basins' volume
    # fractions change on the way (level 3: 3.5 % per permutation basin, level 5: 4.0 %)
    # (a legend that keeps its first fractions message fails below: it stays at the level-3 3.5 %)
    log = ws_log(page)
    page.add_init_script(LEGEND_RECORDER)
    open_done(page, server, params={"lam": 0.48}, settings={**L4, "max_level": 5}, timeout=180)
    vols = page.locator("#legend tbody td.vol").all_inner_texts()
    fr = [_vol(v) for v in vols]
    assert len(fr) == 5 and all(f is not None and 0 < f < 100 for f in fr), vols
    assert abs(sum(fr) - 100) < 0.6, vols
    # the three symmetric fixed points of Game3D have equal basins (§6: q1, q2, q3 permutations; λ moves no
    # fixed point)
    names = page.locator("#legend tbody td.name").all_inner_texts()
    sym = [f for n, f in zip(names, fr) if "0.5461" in n]
    assert len(sym) == 3 and max(sym) - min(sym) < 0.15, (names, fr)
    # the legend follows the server: every fractions message of the stream, in order, and nothing else
    msgs = [m["fractions"] for m in log["recv"] if m.get("type") == "progress" and m.get("fractions")]
    states = [s for s in page.evaluate("window.__legendStates") if all(_vol(v) is not None for v in s.values())]
    assert msgs and states, (msgs, states)
    assert not _shows(_as_state(msgs[-1]), msgs[0]), ("the stream's fractions never changed: a legend stuck at its first update "
                                 "would pass", msgs[0], msgs[-1])
    i = 0
    for st in states:  # each shown state is one of the messages, never an older one than the last shown
        while i < len(msgs) and not _shows(st, msgs[i]):
            i += 1
        assert i < len(msgs), ("the legend showed fractions the server never sent (or out of order)", st, msgs)
    assert _shows(states[-1], msgs[-1]) and states[-1] == {
        tr.get_attribute("data-label"): tr.locator("td.vol").inner_text()
        for tr in page.locator("#legend tbody tr[data-label]").all()}, (states[-1], msgs[-1])
    # and the server's are the refined model's: the octree volume fractions of the same refinement
    # (level 5, curvature 20) computed here, to the legend's display precision (0.1 %: ±0.05)
    import basinviz

    want = basinviz.compute(basinviz.system("game3d", lam=0.48), level=5, curvature=20).fractions
    shown = {int(k): _vol(v) for k, v in states[-1].items()}
    assert set(shown) == set(want), (shown, want)
    for lab, f in want.items():
        assert abs(shown[lab] - 100 * f) <= 0.051, (lab, shown, want)
    assert page.errors == []


# ----------------------------------------------------------------------------- right panel: view options
def test_domain_boundary_off_removes_and_transparent_dims_the_caps(page, server):
    open_done(page, server)
    page.uncheck("#showGlyphs")
    # make the diverged region (the only one on the box faces) opaque, so the modes differ from its default
    page.locator('#legend tbody tr[data-label="-1"] input[type=range]').fill("1")
    on = gl_image(page)
    page.select_option("#boundaryMode", "transparent")
    tr = gl_image(page)
    page.select_option("#boundaryMode", "off")
    off = gl_image(page)
    lit_on, lit_tr, lit_off = lit(on).mean(), lit(tr).mean(), lit(off).mean()
    bright = [float(np.abs(im - BG).sum(axis=2).mean()) for im in (on, tr, off)]
    # off: the caps' pixels go (the box covers a large part of the view)
    assert lit_off < 0.75 * lit_on, (lit_on, lit_tr, lit_off)
    # transparent: the same pixels are covered, but dimmer (the interior shows through)
    assert lit_tr > 0.9 * lit_on
    assert np.abs(tr - on).sum(axis=2).astype(bool).mean() > 0.1
    assert bright[2] < bright[0] and bright[1] != bright[0], bright
    page.select_option("#boundaryMode", "on")
    assert np.abs(gl_image(page) - on).max() < 40
    assert page.errors == []


def test_attractor_glyphs_toggle(page, server):
    open_done(page, server)
    page.check("#showGlyphs")
    # glyphs are depth-tested (tests/test_browser_view.py): hide the opaque basins around the fixed points
    for tr in page.locator("#legend tbody tr").all():
        if tr.locator("input[type=range]").input_value() == "1":
            tr.locator(".swatch").click()
    pts = page.evaluate("""() => { const sc = window.basinviz.scene, r = sc.canvas.getBoundingClientRect();
        return sc.glyphs.children.filter(c => c.type === 'Mesh' && !c.userData.ghost).map(g => { const v = g.position.clone().project(sc.camera);
        return [(v.x + 1) / 2 * r.width, (1 - v.y) / 2 * r.height]; }); }""")
    assert len(pts) == 4  # four fixed points
    on = gl_image(page)
    page.uncheck("#showGlyphs")
    off = gl_image(page)
    page.check("#showGlyphs")
    again = gl_image(page)

    def white(img, x, y):  # the glyphs' white rims around each attractor
        w = img[int(y) - 8:int(y) + 9, int(x) - 8:int(x) + 9]
        return int((w.min(axis=2) > 200).sum())
    for x, y in pts:
        assert white(on, x, y) > 8 and white(again, x, y) > 8, (x, y)  # the fitted view leaves room for the axes
        assert white(off, x, y) == 0, (x, y)
    assert page.errors == []


# ----------------------------------------------------------------------------- cutting plane
def test_clip_removes_the_part_above_the_plane_and_follows_the_position(page, server):
    open_done(page, server, boundary="off")  # without the box faces the model's top edge is clear
    page.uncheck("#showGlyphs")
    page.uncheck("#capsOn")  # the cut faces' caps (tests/test_browser_view.py) would fill what clipping removes
    full = lit(gl_image(page))
    page.check("#clipOn")
    fracs, tops = {}, {}
    for at in ("0.8", "0.5", "0.2"):
        page.locator("#inSlice").fill(at)
        img = lit(gl_image(page))
        fracs[at] = img.mean()
        rows = np.nonzero(img[3:-3, 40:-40].mean(axis=1) > 0.15)[0]  # rows crossed by the model, not the box lines
        tops[at] = rows.min() if len(rows) else img.shape[0]
    assert full.mean() > fracs["0.8"] > fracs["0.5"] > fracs["0.2"], (full.mean(), fracs)
    # z is up: a lower plane keeps less from the top of the view
    assert tops["0.8"] < tops["0.5"] < tops["0.2"], tops
    # clip off restores the model
    page.uncheck("#clipOn")
    assert abs(lit(gl_image(page)).mean() - full.mean()) < 0.01
    assert page.errors == []


def test_slice_axis_position_resolution_and_png_download(page, server, tmp_path):
    open_done(page, server)
    page.uncheck("#showGlyphs")
    without = gl_image(page)
    page.check("#sliceOn")
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('preview')", timeout=10000)
    z = slice_pixels(page)
    # 'show': the plane is drawn in the 3D view, in the slice's colours
    shown = gl_image(page)
    changed = np.abs(shown - without).sum(axis=2) > 30
    assert changed.mean() > 0.025, changed.mean()  # the fitted view leaves room for the axis labels
    # a new axis: a different cut (Game3D's basins are not symmetric under z -> x with y fixed at 0.5)
    page.select_option("#sliceAxis", "0")
    wait_slice_change(page, z)
    x = slice_pixels(page)
    assert len(np.unique(x.reshape(-1, 3), axis=0)) >= 3
    # the position readout is the domain coordinate (Game3D: [-0.5, 1.8] on every axis)
    page.locator("#inSlice").fill("0.3")
    assert abs(float(page.locator("#oSlice").inner_text()) - (-0.5 + 0.3 * 2.3)) < 1e-3
    wait_slice_change(page, x)
    # full slice at 128²
    page.select_option("#sliceRes", "128")
    page.click("#btnFullSlice")
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('full slice 128')", timeout=60000)
    assert page.evaluate("document.querySelector('#slice2d').width") == 128
    with page.expect_download(timeout=30000) as dl:
        page.click("#btnSlicePng")
    path = tmp_path / "slice.png"
    dl.value.save_as(path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    im = np.asarray(Image.open(path).convert("RGB"))
    assert im.shape[:2] == (128, 128)
    cols = {tuple(c) for c in im.reshape(-1, 3)}
    assert len(cols) >= 3
    # the colours are the legend's basin colours
    legend = {tuple(int(h[i:i + 2], 16) for i in (1, 3, 5)) for h in legend_colours(page).values()}
    assert len(cols & legend) >= 2, (cols, legend)
    assert page.errors == []


def wait_slice_change(pg, before, timeout=10.0):
    t0 = time.time()
    while time.time() - t0 < timeout:
        now = slice_pixels(pg)
        if now.shape != before.shape or np.abs(now - before).sum(axis=2).astype(bool).mean() > 0.02:
            return now
        time.sleep(0.1)
    raise AssertionError("the slice image did not change")


# ----------------------------------------------------------------------------- top bar
def test_pause_stops_geometry_and_resume_finishes(page, server):
    # λ = 0.44 is not in the store: level 7 takes several seconds to refine (level 6 could finish
    # before the click on an idle machine once the caps were batched)
    page.goto(view_url(server, params={"lam": 0.44}, settings={**L4, "max_level": 7}))
    wait_for(page, lambda s: s["drawn"] > 0, what="a first surface")
    assert page.locator("#sStatus").inner_text() in ("refining", "done")
    page.click("#btnPause")
    page.wait_for_function("document.querySelector('#btnPause').textContent === 'Resume'", timeout=5000)
    # the step in flight may still finish and be sent: wait until nothing new has been classified for 1.5 s
    t0, last, t_last = time.time(), None, time.time()
    while time.time() - t0 < 15:
        s = stats(page)
        if (s["classified"], s["bytesReceived"]) != last:
            last, t_last = (s["classified"], s["bytesReceived"]), time.time()
        elif time.time() - t_last > 1.5:
            break
        time.sleep(0.1)
    a = stats(page)
    assert not a["done"] and a["level"] < 7
    assert page.locator("#sStatus").inner_text() == "paused"
    # the progress bar stands part-way
    bar = float(page.evaluate("document.querySelector('#progBar').style.width").rstrip("%"))
    assert 0 <= bar < 100, bar
    time.sleep(2.5)  # the property under test is "nothing for ≥ 2 s"
    b = stats(page)
    assert b["bytesReceived"] == a["bytesReceived"] and b["classified"] == a["classified"], (a, b)
    page.click("#btnPause")
    page.wait_for_function("document.querySelector('#btnPause').textContent === 'Pause'", timeout=5000)
    done = wait_for(page, lambda s: s["done"], timeout=120, what="refinement to finish after resume")
    assert done["level"] == 7 and done["classified"] > a["classified"] and done["bytesReceived"] > a["bytesReceived"]
    assert page.locator("#sStatus").inner_text() == "done"
    assert page.evaluate("document.querySelector('#progBar').style.width") == "100%"
    assert page.errors == []


def test_ply_export_downloads_the_model(page, server, tmp_path):
    import trimesh

    s = open_done(page, server)
    with page.expect_download(timeout=60000) as dl:
        page.click("#btnPly")
    path = tmp_path / "m.ply"
    dl.value.save_as(path)
    assert path.read_bytes()[:3] == b"ply"
    mesh = trimesh.load(path, process=False)
    assert len(mesh.faces) > 0.5 * s["triangles"]
    lo, hi = np.array([-0.5] * 3), np.array([1.8] * 3)  # Game3D's domain
    assert (mesh.vertices >= lo - 1e-4).all() and (mesh.vertices <= hi + 1e-4).all()
    assert page.errors == []


def test_screenshot_is_the_3d_view(page, server, tmp_path):
    open_done(page, server)
    view = gl_image(page)
    with page.expect_download(timeout=30000) as dl:
        page.click("#btnShot")
    path = tmp_path / "shot.png"
    dl.value.save_as(path)
    assert dl.value.suggested_filename.endswith(".png")
    shot = np.asarray(Image.open(path).convert("RGB")).astype(int)
    # the drawing buffer at the canvas size (the element box may round its fractional height up)
    assert abs(shot.shape[0] - view.shape[0]) <= 1 and abs(shot.shape[1] - view.shape[1]) <= 1, (shot.shape, view.shape)
    assert abs(lit(shot).mean() - lit(view).mean()) < 0.02
    assert len(np.unique(shot.reshape(-1, 3) // 16, axis=0)) > 20
    assert page.errors == []


def test_copy_link_reproduces_the_view(page, server):
    page.context.grant_permissions(["clipboard-read", "clipboard-write"], origin=server.url)
    open_done(page, server)
    page.select_option("#sliceAxis", "1")
    page.select_option("#boundaryMode", "off")
    cam0 = page.evaluate("window.basinviz.scene.camera.position.toArray()")
    box = page.locator("#gl").bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx + 150, cy + 40, steps=8)
    page.mouse.up()
    camera_still(page)
    assert np.linalg.norm(np.subtract(page.evaluate("window.basinviz.scene.camera.position.toArray()"), cam0)) > 0.3
    page.click("#btnLink")
    page.wait_for_function("document.querySelector('#toast').textContent === 'link copied'", timeout=5000)
    link = page.evaluate("navigator.clipboard.readText()")
    assert link.startswith(server.url) and "#s=" in link
    cam = page.evaluate("window.basinviz.scene.camera.position.toArray()")
    p2 = page.context.new_page()
    p2.goto(link)
    wait_for(p2, lambda s: s["drawn"] > 0, what="the linked view")
    assert p2.locator("#sliceAxis").input_value() == "1"
    assert p2.locator("#boundaryMode").input_value() == "off"
    assert np.allclose(p2.evaluate("window.basinviz.scene.camera.position.toArray()"), cam, atol=0.03)
    p2.close()
    assert page.errors == []


# ----------------------------------------------------------------------------- left panel: systems
def test_custom_system_with_two_attractors_computes_a_surface_and_legend(page, server):
    open_done(page, server)
    g0 = stats(page)["generation"]
    page.click("#tabCustom")
    assert page.locator("#customPane").is_visible() and not page.locator("#builtinPane").is_visible()
    # two stable fixed points (-0.9, 0, 0), (1.1, 0, 0); their basins meet at the plane x = 0.1
    page.fill("#customEq", "# two fixed points\nx' = x + h*((x - s) - (x - s)**3)\ny' = c*y\nz' = c*z")
    page.fill("#customParams", "h = 0.3, c = 0.5, s = 0.1")
    page.click("#btnStart")
    wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"] and s["drawn"] > 0, what="the custom model")
    assert page.locator("#sysTitle").inner_text().startswith("custom")
    page.wait_for_function("document.querySelectorAll('#legend tbody tr').length === 2", timeout=10000)
    names = page.locator("#legend tbody td.name").all_inner_texts()
    assert all("fixed point" in n for n in names), names
    xs = sorted(float(re.search(r"\(([-0-9.e]+),", n).group(1)) for n in names)
    assert np.allclose(xs, [-0.9, 1.1], atol=1e-3), names
    # volume fractions of the box [-1.5, 1.5]^3 cut at x = 0.1: 1.6/3 for the left attractor, 1.4/3 for the
    # right one, up to one finest cell (1/16 of the box at level 4)
    fr = dict(zip((float(re.search(r"\(([-0-9.e]+),", n).group(1)) for n in names),
                  (float(v.replace("%", "")) for v in page.locator("#legend tbody td.vol").all_inner_texts())))
    left, right = fr[min(fr)], fr[max(fr)]
    assert left > right and abs(left - 100 * 1.6 / 3) < 100 / 16 and abs(left + right - 100) < 0.2, fr
    # the separating plane x = 0 is drawn in both attractors' colours
    page.uncheck("#showGlyphs")
    img = gl_image(page)
    for c in legend_colours(page).values():
        assert hue_pixels(img, c) > 1000, c
    # the model lies in the custom domain (default [-1.5, 1.5]^3)
    assert page.evaluate("window.basinviz.scene.domain") == [[-1.5] * 3, [1.5] * 3]
    # unreadable parameters are refused in the page, naming the part; the model stays
    g1 = stats(page)["generation"]
    page.fill("#customParams", "h = 0.3, c = half")
    page.click("#btnStart")
    assert 'cannot read "c = half"' in page.locator("#startErr").inner_text()
    assert "bad" in page.locator("#customParams").get_attribute("class")
    time.sleep(0.5)
    assert stats(page)["generation"] == g1 and stats(page)["drawn"] > 0
    # back to the built-in tab: Compute runs Game3D again
    page.click("#tabBuiltin")
    assert page.locator("#builtinPane").is_visible() and not page.locator("#customPane").is_visible()
    page.click("#btnStart")
    wait_for(page, lambda s: s["generation"] == g1 + 1 and s["done"] and s["drawn"] > 0, what="Game3D again")
    assert page.locator("#sysTitle").inner_text().startswith("game3d")
    assert page.locator("#legend tbody tr").count() == 5
    assert page.errors == []


def test_switching_builtin_system_computes_it(page, server):
    open_done(page, server)
    g0 = stats(page)["generation"]
    page.select_option("#sysSelect", "torus")
    wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"] and s["drawn"] > 0, timeout=90, what="torus")
    assert page.locator("#sysTitle").inner_text().startswith("torus")
    assert "R=0.6" in page.locator("#sysTitle").inner_text()
    # a torus was drawn: label 1's surface spans |x|, |y| <= R + r = 0.85 and |z| <= r = 0.25 (to within
    # the level-4 lattice's 0.125 spacing), and it shows on the canvas
    box = page.evaluate("""() => { const lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9];
        for (const [key, m] of window.basinviz.scene.meshes) { if (!key.startsWith('1:') || !m.visible) continue;
          m.geometry.computeBoundingBox(); const b = m.geometry.boundingBox.clone().applyMatrix4(m.matrixWorld);
          for (let i = 0; i < 3; i++) { lo[i] = Math.min(lo[i], b.min.getComponent(i)); hi[i] = Math.max(hi[i], b.max.getComponent(i)); } }
        return [lo, hi]; }""")
    np.testing.assert_allclose(box[0], [-0.85, -0.85, -0.25], atol=0.13)
    np.testing.assert_allclose(box[1], [0.85, 0.85, 0.25], atol=0.13)
    assert lit(gl_image(page)).mean() > 0.02
    # its own parameters replace Game3D's
    names = page.locator("#paramBox input").evaluate_all("els => els.map(e => e.dataset.name)")
    assert names == ["R", "r"]
    # and its domain: the started message's box reaches the scene and the domain editor
    dom = page.evaluate("window.basinviz.scene.domain")
    inputs = page.locator("#domainInputs input").evaluate_all("els => els.map(e => +e.value)")
    assert sorted(inputs) == sorted([v for side in dom for v in side])
    assert dom != [[-0.5] * 3, [1.8] * 3]
    assert page.errors == []


def test_individual_parameters_and_alias(page, server):
    open_done(page, server)
    g0 = stats(page)["generation"]
    page.click("#paramBox details summary")
    mu2 = page.locator('#paramBox input[data-name="mu2"]')
    assert mu2.is_visible()
    mu2.fill("2.05")
    mu2.blur()  # 'change'
    wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"], what="the restart with mu2")
    title = page.locator("#sysTitle").inner_text()
    assert "mu1=1.95" in title and "mu2=2.05" in title and "mu3=1.95" in title, title
    # the asymmetric firm breaks the three-fold symmetry of the basins: at mu2 = 2.05 the three
    # symmetric fixed points (3.5 % each at 1.95) are gone — one attractor and the diverged region
    # remain (basinviz.compute at level 4: 31.8 % / 68.2 %)
    page.wait_for_function("document.querySelectorAll('#legend tbody td.vol')[0].textContent !== '–'", timeout=10000)
    vols = [float(v.replace("%", "")) for v in page.locator("#legend tbody td.vol").all_inner_texts()]
    names = page.locator("#legend tbody td.name").all_inner_texts()
    fixed = sorted(v for n, v in zip(names, vols) if "fixed point" in n and v > 0)
    assert not any(fixed[i + 2] - fixed[i] < 0.15 for i in range(len(fixed) - 2)), (names, vols)
    assert abs(max(vols) - 68.2) < 0.2 and any(abs(v - 31.8) < 0.2 for v in vols), (names, vols)
    # the alias sets all three
    mu = page.locator('#paramBox input[data-name="mu"]')
    mu.fill("2")
    mu.blur()
    wait_for(page, lambda s: s["generation"] == g0 + 2 and s["done"], what="the restart with mu")
    title = page.locator("#sysTitle").inner_text()
    assert "mu1=2 " in title and "mu2=2 " in title and "mu3=2 " in title, title
    for n in ("mu1", "mu2", "mu3"):
        assert page.locator(f'#paramBox input[data-name="{n}"]').input_value() == "2"
    assert page.errors == []


def test_domain_editor_restarts_with_the_new_box_and_refuses_a_bad_one(page, server):
    open_done(page, server)
    g0 = stats(page)["generation"]
    page.click("#domainBox summary")
    hi_z = page.locator('#domainInputs input[data-axis="2"][data-side="1"]')
    hi_z.fill("1.0")
    page.click("#btnStart")
    s = wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"] and s["drawn"] > 0, what="the new box")
    assert page.evaluate("window.basinviz.scene.domain") == [[-0.5] * 3, [1.8, 1.8, 1.0]]
    # the surfaces are inside the new box, and reach its top face
    zmax = page.evaluate("""() => { let z = -1e9; for (const m of window.basinviz.scene.meshes.values()) {
        m.geometry.computeBoundingBox(); const b = m.geometry.boundingBox.clone().applyMatrix4(m.matrixWorld);
        z = Math.max(z, b.max.z); } return z; }""")
    assert 0.9 < zmax <= 1.0 + 1e-6, zmax
    assert url_state(page)["domain"] == [[-0.5] * 3, [1.8, 1.8, 1.0]]
    # lo >= hi is refused in the page with the reason; nothing restarts
    lo_z = page.locator('#domainInputs input[data-axis="2"][data-side="0"]')
    lo_z.fill("1.2")
    assert "lo < hi needed on q3" in page.locator("#startErr").inner_text()  # the system's variable
    assert page.locator("#btnStart").is_disabled()
    assert "bad" in lo_z.get_attribute("class")
    time.sleep(0.5)
    assert stats(page)["generation"] == g0 + 1 and stats(page)["triangles"] == s["triangles"]
    lo_z.fill("-0.5")
    assert page.locator("#btnStart").is_enabled() and page.locator("#startErr").is_hidden()
    assert page.errors == []


# ----------------------------------------------------------------------------- refinement sliders, progress
def test_max_level_slider_restarts_and_ends_at_that_level(page, server):
    log = ws_log(page)
    s4 = open_done(page, server)
    assert page.locator("#sLevel").inner_text() == "4 / 4"
    g0 = s4["generation"]
    page.locator("#inLevel").fill("5")  # 'input' and 'change', as a drag ends
    assert page.locator("#oLevel").inner_text() == "5"
    s5 = wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"], timeout=90, what="level 5")
    assert s5["level"] == 5 and s5["triangles"] > 1.5 * s4["triangles"]
    started = [m for m in log["recv"] if m.get("type") == "started"]
    assert started[-1]["settings"]["max_level"] == 5
    # the progress panel tells the same story
    assert page.locator("#sLevel").inner_text() == "5 / 5"
    assert page.locator("#sStatus").inner_text() == "done"
    assert page.locator("#sTri").inner_text() == f"{s5['triangles']:,}"
    assert "B/tri" in page.locator("#sBytes").inner_text()
    assert page.evaluate("document.querySelector('#progBar').style.width") == "100%"
    assert url_state(page)["settings"]["max_level"] == 5
    assert page.errors == []


def test_smoothing_and_edge_search_apply_in_place_and_curvature_restarts_with_its_value(page, server):
    log = ws_log(page)
    s0 = open_done(page, server)
    page.uncheck("#showGlyphs")
    img0 = gl_image(page)
    g = s0["generation"]
    results = {}
    for sel, value, key in (("#inSmooth", "0.5", "smoothing"), ("#inEdge", "2", "edge_search"), ("#inCurv", "90", "curvature")):
        n_state = sum(1 for m in log["recv"] if m.get("type") == "state" and "settings" in m)
        page.locator(sel).fill(value)
        if key == "curvature":  # refinement decisions change: a new run
            g += 1
            results[key] = wait_for(page, lambda s: s["generation"] == g and s["done"] and s["drawn"] > 0, timeout=90, what=key)
            started = [m for m in log["recv"] if m.get("type") == "started"][-1]
            assert started["generation"] == g and started["settings"][key] == float(value), started["settings"]
        else:  # only vertex positions change: the same run, its surface triangulated anew (issue 15)
            t0 = time.time()
            while not [m for m in log["recv"] if m.get("type") == "state" and "settings" in m][n_state:]:
                assert time.time() - t0 < 60, f"no settings state after {key}"
                page.wait_for_timeout(100)
            st = [m for m in log["recv"] if m.get("type") == "state" and "settings" in m][-1]
            assert st["settings"][key] == float(value), st["settings"]
            settle(page)
            results[key] = wait_for(page, lambda s: s["done"] and s["drawn"] > 0, timeout=90, what=key)
            assert results[key]["generation"] == g
        if key == "smoothing":  # smoothed vertices: the picture changes
            settle(page)
            diff = np.abs(gl_image(page) - img0).sum(axis=2) > 30
            assert diff.mean() > 0.01, diff.mean()
    assert page.locator("#oSmooth").inner_text() == "0.50" and page.locator("#oCurv").inner_text() == "90°"
    # a higher curvature threshold refines less (§3.1.1): fewer triangles than at 20°
    assert results["curvature"]["triangles"] < 0.9 * results["edge_search"]["triangles"], results
    assert page.errors == []


# ----------------------------------------------------------------------------- canvas
def test_rotate_pan_zoom_and_the_view_direction_sent(page, server):
    log = ws_log(page)
    open_done(page, server)
    page.uncheck("#showGlyphs")
    d0 = np.array(page.evaluate("window.basinviz.scene.viewDir()"))
    img0 = gl_image(page)
    box = page.locator("#gl").bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    # rotate (left drag)
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx + 200, cy, steps=10)
    page.mouse.up()
    camera_still(page)  # damping
    d1 = np.array(page.evaluate("window.basinviz.scene.viewDir()"))
    assert np.degrees(np.arccos(np.clip(d0 @ d1, -1, 1))) > 20
    t0 = time.time()  # the 'view' message is throttled (250 ms): the last one sent is the camera's at rest
    while True:
        views = [np.array(m["dir"]) for m in log["sent"] if m.get("type") == "view"]
        if (views and np.allclose(views[-1], d1, atol=0.02)) or time.time() - t0 > 5:
            break
        page.wait_for_timeout(100)
    assert views and np.allclose(views[-1], d1, atol=0.02), (views[-1:], d1)
    img1 = gl_image(page)
    assert (np.abs(img1 - img0).sum(axis=2) > 30).mean() > 0.05
    assert np.allclose(url_state(page)["cam"][:3], page.evaluate("window.basinviz.scene.camera.position.toArray()"), atol=0.05)
    # zoom in (wheel): the model covers more of the view
    page.mouse.move(cx, cy)
    for _ in range(3):
        page.mouse.wheel(0, -300)
    page.wait_for_timeout(600)
    assert lit(gl_image(page)).mean() > lit(img1).mean() * 1.1
    # pan (right drag): the target moves, the direction does not
    t0 = np.array(page.evaluate("window.basinviz.scene.controls.target.toArray()"))
    d2 = np.array(page.evaluate("window.basinviz.scene.viewDir()"))
    page.mouse.move(cx, cy)
    page.mouse.down(button="right")
    page.mouse.move(cx + 120, cy + 60, steps=8)
    page.mouse.up(button="right")
    page.wait_for_timeout(600)
    t1 = np.array(page.evaluate("window.basinviz.scene.controls.target.toArray()"))
    assert np.linalg.norm(t1 - t0) > 0.05
    assert np.allclose(page.evaluate("window.basinviz.scene.viewDir()"), d2, atol=0.02)
    assert page.errors == []


def test_click_on_a_surface_shows_its_orbit(page, server):
    log = ws_log(page)
    open_done(page, server)
    page.uncheck("#showGlyphs")
    # click the middle of the model (rendered pixels near the canvas centre)
    img = lit(gl_image(page))
    box = page.locator("#gl").bounding_box()
    ys, xs = np.nonzero(img)
    cy, cx = int(np.median(ys)), int(np.median(xs))
    page.mouse.click(box["x"] + cx, box["y"] + cy)
    page.wait_for_function("window.basinviz.scene.orbitGroup.children.length > 0", timeout=15000)
    pick = [m for m in log["sent"] if m.get("type") == "pick"][-1]
    orbit = [m for m in log["recv"] if m.get("type") == "orbit"][-1]
    assert np.allclose(orbit["start"], pick["point"], atol=1e-5)
    assert orbit["points"][0] == pytest.approx(pick["point"], abs=1e-5)
    toast = page.locator("#toast").inner_text()
    assert toast.startswith("orbit of (") and "points →" in toast
    # the picked point is on a drawn surface: inside the domain
    assert all(-0.5 - 1e-6 <= v <= 1.8 + 1e-6 for v in pick["point"])
    assert page.errors == []


# ----------------------------------------------------------------------------- connection
def test_connection_pill_goes_offline_and_the_page_recovers(browser, bundle, tmp_path, monkeypatch):
    d = tmp_path / "data"
    d.mkdir()
    srv = conftest.ServerProcess(d, max_level=5)
    ctx = browser.new_context(viewport={"width": 1000, "height": 700})
    pg = ctx.new_page()
    errors = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    try:
        pg.goto(view_url(srv, settings={**L4, "max_level": 3}))
        wait_for(pg, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="the first model")
        assert pg.locator("#conn").inner_text() == "connected"
        sid = pg.evaluate("window.basinviz.session()")
        srv.stop()
        pg.wait_for_function("document.querySelector('#conn').textContent === 'offline'", timeout=15000)
        assert "off" in pg.locator("#conn").get_attribute("class")
        # the same address comes back (a restarted server)
        port = srv.port
        monkeypatch.setattr(conftest, "free_port", lambda: port)
        srv = conftest.ServerProcess(d, max_level=5)
        pg.wait_for_function("document.querySelector('#conn').textContent === 'connected'", timeout=30000)
        assert "on" in pg.locator("#conn").get_attribute("class")
        # a new session computes the model again
        pg.wait_for_function(f"window.basinviz.session() && window.basinviz.session() !== {json.dumps(sid)}", timeout=10000)
        s = wait_for(pg, lambda s: s["done"] and s["drawn"] > 0, timeout=120, what="the model after reconnecting")
        assert s["level"] == 3
        assert errors == []
    finally:
        ctx.close()
        srv.stop()


def test_a_link_opened_in_the_same_tab_applies_its_view(page, server):
    """Only the fragment differs from the open page: the browser does not reload by itself."""
    open_done(page, server)
    sid = page.evaluate("window.basinviz.session()")
    page.goto(view_url(server, settings={**L4, "max_level": 3}, boundary="off", slice={"axis": 1, "at": 0.5, "on": 0, "clip": 0}))
    page.wait_for_function(f"window.basinviz && window.basinviz.session() && window.basinviz.session() !== {json.dumps(sid)}",
                           timeout=20000)
    s = wait_for(page, lambda s: s["done"] and s["drawn"] > 0, what="the linked model")
    assert s["level"] == 3
    assert page.locator("#boundaryMode").input_value() == "off"
    assert page.locator("#sliceAxis").input_value() == "1"
    assert page.errors == []


# ----------------------------------------------------------------------------- fixes found by these tests
def test_clip_from_the_url_is_at_the_stored_position(page, server):
    # a link with clipping on and the plane not shown clips at its position, not at the domain's bottom
    open_done(page, server, boundary="off", slice={"axis": 2, "at": 0.7, "on": 0, "clip": 1})
    page.uncheck("#showGlyphs")
    dom = page.evaluate("window.basinviz.scene.domain")
    c = page.evaluate("window.basinviz.scene.clipPlane.constant")
    assert abs(c - (dom[0][2] + 0.7 * (dom[1][2] - dom[0][2]))) < 1e-6, (dom, c)
    a = lit(gl_image(page)).mean()
    page.locator("#inSlice").fill("0.702")
    page.locator("#inSlice").fill("0.7")
    b = lit(gl_image(page)).mean()
    assert a > 0.02 and abs(a - b) < 0.01, (a, b)  # touching the slider changes nothing


def test_clip_plane_follows_a_new_domain(page, server):
    open_done(page, server, boundary="off")
    page.check("#clipOn")
    page.locator("#inSlice").fill("0.5")
    g0 = stats(page)["generation"]
    page.select_option("#sysSelect", "torus")
    wait_for(page, lambda s: s["generation"] == g0 + 1 and s["done"] and s["drawn"] > 0, timeout=90, what="torus")
    dom = page.evaluate("window.basinviz.scene.domain")
    c = page.evaluate("window.basinviz.scene.clipPlane.constant")
    assert abs(c - (dom[0][2] + 0.5 * (dom[1][2] - dom[0][2]))) < 1e-6, (dom, c)
    # and the torus is drawn clipped there: seen from the side (z up), its upper half is gone and the
    # cut face's cap is edge-on, so about half of its pixels go (without clipping none would)
    page.uncheck("#showGlyphs")
    page.uncheck("#showAxes")
    page.evaluate("""() => { const s = window.basinviz.scene; s.camera.position.set(4, 0, 0);
        s.controls.target.set(0, 0, 0); s.controls.update(); s.invalidate(); }""")
    clipped = lit(gl_image(page)).mean()
    page.uncheck("#clipOn")
    whole = lit(gl_image(page)).mean()
    assert 0.002 < clipped < 0.75 * whole, (clipped, whole)
    assert page.errors == []


def test_transparent_boundary_dims_at_the_default_opacities(page, server):
    open_done(page, server)
    page.uncheck("#showGlyphs")
    on = gl_image(page)
    page.select_option("#boundaryMode", "transparent")
    tr = gl_image(page)
    changed = (np.abs(tr - on).sum(axis=2) > 30).mean()
    assert changed > 0.05, changed
    assert np.abs(tr - BG).sum(axis=2).mean() < np.abs(on - BG).sum(axis=2).mean()  # dimmer, not brighter


def test_first_start_asks_for_the_linked_camera_view(page, server):
    log = ws_log(page)
    cam = [-2.5, 0.65, 0.65, 0.65, 0.65, 0.65]  # looking along +x
    open_done(page, server, cam=cam)
    start = next(m for m in log["sent"] if m.get("type") == "start")
    assert np.allclose(start["view"], [1, 0, 0], atol=1e-3), start["view"]


def test_progress_bar_follows_the_work_done(page, server):
    # λ = 0.43 is not in the store; the bar moves with the server's estimate while the level lags
    log = ws_log(page)
    page.goto(view_url(server, params={"lam": 0.43}, settings={**L4, "max_level": 6}))
    widths = []
    t0 = time.time()
    while time.time() - t0 < 120:
        s = stats(page)
        widths.append(float(page.evaluate("document.querySelector('#progBar').style.width || '0%'").rstrip("%")))
        if s["done"]:
            break
        time.sleep(0.1)
    assert stats(page)["done"] and widths[-1] == 100.0
    works = [m["work"] for m in log["recv"] if m.get("type") == "progress" and "work" in m]
    assert works and all(b >= a for a, b in zip(works, works[1:])) and works[-1] == 1.0
    mid = [w for w in widths[:-1] if 0 < w < 100]
    assert len(set(mid)) >= 2, widths  # the bar stands part-way at several places before the end
    assert all(b >= a for a, b in zip(widths, widths[1:]))


def test_software_webgl_is_detected_drawn_plainly_and_only_on_demand(page, server):
    """Headless chromium draws WebGL with SwiftShader, on the CPU: the page says so (scene.software, the renderer
    string), draws without multisampling at pixel ratio 1 with the drawing buffer not kept (each kept copy waits
    for the raster), and an idle view draws next to nothing. ``?gl=gpu`` forces the GPU path on the same browser."""
    open_done(page, server)
    mode = "({soft: window.basinviz.scene.software, name: window.basinviz.scene.gpuName, ratio: window.basinviz.scene.renderer.getPixelRatio(), attr: window.basinviz.scene.renderer.getContext().getContextAttributes()})"
    m = page.evaluate(mode)
    assert m["soft"] and "swiftshader" in m["name"].lower(), m
    assert m["attr"]["antialias"] is False and m["attr"]["preserveDrawingBuffer"] is False and m["ratio"] == 1, m
    # idle: the model is drawn; what is left are idle redraws, at most every max(500 ms, 20 x a frame's cost)
    page.wait_for_timeout(800)
    f0 = page.evaluate("window.basinviz.scene.frames")
    page.wait_for_timeout(3000)
    idle = page.evaluate("window.basinviz.scene.frames") - f0
    assert idle <= 6, idle  # drawing every animation frame would be ~180
    # a camera move draws at once
    page.evaluate("(() => { const s = window.basinviz.scene; s.camera.position.multiplyScalar(1.1); s.invalidate(); })()")
    page.wait_for_function(f"window.basinviz.scene.frames > {f0 + idle}", timeout=5000)
    assert lit(gl_image(page)).mean() > 0.05  # the view is drawn (composited from the unpreserved buffer)
    url = page.url.replace("/#", "/?gl=gpu#")
    page.goto(url)
    wait_for(page, lambda s: s["drawn"] > 0, timeout=90, what="the model on the GPU path")
    g = page.evaluate(mode)
    assert not g["soft"] and g["attr"]["antialias"] is True and g["attr"]["preserveDrawingBuffer"] is True, g
    assert page.errors == []


def test_a_picture_drawn_in_slices_is_the_picture_drawn_at_once(page, server):
    """On a software rasteriser a big model is drawn over several frames into an offscreen target (progressive.js)
    and then shown: the shown picture is the one a direct draw gives (colours encoded and blended as on the
    canvas, every step in three.js's order: opaque surfaces, box and caps, transparent surfaces, glyphs, axes).
    Slices are made small here so that a level-4 model takes many; with clipping and caps on, one basin
    transparent. Both pictures as the page shows them (screenshots: the same compositing)."""
    open_done(page, server)
    page.check("#clipOn")
    page.locator('#legend tbody tr[data-label="0"] input[type=range]').fill("0.4")
    scene = "window.basinviz.scene"
    page.evaluate(f"(() => {{ const s = {scene}; s.progressive.maxSlice = 1500; s.invalidate(); }})()")
    page.wait_for_function(f"{scene}.progressive.passes > 0 && !{scene}.progressive.active"
                           f" && {scene}.progressive.lastPass.slices >= 4", timeout=30000)
    sliced = gl_image(page)
    f = page.evaluate(f"{scene}.frames")
    page.evaluate(f"(() => {{ const s = {scene}; s.progressive.maxSlice = Infinity; s.invalidate(); }})()")
    page.wait_for_function(f"{scene}.frames > {f} && !{scene}.progressive.active && {scene}.progressive.lastPass.slices === 0",
                           timeout=30000)  # drawn at once
    direct = gl_image(page)
    assert lit(direct).mean() > 0.05
    differ = (np.abs(sliced - direct).sum(axis=2) > 40).mean()
    assert differ < 0.01, differ
    assert page.errors == []
