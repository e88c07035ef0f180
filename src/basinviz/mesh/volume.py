"""Uniform-lattice surface extraction kernels (§2.1, §2.2, §2.3): the fast path of ``extract``.

Passes, each parallel over x-slabs (numba ``prange``):

1. :func:`edge_bits` — per lattice point, 3 bits "the edge to +x / +y / +z changes label";
   counts vertices per slab.
2. :func:`number_vertices` — one vertex per intersected lattice edge, numbered in
   (x, y, z, axis) order; ``vbase[p]`` is the id of the first vertex at point ``p`` (edge-indexed
   welding: the vertex of edge ``(p, a)`` is ``vbase[p] + popcount(bits[p] & ((1<<a)-1))``).
3. :func:`count_cells` / :func:`emit_cells` — count pass + emit pass over the cells. Cells whose
   8 labels agree are skipped at once (most cells); binary cells index the table directly;
   general cells go through the cell kernel of :mod:`basinviz.mesh.cells`.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .cells import MAX_CELL_TRIS, _cell_tris

POPC = np.array([bin(i).count("1") for i in range(8)], np.int64)


@njit(cache=True, parallel=True)
def edge_bits(lab):
    X, Y, Z = lab.shape
    bits = np.zeros((X, Y, Z), np.uint8)
    counts = np.zeros(X, np.int64)
    for x in prange(X):
        c = 0
        for y in range(Y):
            for z in range(Z):
                v = lab[x, y, z]
                b = 0
                if x + 1 < X and lab[x + 1, y, z] != v:
                    b |= 1
                if y + 1 < Y and lab[x, y + 1, z] != v:
                    b |= 2
                if z + 1 < Z and lab[x, y, z + 1] != v:
                    b |= 4
                if b:
                    bits[x, y, z] = b
                    c += (b & 1) + ((b >> 1) & 1) + (b >> 2)
        counts[x] = c
    return bits, counts


@njit(cache=True, parallel=True)
def number_vertices(bits, plane_base, nv):
    X, Y, Z = bits.shape
    vbase = np.empty((X, Y, Z), np.int32)
    vpt = np.empty((nv, 3), np.int32)
    vax = np.empty(nv, np.int8)
    for x in prange(X):
        k = plane_base[x]
        for y in range(Y):
            for z in range(Z):
                b = bits[x, y, z]
                vbase[x, y, z] = k
                if b:
                    for a in range(3):
                        if (b >> a) & 1:
                            vpt[k, 0] = x
                            vpt[k, 1] = y
                            vpt[k, 2] = z
                            vax[k] = a
                            k += 1
    return vbase, vpt, vax


@njit(cache=True, inline="always")
def _gather(lab, x, y, z, l8):
    l8[0] = lab[x, y, z]
    l8[1] = lab[x + 1, y, z]
    l8[2] = lab[x, y + 1, z]
    l8[3] = lab[x + 1, y + 1, z]
    l8[4] = lab[x, y, z + 1]
    l8[5] = lab[x + 1, y, z + 1]
    l8[6] = lab[x, y + 1, z + 1]
    l8[7] = lab[x + 1, y + 1, z + 1]


@njit(cache=True, inline="always")
def _binary_case(l8):
    """(case, a, b) for a binary cell (a < b), or (-1, 0, 0) when the cell has ≥ 3 labels."""
    a = l8[0]
    b = a
    for i in range(1, 8):
        v = l8[i]
        if v != a:
            if b == a:
                b = v
            elif v != b:
                return -1, a, b
    if b < a:
        a, b = b, a
    case = 0
    for i in range(8):
        if l8[i] == a:
            case |= 1 << i
    return case, a, b


@njit(cache=True, parallel=True)
def count_cells(lab, face_corners, tri_count, tri_edges):
    X, Y, Z = lab.shape
    counts = np.zeros(X - 1, np.int64)
    for x in prange(X - 1):
        l8 = np.empty(8, np.int16)
        e = np.empty((MAX_CELL_TRIS, 3), np.int8)
        bk = np.empty(MAX_CELL_TRIS, np.int16)
        fr = np.empty(MAX_CELL_TRIS, np.int16)
        kd = np.empty(MAX_CELL_TRIS, np.uint8)
        c = 0
        for y in range(Y - 1):
            for z in range(Z - 1):
                v = lab[x, y, z]
                if (lab[x + 1, y, z] == v and lab[x, y + 1, z] == v and lab[x + 1, y + 1, z] == v
                        and lab[x, y, z + 1] == v and lab[x + 1, y, z + 1] == v
                        and lab[x, y + 1, z + 1] == v and lab[x + 1, y + 1, z + 1] == v):
                    continue
                _gather(lab, x, y, z, l8)
                case, a, b = _binary_case(l8)
                if case >= 0:
                    c += tri_count[case * 64 + 63]
                else:
                    c += _cell_tris(l8, face_corners, tri_count, tri_edges, e, bk, fr, kd)
        counts[x] = c
    return counts


@njit(cache=True, inline="always")
def _vid(vbase, bits, x, y, z, a):
    b = bits[x, y, z]
    return vbase[x, y, z] + (b & ((1 << a) - 1) & 1) + ((b & ((1 << a) - 1)) >> 1)


@njit(cache=True, parallel=True)
def emit_cells(lab, bits, vbase, slab_base, face_corners, tri_count, tri_edges, edge_corners, edge_axis, corner_off,
               faces, back, front, kind):
    X, Y, Z = lab.shape
    for x in prange(X - 1):
        l8 = np.empty(8, np.int16)
        vid = np.empty(12, np.int64)
        e = np.empty((MAX_CELL_TRIS, 3), np.int8)
        bk = np.empty(MAX_CELL_TRIS, np.int16)
        fr = np.empty(MAX_CELL_TRIS, np.int16)
        kd = np.empty(MAX_CELL_TRIS, np.uint8)
        o = slab_base[x]
        for y in range(Y - 1):
            for z in range(Z - 1):
                v = lab[x, y, z]
                if (lab[x + 1, y, z] == v and lab[x, y + 1, z] == v and lab[x + 1, y + 1, z] == v
                        and lab[x, y, z + 1] == v and lab[x + 1, y, z + 1] == v
                        and lab[x, y + 1, z + 1] == v and lab[x + 1, y + 1, z + 1] == v):
                    continue
                _gather(lab, x, y, z, l8)
                for ed in range(12):
                    sc = edge_corners[ed, 0]
                    vid[ed] = _vid(vbase, bits, x + corner_off[sc, 0], y + corner_off[sc, 1],
                                   z + corner_off[sc, 2], edge_axis[ed])
                case, a, b = _binary_case(l8)
                if case >= 0:
                    idx = case * 64 + 63
                    for t in range(tri_count[idx]):
                        faces[o, 0] = vid[tri_edges[idx, t, 0]]
                        faces[o, 1] = vid[tri_edges[idx, t, 1]]
                        faces[o, 2] = vid[tri_edges[idx, t, 2]]
                        back[o] = a
                        front[o] = b
                        kind[o] = 0
                        o += 1
                else:
                    n = _cell_tris(l8, face_corners, tri_count, tri_edges, e, bk, fr, kd)
                    for t in range(n):
                        faces[o, 0] = vid[e[t, 0]]
                        faces[o, 1] = vid[e[t, 1]]
                        faces[o, 2] = vid[e[t, 2]]
                        back[o] = bk[t]
                        front[o] = fr[t]
                        kind[o] = kd[t]
                        o += 1


@njit(cache=True, parallel=True)
def smoothing_counts(bits, vpt, vax):
    """Signed count per vertex (§2.3): intersected edges orthogonal to the vertex's edge at its
    far end (+) minus those at its near end (−), over the 4 cells around the edge (8 edges)."""
    X, Y, Z = bits.shape
    nv = vpt.shape[0]
    out = np.zeros(nv, np.int8)
    dims = np.array([X, Y, Z])
    for i in prange(nv):
        a = vax[i]
        p = np.empty(3, np.int64)
        for end in range(2):
            p[0] = vpt[i, 0]
            p[1] = vpt[i, 1]
            p[2] = vpt[i, 2]
            p[a] += end
            cnt = 0
            for o in range(3):
                if o == a:
                    continue
                if p[o] + 1 < dims[o] and (bits[p[0], p[1], p[2]] >> o) & 1:
                    cnt += 1
                if p[o] > 0:
                    p[o] -= 1
                    if (bits[p[0], p[1], p[2]] >> o) & 1:
                        cnt += 1
                    p[o] += 1
            out[i] += cnt if end == 1 else -cnt
    return out
