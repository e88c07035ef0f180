"""Basin entropy (Daza, Wagemakers, Georgeot, Guéry-Odelin & Sanjuán, Sci. Rep. 6 (2016) 31416).

The domain is cut into boxes of level ``box_level`` (edge 2^-ℓ of the domain). In box i the
probability p_ij of basin j is its share of the box volume in the octree model (each leaf's
volume shared by its 8 corner labels — the 3-D analogue of the paper's pixels). The box's
Gibbs entropy is S_i = −Σ_j p_ij ln p_ij; S_b = mean of S_i over all boxes, S_bb = mean over the
N_b boxes with S_i > 0 (the boundary boxes). S_bb > ln 2 is a sufficient condition for a fractal
boundary (the "ln 2 test").
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .leafset import LeafSet

LN2 = math.log(2.0)


@dataclass(frozen=True)
class BasinEntropy:
    """S_b and S_bb with their standard errors over boxes; ``boxes`` in all, ``boundary_boxes`` N_b."""

    box_level: int
    s_b: float
    s_bb: float
    s_b_err: float
    s_bb_err: float
    boxes: int
    boundary_boxes: int

    @property
    def fractal(self) -> bool:
        """The ln 2 test: S_bb above ln 2 by more than twice its standard error."""
        return self.s_bb - 2.0 * self.s_bb_err > LN2

    def to_dict(self) -> dict:
        return {"box_level": self.box_level, "S_b": self.s_b, "S_b_err": self.s_b_err, "S_bb": self.s_bb,
                "S_bb_err": self.s_bb_err, "boxes": self.boxes, "boundary_boxes": self.boundary_boxes,
                "ln2": LN2, "fractal_by_ln2": self.fractal}


def box_entropies(leaves: LeafSet, *, box_level: int) -> np.ndarray:
    """S_i of every box that holds more than one basin (the others have S_i = 0)."""
    N = leaves.max_level
    if not (3 <= int(box_level) <= N):
        raise ValueError(f"box_level must be in [3, max_level={N}], got {box_level}")
    sh = N - int(box_level)
    mixed = leaves.kind > 0
    fine = mixed & (leaves.level >= box_level)
    coarse = mixed & (leaves.level < box_level)
    out = []
    if fine.any():
        c = leaves.origin[fine] >> sh
        box = (c[:, 0] << 40) | (c[:, 1] << 20) | c[:, 2]
        vol = np.exp2(-3.0 * leaves.level[fine]) / 8.0
        lab = leaves.labels[fine].astype(np.int64) + 8  # ≥ 0
        key_box = np.repeat(box, 8)
        key = key_box * 64 + lab.reshape(-1)
        uk, inv = np.unique(key, return_inverse=True)
        w = np.bincount(inv, weights=np.repeat(vol, 8))
        ub, binv = np.unique(uk // 64, return_inverse=True)
        # add the single-label leaves that share a box with a mixed one
        simple = (leaves.kind == 0) & (leaves.level >= box_level)
        cs = leaves.origin[simple] >> sh
        sbox = (cs[:, 0] << 40) | (cs[:, 1] << 20) | cs[:, 2]
        pos = np.searchsorted(ub, sbox)
        hit = (pos < ub.size) & (ub[np.minimum(pos, ub.size - 1)] == sbox)
        if hit.any():
            sk = sbox[hit] * 64 + leaves.labels[simple][hit, 0].astype(np.int64) + 8
            sv = np.exp2(-3.0 * leaves.level[simple][hit])
            uk2, inv2 = np.unique(np.concatenate([uk, sk]), return_inverse=True)
            w = np.bincount(inv2, weights=np.concatenate([w, sv]))
            uk = uk2
            ub, binv = np.unique(uk // 64, return_inverse=True)
        tot = np.bincount(binv, weights=w)
        p = w / tot[binv]
        s = np.bincount(binv, weights=-p * np.log(p))
        out.append(s[s > 1e-12])
    if coarse.any():  # a mixed leaf larger than a box: each of its boxes gets the leaf's corner shares
        for k in np.flatnonzero(coarse):
            _, cnt = np.unique(leaves.labels[k], return_counts=True)
            p = cnt / 8.0
            n = 8 ** int(box_level - leaves.level[k])
            out.append(np.full(n, float(-(p * np.log(p)).sum())))
    return np.concatenate(out) if out else np.zeros(0)


def basin_entropy(leaves: LeafSet, *, box_level: int | None = None) -> BasinEntropy:
    """S_b and S_bb over the boxes of ``box_level`` (default: 3 levels above the finest, i.e.
    boxes of 8³ finest cells, at least level 3)."""
    lev = max(3, leaves.max_level - 3) if box_level is None else int(box_level)
    s = box_entropies(leaves, box_level=lev)
    n = 8 ** lev
    nb = int(s.size)
    s_b = float(s.sum() / n)
    s_b_err = float(np.sqrt(max((s ** 2).sum() / n - s_b ** 2, 0.0) / n))
    s_bb = float(s.mean()) if nb else 0.0
    s_bb_err = float(s.std(ddof=1) / np.sqrt(nb)) if nb > 1 else 0.0
    return BasinEntropy(box_level=lev, s_b=s_b, s_bb=s_bb, s_b_err=s_b_err, s_bb_err=s_bb_err, boxes=n,
                        boundary_boxes=nb)
