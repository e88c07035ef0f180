"""Timing helpers shared by the benchmark scripts (imported as ``timing``: a script's own folder
is first on ``sys.path``). Not a benchmark itself (``make bench`` runs ``bench_*.py`` only)."""
from __future__ import annotations

import statistics
import time


def median_time(f, n: int = 7, *, warmup: bool = False) -> float:
    """Median wall seconds of ``n`` calls of ``f()``; ``warmup``: one untimed call first."""
    if warmup:
        f()
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


class Stopwatch:
    """``with Stopwatch() as sw: …`` then ``sw.wall`` / ``sw.cpu``: wall and process CPU seconds of the block."""

    wall = cpu = 0.0

    def __enter__(self):
        self._w, self._c = time.perf_counter(), time.process_time()
        return self

    def __exit__(self, *exc):
        self.wall, self.cpu = time.perf_counter() - self._w, time.process_time() - self._c
        return False
