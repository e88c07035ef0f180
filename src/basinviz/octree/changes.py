"""Change sets (§3.2, §3.3): what one refinement step changed, and a :class:`Model` that applies them.

A :class:`ChangeSet` is exactly what the codec encodes and the client applies, in this order:

1. delete every cell id in ``removed`` (each must be present);
2. insert the ``added`` cells (each id must then be absent — an id both removed and added is a
   re-triangulated cell, e.g. a binary leaf that became a transition cell because a neighbour
   got finer);
3. replace the domain-boundary patches named in ``boundary_ids`` wholesale (a patch with zero
   triangles is empty / gone).

Fields (numpy, C-contiguous):

* ``removed int64[R]`` — cell ids (``lattice.cell_ids``).
* ``ids int64[C]``, ``kind uint8[C]`` (1 binary, 2 general, 3 transition), ``labels int16[C,8]``
  corner labels, ``offsets int64[C+1]`` (triangles of cell ``k`` are ``offsets[k]:offsets[k+1]``),
  ``triangles int32[T,3,3]`` vertex positions in fine units (``lattice.FINE`` per lattice unit),
  ``front int16[T]``, ``back int16[T]`` (normal ``(b−a)×(c−a)`` points into ``front``).
* ``boundary_ids int64[P]`` — patch id ``(root cell id << 3) | face`` (root = level-3 cell on the
  box, face ``f`` = axis ``f//2``, side ``f%2``); ``boundary_offsets int64[P+1]``,
  ``boundary_triangles int32[B,3,3]`` (fine units), ``boundary_back int16[B]`` (the label; the front
  is always ``-3``, outside, with the normal out of the box).
* ``optional int16[C,18]`` or ``None`` — labels of each added cell's 18 optional samples (edge
  midpoints and face centres, ``transition.SAMPLE_G[8:]`` order; ``cache.MISSING`` = -32768 where
  the point is not sampled): what its triangulation was computed from (lets the codec send a
  transition cell as its samples instead of its triangles). ``None`` when unknown (a custom mesher).
* ``step`` (0 = the initial model), ``level`` (the pass level refined), ``unit`` (cell id of the
  progressive unit, -1 for the initial model), ``max_level`` (N of the lattice).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..labels import OUTSIDE


def _i64(a):
    return np.ascontiguousarray(a, np.int64)


def gather_segments(starts, lens) -> tuple[np.ndarray, np.ndarray]:
    """``(offsets, rows)`` of the segments ``[starts[k], starts[k] + lens[k])`` laid end to end:
    ``rows`` indexes the source rows in that order (e.g. the triangles of some cells), ``offsets``
    (``len(lens) + 1``) bounds each segment in the result."""
    lens = np.asarray(lens, np.int64)
    offsets = np.zeros(lens.size + 1, np.int64)
    np.cumsum(lens, out=offsets[1:])
    rows = np.repeat(np.asarray(starts, np.int64) - offsets[:-1], lens) + np.arange(offsets[-1])
    return offsets, rows


@dataclass(frozen=True)
class ChangeSet:
    step: int
    level: int
    unit: int
    max_level: int
    removed: np.ndarray
    ids: np.ndarray
    kind: np.ndarray
    labels: np.ndarray
    offsets: np.ndarray
    triangles: np.ndarray
    front: np.ndarray
    back: np.ndarray
    boundary_ids: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    boundary_offsets: np.ndarray = field(default_factory=lambda: np.zeros(1, np.int64))
    boundary_triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3), np.int32))
    boundary_back: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int16))
    optional: np.ndarray | None = None

    def __post_init__(self):
        C = self.ids.shape[0]
        if self.offsets.shape != (C + 1,) or self.labels.shape != (C, 8) or self.kind.shape != (C,):
            raise ValueError("change set: per-cell arrays disagree in length")
        T = self.triangles.shape[0]
        if self.offsets[-1] != T or self.front.shape != (T,) or self.back.shape != (T,):
            raise ValueError("change set: triangle arrays disagree with offsets")
        P = self.boundary_ids.shape[0]
        if self.boundary_offsets.shape != (P + 1,) or self.boundary_offsets[-1] != self.boundary_triangles.shape[0]:
            raise ValueError("change set: boundary arrays disagree with offsets")
        if self.optional is not None and self.optional.shape != (C, 18):
            raise ValueError("change set: optional samples must be int16[C,18]")

    @property
    def n_triangles(self) -> int:
        return int(self.triangles.shape[0] + self.boundary_triangles.shape[0])

    def is_empty(self) -> bool:
        return self.removed.size == 0 and self.ids.size == 0 and self.boundary_ids.size == 0


def empty_like_cells():
    return dict(ids=np.zeros(0, np.int64), kind=np.zeros(0, np.uint8), labels=np.zeros((0, 8), np.int16),
                offsets=np.zeros(1, np.int64), triangles=np.zeros((0, 3, 3), np.int32),
                front=np.zeros(0, np.int16), back=np.zeros(0, np.int16))


class Model:
    """The current triangle soup, built only from change sets (what a client holds)."""

    def __init__(self):
        self.cells: dict[int, tuple] = {}
        self.patches: dict[int, tuple] = {}
        self.optional: dict[int, np.ndarray] = {}  #: cell id -> int16[18] optional samples (when known)
        self.steps = 0

    def apply(self, cs: ChangeSet) -> None:
        for cid in cs.removed.tolist():
            if cid not in self.cells:
                raise KeyError(f"change set {cs.step}: removes unknown cell id {cid}")
            del self.cells[cid]
            self.optional.pop(cid, None)
        o = cs.offsets
        opt = getattr(cs, "optional", None)
        for k, cid in enumerate(cs.ids.tolist()):
            if cid in self.cells:
                raise KeyError(f"change set {cs.step}: adds cell id {cid} that is already present")
            a, b = int(o[k]), int(o[k + 1])
            self.cells[cid] = (int(cs.kind[k]), cs.labels[k].copy(), cs.triangles[a:b].copy(),
                               cs.front[a:b].copy(), cs.back[a:b].copy())
            if opt is not None:
                self.optional[cid] = np.asarray(opt[k], np.int16).copy()
        bo = cs.boundary_offsets
        for k, pid in enumerate(cs.boundary_ids.tolist()):
            a, b = int(bo[k]), int(bo[k + 1])
            if a == b:
                self.patches.pop(pid, None)
            else:
                self.patches[pid] = (cs.boundary_triangles[a:b].copy(), cs.boundary_back[a:b].copy())
        self.steps += 1

    def soup(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(triangles int32[T,3,3] fine units, front int16[T], back int16[T], kind uint8[T]) —
        cells in id order then boundary patches in id order; kind 0 interface/junction, 2 boundary."""
        tris, fr, bk, kd = [], [], [], []
        for cid in sorted(self.cells):
            _, _, t, f, b = self.cells[cid]
            tris.append(t); fr.append(f); bk.append(b); kd.append(np.zeros(len(t), np.uint8))
        for pid in sorted(self.patches):
            t, b = self.patches[pid]
            tris.append(t); bk.append(b); fr.append(np.full(len(t), OUTSIDE, np.int16))
            kd.append(np.full(len(t), 2, np.uint8))
        if not tris:
            return (np.zeros((0, 3, 3), np.int32), np.zeros(0, np.int16), np.zeros(0, np.int16),
                    np.zeros(0, np.uint8))
        return (np.concatenate(tris).astype(np.int32), np.concatenate(fr), np.concatenate(bk), np.concatenate(kd))

    @property
    def n_triangles(self) -> int:
        return sum(len(v[2]) for v in self.cells.values()) + sum(len(v[0]) for v in self.patches.values())
