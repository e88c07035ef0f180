"""Preparing a system before a session's engine is built (issue 14): compile, seed, cancellable.

Nothing here holds a process-wide lock while user work runs: compilation happens in a child
process when the kernels are not on disk (``classify.compile_worker``), seeding is single
flight per system with time and attractor budgets (``classify.engine.seeded_catalog``).
"""
from __future__ import annotations

import threading

from . import protocol as P
from .engines import EngineError
from .limits import Limits


def prepare_system(m: P.Start, *, cancel: threading.Event, limits: Limits):
    """Compile the system of ``m`` (in a killable child process when it is not on disk yet:
    ``classify.compile_worker``) and seed its attractor catalog (single flight per system,
    budgets) before the engine is built; all cancellable; errors → :class:`EngineError`."""
    from ..classify.compile_worker import CompileError, compile_isolated
    from ..classify.engine import SeedingError, prepare, seeded_catalog
    from .refiner_engine import build_spec

    spec = build_spec(m)
    if spec.kind == "field":
        return spec
    try:
        compile_isolated(spec, cancel=cancel, seconds=limits.compile_seconds)
        seeded_catalog(prepare(spec), cancel=cancel, seconds=limits.seed_seconds)
    except (SeedingError, CompileError) as e:
        raise EngineError(f"cannot start {e}") from None
    return spec
