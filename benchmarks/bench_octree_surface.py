"""Benchmark: per-leaf octree triangulation (§3.1.2) vs the raw uniform cell kernel on the same leaves.

    .venv/bin/python benchmarks/bench_octree_surface.py [--level 8] [--curvature 0 20] [--repeat 5]

Per curvature: the final forest of ``Refiner(system("game3d"), max_level=--level, curvature=c).run()``;
its non-simple leaves are triangulated by ``octree.surface.mesh_leaves`` (18 optional samples per
leaf from the label cache, pattern grouping, transition cells) and by ``mesh.cells.triangulate_cells``
(every leaf as a plain cell: the ratio is the cost of the octree's extra work), and the §4 caps by
``octree.boundary.boundary_faces`` over all leaves. Wall time, median of ``--repeat`` after a
warm-up call (numba caches and memoised transition patterns loaded).
"""
from __future__ import annotations

import argparse
import os

import numpy as np

from basinviz.mesh.cells import triangulate_cells
from basinviz.octree import Refiner
from basinviz.octree.boundary import boundary_faces
from basinviz.octree.surface import mesh_leaves
from basinviz.systems import system
from timing import median_time


def row(level: int, curvature: float, repeat: int) -> dict:
    r = Refiner(system("game3d"), max_level=level, curvature=curvature).run(emit=False)
    f = r.forest
    lv = f.leaves()
    mixed = np.flatnonzero((lv.labels != lv.labels[:, :1]).any(axis=1))
    sub = f.leaves(lv.index[mixed])
    N = f.max_level
    size = np.int64(1) << (N - sub.level.astype(np.int64))
    m = mesh_leaves(sub, cache=f.cache, max_level=N)
    b = boundary_faces(lv, cache=f.cache, max_level=N)
    return {"leaves": len(mixed), "transition": int(m.transition.sum()), "triangles": int(m.triangles.shape[0]),
            "mesh_leaves": median_time(lambda: mesh_leaves(sub, cache=f.cache, max_level=N), repeat, warmup=True),
            "raw": median_time(lambda: triangulate_cells(sub.labels, sub.origin, size), repeat, warmup=True),
            "caps": median_time(lambda: boundary_faces(lv, cache=f.cache, max_level=N), repeat, warmup=True),
            "cap_tris": int(b.triangles.shape[0])}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--level", type=int, default=8)
    ap.add_argument("--curvature", type=float, nargs="+", default=[0.0, 20.0])
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args(argv)
    print(f"Game3D level {a.level}, non-simple leaves of the final forest; wall s, median of {a.repeat}, "
          f"load average {os.getloadavg()[0]:.1f}")
    print(f"  {'curvature':>9} {'leaves':>8} {'transition':>10} {'triangles':>9} {'mesh_leaves':>11} {'raw kernel':>10}"
          f" {'ratio':>6} {'caps (all leaves)':>17} {'cap tris':>8}")
    for c in a.curvature:
        x = row(a.level, c, a.repeat)
        print(f"  {c:>9g} {x['leaves']:>8,} {x['transition']:>10,} {x['triangles']:>9,} {x['mesh_leaves']:>11.3f}"
              f" {x['raw']:>10.3f} {x['mesh_leaves'] / x['raw']:>5.1f}x {x['caps']:>17.3f} {x['cap_tris']:>8,}")


if __name__ == "__main__":
    main()
