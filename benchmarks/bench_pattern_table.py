"""Transition-topology table benchmark (§3.1.2): cost of the process-wide pattern memo in a cold session.

Each run is a fresh process (``BASINVIZ_PATTERN_CACHE`` a new empty directory, or the directory a
previous run filled for ``warm``) that refines Game3D to ``--level`` at curvature 20 in the
server's schedule and encodes every change set with one ``codec.ChangesEncoder`` (what a session
does). It reports the time to the first surface and to the last level, the number of distinct
transition patterns, the time spent building and flattening topologies (``pattern_topology``'s
constructive build counted apart), and the retained bytes of every topology memo in the process.

    .venv/bin/python benchmarks/bench_pattern_table.py [--level 7] [--repeat 5] [--compare OTHER/src]

``--compare`` also runs another source tree (e.g. ``git archive <commit> src | tar -x -C /tmp/base``)
in the same run, interleaved, and prints medians and ratios.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CHILD = r"""
import json, sys, time, threading
t_start = time.perf_counter()
import numpy as np
from basinviz import systems, codec
from basinviz.octree import transition as tr, surface
from basinviz.octree.refine import Refiner
from basinviz.server import refiner_engine as E
from basinviz.codec import transitions as ctr
try:
    from basinviz.octree import topology_table as tt
except ImportError:
    tt = None

acc = {"build": 0.0, "table": 0.0}
_tl = threading.local()

def timed(owner, name, key, outer=True):
    f = getattr(owner, name)
    def w(*a, **k):
        nested = getattr(_tl, "busy", False)
        t = time.perf_counter()
        if outer and not nested:
            _tl.busy = True
        try:
            return f(*a, **k)
        finally:
            if outer and not nested:
                _tl.busy = False
                acc[key] += time.perf_counter() - t
            elif not outer:
                acc[key] += time.perf_counter() - t
    setattr(owner, name, w)

timed(tr, "build_topology" if hasattr(tr, "build_topology") else "_build", "build", outer=False)  # older trees: _build
for owner, name in ((getattr(surface, "_PatternTables", None), "_extend"),
                    (getattr(ctr, "TopologyTables", None), "_extend"),
                    (getattr(tt, "TopologyTable", None) if tt else None, "_extend"),
                    (getattr(tt, "TopologyTable", None) if tt else None, "_seed")):  # the file load, new layout
    if owner is not None and hasattr(owner, name):
        timed(owner, name, "table")

def deep(o, seen):
    if id(o) in seen:
        return 0
    seen.add(id(o))
    n = sys.getsizeof(o)
    if isinstance(o, np.ndarray):
        return n + (deep(o.base, seen) if o.base is not None else 0)
    if isinstance(o, dict):
        return n + sum(deep(k, seen) + deep(v, seen) for k, v in o.items())
    if isinstance(o, (list, tuple, set, frozenset)):
        return n + sum(deep(v, seen) for v in o)
    if hasattr(o, "__dict__") and not isinstance(o, type) and type(o).__module__.startswith("basinviz"):
        return n + deep(vars(o), seen)
    return n

level = int(sys.argv[1])
t0, c0 = time.perf_counter(), time.process_time()
r = Refiner(systems.system("game3d"), max_level=level, curvature=20)
stream = codec.ChangesEncoder()
first = None
nbytes = 0
while not r.done:
    open_ = ~r.udone
    k = int(open_.sum()) if r.initialized else int(r.upass.shape[0])
    p = int(r.upass[open_].max()) if r.initialized and k else E.ROOT_PASS
    units = max(1, -(-k // (E.STEPS_PER_PASS if p >= E.SPLIT_FROM else 1)))
    cs = r.step(None, units=units, order=E.ORDER)
    nbytes += len(stream.encode(cs))
    if first is None and cs.triangles.shape[0]:
        first, cpu_first = time.perf_counter() - t0, time.process_time() - c0
total, cpu_total = time.perf_counter() - t0, time.process_time() - c0
objs = {"octree.surface._TABLES": getattr(surface, "_TABLES", None), "codec.transitions.TABLES": getattr(ctr, "TABLES", None),
        "topology_table.TABLE": getattr(tt, "TABLE", None) if tt else None, "transition._MEMO": tr._MEMO,
        "transition._DISK": tr._DISK}
seen = set()
mem = {k: deep(v, seen) for k, v in objs.items() if v is not None}
if tt is not None:
    npat = len(tt.TABLE.index)
else:
    npat = len(surface._TABLES.index)
print(json.dumps(dict(first=first, total=total, cpu_first=cpu_first, cpu_total=cpu_total, imports=t0 - t_start, patterns=npat, build=acc["build"],
                      table=acc["table"], mem=mem, bytes=nbytes)))
"""


def run(src: str | None, level: int, cache_dir: str) -> dict:
    env = dict(os.environ, BASINVIZ_PATTERN_CACHE=cache_dir)
    if src:
        env["PYTHONPATH"] = src
    p = subprocess.run([sys.executable, "-c", CHILD, str(level)], env=env, capture_output=True, text=True,
                       cwd=tempfile.gettempdir(), timeout=900)
    if p.returncode:
        raise RuntimeError(p.stderr[-3000:])
    return json.loads(p.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, default=7)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--compare", default=None, help="another source tree (its src/ dir) to run in the same run")
    ap.add_argument("--src", default=str(ROOT / "src"), help="the source tree measured as 'this' (default: this checkout)")
    a = ap.parse_args(argv)
    trees = {"this": a.src}
    if a.compare:
        trees = {"other": a.compare, **trees}
    res: dict = {(t, m): [] for t in trees for m in ("cold", "warm")}
    with tempfile.TemporaryDirectory(prefix="bench-patterns-") as tmp:
        for t, src in trees.items():  # numba caches of each tree, not timed
            run(src, 4, tempfile.mkdtemp(dir=tmp))
        for i in range(a.repeat):
            for t, src in trees.items():
                d = tempfile.mkdtemp(dir=tmp)
                res[(t, "cold")].append(run(src, a.level, d))
                res[(t, "warm")].append(run(src, a.level, d))  # the cache file the cold run saved at exit
    med = lambda xs: statistics.median(xs)  # noqa: E731
    print(f"Game3D level {a.level}, curvature 20, server schedule + ChangesEncoder; medians of {a.repeat} fresh processes")
    print("wall and CPU (process) seconds from the Refiner's construction; build: pattern_topology's constructive "
          "build; table: building the tables (incl. build); flat: (table - build) per pattern")
    print(f"{'tree':6} {'cache':5} {'first s':>8} {'cpu 1st':>8} {'total s':>8} {'cpu tot':>8} {'patterns':>8} "
          f"{'build s':>8} {'table s':>8} {'flat us':>8} {'memo MB':>8}")
    rows = {}
    for (t, m), rs in res.items():
        flat = [(x["table"] - x["build"]) / max(1, x["patterns"]) * 1e6 for x in rs]
        memb = [sum(x["mem"].values()) / 1e6 for x in rs]
        row = dict(first=med([x["first"] for x in rs]), total=med([x["total"] for x in rs]),
                   cpu_first=med([x["cpu_first"] for x in rs]), cpu_total=med([x["cpu_total"] for x in rs]),
                   patterns=med([x["patterns"] for x in rs]), build=med([x["build"] for x in rs]),
                   table=med([x["table"] for x in rs]), flat=med(flat), mem=med(memb), parts=rs[-1]["mem"])
        rows[(t, m)] = row
        print(f"{t:6} {m:5} {row['first']:8.3f} {row['cpu_first']:8.3f} {row['total']:8.3f} {row['cpu_total']:8.3f} "
              f"{row['patterns']:8.0f} {row['build']:8.3f} {row['table']:8.3f} {row['flat']:8.1f} {row['mem']:8.2f}")
    for (t, m), row in rows.items():
        print(f"  memo bytes {t}/{m}: " + ", ".join(f"{k} {v / 1e6:.2f} MB" for k, v in row["parts"].items()))
    if a.compare:
        print("ratios this/other:")
        for m in ("cold", "warm"):
            o, n = rows[("other", m)], rows[("this", m)]
            print(f"  {m}: first {n['first'] / o['first']:.3f} (cpu {n['cpu_first'] / o['cpu_first']:.3f}), "
                  f"total {n['total'] / o['total']:.3f} (cpu {n['cpu_total'] / o['cpu_total']:.3f}), "
                  f"table-minus-build {(n['table'] - n['build']) / max(1e-9, o['table'] - o['build']):.3f}, "
                  f"memo bytes {n['mem'] / o['mem']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
