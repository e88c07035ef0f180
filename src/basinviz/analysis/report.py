"""``analyze``: every measure of one octree model, with intervals, as one dataclass."""
from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from .dimension import (Dimension, box_counting_dimension, default_eps, exponent_fit, region_box, scaling_pairs,
                        uncertain_hits)
from .entropy import BasinEntropy, basin_entropy, entropy_level
from .fractions import Fractions, basin_fractions
from .leafset import LeafSet
from .wada import wada_test


@dataclass(frozen=True)
class AnalysisReport:
    """Fractions, boundary dimensions (overall and per basin pair, both estimators), basin
    entropy (overall and per basin pair) and the Wada triples of one model; ``notes`` name measures that could not be made.
    ``region``: the box (domain coordinates, rounded to whole boxes) the dimensions were
    measured in, or None for the whole domain."""

    system: str
    params: dict
    max_level: int
    attractors: tuple
    fractions: Fractions
    dimensions: tuple
    entropy: BasinEntropy
    wada: tuple
    notes: tuple = field(default=())
    region: tuple | None = None

    def dimension(self, method: str, pair=None) -> Dimension | None:
        for d in self.dimensions:
            if d.method == method and d.pair == (tuple(pair) if pair else None):
                return d
        return None

    def to_dict(self) -> dict:
        est = {}
        for d in self.dimensions:
            key = "all" if d.pair is None else f"{d.pair[0]},{d.pair[1]}"
            est.setdefault(d.method, {})[key] = d.to_dict()
        box, unc = self.dimension("box counting"), self.dimension("uncertainty exponent")
        return {"system": self.system, "params": self.params, "max_level": self.max_level,
                "attractors": list(self.attractors), "fractions": self.fractions.to_dict(),
                "dimension": est, "region": [list(c) for c in self.region] if self.region else None,
                "dimension_agree": bool(box.agrees(unc)) if box and unc else None,
                "entropy": self.entropy.to_dict(), "wada": [w.to_dict() for w in self.wada],
                "notes": list(self.notes)}


def region_bounds(leaves: LeafSet, region, level: int) -> tuple:
    """``region`` rounded inward to whole boxes of ``level`` (:func:`~.dimension.region_box`), in
    domain coordinates."""
    a, b = region_box(leaves, region, level)
    lo, hi = (np.asarray(v, np.float64) for v in leaves.domain)
    scale = (hi - lo) / float(1 << leaves.max_level)
    return tuple(float(v) for v in lo + a * scale), tuple(float(v) for v in lo + b * scale)


def analyze(refiner, *, samples: int = 20000, pairs: int = 20000, seed: int = 0, eps_rel=None,
            box_level: int | None = None, min_share: float = 0.005, region=None, min_level: int = 3,
            executor=None) -> AnalysisReport:
    """All measures of a finished ``Refiner`` model (refined with ``curvature=0`` for box
    counting, at least inside ``region``). Basin pairs and triples are those of basins with more
    than ``min_share`` of the volume. ``region`` (two corners in domain coordinates) measures the
    boundary dimension in that box only: rounded inward to whole boxes of ``min_level``, box
    counting counts the boxes inside it and the uncertainty pairs are drawn in it (ε relative to
    its edge); fractions, entropy and Wada stay over the whole domain."""
    leaves = LeafSet.from_refiner(refiner)
    box = None if region is None else region_bounds(leaves, region, min_level)
    box_level = entropy_level(leaves, box_level)  # first: bad options fail before any classification
    spec = refiner.spec
    cat = refiner.catalog
    notes = []
    fr = basin_fractions(spec, leaves.volumes, samples=samples, seed=seed, catalog=cat, executor=executor)
    big = [b.label for b in fr.basins if b.label != -2 and max(b.octree, b.mc) > min_share]
    dims = []
    eps = default_eps() if eps_rel is None else np.asarray(eps_rel, np.float64)
    eps, labels, _ = scaling_pairs(spec, eps, pairs=pairs, seed=seed + 1, catalog=cat, executor=executor, box=box)
    for pair in [None] + list(combinations(big, 2)):
        for name, make in (("box counting", lambda: box_counting_dimension(leaves, pair, min_level=min_level,
                                                                           region=box)),
                           ("uncertainty exponent", lambda: exponent_fit(eps, uncertain_hits(labels, pair), pairs,
                                                                         pair=pair))):
            try:
                dims.append(make())
            except ValueError as e:
                if pair is None:
                    notes.append(f"{name}: {e}")
    ent = basin_entropy(leaves, box_level=box_level, pairs=combinations(big, 2))
    wada = wada_test(leaves, labels=big) if len(big) >= 3 else ()
    attractors = tuple({"id": a.id, "kind": a.kind, "period": a.period, "point": a.points[0].tolist(),
                        "color": a.color} for a in (cat.attractors if cat is not None else ()))
    return AnalysisReport(system=spec.name, params=dict(spec.values), max_level=leaves.max_level,
                          attractors=attractors, fractions=fr, dimensions=tuple(dims), entropy=ent, wada=wada,
                          notes=tuple(notes), region=box)
