"""Wada test per triple of basins: the grid method of Daza, Wagemakers, Sanjuán & Yorke
(Sci. Rep. 5 (2015) 16579), adapted to the 3-D octree.

The leaves are painted onto a uniform grid of level ``grid_level`` (≤ 8): every cell gets the
set of corner labels of the leaf over it (bit ``label + 2``). A *boundary cell* of a triple
(a, b, c) is a grid cell whose own set holds at least two of the three; W_r is the share of
them whose neighbourhood of radius r cells (a (2r+1)³ cube) holds all three. On a Wada boundary
W_r → 1 as r grows; on ordinary boundaries most boundary cells never see the third basin.
``W_0`` counts cells where all three meet inside one cell (general cells, §2.2).
"""
from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np
from numba import njit

from .leafset import LeafSet

MAX_GRID_LEVEL = 8
RADII = (1, 2, 4)


@dataclass(frozen=True)
class WadaTriple:
    """Evidence for one triple: boundary cells, W_r per radius, cells where all three meet."""

    triple: tuple
    boundary_cells: int
    shares: dict
    meeting_cells: int
    threshold: float

    @property
    def verdict(self) -> str:
        """'wada' (W at the largest radius ≥ threshold), 'partial' (some boundary cells see all
        three), 'not wada'."""
        w = self.shares[max(self.shares)]
        if self.boundary_cells and w >= self.threshold:
            return "wada"
        return "partial" if w > 0 else "not wada"

    def to_dict(self) -> dict:
        return {"triple": list(self.triple), "boundary_cells": self.boundary_cells,
                "W": {str(r): v for r, v in self.shares.items()}, "meeting_cells": self.meeting_cells,
                "verdict": self.verdict}


@njit(cache=True)
def _paint(origin, size, masks, sh, grid):
    n = grid.shape[0]
    for k in range(origin.shape[0]):
        x0, y0, z0 = origin[k, 0] >> sh, origin[k, 1] >> sh, origin[k, 2] >> sh
        s = max(np.int64(1), size[k] >> sh)
        m = masks[k]
        for x in range(x0, min(n, x0 + s)):
            for y in range(y0, min(n, y0 + s)):
                for z in range(z0, min(n, z0 + s)):
                    grid[x, y, z] |= m


def label_grid(leaves: LeafSet, *, grid_level: int) -> np.ndarray:
    """uint64[n,n,n] (n = 2^grid_level): per cell the label set (bit label + 2) of the leaves over it."""
    if not (3 <= grid_level <= min(MAX_GRID_LEVEL, leaves.max_level)):
        raise ValueError(f"grid_level must be in [3, {min(MAX_GRID_LEVEL, leaves.max_level)}], got {grid_level}")
    lab = leaves.labels.astype(np.int64) + 2
    if lab.min() < 0 or lab.max() > 63:
        raise ValueError("the Wada grid holds labels -2 … 61 only")
    masks = np.bitwise_or.reduce(np.left_shift(np.uint64(1), lab.astype(np.uint64)), axis=1)
    n = 1 << grid_level
    grid = np.zeros((n, n, n), np.uint64)
    _paint(np.ascontiguousarray(leaves.origin), leaves.edge(), masks, leaves.max_level - grid_level, grid)
    return grid


def dilate(grid: np.ndarray, r: int) -> np.ndarray:
    """OR of every cell's (2r+1)³ neighbourhood (separable, one axis at a time)."""
    out = grid.copy()
    for ax in range(3):
        for _ in range(int(r)):
            prev = out.copy()
            lo = [slice(None)] * 3
            hi = [slice(None)] * 3
            lo[ax], hi[ax] = slice(1, None), slice(None, -1)
            out[tuple(lo)] |= prev[tuple(hi)]
            out[tuple(hi)] |= prev[tuple(lo)]
    return out


def wada_test(leaves: LeafSet, *, labels=None, grid_level: int | None = None, radii=RADII,
              threshold: float = 0.95, min_share: float = 0.0) -> tuple:
    """One :class:`WadaTriple` per triple of ``labels`` (default: every label at a leaf corner,
    without -2 and basins with volume share ≤ ``min_share``)."""
    g = min(MAX_GRID_LEVEL, leaves.max_level) if grid_level is None else int(grid_level)
    if labels is None:
        labels = [int(v) for v in leaves.present() if v != -2 and leaves.volumes.get(int(v), 0.0) > min_share]
    labels = sorted(int(v) for v in labels)
    if len(labels) < 3:
        return ()
    grid = label_grid(leaves, grid_level=g)
    dil = {int(r): dilate(grid, int(r)) for r in sorted(radii)}
    out = []
    for tri in combinations(labels, 3):
        bits = [np.uint64(1) << np.uint64(t + 2) for t in tri]
        full = bits[0] | bits[1] | bits[2]
        own = [(grid & b) != 0 for b in bits]
        nb = (own[0].astype(np.int8) + own[1] + own[2]) >= 2
        cnt = int(nb.sum())
        shares = {r: (float(((d[nb] & full) == full).sum()) / cnt if cnt else 0.0) for r, d in dil.items()}
        meet = int(((grid & full) == full).sum())
        out.append(WadaTriple(triple=tri, boundary_cells=cnt, shares=shares, meeting_cells=meet,
                              threshold=float(threshold)))
    return tuple(out)
