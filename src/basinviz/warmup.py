"""Compile (or load) every numba kernel a web session uses, before anyone waits for it.

numba compiles on first use and keeps the machine code in ``__pycache__`` (``cache=True``), so on
a fresh machine the first browser session would wait minutes for compilation while the page
says "preparing". ``basinviz warmup`` (run by ``make run``) and the server at start-up instead
drive one small session the way the server does (§3 refinement with curvature, §3.3 stream
encoding, §4 preview and full slices, an orbit, an export), in a throw-away store.
"""
from __future__ import annotations

import tempfile
import time
from collections.abc import Callable

STAGES = ("classification and first surfaces", "octree refinement", "codec stream", "slices, orbit, export")


def warm(*, max_level: int = 5, system: str = "game3d",
         progress: Callable[[str, int, int], None] | None = None) -> list[tuple[str, float]]:
    """Run a ``max_level`` session of ``system`` at the server's defaults; returns ``(stage, seconds)``.

    ``progress(stage, done, total)`` is called before each stage and once at the end."""
    from .server.refiner_engine import RefinerEngine
    from .store import Store
    from .systems import system as get_system

    times: list[tuple[str, float]] = []
    tell = progress or (lambda *_: None)

    def stage(i: int) -> float:
        tell(STAGES[i], i, len(STAGES))
        return time.perf_counter()

    with tempfile.TemporaryDirectory(prefix="basinviz-warmup-") as tmp:
        eng = RefinerEngine(get_system(system), store=Store(tmp),
                            settings=dict(max_level=max_level, curvature=20.0, smoothing=0.0, edge_search=0))
        try:
            view = (0.3, -0.4, 0.87)
            t = stage(0)
            eng.prologue()
            changes = [eng.step(view).changes]
            times.append((STAGES[0], time.perf_counter() - t))
            t = stage(1)
            while (r := eng.step(view)) is not None:
                changes.append(r.changes)
                if r.done:
                    break
            times.append((STAGES[1], time.perf_counter() - t))
            t = stage(2)
            for cs in changes:
                eng.encode(cs)
            eng.encode(eng.merge(changes))
            times.append((STAGES[2], time.perf_counter() - t))
            t = stage(3)
            eng.preview_slice(2, 0.5, 64)
            eng.full_slice_rows(2, 0.5, 16, 0, 16)
            lo, hi = eng.spec.domain
            eng.orbit(tuple((a + b) / 2 for a, b in zip(lo, hi)), 50)
            eng.export("glb")
            times.append((STAGES[3], time.perf_counter() - t))
        finally:
            eng.close()
    tell("done", len(STAGES), len(STAGES))
    return times
