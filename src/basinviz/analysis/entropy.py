"""Basin entropy (Daza, Wagemakers, Georgeot, Guéry-Odelin & Sanjuán, Sci. Rep. 6 (2016) 31416).

The domain is cut into boxes of level ``box_level`` (edge 2^-ℓ of the domain). In box i the
probability p_ij of basin j is its share of the box volume in the octree model (each leaf's
volume shared by its 8 corner labels — the 3-D analogue of the paper's pixels). The box's
Gibbs entropy is S_i = −Σ_j p_ij ln p_ij; S_b = mean of S_i over all boxes, S_bb = mean over the
N_b boxes with S_i > 0 (the boundary boxes). S_bb > ln 2 is a sufficient condition for a fractal
boundary (the "ln 2 test").

*Per basin pair* (a, b): the same means over the boxes of the a|b boundary only — the N_b(a, b)
boxes holding a leaf with corners of both a and b, the boxes box counting counts at this level
(``dimension.boundary_mask``) — with each box's full S_i (every basin in it): S_bb(a, b) > ln 2
says that the a|b boundary's boxes hold a third basin as well, as a fractal (Wada-like) a|b
boundary does; a smooth a|b interface, away from lines where a third basin touches it, has
boxes of a and b only, S_i ≤ ln 2.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from .leafset import LeafSet

LN2 = math.log(2.0)


def _means(s: np.ndarray, n: int) -> tuple[float, float, float, float]:
    """S_b, its standard error over ``n`` boxes (``s``: the boxes with S_i > 0, the rest are 0),
    S_bb and its standard error over the boxes of ``s``."""
    nb = int(s.size)
    s_b = float(s.sum() / n)
    s_b_err = float(np.sqrt(max((s ** 2).sum() / n - s_b ** 2, 0.0) / n))
    s_bb = float(s.mean()) if nb else 0.0
    s_bb_err = float(s.std(ddof=1) / np.sqrt(nb)) if nb > 1 else 0.0
    return s_b, s_b_err, s_bb, s_bb_err


@dataclass(frozen=True)
class PairEntropy:
    """S_b and S_bb of the boundary between basins ``pair`` = (a, b): means of the full box
    entropy S_i over the ``boundary_boxes`` boxes on the a|b boundary (S_b: over all ``boxes``)."""

    pair: tuple
    s_b: float
    s_bb: float
    s_b_err: float
    s_bb_err: float
    boxes: int
    boundary_boxes: int

    @property
    def fractal(self) -> bool:
        """The ln 2 test on this boundary: S_bb(a, b) above ln 2 by more than twice its standard error."""
        return self.s_bb - 2.0 * self.s_bb_err > LN2

    def to_dict(self) -> dict:
        return {"pair": list(self.pair), "S_b": self.s_b, "S_b_err": self.s_b_err, "S_bb": self.s_bb,
                "S_bb_err": self.s_bb_err, "boxes": self.boxes, "boundary_boxes": self.boundary_boxes,
                "fractal_by_ln2": self.fractal}


@dataclass(frozen=True)
class BasinEntropy:
    """S_b and S_bb with their standard errors over boxes; ``boxes`` in all, ``boundary_boxes``
    N_b; ``pairs`` a :class:`PairEntropy` per basin pair asked for."""

    box_level: int
    s_b: float
    s_bb: float
    s_b_err: float
    s_bb_err: float
    boxes: int
    boundary_boxes: int
    pairs: tuple = field(default=())

    @property
    def fractal(self) -> bool:
        """The ln 2 test: S_bb above ln 2 by more than twice its standard error."""
        return self.s_bb - 2.0 * self.s_bb_err > LN2

    def pair(self, a: int, b: int) -> PairEntropy:
        key = (min(a, b), max(a, b))
        for p in self.pairs:
            if p.pair == key:
                return p
        raise KeyError(f"no entropy of the pair {key}")

    def to_dict(self) -> dict:
        return {"box_level": self.box_level, "S_b": self.s_b, "S_b_err": self.s_b_err, "S_bb": self.s_bb,
                "S_bb_err": self.s_bb_err, "boxes": self.boxes, "boundary_boxes": self.boundary_boxes,
                "ln2": LN2, "fractal_by_ln2": self.fractal,
                "pairs": {f"{p.pair[0]},{p.pair[1]}": p.to_dict() for p in self.pairs}}


@dataclass(frozen=True)
class BoxTable:
    """The boxes of level ``box_level`` with more than one basin: ``entropy float64[B]`` (S_i),
    ``count int64[B]`` (how many boxes the row stands for: a mixed leaf coarser than a box is one
    row for all its boxes) and ``leaf int64[M]``, the row of each leaf's box (−1: a box of one
    basin)."""

    box_level: int
    entropy: np.ndarray
    count: np.ndarray
    leaf: np.ndarray

    def expanded(self, rows=None) -> np.ndarray:
        """S_i of every box (of ``rows``, a bool mask, if given), a row repeated ``count`` times."""
        e, c = (self.entropy, self.count) if rows is None else (self.entropy[rows], self.count[rows])
        return np.repeat(e, c)

    def boundary(self, leaves: LeafSet, pair) -> np.ndarray:
        """bool[B]: the boxes holding a leaf on the boundary of ``pair`` (both labels at its corners)."""
        a, b = pair
        m = leaves.has(a) & leaves.has(b)
        rows = np.zeros(self.entropy.size, bool)
        r = self.leaf[m]
        rows[r[r >= 0]] = True
        return rows


def entropy_level(leaves: LeafSet, box_level: int | None = None) -> int:
    """The box level: ``box_level`` checked to lie in [3, max_level], or by default 3 levels
    above the finest (boxes of 8³ finest cells), at least level 3."""
    N = leaves.max_level
    if box_level is None:
        return max(3, N - 3)
    if not (3 <= int(box_level) <= N):
        raise ValueError(f"box_level must be in [3, max_level={N}], got {box_level}")
    return int(box_level)


def box_table(leaves: LeafSet, *, box_level: int) -> BoxTable:
    """Basin shares and S_i of every box of ``box_level`` that holds more than one basin."""
    N = leaves.max_level
    box_level = entropy_level(leaves, box_level)
    sh = N - box_level
    leaf_row = np.full(len(leaves), -1, np.int64)
    mixed = leaves.kind > 0
    fine = np.flatnonzero(mixed & (leaves.level >= box_level))
    coarse = np.flatnonzero(mixed & (leaves.level < box_level))
    ent, cnt = [np.zeros(0)], [np.zeros(0, np.int64)]
    if fine.size:
        c = leaves.origin[fine] >> sh
        box = (c[:, 0] << 40) | (c[:, 1] << 20) | c[:, 2]
        vol = np.exp2(-3.0 * leaves.level[fine]) / 8.0
        key = np.repeat(box, 8) * 64 + (leaves.labels[fine].astype(np.int64) + 8).reshape(-1)
        keys, w = [key], [np.repeat(vol, 8)]
        # the single-label leaves that share a box with a mixed one
        ub = np.unique(box)
        simple = (leaves.kind == 0) & (leaves.level >= box_level)
        cs = leaves.origin[simple] >> sh
        sbox = (cs[:, 0] << 40) | (cs[:, 1] << 20) | cs[:, 2]
        pos = np.searchsorted(ub, sbox)
        hit = (pos < ub.size) & (ub[np.minimum(pos, ub.size - 1)] == sbox)
        if hit.any():
            keys.append(sbox[hit] * 64 + leaves.labels[simple][hit, 0].astype(np.int64) + 8)
            w.append(np.exp2(-3.0 * leaves.level[simple][hit]))
        uk, inv = np.unique(np.concatenate(keys), return_inverse=True)
        wk = np.bincount(inv, weights=np.concatenate(w))
        ub, binv = np.unique(uk // 64, return_inverse=True)
        p = wk / np.bincount(binv, weights=wk)[binv]
        s = np.bincount(binv, weights=-p * np.log(p))
        keep = s > 1e-12
        row = np.cumsum(keep) - 1
        leaf_row[fine] = np.where(keep, row, -1)[np.searchsorted(ub, box)]
        ent.append(s[keep])
        cnt.append(np.ones(int(keep.sum()), np.int64))
    n0 = sum(e.size for e in ent)
    for i, k in enumerate(coarse):  # a mixed leaf larger than a box: each of its boxes gets the leaf's corner shares
        _, n = np.unique(leaves.labels[k], return_counts=True)
        p = n / 8.0
        ent.append(np.array([float(-(p * np.log(p)).sum())]))
        cnt.append(np.array([8 ** int(box_level - leaves.level[k])], np.int64))
        leaf_row[k] = n0 + i
    return BoxTable(box_level=box_level, entropy=np.concatenate(ent), count=np.concatenate(cnt), leaf=leaf_row)


def box_entropies(leaves: LeafSet, *, box_level: int) -> np.ndarray:
    """S_i of every box that holds more than one basin (the others have S_i = 0)."""
    return box_table(leaves, box_level=box_level).expanded()


def basin_entropy(leaves: LeafSet, *, box_level: int | None = None, pairs=None) -> BasinEntropy:
    """S_b and S_bb over the boxes of ``box_level`` (default: 3 levels above the finest, i.e.
    boxes of 8³ finest cells, at least level 3), and per basin pair (module docstring) for each
    pair of ``pairs`` (default: every pair of attractor labels and −1 in the model)."""
    lev = entropy_level(leaves, box_level)
    tab = box_table(leaves, box_level=lev)
    n = 8 ** lev
    s_b, s_b_err, s_bb, s_bb_err = _means(tab.expanded(), n)
    if pairs is None:
        pairs = combinations([int(v) for v in leaves.present() if v >= -1], 2)
    out = []
    for a, b in pairs:
        a, b = min(int(a), int(b)), max(int(a), int(b))
        if a == b:
            raise ValueError(f"a basin pair needs two different labels, got ({a}, {b})")
        s = tab.expanded(tab.boundary(leaves, (a, b)))
        pb, pbe, pbb, pbbe = _means(s, n)
        out.append(PairEntropy(pair=(a, b), s_b=pb, s_bb=pbb, s_b_err=pbe, s_bb_err=pbbe, boxes=n,
                               boundary_boxes=int(s.size)))
    return BasinEntropy(box_level=lev, s_b=s_b, s_bb=s_bb, s_b_err=s_b_err, s_bb_err=s_bb_err, boxes=n,
                        boundary_boxes=int(tab.count.sum()), pairs=tuple(out))
