"""Orbits of picked points (§5: "orbits"), computed in cancellable chunks.

The orbit kernel is the system's generated ``orbit`` (``systems.codegen``: maps iterate, flows
take ``sample_steps`` RK4 steps per sample), so a 20 000-step pick costs milliseconds, and the
session streams the points chunk by chunk and stops as soon as it is cancelled.
"""
from __future__ import annotations

import threading
from collections.abc import Iterator

import numpy as np

ESCAPE = 1e6  #: an orbit stops when a coordinate leaves ±ESCAPE (or is not finite)
CHUNK = 2000  #: samples per kernel call between cancel checks


class PickCancelled(RuntimeError):
    """The pick was cancelled (a new pick or start, or the client left)."""


def orbit_chunks(spec, point, steps: int, *, cancel: threading.Event | None = None,
                 chunk: int = CHUNK) -> Iterator[np.ndarray]:
    """Successive parts (float64[k, 3]) of the orbit of ``point``: the start point, then up to
    ``steps`` samples; ends early when the orbit escapes; raises :class:`PickCancelled`."""
    from ..systems.codegen import orbit_kernel

    kern = orbit_kernel(spec)
    p = np.ascontiguousarray(spec.param_array(), np.float64)
    flow = spec.kind == "flow"
    dt = float(spec.settings.dt) if flow else 0.0
    sub = int(spec.settings.sample_steps) if flow else 1
    x = np.asarray(point, np.float64).reshape(3).copy()
    yield x[None].copy()
    left = int(steps)
    while left > 0:
        if cancel is not None and cancel.is_set():
            raise PickCancelled("pick cancelled")
        n = min(chunk, left)
        part = kern(x, p, n, flow, dt, sub, ESCAPE)
        if len(part):
            yield part
            x = part[-1].copy()
        if len(part) < n:
            return
        left -= n
