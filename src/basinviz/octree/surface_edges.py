"""Surface vertices on global sub-edges: midpoint, smoothing (§2.3), edge search (§2.1).

A *global sub-edge* is a lattice segment ``p → p + t·e_axis`` between two cached points with
no cached point strictly between them; every leaf touching that segment sees exactly this
sub-edge (forest invariant 1), so computing a vertex once per global sub-edge — never per
cell — makes every cell sharing it place the vertex identically (crack-free by construction).
Key: ``lattice.point_keys(p) * 3 + axis``.

* **Midpoint** (default): ``p·FINE + t·FINE/2`` along the axis.
* **Smoothing** (§2.3): shift along the edge by ``factor · (n_q − n_p) / 8`` of the edge,
  quantised to 1/32 (one ``t`` fine units) and clamped to ±15/32, where ``n_p`` / ``n_q`` count
  the intersected orthogonal edges of the same length ``t`` at the two ends (4 each: the 8
  edges of the 4 cells around the edge); an intersection at ``q`` pulls the vertex toward
  ``q``. An orthogonal neighbour outside the box counts as not intersected; when a neighbour
  inside the box is not in the cache (a coarser region), the shift is 0 (skipped).
* **Edge search**: ``k`` bisection steps with extra classifications from ``sampler`` (fine-unit
  points → labels, batched once per step over all edges), giving the crossing to ``2^-k`` of
  the edge; overrides smoothing.
"""
from __future__ import annotations

import numpy as np

from .. import lattice

FINE = lattice.FINE
MAX_SHIFT = 15  # of 32: a vertex never reaches a corner


def edge_keys(p: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """Key of the global sub-edge starting at lattice point ``p`` along ``axis``."""
    return lattice.point_keys(p) * 3 + np.asarray(axis, np.int64)


def smoothing_shift(p, axis, length, *, cache, max_level, factor: float) -> np.ndarray:
    """Shift of each sub-edge's vertex in 1/32 of the edge (int64[E], 0 where skipped)."""
    E = p.shape[0]
    if factor == 0.0 or E == 0:
        return np.zeros(E, np.int64)
    hi = 1 << max_level
    q = p.copy()
    q[np.arange(E), axis] += length
    counts = []
    known = np.ones(E, bool)
    for end in (p, q):
        lab = cache.get(lattice.point_keys(end))
        n = np.zeros(E, np.int64)
        for k in (1, 2):
            ax = (axis + k) % 3
            for sgn in (-1, 1):
                nb = end.copy()
                nb[np.arange(E), ax] += sgn * length
                inside = (nb[np.arange(E), ax] >= 0) & (nb[np.arange(E), ax] <= hi)
                nbc = np.clip(nb, 0, hi)
                nl = cache.get(lattice.point_keys(nbc))
                missing = inside & (nl == cache.MISSING)
                known &= ~missing
                n += (inside & ~missing & (nl != lab)).astype(np.int64)
        counts.append(n)
    s = np.rint(factor * (counts[1] - counts[0]) * (32.0 / 8.0)).astype(np.int64)
    s = np.clip(s, -MAX_SHIFT, MAX_SHIFT)
    return np.where(known, s, 0)


def crossing_positions(p: np.ndarray, axis: np.ndarray, length: np.ndarray, *, cache, max_level: int,
                       smoothing: float = 0.0, edge_search: int = 0, sampler=None) -> np.ndarray:
    """Fine-unit position (int64[E,3]) of the surface vertex on each global sub-edge."""
    p = np.asarray(p, np.int64).reshape(-1, 3)
    axis = np.asarray(axis, np.int64)
    length = np.asarray(length, np.int64)
    E = p.shape[0]
    rows = np.arange(E)
    out = p * FINE
    if edge_search and E:
        if sampler is None:
            raise ValueError("edge_search > 0 needs a sampler (fine-unit points -> labels)")
        if not 0 < edge_search <= 5:
            raise ValueError(f"edge_search must be in 0..5 (5-bit shifts, §3.3), got {edge_search}")
        q = p.copy()
        q[rows, axis] += length
        la = cache.get(lattice.point_keys(p))
        lo = np.zeros(E, np.int64)
        hi_ = length * FINE
        for _ in range(edge_search):
            mid = (lo + hi_) // 2
            pts = out.copy()
            pts[rows, axis] += mid
            lab = np.asarray(sampler(pts), np.int16)
            same = lab == la
            lo = np.where(same, mid, lo)
            hi_ = np.where(same, hi_, mid)
        pos = np.where(hi_ - lo >= 2, (lo + hi_) // 2, np.where(lo > 0, lo, hi_))
        out[rows, axis] += pos
        return out
    shift = smoothing_shift(p, axis, length, cache=cache, max_level=max_level, factor=float(smoothing))
    out[rows, axis] += length * (FINE // 2) + shift * length * (FINE // 32)
    return out
