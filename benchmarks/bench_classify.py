"""Benchmark: basinviz's numba classification kernel vs a C implementation of the same Game3D map
and the same stopping rule, compiled now with ``gcc -O3 -march=native`` (+ OpenMP for 2 threads).

Both iterate points in lockstep blocks of 32 lanes, check every 16 iterations (divergence,
then the catalog's cell grid + validated trapping radius, ``confirm`` consecutive checks; both
first test the entry the lane was near at its previous check when the catalog marks it exclusive),
refill/compact finished lanes, and run chunks of 256 points with dynamic scheduling. The C code
gets the very catalog basinviz seeded, so both must give identical labels (checked).
Every implementation is timed warm: numba after a warm-up call in this process, C in one process
per round whose first run is dropped (the sample is the median of ``--c-runs`` further runs).
Rounds interleave all six variants; the table shows medians over ``--repeats`` rounds.

    .venv/bin/python benchmarks/bench_classify.py [--res 1024] [--repeats 9] [--c-runs 5]
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from timing import Stopwatch

C_SOURCE = r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#define BLOCK 32
#define EMPTY (-1)
#define MULTI (-6)

static long n, max_iter, check, confirm, g0, g1, g2, E, K;
static double P[6], glo[3], ginv[3], div2;
static short *grid; static double *epts, *erad2; static long *eper, *excl;
static double *pts; static short *labels; static long *iters;

static inline void step(double *x, double *y, double *z) {
    double a = *x, b = *y, c = *z;
    *x = (1.0 - P[3]) * a + P[3] * P[0] * (b * (1.0 - b) + c * (1.0 - c));
    *y = (1.0 - P[4]) * b + P[4] * P[1] * (c * (1.0 - c) + a * (1.0 - a));
    *z = (1.0 - P[5]) * c + P[5] * P[2] * (a * (1.0 - a) + b * (1.0 - b));
}

static inline double dist2(double x, double y, double z, long e) {
    double d = INFINITY;
    for (long k = 0; k < eper[e]; k++) {
        const double *q = epts + (e * K + k) * 3;
        double dx = x - q[0], dy = y - q[1], dz = z - q[2];
        double v = dx * dx + dy * dy + dz * dz;
        if (v < d) d = v;
    }
    return d;
}

static inline long near(double x, double y, double z) {
    double fx = (x - glo[0]) * ginv[0], fy = (y - glo[1]) * ginv[1], fz = (z - glo[2]) * ginv[2];
    if (!(fx >= 0 && fx < g0 && fy >= 0 && fy < g1 && fz >= 0 && fz < g2)) return EMPTY;
    long g = grid[((long)fx * g1 + (long)fy) * g2 + (long)fz];
    if (g >= 0) return dist2(x, y, z, g) <= erad2[g] ? g : EMPTY;
    if (g == MULTI)
        for (long e = 0; e < E; e++)
            if (dist2(x, y, z, e) <= erad2[e]) return e;
    return EMPTY;
}

static void run_chunk(long s, long e) {
    double bx[BLOCK], by[BLOCK], bz[BLOCK];
    long bi[BLOCK], bit[BLOCK], bcnt[BLOCK], blab[BLOCK];
    long nxt = s, na = 0;
    while (na < BLOCK && nxt < e) {
        bx[na] = pts[3 * nxt]; by[na] = pts[3 * nxt + 1]; bz[na] = pts[3 * nxt + 2];
        bi[na] = nxt; bit[na] = 0; bcnt[na] = 0; blab[na] = EMPTY; na++; nxt++;
    }
    while (na > 0) {
        for (long t = 0; t < check; t++) {
#pragma GCC ivdep
            for (long l = 0; l < na; l++) step(&bx[l], &by[l], &bz[l]);
        }
        long l = 0;
        while (l < na) {
            bit[l] += check;
            double x = bx[l], y = by[l], z = bz[l];
            long lab = -3;
            double r2 = x * x + y * y + z * z;
            if (!(r2 <= div2)) lab = -1;
            else {
                /* the numba kernel's nearest-entry shortcut: the entry this lane was near at its
                   previous check first, when the catalog marks it exclusive (same labels) */
                long g = blab[l];
                if (!(g >= 0 && excl[g] && dist2(x, y, z, g) <= erad2[g])) g = near(x, y, z);
                if (g == EMPTY) { bcnt[l] = 0; blab[l] = EMPTY; }
                else {
                    if (g == blab[l]) bcnt[l]++; else { blab[l] = g; bcnt[l] = 1; }
                    if (bcnt[l] >= confirm) lab = g;
                }
                if (lab == -3 && bit[l] >= max_iter) lab = -2;
            }
            if (lab != -3) {
                labels[bi[l]] = (short)lab; iters[bi[l]] = bit[l];
                if (nxt < e) {
                    bx[l] = pts[3 * nxt]; by[l] = pts[3 * nxt + 1]; bz[l] = pts[3 * nxt + 2];
                    bi[l] = nxt; bit[l] = 0; bcnt[l] = 0; blab[l] = EMPTY; nxt++; l++;
                } else {
                    na--;
                    bx[l] = bx[na]; by[l] = by[na]; bz[l] = bz[na]; bi[l] = bi[na];
                    bit[l] = bit[na]; bcnt[l] = bcnt[na]; blab[l] = blab[na];
                }
            } else l++;
        }
    }
}

static void *slurp(FILE *f, size_t bytes) {
    void *p = malloc(bytes ? bytes : 1);
    if (bytes && fread(p, 1, bytes, f) != bytes) { fprintf(stderr, "short read\n"); exit(1); }
    return p;
}

int main(int argc, char **argv) {
    FILE *f = fopen(argv[1], "rb");
    long hdr[9];
    if (fread(hdr, sizeof(long), 9, f) != 9) return 1;
    n = hdr[0]; max_iter = hdr[1]; check = hdr[2]; confirm = hdr[3];
    g0 = hdr[4]; g1 = hdr[5]; g2 = hdr[6]; E = hdr[7]; K = hdr[8];
    double d[13];
    if (fread(d, sizeof(double), 13, f) != 13) return 1;
    for (int i = 0; i < 6; i++) P[i] = d[i];
    for (int i = 0; i < 3; i++) { glo[i] = d[6 + i]; ginv[i] = d[9 + i]; }
    div2 = d[12];
    grid = slurp(f, sizeof(short) * g0 * g1 * g2);
    epts = slurp(f, sizeof(double) * E * K * 3);
    eper = slurp(f, sizeof(long) * E);
    erad2 = slurp(f, sizeof(double) * E);
    excl = slurp(f, sizeof(long) * E);
    pts = slurp(f, sizeof(double) * 3 * n);
    fclose(f);
    labels = malloc(sizeof(short) * n); iters = malloc(sizeof(long) * n);
    int repeats = atoi(argv[3]);
    long chunk = 256, nchunks = (n + chunk - 1) / chunk;
    for (int r = 0; r < repeats; r++) {
        struct timespec t0, t1, c0, c1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
#pragma omp parallel for schedule(dynamic, 1)
        for (long c = 0; c < nchunks; c++) {
            long s = c * chunk, e = s + chunk < n ? s + chunk : n;
            run_chunk(s, e);
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
        printf("%.9f %.9f\n", (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec),
               (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec));
    }
    FILE *o = fopen(argv[2], "wb");
    fwrite(labels, sizeof(short), n, o);
    fwrite(iters, sizeof(long), n, o);
    fclose(o);
    return 0;
}
"""


def build_c(tmp: Path) -> dict[int, Path]:
    src = tmp / "game3d_blocked.c"
    src.write_text(C_SOURCE)
    exes = {}
    for threads, extra in ((1, []), (2, ["-fopenmp"])):
        exe = tmp / f"game3d_{threads}"
        # -ffp-contract=off: the same IEEE operations as numba (no FMA contraction) -> identical labels
        cmd = ["gcc", "-O3", "-march=native", "-ffp-contract=off", *extra, str(src), "-o", str(exe), "-lm"]
        subprocess.run(cmd, check=True)
        exes[threads] = exe
    return exes


def write_input(path: Path, prep, catalog, pts):
    st = prep.settings
    grid, epts, eper, erad2, n_attr, ecoff, ecells = catalog.kernel_arrays()
    assert not catalog.saddles and np.all(eper > 0), "C reference handles fixed points / cycles only"
    fset = st.fset()
    hdr = np.array([len(pts), st.max_iter, st.check_every, st.confirm, *grid.shape, len(eper), epts.shape[1]],
                   np.int64)
    vals = dict(zip(prep.spec.param_names, prep.p))
    P = np.array([vals["mu1"], vals["mu2"], vals["mu3"], vals["lam1"], vals["lam2"], vals["lam3"]])
    d = np.concatenate([P, fset[8:11], fset[11:14], [fset[1]]])
    excl = np.asarray(catalog.exclusive_entries()[:len(eper)], np.int64)
    with open(path, "wb") as f:
        for a in (hdr, d, np.ascontiguousarray(grid, np.int16), np.ascontiguousarray(epts), eper.astype(np.int64),
                  erad2, excl, np.ascontiguousarray(pts)):
            f.write(np.ascontiguousarray(a).tobytes())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--res", type=int, default=1024)
    ap.add_argument("--repeats", type=int, default=9, help="interleaved rounds (the median is reported)")
    ap.add_argument("--c-runs", type=int, default=5, help="warm C runs per round after one dropped warm-up run")
    args = ap.parse_args(argv)
    if shutil.which("gcc") is None:
        sys.exit("gcc not found")
    from basinviz import systems
    from basinviz.classify import classify
    from basinviz.classify.engine import Prepared, seeded_catalog
    from basinviz.classify.slices import plane_points

    spec = systems.system("game3d")
    mu = 1.95
    lo, hi = np.array(spec.domain)
    u = np.linspace(lo[0], hi[0], args.res)
    v = np.linspace(lo[1], hi[1], args.res)
    pts = plane_points(axis="z", at=1 - 1 / (2 * mu), u=u, v=v)
    n = len(pts)
    prep = Prepared(spec)
    cat = seeded_catalog(prep)
    lab_nb, _, it_nb, _ = prep.run(cat, pts, threads=1)  # warm-up (and the labels to compare)
    iters = int(it_nb.sum())
    classify(spec, pts, catalog=cat, threads=1)

    def timed(fn):
        with Stopwatch() as sw:
            fn()
        return sw.wall, sw.cpu

    names = [("basinviz kernel (numba)", 1), ("basinviz kernel (numba)", 2),
             ("basinviz classify() end-to-end", 1), ("basinviz classify() end-to-end", 2),
             ("C gcc -O3 -march=native", 1), ("C gcc -O3 -march=native -fopenmp", 2)]
    samples = {k: [] for k in names}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        exes = build_c(tmp)
        write_input(tmp / "in.bin", prep, cat, pts)
        agree = {}

        def run_c(threads):
            # one process per round, warm: a first run (page faults, OpenMP thread start-up) is
            # dropped, the sample is the median of the next --c-runs runs in the same process,
            # as the numba kernel is timed warm in this process
            env = dict(os.environ, OMP_NUM_THREADS=str(threads))
            r = subprocess.run([str(exes[threads]), str(tmp / "in.bin"), str(tmp / "out.bin"), str(1 + args.c_runs)],
                               capture_output=True, text=True, env=env, check=True)
            raw = (tmp / "out.bin").read_bytes()
            lab_c = np.frombuffer(raw[:2 * n], np.int16)
            it_c = np.frombuffer(raw[2 * n:], np.int64)
            agree[threads] = (float(np.mean(lab_c == lab_nb)), int(it_c.sum()))
            runs = np.array([[float(x) for x in line.split()] for line in r.stdout.splitlines()])[1:]
            return tuple(float(x) for x in np.median(runs, axis=0))  # timed inside C: no start-up, no I/O

        # rounds interleave all six so that the (shared, noisy) machine load hits them alike
        for _ in range(args.repeats):
            for th in (1, 2):
                samples[names[th - 1]].append(timed(lambda: prep.run(cat, pts, threads=th)))
            for th in (1, 2):
                samples[names[1 + th]].append(timed(lambda: classify(spec, pts, catalog=cat, threads=th)))
            for th in (1, 2):
                samples[names[3 + th]].append(run_c(th))
    rows = [(name, th, float(np.median([w for w, _ in samples[(name, th)]])),
             float(np.median([c for _, c in samples[(name, th)]]))) for name, th in names]
    c1, c1cpu = next((t, c) for name, th, t, c in rows if name.startswith("C") and th == 1)
    load = os.getloadavg()[0]
    print(f"Game3D default slice q3 = 1-1/(2mu), {args.res}x{args.res} = {n:,} points, "
          f"{iters / n:.1f} iterations/point on average, median of {args.repeats} interleaved rounds, load average {load:.1f}")
    print("wall: elapsed time; CPU: process CPU time summed over threads (less sensitive to other jobs)")
    print(f"C: warm, median of {args.c_runs} runs per round in one process after a dropped warm-up run; "
          "both implementations take the exclusive-entry shortcut")
    print(f"{'implementation':<34} {'thr':>3} {'wall s':>7} {'Mpoints/s':>9} {'Miter/s':>8} {'vs C1':>6}"
          f" {'CPU s':>7} {'Mpts/CPU-s':>10} {'vs C1':>6}")
    for name, th, t, c in rows:
        print(f"{name:<34} {th:>3} {t:>7.4f} {n / t / 1e6:>9.2f} {iters / t / 1e6:>8.1f} {c1 / t:>6.2f}"
              f" {c:>7.4f} {n / c / 1e6:>10.2f} {c1cpu / c:>6.2f}")
    for th, (a, it_c) in agree.items():
        print(f"C ({th} thr) labels identical to basinviz on {100 * a:.4f} % of points; "
              f"iterations {it_c:,} vs {iters:,}")


if __name__ == "__main__":
    main()
