"""Basin volume fractions: octree lattice volumes against a Monte-Carlo estimate with exact
binomial (Clopper–Pearson 1934) intervals, as ``basins_fractions`` in Attractors.jl but with
an independent check of the adaptive model."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class BasinFraction:
    """One basin: ``octree`` lattice volume fraction, Monte-Carlo ``mc`` = hits / samples and
    its interval ``[lo, hi]``; ``inside`` is False when the octree value lies outside it."""

    label: int
    octree: float
    mc: float
    lo: float
    hi: float
    hits: int

    @property
    def inside(self) -> bool:
        return self.lo <= self.octree <= self.hi

    def to_dict(self) -> dict:
        return {"label": self.label, "octree": self.octree, "mc": self.mc, "interval": [self.lo, self.hi],
                "hits": self.hits, "inside": self.inside}


@dataclass(frozen=True)
class Fractions:
    """Per-basin fractions (sorted by label) from ``samples`` uniform points."""

    basins: tuple
    samples: int
    confidence: float

    def flagged(self) -> tuple:
        """Labels whose octree fraction lies outside the Monte-Carlo interval."""
        return tuple(b.label for b in self.basins if not b.inside)

    @property
    def chance_flag(self) -> float:
        """The probability that some basin is flagged by chance alone when every octree fraction
        is exact: 1 − confidence^k for k basins (each interval misses its true value with
        probability 1 − confidence; independence assumed). Five basins at 95 %: 23 %."""
        return 1.0 - self.confidence ** len(self.basins)

    def get(self, label: int) -> BasinFraction:
        for b in self.basins:
            if b.label == label:
                return b
        raise KeyError(f"no basin with label {label}")

    def to_frame(self):
        """The basins as a ``pandas.DataFrame`` indexed by ``label``: ``octree``, ``mc``, ``lo``,
        ``hi``, ``hits``, ``inside`` (needs pandas)."""
        from ..frames import pandas

        cols = ["label", "octree", "mc", "lo", "hi", "hits", "inside"]
        return pandas().DataFrame([{c: getattr(b, c) for c in cols} for b in self.basins], columns=cols).set_index("label")

    def to_dict(self) -> dict:
        return {"samples": self.samples, "confidence": self.confidence,
                "basins": [b.to_dict() for b in self.basins], "flagged": list(self.flagged()),
                "chance_flag": self.chance_flag}


def binomial_interval(hits: int, n: int, *, confidence: float = 0.95) -> tuple[float, float]:
    """Exact (Clopper–Pearson) interval of a binomial proportion."""
    from scipy.stats import binomtest

    if n <= 0:
        raise ValueError("binomial interval needs at least one sample")
    ci = binomtest(int(hits), int(n)).proportion_ci(confidence_level=confidence, method="exact")
    return float(ci.low), float(ci.high)


def uniform_points(domain, n: int, *, seed: int = 0) -> np.ndarray:
    """``n`` uniform random points of the domain box (float64[n,3])."""
    lo, hi = (np.asarray(v, np.float64) for v in domain)
    return np.random.default_rng(seed).uniform(lo, hi, (int(n), 3))


def fractions_from_labels(octree_volumes: dict, mc_labels: np.ndarray, *, confidence: float = 0.95) -> Fractions:
    """Combine octree volume fractions (label → fraction) with Monte-Carlo labels of uniform points."""
    mc_labels = np.asarray(mc_labels)
    n = int(mc_labels.size)
    if n == 0:
        raise ValueError("no Monte-Carlo samples")
    vals, cnt = np.unique(mc_labels, return_counts=True)
    hits = {int(v): int(c) for v, c in zip(vals, cnt)}
    out = []
    for lab in sorted(set(hits) | {int(k) for k in octree_volumes}):
        h = hits.get(lab, 0)
        lo, hi = binomial_interval(h, n, confidence=confidence)
        out.append(BasinFraction(label=lab, octree=float(octree_volumes.get(lab, 0.0)), mc=h / n, lo=lo, hi=hi,
                                 hits=h))
    return Fractions(basins=tuple(out), samples=n, confidence=float(confidence))


def basin_fractions(spec, octree_volumes: dict, *, samples: int = 20000, seed: int = 0, catalog=None,
                    confidence: float = 0.95, executor=None) -> Fractions:
    """Classify ``samples`` uniform domain points (``basinviz.classify``, sharing ``catalog`` so
    labels mean the same attractors) and compare with the octree's volume fractions."""
    from ..classify import classify

    if int(samples) < 1:
        raise ValueError(f"samples must be ≥ 1, got {samples}")
    res = classify(spec, uniform_points(spec.domain, samples, seed=seed), catalog=catalog, executor=executor)
    return fractions_from_labels(octree_volumes, res.labels, confidence=confidence)
