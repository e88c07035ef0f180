"""Classification of long-time behaviour (§1, §3): labels of start points, attractor catalog.

Public face: :func:`classify`, :func:`slice`, :class:`Classification`, :class:`SliceResult`,
:class:`AttractorCatalog`, :class:`LocalExecutor`, :class:`DaskExecutor`.

The module itself is callable — ``basinviz.classify(spec, points)`` is :func:`classify` — because
``basinviz.classify`` is the public function *and* this subpackage: once the subpackage is imported
the attribute ``basinviz.classify`` is this module, so calling it delegates to :func:`classify`.
"""
from __future__ import annotations

import sys
import types

from ..systems import as_spec
from .catalog import Attractor, AttractorCatalog
from .engine import Classification, classify
from .executors import DaskExecutor, LocalExecutor
from .slices import SliceResult, slice
from .status import UnresolvedWarning, Unresolved, unresolved_status, warn_unresolved

__all__ = ["classify", "slice", "Classification", "SliceResult", "Attractor", "AttractorCatalog",
           "LocalExecutor", "DaskExecutor", "UnresolvedWarning", "Unresolved", "unresolved_status", "warn_unresolved"]


class _CallableModule(types.ModuleType):
    """``basinviz.classify`` module that can be called like :func:`classify`."""

    def __call__(self, spec, points, **options):
        c = classify(as_spec(spec), points, **options)
        warn_unresolved(c.status)  # the public entry point says so (docs/CLASSIFY.md, "Honest status")
        return c


sys.modules[__name__].__class__ = _CallableModule
