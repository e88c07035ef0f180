"""Shared fixtures for the web tests: a real ``basinviz serve`` subprocess on a free port."""
from __future__ import annotations

import atexit
import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# the transition-topology disk memo (octree.pattern_cache): a private one per test run, never the user's,
# removed when the run ends
if "BASINVIZ_PATTERN_CACHE" not in os.environ:
    os.environ["BASINVIZ_PATTERN_CACHE"] = tempfile.mkdtemp(prefix="basinviz-test-patterns-")
    atexit.register(shutil.rmtree, os.environ["BASINVIZ_PATTERN_CACHE"], ignore_errors=True)
BUNDLE = ROOT / "src" / "basinviz" / "web" / "static" / "bundle.js"
FIGURE_BUNDLE = BUNDLE.with_name("figure_bundle.js")
CHROMIUM = os.environ.get("BASINVIZ_CHROMIUM", "/usr/bin/chromium")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ServerProcess:
    """``python -m basinviz.server`` on 127.0.0.1:<free port> with its own data dir."""

    def __init__(self, data_dir: Path, *, max_level: int = 7, extra=()):
        self.data_dir = Path(data_dir)
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        self.log = open(self.data_dir.parent / f"server-{self.port}.log", "w")
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "basinviz.server", "--host", "127.0.0.1", "--port", str(self.port),
             "--data-dir", str(self.data_dir), "--max-level", str(max_level), "--no-warmup", *extra],
            stdout=self.log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        self.wait_ready()

    def wait_ready(self, timeout: float = 180.0) -> None:
        import httpx

        t0 = time.time()
        while time.time() - t0 < timeout:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited early: {self.read_log()}")
            try:
                if httpx.get(self.url + "/api/health", timeout=1.0).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        raise RuntimeError(f"server did not come up: {self.read_log()}")

    def warm(self, level: int = 4) -> None:
        """One short session so numba caches are loaded and the seeding sample is known (warm server)."""
        import json

        import httpx
        from websockets.sync.client import connect

        httpx.get(self.url + "/api/systems", timeout=60)  # built once per process
        # default Game3D, and λ = 0.47 at level 3 only (the browser test refines it further)
        for params, lv in (({}, level), ({"lam": 0.47}, 3)):
            with connect(self.url.replace("http", "ws") + "/ws", max_size=None) as ws:
                ws.recv(timeout=30)
                ws.send(json.dumps({"type": "start", "system": "game3d", "params": params,
                                    "settings": {"max_level": lv}}))
                t0 = time.time()
                while time.time() - t0 < 120:
                    m = ws.recv(timeout=120)
                    if isinstance(m, str) and '"done":true' in m:
                        break

    def read_log(self) -> str:
        self.log.flush()
        return (self.data_dir.parent / f"server-{self.port}.log").read_text()[-3000:]

    def stop(self, sig=signal.SIGTERM) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        self.log.close()


@pytest.fixture(scope="session")
def server(tmp_path_factory):
    d = tmp_path_factory.mktemp("bvdata") / "data"
    d.mkdir()
    s = ServerProcess(d)
    s.warm()
    yield s
    s.stop()


@pytest.fixture(scope="session")
def bundle():
    """The esbuild bundles — main, decode worker, one-file figure, notebook widget — built here when missing or stale, as the
    Makefile does."""
    src = BUNDLE.parent.parent / "src"
    esm = ["--format=esm", "--minify", "--sourcemap"]
    for entry, out, opts in (("main.js", BUNDLE, esm), ("decode_worker.js", BUNDLE.with_name("decode_worker.js"), esm),
                             ("figure_page.js", FIGURE_BUNDLE, ["--format=iife", "--minify", "--legal-comments=none"]),
                             ("widget_page.js", BUNDLE.with_name("widget_bundle.js"), ["--format=esm", "--minify", "--legal-comments=none"])):
        if not out.exists() or any(p.stat().st_mtime > out.stat().st_mtime for p in src.glob("*.js")):
            subprocess.run(["npx", "esbuild", f"src/basinviz/web/src/{entry}", "--bundle", *opts,
                            f"--outfile={out.relative_to(ROOT)}"], cwd=ROOT, check=True)
    return BUNDLE


@contextlib.contextmanager
def browser_page(browser, *, width: int, height: int, init_script: str | None = None, **context):
    """A page in a fresh browser context; console errors and page errors land in ``pg.errors``,
    console warnings in ``pg.warnings``."""
    ctx = browser.new_context(viewport={"width": width, "height": height}, **context)
    pg = ctx.new_page()
    pg.errors, pg.warnings = [], []
    pg.on("console", lambda m: (pg.errors if m.type == "error" else pg.warnings if m.type == "warning" else []).append(m.text))
    pg.on("pageerror", lambda e: pg.errors.append(str(e)))
    if init_script:
        pg.add_init_script(init_script)
    try:
        yield pg
    finally:
        ctx.close()


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).exists():
        pytest.fail(f"chromium not found at {CHROMIUM} (make test installs it)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM,
                              args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"])
        yield b
        b.close()
