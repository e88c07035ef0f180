"""A readable 3D view (issue 15): palette colours for every label, ticked and named axes, the orientation
triad and the scale bar, glyphs, cutting-plane caps, figure export, the slice panel's rough edges.

Each test drives the page against a real server (tests/conftest.py) and checks pixels, downloads or the
messages; levels stay at 4 so software WebGL keeps up.
"""
from __future__ import annotations

import numpy as np
import pytest

from basinviz import palette
from test_browser_features import BG, L4, gl_image, hue_pixels, legend_colours, lit, open_done, page, url_state, ws_log  # noqa: F401

pytestmark = pytest.mark.browser


def project(pg, expr):
    """Canvas pixel positions [x, y] of the world points that the JS expression ``expr`` lists."""
    return pg.evaluate(f"""() => {{ const sc = window.basinviz.scene, r = sc.canvas.getBoundingClientRect();
        sc.camera.updateMatrixWorld();
        return ({expr}).map(p => {{ const v = p.clone().project(sc.camera);
            return [(v.x + 1) / 2 * r.width, (1 - v.y) / 2 * r.height]; }}); }}""")


def window_lit(img, x, y, r=9) -> int:
    h, w = img.shape[:2]
    x, y = int(round(x)), int(round(y))
    win = img[max(0, y - r):min(h, y + r + 1), max(0, x - r):min(w, x + r + 1)]
    return int((np.abs(win - BG).sum(axis=2) > 60).sum())


# ----------------------------------------------------------------------------- colours
def nearest_colours(img, cols) -> list[int]:
    """Per colour, the saturated pixels whose RGB direction (shading scales it) is nearest to it."""
    x = img.reshape(-1, 3).astype(float)
    sat = (x.max(axis=1) - x.min(axis=1)) > 40
    d = x[sat] / np.linalg.norm(x[sat], axis=1, keepdims=True)
    ref = np.array([palette.hex_rgb(c) for c in cols], float)
    ref /= np.linalg.norm(ref, axis=1, keepdims=True)
    near = np.argmax(d @ ref.T, axis=1)
    return [int((near == k).sum()) for k in range(len(cols))]


def test_analytic_field_basins_get_distinct_palette_colours_everywhere_on_the_page(page, server):
    log = ws_log(page)
    open_done(page, server, system="voronoi")
    hello = next(m for m in log["recv"] if m.get("type") == "hello")
    assert hello["palette"] == palette.palette_json()
    cols = legend_colours(page)
    assert {L: cols[L] for L in range(5)} == {L: palette.color(L) for L in range(5)}
    assert len(set(cols.values())) == len(cols)
    # the surfaces are drawn in those colours: each cell alone and opaque shows its own hue (shading changes
    # brightness, not hue), and no other cell's
    for L in range(5):
        for k in range(5):
            row = page.locator(f'#legend tbody tr[data-label="{k}"]')
            row.locator("input[type=range]").fill("1" if k == L else "0")
        seen = nearest_colours(gl_image(page), [palette.color(k) for k in range(5)])
        assert seen[L] > 3000 and all(seen[k] < 0.35 * seen[L] for k in range(5) if k != L), (L, seen)
    for k in range(5):
        page.locator(f'#legend tbody tr[data-label="{k}"] input[type=range]').fill("0.3")
    # and so is the slice panel: the preview's pixels are legend colours
    page.check("#sliceOn")
    page.wait_for_function("window.basinviz && document.querySelector('#sliceInfo').textContent.includes('preview')",
                           timeout=20000)
    from test_browser_features import slice_pixels

    px = {tuple(int(v) for v in c) for c in slice_pixels(page).reshape(-1, 3)}
    assert sum(palette.rgb(L) in px for L in range(5)) >= 4
    assert page.errors == []


def test_diverged_has_the_palette_colour_on_the_page(page, server):
    open_done(page, server)
    row = page.locator('#legend tr[data-label="-1"] .swatch')
    rgb = page.evaluate("(el) => getComputedStyle(el).backgroundColor", row.element_handle())
    assert rgb == "rgb({}, {}, {})".format(*palette.rgb(-1))
    # the junction row says what it is (Game3D's junction cells leave not-defined regions at level 4)
    page.wait_for_function("document.querySelector('#legend tr[data-label=\"-4\"]') !== null", timeout=5000)
    title = page.locator('#legend tr[data-label="-4"] td.name').get_attribute("title")
    assert "§2.2" in title and "not a basin" in title
    assert "admissible box" in page.locator('#legend tr[data-label="-1"] td.name').get_attribute("title")


# ----------------------------------------------------------------------------- axes, triad, scale
def test_axes_have_ticks_and_the_systems_variable_names_with_a_triad_and_a_scale(page, server):
    open_done(page, server, boundary="off")
    page.uncheck("#showGlyphs")
    labels = page.evaluate("window.basinviz.scene.axes.labels()")
    names = [t["text"] for t in labels if t["name"]]
    assert names == ["q1", "q2", "q3"]  # Game3D's variables, not x, y, z
    ticks = [t["text"] for t in labels if not t["name"]]
    for v in ("-0.5", "0", "0.5", "1", "1.5"):  # domain [-0.5, 1.8]
        assert ticks.count(v) == 3, (v, ticks)
    on = gl_image(page)
    # every tick label and axis name is drawn where its sprite projects (on the canvas)
    sprites = project(page, "sc.axes.group.children.flatMap(g => g.children.filter(c => c.isSprite)"
                            ".map(c => c.getWorldPosition(c.position.clone())))")
    h, w = on.shape[:2]
    inside = [(x, y) for x, y in sprites if 10 < x < w - 10 and 10 < y < h - 10]
    assert len(inside) >= 0.8 * len(sprites)
    # z is up: the z axis' tick labels climb the screen as the values grow
    zt = project(page, "sc.axes.axes[2].children.filter(c => c.isSprite && !c.userData.axisName)"
                       ".map(c => c.getWorldPosition(c.position.clone()))")
    assert all(a[1] > b[1] for a, b in zip(zt, zt[1:])), zt
    page.uncheck("#showAxes")
    off = gl_image(page)
    drawn = [window_lit(on, x, y) > window_lit(off, x, y) + 3 for x, y in inside]
    assert np.mean(drawn) > 0.85, drawn
    # the triad sits in the lower-left corner and goes with the axes
    corner_on, corner_off = lit(on[-100:, :100]).sum(), lit(off[-100:, :100]).sum()
    assert corner_on > corner_off + 150, (corner_on, corner_off)
    assert not page.locator("#scalebar").is_visible()
    assert url_state(page)["axes"] == 0
    page.check("#showAxes")
    # the scale bar: a round length whose width matches the camera; zooming in makes the same length wider
    sb = page.locator("#scalebar")
    assert sb.is_visible()
    before = page.evaluate("window.basinviz.scene.scale()")
    text = sb.inner_text().strip()
    assert float(text) == pytest.approx(before["length"])
    assert 40 < sb.locator(".bar").bounding_box()["width"] < 200
    page.mouse.move(500, 340)
    for _ in range(3):
        page.mouse.wheel(0, -300)
        page.wait_for_timeout(150)
    page.wait_for_timeout(1200)
    after = page.evaluate("window.basinviz.scene.scale()")
    assert after["px"] / after["length"] > 1.3 * before["px"] / before["length"], (before, after)
    assert page.errors == []


# ----------------------------------------------------------------------------- glyphs
def rims(img, x, y, r=8) -> int:
    """White pixels of a glyph's rim around (x, y)."""
    w = img[int(y) - r:int(y) + r + 1, int(x) - r:int(x) + r + 1]
    return int((w.min(axis=2) > 200).sum())


def glyph_points(pg):
    """[(attractor id, x, y)] of the fixed-point glyphs on the canvas."""
    ids = pg.evaluate("window.basinviz.scene.glyphs.children.filter(c => c.type === 'Mesh' && !c.userData.ghost)"
                      ".map(c => c.userData.attractor)")
    xy = project(pg, "sc.glyphs.children.filter(c => c.type === 'Mesh' && !c.userData.ghost).map(c => c.position)")
    return [(i, x, y) for i, (x, y) in zip(ids, xy)]

def test_attractors_outside_the_domain_are_drawn_hollow_with_a_leader_and_named_so(page, server):
    """Sierpinski's fixed points (0, 0, ±0.8) lie outside its box (z in [-0.5, 0.5]): no solid glyph with a white
    rim (which reads as a point inside), a hollow cage of three circles with a dashed line to the nearest point of the box,
    and the legend rows say "outside the domain"; Game3D's fixed points, inside, keep their solid glyphs."""
    open_done(page, server, system="sierpinski", boundary="off")
    names = page.locator("#legend tbody td.name").all_inner_texts()
    assert len(names) == 2 and all(n.endswith("· outside the domain") for n in names), names
    assert "outside the domain box" in page.locator("#legend tbody td.name").first.get_attribute("title")
    g = page.evaluate("""() => { const sc = window.basinviz.scene, [lo, hi] = sc.domain;
        const solid = sc.glyphs.children.filter(c => !c.userData.ghost);
        return solid.map(c => ({ type: c.type, outside: !!c.userData.outside, leader: !!c.userData.leader,
          hollow: c.type === 'Group' && c.children.length === 3 && c.children.every(l => l.type === 'LineLoop'),
          filled: c.type === 'Mesh' || c.children.some(l => l.type === 'Mesh'),
          ends: c.userData.leader ? [0, 1].map(i => [0, 1, 2].map(k => c.geometry.attributes.position.array[3 * i + k]))
            : null, lo, hi })); }""")
    cages = [c for c in g if c["outside"] and not c["leader"]]
    leaders = [c for c in g if c["leader"]]
    assert len(g) == 4 and len(cages) == 2 and all(c["hollow"] and not c["filled"] for c in cages), g
    assert len(leaders) == 2
    lo, hi = g[0]["lo"], g[0]["hi"]
    for c in leaders:
        p, q = c["ends"]
        assert abs(abs(p[2]) - 0.8) < 1e-6 and q[2] == pytest.approx(0.5 if p[2] > 0 else -0.5)  # to the face
        assert all(lo[k] - 1e-6 <= q[k] <= hi[k] + 1e-6 for k in range(3))
    # on the screen: the glyph is drawn (pixels change with the toggle) but has no white rim
    pts = project(page, "sc.glyphs.children.filter(c => c.type === 'Group' && !c.userData.ghost).map(c => c.position)")
    on = gl_image(page)
    page.uncheck("#showGlyphs")
    off = gl_image(page)
    for x, y in pts:
        win = (slice(int(y) - 6, int(y) + 7), slice(int(x) - 6, int(x) + 7))
        assert rims(on, x, y) == 0 and np.abs(on[win].astype(int) - off[win]).sum(axis=2).max() > 60, (x, y)
    assert page.errors == []
    # a system whose attractors lie inside: solid glyphs, and no row says "outside"
    page.goto("about:blank")  # a URL differing only in its #fragment would navigate inside the same document
    open_done(page, server)
    assert not any("outside" in n for n in page.locator("#legend tbody td.name").all_inner_texts())
    assert page.evaluate("window.basinviz.scene.glyphs.children.every(c => !c.userData.outside)")



def test_glyphs_are_hidden_by_opaque_surfaces_shown_faintly_and_clipped(page, server):
    open_done(page, server, boundary="off")
    pts = glyph_points(page)
    assert sorted(i for i, _, _ in pts) == [0, 1, 2, 3]
    opaque = [i for i in range(4)
              if page.locator(f'#legend tbody tr[data-label="{i}"] input[type=range]').input_value() == "1"]
    assert opaque  # Game3D's three small basins are opaque by default
    on = gl_image(page)
    page.uncheck("#showGlyphs")
    off = gl_image(page)
    page.check("#showGlyphs")
    def alone(i, x, y):  # no other glyph's rim within the window
        return all(j == i or np.hypot(x - u, y - v) > 22 for j, u, v in pts)
    checked = 0
    for i, x, y in pts:
        if i in opaque and alone(i, x, y):
            checked += 1
            # inside its opaque basin: no white rim drawn over the surface, only a faint ghost of the glyph
            assert rims(on, x, y) == 0, (i, x, y)
            win = (slice(int(y) - 4, int(y) + 5), slice(int(x) - 4, int(x) + 5))
            assert 3 < np.abs(on[win] - off[win]).mean() < 60, i
        elif i not in opaque:  # in a transparent basin (it may touch a neighbouring opaque one)
            assert rims(on, x, y) > 8, (i, x, y)
    assert checked >= 2
    # with the basins hidden every glyph shows; the cutting plane clips them like the surfaces
    for i in opaque:
        page.locator(f'#legend tbody tr[data-label="{i}"] .swatch').click()
    bare = gl_image(page)
    for i, x, y in pts:
        assert rims(bare, x, y) > 8, (i, x, y)
    page.check("#clipOn")
    page.locator("#inSlice").fill("0.3")      # z < 0.19 kept; the fixed points lie at z >= 0.546
    clipped = gl_image(page)
    for i, x, y in pts:
        assert rims(clipped, x, y) == 0 and np.abs(clipped[int(y), int(x)] - bare[int(y), int(x)]).sum() > 30, i
    page.locator("#inSlice").fill("0.95")     # z < 1.685 kept: all of them again
    kept = gl_image(page)
    for i, x, y in pts:
        assert rims(kept, x, y) > 8, (i, x, y)
    assert page.errors == []


HENON = {"mode": "custom", "custom": {"eq": "x' = a - y**2 - b*z\ny' = x\nz' = y", "params": "a = 1.76, b = 0.1",
                                      "kind": "map"}, "domain": [[-2, -2, -2], [2, 2, 2]]}


def test_a_chaotic_set_is_a_light_cloud_of_small_points(page, server):
    open_done(page, server, **HENON, boundary="off", timeout=150)
    g = page.evaluate("""window.basinviz.scene.glyphs.children.map(c => ({type: c.type, kind: c.userData.kind,
        ghost: c.userData.ghost, n: c.geometry.attributes.position.count, size: c.material.size,
        opacity: c.material.opacity, depthTest: c.material.depthTest}))""")
    chaotic = [c for c in g if c["kind"] == "chaotic/other"]
    assert chaotic and all(c["type"] == "Points" for c in chaotic)  # no spheres, no rims
    diag = page.evaluate("window.basinviz.scene.diag")
    assert all(c["n"] > 10 and c["size"] < 0.01 * diag and c["depthTest"] for c in chaotic)
    # the cloud covers little of the view: far fewer changed pixels than the sphere glyphs of Game3D's 4 points
    page.locator('#legend tbody tr[data-label="0"] .swatch').click()   # hide the set's basin: the cloud is bare
    on = gl_image(page)
    page.uncheck("#showGlyphs")
    off = gl_image(page)
    changed = (np.abs(on - off).sum(axis=2) > 40).sum()
    assert 0 < changed < 0.004 * on.shape[0] * on.shape[1], changed
    assert page.errors == []


# ----------------------------------------------------------------------------- cutting-plane caps
def _hue_of(rgb):
    from test_browser_features import _hsv

    h, s, v = _hsv(np.asarray(rgb, float).reshape(1, 1, 3))
    return float(h[0, 0]), float(s[0, 0]), float(v[0, 0])


def test_clip_caps_the_cut_basins_in_their_colours(page, server):
    import base64

    log = ws_log(page)
    open_done(page, server, slice={"axis": 2, "at": 0.6, "on": 1, "clip": 1})
    page.uncheck("#showGlyphs")
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('preview')", timeout=20000)
    m = [x for x in log["recv"] if x.get("type") == "slice"][-1]
    n = m["res"]
    labels = np.frombuffer(base64.b64decode(m["labels"]), np.int16).reshape(n, n)  # [v, u], row 0 at v = lo
    page.uncheck("#sliceOn")          # no textured plane: what shows on the plane now are the caps
    opaque = [k for k in (0, 1, 2, 3)
              if page.locator(f'#legend tbody tr[data-label="{k}"] input[type=range]').input_value() == "1"]
    assert page.evaluate("window.basinviz.scene.caps.labels()") == sorted({-1, *range(4)} & set(np.unique(labels).tolist()))
    # look down onto the plane (z up), almost vertically
    page.evaluate("""() => { const sc = window.basinviz.scene, c = sc.center;
        sc.controls.target.copy(c);
        sc.camera.position.copy(c).add(c.clone().set(0.02, -0.3, 1).normalize().multiplyScalar(sc.diag * 1.5));
        sc.controls.update(); sc.invalidate(); }""")
    page.wait_for_timeout(600)
    img = gl_image(page)
    (lo, hi), z = m["domain"], None
    z = lo[2] + m["at"] * (hi[2] - lo[2])
    samples = []
    for j in range(8, n - 8, 12):
        for i in range(8, n - 8, 12):
            win = labels[j - 8:j + 9, i - 8:i + 9]
            L = int(labels[j, i])
            if L in opaque and (win == L).all():
                samples.append((L, lo[0] + (i + 0.5) / n * (hi[0] - lo[0]), lo[1] + (j + 0.5) / n * (hi[1] - lo[1])))
    assert len(samples) >= 8, len(samples)
    xy = project(page, "[" + ",".join(f"sc.center.clone().set({u}, {v}, {z})" for _, u, v in samples) + "]")
    good = 0
    for (L, _, _), (x, y) in zip(samples, xy):
        h, s, v = _hue_of(img[int(y), int(x)])
        want = _hue_of(palette.rgb(L))[0]
        good += abs((h - want + 180) % 360 - 180) < 20 and s > 0.25
    assert good >= 0.85 * len(samples), (good, len(samples))
    # caps off: the cut basins are open again (their colour leaves the plane), and the link keeps it
    page.uncheck("#capsOn")
    page.wait_for_timeout(300)
    assert page.evaluate("window.basinviz.scene.caps.labels()") == []
    img2 = gl_image(page)
    open_ = sum(abs((_hue_of(img2[int(y), int(x)])[0] - _hue_of(palette.rgb(L))[0] + 180) % 360 - 180) < 20
                and _hue_of(img2[int(y), int(x)])[1] > 0.25 for (L, _, _), (x, y) in zip(samples, xy))
    assert open_ < 0.5 * good, (open_, good)
    assert url_state(page)["slice"]["caps"] == 0
    page.check("#capsOn")
    # clip off: no caps
    page.uncheck("#clipOn")
    page.wait_for_timeout(300)
    assert page.evaluate("window.basinviz.scene.caps.labels()") == []
    assert page.errors == []


# ----------------------------------------------------------------------------- exports for papers
def test_figure_png_has_the_chosen_size_the_view_with_axes_and_the_legend(page, server, tmp_path):
    from PIL import Image

    open_done(page, server, system="voronoi")
    page.select_option("#figSize", "1600x1200")
    with page.expect_download(timeout=60000) as dl:
        page.click("#btnFigure")
    path = tmp_path / "fig.png"
    dl.value.save_as(path)
    fig = np.asarray(Image.open(path).convert("RGB")).astype(int)
    assert fig.shape == (1200, 1600, 3)
    # the legend column (right 27 %): one swatch of each shown basin's palette colour, exact
    legend = fig[:, int(1600 * 0.74):]
    for L in range(5):
        rgb = np.array(palette.rgb(L))
        assert (np.abs(legend - rgb).sum(axis=2) == 0).sum() > 150, L  # a filled square, not anti-aliasing
    # the view part: surfaces in the basin colours' hues, and the axes (light grey text) drawn at this size
    view = fig[60:, :int(1600 * 0.72)]
    assert sum(hue_pixels(view, palette.color(L), tol=10) > 2000 for L in range(5)) >= 3  # some blended
    grey = (np.abs(view - np.array([201, 209, 220])).sum(axis=2) < 30).sum()
    assert grey > 1500, grey  # tick labels and axis names (TEXT colour of axes.js)
    # the page's own canvas is back at its size afterwards
    size = page.evaluate("(() => { const c = window.basinviz.scene.canvas; return [c.width, c.height, c.clientWidth]; })()")
    assert size[0] == round(size[2] * page.evaluate("Math.min(window.devicePixelRatio || 1, 2)"))
    assert page.errors == []


def test_glb_download_names_the_system_parameters_and_attractors(page, server, tmp_path):
    from test_mesh_export import glb_json

    open_done(page, server)
    with page.expect_download(timeout=60000) as dl:
        page.click("#btnGlb")
    p = tmp_path / "m.glb"
    dl.value.save_as(p)
    doc = glb_json(p.read_bytes())
    ex = doc["scenes"][0]["extras"]
    assert ex["system"] == "game3d" and ex["parameters"]["mu1"] == pytest.approx(1.95)
    assert ex["variables"] == ["q1", "q2", "q3"] and ex["domain"] == [[-0.5] * 3, [1.8] * 3]
    names = [a["name"] for a in ex["attractors"]]
    assert len(names) == 4 and all(n.startswith("fixed point (") for n in names)
    assert [a["color"] for a in ex["attractors"]] == [palette.color(k) for k in range(4)]
    assert {m["extras"]["name"] for m in doc["meshes"]} >= set(names) | {"diverged"}
    assert page.errors == []


# ----------------------------------------------------------------------------- slice panel
def test_slice_panel_placeholder_variable_names_number_box_and_full_slice_kept_when_clipping(page, server):
    from test_browser_features import slice_pixels

    log = ws_log(page)
    open_done(page, server)
    # before 'show': a panel-coloured placeholder with a hint, not a black square
    px = slice_pixels(page)
    assert np.abs(px - np.array([34, 40, 51])).sum(axis=2).__lt__(10).mean() > 0.8
    assert (px.min(axis=2) > 100).sum() > 50  # the hint's text
    # the axes are the system's variables, with their ranges
    assert page.locator("#sliceU").inner_text().startswith("q1")
    assert "q2" in page.locator("#sliceV").inner_text() and "1.8" in page.locator("#sliceV").inner_text()
    assert [o.inner_text() for o in page.locator("#sliceAxis option").all()] == ["q1", "q2", "q3"]
    page.select_option("#sliceAxis", "0")
    assert page.locator("#sliceU").inner_text().startswith("q2") and "q3" in page.locator("#sliceV").inner_text()
    assert page.locator("#sliceName").inner_text() == "q1"
    # the number box sets an exact position; one outside the domain is refused with a message
    page.check("#sliceOn")
    page.locator("#numSlice").fill("1.2")
    page.locator("#numSlice").press("Enter")
    assert float(page.locator("#oSlice").inner_text()) == pytest.approx(1.2, abs=1e-4)
    assert float(page.locator("#inSlice").input_value()) == pytest.approx((1.2 + 0.5) / 2.3, abs=1e-9)
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('preview')", timeout=20000)
    assert any(m.get("type") == "slice_preview" and m["axis"] == 0 and abs(m["at"] - 1.7 / 2.3) < 1e-9 for m in log["sent"])
    page.locator("#numSlice").fill("5")
    page.locator("#numSlice").press("Enter")
    assert "bad" in page.locator("#numSlice").get_attribute("class")
    assert "outside the domain" in page.locator("#toast").inner_text() and "q1 = 5" in page.locator("#toast").inner_text()
    assert float(page.locator("#oSlice").inner_text()) == pytest.approx(1.2, abs=1e-4)
    # a full slice is kept when 'clip' (or 'show') is ticked
    page.select_option("#sliceRes", "128")
    page.click("#btnFullSlice")
    page.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('full slice 128')", timeout=60000)
    full = slice_pixels(page)
    sent = sum(m.get("type") == "slice_preview" for m in log["sent"])
    page.check("#clipOn")
    page.uncheck("#sliceOn")
    page.check("#sliceOn")
    page.wait_for_timeout(2500)
    assert sum(m.get("type") == "slice_preview" for m in log["sent"]) == sent
    assert "full slice 128" in page.locator("#sliceInfo").inner_text()
    assert np.array_equal(slice_pixels(page), full)
    assert page.errors == []


def test_the_glyph_and_axes_toggles_are_kept_in_the_link(page, server):
    open_done(page, server)
    page.uncheck("#showGlyphs")
    page.uncheck("#showAxes")
    st = url_state(page)
    assert st["glyphs"] == 0 and st["axes"] == 0
    p2 = page.context.new_page()
    p2.goto(page.url)
    p2.wait_for_function("window.basinviz && window.basinviz.stats().done", timeout=60000)
    p2.wait_for_timeout(500)
    assert not p2.locator("#showGlyphs").is_checked() and not p2.locator("#showAxes").is_checked()
    assert p2.evaluate("[window.basinviz.scene.glyphs.visible, window.basinviz.scene.axes.group.visible]") == [False, False]
    p2.close()
