"""A session's triangle budget and time estimate (issue 15; §3.2 progressive units).

Fractal boundaries (Lorenz, Newton3D, Lorenz84) grow past what a browser can draw: Lorenz at
level 8 reached 10.7 M triangles and the page stopped answering. A session therefore has a
triangle budget (default :data:`DEFAULT_TRIANGLES`, sized for a laptop GPU) and plans every
engine step against it:

* **full** — the engine's own schedule (half of the open units, lowest pass first, nearest the
  viewer first) while the triangles it is expected to add fit in the budget;
* **view** — when they would not: only units on the half of the domain facing the viewer are
  refined ("selective" order, nearest first, §3.2), as many per step as fit;
* **stopped** — when not one more unit fits (or the facing half is complete): refinement stops
  and the page says so (never plain "done"). A new view direction or a larger budget may let
  it go on.

A unit pass refines surface cells one level, so its triangles grow by a factor ``g`` (about 4 for
a smooth surface, up to 8 for a volume-filling fractal); ``g`` is measured from the last step
(``1 + Δtriangles / triangles of the refined units``, geometric mean over steps) and used with a
safety margin.

A step that creates the first leaves of a new deepest level is predicted as the whole model one
level finer (``triangles × LEVEL_GROWTH``), not per unit: on a fractal boundary surface tracking
(§3, octree/consistency.py) carries the new level along the whole boundary within that one step
(Lorenz, level 7: two units at pass 6 subdivided leaves in 202 units, +1.08 M triangles in 106
tracking rounds), so "only the units in view" cannot bound it; refinement stops before such a
level instead, and the page says at which level and why.

The time estimate uses the same work measure: the model's triangles when refinement ends are
projected per unit as ``t_u · g^(N - p_u)`` (``t_u`` the unit's triangles now, ``p_u`` its pass),
capped by the budget; the remaining time is the time taken so far scaled by the triangles still
to come (classifications and meshing grow with the surface cells, so with the triangles).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import lattice

DEFAULT_TRIANGLES = 3_000_000  #: default budget: what a laptop GPU draws smoothly (2–4 M)
MIN_TRIANGLES = 10_000
MAX_TRIANGLES = 50_000_000
GROWTH_START = 4.0  #: triangle growth per unit pass before one is measured (a smooth surface)
GROWTH_MIN, GROWTH_MAX = 1.5, 8.0
SAFETY = 1.25  #: predicted additions are scaled by this before they are compared with the budget
LEVEL_GROWTH = 8.0  #: a new deepest level may multiply the triangles by up to 2^3 (a fractal boundary)

_MASK48 = (1 << 48) - 1


def units_of_cells(ids: np.ndarray, *, unit_level: int = lattice.ROOT_LEVEL) -> np.ndarray:
    """Progressive unit (Morton index at ``unit_level``) of each octree cell id (lattice.cell_ids)."""
    ids = np.asarray(ids, np.int64)
    lev = ids >> 48
    return (ids & _MASK48) >> (3 * (lev - unit_level))


def units_of_patches(pids: np.ndarray, *, unit_level: int = lattice.ROOT_LEVEL) -> np.ndarray:
    """Unit of each domain-boundary patch id ``(root cell id << 3) | face``."""
    return units_of_cells(np.asarray(pids, np.int64) >> 3, unit_level=unit_level)


@dataclass
class Plan:
    """What the next step does: ``units`` units in ``order`` (``mode`` 'full' or 'view')."""

    units: int
    order: str
    mode: str


class BudgetPlanner:
    """Plans engine steps against a triangle budget; see the module docstring."""

    def __init__(self, triangles: int = DEFAULT_TRIANGLES):
        self.budget = int(triangles)
        self.growth = GROWTH_START
        self.mode = "full"  # 'full', 'view' (only the half facing the viewer) or 'stopped'
        self.reason = ""
        self._centres = None
        self._last = None  # (triangles before, triangles of the units refined) of the planned step
        self.deepest = 0  # deepest leaf level of the model (RefinerEngine._account)
        self.next_level = 0  # the level the budget stopped before (0: none)
        self.needed = 0  # predicted triangles of that level

    def set_budget(self, triangles: int) -> None:
        """A new budget: planning starts over from the engine's own schedule."""
        self.budget = int(triangles)
        self.mode, self.reason = "full", ""
        self.next_level = self.needed = 0

    def _unit_centres(self, refiner) -> np.ndarray:
        if self._centres is None:
            ul = refiner.settings.unit_level
            o = lattice.morton_decode(np.arange(refiner.upass.shape[0], dtype=np.int64)).astype(np.float64) + 0.5
            lo, hi = (np.asarray(x, np.float64) for x in refiner.spec.domain)
            self._centres = lo + o / (1 << ul) * (hi - lo)
        return self._centres

    def _added(self, refiner, unit_tri: np.ndarray, sel: np.ndarray, triangles: int) -> np.ndarray:
        """Predicted triangles added by refining the units ``sel`` one pass (cumulative, in order); from
        the first unit that would create a new deepest level on, the whole model one level finer."""
        add = np.cumsum(unit_tri[sel] * (self.growth - 1.0) * SAFETY)
        new = (refiner.upass[sel].astype(np.int64) + 1) > self.deepest
        if new.any():
            k = int(np.argmax(new))
            add[k:] = np.maximum(add[k:], triangles * (LEVEL_GROWTH - 1.0))
        return add

    def _stop(self, refiner, sel, triangles: int, reason: str, add=None) -> None:
        self.mode, self.reason = "stopped", reason
        if sel.size:  # the first unit that did not fit: the level it would reach, the triangles then
            self.next_level = int(refiner.upass[sel[0]]) + 1
            self.needed = int(triangles + add[0]) if add is not None and add.size else 0

    def plan(self, refiner, *, unit_tri: np.ndarray, triangles: int, view_dir, units: int, order: str) -> Plan | None:
        """The next step's plan, or ``None`` (stopped: ``self.reason`` says why)."""
        open_ = np.flatnonzero(~refiner.udone)
        if not refiner.initialized or open_.size == 0:
            return Plan(units, order, "full")
        room = self.budget - int(triangles)
        if self.mode == "full":
            if order == "leveled":  # the engine's schedule (Refiner._pick, "leveled"), computed here
                uo = open_ if view_dir is None else refiner.unit_order(view_dir)
                uo = uo[~refiner.udone[uo]]
                sel = uo[np.argsort(refiner.upass[uo], kind="stable")][:units]
            else:
                sel = open_[:units]
            add = self._added(refiner, unit_tri, sel, triangles)
            if add.size == 0 or add[-1] <= room:
                self._last = (int(triangles), float(unit_tri[sel].sum()))
                return Plan(units, order, "full")
            self.mode = "view"
        # view mode: units of the half facing the viewer, nearest first (Refiner's "selective" pick)
        d = np.asarray(view_dir if view_dir is not None else (0.0, 0.0, -1.0), np.float64)
        d = d / np.linalg.norm(d)
        c = self._unit_centres(refiner)
        lo, hi = (np.asarray(x, np.float64) for x in refiner.spec.domain)
        front = c @ d < float((lo + hi) / 2 @ d)
        uo = refiner.unit_order(d)
        uo = uo[~refiner.udone[uo]]
        if not front[uo[0]]:
            self._stop(refiner, uo[:0], triangles, "view")  # the half facing the viewer is complete
            return None
        p = refiner.upass[uo[0]]
        cand = uo[refiner.upass[uo] == p]
        cand = cand[: int(np.argmin(front[cand])) if not front[cand].all() else cand.size]
        add = self._added(refiner, unit_tri, cand, triangles)
        k = int(np.searchsorted(add, room, side="right"))
        if k == 0:
            self._stop(refiner, cand, triangles, "budget", add)
            return None
        self.mode = "view"
        self._last = (int(triangles), float(unit_tri[cand[:k]].sum()))
        return Plan(k, "selective", "view")

    def observe(self, triangles: int) -> None:
        """Measure the growth factor from the step just taken (its plan's units)."""
        if self._last is None:
            return
        before, base = self._last
        self._last = None
        if base >= 100:  # too few triangles say nothing about the growth
            g = float(min(GROWTH_MAX, max(GROWTH_MIN, 1.0 + (int(triangles) - before) / base)))
            # steps alternate between one that starts a level (tracking carries it far) and ones that
            # finish it: a geometric mean over steps follows the growth per level
            self.growth = float(np.exp(0.5 * np.log(self.growth) + 0.5 * np.log(g)))
        if triangles > self.budget:
            self.mode, self.reason = "stopped", "budget"

    def projected(self, refiner, *, unit_tri: np.ndarray, triangles: int) -> int:
        """Triangles of the finished model if nothing stopped it (per unit ``t_u · g^(N - p_u)``)."""
        if not refiner.initialized:
            return 0
        N = refiner.max_level
        open_ = ~refiner.udone
        rest = N - refiner.upass.astype(np.float64)
        grow = np.where(open_, max(self.growth, GROWTH_START) ** np.clip(rest, 0, None), 1.0)
        return int(max(int(triangles), float(unit_tri @ grow)))


def eta_seconds(*, elapsed: float, triangles: int, target: int, done: bool) -> float | None:
    """Seconds left: the time so far scaled by the triangles still to come (None before a surface)."""
    if done:
        return 0.0
    if triangles <= 0 or elapsed <= 0:
        return None
    return max(0.0, elapsed * (target - triangles) / triangles)
