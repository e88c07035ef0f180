"""Surface vertices on global sub-edges: midpoint, smoothing (§2.3), edge search (§2.1).

A *global sub-edge* is a lattice segment ``p → p + t·e_axis`` between two cached points with
no cached point strictly between them; every leaf touching that segment sees exactly this
sub-edge (forest invariant 1), so computing a vertex once per global sub-edge — never per
cell — makes every cell sharing it place the vertex identically (crack-free by construction).
Key: ``lattice.point_keys(p) * 3 + axis``.

* **Midpoint** (default): ``p·FINE + t·FINE/2`` along the axis.
* **Smoothing** (§2.3): the mesh engineer's :func:`basinviz.mesh.smooth_shifts` of the signed
  count ``n_q − n_p`` of intersected orthogonal edges of the same length ``t`` at the two ends
  (4 each: the 8 edges of the 4 cells around the edge; a neighbour outside the box counts as
  not intersected, exactly like the uniform mesh). When a neighbour inside the box is not in
  the cache (a coarser region beside), the vertex stays at the midpoint (skipped).
* **Edge search**: :func:`basinviz.mesh.edge_search` (``k`` bisection steps, extra
  classifications from ``sampler(fine int64[n,3]) -> int16[n]``, one batch per step over all
  sub-edges of the call), giving the crossing to ``2^-k`` of the edge; overrides smoothing.

Vertices sit at ``shift/32`` of the sub-edge (``shift`` 1..31, 16 = midpoint), so in fine
units ``p·FINE + shift·t`` along the axis — the 5-bit shifts of §3.3.
"""
from __future__ import annotations

import numpy as np

from .. import lattice
from ..mesh import smoothing as _mesh

FINE = lattice.FINE


def edge_keys(p: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """Key of the global sub-edge starting at lattice point ``p`` along ``axis``."""
    return lattice.point_keys(p) * 3 + np.asarray(axis, np.int64)


def signed_counts(p, axis, length, *, cache, max_level):
    """§2.3 signed counts ``n_q − n_p`` per sub-edge and whether all neighbours were known."""
    E = p.shape[0]
    hi = 1 << max_level
    rows = np.arange(E)
    q = p.copy()
    q[rows, axis] += length
    known = np.ones(E, bool)
    total = np.zeros(E, np.int64)
    for sign_end, end in ((-1, p), (1, q)):
        lab = cache.get(lattice.point_keys(end))
        for k in (1, 2):
            ax = (axis + k) % 3
            for sgn in (-1, 1):
                nb = end.copy()
                nb[rows, ax] += sgn * length
                inside = (nb[rows, ax] >= 0) & (nb[rows, ax] <= hi)
                nl = cache.get(lattice.point_keys(np.clip(nb, 0, hi)))
                missing = inside & (nl == cache.MISSING)
                known &= ~missing
                total += sign_end * (inside & ~missing & (nl != lab)).astype(np.int64)
    return total, known


def crossing_shifts(p: np.ndarray, axis: np.ndarray, length: np.ndarray, *, cache, max_level: int,
                    smoothing: float = 0.0, edge_search: int = 0, sampler=None) -> tuple[np.ndarray, int]:
    """Shift (1..31, in 1/32 of the sub-edge) of each sub-edge's vertex, and the number of extra
    classifications edge search asked ``sampler`` for."""
    p = np.asarray(p, np.int64).reshape(-1, 3)
    axis = np.asarray(axis, np.int64)
    length = np.asarray(length, np.int64)
    E = p.shape[0]
    if E == 0:
        return np.zeros(0, np.int16), 0
    if edge_search:
        if sampler is None:
            raise ValueError("edge_search > 0 needs a sampler (fine-unit points -> labels)")
        la = cache.get(lattice.point_keys(p))
        return _mesh.edge_search(p * FINE, axis, length * FINE, la, int(edge_search), sampler)
    if smoothing:
        n, known = signed_counts(p, axis, length, cache=cache, max_level=max_level)
        s = _mesh.smooth_shifts(n, float(smoothing))
        return np.where(known, s, 16).astype(np.int16), 0
    return np.full(E, 16, np.int16), 0


def crossing_positions(p: np.ndarray, axis: np.ndarray, length: np.ndarray, *, cache, max_level: int,
                       smoothing: float = 0.0, edge_search: int = 0, sampler=None) -> tuple[np.ndarray, int]:
    """Fine-unit position (int64[E,3]) of the surface vertex on each global sub-edge, and the
    number of extra classifications (edge search)."""
    p = np.asarray(p, np.int64).reshape(-1, 3)
    axis = np.asarray(axis, np.int64)
    length = np.asarray(length, np.int64)
    shift, extra = crossing_shifts(p, axis, length, cache=cache, max_level=max_level, smoothing=smoothing,
                               edge_search=edge_search, sampler=sampler)
    out = p * FINE
    out[np.arange(p.shape[0]), axis] += shift.astype(np.int64) * length * (FINE // 32)
    return out, int(extra)
