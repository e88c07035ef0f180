"""Benchmark: accuracy of uniform-lattice surfaces (§2.1 edge search, §2.3 smoothing) — deterministic.

    .venv/bin/python benchmarks/bench_mesh_accuracy.py [--n 40] [--planes 8]

Sphere: radius 0.31 at (0.513, 0.507, 0.491) of the unit box on an ``(n+1)^3`` lattice (the set-up of
``tests/test_mesh_smoothing.py``); mean / max distance of the interface vertices to the true sphere,
in cells, and the extra classifications edge search costs. Tilted planes: ``--planes`` planes with
random normals (seed 0) through the box centre; mean angle between the interface faces' normals and
the true normal, per smoothing factor. No timing: the numbers do not depend on the machine's load.
"""
from __future__ import annotations

import argparse

import numpy as np

from basinviz.mesh import KIND_INTERFACE, extract

R = 0.31
C = np.array([0.513, 0.507, 0.491])


def _grid(n):
    ax = np.linspace(0, 1, n + 1)
    return np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), axis=-1)


def sphere_rows(n):
    lab = (np.linalg.norm(_grid(n) - C, axis=-1) < R).astype(np.int16)

    def classify(points):
        return (np.linalg.norm(points - C, axis=1) < R).astype(np.int16)

    def err(m):
        used = np.unique(m.faces[m.kind == KIND_INTERFACE])
        return np.abs(np.linalg.norm(m.vertices[used].astype(np.float64) - C, axis=1) - R) * n

    rows = []
    for name, kw in [("midpoints (no smoothing)", {}), ("smoothing 0.5", {"smoothing": 0.5}),
                     ("smoothing 1.0", {"smoothing": 1.0}), ("smoothing 1.5", {"smoothing": 1.5})] + [
            (f"edge search k = {k}", {"edge_search": k, "classify_points": classify}) for k in (1, 3, 5)]:
        m = extract(lab, **kw)
        e = err(m)
        rows.append((name, float(e.mean()), float(e.max()), int(m.stats.get("extra_classifications", 0))))
    return rows


def plane_rows(n, planes, factors=(0.0, 0.5, 0.75, 1.0)):
    rng = np.random.default_rng(0)
    normals = rng.normal(size=(planes, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    p = _grid(n)
    out = {f: [] for f in factors}
    for nrm in normals:
        lab = ((p - 0.5) @ nrm > 0).astype(np.int16)
        for f in factors:
            m = extract(lab, smoothing=f, boundary=False)
            v = m.vertices[m.faces[m.kind == KIND_INTERFACE]].astype(np.float64)
            fn = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
            fn /= np.linalg.norm(fn, axis=1, keepdims=True)
            # faces point out of the lower label (0 = below the plane): along +nrm
            out[f].append(np.degrees(np.arccos(np.clip(fn @ nrm, -1, 1))).mean())
    return [(f, float(np.mean(v))) for f, v in out.items()]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=40, help="cells per axis (lattice (n+1)^3)")
    ap.add_argument("--planes", type=int, default=8, help="tilted planes averaged")
    a = ap.parse_args(argv)
    print(f"sphere radius {R * a.n:.1f} cells, lattice {a.n + 1}^3: distance of interface vertices to the sphere (cells)")
    print(f"  {'mode':<26} {'mean':>7} {'max':>7} {'extra classifications':>22}")
    for name, mean, mx, extra in sphere_rows(a.n):
        print(f"  {name:<26} {mean:>7.3f} {mx:>7.3f} {extra:>22,}")
    print(f"tilted planes ({a.planes}, lattice {a.n + 1}^3): mean angle of face normals to the true normal")
    for f, ang in plane_rows(a.n, a.planes):
        print(f"  smoothing {f:<4} {ang:>6.1f}°")


if __name__ == "__main__":
    main()
