"""Session engines: what a WebSocket session drives.

A session asks its engine for one refinement step at a time (off the event loop), keeps
the resulting change sets until the client can take them (merging them when it is slow),
and encodes them right before sending. :class:`Engine` is that contract; the real one is
:class:`basinviz.server.refiner_engine.RefinerEngine` (octree ``Refiner`` + ``codec``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np


@dataclass
class StepResult:
    """One step: a change set (engine-specific object), the level reached, and whether done."""

    changes: Any
    level: int
    done: bool
    new_points: int = 0


@dataclass
class EngineStats:
    level: int = 0
    classified: int = 0  # points known to the session (cache size)
    new_classified: int = 0  # points this session sent to the classifier
    reused: int = 0  # points pre-filled from the store
    triangles: int = 0
    done: bool = False
    fractions: dict = field(default_factory=dict)  # label -> volume fraction
    work: float = 0.0  # estimated share of the refinement done, in [0, 1], never decreasing (progress bar)
    budget: int = 0  # triangle budget of the session (server/budget.py)
    budget_mode: str = "full"  # 'full', 'view' (only the half facing the viewer) or 'stopped'
    stopped: str = ""  # why refinement stopped before done: 'budget' or 'view' ('' while it goes on)
    next_level: int = 0  # stopped: the level the budget stopped before, and its predicted triangles
    needed: int = 0
    deepest: int = 0  # deepest leaf level of the model (the budget may stop the rest short of it)
    projected: int = 0  # triangles of the model when refinement ends, if nothing stops it (estimate)


class Engine(Protocol):
    """What :class:`basinviz.server.session.Session` needs from a refinement engine."""

    spec: Any
    max_level: int

    def prologue(self) -> list[bytes]:
        """Binary frames sent once before the first change set (tables, catalog)."""

    def step(self, view_dir: np.ndarray | None) -> StepResult | None:
        """Refine the next group of progressive units (§3.2); ``None`` when the model is complete."""

    def snapshot(self) -> Any:
        """The whole current model as one change set for a fresh client (resync)."""

    def merge(self, changes: list) -> Any:
        """Merge consecutive change sets into one (backpressure: coalescing)."""

    def encode(self, changes) -> list[bytes]:
        """Binary frames for one (merged) change set, continuing the engine's codec stream:
        call it only for frames that are sent at once and in order."""

    def reset_stream(self) -> None:
        """Restart the codec stream (the client made a new decoder: resync)."""

    def stats(self) -> EngineStats: ...

    def catalog(self) -> list[dict]:
        """Attractors as JSON-able dicts: id, kind, period, points, color."""

    def preview_slice(self, axis: int, at: float, res: int) -> np.ndarray:
        """int16[res, res] labels of an axis-orthogonal plane from known labels only (§4)."""

    def mesh(self):
        """The current model as a ``basinviz.mesh.Mesh`` (for export)."""

    def close(self) -> None: ...
