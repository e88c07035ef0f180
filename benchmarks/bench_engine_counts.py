"""Work counts of the refinement engine (issue 11): how often each stage touches a leaf, per
classified point — the numbers behind the floor analysis in docs/PERFORMANCE.md.

    .venv/bin/python benchmarks/bench_engine_counts.py [--configs game3d:8:20 game3d:8:0 …] [--mode session|compute]

Per configuration (``system:level:curvature``, one fresh process each): curvature evaluations (leaves
passed to the §3.1.1 test), distinct leaves among them, how many were judged curved, how many had
their normal *and* neighbour list kept from an earlier call (the modification grid of
``octree.curvature``: no 26 node-hash probes); consistency checks (§3.1.2, leaves checked) and the
subdivisions they asked for; subdivided leaves; each also per classified point. Counts, not times:
they do not depend on the machine's load. ``--mode session`` drives the server's engine in process
with a view direction (``bench_engine.py``'s session), ``compute`` is ``basinviz compute``.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def child(config: str, mode: str) -> dict:
    import numpy as np
    from numba import njit

    sys.path.insert(0, str(HERE))
    import bench_engine as be
    from basinviz.octree import forest as F
    from basinviz.octree import refine as R
    from basinviz.octree.curvature import _kept
    from basinviz.systems import system

    @njit(cache=False)
    def n_kept(slots, org, lev, N, epoch, gmod, gsh):
        n = 0
        for k in range(slots.shape[0]):
            n += _kept(slots[k], org, lev, N, epoch, gmod, gsh)
        return n

    c = dict(curv_evals=0, curv_distinct=0, curv_curved=0, curv_kept=0, checks=0, check_subdivide=0, subdivided=0)
    seen: set = set()
    curved0, check0, sub0 = R.Refiner._curved, R.check, F.Forest.subdivide

    def curved(self, slots):
        f = self.forest
        s = np.ascontiguousarray(slots, np.int64)
        if self._epoch.shape[0] >= f.n:
            c["curv_kept"] += int(n_kept(s, f.org, f.lev, self.max_level, self._epoch, self._gmod,
                                         np.int64(self._gsh)))
        r = curved0(self, slots)
        c["curv_evals"] += len(s)
        c["curv_curved"] += int(r.sum())
        seen.update(f.cid[s].tolist())
        return r

    def check(f, slots):
        r = check0(f, slots)
        c["checks"] += len(slots)
        c["check_subdivide"] += len(r[0])
        return r

    def subdivide(self, slots, classify_points):
        c["subdivided"] += len(slots)
        return sub0(self, slots, classify_points)

    R.Refiner._curved, R.check, F.Forest.subdivide = curved, check, subdivide
    name, level, curv = config.split(":")
    spec = system(name)
    if mode == "session":
        points, tris, done, _ = be._session(spec, int(level), float(curv))
    else:
        points, tris, done = be._compute(spec, int(level), float(curv))
    c["curv_distinct"] = len(seen)
    return dict(config=config, mode=mode, points=points, triangles=tris, **c)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configs", nargs="+", default=["game3d:8:20", "game3d:8:0"])
    ap.add_argument("--mode", choices=["session", "compute"], default="session")
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        print("RESULT " + json.dumps(child(a.child, a.mode)), flush=True)
        return 0
    cols = ["curv_evals", "curv_distinct", "curv_curved", "curv_kept", "checks", "check_subdivide", "subdivided"]
    print(f"bench_engine_counts mode={a.mode}; per classified point in brackets")
    print(f"{'config':>14} {'classified':>10} " + " ".join(f"{k:>18}" for k in cols))
    for cfg in a.configs:
        p = subprocess.run([sys.executable, __file__, "--child", cfg, "--mode", a.mode], capture_output=True,
                           text=True, env=dict(os.environ))
        line = [x for x in p.stdout.splitlines() if x.startswith("RESULT ")]
        if not line:
            print(p.stderr[-2000:], file=sys.stderr)
            return 1
        r = json.loads(line[0][7:])
        n = max(1, r["points"])
        print(f"{cfg:>14} {r['points']:>10,} " + " ".join(f"{r[k]:>10,} ({r[k] / n:5.2f})" for k in cols))
    return 0


if __name__ == "__main__":
    sys.exit(main())
