"""Domain-boundary faces (§4): caps on the six sides of the domain box.

Each side of the box is a 2D grid of lattice points with labels. Squares whose four corners
share a label are merged through a quadtree into large rectangles; a square with mixed
labels is split along exactly the segments the Marching Cubes table uses on that cell face
(face-ambiguity rule of docs/ARCHITECTURE.md), so the caps meet the interior surface without
cracks: every label's surface, caps included, is closed. Caps have ``back = label``,
``front = -3`` (outside), the right-hand normal pointing out of the box, kind 2. The "not
defined" part of a square with several labels cut off at its corners (§2.2) is capped with
``back = -4``.

Rectangles are triangulated with every neighbouring piece's corner (and every lattice point on
the box edges, shared with the adjacent side) on their sides — no T-junctions: two triangles,
or a fan from the rectangle centre when sides carry extra points.

Face parametrisation: a square's corners ``(u,v), (u+1,v), (u+1,v+1), (u,v+1)`` are
counter-clockwise seen from outside (see :data:`BOX_FACES`). Vertex codes returned by
:func:`face_caps`: ``code & 3`` = 0 grid point, 1 mid-point of the u-edge at (u,v),
2 mid-point of the v-edge at (u,v), 3 centre of rectangle ``idx``; ``idx = code >> 2`` is
``u*(V+1)+v`` (or the rectangle number). :func:`split_square` is the per-square split, reusable
by the octree's boundary.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..labels import OUTSIDE, UNDEFINED
from .construct import polygon_segments

# (normal axis, side, u axis, v axis) with u × v along the outward normal
BOX_FACES = ((0, 0, 2, 1), (0, 1, 1, 2), (1, 0, 0, 2), (1, 1, 2, 0), (2, 0, 1, 0), (2, 1, 0, 1))


def _square_tables():
    """Per inside pattern (4 bits, ccw corners) and connected bit: segments and region polygons.

    Local vertex codes: 0..3 corners, 4+k the mid-point of square edge k (corner k → k+1).
    """
    seg = np.full((16, 2, 2, 2), -1, np.int8)
    nseg = np.zeros((16, 2), np.int8)
    reg = np.full((16, 2, 2, 6), -1, np.int8)
    for pat in range(16):
        ins = [bool(pat >> k & 1) for k in range(4)]
        for conn in (0, 1):
            ss = polygon_segments([0, 1, 2, 3], ins, bool(conn))
            edge = {(k, (k + 1) % 4) if k < 3 else (0, 3): k for k in range(4)}
            ss = [(edge[a], edge[b]) for a, b in ss]  # (leaving edge, entering edge)
            nseg[pat, conn] = len(ss)
            for i, s in enumerate(ss):
                seg[pat, conn, i] = s
            if pat in (0, 15):
                continue
            follow = dict(ss)
            used, polys = set(), []
            for start in follow.values():
                if start in used:
                    continue
                poly, k = [], start
                while True:
                    used.add(k)
                    poly.append(4 + k)
                    j = (k + 1) % 4
                    while ins[j]:
                        poly.append(j)
                        j = (j + 1) % 4
                    leave = (j - 1) % 4
                    poly.append(4 + leave)
                    k = follow[leave]
                    if k == start:
                        break
                polys.append(poly)
            for i, p in enumerate(polys):
                reg[pat, conn, i, : len(p)] = p
    lens = np.zeros((16, 2, 2), np.int8)
    for pat in range(16):
        for conn in (0, 1):
            for i in range(2):
                lens[pat, conn, i] = int(np.sum(reg[pat, conn, i] >= 0))
    return seg, nseg, reg, lens


SQ_SEG, SQ_NSEG, SQ_REG, SQ_REGLEN = _square_tables()


@njit(cache=True)
def _split_square(l4, sq_seg, sq_nseg, sq_reg, sq_reglen, out_poly, out_len, out_lab, split):
    """Split one square (labels ccw) into label polygons + undefined polygons (local codes).

    With ``split`` the undefined polygon goes to the smallest label cut off around it
    (junctions="split"), so the square is partitioned among its labels."""
    distinct = np.empty(4, np.int16)
    nd = 0
    for k in range(4):
        seen = False
        for j in range(nd):
            if distinct[j] == l4[k]:
                seen = True
        if not seen:
            distinct[nd] = l4[k]
            nd += 1
    npoly = 0
    segs = np.empty((8, 2), np.int8)
    sego = np.empty(8, np.int16)
    ns = 0
    for d in range(nd):
        L = distinct[d]
        pat = 0
        for k in range(4):
            if l4[k] == L:
                pat |= 1 << k
        conn = 0
        if pat == 5 or pat == 10:
            p = l4[1] if pat == 5 else l4[0]
            q = l4[3] if pat == 5 else l4[2]
            if p != q or L < p:
                conn = 1
        for i in range(2):
            n = sq_reglen[pat, conn, i]
            if n > 0:
                for j in range(n):
                    out_poly[npoly, j] = sq_reg[pat, conn, i, j]
                out_len[npoly] = n
                out_lab[npoly] = L
                npoly += 1
        for i in range(sq_nseg[pat, conn]):
            segs[ns, 0] = sq_seg[pat, conn, i, 0]
            segs[ns, 1] = sq_seg[pat, conn, i, 1]
            sego[ns] = L
            ns += 1
    # undefined region: reversed segments not cancelled by an opposite segment of another label
    alive = np.ones(ns, np.bool_)
    for i in range(ns):
        for j in range(ns):
            if alive[i] and alive[j] and i != j and segs[i, 0] == segs[j, 1] and segs[i, 1] == segs[j, 0]:
                alive[i] = False
                alive[j] = False
    nxt = np.full(4, -1, np.int8)
    own = np.empty(4, np.int16)
    for i in range(ns):
        if alive[i]:
            nxt[segs[i, 1]] = segs[i, 0]  # reversed: entering edge -> leaving edge
            own[segs[i, 1]] = sego[i]
    for start in range(4):
        if nxt[start] < 0:
            continue
        n = 0
        k = start
        o = own[start]
        while nxt[k] >= 0:
            out_poly[npoly, n] = 4 + k
            n += 1
            o = min(o, own[k])
            k2 = nxt[k]
            nxt[k] = -1
            k = k2
        out_len[npoly] = n
        out_lab[npoly] = o if split else UNDEFINED
        npoly += 1
    return npoly


def split_square(labels4, *, split=False):
    """Split one boundary square (labels at its corners, ccw seen from outside) along the
    table's face segments: ``[(label, [local codes…]), …]``, polygons ccw seen from outside.
    Codes 0..3 are corners, 4+k the mid-point of edge k (corner k → k+1); label -4 marks the
    undefined region (§2.2). With ``split`` that region goes to the smallest label cut off
    around it (junctions="split")."""
    l4 = np.ascontiguousarray(labels4, np.int16).reshape(4)
    poly = np.empty((8, 6), np.int8)
    ln = np.empty(8, np.int8)
    lab = np.empty(8, np.int16)
    n = _split_square(l4, SQ_SEG, SQ_NSEG, SQ_REG, SQ_REGLEN, poly, ln, lab, split)
    return [(int(lab[i]), [int(c) for c in poly[i, : ln[i]]]) for i in range(n)]


@njit(cache=True)
def _quadtree(G):
    """Maximal homogeneous quadtree nodes of the square grid of G: rows (u0, v0, size, label)."""
    U = G.shape[0] - 1
    V = G.shape[1] - 1
    MIX = np.int32(-40000)
    cur = np.empty((U, V), np.int32)
    for u in range(U):
        for v in range(V):
            a = G[u, v]
            if G[u + 1, v] == a and G[u, v + 1] == a and G[u + 1, v + 1] == a:
                cur[u, v] = a
            else:
                cur[u, v] = MIX
    out = np.empty((U * V, 4), np.int64)
    no = 0
    size = 1
    while True:
        cu, cv = cur.shape
        pu, pv = cu // 2, cv // 2
        par = np.full((pu, pv), MIX, np.int32)
        for i in range(pu):
            for j in range(pv):
                a = cur[2 * i, 2 * j]
                if a != MIX and cur[2 * i + 1, 2 * j] == a and cur[2 * i, 2 * j + 1] == a and cur[2 * i + 1, 2 * j + 1] == a:
                    par[i, j] = a
        for i in range(cu):
            for j in range(cv):
                a = cur[i, j]
                if a == MIX:
                    continue
                pi, pj = i // 2, j // 2
                if pi < pu and pj < pv and par[pi, pj] != MIX:
                    continue
                out[no, 0] = i * size
                out[no, 1] = j * size
                out[no, 2] = size
                out[no, 3] = a
                no += 1
        if pu == 0 or pv == 0:
            break
        cur = par
        size *= 2
    return out[:no]


@njit(cache=True)
def _face_caps(G, rects, sq_seg, sq_nseg, sq_reg, sq_reglen, split):
    U = G.shape[0] - 1
    V = G.shape[1] - 1
    W = V + 1
    mark = np.zeros((U + 1, V + 1), np.bool_)
    # points on the box edges are shared with the neighbouring box side: always vertices
    mark[0, :] = True
    mark[U, :] = True
    mark[:, 0] = True
    mark[:, V] = True
    mixed = 0
    for u in range(U):
        for v in range(V):
            a = G[u, v]
            if not (G[u + 1, v] == a and G[u, v + 1] == a and G[u + 1, v + 1] == a):
                mark[u, v] = True
                mark[u + 1, v] = True
                mark[u, v + 1] = True
                mark[u + 1, v + 1] = True
                mixed += 1
    nr = rects.shape[0]
    per = 0
    for r in range(nr):
        u0, v0, s = rects[r, 0], rects[r, 1], rects[r, 2]
        mark[u0, v0] = True
        mark[u0 + s, v0] = True
        mark[u0, v0 + s] = True
        mark[u0 + s, v0 + s] = True
        per += 4 * s
    cap = mixed * 8 * 4 + per + 2 * nr + 2 * (U + V) + 8
    tri = np.empty((cap, 3), np.int64)
    lab = np.empty(cap, np.int16)
    nt = 0
    ring = np.empty(4 * (max(U, V) + 1), np.int64)
    for r in range(nr):
        u0, v0, s, L = rects[r, 0], rects[r, 1], rects[r, 2], rects[r, 3]
        n = 0
        for u in range(u0, u0 + s):
            if mark[u, v0]:
                ring[n] = (u * W + v0) << 2
                n += 1
        for v in range(v0, v0 + s):
            if mark[u0 + s, v]:
                ring[n] = ((u0 + s) * W + v) << 2
                n += 1
        for u in range(u0 + s, u0, -1):
            if mark[u, v0 + s]:
                ring[n] = (u * W + v0 + s) << 2
                n += 1
        for v in range(v0 + s, v0, -1):
            if mark[u0, v]:
                ring[n] = (u0 * W + v) << 2
                n += 1
        if n == 4:
            tri[nt, 0], tri[nt, 1], tri[nt, 2] = ring[0], ring[1], ring[2]
            tri[nt + 1, 0], tri[nt + 1, 1], tri[nt + 1, 2] = ring[0], ring[2], ring[3]
            lab[nt] = L
            lab[nt + 1] = L
            nt += 2
        else:
            c = (np.int64(r) << 2) | 3
            for i in range(n):
                tri[nt, 0], tri[nt, 1], tri[nt, 2] = c, ring[i], ring[(i + 1) % n]
                lab[nt] = L
                nt += 1
    poly = np.empty((8, 6), np.int8)
    ln = np.empty(8, np.int8)
    pl = np.empty(8, np.int16)
    l4 = np.empty(4, np.int16)
    loc = np.empty(8, np.int64)
    for u in range(U):
        for v in range(V):
            a = G[u, v]
            if G[u + 1, v] == a and G[u, v + 1] == a and G[u + 1, v + 1] == a:
                continue
            l4[0] = G[u, v]
            l4[1] = G[u + 1, v]
            l4[2] = G[u + 1, v + 1]
            l4[3] = G[u, v + 1]
            loc[0] = (u * W + v) << 2
            loc[1] = ((u + 1) * W + v) << 2
            loc[2] = ((u + 1) * W + v + 1) << 2
            loc[3] = (u * W + v + 1) << 2
            loc[4] = ((u * W + v) << 2) | 1
            loc[5] = (((u + 1) * W + v) << 2) | 2
            loc[6] = ((u * W + v + 1) << 2) | 1
            loc[7] = ((u * W + v) << 2) | 2
            np_ = _split_square(l4, sq_seg, sq_nseg, sq_reg, sq_reglen, poly, ln, pl, split)
            for p in range(np_):
                n = ln[p]
                r = 0  # fan from a square corner when the polygon has one: centroids stay off the curve
                for i in range(n):
                    if poly[p, i] < 4:
                        r = i
                        break
                for i in range(1, n - 1):
                    tri[nt, 0] = loc[poly[p, r]]
                    tri[nt, 1] = loc[poly[p, (r + i) % n]]
                    tri[nt, 2] = loc[poly[p, (r + i + 1) % n]]
                    lab[nt] = pl[p]
                    nt += 1
    return tri[:nt], lab[:nt]


def face_caps(G, *, split=False):
    """Caps of one box side from its point labels ``G int16[U+1, V+1]`` (§4).

    Returns ``(tris int64[T,3] vertex codes, back int16[T], rects int64[R,4])``; ``rects``
    are the quadtree's homogeneous rectangles ``(u0, v0, size, label)``.
    """
    G = np.ascontiguousarray(G, np.int16)
    rects = _quadtree(G)
    tris, lab = _face_caps(G, rects, SQ_SEG, SQ_NSEG, SQ_REG, SQ_REGLEN, split)
    return tris, lab, rects


__all__ = ["BOX_FACES", "face_caps", "split_square", "OUTSIDE"]
