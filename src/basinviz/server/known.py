"""Store-backed label lookup: which lattice points are already classified (§3 reuse).

The refiner's own cache guarantees no point is classified twice *within* a session; this
adds reuse *across* sessions and restarts: points found in the store are answered from it,
only the misses reach the classifier, and every new batch is committed to the store.
"""
from __future__ import annotations

import numpy as np


class KnownLabels:
    """Sorted (key, label) arrays loaded from a :class:`basinviz.store.Dataset`, plus new batches."""

    def __init__(self, dataset=None, *, max_level: int):
        self.dataset = dataset
        self.max_level = max_level
        if dataset is not None:
            self.keys, self.labels = dataset.load(max_level=max_level)
        else:
            self.keys, self.labels = np.empty(0, np.int64), np.empty(0, np.int16)
        self.loaded = int(self.keys.size)
        from ..octree.cache import LabelCache

        self.new = LabelCache()  # points recorded in this session (not in the sorted arrays)
        self.count = self.loaded  # distinct points known (store + new)
        self.hits = 0
        self.misses = 0

    def lookup(self, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Labels for ``keys`` (int16, -2 where unknown) and the boolean mask of known ones."""
        keys = np.asarray(keys, np.int64)
        out = np.full(keys.shape, -2, np.int16)
        known = np.zeros(keys.shape, bool)
        if keys.size and self.keys.size:
            i = np.minimum(np.searchsorted(self.keys, keys), self.keys.size - 1)
            known = self.keys[i] == keys
            out[known] = self.labels[i[known]]
        if keys.size and len(self.new):
            got = self.new.get(keys)
            hit = ~known & (got != self.new.MISSING)
            out[hit] = got[hit]
            known |= hit
        self.hits += int(known.sum())
        self.misses += int((~known).sum())
        return out, known

    def record(self, keys: np.ndarray, labels: np.ndarray) -> None:
        """Commit a newly classified batch (one store transaction) and remember it.

        Cost proportional to the batch: new points go to a hash table (``lookup`` consults it
        after the sorted store arrays), not into a re-sorted copy of everything known."""
        keys = np.asarray(keys, np.int64)
        labels = np.asarray(labels, np.int16)
        if keys.size == 0:
            return
        if self.dataset is not None:
            self.dataset.add(keys, labels, max_level=self.max_level)
        self.count += self.new.put(keys, labels)

    def classify_through(self, keys: np.ndarray, classify_missing) -> np.ndarray:
        """Labels of ``keys``: from the store where known, else ``classify_missing(keys_missing)``."""
        labels, known = self.lookup(keys)
        if not known.all():
            miss = np.asarray(keys, np.int64)[~known]
            new = np.asarray(classify_missing(miss), np.int16)
            labels[~known] = new
            self.record(miss, new)
        return labels
