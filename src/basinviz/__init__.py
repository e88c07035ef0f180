"""basinviz — see the basins of attraction of 3D dynamical systems.

Public API (curated): ``system``, ``system_from_expressions``, ``list_systems``,
``classify``, ``slice``. Heavier stages (mesh, octree, codec, server) are imported
from their subpackages.
"""
from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["system", "system_from_expressions", "list_systems", "classify", "slice"]


def __getattr__(name):  # lazy: importing basinviz stays cheap (no numba compile)
    if name in ("system", "system_from_expressions", "list_systems"):
        from . import systems

        return getattr(systems, name)
    if name == "classify":
        from .classify import classify

        return classify
    if name == "slice":
        from .classify.slices import slice as _slice

        return _slice
    raise AttributeError(name)
