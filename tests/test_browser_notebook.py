"""The notebook widget in JupyterLab and in Jupyter Notebook 7 (each started here on a free port), in Debian's
chromium: the example notebook is run from the Run menu and the basins are drawn in its output cell, with the
widget's progress line."""
from __future__ import annotations

import base64
import io
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conftest import browser_page, free_port

pytestmark = pytest.mark.browser
ROOT = Path(__file__).resolve().parent.parent


APPS = {  # module, the app's settings options, the notebook's URL path
    "jupyterlab": ("jupyterlab", lambda t: [f"--LabApp.user_settings_dir={t / 'settings'}",
                                            f"--LabApp.workspaces_dir={t / 'ws'}",
                                            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
                                            "--LabApp.news_url=None", "--LabApp.extension_manager=readonly"],
                   "lab/tree/tour.ipynb"),
    "notebook7": ("notebook", lambda t: [f"--JupyterNotebookApp.user_settings_dir={t / 'settings'}",
                                         f"--JupyterNotebookApp.workspaces_dir={t / 'ws'}"],
                  "notebooks/tour.ipynb"),
}


@pytest.fixture(params=sorted(APPS))
def jupyterlab(request, tmp_path, bundle):
    """JupyterLab or Notebook 7 serving a copy of the tour: the notebook's URL (the kernel's state: ``.kernel_idle``)."""
    import httpx

    module, options, path = APPS[request.param]
    work = tmp_path / "nb"
    work.mkdir()
    shutil.copy(ROOT / "examples" / "game3d_tour.ipynb", work / "tour.ipynb")
    port, token = free_port(), "basinviz-test-token"
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(tmp_path / "cfg"), JUPYTER_RUNTIME_DIR=str(tmp_path / "rt"),
               PYTHONUNBUFFERED="1")
    log = open(tmp_path / "lab.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", module, "--no-browser", "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}",
         f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={work}", *options(tmp_path),
         *(["--allow-root"] if os.geteuid() == 0 else [])],
        stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    try:
        t0 = time.time()
        while True:
            if proc.poll() is not None:
                raise RuntimeError(f"{module} exited: {(tmp_path / 'lab.log').read_text()[-3000:]}")
            try:
                if httpx.get(f"{url}/api/status?token={token}", timeout=2).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            if time.time() - t0 > 180:
                raise RuntimeError(f"{module} did not come up: {(tmp_path / 'lab.log').read_text()[-3000:]}")
            time.sleep(0.5)
        def kernel_idle() -> bool:
            ks = httpx.get(f"{url}/api/kernels?token={token}", timeout=5).json()
            return bool(ks) and all(k.get("execution_state") == "idle" for k in ks)

        yield type("App", (), {"url": f"{url}/{path}?token={token}", "name": request.param,
                               "kernel_idle": staticmethod(kernel_idle)})
    finally:
        proc.terminate()
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


def test_jupyter_runs_the_tour_and_draws_the_basins_in_the_output_cell(browser, jupyterlab, tmp_path):
    with browser_page(browser, width=1400, height=1000) as pg:
        pg.goto(jupyterlab.url)
        pg.wait_for_selector(".jp-Notebook .jp-Cell", timeout=120000)
        t0 = time.time()
        while not jupyterlab.kernel_idle():  # the kernel is up (both front ends' status bars differ)
            assert time.time() - t0 < 180, "the notebook's kernel did not start"
            pg.wait_for_timeout(500)
        pg.wait_for_timeout(1500)
        pg.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
        pg.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
        host = pg.locator(".basinviz-widget").first
        host.wait_for(state="attached", timeout=300000)
        pg.wait_for_function("() => { const h = document.querySelector('.basinviz-widget');"
                             " return h && h.basinviz && h.basinviz.stats().done && h.basinviz.stats().drawn > 0; }",
                             timeout=600000)
        s = host.evaluate("h => h.basinviz.stats()")
        # the progress line under the view's top bar: done at the notebook's level, the bar full
        line = host.evaluate("h => { const p = h.shadowRoot.querySelector('#wProgress');"
                             " return p && { cls: p.className, text: p.textContent, w: p.querySelector('.wbar > div').style.width,"
                             " shown: p.getBoundingClientRect().height > 8 }; }")
        assert line and line["shown"] and line["cls"] == "done" and line["w"] in ("100%", "100.0%"), line
        assert line["text"].startswith("done · level 6 / 6 · ") and "triangles" in line["text"], line
        # the page decoded the kernel's stream to the model the notebook reports
        pg.wait_for_function("() => [...document.querySelectorAll('.jp-OutputArea-output')]"
                             ".some(o => o.textContent.includes('STATE '))", timeout=600000)
        out = next(t for t in pg.locator(".jp-OutputArea-output").all_inner_texts() if "STATE " in t)
        import json

        st = json.loads(out.split("STATE ", 1)[1].strip().splitlines()[0])
        assert s["drawn"] == s["triangles"] == st["model_triangles"]
        rows = pg.locator(".basinviz-widget #legend tr[data-label]")
        assert rows.count() >= 5  # four fixed points and the diverged region
        url = host.evaluate("h => { h.basinviz.scene.render(); return h.basinviz.scene.canvas.toDataURL('image/png'); }")
        img = np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB"), np.int16)
        lit = (np.abs(img - np.array([0x0E, 0x11, 0x16])).sum(axis=2) > 40).mean()
        assert lit > 0.1  # basins drawn, not a blank canvas
        # the state set from Python reached the view: the diverged row hidden, the plane shown with its preview
        pg.wait_for_function("() => { const v = document.querySelector('.basinviz-widget').basinviz;"
                             " return !v.visibleLabels().includes(-1) && v.slice.last && v.slice.last.preview; }", timeout=120000)
        # a full slice computed by the kernel from the view's button: streamed in strips, then complete
        assert pg.locator(".basinviz-widget #viewNote").count() == 0
        pg.locator(".basinviz-widget #sliceRes").select_option("128")
        pg.locator(".basinviz-widget #btnFullSlice").click()
        pg.wait_for_function("() => { const v = document.querySelector('.basinviz-widget').basinviz;"
                             " return v.slice.last && !v.slice.last.preview && v.slice.last.complete; }", timeout=300000)
        full = host.evaluate("h => { const l = h.basinviz.slice.last; return {res: l.res, axis: l.axis, n: l.labels.length,"
                             " labels: [...new Set(l.labels)].sort()}; }")
        assert full["res"] == 128 and full["axis"] == 2 and full["n"] == 128 * 128
        assert set(full["labels"]) <= {-1, 0, 1, 2, 3} and len(full["labels"]) >= 3
        assert "full slice 128² computed" in pg.locator(".basinviz-widget #sliceInfo").inner_text()
        cam = host.evaluate("h => h.basinviz.camera()")
        assert cam == pytest.approx([3.2, -2.6, 2.4, 0.65, 0.65, 0.65], abs=1e-3)
        host.scroll_into_view_if_needed()
        shot = tmp_path / f"{jupyterlab.name}.png"
        pg.screenshot(path=str(shot))
        shutil.copy(shot, f"/tmp/basinviz-{jupyterlab.name}.png") if os.environ.get("BASINVIZ_KEEP_SHOTS") else None
        # JupyterLab's own console noise aside, nothing from the widget (page errors, decode errors, lost sync)
        ours = [e for e in pg.errors + pg.warnings if any(w in e.lower() for w in ("basinviz", "lost sync", "decode worker", "preview data", "refinement failed"))]
        assert ours == [], ours
