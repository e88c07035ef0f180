"""Uniform-lattice surface extraction kernels (§2.1, §2.2, §2.3): the fast path of ``extract``.

Passes, each parallel over x-slabs (numba ``prange``):

1. :func:`edge_bits` — per lattice point, 3 bits "the edge to +x / +y / +z changes label";
   counts vertices per slab.
   Vertices (one per intersected lattice edge) are numbered in (x, y, z, axis) order from
   per-row bases: edge-indexed welding, no hashing, no dense index array.
2. :func:`vertex_list` — lattice point and axis of each vertex.
3. :func:`count_cells` / :func:`emit_cells` — count pass + emit pass over the cells. Cells whose
   12 edges are all unintersected are skipped at once by a branch-free row scan of the edge
   bits (most cells); binary cells index the table directly;
   general cells go through the cell kernel of :mod:`basinviz.mesh.cells`.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from .cells import MAX_CELL_TRIS, cell_tris

POPC = np.array([bin(i).count("1") for i in range(8)], np.int64)


@njit(cache=True, parallel=True)
def _bits_pass(lab):
    """Edge bits per point, vertices per z-row, and ``rank8[x, y, j]`` (vertices in the row
    before point ``8j``) — one parallel pass."""
    X, Y, Z = lab.shape
    NB = (Z + 7) // 8
    bits = np.empty((X, Y, Z), np.uint8)
    counts = np.empty((X, Y), np.int64)
    rank8 = np.empty((X, Y, NB), np.uint16)
    for x in prange(X):
        for y in range(Y):
            row = lab[x, y]
            brow = bits[x, y]
            if x + 1 < X and y + 1 < Y:
                rx = lab[x + 1, y]
                ry = lab[x, y + 1]
                for z in range(Z - 1):  # branch-free, vectorised
                    v = row[z]
                    brow[z] = np.uint8(rx[z] != v) | (np.uint8(ry[z] != v) << 1) | (np.uint8(row[z + 1] != v) << 2)
                v = row[Z - 1]
                brow[Z - 1] = np.uint8(rx[Z - 1] != v) | (np.uint8(ry[Z - 1] != v) << 1)
            else:
                for z in range(Z):
                    v = row[z]
                    b = 0
                    if x + 1 < X and lab[x + 1, y, z] != v:
                        b |= 1
                    if y + 1 < Y and lab[x, y + 1, z] != v:
                        b |= 2
                    if z + 1 < Z and row[z + 1] != v:
                        b |= 4
                    brow[z] = b
            rrow = rank8[x, y]
            k = 0
            for j in range(NB - 1):
                rrow[j] = k
                z0 = 8 * j
                t = np.int64(0)
                for z in range(z0, z0 + 8):  # fixed trip count: unrolled
                    b = brow[z]
                    t += (b & 1) + ((b >> 1) & 1) + (b >> 2)
                k += t
            rrow[NB - 1] = k
            for z in range(8 * (NB - 1), Z):
                b = brow[z]
                k += (b & 1) + ((b >> 1) & 1) + (b >> 2)
            counts[x, y] = k
    return bits, counts, rank8


def edge_bits(lab):
    """Edge bits per point plus the vertex numbering ``(rowbase int64[X,Y], rank8 uint16[X,Y,Z/8])``.

    No 4-byte index per point is stored (its page faults alone cost more than the whole
    extraction): the vertex of edge ``(p, a)`` is ``rowbase[x,y] + rank8[x,y,z>>3]`` plus the
    popcount of the row's bits from ``z & ~7`` to ``z`` plus ``popcount(bits[p] & ((1<<a)-1))``.
    """
    if lab.shape[2] > 21845:
        raise ValueError("z extent too large for the 16-bit row ranks")
    bits, counts, rank8 = _bits_pass(lab)
    rowbase = np.zeros(counts.size + 1, np.int64)
    np.cumsum(counts.ravel(), out=rowbase[1:])
    return bits, (rowbase[:-1].reshape(counts.shape), rank8), int(rowbase[-1])


@njit(cache=True, inline="always")
def _point_base(bits, rowbase, rank8, x, y, z):
    """Id of the first vertex at lattice point (x, y, z)."""
    brow = bits[x, y]
    k = rowbase[x, y] + rank8[x, y, z >> 3]
    for zz in range(z & ~7, z):
        b = brow[zz]
        k += (b & 1) + ((b >> 1) & 1) + (b >> 2)
    return k


@njit(cache=True)
def _edge_vids(bits, rowbase, rank8, q, ax):
    n = q.shape[0]
    out = np.empty(n, np.int64)
    for i in range(n):
        x, y, z = q[i, 0], q[i, 1], q[i, 2]
        m = bits[x, y, z] & ((1 << ax[i]) - 1)
        out[i] = _point_base(bits, rowbase, rank8, x, y, z) + (m & 1) + (m >> 1)
    return out


def edge_vids(bits, numbering, q, ax):
    """Vertex ids of lattice edges (start points ``q int64[n,3]``, axes ``ax``)."""
    rowbase, rank8 = numbering
    return _edge_vids(bits, rowbase, rank8, q, ax)


def vertex_list(bits, numbering, nv):
    """Lattice point and axis of every vertex, in numbering order (x, y, z, axis)."""
    return _vertex_list(bits, numbering[0], nv)


@njit(cache=True)
def _vertex_list(bits, rowbase, nv):
    """Lattice point and axis of every vertex, in numbering order (x, y, z, axis)."""
    X, Y, Z = bits.shape
    vpt = np.empty((nv, 3), np.int32)
    vax = np.empty(nv, np.int8)
    for x in range(X):  # serial: cheap, and a parallel region costs a wake-up on a loaded machine
        for y in range(Y):
            k = rowbase[x, y]
            brow = bits[x, y]
            for z in range(Z):
                b = brow[z]
                if b:
                    for a in range(3):
                        if (b >> a) & 1:
                            vpt[k, 0] = x
                            vpt[k, 1] = y
                            vpt[k, 2] = z
                            vax[k] = a
                            k += 1
    return vpt, vax


@njit(cache=True, inline="always")
def _mixed_row(bits, x, y, flags):
    """flags[z] != 0 iff cell (x, y, z) has an intersected edge (branch-free, vectorisable)."""
    b00 = bits[x, y]
    b10 = bits[x + 1, y]
    b01 = bits[x, y + 1]
    b11 = bits[x + 1, y + 1]
    any_ = np.uint8(0)
    for z in range(flags.shape[0]):
        m = (b00[z] | (b10[z] & 6) | (b01[z] & 5) | (b00[z + 1] & 3) | (b11[z] & 4) | (b10[z + 1] & 2)
             | (b01[z + 1] & 1))
        flags[z] = m
        any_ |= m
    return any_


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
def count_cells(lab, bits, face_corners, tri_count, tri_edges, skip_general):
    X, Y, Z = lab.shape
    counts = np.zeros(X - 1, np.int64)
    for x in prange(X - 1):
        l8 = np.empty(8, np.int16)
        flags = np.empty(Z - 1, np.uint8)
        e = np.empty((MAX_CELL_TRIS, 3), np.int8)
        bk = np.empty(MAX_CELL_TRIS, np.int16)
        fr = np.empty(MAX_CELL_TRIS, np.int16)
        kd = np.empty(MAX_CELL_TRIS, np.uint8)
        c = 0
        for y in range(Y - 1):
            if _mixed_row(bits, x, y, flags) == 0:
                continue
            for z in range(Z - 1):
                if flags[z] == 0:
                    continue
                _gather(lab, x, y, z, l8)
                case, a, b = _binary_case(l8)
                if case >= 0:
                    c += tri_count[case * 64 + 63]
                elif not skip_general:
                    c += cell_tris(l8, face_corners, tri_count, tri_edges, e, bk, fr, kd)
        counts[x] = c
    return counts


@njit(cache=True, inline="always")
def _popc(b):
    return (b & 1) + ((b >> 1) & 1) + (b >> 2)


def emit_cells(lab, bits, numbering, *args):
    return _emit_cells(lab, bits, numbering[0], numbering[1], *args)


@njit(cache=True, parallel=True)
def _emit_cells(lab, bits, rowbase, rank8, slab_base, face_corners, tri_count, tri_edges, edge_corners, edge_axis,
                corner_off, faces, back, front, kind, skip_general):
    X, Y, Z = lab.shape
    for x in prange(X - 1):
        l8 = np.empty(8, np.int16)
        flags = np.empty(Z - 1, np.uint8)
        vid = np.empty(12, np.int64)
        e = np.empty((MAX_CELL_TRIS, 3), np.int8)
        bk = np.empty(MAX_CELL_TRIS, np.int16)
        fr = np.empty(MAX_CELL_TRIS, np.int16)
        kd = np.empty(MAX_CELL_TRIS, np.uint8)
        base = np.empty(8, np.int64)  # id of the first vertex at each corner point
        o = slab_base[x]
        for y in range(Y - 1):
            if _mixed_row(bits, x, y, flags) == 0:
                continue
            for z in range(Z - 1):
                if flags[z] == 0:
                    continue
                _gather(lab, x, y, z, l8)
                for r in range(4):  # first vertex ids at the 8 corners (4 point rows, z and z+1)
                    px, py = x + (r & 1), y + (r >> 1)
                    c = _point_base(bits, rowbase, rank8, px, py, z)
                    base[r] = c
                    base[r + 4] = c + _popc(bits[px, py, z])
                for ed in range(12):
                    sc = edge_corners[ed, 0]
                    dx, dy, dz = corner_off[sc, 0], corner_off[sc, 1], corner_off[sc, 2]
                    m = bits[x + dx, y + dy, z + dz] & ((1 << edge_axis[ed]) - 1)
                    vid[ed] = base[dx + 2 * dy + 4 * dz] + (m & 1) + (m >> 1)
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
                elif not skip_general:
                    n = cell_tris(l8, face_corners, tri_count, tri_edges, e, bk, fr, kd)
                    for t in range(n):
                        faces[o, 0] = vid[e[t, 0]]
                        faces[o, 1] = vid[e[t, 1]]
                        faces[o, 2] = vid[e[t, 2]]
                        back[o] = bk[t]
                        front[o] = fr[t]
                        kind[o] = kd[t]
                        o += 1


@njit(cache=True)
def smoothing_counts(bits, vpt, vax):
    """Signed count per vertex (§2.3): intersected edges orthogonal to the vertex's edge at its
    far end (+) minus those at its near end (−), over the 4 cells around the edge (8 edges)."""
    X, Y, Z = bits.shape
    nv = vpt.shape[0]
    out = np.zeros(nv, np.int8)
    dims = np.array([X, Y, Z])
    for i in range(nv):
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


@njit(cache=True)
def general_cells(lab, bits):
    """Origins (int64[G,3]) and corner labels (int16[G,8]) of the cells with >= 3 labels."""
    X, Y, Z = lab.shape
    n = 0
    cap = 1024
    out = np.empty((cap, 3), np.int64)
    labs = np.empty((cap, 8), np.int16)
    l8 = np.empty(8, np.int16)
    flags = np.empty(Z - 1, np.uint8)
    for x in range(X - 1):
        for y in range(Y - 1):
            if _mixed_row(bits, x, y, flags) == 0:
                continue
            for z in range(Z - 1):
                if flags[z] == 0:
                    continue
                _gather(lab, x, y, z, l8)
                case, a, b = _binary_case(l8)
                if case >= 0:
                    continue
                if n == cap:
                    cap *= 2
                    o2 = np.empty((cap, 3), np.int64)
                    o2[:n] = out[:n]
                    out = o2
                    l2 = np.empty((cap, 8), np.int16)
                    l2[:n] = labs[:n]
                    labs = l2
                out[n, 0] = x
                out[n, 1] = y
                out[n, 2] = z
                labs[n] = l8
                n += 1
    return out[:n], labs[:n]
