"""Every built-in system at the page's defaults over a real WebSocket session (issue 15's closing note):
time to the first surface and to the end of the run (done, or stopped by the triangle budget), triangles,
deepest level, classifications.

    .venv/bin/python benchmarks/bench_builtins_session.py [--systems lorenz,newton3d] [--budget 3000000]

Defaults as the page sends them: max level 8, curvature 20°, smoothing 0, edge search 0, the default
triangle budget (3 M), and the page's initial view direction. One fresh server and store; a level-4
Game3D session at other parameters first loads the numba kernels (the store stays cold for every system).
Times are from the 'start' message; the load average at each start is printed beside them.

    .venv/bin/python benchmarks/bench_builtins_session.py --browser [--shots DIR] [--spiral] [--trace DIR]

``--browser``: the same runs in the web page (headless Debian chromium, as the browser tests) at the page's
defaults: first surface drawn and end of the run (the page's own ``ended``: done or stopped, and the drawn
model settled) from the page's connection, and how the page answers input meanwhile: a click on an inert part
of the page (the top bar's brand) 300 ms after each look at it; its delay (click timestamp → handler, every click) and Event Timing's input delay /
duration (events slower than 16 ms), long tasks and animation-frame gaps. ``--spiral`` adds issue 15's weakly
damped spiral flow (custom, flow). ``--shots``: a screenshot of each page at its end. ``--trace``: a Chrome
trace (JSON) of each run, for chrome://tracing or Perfetto.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import numpy as np
from websockets.sync.client import connect

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_session import ROOT, free_port  # noqa: E402

DEFAULTS = {"max_level": 8, "curvature": 20.0, "smoothing": 0.0, "edge_search": 0}
VIEW = list(-np.array([0.95, -1.25, 0.75]) / np.linalg.norm([0.95, -1.25, 0.75]))  # the page's first camera


def run(url: str, system: str, *, settings: dict, timeout: float) -> dict:
    with connect(url, max_size=None) as ws:
        ws.recv(timeout=30)  # hello
        ws.send(json.dumps({"type": "start", "system": system, "settings": settings, "view": VIEW}))
        t0 = time.perf_counter()
        first = None
        while True:
            m = ws.recv(timeout=timeout)
            if isinstance(m, bytes):
                continue
            d = json.loads(m)
            now = time.perf_counter() - t0
            if d["type"] == "error":
                raise RuntimeError(f"{system}: {d['message']}")
            if d["type"] != "progress" or d.get("generation") is None:
                continue
            if first is None and d["triangles"] > 0:
                first = now
            if d["done"] or d.get("stopped"):
                return dict(system=system, first=first, end=now, state="done" if d["done"] else f"stopped ({d['stopped']})",
                            triangles=d["triangles"], level=d["level"], deepest=d.get("deepest"),
                            classified=d["new_classified"], needed=d.get("needed"))
            if now > timeout:
                raise TimeoutError(f"{system}: not ended within {timeout} s")


# the page's view state for a system (web/src/urlstate.js format): built-ins at the page's defaults; the spiral
# flow of issue 15 as a custom system
SPIRAL = {"mode": "custom", "custom": {"eq": "x' = y\ny' = x - x**3 - d*y\nz' = -z + c*x", "params": "d = 0.15, c = 0.5",
                                      "kind": "flow"}, "customDomain": [[-2, -2, -1], [2, 2, 1]]}

# in-page probes: every click's delay (timestamp -> capture handler), Event Timing entries (slower than 16 ms),
# long tasks, animation-frame gaps, and when the page first drew triangles / ended
PROBE = """
if (!window.__bench) {
  window.__bench = { clicks: [], events: [], long: [], gaps: [], maxDrawn: 0 };
  let prev = null;
  const tick = (t) => { const b = window.__bench; if (prev !== null) b.gaps.push(t - prev); prev = t;
    if (window.basinviz) b.maxDrawn = Math.max(b.maxDrawn, window.basinviz.stats().drawn);
    requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
  document.addEventListener('click', (ev) => { window.__bench.clicks.push(performance.now() - ev.timeStamp); }, true);
  try { new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__bench.long.push(e.duration); })
    .observe({ entryTypes: ['longtask'] }); } catch (e) { /* none */ }
  try { new PerformanceObserver((l) => { for (const e of l.getEntries()) if (e.name === 'click' || e.name === 'pointerdown')
      window.__bench.events.push({ name: e.name, delay: e.processingStart - e.startTime, duration: e.duration }); })
    .observe({ type: 'event', durationThreshold: 16, buffered: true }); } catch (e) { /* none */ }
}
"""


def quantiles(v) -> dict | None:
    v = sorted(v)
    return {"n": len(v), "p50": round(v[len(v) // 2], 1), "p90": round(v[int(0.9 * (len(v) - 1))], 1),
            "max": round(v[-1], 1)} if v else None


def view_url(base: str, state: dict) -> str:
    import base64
    import urllib.parse

    return f"{base}/#s={base64.b64encode(urllib.parse.quote(json.dumps(state)).encode()).decode()}"


def run_browser(browser, base: str, name: str, *, settings: dict, timeout: float, shots=None, trace=None,
                size=(1100, 720)) -> dict:
    """One page at ``name``'s defaults (or the spiral flow) until it ends; clicks every 300 ms meanwhile."""
    state = dict(SPIRAL) if name == "spiral" else {"mode": "builtin", "system": name}
    state["settings"] = settings
    ctx = browser.new_context(viewport={"width": size[0], "height": size[1]})
    pg = ctx.new_page()
    errors = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    pg.add_init_script(PROBE)
    if trace:
        browser.start_tracing(page=pg, path=str(Path(trace) / f"{name}.json"), screenshots=False)
    load = os.getloadavg()[0]
    pg.goto(view_url(base, state))
    t0 = time.perf_counter()
    first = None
    s = {}
    pg.wait_for_selector("#topbar .brand")
    box = pg.locator("#topbar .brand").bounding_box()  # no control there, and it never moves
    x, y = box["x"] + 10, box["y"] + box["height"] / 2
    while True:
        s = pg.evaluate("window.basinviz ? window.basinviz.stats() : {}")
        now = time.perf_counter() - t0
        if first is None and s.get("drawn", 0) > 0:
            first = pg.evaluate("window.basinviz.timing().firstSurfaceMs") / 1000
        if s.get("ended"):
            break
        if now > timeout:
            raise TimeoutError(f"{name}: the page did not end within {timeout} s: {s}")
        pg.wait_for_timeout(300)  # not at once after evaluate(): that answered, so the page was free just then
        pg.mouse.click(x, y)
    t = pg.evaluate("window.basinviz.timing()")
    end = (pg.evaluate("performance.now()") - t["connected"]) / 1000
    b = pg.evaluate("window.__bench")
    status = pg.locator("#sStatus").inner_text()
    if trace:
        browser.stop_tracing()
    if shots:
        pg.wait_for_timeout(600)  # the last build drawn
        pg.screenshot(path=str(Path(shots) / f"{name}.png"))
    ctx.close()
    ev = b["events"]
    return dict(system=name, first=first, end=end, state=status, triangles=s["triangles"], drawn=s["drawn"],
                max_drawn=b["maxDrawn"], level=s["level"], budget=s["budget"], load=load,
                clicks=quantiles(b["clicks"]), event_delay=quantiles([e["delay"] for e in ev]),
                event_duration=quantiles([e["duration"] for e in ev]), long_tasks=quantiles(b["long"]),
                long_total_s=round(sum(b["long"]) / 1000, 2), gaps=quantiles(b["gaps"]), errors=errors[:5])


def main(argv=None) -> int:
    from basinviz.systems import list_systems

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--systems", default=",".join(list_systems()))
    ap.add_argument("--budget", type=int, default=None, help="triangle budget (default: the server's)")
    ap.add_argument("--timeout", type=float, default=1800.0)
    ap.add_argument("--browser", action="store_true", help="run each system in the web page (headless chromium)")
    ap.add_argument("--spiral", action="store_true", help="with --browser: also issue 15's spiral flow")
    ap.add_argument("--shots", default=None, help="with --browser: a directory for a screenshot of each page")
    ap.add_argument("--trace", default=None, help="with --browser: a directory for a Chrome trace of each run")
    ap.add_argument("--chromium", default=os.environ.get("BASINVIZ_CHROMIUM", "/usr/bin/chromium"))
    args = ap.parse_args(argv)
    if args.browser:
        return main_browser(args, dict(DEFAULTS, triangle_budget=args.budget or 3_000_000))
    settings = dict(DEFAULTS, **({"triangle_budget": args.budget} if args.budget else {}))
    port = free_port()
    rows = []
    with tempfile.TemporaryDirectory() as data:
        log = open(Path(data) / "server.log", "w")
        proc = subprocess.Popen([sys.executable, "-m", "basinviz.server", "--port", str(port), "--data-dir",
                                 str(Path(data) / "store"), "--max-level", "8"],
                                stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, env=dict(os.environ))
        try:
            base = f"http://127.0.0.1:{port}"
            for _ in range(600):
                try:
                    if httpx.get(base + "/api/health", timeout=1).status_code == 200:
                        break
                except httpx.HTTPError:
                    time.sleep(0.2)
            url = base.replace("http", "ws") + "/ws"
            with connect(url, max_size=None) as ws:  # warm: kernels, on other parameters
                ws.recv(timeout=30)
                ws.send(json.dumps({"type": "start", "system": "game3d", "params": {"mu": 2.0},
                                    "settings": {"max_level": 4}}))
                while True:
                    m = ws.recv(timeout=600)
                    if isinstance(m, str) and '"done":true' in m:
                        break
            for name in args.systems.split(","):
                load = os.getloadavg()[0]
                r = run(url, name, settings=settings, timeout=args.timeout)
                r["load"] = load
                rows.append(r)
                print(json.dumps(r), flush=True)
        finally:
            proc.terminate()
            proc.wait(30)
    print(f"\n| system | first surface (s) | end (s) | state | triangles | level (deepest) | classified | load |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['system']} | {r['first']:.1f} | {r['end']:.1f} | {r['state']} | {r['triangles']:,} | "
              f"{r['level']} ({r['deepest']}) | {r['classified']:,} | {r['load']:.1f} |")
    return 0


def start_server(data: str):
    port = free_port()
    log = open(Path(data) / "server.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "basinviz.server", "--port", str(port), "--data-dir",
                             str(Path(data) / "store"), "--max-level", "8"],
                            stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, env=dict(os.environ))
    base = f"http://127.0.0.1:{port}"
    for _ in range(600):
        try:
            if httpx.get(base + "/api/health", timeout=1).status_code == 200:
                break
        except httpx.HTTPError:
            time.sleep(0.2)
    with connect(base.replace("http", "ws") + "/ws", max_size=None) as ws:  # warm: kernels, on other parameters
        ws.recv(timeout=30)
        ws.send(json.dumps({"type": "start", "system": "game3d", "params": {"mu": 2.0}, "settings": {"max_level": 4}}))
        while True:
            m = ws.recv(timeout=600)
            if isinstance(m, str) and '"done":true' in m:
                break
    return proc, base


def main_browser(args, settings: dict) -> int:
    from playwright.sync_api import sync_playwright

    from basinviz.systems import list_systems

    names = args.systems.split(",") if args.systems != ",".join(list_systems()) else list_systems()
    if args.spiral:
        names = [*names, "spiral"]
    for d in (args.shots, args.trace):
        if d:
            Path(d).mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as data, sync_playwright() as p:
        proc, base = start_server(data)
        browser = p.chromium.launch(executable_path=args.chromium,
                                    args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"])
        try:
            for name in names:
                r = run_browser(browser, base, name, settings=settings, timeout=args.timeout, shots=args.shots,
                                trace=args.trace)
                rows.append(r)
                print(json.dumps(r), flush=True)
        finally:
            browser.close()
            proc.terminate()
            proc.wait(30)
    print("\n| system | first surface (s) | end (s) | state | triangles | level | click delay p50 / p90 / max (ms) |"
          " long tasks (s) | load |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        c = r["clicks"] or {"p50": 0, "p90": 0, "max": 0}
        print(f"| {r['system']} | {r['first']:.1f} | {r['end']:.1f} | {r['state'][:40]} | {r['triangles']:,} | "
              f"{r['level']} | {c['p50']:.0f} / {c['p90']:.0f} / {c['max']:.0f} | {r['long_total_s']} | {r['load']:.1f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
