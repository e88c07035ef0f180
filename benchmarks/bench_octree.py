"""Adaptive octree (§3) vs the uniform lattice on Game3D: classifications, time, memory.

Usage: ``python benchmarks/bench_octree.py [--levels 6 7 8 9] [--uniform-max 7] [--curvature 0 10]
[--repeat 1] [--probes-check]``. Prints one table; ratios are measured in the same run.
Targets (issue 4): level 8 with ≤ 5 % of the full grid's classifications, ≤ 15 s end to end,
≤ 200 bytes of memory per classified point.
"""
from __future__ import annotations

import argparse
import statistics
import time
import tracemalloc

import numpy as np

from basinviz import lattice
from basinviz.octree import Refiner
from basinviz.systems import system


def run_octree(spec, level, curvature, probes=0, *, memory=False):
    """End to end: refine to ``level`` (no intermediate change sets) + triangulate the final model.
    With ``memory`` the run is traced by tracemalloc (slower; numpy buffers are traced) for the peak."""
    if memory:
        tracemalloc.start()
    t0 = time.perf_counter()
    r = Refiner(spec, max_level=level, curvature=curvature, probes=probes).run(emit=False)
    t1 = time.perf_counter()
    tri = r.soup()[0]
    t2 = time.perf_counter()
    peak = tracemalloc.get_traced_memory()[1] if memory else 0
    if memory:
        tracemalloc.stop()
    s = r.stats()
    return dict(refine=t1 - t0, mesh=t2 - t1, total=t2 - t0, points=s["classified_points"], leaves=s["leaves"],
                kinds=s["leaves_by_kind"], triangles=len(tri), peak=peak, probe_hits=s["probe_hits"],
                probe_points=s["probe_points"], state=s["memory_bytes"], refiner=r)


def run_uniform(spec, level, *, memory=False):
    from basinviz.classify import classify
    from basinviz.mesh import extract

    n = 1 << level
    if memory:
        tracemalloc.start()
    t0 = time.perf_counter()
    ax = np.arange(n + 1)
    P = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1).reshape(-1, 3)
    lo, hi = spec.domain
    c = classify(spec, lattice.lattice_to_domain(P, lo, hi, max_level=level))
    m = extract(c.labels.reshape(n + 1, n + 1, n + 1), lo=lo, hi=hi)
    t1 = time.perf_counter()
    peak = tracemalloc.get_traced_memory()[1] if memory else 0
    if memory:
        tracemalloc.stop()
    return dict(total=t1 - t0, points=(n + 1) ** 3, triangles=m.n_faces, peak=peak)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--levels", type=int, nargs="+", default=[6, 7, 8, 9])
    ap.add_argument("--uniform-max", type=int, default=7)
    ap.add_argument("--curvature", type=float, nargs="+", default=[0.0, 10.0])
    ap.add_argument("--repeat", type=int, default=1, help="runs per row (median time)")
    ap.add_argument("--probes-check", action="store_true", help="missed-parts probes on game3d and newton3d")
    a = ap.parse_args()
    spec = system("game3d")
    for c in a.curvature:  # warm numba caches and the memoised transition patterns
        Refiner(spec, max_level=6, curvature=c).run(emit=False).soup()
    print(f"{'L':>2} {'curv':>5} {'classified':>11} {'(2^L+1)^3':>11} {'ratio':>7} {'refine s':>8} {'mesh s':>7} "
          f"{'total s':>8} {'triangles':>10} {'leaves s/b/g':>24} {'peak MB':>8} {'B/pt':>6} {'state B/pt':>10} | "
          f"{'uniform s':>9} {'uni tris':>9} {'uni MB':>7} {'time ratio':>10}")
    for L in a.levels:
        uni = None
        if L <= a.uniform_max:
            uni = run_uniform(spec, L)
            uni["peak"] = run_uniform(spec, L, memory=True)["peak"]
        for curv in a.curvature:
            runs = [run_octree(spec, L, curv) for _ in range(a.repeat)]
            o = runs[0]
            o["peak"] = run_octree(spec, L, curv, memory=True)["peak"]
            tot = statistics.median(x["total"] for x in runs)
            full = (2 ** L + 1) ** 3
            k = o["kinds"]
            leaves = f"{k['simple']}/{k['binary']}/{k['general']}"
            u = (f"{uni['total']:9.2f} {uni['triangles']:9d} {uni['peak'] / 1e6:7.1f} {uni['total'] / tot:10.2f}"
                 if uni else f"{'-':>9} {'-':>9} {'-':>7} {'-':>10}")
            print(f"{L:2d} {curv:5.1f} {o['points']:11d} {full:11d} {o['points'] / full:7.4f} "
                  f"{statistics.median(x['refine'] for x in runs):8.2f} {statistics.median(x['mesh'] for x in runs):7.2f} "
                  f"{tot:8.2f} {o['triangles']:10d} {leaves:>24} {o['peak'] / 1e6:8.1f} "
                  f"{o['peak'] / o['points']:6.0f} {o['state'] / o['points']:10.0f} | {u}", flush=True)
    if a.probes_check:
        print("\nmissed-parts guard (probes per simple cell → probe points, disagreeing probes, extra classified, "
              "labels found)")
        for name, L in (("game3d", 7), ("newton3d", 6)):
            sp = system(name)
            base = run_octree(sp, L, 0.0)
            labs0 = set(np.unique(np.concatenate(base["refiner"].current_model().soup()[1:3])).tolist())
            for k in (8, 32):
                pr = run_octree(sp, L, 0.0, probes=k)
                labs = set(np.unique(np.concatenate(pr["refiner"].current_model().soup()[1:3])).tolist())
                print(f"{name:9} L={L} probes={k:3d}: {pr['probe_points']:7d} probe points, {pr['probe_hits']:5d} hits, "
                      f"classified {base['points']} → {pr['points']} (+{pr['points'] - base['points']}), "
                      f"triangles {base['triangles']} → {pr['triangles']}, labels {sorted(labs0)} → {sorted(labs)}")


if __name__ == "__main__":
    main()
