"""The ``basinviz`` command line.

Each subcommand is one ``_cmd_<name>(args) -> int`` function plus one parser block in
:func:`build_parser`; heavy imports stay inside the functions so ``basinviz --help`` is
fast. Errors users can cause (bad parameters, expressions, files) raise ``ValueError``,
``OSError`` or :class:`CliError`; :func:`main` prints one line on stderr and exits 2.
"""
from __future__ import annotations

import argparse
import json
import os
import sys

from .cli_analysis import add_analyze_parser, add_sweep_parser
from .cli_systems import SYSTEM_HELP, CliError, add_system_overrides, system_from_args
from .progress import PointsBar, RefinerBar, wants_bar


# --------------------------------------------------------------------------- helpers
def _parse_settings(items) -> dict:
    """``--set NAME=VALUE`` classifier settings (``systems.ClassifierSettings`` validates them)."""
    out = {}
    for item in items or ():
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise CliError(f"--set expects NAME=VALUE (e.g. max_iter=20000), got {item!r}")
        try:
            v = int(value)
        except ValueError:
            try:
                v = float(value)
            except ValueError:
                raise CliError(f"--set {name.strip()}: {value!r} is not a number") from None
        out[name.strip()] = v
    return out


def _spec_from_args(args):
    spec = system_from_args(args)
    settings = _parse_settings(getattr(args, "set", None))
    if settings:
        if "max_iter" in settings and isinstance(settings.get("max_iter"), float):
            raise CliError("--set max_iter: must be a positive integer")
        spec = spec.with_settings(**settings)
    return spec


def _status_out(command: str, status) -> None:
    """The honest status (classify.status): a warning line on stderr above 1 % unresolved."""
    if status is not None and status.warn:
        print(f"basinviz {command}: warning: {status.message}", file=sys.stderr)


def _executor(args):
    if getattr(args, "scheduler", None):
        from .classify import DaskExecutor

        return DaskExecutor(args.scheduler, threads_per_task=args.threads)
    return None


def _summary(spec, labels, catalog) -> dict:
    import numpy as np

    vals, cnt = np.unique(labels, return_counts=True)
    return {
        "system": spec.name,
        "params": dict(spec.values),
        "shape": list(labels.shape),
        "fractions": {str(int(v)): float(c) / labels.size for v, c in zip(vals, cnt)},
        "attractors": _attractors(catalog),
    }


def _attractors(catalog) -> list[dict]:
    if catalog is None:
        return []
    return [{"id": a.id, "kind": a.kind, "period": a.period, "points": a.points[:64].tolist(), "color": a.color,
             "description": a.describe()} for a in catalog.attractors]


def _cli_status(spec, labels, catalog):
    from .classify.status import unresolved_status

    if spec.kind == "field":
        return None
    return unresolved_status(spec, labels, n_attractors=len(catalog) if catalog is not None else None, how="cli")


def _out_kind(path: str, allowed) -> str:
    import os

    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in allowed:
        raise CliError(f"--out {path!r}: unsupported file type; use one of " + ", ".join("." + a for a in allowed))
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise CliError(f"--out {path!r}: directory {d!r} does not exist")
    return ext


# --------------------------------------------------------------------------- commands
def _cmd_slice(args) -> int:
    import numpy as np

    from .classify import slice as classify_slice

    if getattr(args, "preview", False):
        return _cmd_slice_preview(args)

    kind = _out_kind(args.out, ("npy", "png"))
    spec = _spec_from_args(args)
    a = "xyz".index(args.axis)
    lo, hi = spec.domain
    if not lo[a] <= args.at <= hi[a]:
        raise CliError(f"--at {args.at:g}: outside the domain of {spec.name} on {args.axis} "
                       f"({spec.variables[a]}): [{lo[a]:g}, {hi[a]:g}]")
    with PointsBar(f"{spec.name} slice {spec.variables[a]}={args.at:g}", enabled=wants_bar(None)) as prog:
        res = classify_slice(spec, axis=args.axis, at=args.at, extent=args.extent, res=args.res,
                             res_v=args.res_v, threads=args.threads, executor=_executor(args), progress=prog)
    if kind == "npy":
        np.save(args.out, res.labels)
    else:
        from .render import save_slice_png

        save_slice_png(res, args.out, title=f"{spec.name}  {res.name_axis} = {args.at:g}")
    status = _cli_status(spec, res.labels, res.catalog)
    _status_out("slice", status)
    if args.json:
        d = _summary(spec, res.labels, res.catalog)
        d.update(axis=res.axis, at=res.at, u=[float(res.u[0]), float(res.u[-1])], v=[float(res.v[0]), float(res.v[-1])],
                 out=args.out)
        if status is not None:
            d["unresolved"] = status.to_dict()
        print(json.dumps(d, indent=2))
    else:
        print(f"wrote {args.out} ({res.labels.shape[1]}x{res.labels.shape[0]}, {len(res.catalog)} attractors)",
              file=sys.stderr)
    return 0


def _cmd_classify(args) -> int:
    import numpy as np

    from .classify import classify

    _out_kind(args.out, ("npy",))
    try:
        pts = np.load(args.points, allow_pickle=False)
    except FileNotFoundError:
        raise CliError(f"--points {args.points!r}: no such file") from None
    except (ValueError, OSError) as e:
        raise CliError(f"--points {args.points!r}: not a readable .npy array ({e})") from None
    if pts.ndim != 2 or pts.shape[1] != 3 or not np.issubdtype(pts.dtype, np.number):
        raise CliError(f"--points {args.points!r}: expected a numeric (N, 3) array, got {pts.dtype} {pts.shape}")
    spec = _spec_from_args(args)
    with PointsBar(f"{spec.name} classify", enabled=wants_bar(None)) as prog:
        c = classify(spec, pts.astype(np.float64), threads=args.threads, executor=_executor(args), progress=prog)
    np.save(args.out, c.labels)
    status = _cli_status(spec, c.labels, c.catalog)
    _status_out("classify", status)
    if args.json:
        d = _summary(spec, c.labels, c.catalog)
        if status is not None:
            d["unresolved"] = status.to_dict()
        print(json.dumps(d, indent=2))
    return 0


def _cmd_systems(args) -> int:
    from . import systems

    if args.system is not None:  # one system in the text form with header lines (or its SystemSpec JSON)
        from .systems.files import system_text

        if args.system.lower().endswith(".bvz") and not (args.param or args.kind or args.domain) and not args.json:
            from .octree import bvz

            sys.stdout.write(bvz.load_system_text(args.system))
            return 0
        spec = system_from_args(args)
        sys.stdout.write(spec.to_json(indent=2) + "\n" if args.json else system_text(spec))
        return 0
    out = []
    for name in systems.list_systems():
        spec = systems.system(name)
        out.append({"name": name, "kind": spec.kind, "variables": list(spec.variables),
                    "params": [{"name": p.name, "value": dict(spec.values)[p.name], "lo": p.lo, "hi": p.hi}
                               for p in spec.params],
                    "aliases": [a for a, _ in spec.aliases], "domain": [list(spec.domain[0]), list(spec.domain[1])]})
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    for s in out:
        dom = " x ".join(f"{v} [{lo:g}, {hi:g}]" for v, lo, hi in zip(s["variables"], *s["domain"]))
        print(f"{s['name']}  ({s['kind']}; variables {', '.join(s['variables'])})")
        print(f"    domain   {dom}")
        for p in s["params"]:
            print(f"    {p['name']:<8} = {p['value']:<10g} range [{p['lo']:g}, {p['hi']:g}]")
        if s["aliases"]:
            print(f"    aliases: {', '.join(s['aliases'])}")
    return 0


def _cmd_mesh(args) -> int:
    import time

    import numpy as np

    from .classify import classify
    from .mesh import export_mesh, extract
    from .mesh.export import spec_metadata

    _out_kind(args.out, ("ply", "glb", "obj"))
    if not 1 <= args.res <= 1024:
        raise CliError(f"--res {args.res}: must be in 1..1024 cells per axis")
    if not 0 <= args.edge_search <= 5:
        raise CliError(f"--edge-search {args.edge_search}: must be in 0..5 bisection steps")
    spec = _spec_from_args(args)
    lo, hi = (np.asarray(b, np.float64) for b in spec.domain)
    n = args.res
    axes = [np.linspace(lo[i], hi[i], n + 1) for i in range(3)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    t0 = time.perf_counter()
    with PointsBar(f"{spec.name} classify {n + 1}^3 lattice", enabled=wants_bar(None)) as prog:
        c = classify(spec, pts, threads=args.threads, executor=_executor(args), progress=prog)
    t1 = time.perf_counter()
    classify_points = None
    if args.edge_search:
        def classify_points(p):
            return classify(spec, p, catalog=c.catalog, threads=args.threads, executor=_executor(args)).labels

    m = extract(c.labels.reshape(n + 1, n + 1, n + 1), lo=lo, hi=hi, smoothing=args.smoothing,
                edge_search=args.edge_search, classify_points=classify_points, threads=args.threads)
    t2 = time.perf_counter()
    export_mesh(m, args.out, catalog=c.catalog, metadata=spec_metadata(spec, c.catalog))
    t3 = time.perf_counter()
    kinds = np.bincount(m.kind, minlength=3)
    info = {"system": spec.name, "params": dict(spec.values), "res": n, "out": args.out, "triangles": m.n_faces,
            "vertices": m.n_vertices, "interface": int(kinds[0]), "junction": int(kinds[1]), "boundary": int(kinds[2]),
            "labels": [int(v) for v in np.unique(c.labels)],
            "extra_classifications": int(m.stats.get("extra_classifications", 0)),
            "seconds": {"classify": round(t1 - t0, 3), "mesh": round(t2 - t1, 3), "export": round(t3 - t2, 3)}}
    status = _cli_status(spec, c.labels, c.catalog)
    _status_out("mesh", status)
    if status is not None:
        info["unresolved"] = status.to_dict()
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        print(f"wrote {args.out}: {m.n_faces:,} triangles ({kinds[0]:,} interface, {kinds[1]:,} junction, "
              f"{kinds[2]:,} boundary), {m.n_vertices:,} vertices, labels {info['labels']}")
        extra = f", {info['extra_classifications']:,} extra classifications" if args.edge_search else ""
        print(f"classify {t1 - t0:.2f} s, mesh {t2 - t1:.2f} s{extra}, export {t3 - t2:.2f} s")
    return 0


def _cmd_compute(args) -> int:
    """Adaptive octree refinement (§3) to --level; optional .bvz output (octree-core engineer)."""
    import resource
    import time

    from .octree import Refiner, bvz

    if args.out:
        _out_kind(args.out, ("bvz",))
    spec = _spec_from_args(args)
    t0 = time.perf_counter()
    if args.resume:
        r = bvz.load(args.resume, executor=_executor(args))
        if args.level != r.max_level:
            raise CliError(f"--level {args.level}: {args.resume} was computed with max level {r.max_level}")
        if r.spec != spec:
            raise CliError(f"--resume {args.resume}: saved for {r.spec.name} {dict(r.spec.values)}, "
                           f"not {spec.name} {dict(spec.values)}")
    else:
        r = Refiner(spec, max_level=args.level, start_level=args.start_level, curvature=args.curvature,
                    smoothing=args.smoothing, probes=args.probes, executor=_executor(args))
    interrupted = False
    with RefinerBar(f"{spec.name} octree", r, enabled=wants_bar(None)) as bar:
        try:
            r.run(progress=bar, emit=False)
        except KeyboardInterrupt:
            interrupted = True
        mesh_tris = int((r.soup()[3] == 0).sum()) if not interrupted else 0
        bar.done(r.stats()["triangles"])
    secs = time.perf_counter() - t0
    if args.out:
        bvz.save(r, args.out)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # Linux: KiB
    s = r.stats()
    full = (2 ** r.max_level + 1) ** 3
    info = {"system": spec.name, "params": dict(spec.values), "level": r.max_level, "done": s["done"],
            "classified_points": s["classified_points"], "full_grid_points": full,
            "fraction_of_full_grid": s["classified_points"] / full, "leaves": s["leaves"],
            "leaves_by_kind": s["leaves_by_kind"], "triangles": s["triangles"], "surface_triangles": mesh_tris,
            "seconds": round(secs, 3), "peak_memory_bytes": int(peak),
            "octree_state_bytes": int(s["memory_bytes"]),
            "probe_hits": s["probe_hits"], "out": os.path.abspath(args.out) if args.out else None,
            "interrupted": interrupted,
            "fractions": {str(k): float(v) for k, v in sorted(r.forest.label_volumes().items())},
            "attractors": _attractors(r.catalog)}
    status = _cli_status(spec, r.forest.cache.items()[1], r.catalog)
    _status_out("compute", status)
    if status is not None:
        info["unresolved"] = status.to_dict()
    if args.json:
        print(json.dumps(info))
    else:
        print(f"{spec.name} level {r.max_level}: {s['classified_points']:,} classified points "
              f"({100 * info['fraction_of_full_grid']:.2f} % of {full:,}), {s['leaves']:,} leaves, "
              f"{s['triangles']:,} triangles, {secs:.2f} s" + (f", saved {args.out}" if args.out else ""),
              file=sys.stderr)
    return 130 if interrupted else 0


def _cmd_export(args) -> int:
    """Write the current model of a .bvz as PLY/GLB/OBJ, or as a one-file HTML figure (basinviz.figure)."""
    from .mesh import export_mesh
    from .mesh.export import spec_metadata
    from .octree import bvz
    from .octree.export import model_mesh

    kind = _out_kind(args.out, ("ply", "glb", "obj", "html"))
    r = bvz.load(args.file)
    if kind == "html":
        from .figure import FigureError, write_figure

        try:
            n = write_figure(r, args.out)
        except FigureError as e:
            raise CliError(str(e)) from None
        print(f"wrote {args.out}: one-file figure, {n:,} bytes (level {r.max_level}; opens without a server)",
              file=sys.stderr)
        return 0
    m = model_mesh(r)
    export_mesh(m, args.out, catalog=r.catalog, metadata=spec_metadata(r.spec, r.catalog))
    print(f"wrote {args.out}: {m.n_faces:,} triangles, {m.n_vertices:,} vertices (level {r.max_level})",
          file=sys.stderr)
    return 0


def _cmd_slice_preview(args) -> int:
    """``slice FILE.bvz --preview``: cutting-plane preview from stored classifications (§4)."""
    import numpy as np

    from .classify.slices import SliceResult
    from .octree import bvz

    kind = _out_kind(args.out, ("npy", "png"))
    if not args.system.lower().endswith(".bvz"):
        raise CliError(f"--preview reads a saved computation: {args.system!r} is not a FILE.bvz "
                       "(without --preview, slice classifies the plane of a system)")
    if not os.path.exists(args.system):
        raise CliError(f"{args.system!r}: no such file")
    r = bvz.load(args.system)
    a = "xyz".index(args.axis)
    lo, hi = r.spec.domain
    if not lo[a] <= args.at <= hi[a]:
        raise CliError(f"--at {args.at:g}: outside the domain of {r.spec.name} on {args.axis} "
                       f"({r.spec.variables[a]}): [{lo[a]:g}, {hi[a]:g}]")
    lab = r.preview_slice(args.axis, args.at, args.res, args.extent, res_v=args.res_v)
    if kind == "npy":
        np.save(args.out, lab)
    else:
        from .render import save_slice_png

        lo, hi = r.spec.domain
        a = "xyz".index(args.axis)
        ua, va = [k for k in range(3) if k != a]
        ext = args.extent or (lo[ua], hi[ua], lo[va], hi[va])
        res = SliceResult(labels=lab, u=np.linspace(ext[0], ext[1], lab.shape[1]),
                          v=np.linspace(ext[2], ext[3], lab.shape[0]), axis=args.axis, at=args.at, catalog=r.catalog,
                          variables=tuple(r.spec.variables))
        save_slice_png(res, args.out, title=f"{r.spec.name} preview {res.name_axis} = {args.at:g}")
    status = _cli_status(r.spec, r.forest.cache.items()[1], r.catalog)  # the saved run's classified points
    _status_out("slice", status)
    if args.json:
        print(json.dumps({"out": args.out, "shape": list(lab.shape), "classifications": 0,
                          "labels": [int(v) for v in np.unique(lab)],
                          "unresolved": status.to_dict() if status is not None else None}))
    else:
        print(f"wrote {args.out} ({lab.shape[1]}x{lab.shape[0]} preview, 0 new classifications)", file=sys.stderr)
    return 0


def _cmd_warmup(args) -> int:
    """Compile/load every kernel a web session uses (``basinviz.warmup``; run by ``make run``)."""
    import time

    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from .warmup import STAGES, warm

    console = Console(stderr=True)
    t0 = time.perf_counter()
    prog = Progress(TextColumn("[bold]compiling kernels[/] {task.description}"), BarColumn(), TimeElapsedColumn(),
                    console=console, transient=True, disable=args.json or not console.is_terminal)
    with prog:
        task = prog.add_task(STAGES[0], total=len(STAGES))

        def tell(stage, done, total):
            prog.update(task, description=stage, completed=done)
            if not console.is_terminal and not args.json and stage != "done":
                print(f"basinviz warmup: {stage} …", file=sys.stderr, flush=True)

        times = warm(max_level=args.level, progress=tell)
    total = time.perf_counter() - t0
    if args.json:
        print(json.dumps({"seconds": round(total, 3), "stages": {k: round(v, 3) for k, v in times}}))
    else:
        print(f"basinviz warmup: kernels ready in {total:.1f} s ("
              + ", ".join(f"{k} {v:.1f} s" for k, v in times) + ")", file=sys.stderr)
    return 0


def _cmd_serve(args) -> int:
    from .server.serve import run_from_args

    return run_from_args(args)


# --------------------------------------------------------------------------- parser
def _add_common(p, *, scheduler=True):
    p.add_argument("system", help=SYSTEM_HELP)
    add_system_overrides(p)
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="set a classifier setting, e.g. max_iter=20000, check_every=64, tol=1e-8, dt=0.005 "
                        "(repeatable; docs/CLASSIFY.md)")
    p.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    if scheduler:
        p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run batches on a Dask scheduler")
    p.add_argument("--json", action="store_true", help="print label fractions and attractors as JSON")


def _command_of(argv) -> str | None:
    """The subcommand named in ``argv`` (first non-option word), if any."""
    for a in sys.argv[1:] if argv is None else argv:
        if not a.startswith("-"):
            return a
    return None


def build_parser(argv=None) -> argparse.ArgumentParser:
    """The parser; subcommands whose options need heavy imports get them only when named."""
    command = _command_of(argv)
    parser = argparse.ArgumentParser(prog="basinviz", description="Basins of attraction of 3D dynamical systems.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    p = sub.add_parser("slice", help="classify a full-resolution cutting plane (§4) to .npy or .png")
    _add_common(p)
    p.add_argument("--axis", choices=("x", "y", "z"), required=True, help="axis normal to the plane")
    p.add_argument("--at", type=float, required=True, help="plane position on that axis")
    p.add_argument("--extent", type=float, nargs=4, metavar=("U0", "U1", "V0", "V1"),
                   help="ranges of the two other axes (x,y,z order); default: the domain")
    p.add_argument("--res", type=int, required=True, help="points along u (both ends included)")
    p.add_argument("--res-v", type=int, default=None, help="points along v (default: --res)")
    p.add_argument("--out", required=True, help="FILE.npy (int16 [v, u]) or FILE.png")
    p.add_argument("--preview", action="store_true",
                   help="SYSTEM is a FILE.bvz: preview from its stored classifications (§4, no new ones)")
    p.set_defaults(func=_cmd_slice)

    p = sub.add_parser("classify", help="classify arbitrary (N,3) start points from a .npy file")
    _add_common(p)
    p.add_argument("--points", required=True, help="P.npy, float (N, 3)")
    p.add_argument("--out", required=True, help="L.npy, int16 (N,)")
    p.set_defaults(func=_cmd_classify)

    p = sub.add_parser("mesh", help="classify the uniform (N+1)^3 lattice and mesh its basin surfaces (§2, §4)")
    _add_common(p)
    p.add_argument("--res", type=int, required=True, help="cells per axis N")
    p.add_argument("--smoothing", type=float, default=0.0, help="surface smoothing factor (§2.3; 0 = off, 1 = best)")
    p.add_argument("--edge-search", type=int, default=0, metavar="K",
                   help="bisection steps per intersected edge with extra classifications (0..5)")
    p.add_argument("--out", required=True, help="FILE.ply, FILE.glb or FILE.obj")
    p.set_defaults(func=_cmd_mesh)

    p = sub.add_parser("compute", help="adaptive octree refinement to a level (§3); save a .bvz")
    _add_common(p)
    p.add_argument("--level", type=int, required=True, help="max octree level L (lattice 2^L per axis, 3..16)")
    p.add_argument("--curvature", type=float, default=0.0, metavar="DEG",
                   help="refine binary cells whose curvature estimate is at least DEG degrees (§3.1.1; 0 = all)")
    p.add_argument("--smoothing", type=float, default=0.0, help="surface smoothing factor (§2.3)")
    p.add_argument("--probes", type=int, default=0, help="missed-parts probe points per simple cell (0 = off)")
    p.add_argument("--start-level", type=int, default=3, help="uniform start level (3 = the 8^3 roots)")
    p.add_argument("--resume", metavar="FILE.bvz", help="continue a saved computation")
    p.add_argument("--out", default=None, help="FILE.bvz to save the state")
    p.set_defaults(func=_cmd_compute)

    p = sub.add_parser("export", help="write the current model of a .bvz as PLY/GLB/OBJ or a one-file HTML figure")
    p.add_argument("file", help="FILE.bvz")
    p.add_argument("--out", required=True,
                   help="FILE.ply, FILE.glb, FILE.obj, or FILE.html (a self-contained figure: opens from disk, no server)")
    p.set_defaults(func=_cmd_export)

    p = sub.add_parser("serve", help="serve the web app (§5): one refinement session per browser tab")
    if command == "serve":  # importing the server pulls in fastapi + numba: keep `basinviz --help` fast
        from .server.serve import add_serve_arguments

        add_serve_arguments(p)
    p.set_defaults(func=_cmd_serve)

    p = sub.add_parser("warmup", help="compile every kernel a web session uses (first run on a machine)")
    p.add_argument("--level", type=int, default=5, help="octree level of the warm-up session (default 5)")
    p.add_argument("--json", action="store_true", help="print the stage times as JSON")
    p.set_defaults(func=_cmd_warmup)

    add_analyze_parser(sub)
    add_sweep_parser(sub)

    p = sub.add_parser("systems", help="list built-in systems, or print one system as a system file")
    p.add_argument("system", nargs="?", default=None,
                   help="print this system (" + SYSTEM_HELP + ") in the text form with header lines, "
                        "ready to edit and pass back")
    add_system_overrides(p)
    p.add_argument("--json", action="store_true", help="as JSON (with SYSTEM: its SystemSpec JSON)")
    p.set_defaults(func=_cmd_systems)

    return parser


def main(argv=None) -> int:
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("basinviz: interrupted", file=sys.stderr)
        return 130
    except (CliError, ValueError, OSError, RuntimeError, KeyError) as e:
        msg = e.args[0] if isinstance(e, KeyError) and e.args else e
        print(f"basinviz {args.command}: error: {msg}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
