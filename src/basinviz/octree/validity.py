"""Consistency criteria of §3.1.2 as functions of a leaf's boundary samples.

A leaf's boundary is sampled on its 3×3×3 half-step grid (corners, edge midpoints, face centres;
absent points are :data:`~basinviz.octree.cache.MISSING`). Per face (axis ``a``, side ``s``; in-face
axes ``b < c``) the samples form a 3×3 grid ``F[i, j]`` at ``b = i/2, c = j/2`` of the edge.
Terms (paper, Fig. 3): *border edges* are the 4 edges of the face (each split by its midpoint when
sampled); *inner edges* join the face centre to the 4 edge midpoints; *sub faces* are the 4
quarters around the centre. An *intersection* is a pair of adjacent samples with different labels.

* :func:`mc_valid` — "valid for Marching Cubes triangulation": no face has an intersection on an
  inner edge, and each border edge holds at most one intersection.
* :func:`adaptive_valid` — "valid for adaptive triangulation": at most 4 of 6 faces are
  intersected, every inner or border edge holds at most one intersection, every face has 2 or 0
  intersections on its border edges, every sub face has 2 or 0 intersections.

The refiner additionally subdivides an MC-valid transition leaf whose face with a centre sample is
ambiguous (4 border intersections) — stricter than the paper, so both sides of a face always see
an unambiguous contour.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .cache import hash_get

M = -32768


@njit(cache=True)
def face_grids_from_cube(g, out):
    """Fill ``out int16[6,3,3]`` from a half-grid sample cube ``g int16[3,3,3]`` (index [x,y,z])."""
    for f in range(6):
        a = f // 2
        side = 2 * (f % 2)
        for i in range(3):
            for j in range(3):
                if a == 0:
                    out[f, i, j] = g[side, i, j]
                elif a == 1:
                    out[f, i, j] = g[i, side, j]
                else:
                    out[f, i, j] = g[i, j, side]


@njit(cache=True, inline="always")
def _diff(p, q):
    if p == M or q == M:
        return 0
    return 1 if p != q else 0


@njit(cache=True)
def _edge_x(F, i0, j0, i1, j1, i2, j2):
    """Intersections along a border edge with samples at three grid points (middle may be absent)."""
    a = F[i0, j0]
    m = F[i1, j1]
    b = F[i2, j2]
    if m == M:
        return 1 if a != b else 0
    return _diff(a, m) + _diff(m, b)


@njit(cache=True)
def _border(F, k):
    if k == 0:
        return _edge_x(F, 0, 0, 1, 0, 2, 0)
    if k == 1:
        return _edge_x(F, 0, 2, 1, 2, 2, 2)
    if k == 2:
        return _edge_x(F, 0, 0, 0, 1, 0, 2)
    return _edge_x(F, 2, 0, 2, 1, 2, 2)


@njit(cache=True)
def _inner(F):
    c = F[1, 1]
    if c == M:
        return 0, 0
    n = 0
    mx = 0
    for (i, j) in ((1, 0), (1, 2), (0, 1), (2, 1)):
        d = _diff(c, F[i, j])
        n += d
        mx = max(mx, d)
    return n, mx


@njit(cache=True)
def _subface(F, i0, j0):
    return (_diff(F[i0, j0], F[i0 + 1, j0]) + _diff(F[i0 + 1, j0], F[i0 + 1, j0 + 1])
            + _diff(F[i0 + 1, j0 + 1], F[i0, j0 + 1]) + _diff(F[i0, j0 + 1], F[i0, j0]))


@njit(cache=True)
def mc_valid_faces(faces):
    for f in range(6):
        F = faces[f]
        n_in, _ = _inner(F)
        if n_in > 0:
            return False
        for k in range(4):
            if _border(F, k) > 1:
                return False
    return True


@njit(cache=True)
def adaptive_valid_faces(faces):
    n_int = 0
    for f in range(6):
        F = faces[f]
        nb = 0
        for k in range(4):
            e = _border(F, k)
            if e > 1:
                return False
            nb += e
        if nb != 0 and nb != 2:
            return False
        n_in, _ = _inner(F)
        if F[1, 1] != M:
            for i0 in range(2):
                for j0 in range(2):
                    s = _subface(F, i0, j0)
                    if s != 0 and s != 2:
                        return False
        if nb + n_in > 0:
            n_int += 1
    return n_int <= 4


@njit(cache=True)
def ambiguous_centre_face(faces):
    """True if a face with a centre sample has 4 intersections on its border edges."""
    for f in range(6):
        F = faces[f]
        if F[1, 1] == M:
            continue
        nb = 0
        for k in range(4):
            nb += _border(F, k)
        if nb == 4:
            return True
    return False


def _as_faces(faces):
    faces = np.ascontiguousarray(faces, np.int16)
    if faces.shape[-3:] != (6, 3, 3):
        raise ValueError(f"face samples must have shape (..., 6, 3, 3), got {faces.shape}")
    return faces


def mc_valid(faces) -> np.ndarray | bool:
    """§3.1.2 Marching-Cubes validity of ``int16[..., 6, 3, 3]`` face sample grids."""
    f = _as_faces(faces)
    flat = f.reshape(-1, 6, 3, 3)
    out = np.array([mc_valid_faces(x) for x in flat], bool).reshape(f.shape[:-3])
    return bool(out) if out.ndim == 0 else out


def adaptive_valid(faces) -> np.ndarray | bool:
    """§3.1.2 adaptive-triangulation validity of ``int16[..., 6, 3, 3]`` face sample grids."""
    f = _as_faces(faces)
    flat = f.reshape(-1, 6, 3, 3)
    out = np.array([adaptive_valid_faces(x) for x in flat], bool).reshape(f.shape[:-3])
    return bool(out) if out.ndim == 0 else out


@njit(cache=True)
def _face_samples_kernel(org, lev, N, ck, cv, out):
    g = np.empty((3, 3, 3), np.int16)
    for n in range(org.shape[0]):
        s = np.int64(1) << (N - lev[n])
        for a in range(3):
            for b in range(3):
                for c in range(3):
                    if s == 1 and (a == 1 or b == 1 or c == 1):
                        g[a, b, c] = M
                        continue
                    h = s // 2 if s > 1 else 0
                    x = org[n, 0] + a * h
                    y = org[n, 1] + b * h
                    z = org[n, 2] + c * h
                    if s == 1:
                        x = org[n, 0] + a // 2
                        y = org[n, 1] + b // 2
                        z = org[n, 2] + c // 2
                    key = (np.int64(x) << 34) | (np.int64(y) << 17) | np.int64(z)
                    g[a, b, c] = hash_get(ck, cv, key, np.int16(M))
        face_grids_from_cube(g, out[n])


def face_samples(leaves, cache, max_level: int) -> np.ndarray:
    """Per-face 3×3 boundary sample grids ``int16[M,6,3,3]`` of a :class:`Leaves` batch."""
    out = np.empty((len(leaves.level), 6, 3, 3), np.int16)
    _face_samples_kernel(np.ascontiguousarray(leaves.origin, np.int64),
                         np.ascontiguousarray(leaves.level, np.int64), int(max_level),
                         cache.keys_arr, cache.vals_arr, out)
    return out
