"""The attractor catalog: what was found, canonical ids, colours, and the cell grid.

Attractors are found without being told (see ``detect.py``); the catalog keeps, per
attractor, its kind (``'fixed point'``, ``'cycle'``, ``'chaotic/other'``), period,
representative points and a default colour, plus a dense ``int16`` grid over the
classifier's grid box marking the cells near each attractor (3×3×3 cells around fixed
points / cycle points, which are then confirmed by distance within a validated trapping
radius; for other sets the cells holding their visited cells of a 4× finer grid, dilated
by one fine cell, which the kernel confirms by binary search) — the
"recurrences on a coarse cell grid" of Datseris & Wagemakers (Chaos 32, 023104, 2022).

Canonical ids (docs/ARCHITECTURE.md): the attractors found on the fixed seeding sample
are sorted by (kind, period, lexicographically smallest point, rounded) and numbered
0, 1, 2, …; later discoveries are appended in the order they are made (point-index
order of the request). Unstable cycles that orbits can settle on (saddles whose stable
manifold holds the start point) are kept separately as ``saddles``; the kernel restarts
such orbits from a tiny deterministic perturbation of the start point.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from .. import palette
from .kernels import EMPTY, MULTI

KINDS = ("fixed point", "cycle", "chaotic/other")

#: attractor colours and those of diverged / unresolved: the one palette (basinviz/palette.py)
PALETTE = palette.BASIN_COLORS
DIVERGED_COLOR = palette.SPECIAL_COLORS[-1]
UNRESOLVED_COLOR = palette.SPECIAL_COLORS[-2]
SPECIAL_COLORS = {-1: DIVERGED_COLOR, -2: UNRESOLVED_COLOR}

FINE = 4  # cell sets are recorded on a grid FINE× finer than the coarse lookup grid


@dataclass
class Attractor:
    """One attractor: canonical ``id``, ``kind``, ``period`` (1 fixed point, k cycle, 0 other),
    representative ``points`` float64[k,3] and a default ``color``."""

    id: int
    kind: str
    period: int
    points: np.ndarray
    color: str
    cells: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # visited fine cells (sets)
    radius: float = 0.0  # validated trapping radius (fixed points / cycles)
    trap: float = 0.0  # validated early-trap radius (fixed points of flows; 0: none), see detect.fast_trap_radius

    def sort_key(self):
        lead = np.round(self.points.min(axis=0) if self.kind == "chaotic/other" else
                        self.points[np.lexsort(self.points.T[::-1])[0]], 6)
        return (KINDS.index(self.kind), self.period, tuple(float(v) for v in lead))

    def describe(self) -> str:
        p = self.points[0]
        tiny = 1e-9 * max(1.0, float(np.abs(p).max()))  # round-off zeros (-8.9e-266, -0) print as 0
        pt = ", ".join(f"{(0.0 if abs(v) < tiny else float(v)) + 0.0:.4g}" for v in p)
        if self.kind == "fixed point":
            return f"fixed point ({pt})"
        if self.kind == "cycle":
            return f"{self.period}-cycle through ({pt})"
        return f"chaotic/other set near ({pt})"

    def to_dict(self) -> dict:
        return {"id": self.id, "kind": self.kind, "period": self.period,
                "points": self.points.tolist(), "color": self.color,
                "cells": self.cells.tolist(), "radius": self.radius, "trap": self.trap}

    @classmethod
    def from_dict(cls, d) -> "Attractor":
        # the colour follows the id and today's palette, not the one a stored catalog was saved with
        return cls(id=int(d["id"]), kind=str(d["kind"]), period=int(d["period"]),
                   points=np.asarray(d["points"], np.float64).reshape(-1, 3), color=palette.color(int(d["id"])),
                   cells=np.asarray(d.get("cells", []), np.int64), radius=float(d.get("radius", 0.0)),
                   trap=float(d.get("trap", 0.0)))


class AttractorCatalog:
    """Known attractors of one system (identified by ``spec_hash``) and their cell grid."""

    def __init__(self, *, spec_hash: str, grid_lo, grid_hi, grid_res, attractors=(), saddles=(),
                 seeded=False, labels_present=None):
        self.spec_hash = str(spec_hash)
        self.grid_lo = np.asarray(grid_lo, np.float64).reshape(3)
        self.grid_hi = np.asarray(grid_hi, np.float64).reshape(3)
        res = np.broadcast_to(np.asarray(grid_res, np.int64), (3,))
        self.grid_res = tuple(int(r) for r in res)
        self.attractors: list[Attractor] = list(attractors)
        self.saddles: list[tuple[np.ndarray, float]] = [
            (np.asarray(s["points"], np.float64).reshape(-1, 3), float(s["radius"])) if isinstance(s, dict)
            else (np.asarray(s[0], np.float64).reshape(-1, 3), float(s[1])) for s in saddles]
        self.seeded = bool(seeded)
        self.labels_present = labels_present  # kind 'field': sorted label list
        self.version = 0
        self._grid = None

    # ------------------------------------------------------------------ grid
    @property
    def cell_size(self) -> np.ndarray:
        return (self.grid_hi - self.grid_lo) / np.asarray(self.grid_res, np.float64)

    def cell_of(self, pts: np.ndarray, *, fine: bool = False) -> np.ndarray:
        """Flat (coarse, or ``FINE``× finer) cell index of each (n,3) point, -1 outside the grid box."""
        pts = np.asarray(pts, np.float64).reshape(-1, 3)
        res = np.asarray(self.grid_res) * (FINE if fine else 1)
        with np.errstate(invalid="ignore"):
            f = np.floor((pts - self.grid_lo) / (self.grid_hi - self.grid_lo) * res)
        ok = np.all(np.isfinite(f), axis=1) & np.all((f >= 0) & (f < res), axis=1)
        fi = np.where(ok[:, None], f, 0).astype(np.int64)
        flat = (fi[:, 0] * res[1] + fi[:, 1]) * res[2] + fi[:, 2]
        return np.where(ok, flat, -1)

    @staticmethod
    def _dilate(flat: np.ndarray, res) -> np.ndarray:
        """Sorted unique cells within one cell (3×3×3) of ``flat``."""
        flat = np.unique(flat[flat >= 0])
        if flat.size == 0:
            return flat
        ix, iy, iz = np.unravel_index(flat, res)
        out = []
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    a = np.clip(ix + dx, 0, res[0] - 1)
                    b = np.clip(iy + dy, 0, res[1] - 1)
                    c = np.clip(iz + dz, 0, res[2] - 1)
                    out.append(np.ravel_multi_index((a, b, c), res))
        return np.unique(np.concatenate(out))

    def _fine_res(self):
        return tuple(r * FINE for r in self.grid_res)

    def _set_cells(self, a: "Attractor") -> np.ndarray:
        """Dilated fine cells of a cell-set attractor (sorted)."""
        return self._dilate(a.cells, self._fine_res())

    def _entries(self):
        """(points, period or 0 for cell sets, radius, fine cells) of attractors then saddles."""
        out = [(a.points, a.period if a.kind != "chaotic/other" else 0, a.radius, a.cells) for a in self.attractors]
        out += [(pts, len(pts), r, None) for pts, r in self.saddles]
        return out

    def _claim(self, grid, coarse, value):
        flat = grid.reshape(-1)
        cur = flat[coarse]
        flat[coarse] = np.where((cur == EMPTY) | (cur == value), value, MULTI)

    def _build(self):
        g = np.full(self.grid_res, EMPTY, np.int16)
        ents = self._entries()
        E = len(ents)
        kmax = max([len(p) for p, *_ in ents] + [1])
        epts = np.zeros((E, kmax, 3))
        eper = np.zeros(E, np.int64)
        erad2 = np.zeros(E)
        ecoff = np.zeros(E + 1, np.int64)
        sets = []
        fres = self._fine_res()
        for e, (pts, per, rad, cells) in enumerate(ents):
            if per == 0:
                fine = self._dilate(cells, fres)
                ix, iy, iz = np.unravel_index(fine, fres)
                coarse = np.unique(np.ravel_multi_index((ix // FINE, iy // FINE, iz // FINE), self.grid_res))
                self._claim(g, coarse, e)
                sets.append(fine)
            else:
                self._claim(g, self._dilate(self.cell_of(pts), self.grid_res), e)
                epts[e, :len(pts)] = pts
                eper[e] = len(pts)
                erad2[e] = rad * rad
                sets.append(np.zeros(0, np.int64))
            ecoff[e + 1] = ecoff[e] + sets[-1].size
        ecells = np.concatenate(sets) if sets else np.zeros(0, np.int64)
        self._grid = g
        self._arrays = (g, epts, eper, erad2, len(self.attractors), ecoff, ecells.astype(np.int64))
        self._excl = self._exclusive(ents, g)
        # early trap only where "within the radius" already decides the grid test (exclusive entries)
        self._trap2 = np.zeros(E)
        for e, a in enumerate(self.attractors):
            if a.kind == "fixed point" and a.trap > 0.0 and self._excl[e]:
                self._trap2[e] = min(a.trap, a.radius) ** 2

    def _exclusive(self, ents, grid) -> np.ndarray:
        """``excl[e] = 1`` when the kernel may skip the grid for point entry ``e``: every point
        within its radius is labelled ``e`` by the full grid test anyway — the ball lies inside the
        3×3×3 cells claimed around each cycle point (and inside the grid), no earlier point entry's
        ball meets it, and no earlier cell set claims those cells. The kernel's shortcut (test
        the entry the lane was near at its previous check first) is therefore exact: same labels
        as the plain grid lookup."""
        E = len(ents)
        excl = np.zeros(E, np.int64)
        res = np.asarray(self.grid_res)
        inv = res / (self.grid_hi - self.grid_lo)
        for e, (pts, per, rad, cells) in enumerate(ents):
            if per == 0 or not rad > 0.0:
                continue
            c = self.cell_of(pts)
            if np.any(c < 0):
                continue
            idx = np.stack(np.unravel_index(c, tuple(res)), 1)
            r = rad * (1 + 1e-9)  # margin for rounding in the kernel's cell arithmetic
            with np.errstate(invalid="ignore", over="ignore"):
                lo_i = np.floor((pts - r - self.grid_lo) * inv)
                hi_i = np.floor((pts + r - self.grid_lo) * inv)
            if not (np.all(lo_i >= np.maximum(idx - 1, 0)) and np.all(hi_i <= np.minimum(idx + 1, res - 1))):
                continue  # the ball reaches beyond the claimed cells (or the grid)
            ok = True
            mine = self._dilate(c, self.grid_res)
            for f in range(e):
                qpts, qper, qrad, qcells = ents[f]
                if qper == 0:
                    fres = self._fine_res()
                    fine = self._dilate(qcells, fres)
                    ix, iy, iz = np.unravel_index(fine, fres)
                    coarse = np.ravel_multi_index((ix // FINE, iy // FINE, iz // FINE), self.grid_res)
                    if np.intersect1d(coarse, mine).size:
                        ok = False
                        break
                else:
                    d = np.sqrt(((pts[:, None, :] - qpts[None]) ** 2).sum(-1)).min()
                    if not (d > (rad + qrad) * (1 + 1e-6) + 1e-300):
                        ok = False
                        break
            excl[e] = 1 if ok else 0
        return excl

    def exclusive_entries(self) -> np.ndarray:
        """Per catalog entry (attractors then saddles): 1 if the kernel's nearest-entry shortcut
        is exact for it (see ``_exclusive``), else 0."""
        if self._grid is None:
            self._build()
        return self._excl

    def trap_radii2(self) -> np.ndarray:
        """Per catalog entry: squared early-trap radius (0: none). Non-zero only for exclusive
        fixed points with a validated ``trap`` (``detect.fast_trap_radius``): an orbit within it
        at any check is labelled at once (it would be confirmed there at its next full checks)."""
        if self._grid is None:
            self._build()
        return self._trap2

    def set_overlap(self, fine_cells: np.ndarray) -> tuple[int | None, float]:
        """The cell-set attractor whose dilated cells hold the largest fraction of ``fine_cells``."""
        best, frac = None, 0.0
        for a in self.attractors:
            if a.kind != "chaotic/other":
                continue
            f = float(np.isin(fine_cells, self._set_cells(a)).mean()) if fine_cells.size else 0.0
            if f > frac:
                best, frac = a.id, f
        return best, frac

    @property
    def grid(self) -> np.ndarray:
        """Dense int16 grid: catalog entry index, ``EMPTY`` (-1) or ``MULTI`` (-6) per cell."""
        if self._grid is None:
            self._build()
        return self._grid

    def kernel_arrays(self):
        """``(grid, epts, eper, erad2, n_attr, ecoff, ecells)`` as the kernel takes them."""
        if self._grid is None:
            self._build()
        return self._arrays

    def near_point_entry(self, pts: np.ndarray, slack: float = 0.0) -> int | None:
        """Index of an attractor (fixed point / cycle) within its radius (+slack) of any of ``pts``."""
        for a in self.attractors:
            if a.kind == "chaotic/other":
                continue
            d = np.sqrt(((pts[:, None, :] - a.points[None]) ** 2).sum(-1)).min()
            if d <= a.radius + slack:
                return a.id
        return None

    # ------------------------------------------------------------------ edits
    def _changed(self):
        self._grid = None
        self._arrays = None
        self.version += 1

    def add(self, kind: str, period: int, points: np.ndarray, cells=None, radius: float = 0.0,
            trap: float = 0.0) -> Attractor:
        """Append a new attractor (next id, next palette colour)."""
        if kind not in KINDS:
            raise ValueError(f"unknown attractor kind {kind!r}")
        i = len(self.attractors)
        pts = np.asarray(points, np.float64).reshape(-1, 3)
        a = Attractor(id=i, kind=kind, period=int(period), points=pts, color=PALETTE[i % len(PALETTE)],
                      cells=np.zeros(0, np.int64) if cells is None else np.unique(np.asarray(cells, np.int64)),
                      radius=float(radius), trap=float(trap))
        self.attractors.append(a)
        self._changed()
        return a

    def extend_set(self, i: int, fine_cells: np.ndarray) -> None:
        """Add visited fine cells to cell-set attractor ``i``."""
        a = self.attractors[i]
        new = np.union1d(a.cells, np.asarray(fine_cells, np.int64))
        if new.size != a.cells.size:
            a.cells = new
            self._changed()

    def add_saddle(self, points: np.ndarray, radius: float) -> None:
        self.saddles.append((np.asarray(points, np.float64).reshape(-1, 3), float(radius)))
        self._changed()

    def canonicalize(self) -> np.ndarray:
        """Sort attractors canonically and renumber; returns old-id → new-id map."""
        order = sorted(range(len(self.attractors)), key=lambda i: self.attractors[i].sort_key())
        remap = np.empty(len(order), np.int16)
        new = []
        for n, i in enumerate(order):
            a = self.attractors[i]
            remap[i] = n
            a.id = n
            a.color = PALETTE[n % len(PALETTE)]
            new.append(a)
        self.attractors = new
        self.seeded = True
        self._changed()
        return remap

    # ------------------------------------------------------------------ queries
    def __len__(self):
        return len(self.attractors)

    def __getitem__(self, i) -> Attractor:
        return self.attractors[i]

    def color(self, label: int) -> str:
        if 0 <= label < len(self.attractors):
            return self.attractors[label].color
        return palette.color(label)

    def colors_rgb(self, labels) -> dict[int, tuple[int, int, int]]:
        return {int(lab): palette.hex_rgb(self.color(int(lab))) for lab in labels}

    def describe(self, label: int) -> str:
        from ..labels import SPECIAL_NAMES

        if label < 0:
            return SPECIAL_NAMES.get(label, str(label))
        if 0 <= label < len(self.attractors):
            return self.attractors[label].describe()
        return f"label {label}"

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict:
        return {"spec_hash": self.spec_hash, "grid_lo": self.grid_lo.tolist(), "grid_hi": self.grid_hi.tolist(),
                "grid_res": list(self.grid_res), "seeded": self.seeded,
                "attractors": [a.to_dict() for a in self.attractors],
                "saddles": [{"points": p.tolist(), "radius": r} for p, r in self.saddles],
                "labels_present": self.labels_present,
                "special_colors": {str(k): v for k, v in SPECIAL_COLORS.items()}}

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    @classmethod
    def from_json(cls, text: str | dict) -> "AttractorCatalog":
        try:
            d = json.loads(text) if isinstance(text, (str, bytes)) else dict(text)
            return cls(spec_hash=d["spec_hash"], grid_lo=d["grid_lo"], grid_hi=d["grid_hi"],
                       grid_res=d["grid_res"], attractors=[Attractor.from_dict(a) for a in d["attractors"]],
                       saddles=d.get("saddles", []), seeded=d.get("seeded", False),
                       labels_present=d.get("labels_present"))
        except (KeyError, TypeError, ValueError) as e:
            raise ValueError(f"malformed attractor catalog JSON: {e}") from None

    def __repr__(self):
        items = "; ".join(f"{a.id}: {a.describe()}" for a in self.attractors)
        return f"AttractorCatalog({len(self.attractors)} attractors: {items})"
