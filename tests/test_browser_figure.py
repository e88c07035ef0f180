"""The one-file figure (basinviz/figure.py, web/src/figure_page.js): written by ``basinviz export FILE.bvz --out
figure.html`` and by the web app's "Save figure", opened from a file:// URL with no server, in Debian's chromium."""
from __future__ import annotations

import base64
import io
import json

import numpy as np
import pytest
from PIL import Image

from conftest import browser_page

pytestmark = pytest.mark.browser

BG = np.array([0x0E, 0x11, 0x16])


@pytest.fixture(scope="module")
def cli_figure(tmp_path_factory, bundle):
    """Game3D level 6 at the web app's curvature (20°), computed and exported by the CLI."""
    from basinviz.cli import main

    d = tmp_path_factory.mktemp("figure")
    bvz, html = d / "g6.bvz", d / "g6.html"
    assert main(["compute", "game3d", "--level", "6", "--curvature", "20", "--out", str(bvz)]) == 0
    assert main(["export", str(bvz), "--out", str(html)]) == 0
    return bvz, html


def open_figure(pg, html):
    """Open the figure from disk and wait until its model is drawn; every request it makes is recorded."""
    pg.requests = []
    pg.on("request", lambda r: pg.requests.append(r.url))
    pg.goto(html.as_uri())
    pg.wait_for_function("window.basinviz && window.basinviz.stats().done && window.basinviz.stats().drawn > 0",
                         timeout=90000)
    return pg.evaluate("window.basinviz.stats()")


def canvas_pixels(pg, expr) -> np.ndarray:
    """The pixels of a canvas (read back in the page: no wait for the compositor on a loaded machine)."""
    url = pg.evaluate(f"({expr}).toDataURL('image/png')")
    return np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB"), np.int16)


def view_pixels(pg) -> np.ndarray:
    # rendered and read in one task: on a software rasteriser the view's drawing buffer is not preserved
    # (scene.js), so it is read before the page composites it
    return canvas_pixels(pg, "(() => { window.basinviz.scene.render(); return window.basinviz.scene.canvas; })()")


def lit(img) -> int:
    """Pixels that are not the view's background."""
    return int((np.abs(img - BG).sum(axis=2) > 40).sum())


def changed(a, b) -> int:
    return int((np.abs(a - b).sum(axis=2) > 40).sum())


def python_preview(r, axis, at, res):
    """The server's preview of the plane (refiner_engine.preview_slice: pixel centres)."""
    lo, hi = (np.asarray(v, np.float64) for v in r.spec.domain)
    ua, va = [k for k in range(3) if k != axis]
    du, dv = (hi[ua] - lo[ua]) / res, (hi[va] - lo[va]) / res
    ext = (lo[ua] + du / 2, hi[ua] - du / 2, lo[va] + dv / 2, hi[va] - dv / 2)
    return np.asarray(r.preview_slice(axis, float(lo[axis] + at * (hi[axis] - lo[axis])), res, ext), np.int16)


def test_cli_figure_opens_from_disk_without_a_server_and_its_controls_work(browser, cli_figure, tmp_path):
    import trimesh

    from basinviz.octree import bvz as bvzmod
    from basinviz.octree.export import model_mesh

    path, html = cli_figure
    r = bvzmod.load(path)
    with browser_page(browser, width=1280, height=800, accept_downloads=True) as pg:
        s = open_figure(pg, html)
        # the model as the CLI's exporter sees it: every triangle, decoded from the stored frames in the page
        assert s["drawn"] == s["triangles"] == model_mesh(r).n_faces
        assert s["decoder"] == "inline"
        assert all(u.startswith(("file:", "data:", "blob:")) for u in pg.requests), pg.requests
        rows = pg.locator("#legend tr[data-label]")
        labels = [int(x) for x in rows.evaluate_all("rs => rs.map(r => r.dataset.label)")]
        assert {0, 1, 2, 3, -1} <= set(labels)  # Game3D's four fixed points and the diverged region
        full = view_pixels(pg)
        assert lit(full) > 0.1 * full.shape[0] * full.shape[1]

        # legend visibility: every row hidden, then shown again
        for L in labels:
            pg.click(f"#legend tr[data-label='{L}'] .swatch")
        hidden = view_pixels(pg)
        assert lit(hidden) < 0.35 * lit(full)
        for L in labels:
            pg.click(f"#legend tr[data-label='{L}'] .swatch")
        assert changed(view_pixels(pg), full) < 0.02 * lit(full)

        # opacity of the largest (transparent by default) region, and the domain boundary mode
        big = max(labels, key=lambda L: pg.evaluate(f"window.basinviz.viewer.legend.fractions['{L}'] || 0"))
        pg.locator(f"#legend tr[data-label='{big}'] input").fill("1")
        opaque = view_pixels(pg)
        assert changed(opaque, full) > 0.05 * lit(full)
        pg.select_option("#boundaryMode", "off")
        assert changed(view_pixels(pg), opaque) > 0.05 * lit(full)
        pg.select_option("#boundaryMode", "on")

        # cutting plane: the page's own preview equals the server's, pixel for pixel, and shows the basins' colours
        pg.fill("#numSlice", "0.65")
        pg.press("#numSlice", "Enter")
        pg.check("#sliceOn")
        pg.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('preview')", timeout=60000)
        last = pg.evaluate("(() => { const l = window.basinviz.viewer.slice.last;"
                           " return {axis: l.axis, at: l.at, res: l.res, labels: Array.from(l.labels)}; })()")
        want = python_preview(r, last["axis"], last["at"], last["res"])
        got = np.asarray(last["labels"], np.int16).reshape(want.shape)
        assert last["axis"] == 2 and abs(last["at"] - (0.65 + 0.5) / 2.3) < 1e-9
        assert np.array_equal(got, want)
        img = canvas_pixels(pg, "document.querySelector('#slice2d')")
        cols = {tuple(c) for c in img.reshape(-1, 3)[:: 7].tolist()}
        for L in np.unique(want).tolist():
            hexc = pg.evaluate(f"window.basinviz.viewer.legend.color({L})").lstrip("#")
            rgb = tuple(int(hexc[i:i + 2], 16) for i in (0, 2, 4))
            assert any(max(abs(a - b) for a, b in zip(rgb, c)) <= 3 for c in cols), (L, hexc)
        # no classifier in a file: no full-slice button, and the panel says what needs a live session
        assert pg.locator("#btnFullSlice").count() == 0
        note = pg.locator("#viewNote").inner_text()
        assert "Full slices and orbits need the system's classifier" in note and "basinviz.show" in note
        before_clip = view_pixels(pg)
        pg.check("#clipOn")
        assert changed(view_pixels(pg), before_clip) > 0.05 * lit(full)

        # exports made in the page: Screenshot, Figure PNG, GLB, PLY
        with pg.expect_download() as dl:
            pg.click("#btnShot")
        dl.value.save_as(tmp_path / "s.png")
        assert Image.open(tmp_path / "s.png").size[0] > 400
        pg.select_option("#figSize", "1200x800")
        with pg.expect_download() as dl:
            pg.click("#btnFigure")
        dl.value.save_as(tmp_path / "f.png")
        assert Image.open(tmp_path / "f.png").size == (1200, 800)
        drawn_faces = pg.evaluate("[...window.basinviz.scene.meshes.values()]"
                                  ".reduce((n, m) => n + m.geometry.getAttribute('position').count / 3, 0)")
        with pg.expect_download() as dl:
            pg.click("#btnGlb")
        dl.value.save_as(tmp_path / "m.glb")
        assert (tmp_path / "m.glb").read_bytes()[:4] == b"glTF"
        scene = trimesh.load(tmp_path / "m.glb")
        assert sum(len(g.faces) for g in scene.geometry.values()) == drawn_faces
        names = " ".join(scene.geometry.keys()) + " ".join(n for n in scene.graph.nodes if isinstance(n, str))
        assert "fixed point" in names and "diverged" in names
        lo, hi = r.spec.domain
        b = scene.bounds
        assert np.allclose(b[0], lo, atol=1e-4) and np.allclose(b[1], hi, atol=1e-4)  # domain coordinates
        with pg.expect_download() as dl:
            pg.click("#btnPly")
        dl.value.save_as(tmp_path / "m.ply")
        ply = trimesh.load(tmp_path / "m.ply", process=False)
        assert len(ply.faces) == drawn_faces
        c0 = pg.evaluate("window.basinviz.viewer.legend.color(0)").lstrip("#")
        assert tuple(int(c0[i:i + 2], 16) for i in (0, 2, 4)) in {tuple(c[:3]) for c in ply.visual.vertex_colors.tolist()}
        assert all(u.startswith(("file:", "data:", "blob:")) for u in pg.requests), pg.requests
        pg.screenshot(path=str(tmp_path / "figure-page.png"))
        assert pg.errors == []


def test_the_view_saved_in_the_figure_is_restored(browser, cli_figure, tmp_path):
    """A figure written with a view state opens with that camera, plane and legend choices."""
    from basinviz.figure import write_figure
    from basinviz.octree import bvz as bvzmod

    path, _ = cli_figure
    r = bvzmod.load(path)
    view = {"cam": [3.5, -1.0, 2.0, 0.6, 0.6, 0.6], "slice": {"axis": 0, "at": 0.3, "on": 1, "clip": 0, "caps": 1},
            "boundary": "off", "glyphs": 0, "axes": 0, "legend": {"-1": {"visible": False}}}
    html = tmp_path / "v.html"
    write_figure(r, html, view=view)
    with browser_page(browser, width=1100, height=700) as pg:
        open_figure(pg, html)
        got = pg.evaluate("window.basinviz.viewer.viewState()")
        assert got["cam"] == pytest.approx(view["cam"], abs=1e-3)
        assert got["slice"]["axis"] == 0 and got["slice"]["at"] == pytest.approx(0.3) and got["slice"]["on"] == 1
        assert got["boundary"] == "off" and got["glyphs"] == 0 and got["axes"] == 0
        assert pg.evaluate("window.basinviz.viewer.visibleLabels()").count(-1) == 0
        pg.wait_for_function("document.querySelector('#sliceInfo').textContent.includes('preview')", timeout=60000)
        assert pg.evaluate("window.basinviz.viewer.slice.last.axis") == 0
        assert pg.errors == []


def test_save_figure_in_the_web_app_writes_the_sessions_model(browser, server, bundle, tmp_path):
    """The toolbar's "Save figure": the file opens with no server and draws the live session's triangles."""
    from test_browser import view_url, wait_for

    with browser_page(browser, width=1280, height=800, accept_downloads=True) as pg:
        pg.goto(view_url(server, settings={"max_level": 5, "curvature": 20, "smoothing": 0, "edge_search": 0}))
        live = wait_for(pg, lambda s: s["done"], timeout=120, what="the live model")
        cam = pg.evaluate("window.basinviz.viewer.camera()")
        with pg.expect_download(timeout=60000) as dl:
            pg.click("#btnSaveFigure")
        out = tmp_path / "saved.html"
        dl.value.save_as(out)
        assert pg.errors == []
    assert out.stat().st_size < 1_000_000
    with browser_page(browser, width=1280, height=800) as pg:
        s = open_figure(pg, out)
        assert s["drawn"] == live["drawn"] and s["triangles"] == live["triangles"]
        assert pg.evaluate("window.basinviz.viewer.camera()") == pytest.approx(cam, abs=1e-3)
        assert all(u.startswith(("file:", "data:", "blob:")) for u in pg.requests), pg.requests
        assert pg.errors == []


def test_save_figure_endpoint_refuses_a_bad_view_and_unknown_sessions(server):
    import httpx

    r = httpx.post(f"{server.url}/api/session/nope/figure.html", json={"view": {}}, timeout=30)
    assert r.status_code == 404
    from basinviz.figure import check_view

    for bad, word in (([1], "object"), ({"zoom": 1}, "zoom"), ({"cam": [1, 2]}, "cam"),
                      ({"legend": {"0": float("nan")}}, "finite")):
        with pytest.raises(ValueError, match=word):
            check_view(bad)
    assert check_view(None) == {}


@pytest.mark.parametrize("curvature", [20, 0])
def test_game3d_level8_figure_is_at_most_1_mb(tmp_path, bundle, curvature):
    """Size target (issue 13): the default Game3D level-8 model — the web app's (curvature 20°) and the CLI's (0°)."""
    from basinviz.cli import main

    bvz, html = tmp_path / "g8.bvz", tmp_path / "g8.html"
    assert main(["compute", "game3d", "--level", "8", "--curvature", str(curvature), "--out", str(bvz)]) == 0
    assert main(["export", str(bvz), "--out", str(html)]) == 0
    size = html.stat().st_size
    print(f"game3d level 8 curvature {curvature}: figure {size} bytes")
    assert size <= 1_000_000
    data = json.loads(html.read_text().split('<script id="bv-data" type="application/json">')[1].split("</script>")[0])
    assert [m["type"] for m in data["messages"]] == ["hello", "started", "catalog", "frames", "progress"]
