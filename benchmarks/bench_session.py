"""Web session benchmark (§3.2, §5): a scripted client runs the default Game3D session over a real
WebSocket against ``basinviz serve`` and reports time to first surface, time to each level, total
seconds, wire bytes per final triangle and classifications; then revisits the same session to show
the store's reuse. Targets: first surface ≤ 1 s (warm server), level 8 ≤ 15 s, ≤ 0.5 bytes/triangle,
revisit ≤ 5 % new classifications.

    .venv/bin/python benchmarks/bench_session.py [--level 8] [--view]
"""
from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
from websockets.sync.client import connect

ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def session(url: str, *, level: int, params=None, view=None, timeout=900.0) -> dict:
    """One session to ``done``: timings (from connection open), bytes and counters."""
    t0 = time.perf_counter()
    with connect(url, max_size=None) as ws:
        t_open = time.perf_counter()
        ws.recv(timeout=30)  # hello
        msg = {"type": "start", "system": "game3d", "settings": {"max_level": level}}
        if params:
            msg["params"] = params
        if view is not None:
            msg["view"] = view
        ws.send(json.dumps(msg))
        first = None
        levels: dict[int, float] = {}
        nbytes = 0
        frames = 0
        while True:
            m = ws.recv(timeout=timeout)
            now = time.perf_counter() - t_open
            if isinstance(m, bytes):
                nbytes += len(m)
                frames += 1
                continue
            d = json.loads(m)
            if d["type"] == "error":
                raise RuntimeError(d["message"])
            if d["type"] != "progress":
                continue
            if first is None and d["triangles"] > 0:
                first = now
            for lv in range(3, d["level"] + 1):
                levels.setdefault(lv, now)
            if d["done"]:
                return dict(first=first, levels=levels, total=now, bytes=nbytes, frames=frames,
                            triangles=d["triangles"], classified=d["classified"], new=d["new_classified"],
                            reused=d["reused"], connect=t_open - t0, server_bytes=d["bytes"])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, default=8)
    ap.add_argument("--view", action="store_true", help="selective refinement with a fixed view direction")
    args = ap.parse_args(argv)
    port = free_port()
    with tempfile.TemporaryDirectory() as data:
        log = open(Path(data) / "server.log", "w")
        proc = subprocess.Popen([sys.executable, "-m", "basinviz.server", "--port", str(port), "--data-dir",
                                 str(Path(data) / "store"), "--max-level", str(max(args.level, 8))],
                                stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, env=dict(os.environ))
        try:
            base = f"http://127.0.0.1:{port}"
            for _ in range(300):
                try:
                    if httpx.get(base + "/api/health", timeout=1).status_code == 200:
                        break
                except httpx.HTTPError:
                    time.sleep(0.2)
            url = base.replace("http", "ws") + "/ws"
            view = [-0.55, 0.7, -0.45] if args.view else None
            # warm the server (numba kernels, seeding) on *other* parameters: the store stays cold
            session(url, level=4, params={"mu": 2.0})
            cold = session(url, level=args.level, view=view)
            again = session(url, level=args.level, view=view)
        finally:
            proc.terminate()
            proc.wait(20)
    L = args.level
    full = (2 ** L + 1) ** 3
    rows = [
        ("time to first surface (warm)", f"{cold['first']:.3f} s", "≤ 1 s", cold["first"] / 1.0),
        (f"time to level {L}", f"{cold['levels'][L]:.2f} s", "≤ 15 s", cold["levels"][L] / 15.0),
        ("total session", f"{cold['total']:.2f} s", "", None),
        ("final triangles", f"{cold['triangles']:,}", "", None),
        ("wire bytes (whole session)", f"{cold['bytes']:,}", "", None),
        ("wire bytes / final triangle", f"{cold['bytes'] / max(1, cold['triangles']):.3f}", "≤ 0.5",
         cold["bytes"] / max(1, cold["triangles"]) / 0.5),
        ("frames", f"{cold['frames']:,}", "", None),
        ("classifications", f"{cold['new']:,}", f"vs (2^{L}+1)^3 = {full:,}", cold["new"] / full),
        ("revisit: new classifications", f"{again['new']:,}", "≤ 5 % of first", again["new"] / max(1, cold["new"]) / 0.05),
        ("revisit: time to first surface", f"{again['first']:.3f} s", "", None),
        (f"revisit: time to level {L}", f"{again['levels'][L]:.2f} s", "", again["levels"][L] / cold["levels"][L]),
    ]
    print(f"## Web session: Game3D default, level {L}, {'selective (view)' if args.view else 'smooth'} order")
    print(f"{'metric':<34} {'value':>14}  {'target':<22} ratio")
    for name, val, target, ratio in rows:
        print(f"{name:<34} {val:>14}  {target:<22} {'' if ratio is None else f'{ratio:.3f}'}")
    print("time to each level: " + ", ".join(f"L{k} {v:.2f} s" for k, v in sorted(cold["levels"].items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
