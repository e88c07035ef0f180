"""Every built-in system at the page's defaults over a real WebSocket session (issue 15's closing note):
time to the first surface and to the end of the run (done, or stopped by the triangle budget), triangles,
deepest level, classifications.

    .venv/bin/python benchmarks/bench_builtins_session.py [--systems lorenz,newton3d] [--budget 3000000]

Defaults as the page sends them: max level 8, curvature 20°, smoothing 0, edge search 0, the default
triangle budget (3 M), and the page's initial view direction. One fresh server and store; a level-4
Game3D session at other parameters first loads the numba kernels (the store stays cold for every system).
Times are from the 'start' message; the load average at each start is printed beside them.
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


def main(argv=None) -> int:
    from basinviz.systems import list_systems

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--systems", default=",".join(list_systems()))
    ap.add_argument("--budget", type=int, default=None, help="triangle budget (default: the server's)")
    ap.add_argument("--timeout", type=float, default=1800.0)
    args = ap.parse_args(argv)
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


if __name__ == "__main__":
    raise SystemExit(main())
