"""Server load benchmark (issue 14, docs/SECURITY.md): memory and fairness of ``basinviz serve``.

Three phases against one server subprocess (fresh store, the server's background warm-up, a
level-4 session, then one warm-up session at ``--warm-level`` (default ``--level``): the baseline is
the RSS settled after it — every kernel and code path the measured sessions use is loaded by then,
and numba machine code loaded once is not returned by design; the RSS after the level-4 session is
printed too):

1. ``--sessions`` (8) concurrent Game3D sessions at ``--level`` (10), each on its own parameters;
   first-surface time per session and the server's peak RSS while they run;
2. a client that starts a level-``--level`` session and stops reading for ``--stall`` seconds
   (tiny receive window): RSS growth meanwhile;
3. ``--sequential`` (10) sessions one after another at ``--seq-level`` (8): RSS settled after each.

It prints the post-warm-up baseline, the peak and the settled RSS after each phase (target: ≤ 3 GB
peak for eight level-10 sessions, settled within 20 % of the baseline), and each ratio to the
level-4 figure as well.

    .venv/bin/python benchmarks/bench_server_load.py [--level 10] [--sessions 8] [--seq-level 8]
"""
from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx
from websockets.sync.client import connect

ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20


class Peak:
    """Samples a process's RSS every 0.1 s in a thread; ``peak`` is the largest seen."""

    def __init__(self, pid: int, base: str | None = None):
        self.pid, self.peak, self._stop = pid, 0.0, threading.Event()
        self.base, self.held = base, 0.0  # largest sum of the sessions' budgeted memory (/api/health held_mb)
        self._t = threading.Thread(target=self._run, daemon=True)
        self._t.start()

    def _run(self):
        n = 0
        while not self._stop.wait(0.1):
            self.peak = max(self.peak, rss_mb(self.pid))
            n += 1
            if self.base and n % 10 == 0:
                try:
                    self.held = max(self.held, httpx.get(self.base + "/api/health", timeout=5).json().get("held_mb", 0))
                except httpx.HTTPError:
                    pass

    def stop(self) -> float:
        self._stop.set()
        self._t.join()
        return self.peak


def session(url: str, *, level: int, params: dict, timeout: float = 3600.0) -> dict:
    """One session to ``done``: seconds to the first surface and in total (from 'start')."""
    with connect(url, max_size=None, open_timeout=30) as ws:
        ws.recv(timeout=30)
        ws.send(json.dumps({"type": "start", "system": "game3d", "params": params, "settings": {"max_level": level}}))
        t0, first = time.perf_counter(), None
        while True:
            m = ws.recv(timeout=timeout)
            if isinstance(m, bytes):
                continue
            d = json.loads(m)
            if d["type"] == "error":
                return dict(first=first, total=time.perf_counter() - t0, error=d["message"])
            if d["type"] == "progress":
                if first is None and d["triangles"] > 0:
                    first = time.perf_counter() - t0
                if d["done"]:
                    return dict(first=first, total=time.perf_counter() - t0, error=None)


def settle(base: str, pid: int, timeout: float = 900.0) -> float:
    """RSS once the server has no session, no busy thread and no closing session (their kept models
    saved and memory trimmed), plus 2 s. Kept-model saves queue on the store's write lock, so eight
    level-10 sessions take minutes to close; a reading before they have (``timeout``) says so on
    stderr."""
    t0 = time.time()
    while time.time() - t0 < timeout:
        h = httpx.get(base + "/api/health", timeout=30).json()
        if h["sessions"] == 0 and h["busy"] == 0 and h.get("closing", 0) == 0:
            break
        time.sleep(0.2)
    else:
        print(f"settle: still {h.get('closing', 0)} closing / {h['busy']} busy after {timeout:.0f} s", file=sys.stderr)
    print(f"settle: {time.time() - t0:.1f} s until nothing was closing", file=sys.stderr)
    time.sleep(2.0)
    return rss_mb(pid)


def where(base: str) -> str:
    """The server's own memory breakdown (``/api/health?memory=1``, ``server/memory.breakdown``)."""
    try:
        m = httpx.get(base + "/api/health", params={"memory": "true"}, timeout=60).json().get("memory", {})
    except httpx.HTTPError:
        return ""
    return (f"malloc live {m.get('malloc_live_mb', 0):.0f} / free {m.get('malloc_free_mb', 0):.0f} / mmap "
            f"{m.get('malloc_mmap_mb', 0):.0f} MB; pymalloc {m.get('py_arenas', 0)} arenas, "
            f"{m.get('py_live_mb', 0):.0f} MB live; topology table {m.get('topology_rows', 0)} rows "
            f"{m.get('topology_mb', 0):.0f} MB")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, default=10)
    ap.add_argument("--sessions", type=int, default=8)
    ap.add_argument("--stall", type=float, default=30.0, help="seconds the non-reading client stays")
    ap.add_argument("--sequential", type=int, default=10)
    ap.add_argument("--seq-level", type=int, default=8)
    ap.add_argument("--warm-level", type=int, default=None,
                    help="level of the warm-up session the baseline is taken after (default --level; 0: none)")
    ap.add_argument("--serve-arg", action="append", default=[], metavar="ARG",
                    help="extra argument of the server (repeatable), e.g. --serve-arg=--memory-ceiling=0")
    args = ap.parse_args(argv)
    port = free_port()
    with tempfile.TemporaryDirectory() as data:
        log = open(Path(data) / "server.log", "w")
        proc = subprocess.Popen([sys.executable, "-m", "basinviz.server", "--port", str(port), "--data-dir",
                                 str(Path(data) / "store"), "--max-level", str(max(args.level, args.seq_level)),
                                 "--max-sessions", str(max(8, args.sessions)),
                                 "--max-per-client", str(max(8, args.sessions)), *args.serve_arg],
                                stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, env=dict(os.environ))
        base = f"http://127.0.0.1:{port}"
        url = base.replace("http", "ws") + "/ws"
        try:
            for _ in range(600):
                try:
                    if httpx.get(base + "/api/health", timeout=1).status_code == 200:
                        break
                except httpx.HTTPError:
                    time.sleep(0.2)
            for _ in range(3000):  # the server's background warm-up is part of the baseline
                if "session kernels ready" in (text := (Path(data) / "server.log").read_text()) or "warm-up failed" in text:
                    break
                time.sleep(0.2)
            session(url, level=4, params={"lam": 0.5})
            cold = settle(base, proc.pid)
            rows = [("after start-up warm-up + a level-4 session", cold, where(base))]
            warm_level = args.level if args.warm_level is None else args.warm_level
            baseline = cold
            if warm_level > 0:
                r = session(url, level=warm_level, params={"lam": 0.39})
                baseline = settle(base, proc.pid)
                rows.append((f"baseline: + a level-{warm_level} warm-up session", baseline,
                             f"{r['total']:.0f} s" + (f"; stopped: {r['error'][:60]}" if r.get("error") else "")
                             + "; " + where(base)))

            # 1. concurrent sessions
            peak = Peak(proc.pid, base)
            results: list[dict] = [{}] * args.sessions

            def run(i):
                results[i] = session(url, level=args.level, params={"lam": 0.40 + 0.01 * i})
            ts = [threading.Thread(target=run, args=(i,)) for i in range(args.sessions)]
            [t.start() for t in ts]
            [t.join() for t in ts]
            firsts = [r["first"] for r in results if r.get("first") is not None]
            errors = [r["error"] for r in results if r.get("error")]
            note = (f"first surface median {statistics.median(firsts):.2f} s, max {max(firsts):.2f} s; "
                    f"total max {max(r['total'] for r in results):.0f} s" if firsts else "no surface")
            if errors:
                note += f"; {len(errors)} stopped: {errors[0][:80]}"
            note += f"; sessions' budgeted memory peak {peak.held:.0f} MB"
            rows.append((f"{args.sessions} sessions level {args.level}: peak", peak.stop(), note))
            rows.append(("  settled after they closed", settle(base, proc.pid), where(base)))

            # 2. a client that stops reading
            if args.stall <= 0:
                return report(rows, baseline, cold)
            sock = socket.socket()
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            sock.connect(("127.0.0.1", port))
            before = rss_mb(proc.pid)
            peak = Peak(proc.pid)
            with connect(url, sock=sock, max_queue=1, ping_interval=None) as ws:
                ws.send(json.dumps({"type": "start", "system": "game3d", "params": {"lam": 0.3},
                                    "settings": {"max_level": args.level}}))
                time.sleep(args.stall)
                h = httpx.get(base + "/api/health", timeout=30).json()
            rows.append((f"non-reading client, {args.stall:.0f} s: peak", peak.stop(),
                         f"+{peak.peak - before:.0f} MB; stalled={h.get('stalled')} sessions={h['sessions']}"))
            rows.append(("  settled after it closed", settle(base, proc.pid), where(base)))

            # 3. sequential sessions
            if args.sequential <= 0:
                return report(rows, baseline, cold)
            seq = []
            for i in range(args.sequential):
                r = session(url, level=args.seq_level, params={"lam": 0.6 + 0.01 * i})
                seq.append((settle(base, proc.pid), r["first"]))
            rows.append((f"{args.sequential} sequential level {args.seq_level}: settled", seq[-1][0],
                         "after each: " + " ".join(f"{m:.0f}" for m, _ in seq) + " MB; first surface median "
                         f"{statistics.median(f for _, f in seq if f is not None):.2f} s; " + where(base)))
        finally:
            proc.terminate()
            proc.wait(30)
    return report(rows, baseline, cold)


def report(rows, baseline: float, cold: float) -> int:
    """The table; ``cold``: the RSS after the start-up warm-up and a level-4 session."""
    print(f"{'phase':<44} {'RSS MB':>8}  {'vs baseline':>11}  {'vs level-4':>10}  notes", flush=True)
    for name, mb, note in rows:
        print(f"{name:<44} {mb:8.0f}  {mb / baseline:10.2f}×  {mb / cold:9.2f}×  {note}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
