"""basinviz — see the basins of attraction of 3D dynamical systems.

Public API (curated, lazy: importing basinviz compiles nothing)::

    system(name, **params), system_from_expressions(text, ...), list_systems()
    load_system(name_or_file, kind=, params=, domain=)   a built-in or a system file (docs/SYSTEMS.md)
    classify(spec, points)              -> Classification(labels, catalog, status)
    slice(spec, axis=, at=, res=)       -> SliceResult (a full cutting plane, §4)
    compute(spec, level=, curvature=)   -> ComputeResult (.fractions, .catalog, .mesh(), .save(path))
    show(spec_or_bvz, max_level=, curvature=) -> BasinWidget (notebook; pip install basinviz[notebook])

Each result has a ``status`` (unresolved share, label −2); more than 1 % unresolved warns with
:class:`UnresolvedWarning` naming the likely cause and the setting to change. Heavier stages
(mesh, octree, codec, server) are imported from their subpackages.
"""
from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["system", "system_from_expressions", "list_systems", "load_system", "classify", "slice", "compute",
           "ComputeResult", "SystemSpec", "ClassifierSettings", "UnresolvedWarning", "show"]

_FROM = {
    "system": "systems", "system_from_expressions": "systems", "list_systems": "systems",
    "load_system": "systems.files",
    "SystemSpec": "systems", "ClassifierSettings": "systems",
    "classify": "api", "slice": "api", "compute": "api", "ComputeResult": "api",
    "UnresolvedWarning": "classify.status",
    "show": "widget",
}


def __getattr__(name):  # lazy: importing basinviz stays cheap (no numba compile)
    mod = _FROM.get(name)
    if mod is None:
        raise AttributeError(f"module 'basinviz' has no attribute {name!r}")
    import importlib

    try:
        return getattr(importlib.import_module(f".{mod}", __name__), name)
    except ModuleNotFoundError as e:
        if mod == "widget" and e.name in ("anywidget", "ipywidgets", "traitlets"):
            raise ImportError(f"basinviz.show needs the notebook extra ({e.name} is missing): "
                              "pip install 'basinviz[notebook]'") from None
        raise


def __dir__():
    return sorted(set(__all__) | {"__version__"})
