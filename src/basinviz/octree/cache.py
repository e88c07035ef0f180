"""Open-addressing hash tables in numpy + numba (§3: "the classifications … have to be stored for
reuse"). Keys are non-negative int64 (``lattice.point_keys`` or cell ids); ``-1`` marks a free
slot. Linear probing, load factor ≤ 0.6, capacity a power of two. No deletion is ever needed: the
corner set only grows, and a subdivided leaf's cell id stays as an internal node.

Memory: 8 bytes key + value bytes per slot, ≤ 1/0.6 … 2/0.6 slots per entry (≈ 17–34 bytes per
classified lattice point for int16 labels).
"""
from __future__ import annotations

import numpy as np
from numba import njit

FREE = -1
MISSING = -32768  # label returned for a point that is not in a LabelCache
_MAX_LOAD = 0.6
_GOLD = np.uint64(0x9E3779B97F4A7C15)


@njit(cache=True, inline="always")
def _slot(key, mask):
    h = np.uint64(key) * np.uint64(0x9E3779B97F4A7C15)
    return np.int64((h >> np.uint64(29)) ^ h) & mask


@njit(cache=True)
def hash_get(keys_arr, vals_arr, key, missing):
    """Value stored for ``key`` or ``missing``."""
    mask = keys_arr.shape[0] - 1
    i = _slot(key, mask)
    while True:
        k = keys_arr[i]
        if k == key:
            return vals_arr[i]
        if k == -1:
            return missing
        i = (i + 1) & mask


@njit(cache=True)
def hash_get_many(keys_arr, vals_arr, keys, missing):
    out = np.empty(keys.shape[0], vals_arr.dtype)
    for j in range(keys.shape[0]):
        out[j] = hash_get(keys_arr, vals_arr, keys[j], missing)
    return out


@njit(cache=True)
def hash_put(keys_arr, vals_arr, key, val):
    """Insert or overwrite; returns 1 if the key is new. Caller guarantees free capacity."""
    mask = keys_arr.shape[0] - 1
    i = _slot(key, mask)
    while True:
        k = keys_arr[i]
        if k == key:
            vals_arr[i] = val
            return 0
        if k == -1:
            keys_arr[i] = key
            vals_arr[i] = val
            return 1
        i = (i + 1) & mask


@njit(cache=True)
def hash_put_many(keys_arr, vals_arr, keys, vals):
    n = 0
    for j in range(keys.shape[0]):
        n += hash_put(keys_arr, vals_arr, keys[j], vals[j])
    return n


class HashTable:
    """int64 → ``dtype`` hash table (numpy storage, numba kernels)."""

    def __init__(self, dtype, missing, capacity: int = 1024):
        cap = 1 << max(4, int(np.ceil(np.log2(max(16, capacity)))))
        self.dtype = np.dtype(dtype)
        self.missing = self.dtype.type(missing)
        self.keys_arr = np.full(cap, FREE, np.int64)
        self.vals_arr = np.zeros(cap, self.dtype)
        self.count = 0

    def __len__(self) -> int:
        return self.count

    @property
    def nbytes(self) -> int:
        return self.keys_arr.nbytes + self.vals_arr.nbytes

    def reserve(self, extra: int) -> None:
        need = self.count + int(extra)
        cap = self.keys_arr.shape[0]
        if need <= _MAX_LOAD * cap:
            return
        while need > _MAX_LOAD * cap:
            cap *= 2
        m = self.keys_arr != FREE  # rehash in slot order (no sort: the order does not matter)
        k, v = self.keys_arr[m], self.vals_arr[m]
        self.keys_arr = np.full(cap, FREE, np.int64)
        self.vals_arr = np.zeros(cap, self.dtype)
        self.count = int(hash_put_many(self.keys_arr, self.vals_arr, k, v))

    def put(self, keys, vals) -> int:
        keys = np.ascontiguousarray(keys, np.int64)
        vals = np.ascontiguousarray(np.broadcast_to(np.asarray(vals, self.dtype), keys.shape))
        self.reserve(keys.shape[0])
        n = int(hash_put_many(self.keys_arr, self.vals_arr, keys, vals))
        self.count += n
        return n

    def get(self, keys) -> np.ndarray:
        keys = np.ascontiguousarray(keys, np.int64)
        return hash_get_many(self.keys_arr, self.vals_arr, keys.ravel(), self.missing).reshape(keys.shape)

    def contains(self, keys) -> np.ndarray:
        return self.get(keys) != self.missing

    def items(self) -> tuple[np.ndarray, np.ndarray]:
        """(keys, values) sorted by key."""
        m = self.keys_arr != FREE
        k = self.keys_arr[m]
        o = np.argsort(k, kind="stable")
        return k[o], self.vals_arr[m][o]


class LabelCache(HashTable):
    """Lattice point key → int16 label. ``get`` returns :data:`MISSING` for unknown points."""

    MISSING = MISSING

    def __init__(self, capacity: int = 1024):
        super().__init__(np.int16, MISSING, capacity)

    @classmethod
    def from_items(cls, keys, labels) -> "LabelCache":
        c = cls(capacity=int(len(keys) / _MAX_LOAD) + 16)
        c.put(keys, labels)
        return c
