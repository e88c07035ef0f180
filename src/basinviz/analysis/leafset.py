"""The octree leaves the analysis reads: numpy arrays taken once from a ``Refiner``'s forest."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LeafSet:
    """All live leaves of one octree over the lattice ``[0, 2^max_level]³`` (§3).

    ``origin int64[M,3]`` lattice origins, ``level int64[M]``, ``kind uint8[M]`` (0 simple,
    1 binary, 2 general), ``labels int16[M,8]`` corner labels; ``domain`` the box the lattice
    maps to. ``volumes`` is the forest's lattice volume fraction per label (each leaf's
    volume shared by its 8 corners)."""

    origin: np.ndarray
    level: np.ndarray
    kind: np.ndarray
    labels: np.ndarray
    max_level: int
    domain: tuple
    volumes: dict

    def __len__(self) -> int:
        return int(self.level.shape[0])

    @classmethod
    def from_refiner(cls, refiner) -> "LeafSet":
        """Read the live leaves of ``refiner.forest`` (public face only)."""
        if not refiner.initialized:
            raise ValueError("the octree is empty: run the refiner first")
        f = refiner.forest
        lv = f.leaves(f.live())
        return cls(origin=lv.origin, level=lv.level, kind=lv.kind, labels=lv.labels,
                   max_level=int(refiner.max_level), domain=tuple(map(tuple, refiner.spec.domain)),
                   volumes=f.label_volumes())

    def present(self) -> np.ndarray:
        """Sorted labels that occur at some leaf corner."""
        return np.unique(self.labels)

    def edge(self) -> np.ndarray:
        """Edge length of each leaf in lattice units."""
        return np.int64(1) << (self.max_level - self.level)

    def has(self, label: int) -> np.ndarray:
        """bool[M]: the leaf has a corner with ``label``."""
        return (self.labels == label).any(axis=1)
