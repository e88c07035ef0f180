"""Benchmark: classification speed of the built-in flows (Lorenz84, Lorenz, Thomas), this tree vs an
older checkout, in the same run.

Per flow two point sets: uniform random points of the domain, and points near basin boundaries
(uniform in the cells of a coarse 13³ lattice whose corners carry different labels; they have the
long transients an octree session spends its time on). Each round runs one worker process per
version (interleaved, so the shared machine's load hits both alike); a worker seeds the catalog
without the disk cache (timed: what a fresh process pays), then runs the blocked kernel once per
point set (after a warm-up). Reported: medians over rounds of CPU seconds (process CPU time, less
sensitive to other jobs than wall time), points per CPU-second, RK4 steps per point, and the
fraction of points on which both versions give the same label.

    .venv/bin/python benchmarks/bench_flows.py --old /tmp/old/src [--n 2000] [--repeats 3]

``--old``: the ``src`` directory of an older checkout (``git worktree add /tmp/old <commit>``);
without it only this tree is measured.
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

import numpy as np

from timing import Stopwatch

HERE = Path(__file__).resolve()
SRC = HERE.parents[1] / "src"
FLOWS = ("lorenz84", "lorenz", "thomas")


def boundary_points(spec, n: int, *, res: int = 13, seed: int = 3) -> np.ndarray:
    """``n`` points uniform in the cells of a ``res``³ lattice whose 8 corners are not all alike."""
    from basinviz.classify import classify

    lo, hi = (np.asarray(v, np.float64) for v in spec.domain)
    axes = [np.linspace(lo[d], hi[d], res) for d in range(3)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    lab = classify(spec, np.stack([X.ravel(), Y.ravel(), Z.ravel()], 1)).labels.reshape(res, res, res)
    c = [lab[i:res - 1 + i, j:res - 1 + j, k:res - 1 + k] for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    mixed = np.argwhere(np.any(np.stack(c) != c[0][None], axis=0))
    rng = np.random.default_rng(seed)
    cells = mixed[rng.integers(0, len(mixed), n)]
    h = (hi - lo) / (res - 1)
    return lo + (cells + rng.random((n, 3))) * h, len(mixed) / (res - 1) ** 3


def worker(inp: str, out: str, threads: int) -> None:
    """Child process: time seeding and one kernel run per point set with the basinviz on sys.path."""
    os.environ["BASINVIZ_NO_CATALOG_CACHE"] = "1"
    from basinviz import system
    from basinviz.classify import engine

    data = np.load(inp)
    res = {}
    for name in json.loads(str(data["names"])):
        spec = system(name)
        prep = engine.prepare(spec)
        prep.run(prep.empty_catalog(), data[f"{name}_random"][:4], threads=1)  # load / compile the kernel
        with Stopwatch() as sw:
            cat = engine.seeded_catalog(prep, threads=threads)
        seed = (sw.wall, sw.cpu)
        prep.run(cat, data[f"{name}_random"][:64], threads=threads)  # warm-up
        for kind in ("random", "boundary"):
            pts = data[f"{name}_{kind}"]
            with Stopwatch() as sw:
                lab, _, it, _ = prep.run(cat, pts, threads=threads)
            res[f"{name}_{kind}"] = dict(wall=sw.wall, cpu=sw.cpu,
                                         samples=int(it.sum()), labels=lab.tolist(), catalog=len(cat))
        res[f"{name}_seed"] = dict(wall=seed[0], cpu=seed[1], steps=prep.settings.sample_steps)
    Path(out).write_text(json.dumps(res))


def run_worker(src: Path, inp: Path, tmp: Path, threads: int) -> dict:
    out = tmp / "out.json"
    env = dict(os.environ, PYTHONPATH=str(src))
    subprocess.run([sys.executable, str(HERE), "--worker", str(inp), str(out), str(threads)], env=env, check=True)
    return json.loads(out.read_text())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", type=Path, help="src directory of an older checkout to compare with")
    ap.add_argument("--n", type=int, default=2000, help="points per set (default 2000)")
    ap.add_argument("--repeats", type=int, default=3, help="interleaved rounds (default 3)")
    ap.add_argument("--threads", type=int, default=1, help="numba threads per worker (default 1)")
    ap.add_argument("--systems", default=",".join(FLOWS))
    ap.add_argument("--worker", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        return worker(args.worker[0], args.worker[1], int(args.worker[2]))
    sys.path.insert(0, str(SRC))
    from basinviz import system

    names = args.systems.split(",")
    versions = {"new": SRC} | ({"old": args.old.resolve()} if args.old else {})
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        data, frac = {"names": np.array(json.dumps(names))}, {}
        for name in names:
            spec = system(name)
            lo, hi = (np.asarray(v, np.float64) for v in spec.domain)
            data[f"{name}_random"] = lo + np.random.default_rng(11).random((args.n, 3)) * (hi - lo)
            data[f"{name}_boundary"], frac[name] = boundary_points(spec, args.n)
        np.savez(tmp / "in.npz", **data)
        rounds = {v: [] for v in versions}
        for _ in range(args.repeats):
            for v, src in versions.items():
                rounds[v].append(run_worker(src, tmp / "in.npz", tmp, args.threads))
    load = os.getloadavg()[0]
    print(f"flows, {args.n} points per set, {args.threads} thread(s), median of {args.repeats} interleaved rounds, "
          f"load average {load:.1f}; CPU = process CPU time")
    print(f"{'system':<9} {'points':<9} {'ver':<4} {'CPU s':>7} {'pts/CPU-s':>10} {'pts/s wall':>10} "
          f"{'RK4 steps/pt':>12} {'speed-up':>8} {'same labels':>11}")
    for name in names:
        for kind in ("random", "boundary"):
            key = f"{name}_{kind}"
            med = {v: {q: statistics.median(r[key][q] for r in rounds[v]) for q in ("cpu", "wall")}
                   for v in versions}
            for v in versions:
                r0 = rounds[v][0][key]
                steps = r0["samples"] * rounds[v][0][f"{name}_seed"]["steps"] / args.n
                same = ""
                if v == "new" and "old" in versions:
                    same = f"{100 * np.mean(np.array(r0['labels']) == np.array(rounds['old'][0][key]['labels'])):.2f} %"
                up = med["old"]["cpu"] / med[v]["cpu"] if "old" in versions else 1.0
                label = kind if kind == "random" else f"boundary"
                print(f"{name:<9} {label:<9} {v:<4} {med[v]['cpu']:>7.3f} {args.n / med[v]['cpu']:>10.0f} "
                      f"{args.n / med[v]['wall']:>10.0f} {steps:>12.0f} {up:>8.2f} {same:>11}")
        for v in versions:
            s = statistics.median(r[f"{name}_seed"]["cpu"] for r in rounds[v])
            print(f"{name:<9} {'seeding':<9} {v:<4} {s:>7.3f}   (2048 Halton points + discovery, no disk cache)")
        print(f"{name:<9} boundary points: in {100 * frac[name]:.0f} % of the 12³ cells (mixed corner labels)")


if __name__ == "__main__":
    main()
