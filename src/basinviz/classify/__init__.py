"""Classification of long-time behaviour (§1, §3): labels of start points, attractor catalog.

Public face: :func:`classify`, :func:`slice`, :class:`Classification`, :class:`SliceResult`,
:class:`AttractorCatalog`, :class:`LocalExecutor`, :class:`DaskExecutor`.
"""
from __future__ import annotations

from .catalog import Attractor, AttractorCatalog
from .engine import Classification, classify
from .executors import DaskExecutor, LocalExecutor
from .slices import SliceResult, slice

__all__ = ["classify", "slice", "Classification", "SliceResult", "Attractor", "AttractorCatalog",
           "LocalExecutor", "DaskExecutor"]
