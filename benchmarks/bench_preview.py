"""Benchmark: cutting-plane preview (§4) from stored classifications vs the full slice — deterministic.

    .venv/bin/python benchmarks/bench_preview.py [--configs game3d:7 voronoi:6 newton3d:6] [--res 256]

Per config ``system:level``: ``Refiner(system, max_level=level, curvature=--curvature).run()``, then
on 9 planes (x, y, z at 30 / 50 / 70 % of the box) the share of pixels where
``Refiner.preview_slice`` (zero new classifications) equals ``basinviz.classify.slice`` at
``--res``². Prints median, min and max agreement. No timing: independent of the machine's load.
"""
from __future__ import annotations

import argparse

import numpy as np

from basinviz.classify import slice as full_slice
from basinviz.octree import Refiner
from basinviz.systems import system


def agreement(name: str, level: int, *, res: int, curvature: float) -> list[float]:
    r = Refiner(system(name), max_level=level, curvature=curvature).run(emit=False)
    lo, hi = (np.asarray(v, float) for v in r.spec.domain)
    out = []
    for k, axis in enumerate("xyz"):
        for frac in (0.3, 0.5, 0.7):
            at = float(lo[k] + frac * (hi[k] - lo[k]))
            before = r.stats()["classified_points"]
            pv = r.preview_slice(axis, at, res)
            assert r.stats()["classified_points"] == before  # the preview classifies nothing
            full = full_slice(r.spec, axis=axis, at=at, res=res, catalog=r.catalog)
            out.append(float((pv == full.labels).mean()))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", nargs="+", default=["game3d:7", "voronoi:6", "newton3d:6"], help="system:level")
    ap.add_argument("--res", type=int, default=256)
    ap.add_argument("--curvature", type=float, default=0.0)
    a = ap.parse_args(argv)
    print(f"preview vs full slice, {a.res}² pixels, 9 planes (x, y, z at 30/50/70 %), curvature {a.curvature}")
    print(f"  {'config':<14} {'median':>8} {'min':>8} {'max':>8}")
    for cfg in a.configs:
        name, level = cfg.split(":")
        ag = agreement(name, int(level), res=a.res, curvature=a.curvature)
        print(f"  {cfg:<14} {100 * np.median(ag):>7.1f}% {100 * min(ag):>7.1f}% {100 * max(ag):>7.1f}%")


if __name__ == "__main__":
    main()
