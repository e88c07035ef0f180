"""Benchmark: multi-label surface extraction on a uniform lattice (meshing only).

basinviz ``mesh.extract`` vs VTK ``vtkSurfaceNets3D`` and ``vtkDiscreteFlyingEdges3D`` on a
deterministic 5-label warped-Voronoi volume (triple lines, quadruple points, a small
inclusion), 1 and 2 threads, same run. Prints Mvoxels/s (median of repeats), triangles, and
whether every interface is emitted once (measured: duplicate triangles by vertex positions).

    .venv/bin/python benchmarks/bench_mesh.py [--sizes 128 256] [--repeats 3]
"""
from __future__ import annotations

import argparse
import statistics

import numpy as np

from timing import Stopwatch


def volume(n: int) -> np.ndarray:
    """5 warped Voronoi cells + a small spherical inclusion (label 5)."""
    from scipy.spatial import cKDTree

    rng = np.random.default_rng(12345)
    seeds = rng.random((5, 3))
    ax = np.linspace(0.0, 1.0, n + 1)
    out = np.empty((n + 1, n + 1, n + 1), np.int16)
    tree = cKDTree(seeds)
    yy, zz = np.meshgrid(ax, ax, indexing="ij")
    for i, x in enumerate(ax):
        p = np.stack([np.full_like(yy, x), yy, zz], axis=-1).reshape(-1, 3)
        w = p + 0.06 * np.sin(6.0 * p[:, [1, 2, 0]] + 1.0)
        lab = tree.query(w)[1].astype(np.int16)
        r = np.linalg.norm(p - [0.62, 0.41, 0.37], axis=1)
        lab[r < 0.06] = 5
        out[i] = lab.reshape(n + 1, n + 1)
    return out


def _dups(tri_pts: np.ndarray) -> int:
    """Triangles whose vertex set (by position) occurs more than once."""
    span = np.ptp(tri_pts.reshape(-1, 3), axis=0).max() or 1.0
    q = np.round((tri_pts - tri_pts.reshape(-1, 3).min(axis=0)) / span * 8000).astype(np.int64)
    k = np.sort(q[:, :, 0] + (q[:, :, 1] << 21) + (q[:, :, 2] << 42), axis=1)
    _, c = np.unique(k, axis=0, return_counts=True)
    return int((c > 1).sum())


def prep_basinviz(lab):
    from basinviz.mesh import extract

    def run(threads):
        m = extract(lab, boundary=False, threads=threads)
        return m.n_faces, lambda: m.vertices[m.faces]

    return run


def prep_vtk(lab, which):
    """Build the vtkImageData outside the timing (meshing only)."""
    import vtk
    from vtk.util import numpy_support

    img = vtk.vtkImageData()
    nx, ny, nz = lab.shape
    img.SetDimensions(nx, ny, nz)
    # vtk's x index varies fastest: our [x, y, z] C-order array transposed
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(lab.transpose(2, 1, 0)).ravel(), deep=True)
    img.GetPointData().SetScalars(arr)
    labels = np.unique(lab)

    def run(threads):
        vtk.vtkSMPTools.Initialize(threads)
        f = vtk.vtkSurfaceNets3D() if which == "surfacenets" else vtk.vtkDiscreteFlyingEdges3D()
        f.SetInputData(img)
        for i, v in enumerate(labels):
            f.SetValue(i, float(v))
        if which == "surfacenets":
            f.SmoothingOff()
            f.SetOutputMeshTypeToTriangles()
        else:
            f.ComputeNormalsOff()
            f.ComputeGradientsOff()
            f.ComputeScalarsOff()
        f.Update()
        out = f.GetOutput()

        def tris():
            pts = numpy_support.vtk_to_numpy(out.GetPoints().GetData())
            polys = numpy_support.vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
            return pts[polys]

        return out.GetNumberOfPolys(), tris

    return run


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 256])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    import numba

    from basinviz.mesh import extract

    extract(volume(8), threads=1)  # compile / load the numba cache outside the timings
    rows = []
    for n in args.sizes:
        lab = volume(n)
        cells = n ** 3
        methods = (("basinviz", prep_basinviz(lab)), ("vtkSurfaceNets3D", prep_vtk(lab, "surfacenets")),
                   ("vtkDiscreteFlyingEdges3D", prep_vtk(lab, "dfe")))
        for threads in (1, 2):
            if threads > numba.config.NUMBA_NUM_THREADS:
                continue
            for name, fn in methods:
                fn(threads)  # warm-up (thread pools, caches)
                times, cpu = [], []
                for _ in range(args.repeats):
                    with Stopwatch() as sw:
                        ntri, tris = fn(threads)
                    times.append(sw.wall)
                    cpu.append(sw.cpu)
                med = statistics.median(times)
                once = "yes" if _dups(tris()) == 0 else "no"
                rows.append((n, threads, name, cells / med / 1e6, cells / statistics.median(cpu) / 1e6, ntri, once))
    print(f"{'size':>5} {'thr':>3} {'method':<26} {'Mvox/s':>8} {'ratio':>6} {'cpu Mvox/s':>10} {'ratio':>6} "
          f"{'triangles':>10} {'once':>5}")
    for n, th, name, mv, mc, ntri, once in rows:
        ref = [r for r in rows if r[0] == n and r[1] == th and r[2] == "vtkDiscreteFlyingEdges3D"][0]
        print(f"{n:>5} {th:>3} {name:<26} {mv:8.1f} {mv / ref[3]:6.2f} {mc:10.1f} {mc / ref[4]:6.2f} {ntri:10d} {once:>5}")
    print("Mvox/s: cells per wall-clock second (median); cpu Mvox/s: per CPU-second of this process (all its "
          "threads),\nless sensitive to other load on a shared machine; ratio: relative to vtkDiscreteFlyingEdges3D "
          "at the same size and thread count.")


if __name__ == "__main__":
    main()
