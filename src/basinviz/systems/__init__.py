"""Dynamical systems: specs, built-ins and the safe expression language (issue 2, §1).

Public face::

    system(name, **params)            a built-in with parameters set (aliases: game3d mu, lam)
    system_from_expressions(text)     a user-defined system from `x' = ...` lines or a mapping
    list_systems()                    names of the built-ins
    compile_rhs(spec)                 numba rhs(x, y, z, p) -> (fx, fy, fz)
    compile_field(spec)               numba field(x, y, z, p) -> int
    evaluate_rhs(spec, pts)           rhs at float64[N,3] points; evaluate_field(spec, pts) -> int16[N]
    rhs_source(spec), field_source(spec), load_module(source, tag=...)
    set_module_cache_size(n), module_cache_size(), loaded_modules()   the loaded-kernel LRU bound
"""
from __future__ import annotations

from .builtins import BUILTINS, builtin
from .codegen import (cache_dir, compile_field, compile_rhs, evaluate_field, evaluate_rhs, field_source, load_module,
                      loaded_modules, module_cache_size, module_source, rhs_source, set_module_cache_size)
from .expr import CONSTANTS, FUNCTIONS, ExpressionError, parse_text
from .spec import ClassifierSettings, Param, SpecError, SystemSpec

__all__ = [
    "system", "as_spec", "system_from_expressions", "list_systems", "SystemSpec", "Param", "ClassifierSettings",
    "SpecError", "ExpressionError", "compile_rhs", "compile_field", "rhs_source", "field_source",
    "module_source", "load_module", "cache_dir", "set_module_cache_size", "module_cache_size", "loaded_modules", "evaluate_rhs", "evaluate_field", "FUNCTIONS", "CONSTANTS",
]


def list_systems() -> list[str]:
    """Names of the built-in systems."""
    return list(BUILTINS)


def system(name: str, **params) -> SystemSpec:
    """A built-in system with some parameters changed, e.g. ``system('game3d', mu=2.1, lam1=0.4)``.

    Aliases (``mu``, ``lam`` for game3d) set all their targets; explicit per-firm values win.
    """
    if name not in BUILTINS:
        raise SpecError(f"unknown system {name!r}; built-ins: {', '.join(BUILTINS)}")
    spec = builtin(name)
    return spec.with_params(**params) if params else spec


def as_spec(spec) -> SystemSpec:
    """``spec`` itself if it is a :class:`SystemSpec`, else the built-in system of that name."""
    if isinstance(spec, SystemSpec):
        return spec
    if isinstance(spec, str):
        return system(spec)  # an unknown name raises, listing the built-ins
    raise TypeError(f"expected a SystemSpec or a built-in system's name, got {type(spec).__name__}")


def system_from_expressions(text_or_mapping, *, kind: str = "map", variables=("x", "y", "z"), params=None,
                            domain=None, name: str = "custom", settings=None,
                            description: str = "", source: str = "") -> SystemSpec:
    """A user-defined system from the expression language.

    ``text_or_mapping``: lines ``x' = …`` (one per variable; ``label = …`` for ``kind='field'``),
    ``name = …`` definitions and ``#`` comments; or a mapping ``{"x": "…", "r": "…", …}``.
    ``params``: a sequence of :class:`Param`, or a mapping ``name -> default`` (range: the
    whole real line is not allowed, so a bare default gets ``[-1e12, 1e12]``), or
    ``name -> (default, lo, hi)``. ``settings``: :class:`ClassifierSettings` or a dict.
    Errors name the problem and its line/column in the text.
    """
    plist = []
    if params is None:
        params = ()
    if isinstance(params, dict):
        for pname, v in params.items():
            if isinstance(v, Param):
                plist.append(v)
            elif isinstance(v, (tuple, list)):
                plist.append(Param(pname, *v))
            else:
                plist.append(Param(pname, v, -1e12, 1e12))
    else:
        plist = [p if isinstance(p, Param) else Param(**p) for p in params]
    variables = tuple(variables)
    equations, definitions = parse_text(text_or_mapping, kind=kind, variables=variables,
                                        params=[p.name for p in plist])
    if settings is None:
        settings = ClassifierSettings()
    elif isinstance(settings, dict):
        settings = ClassifierSettings.from_dict(settings)
    return SystemSpec(
        name=name, kind=kind, variables=variables, equations=equations, definitions=definitions,
        params=tuple(plist), domain=domain if domain is not None else ((-1.0,) * 3, (1.0,) * 3),
        settings=settings, description=description, source=source,
    )
