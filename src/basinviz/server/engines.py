"""Engine construction from a ``start`` message, plus orbit and full-slice helpers."""
from __future__ import annotations

import numpy as np

from . import protocol as P


class EngineError(ValueError):
    """A start request that cannot be honoured (unknown system, bad parameter, bad expression)."""

    def __init__(self, message: str, **extra):
        super().__init__(message)
        self.extra = extra


def make_engine(m: P.Start, *, settings: dict, store=None, cancel=None, executor=None):
    """The engine for a ``start`` message: octree refiner + codec + store."""
    from .refiner_engine import RefinerEngine, build_spec

    spec = build_spec(m)
    return RefinerEngine(spec, settings=settings, store=store, cancel=cancel, executor=executor)


def orbit(engine, point: np.ndarray, steps: int):
    """The orbit (maps: iterates; flows: samples) of ``point``, and its label."""
    return engine.orbit(point, steps)


def full_slice(engine, axis: int, at: float, res: int, r0: int, r1: int) -> np.ndarray:
    """Rows ``r0:r1`` of the exact ``res × res`` slice (labels[row=v, col=u])."""
    return engine.full_slice_rows(axis, at, res, r0, r1)


def slice_points(lo, hi, axis: int, at: float, res: int, r0: int, r1: int) -> np.ndarray:
    """Pixel-centre domain points of rows ``r0:r1``: row ``j`` ↔ second in-plane axis, col ``i`` ↔ first."""
    lo = np.asarray(lo, np.float64)
    hi = np.asarray(hi, np.float64)
    u, v = [a for a in range(3) if a != axis]
    i = (np.arange(res) + 0.5) / res
    j = (np.arange(r0, r1) + 0.5) / res
    jj, ii = np.meshgrid(j, i, indexing="ij")
    pts = np.empty((jj.size, 3))
    pts[:, axis] = lo[axis] + at * (hi[axis] - lo[axis])
    pts[:, u] = lo[u] + ii.ravel() * (hi[u] - lo[u])
    pts[:, v] = lo[v] + jj.ravel() * (hi[v] - lo[v])
    return pts
