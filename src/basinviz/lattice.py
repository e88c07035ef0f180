"""Integer lattice conventions (§3): domain box ↔ ``[0, 2^N]^3``, Morton codes, cell ids.

* A lattice point of the level-``N`` lattice has integer coordinates in ``[0, 2^N]``.
* ``FINE`` sub-units per lattice unit give exact integer vertex positions (5-bit edge
  shifts of §3.3 on the finest cells): ``fine = lattice * FINE``.
* A cell of level ``l`` has edge ``2^(N-l)`` lattice units; its id packs its level and
  the Morton code of its origin in level-``l`` cell units: ``(l << 48) | morton(o >> (N-l))``.
"""
from __future__ import annotations

import numpy as np
from numba import njit

MAX_LEVEL = 16
ROOT_LEVEL = 3
FINE = 32  # fine units per lattice unit (1/32 edge shifts, §3.3)
LEVEL_SHIFT = 48


@njit(cache=True, inline="always")
def spread3(v):
    """The low 16 bits of ``v`` spread to every third bit (one axis of a Morton code)."""
    v = v & 0xFFFF
    v = (v | (v << 16)) & 0x0000FF0000FF
    v = (v | (v << 8)) & 0x00F00F00F00F
    v = (v | (v << 4)) & 0x0C30C30C30C3
    v = (v | (v << 2)) & 0x249249249249
    return v


@njit(cache=True, inline="always")
def compact3(v):
    """Inverse of :func:`spread3`: every third bit of ``v`` gathered to the low 16 bits."""
    v = v & 0x249249249249
    v = (v | (v >> 2)) & 0x0C30C30C30C3
    v = (v | (v >> 4)) & 0x00F00F00F00F
    v = (v | (v >> 8)) & 0x0000FF0000FF
    v = (v | (v >> 16)) & 0xFFFF
    return v


@njit(cache=True)
def morton_encode(ix, iy, iz):
    """Interleave three ≤16-bit integers (x in bit 0, y bit 1, z bit 2)."""
    out = np.empty(ix.shape[0], np.int64)
    for i in range(ix.shape[0]):
        out[i] = spread3(np.int64(ix[i])) | (spread3(np.int64(iy[i])) << 1) | (spread3(np.int64(iz[i])) << 2)
    return out


@njit(cache=True)
def morton_decode(code):
    """Inverse of :func:`morton_encode`; returns an int64 array of shape (n, 3)."""
    out = np.empty((code.shape[0], 3), np.int64)
    for i in range(code.shape[0]):
        c = np.int64(code[i])
        out[i, 0] = compact3(c)
        out[i, 1] = compact3(c >> 1)
        out[i, 2] = compact3(c >> 2)
    return out


def cell_ids(levels: np.ndarray, origins: np.ndarray, *, max_level: int) -> np.ndarray:
    """Cell ids ``(level << 48) | morton(origin >> (max_level - level))`` for (n,3) lattice origins."""
    levels = np.asarray(levels, np.int64)
    o = np.asarray(origins, np.int64) >> (max_level - levels)[:, None]
    return (levels << LEVEL_SHIFT) | morton_encode(o[:, 0], o[:, 1], o[:, 2])


def cell_from_ids(ids: np.ndarray, *, max_level: int) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of :func:`cell_ids`: (levels int64[n], lattice origins int64[n,3])."""
    ids = np.asarray(ids, np.int64)
    levels = ids >> LEVEL_SHIFT
    o = morton_decode(ids & ((1 << LEVEL_SHIFT) - 1))
    return levels, o << (max_level - levels)[:, None]


def point_keys(points: np.ndarray) -> np.ndarray:
    """Pack (n,3) lattice points (each coordinate in [0, 2^16]) into one int64 key each."""
    p = np.asarray(points, np.int64)
    return (p[:, 0] << 34) | (p[:, 1] << 17) | p[:, 2]


def keys_to_points(keys: np.ndarray) -> np.ndarray:
    """Inverse of :func:`point_keys`."""
    k = np.asarray(keys, np.int64)
    m = (1 << 17) - 1
    return np.stack([(k >> 34) & m, (k >> 17) & m, k & m], axis=1)


def lattice_to_domain(points: np.ndarray, lo, hi, *, max_level: int) -> np.ndarray:
    """Map lattice coordinates (may be fractional, e.g. fine/FINE) to float64 domain coordinates."""
    lo = np.asarray(lo, np.float64)
    hi = np.asarray(hi, np.float64)
    return lo + (np.asarray(points, np.float64) / float(1 << max_level)) * (hi - lo)
