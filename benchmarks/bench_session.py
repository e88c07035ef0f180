"""Web session benchmark (§3.2, §5): a scripted client runs the default Game3D session over a real
WebSocket against ``basinviz serve`` and reports time to first surface, time to each level, total
seconds, wire bytes per final triangle and classifications; then revisits the same session to show
the store's reuse (a revisit with the same settings replays the kept model: ``RefinerEngine``). Targets: first surface ≤ 1 s (warm server), level 8 ≤ 15 s, ≤ 0.5 bytes/triangle,
revisit ≤ 5 % new classifications.

    .venv/bin/python benchmarks/bench_session.py [--level 8] [--system game3d] [--view] [--repeat 3] [--warm-level 4]
        [--budget TRIANGLES] [--serve-arg=--session-memory=MB …]

``--view`` sends a view direction with ``start`` as the web client does (selective order, §3.2);
without it the session runs in smooth order. ``--warm-level`` is the level of the warm-up session
(other parameters, so the store stays cold): 4 loads the numba kernels; 8 also memoises the
transition-cell patterns (``octree.transition``, per process) as a server that has served one
deep session has them. Measured sessions start once the server's background warm-up has ended
(its log line; the time it took is printed). ``--repeat`` runs that many cold/revisit pairs (fresh store each) and
reports medians.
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


WARM_PARAMS = {"game3d": {"mu": 2.0}, "lorenz": {"rho": 21.0}, "lorenz84": {"F": 6.9}, "thomas": {"b": 0.52},
               "newton3d": {"a": 2.1}}


def session(url: str, *, level: int, system: str = "game3d", params=None, view=None, timeout=900.0,
            budget: int | None = None) -> dict:
    """One session to ``done`` (or stopped by the triangle budget: ``end`` says which): timings (from
    connection open), bytes and counters."""
    t0 = time.perf_counter()
    with connect(url, max_size=None) as ws:
        t_open = time.perf_counter()
        ws.recv(timeout=30)  # hello
        msg = {"type": "start", "system": system, "settings": {"max_level": level}}
        if budget:
            msg["settings"]["triangle_budget"] = int(budget)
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
            if d["done"] or d.get("stopped"):  # stopped: the triangle budget ended it short of the level
                return dict(first=first, levels=levels, total=now, bytes=nbytes, frames=frames,
                            triangles=d["triangles"], classified=d["classified"], new=d["new_classified"],
                            reused=d["reused"], connect=t_open - t0, server_bytes=d["bytes"],
                            end="done" if d["done"] else f"stopped at level {d['level']}: {d['stopped']}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, default=8)
    ap.add_argument("--system", default="game3d", help="built-in system (default game3d)")
    ap.add_argument("--view", action="store_true", help="selective refinement with a fixed view direction")
    ap.add_argument("--repeat", type=int, default=1, help="cold/revisit pairs (fresh store each); medians")
    ap.add_argument("--warm-level", type=int, default=4, help="level of the warm-up session (other parameters)")
    ap.add_argument("--budget", type=int, default=None, help="triangle budget of the measured sessions (default: the server's)")
    ap.add_argument("--serve-arg", action="append", default=[], metavar="ARG",
                    help="extra argument of the server (repeatable), e.g. --serve-arg=--session-memory=4096")
    args = ap.parse_args(argv)
    runs = [one_run(args) for _ in range(max(1, args.repeat))]
    import statistics

    def med(key, which="cold"):
        return statistics.median(r[which][key] for r in runs)

    def med_level(L, which="cold"):
        return statistics.median(r[which]["levels"][L] for r in runs)

    cold = dict(first=med("first"), total=med("total"), triangles=int(med("triangles")), bytes=int(med("bytes")),
                frames=int(med("frames")), new=int(med("new")),
                levels={L: med_level(L) for L in runs[0]["cold"]["levels"]}, end=runs[0]["cold"]["end"])
    again = dict(first=med("first", "again"), new=int(med("new", "again")), cpu=med("cpu", "again"),
                 total=med("total", "again"), bytes=int(med("bytes", "again")),
                 levels={L: med_level(L, "again") for L in runs[0]["again"]["levels"]})
    cpu = statistics.median(r["cpu"] for r in runs)
    load = [r["load"] for r in runs]
    report(args, cold, again, cpu, load, len(runs))
    print("server warm-up (background, before the measured sessions): "
          + ", ".join(f"{r['ready']:.1f} s" for r in runs))
    return 0


def wait_warm(log: Path, timeout: float = 600.0) -> float:
    """Seconds until the server's background warm-up (``basinviz.warmup``) reported its end in
    ``log`` ("session kernels ready" or "warm-up failed"): measured sessions start after it, as a
    user's first session does after ``make run`` has printed its URL; otherwise the warm-up's
    kernel loading competes with the measured session for the two cores."""
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < timeout:
        text = log.read_text(errors="replace") if log.exists() else ""
        if "session kernels ready" in text or "warm-up failed" in text:
            break
        time.sleep(0.1)
    return time.perf_counter() - t0


def one_run(args) -> dict:
    port = free_port()
    with tempfile.TemporaryDirectory() as data:
        log = open(Path(data) / "server.log", "w")
        proc = subprocess.Popen([sys.executable, "-m", "basinviz.server", "--port", str(port), "--data-dir",
                                 str(Path(data) / "store"), "--max-level", str(max(args.level, 8)), *args.serve_arg],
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
            ready = wait_warm(Path(data) / "server.log")  # a user opens the page after the kernels are in
            # warm the server (numba kernels, seeding) on *other* parameters: the store stays cold
            session(url, level=args.warm_level, system=args.system, params=WARM_PARAMS.get(args.system))
            load = os.getloadavg()[0]
            cpu0 = _cpu_seconds(proc.pid)
            cold = session(url, level=args.level, system=args.system, view=view, budget=args.budget)
            cpu = _cpu_seconds(proc.pid) - cpu0
            time.sleep(4.0)  # the closed session's finished model is kept in the store in the background
            cpu1 = _cpu_seconds(proc.pid)
            again = session(url, level=args.level, system=args.system, view=view, budget=args.budget)
            again["cpu"] = _cpu_seconds(proc.pid) - cpu1
        finally:
            proc.terminate()
            proc.wait(20)
    return dict(cold=cold, again=again, cpu=cpu, load=load, ready=ready)


def _cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of a process so far (Linux /proc), 0 where unavailable."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            f = fh.read().rsplit(")", 1)[1].split()
        return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def report(args, cold, again, cpu, load, n) -> None:
    L = args.level
    full = (2 ** L + 1) ** 3
    rows = [
        ("time to first surface (warm)", f"{cold['first']:.3f} s", "≤ 1 s", cold["first"] / 1.0),
        (f"time to level {L}", f"{cold['levels'].get(L, float('nan')):.2f} s", "≤ 15 s",
         cold["levels"].get(L, float("nan")) / 15.0),
        ("total session", f"{cold['total']:.2f} s", cold["end"], None),
        ("server CPU, first session", f"{cpu:.2f} s", "(both cores)", None),
        ("final triangles", f"{cold['triangles']:,}", "", None),
        ("wire bytes (whole session)", f"{cold['bytes']:,}", "", None),
        ("wire bytes / final triangle", f"{cold['bytes'] / max(1, cold['triangles']):.3f}", "≤ 0.5",
         cold["bytes"] / max(1, cold["triangles"]) / 0.5),
        ("frames", f"{cold['frames']:,}", "", None),
        ("classifications", f"{cold['new']:,}", f"vs (2^{L}+1)^3 = {full:,}", cold["new"] / full),
        ("revisit: new classifications", f"{again['new']:,}", "≤ 5 % of first", again["new"] / max(1, cold["new"]) / 0.05),
        ("revisit: time to first surface", f"{again['first']:.3f} s", "", None),
        (f"revisit: time to level {L}", f"{again['levels'].get(L, float('nan')):.2f} s", "≤ 0.3x of cold",
         again["levels"].get(L, float("nan")) / cold["levels"].get(L, float("nan"))),
        ("revisit: done", f"{again['total']:.2f} s", "", again["total"] / cold["total"]),
        ("revisit: server CPU", f"{again['cpu']:.2f} s", "", again["cpu"] / max(1e-9, cpu)),
        ("revisit: wire bytes", f"{again['bytes']:,}", "", again["bytes"] / max(1, cold["bytes"])),
    ]
    print(f"## Web session: {args.system} default, level {L}, {'selective (view)' if args.view else 'smooth'} order, "
          f"warm-up level {args.warm_level}, median of {n} (load average {', '.join(f'{x:.1f}' for x in load)})")
    print(f"{'metric':<34} {'value':>14}  {'target':<22} ratio")
    for name, val, target, ratio in rows:
        print(f"{name:<34} {val:>14}  {target:<22} {'' if ratio is None else f'{ratio:.3f}'}")
    print("time to each level: " + ", ".join(f"L{k} {v:.2f} s" for k, v in sorted(cold["levels"].items())))


if __name__ == "__main__":
    sys.exit(main())
