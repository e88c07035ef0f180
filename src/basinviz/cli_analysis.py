"""``basinviz analyze`` and ``basinviz sweep`` (basin analysis, docs/ANALYSIS.md): one
``cmd_<name>(args)`` function and one ``add_<name>_parser(sub)`` block each, as in :mod:`basinviz.cli`."""
from __future__ import annotations

import json
import os
import sys

from .cli_systems import SYSTEM_HELP, add_system_overrides, parse_params, system_from_args


def _executor(args):
    """The Dask executor of ``--scheduler`` (its own client: close it), or None."""
    if not getattr(args, "scheduler", None):
        return None
    from .classify import DaskExecutor

    return DaskExecutor(args.scheduler, threads_per_task=args.threads)


def _refiner(args, executor):
    from .octree import Refiner, bvz

    if args.source.lower().endswith(".bvz"):
        if args.param or args.kind or args.domain:
            raise ValueError("--param, --kind and --domain do not apply to a .bvz file (its system is saved in it)")
        r = bvz.load(args.source, executor=executor)
        if not r.done:
            r.run(emit=False)
        return r
    spec = system_from_args(args, source=args.source)
    return Refiner(spec, max_level=args.level, curvature=0.0, executor=executor).run(emit=False)


def _fmt(v, lo, hi) -> str:
    return f"{v:.4f} [{lo:.4f}, {hi:.4f}]"


def print_report(rep, console) -> None:
    """The report as rich tables."""
    from rich.table import Table

    d = rep.to_dict()
    names = {a["id"]: f"{a['id']}: {a['kind']} ({', '.join(f'{v:.4g}' for v in a['point'])})" for a in d["attractors"]}
    names.update({-1: "-1: diverged", -2: "-2: unresolved"})
    t = Table(title=f"{rep.system} {rep.params} — octree level {rep.max_level}: basin fractions")
    for c in ("basin", "octree", f"Monte Carlo ({rep.fractions.samples:,} points, 95 %)", "inside"):
        t.add_column(c)
    for b in rep.fractions.basins:
        t.add_row(names.get(b.label, str(b.label)), f"{b.octree:.4f}", _fmt(b.mc, b.lo, b.hi),
                  "yes" if b.inside else "[bold red]NO[/]")
    console.print(t)
    if rep.fractions.flagged():
        console.print(f"flagged: {', '.join(map(str, rep.fractions.flagged()))} — with {len(rep.fractions.basins)} "
                      f"basins at 95 % each, some basin is flagged by chance alone with probability "
                      f"{rep.fractions.chance_flag:.0%} (a real bias persists with more --samples)")
    where = "" if rep.region is None else (" in the region " + " – ".join(
        "(" + ", ".join(f"{v:.4g}" for v in c) + ")" for c in rep.region))
    t = Table(title=f"boundary dimension{where} (95 % intervals)")
    for c in ("pair", "box counting", "uncertainty exponent", "agree"):
        t.add_column(c)
    pairs = sorted({dm.pair for dm in rep.dimensions}, key=lambda p: (p is not None, p))
    for p in pairs:
        b, u = rep.dimension("box counting", p), rep.dimension("uncertainty exponent", p)
        t.add_row("all" if p is None else f"{p[0]}–{p[1]}", _fmt(b.value, b.lo, b.hi) if b else "–",
                  _fmt(u.value, u.lo, u.hi) if u else "–", ("yes" if b.agrees(u) else "no") if b and u else "–")
    console.print(t)
    e = rep.entropy
    console.print(f"basin entropy (boxes of level {e.box_level}, {e.boundary_boxes:,} of {e.boxes:,} on the "
                  f"boundary): S_b = {e.s_b:.4f} ± {e.s_b_err:.4f}, S_bb = {e.s_bb:.4f} ± {e.s_bb_err:.4f} "
                  f"→ {'fractal (S_bb > ln 2)' if e.fractal else 'ln 2 test not passed (S_bb ≤ ln 2)'}")
    if e.pairs:
        t = Table(title="boundary basin entropy per pair (boxes holding a leaf with both basins at its corners)")
        for c in ("pair", "boundary boxes", "S_b", "S_bb", "ln 2 test"):
            t.add_column(c)
        for p in e.pairs:
            if not p.boundary_boxes:
                t.add_row(f"{p.pair[0]}–{p.pair[1]}", "0", "–", "–", "–")
                continue
            t.add_row(f"{p.pair[0]}–{p.pair[1]}", f"{p.boundary_boxes:,}", f"{p.s_b:.4f} ± {p.s_b_err:.4f}",
                      f"{p.s_bb:.4f} ± {p.s_bb_err:.4f}", "fractal (> ln 2)" if p.fractal else "not passed")
        console.print(t)
    if rep.wada:
        t = Table(title="Wada grid test per triple (share of boundary cells seeing all three within r cells)")
        for c in ("triple", "boundary cells", "W_1", "W_2", "W_4", "cells where all meet", "verdict"):
            t.add_column(c)
        for w in rep.wada:
            t.add_row("–".join(map(str, w.triple)), f"{w.boundary_cells:,}",
                      *[f"{w.shares.get(r, 0.0):.3f}" for r in (1, 2, 4)], f"{w.meeting_cells:,}", w.verdict)
        console.print(t)
    for n in rep.notes:
        console.print(f"[yellow]note:[/] {n}")


def cmd_analyze(args) -> int:
    """Every measure of one model (docs/ANALYSIS.md)."""
    from rich.console import Console

    from .analysis import analyze

    region = None if args.region is None else (tuple(args.region[:3]), tuple(args.region[3:]))
    executor = _executor(args)
    try:
        rep = analyze(_refiner(args, executor), samples=args.samples, pairs=args.pairs, seed=args.seed, region=region,
                      min_level=args.min_level, box_level=args.box_level, executor=executor)
    finally:
        if executor is not None:
            executor.close()  # its own client: left open it keeps reconnecting after the scheduler goes
    if args.json:
        print(json.dumps(rep.to_dict()))
    else:
        print_report(rep, Console())
    return 0


def cmd_sweep(args) -> int:
    """Fractions across a parameter range with attractor matching; JSON/CSV + PNG plot."""
    from .analysis.sweep import parse_range, sweep
    from .store import Store, default_data_dir

    name, values = parse_range(args.param)
    fixed = parse_params(args.fix, option="--fix")
    # the swept name is a parameter (a text-form file may declare it only through the sweep)
    spec = system_from_args(args, source=args.source, params={name: float(values[0]), **fixed})
    for path in (args.out, args.plot):
        if path and not os.path.isdir(os.path.dirname(os.path.abspath(path))):
            raise ValueError(f"{path!r}: directory does not exist")
    if args.out and not args.out.endswith((".json", ".csv")):
        raise ValueError(f"--out {args.out!r}: use FILE.json or FILE.csv")
    if args.plot and not args.plot.endswith(".png"):
        raise ValueError(f"--plot {args.plot!r}: use FILE.png")
    store = None if args.no_store else Store(args.data_dir or default_data_dir())
    executor = _executor(args)

    def tell(done, total):
        print(f"basinviz sweep: {done}/{total}", file=sys.stderr, flush=True)

    try:
        sw = sweep(spec, name, values, level=args.level, curvature=args.curvature, store=store, keep=args.keep,
                   executor=executor, progress=tell)
    finally:
        if executor is not None:
            executor.close()
    if args.out:
        (sw.write_json if args.out.endswith(".json") else sw.write_csv)(args.out)
    if args.plot:
        sw.plot(args.plot)
    if args.json or not args.out:
        print(json.dumps(sw.to_dict()))
    for v, born, gone, back in sw.changes():
        print(f"{name} = {v:.6g}: " + ", ".join([f"attractor {b} appears" for b in born] +
                                              [f"attractor {b} is back" for b in back] +
                                              [f"attractor {g} vanishes" for g in gone]), file=sys.stderr)
    return 0


def _common(p):
    p.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run batches on a Dask scheduler")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def add_analyze_parser(sub) -> None:
    p = sub.add_parser("analyze", help="basin fractions, boundary dimension, entropy and Wada test with intervals")
    p.add_argument("source", help=SYSTEM_HELP)
    add_system_overrides(p)
    p.add_argument("--level", type=int, default=6, help="octree level for a system (refined with curvature 0)")
    p.add_argument("--samples", type=int, default=20000, help="Monte-Carlo points for the fractions")
    p.add_argument("--pairs", type=int, default=20000, help="random point pairs per ε (uncertainty exponent)")
    p.add_argument("--seed", type=int, default=0, help="random seed")
    p.add_argument("--region", type=float, nargs=6, metavar=("XLO", "YLO", "ZLO", "XHI", "YHI", "ZHI"),
                   help="measure the boundary dimension in this box only (rounded inward to whole boxes of "
                        "--min-level; needs curvature 0 only there)")
    p.add_argument("--min-level", type=int, default=3, help="coarsest box-counting level (default 3)")
    p.add_argument("--box-level", type=int, default=None,
                   help="level of the basin-entropy boxes (default: the model's level − 3)")
    _common(p)
    p.set_defaults(func=cmd_analyze)


def add_sweep_parser(sub) -> None:
    p = sub.add_parser("sweep", help="basin fractions across a parameter range, attractors matched (continuation)")
    p.add_argument("source", help=SYSTEM_HELP.replace(", or a saved FILE.bvz", ""))
    p.add_argument("--param", required=True, metavar="NAME=START:STOP:COUNT", help="the parameter range")
    p.add_argument("--fix", action="append", metavar="NAME=VALUE", help="fix another parameter (repeatable)")
    add_system_overrides(p, param=False)
    p.add_argument("--level", type=int, required=True, help="octree level per value")
    p.add_argument("--curvature", type=float, default=0.0, metavar="DEG", help="refinement threshold (§3.1.1)")
    p.add_argument("--out", help="FILE.json or FILE.csv")
    p.add_argument("--plot", help="FILE.png: fractions against the parameter")
    p.add_argument("--data-dir", help="store directory (default: the server's)")
    p.add_argument("--no-store", action="store_true", help="neither read nor write the store")
    p.add_argument("--keep", action="store_true", help="keep each value's classified points (its model) in the store")
    _common(p)
    p.set_defaults(func=cmd_sweep)
