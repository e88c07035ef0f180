"""Refinement-engine cost per classified point and per final triangle (issue 11), by stage.

    .venv/bin/python benchmarks/bench_engine.py [--configs game3d:8:20 game3d:8:0 …] [--mode compute|session]
        [--base REV [--base-tree DIR]] [--uniform] [--repeat 1] [--json FILE]

Each configuration ``system:level:curvature`` runs in a fresh process (so peak RSS is its own) after a
small warm-up run in that process (numba kernels loaded, transition-topology table seeded from the
pattern disk cache). ``--mode compute`` is ``basinviz compute``: ``Refiner.run(emit=False)`` then one
triangulation of the final model (``Refiner.soup()``); ``--mode session`` is the server's engine in
process: ``RefinerEngine.step(view)`` until done with an in-memory store, every change set merged per
8 steps and encoded on the session's codec stream, as the sender does.

Columns: wall, process CPU (all threads), classification-kernel CPU (process CPU inside
``basinviz.classify.classify``), engine CPU = process − classification, the engine per classified
point (µs) and per final triangle (µs), and the engine split by stage (exclusive CPU seconds: time
inside a nested stage counts for the inner one only). Stages are attributed by wrapping the
functions that implement them (the same names exist in the previous commit's tree), so ``--base REV``
measures that commit's tree the same way, in the same run (a ``git worktree`` in a temp dir).
``--uniform`` adds the brute-force baseline for Game3D rows: classify the whole ``(2^L+1)^3`` lattice +
``mesh.extract``.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ["game3d:8:20", "game3d:8:0", "game3d:9:20", "game3d:9:0", "game3d:10:20", "game3d:10:0",
           "lorenz:7:20", "lorenz:8:20", "lorenz84:6:20"]
STAGES = ["select", "curvature", "probes", "subdivide", "consistency", "mesh", "caps", "changes", "merge",
          "encode", "store", "classify"]

# (module, attribute path, stage): wrapped where they exist (this tree or an older one)
WRAP = [
    ("basinviz.classify", "classify", "classify"),
    ("basinviz.octree.refine", "Refiner.unit_leaves", "select"),
    ("basinviz.octree.refine", "Refiner._pick", "select"),
    ("basinviz.octree.refine", "Refiner._curved", "curvature"),
    ("basinviz.octree.refine", "Refiner._probe", "probes"),
    ("basinviz.octree.forest", "Forest.subdivide", "subdivide"),
    ("basinviz.octree.refine", "check", "consistency"),
    ("basinviz.octree.forest", "Forest.touching", "consistency"),
    ("basinviz.octree.refine", "Refiner._mesh", "mesh"),
    ("basinviz.octree.refine", "Refiner.soup", "mesh"),
    ("basinviz.octree.refine", "Refiner._build_patches", "caps"),
    ("basinviz.octree.refine", "Refiner._changeset", "changes"),
    ("basinviz.server.refiner_engine", "RefinerEngine.merge", "merge"),
    ("basinviz.server.refiner_engine", "RefinerEngine.encode", "encode"),
    ("basinviz.server.known", "KnownLabels.lookup", "store"),
    ("basinviz.server.known", "KnownLabels.record", "store"),
]


# ----------------------------------------------------------------------------- child process
def _instrument():
    """Wrap the stage functions; returns the dict of exclusive CPU seconds per stage."""
    import functools
    import importlib
    import time

    acc = {s: 0.0 for s in STAGES}
    stack = []  # [stage, start, child seconds]

    def wrap(fn, stage):
        @functools.wraps(fn)
        def w(*a, **k):
            t = time.process_time()
            stack.append([stage, t, 0.0])
            try:
                return fn(*a, **k)
            finally:
                st, t0, child = stack.pop()
                dt = time.process_time() - t0
                acc[st] += dt - child
                if stack:
                    stack[-1][2] += dt
        return w

    for mod, path, stage in WRAP:
        try:
            m = importlib.import_module(mod)
        except ImportError:
            continue
        parts = path.split(".")
        owner = m
        for p in parts[:-1]:
            owner = getattr(owner, p, None)
            if owner is None:
                break
        if owner is None or not hasattr(owner, parts[-1]):
            continue
        fn = getattr(owner, parts[-1])
        setattr(owner, parts[-1], wrap(fn, stage))
    return acc


def _compute(spec, level, curvature):
    from basinviz.octree import Refiner

    r = Refiner(spec, max_level=level, curvature=curvature)
    r.run(emit=False)
    tris = r.soup()[0]
    return r.stats()["classified_points"], len(tris), bool(r.done)


def _session(spec, level, curvature, view=(1.0, 0.8, 0.6)):
    from basinviz.server.refiner_engine import RefinerEngine
    from basinviz.store.sqlite import Store

    with tempfile.TemporaryDirectory() as d:
        store = Store(d)
        eng = RefinerEngine(spec, settings=dict(max_level=level, curvature=curvature, smoothing=0.0,
                                                edge_search=0), store=store)
        eng.prologue()
        pending, nbytes = [], 0
        while True:
            res = eng.step(view)
            if res is not None:
                pending.append(res.changes)
            done = eng.stats().done
            if pending and (len(pending) >= 8 or done or res is None):
                nbytes += sum(len(f) for f in eng.encode(eng.merge(pending)))
                pending = []
            if done or res is None:
                break
        s = eng.stats()
        return s.new_classified, s.triangles, bool(s.done), nbytes


def _uniform(spec, level):
    import numpy as np

    from basinviz import lattice
    from basinviz.classify import classify
    from basinviz.mesh import extract

    n = 1 << level
    ax = np.arange(n + 1)
    lo, hi = spec.domain
    labels = np.empty((n + 1) ** 3, np.int16)
    rows = (n + 1) ** 2  # one x-slab per batch: bounded temporaries at level 10
    for i in range(n + 1):
        P = np.stack(np.meshgrid([i], ax, ax, indexing="ij"), -1).reshape(-1, 3)
        labels[i * rows:(i + 1) * rows] = classify(spec, lattice.lattice_to_domain(P, lo, hi, max_level=level)).labels
    m = extract(labels.reshape(n + 1, n + 1, n + 1), lo=lo, hi=hi)
    return (n + 1) ** 3, int(m.n_faces), True


def child(args) -> int:
    import resource
    import time

    from basinviz.systems import system

    name, level, curv = args.config.split(":")
    level, curv = int(level), float(curv)
    spec = system(name)
    warm = system(name, **({"mu": 2.0} if name == "game3d" else {}))
    acc = _instrument()
    if args.mode == "uniform":
        _uniform(warm, 5)
    else:
        _compute(warm, min(level, 5), curv)
        if args.mode == "session":
            _session(warm, min(level, 5), curv)
    for k in acc:
        acc[k] = 0.0
    w0, c0 = time.perf_counter(), time.process_time()
    nbytes = 0
    if args.mode == "compute":
        points, tris, done = _compute(spec, level, curv)
    elif args.mode == "session":
        points, tris, done, nbytes = _session(spec, level, curv)
    else:
        points, tris, done = _uniform(spec, level)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    out = dict(config=args.config, mode=args.mode, wall=wall, cpu=cpu, classify=acc["classify"],
               stages={k: v for k, v in acc.items() if k != "classify"}, points=points, triangles=tris, done=done,
               bytes=nbytes, peak_rss=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)
    print("RESULT " + json.dumps(out), flush=True)
    return 0


# ----------------------------------------------------------------------------- parent
def run_one(src: Path, config: str, mode: str) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src))
    p = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--child", "--config", config, "--mode", mode],
                       env=env, capture_output=True, text=True, cwd=str(src.parent))
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    raise RuntimeError(f"{config} ({mode}, {src}) failed:\n{p.stderr[-3000:]}")


def worktree(rev: str) -> Path:
    d = Path(tempfile.mkdtemp(prefix="bvbase-"))
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(d / "tree"), rev], check=True,
                   capture_output=True)
    return d / "tree"


def fmt_row(tag, r):
    eng = r["cpu"] - r["classify"]
    pp = eng / max(1, r["points"]) * 1e6
    pt = eng / max(1, r["triangles"]) * 1e6
    st = " ".join(f"{r['stages'].get(s, 0.0):6.2f}" for s in STAGES if s != "classify")
    b = f"{r['bytes'] / max(1, r['triangles']):5.3f}" if r.get("bytes") else "    -"
    return (f"{r['config']:>14} {tag:>8} {r['wall']:7.2f} {r['cpu']:7.2f} {r['classify']:6.2f} {eng:7.2f} "
            f"{pp:7.2f} {pt:7.2f} {r['points']:>10,} {r['triangles']:>9,} {b} {r['peak_rss'] / 2**20:7.0f} | {st}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--configs", nargs="+", default=DEFAULT, help="system:level:curvature …")
    ap.add_argument("--mode", choices=["compute", "session", "uniform"], default="compute")
    ap.add_argument("--base", default=None, help="also measure this git revision (e.g. HEAD~1), interleaved")
    ap.add_argument("--base-tree", default=None,
                    help="with --base: an existing checkout of that revision (numba caches already warm) instead of "
                         "a fresh git worktree")
    ap.add_argument("--uniform", action="store_true", help="add the uniform-lattice baseline for game3d rows")
    ap.add_argument("--repeat", type=int, default=1, help="runs per row (medians are printed)")
    ap.add_argument("--json", default=None, help="write all results to this file")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--config", default=None, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        return child(a)
    import statistics

    trees = [("this", ROOT / "src")]
    base = None
    if a.base:
        base = Path(a.base_tree) if a.base_tree else worktree(a.base)
        trees.append((a.base[:8], base / "src"))
    load = os.getloadavg()
    print(f"bench_engine mode={a.mode} load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f}; "
          f"seconds are CPU unless 'wall'; engine = process CPU - classification CPU")
    print(f"{'config':>14} {'tree':>8} {'wall':>7} {'cpu':>7} {'class':>6} {'engine':>7} {'µs/pt':>7} {'µs/tri':>7} "
          f"{'classified':>10} {'triangles':>9} {'B/tri':>5} {'RSS MB':>7} | "
          + " ".join(f"{s[:6]:>6}" for s in STAGES if s != "classify"))
    results = []
    try:
        for cfg in a.configs:
            rows = {}
            jobs = [(tag, src, a.mode) for tag, src in trees]
            if a.uniform and cfg.startswith("game3d"):
                jobs.append(("uniform", ROOT / "src", "uniform"))
            for _ in range(a.repeat):
                for tag, src, mode in jobs:  # interleaved: this, base, uniform, this, base, …
                    rows.setdefault(tag, []).append(run_one(src, cfg, mode))
            for tag, rs in rows.items():
                med = dict(rs[0])
                for k in ("wall", "cpu", "classify"):
                    med[k] = statistics.median(r[k] for r in rs)
                med["stages"] = {s: statistics.median(r["stages"].get(s, 0.0) for r in rs) for s in STAGES}
                med["tree"] = tag
                results.append(med)
                print(fmt_row(tag, med), flush=True)
            ref = rows.get("this")
            for tag, rs in rows.items():
                if tag == "this" or not ref:
                    continue
                w = statistics.median(r["wall"] for r in ref) / statistics.median(r["wall"] for r in rs)
                e = (statistics.median(r["cpu"] - r["classify"] for r in ref)
                     / max(1e-9, statistics.median(r["cpu"] - r["classify"] for r in rs)))
                same = (ref[0]["points"], ref[0]["triangles"]) == (rs[0]["points"], rs[0]["triangles"])
                print(f"{'':>14} {'':>8} this/{tag}: wall {w:.2f}x, engine CPU {e:.2f}x"
                      + ("" if tag == "uniform" else f", same counts: {same}"), flush=True)
    finally:
        if base is not None and not a.base_tree:  # a checkout given by the caller stays
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(base)], capture_output=True)
            shutil.rmtree(base.parent, ignore_errors=True)
    if a.json:
        Path(a.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
