"""Adaptive octree (§3): forest, label cache, refinement, change sets, preview slices, ``.bvz``.

Public face: :class:`Refiner` (progressive refinement), :class:`ChangeSet`, :class:`Model`,
:class:`Forest`, :class:`LabelCache`.
"""
from __future__ import annotations

from .cache import LabelCache
from .changes import ChangeSet, Model
from .forest import Forest, Leaves
from .refine import Refiner

__all__ = ["Refiner", "ChangeSet", "Model", "Forest", "Leaves", "LabelCache"]
