"""Progress of long calls: rich bars on a terminal's stderr, live bars in a notebook, or the caller's
own callback.

Every long call takes ``progress=``: ``None`` (default) shows a bar when stderr is a terminal, or
in a Jupyter kernel (rich draws it in an output widget of the cell, so ipywidgets is needed: the
``[notebook]`` extra), ``False`` shows nothing, ``True`` forces a bar, a callable is called
instead of any bar (the hook for other front ends, e.g. the notebook widget's own progress line). Point-classifying calls call it as ``progress(done, total)``; the octree
refinement (``compute``) as ``progress(refiner)`` after every step (``refiner.stats()`` has
``pass_level``, ``classified_points``, ``triangles``; ``refiner.max_level`` the target).
"""
from __future__ import annotations

import time


def _console(force: bool = False):
    from rich.console import Console

    c = Console(stderr=True)
    if c.is_jupyter:  # a live bar in the cell's output (rich's Live in an ipywidgets Output)
        return c
    return Console(stderr=True, force_terminal=True if force else None)


def _has_ipywidgets() -> bool:
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        return False
    return True


def wants_bar(progress) -> bool:
    """Whether ``progress`` (see the module docstring) asks for a terminal bar."""
    if progress is True:
        return True
    if progress is not None:
        return False
    c = _console()
    if c.is_jupyter:
        return _has_ipywidgets()
    return c.is_terminal


class PointsBar:
    """A bar fed by ``progress(done, total)`` (points classified); a no-op when ``enabled`` is False
    (the command line passes ``wants_bar(None)``: a bar only on a terminal)."""

    def __init__(self, description: str, *, enabled: bool = True):
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

        console = _console(force=enabled)
        self._p = Progress(TextColumn("[bold]{task.description}"), BarColumn(),
                           TextColumn("{task.completed:,}/{task.total:,} points"), TimeElapsedColumn(),
                           TimeRemainingColumn(), console=console, transient=True, disable=not enabled)
        self._desc = description
        self._task = None

    def __enter__(self):
        self._p.__enter__()
        return self

    def __exit__(self, *exc):
        self._p.__exit__(*exc)

    def __call__(self, done: int, total: int):
        if self._task is None:
            self._task = self._p.add_task(self._desc, total=total)
        self._p.update(self._task, completed=done)


class RefinerBar:
    """A bar of the octree refinement, fed by ``progress(refiner)`` after every step: pass level of
    the total, classified points, triangles, points per second."""

    def __init__(self, description: str, refiner, *, enabled: bool = True):
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

        console = _console(force=enabled)
        self._p = Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("level {task.fields[level]}"),
                           TextColumn("{task.fields[points]:,} classified"),
                           TextColumn("{task.fields[tris]} triangles"),
                           TextColumn("{task.fields[rate]:,.0f} pts/s"), TimeElapsedColumn(), console=console,
                           transient=True, disable=not enabled)
        self._start = refiner.settings.start_level
        self._task = self._p.add_task(description, total=max(1, refiner.max_level - self._start), level="-",
                                      points=0, tris="-", rate=0.0)
        self._t0 = time.perf_counter()

    def __enter__(self):
        self._p.__enter__()
        return self

    def __exit__(self, *exc):
        self._p.__exit__(*exc)

    def __call__(self, refiner):
        s = refiner.stats()
        self._p.update(self._task, completed=s["pass_level"] - self._start, level=s["pass_level"],
                       points=s["classified_points"], tris=f"{s['triangles']:,}",
                       rate=s["classified_points"] / max(1e-9, time.perf_counter() - self._t0))

    def done(self, triangles: int) -> None:
        self._p.update(self._task, tris=f"{triangles:,}")
