"""Basin-boundary dimension, two independent estimators.

* **Box counting over octree levels**: the number N(ℓ) of level-ℓ boxes holding a boundary leaf
  (a leaf whose corners carry both labels of the pair) for every level ℓ of the model; D is the
  slope of log₂ N against ℓ (box edge 2^-ℓ of the domain), fitted with a first-order
  finite-size term, log₂ N = D ℓ + c + b 2^-ℓ (a smooth surface has N = A ε^-2 (1 + O(ε))),
  over the whole domain or the whole boxes inside a region. Needs a model refined at every
  boundary cell (``curvature=0``) there, so boundary leaves sit at the finest level.
* **Uncertainty exponent** (Grebogi, McDonald, Ott & Yorke, Phys. Lett. A 99 (1983) 415): the
  fraction f(ε) of random point pairs at distance ε with different labels scales as ε^α;
  D = 3 − α. Points are classified by the classifier, not read from the octree; first points
  uniform over the domain (or a region), second points mirrored at its walls.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .fit import LineFit, fit_line
from .leafset import LeafSet


@dataclass(frozen=True)
class Dimension:
    """One estimate: ``value`` with interval ``[lo, hi]``; ``scales`` (levels, or ε relative
    to the domain edge) and ``counts`` (boxes, or uncertain fractions) the data fitted."""

    method: str
    pair: tuple | None
    value: float
    lo: float
    hi: float
    scales: tuple
    counts: tuple
    fit: LineFit

    def agrees(self, other: "Dimension") -> bool:
        """The two intervals overlap."""
        return self.lo <= other.hi and other.lo <= self.hi

    def to_dict(self) -> dict:
        return {"method": self.method, "pair": list(self.pair) if self.pair else None, "value": self.value,
                "interval": [self.lo, self.hi], "scales": list(self.scales), "counts": list(self.counts),
                "residuals": list(self.fit.residuals)}


def boundary_mask(leaves: LeafSet, pair=None) -> np.ndarray:
    """bool[M]: leaves on the boundary between the two labels of ``pair`` (any two labels if None)."""
    if pair is None:
        return leaves.kind > 0
    a, b = pair
    return leaves.has(a) & leaves.has(b)


def check_region(domain, region) -> tuple[np.ndarray, np.ndarray]:
    """``(lo, hi)`` float64[3] of ``region`` — ``((x0, y0, z0), (x1, y1, z1))`` in domain
    coordinates — after checking it is a non-empty box inside ``domain``."""
    lo_d, hi_d = (np.asarray(v, np.float64) for v in domain)
    try:
        r = np.asarray(region, np.float64).reshape(2, 3)
    except (TypeError, ValueError):
        raise ValueError(f"region must be two corners (x0, y0, z0), (x1, y1, z1); got {region!r}") from None
    if not np.isfinite(r).all() or (r[1] <= r[0]).any():
        raise ValueError(f"region {r.tolist()}: every upper corner coordinate must exceed the lower one")
    tol = 1e-12 * (hi_d - lo_d)
    if (r[0] < lo_d - tol).any() or (r[1] > hi_d + tol).any():
        raise ValueError(f"region {r.tolist()} is not inside the domain {[lo_d.tolist(), hi_d.tolist()]}")
    return np.maximum(r[0], lo_d), np.minimum(r[1], hi_d)


def region_box(leaves: LeafSet, region, level: int) -> tuple[np.ndarray, np.ndarray]:
    """Lattice corners ``(lo, hi)`` (int64[3] each) of ``region`` (:func:`check_region`) rounded
    inward to whole boxes of ``level``, so that every box of that level or finer lies wholly
    inside or wholly outside it."""
    return region_lattice(leaves.domain, leaves.max_level, region, level)


def region_lattice(domain, max_level: int, region, level: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`region_box` on the lattice ``[0, 2^max_level]³`` over ``domain``: usable before
    any model exists (a front end checks a region before refining)."""
    r0, r1 = check_region(domain, region)
    lo_d, hi_d = (np.asarray(v, np.float64) for v in domain)
    N = int(max_level)
    step = np.int64(1) << (N - int(level))
    t0, t1 = ((r - lo_d) / (hi_d - lo_d) * float(1 << N) / step for r in (r0, r1))
    a = np.ceil(t0 - 1e-9).astype(np.int64) * step
    b = np.floor(t1 + 1e-9).astype(np.int64) * step
    if (b <= a).any():
        raise ValueError(f"region {[r0.tolist(), r1.tolist()]} holds no whole box of level {level} (edge "
                         f"1/{1 << int(level)} of the domain): enlarge it or raise min_level")
    return a, b


def box_counts(leaves: LeafSet, pair=None, *, min_level: int = 3, region=None) -> tuple[np.ndarray, np.ndarray]:
    """Levels ℓ (``min_level`` … the coarsest level of any boundary leaf) and N(ℓ), the number
    of distinct level-ℓ boxes that contain a boundary leaf. ``region`` (two corners in domain
    coordinates, rounded inward to whole boxes of ``min_level``: :func:`region_box`) counts only
    the boxes inside it; only its boundary leaves then need to be at the finest level (a model
    refined with curvature 0 in the region, anything elsewhere)."""
    m = boundary_mask(leaves, pair)
    if region is not None:
        a, b = region_box(leaves, region, int(min_level))
        o = leaves.origin
        m &= ((o < b) & (o + leaves.edge()[:, None] > a)).all(axis=1)
    if not m.any():
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    org = leaves.origin[m]
    top = int(leaves.level[m].min())  # boxes finer than a boundary leaf would need its interior
    N = leaves.max_level
    levels, counts = [], []
    for lev in range(int(min_level), top + 1):
        c = org >> (N - lev)
        code = (c[:, 0] << 40) | (c[:, 1] << 20) | c[:, 2]
        levels.append(lev)
        counts.append(int(np.unique(code).size))
    return np.asarray(levels, np.int64), np.asarray(counts, np.int64)


def box_counting_dimension(leaves: LeafSet, pair=None, *, min_level: int = 3, region=None,
                           confidence: float = 0.95) -> Dimension:
    """Slope of log₂ N(ℓ) over ℓ ∈ [``min_level``, finest] with the finite-size term (module
    docstring), over the whole domain or the boxes inside ``region`` (:func:`box_counts`);
    needs at least 4 levels."""
    lo = int(min_level)
    levels, counts = box_counts(leaves, pair, min_level=lo, region=region)
    if levels.size < 4:
        where = "" if region is None else " in the region"
        raise ValueError(f"box counting needs boundary leaves{where} over at least 4 levels from {lo}; got "
                         f"{levels.size} (refine with curvature 0 to a deeper max_level)")
    lv = levels.astype(np.float64)
    f = fit_line(lv, np.log2(counts.astype(np.float64)), extra=np.exp2(-lv), confidence=confidence)
    return Dimension(method="box counting", pair=tuple(pair) if pair else None, value=f.slope, lo=f.lo, hi=f.hi,
                     scales=tuple(int(v) for v in levels), counts=tuple(int(v) for v in counts), fit=f)


def uncertain_pairs(spec, eps_rel, *, pairs: int, seed: int = 0, catalog=None, executor=None, box=None):
    """Labels of ``pairs`` random point pairs at distance ``eps_rel`` × (box edge, per axis)
    for every ε: a list of (labels of first points, labels of second points), and the catalog.
    The first point is uniform in the box (``box``, default the domain); the second is the first
    moved by ε along a random unit direction (axes scaled to the box) and mirrored back at a wall
    it crosses. Mirroring keeps every first point uniform over the whole box and every pair inside
    it: drawing the first points from the box shrunk by ε instead (so that the second cannot leave)
    raises the density of the pairs around a boundary inside the box by (1 − 2ε)⁻³ ≈ 1 + 6ε, which
    bends ln f(ε) and biased D low by 0.02–0.04 on smooth spheres (D = 2 outside its interval)."""
    from ..classify import classify

    lo, hi = (np.asarray(v, np.float64) for v in spec.domain) if box is None else check_region(spec.domain, box)
    w = hi - lo
    rng = np.random.default_rng(seed)
    out = []
    for e in np.asarray(eps_rel, np.float64):  # independent pairs per ε: independent residuals
        a = rng.uniform(0.0, 1.0, (int(pairs), 3))
        d = rng.normal(size=(int(pairs), 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        b = a + e * d  # ε < 1/2: at most one wall crossed per axis
        b = np.where(b < 0.0, -b, b)
        b = np.where(b > 1.0, 2.0 - b, b)
        r = classify(spec, lo + w * np.concatenate([a, b]), catalog=catalog, executor=executor)
        catalog = r.catalog
        out.append((r.labels[: len(a)], r.labels[len(a):]))
    return out, catalog


def uncertain_hits(labels, pair=None) -> np.ndarray:
    """Per ε the number of pairs with different labels (exactly the labels of ``pair`` if given)."""
    hits = []
    for la, lb in labels:
        if pair is None:
            hits.append(int(np.count_nonzero(la != lb)))
        else:
            x, y = pair
            hits.append(int(np.count_nonzero(((la == x) & (lb == y)) | ((la == y) & (lb == x)))))
    return np.asarray(hits, np.int64)


def default_eps() -> np.ndarray:
    """ε of the uncertainty exponent: 2^-6 … 2^-13 of the domain edge (halved further by
    :func:`scaling_pairs` while too few lie in the scaling range)."""
    return np.exp2(-np.arange(6.0, 14.0))


F_MAX = 0.05  # the scaling range of the uncertainty exponent: ε with f(ε) ≤ F_MAX
MIN_EPS = 2.0 ** -24  # finest ε scaling_pairs goes to (a lattice of 2^16 cells has edge 2^-16)


def scaling_pairs(spec, eps_rel, *, pairs: int, seed: int = 0, catalog=None, executor=None, box=None,
                  f_max: float = F_MAX, min_eps: float = MIN_EPS):
    """:func:`uncertain_pairs` at ``eps_rel``, then at ε halved below the smallest, one at a time,
    while fewer than ``len(eps_rel)`` of the ε are in the scaling range (f(ε) ≤ ``f_max`` with
    at least 5 uncertain pairs), the finest still has 20 uncertain pairs or more, and ε ≥
    ``min_eps``. A smooth boundary (f ≈ ε) adds none; a fractal one, whose f(ε) ∝ ε^(3−D)
    falls slowly, adds the finer ε its scaling range needs. Returns (ε float64[K], labels,
    catalog)."""
    eps = [float(e) for e in np.asarray(eps_rel, np.float64)]
    labels, catalog = uncertain_pairs(spec, eps, pairs=pairs, seed=seed, catalog=catalog, executor=executor, box=box)
    want, k = len(eps), 0
    while True:
        hits = uncertain_hits(labels)
        usable = int(((hits >= 5) & (hits <= f_max * pairs)).sum())
        e = min(eps) / 2.0
        if usable >= want or hits[int(np.argmin(eps))] < 20 or e < min_eps:
            return np.asarray(eps), labels, catalog
        k += 1
        more, catalog = uncertain_pairs(spec, [e], pairs=pairs, seed=seed + 7919 * k, catalog=catalog,
                                        executor=executor, box=box)
        eps.append(e)
        labels += more


def exponent_fit(eps_rel, hits, pairs: int, *, pair=None, confidence: float = 0.95,
                 bend_level: float = 0.01, f_max: float = F_MAX) -> Dimension:
    """D = 3 − α from f(ε) = C ε^α (Grebogi et al. 1983), α by least squares of ln f on ln ε
    weighted by the binomial variance of each f; ε with fewer than 5 uncertain pairs are left
    out. The scaling range, in two steps:

    * only ε with f(ε) ≤ ``f_max`` (5 %; at least the 4 smallest ε with uncertain pairs): f is
      about the share of the box within ε of the boundary, and where that is not small ε is not
      small against the boundary's structure. On the sierpinski set f = C ε^α (1 − ε^0.585)
      (the (2/3)^k of the dividing lines; 0.3 % fit to 3 M exact pairs): f(2^-6) = 0.23 and the
      local slope gives D = 2.63 there, 2.59 at f = 0.05; a fit over 2^-6 … 2^-13 gave
      2.600 ± 0.009, its interval without 2.585 in 87 % of simulated runs (1.7 % with this
      range, nominal 5 %). A smooth boundary (f ≈ ε · area / volume, under 5 % at 2^-6 for the
      built-in fields) loses no ε; :func:`scaling_pairs` adds finer ε where it is needed;
    * then, while a first-order finite-size term b·ε (ln f = α ln ε + c + b ε) is significant
      at ``bend_level`` (two-sided), f(ε) bends at large ε (corrections of relative order ε:
      triple lines, walls) and the largest ε is dropped, keeping at least 4. The test only sees
      bends larger than the noise: a smaller one stays a bias of the order of the interval.

    (No finite-size term in the reported fit: with binomial noise it costs more than it
    corrects — the interval of a fit with b·ε^ω grew 3–8× on the spheres.)"""
    from scipy.stats import norm

    eps = np.asarray(eps_rel, np.float64)
    hits = np.asarray(hits, np.int64)
    if eps.shape != hits.shape:
        raise ValueError("one hit count per ε")
    ok = hits >= 5
    if ok.sum() < 4:
        raise ValueError(f"too few uncertain pairs ({hits.tolist()} of {pairs} per ε): raise pairs or ε")
    small = ok & (hits <= f_max * pairs)
    if small.sum() < 4:  # the 4 smallest ε with uncertain pairs
        small = ok & (eps <= np.sort(eps[ok])[3])
    ok = small
    order = np.argsort(-eps[ok], kind="stable")  # largest ε first: the first to drop
    e, hk = eps[ok][order], hits[ok][order]
    zcrit = float(norm.isf(bend_level / 2.0)) if bend_level > 0 else np.inf
    while True:
        fk = hk / float(pairs)
        w = hk / (1.0 - fk)  # 1 / var(ln f) of a binomial proportion
        x, y = np.log(e), np.log(fk)
        if e.size <= 4:
            break
        bend = fit_line(x, y, extra=e, weights=w, confidence=confidence)
        if abs(bend.correction) <= zcrit * bend.correction_stderr:
            break
        e, hk = e[1:], hk[1:]
    fit = fit_line(x, y, weights=w, confidence=confidence)
    return Dimension(method="uncertainty exponent", pair=tuple(pair) if pair else None, value=3.0 - fit.slope,
                     lo=3.0 - fit.hi, hi=3.0 - fit.lo, scales=tuple(float(v) for v in e),
                     counts=tuple(float(v) for v in fk), fit=fit)


def uncertainty_dimension(spec, *, eps_rel=None, pairs: int = 20000, seed: int = 0, catalog=None, pair=None,
                          box=None, confidence: float = 0.95, executor=None) -> Dimension:
    """Classify random pairs (:func:`scaling_pairs`, in ``box`` or the domain: ``eps_rel`` and
    finer ε where the scaling range needs them) and fit the exponent (:func:`exponent_fit`)."""
    eps = default_eps() if eps_rel is None else np.asarray(eps_rel, np.float64)
    if eps.size < 4 or (eps <= 0).any() or (eps >= 0.5).any():
        raise ValueError("eps_rel needs at least 4 values in (0, 0.5)")
    eps, labels, _ = scaling_pairs(spec, eps, pairs=pairs, seed=seed, catalog=catalog, executor=executor, box=box)
    return exponent_fit(eps, uncertain_hits(labels, pair), pairs, pair=pair, confidence=confidence)
