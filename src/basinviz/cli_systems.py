"""The system argument of every ``basinviz`` command that takes one (docs/SYSTEMS.md, "System files"):
a built-in name, a system file (text form or JSON), ``-`` for stdin or a saved ``FILE.bvz``, plus
``--kind``, ``--param NAME=VALUE`` and ``--domain XLO YLO ZLO XHI YHI ZHI`` to set or override what
it carries. Parsing and checking are :mod:`basinviz.systems.files`'."""
from __future__ import annotations

import os

SYSTEM_HELP = ("built-in name (`basinviz systems`), a system file (the `x' = ...` text form with optional "
               "`# kind:`/`# param`/`# domain:` header lines, or JSON: a SystemSpec, the web app's custom system "
               "or its link; docs/SYSTEMS.md), - for stdin, or a saved FILE.bvz")


class CliError(Exception):
    """A user error with a message fit for stderr."""


def parse_params(items, *, option: str = "--param") -> dict[str, float]:
    """``NAME=VALUE`` items as a dict of floats."""
    out = {}
    for item in items or ():
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise CliError(f"{option} expects NAME=VALUE, got {item!r}")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise CliError(f"{option} {name.strip()}: {value!r} is not a number") from None
    return out


def add_system_overrides(p, *, param: bool = True) -> None:
    """``--kind``, ``--param`` and ``--domain``: set or override what a system file carries."""
    p.add_argument("--kind", metavar="map|flow|field", help="iterate a map or integrate a flow (overrides the file)")
    if param:
        p.add_argument("--param", action="append", metavar="NAME=VALUE",
                       help="set a parameter (repeatable; in the text form a new name used by the expressions "
                            "becomes a parameter)")
    p.add_argument("--domain", type=float, nargs=6, metavar=("XLO", "YLO", "ZLO", "XHI", "YHI", "ZHI"),
                   help="the domain box (overrides the file)")


def system_from_args(args, *, source: str | None = None, params: dict | None = None):
    """The system of a command (``args.system`` or ``source``) with the overrides applied (checked)."""
    from .systems.files import load_system, override

    source = args.system if source is None else source
    params = parse_params(getattr(args, "param", None)) if params is None else params
    kind = getattr(args, "kind", None)
    d = getattr(args, "domain", None)
    domain = None if d is None else (tuple(d[:3]), tuple(d[3:]))
    if source.lower().endswith(".bvz"):
        from .octree import bvz

        if not os.path.exists(source):
            raise CliError(f"{source!r}: no such file")
        return override(bvz.load_spec(source), kind=kind, params=params, domain=domain, where=source)
    return load_system(source, kind=kind, params=params, domain=domain)
