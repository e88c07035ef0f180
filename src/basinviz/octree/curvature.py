"""Heuristic curvature estimate of binary leaves (§3.1.1), from per-leaf vector areas.

Representative normal of a binary leaf: the normalised sum of the area-weighted normals of the
discrete surface over the leaf and its touching binary leaves of the same label pair (what summing
the vertex normals of the leaf's vertices gathers, since those normals take their triangles from
every incident cell). Per leaf only the *vector area* ``Σ ½ (b−a)×(c−a)`` of its piece is stored
(:func:`vector_areas`); it depends only on the piece's boundary loops, not on the triangulation.
The estimate is the **maximum** angle between a leaf's representative normal and those of its
touching surface leaves (the paper says "minimum"; see :mod:`.refine` for why the maximum is what
a threshold means). A leaf without a normal or without such neighbours counts as infinitely curved.

Cost: the 26 neighbour probes of a leaf (node hash, :func:`.forest.locate_adjacent`) dominate;
representative normals are memoised within a call (``rep``/``stamp`` are scratch kept by the
caller, valid where ``stamp == tick``) and across calls while nothing near a leaf changed: the
caller marks (:func:`mark`) every leaf it subdivides or re-meshes on a coarse grid of modification
stamps, and a normal computed at a stamp older than every grid cell around its leaf is reused
(:func:`_kept`); so a neighbour's normal is not recomputed by every call. (Keeping each leaf's
neighbour list as well, so a candidate already met as a neighbour skips its 26 probes, measured
5 % slower on Game3D L7; keeping a leaf's "flat" answer while nothing changed within reach of its
neighbours' normals gave no measurable gain at L8: those answers rarely outlive a pass.)
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .forest import locate_adjacent


@njit(cache=True)
def vector_areas(tris, offsets, front, back, out):
    """Vector area of each cell's surface piece, ``Σ ½ (b−a)×(c−a)``, oriented towards the higher
    label of each triangle. It depends only on the piece's boundary loops (Stokes), so the
    triangulation of a cell — MC table or transition fan — does not change it."""
    for c in range(offsets.shape[0] - 1):
        sx = 0.0
        sy = 0.0
        sz = 0.0
        for t in range(offsets[c], offsets[c + 1]):
            ax = np.float64(tris[t, 1, 0] - tris[t, 0, 0])
            ay = np.float64(tris[t, 1, 1] - tris[t, 0, 1])
            az = np.float64(tris[t, 1, 2] - tris[t, 0, 2])
            bx = np.float64(tris[t, 2, 0] - tris[t, 0, 0])
            by = np.float64(tris[t, 2, 1] - tris[t, 0, 1])
            bz = np.float64(tris[t, 2, 2] - tris[t, 0, 2])
            sg = 0.5 if front[t] > back[t] else -0.5
            sx += sg * (ay * bz - az * by)
            sy += sg * (az * bx - ax * bz)
            sz += sg * (ax * by - ay * bx)
        out[c, 0] = sx
        out[c, 1] = sy
        out[c, 2] = sz


@njit(cache=True)
def _near(i, ax, ay, az, org, lev, N, nk, nv):
    """The leaf just outside face/edge/corner ``(ax, ay, az) ∈ {0,1,2}³`` of leaf ``i`` (at most one
    level finer; ``-1`` if none or finer)."""
    s = np.int64(1) << (N - lev[i])
    x = org[i, 0] + (-1, 0, s)[ax] + (ax == 1) * (s // 2)
    y = org[i, 1] + (-1, 0, s)[ay] + (ay == 1) * (s // 2)
    z = org[i, 2] + (-1, 0, s)[az] + (az == 1) * (s // 2)
    j = locate_adjacent(x, y, z, np.int64(lev[i]), N, nk, nv)
    return j if j != i else -1


def grid_size(G: int) -> int:
    """Length of the modification grid of ``G³`` cells with its max-stamp pyramid (:func:`mark`)."""
    return sum((G >> k) ** 3 for k in range(G.bit_length()))


@njit(cache=True, inline="always")
def _level_offset(G, k):
    off = np.int64(0)
    for j in range(k):
        off += (G >> j) ** 3
    return off


@njit(cache=True)
def mark(slots, org, lev, N, gmod, gsh, E):
    """Record that leaves ``slots`` (their closed boxes) change now: grid cells of edge ``2^gsh``
    overlapping them get modification stamp ``E``, and so do the cells above them in the pyramid
    that follows the grid in ``gmod`` (level ``k``: cells of edge ``2^(gsh+k)``, each the newest
    stamp of the ``2^k``-blocks below it — stamps only grow, so writing ``E`` keeps the maximum)."""
    G = np.int64(1) << (N - gsh)
    for k in range(slots.shape[0]):
        i = slots[k]
        s = np.int64(1) << (N - lev[i])
        x0, y0, z0 = org[i, 0] >> gsh, org[i, 1] >> gsh, org[i, 2] >> gsh
        x1 = min((org[i, 0] + s) >> gsh, G - 1)
        y1 = min((org[i, 1] + s) >> gsh, G - 1)
        z1 = min((org[i, 2] + s) >> gsh, G - 1)
        off = np.int64(0)
        g = G
        q = 0
        while g > 0:
            for cx in range(x0 >> q, (x1 >> q) + 1):
                for cy in range(y0 >> q, (y1 >> q) + 1):
                    for cz in range(z0 >> q, (z1 >> q) + 1):
                        gmod[off + (cx * g + cy) * g + cz] = E
            off += g * g * g
            g >>= 1
            q += 1


@njit(cache=True)
def _kept(i, org, lev, N, epoch, gmod, gsh):
    """Leaf ``i``'s normal, computed at stamp ``epoch[i]``, is still exact: no leaf touching it (nor
    itself) changed since — no grid cell overlapping its box grown by one lattice unit has a newer
    modification stamp (a changed leaf touching it shares a point with that grown box). First asked
    of the pyramid level where the box spans at most two cells per axis (at most 8 reads; all older:
    kept), then, only if something there is newer, of the grid itself (exact)."""
    e = epoch[i]
    if e == 0:
        return False
    G = np.int64(1) << (N - gsh)
    top = np.int64(1) << N
    s = np.int64(1) << (N - lev[i])
    x0 = max(org[i, 0] - 1, 0) >> gsh
    y0 = max(org[i, 1] - 1, 0) >> gsh
    z0 = max(org[i, 2] - 1, 0) >> gsh
    x1 = min(min(org[i, 0] + s + 1, top) >> gsh, G - 1)
    y1 = min(min(org[i, 1] + s + 1, top) >> gsh, G - 1)
    z1 = min(min(org[i, 2] + s + 1, top) >> gsh, G - 1)
    q = 0
    while (x1 >> q) - (x0 >> q) > 1 or (y1 >> q) - (y0 >> q) > 1 or (z1 >> q) - (z0 >> q) > 1:
        q += 1
    if q > 0:
        g = G >> q
        off = _level_offset(G, q)
        newer = False
        for cx in range(x0 >> q, (x1 >> q) + 1):
            for cy in range(y0 >> q, (y1 >> q) + 1):
                for cz in range(z0 >> q, (z1 >> q) + 1):
                    if gmod[off + (cx * g + cy) * g + cz] >= e:
                        newer = True
        if not newer:
            return True
    for cx in range(x0, x1 + 1):
        for cy in range(y0, y1 + 1):
            for cz in range(z0, z1 + 1):
                if gmod[(cx * G + cy) * G + cz] >= e:
                    return False
    return True


@njit(cache=True)
def _rep_normal(i, org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, nb, need):
    """Representative normal of binary leaf ``i`` (§3.1.1), memoised in ``rep``: valid where
    ``stamp == tick`` (this call) or, across calls, while :func:`_kept` holds (``memo`` = (epoch
    per leaf, modification grid, its shift, current stamp)). The normalised sum of the
    area-weighted normals of the discrete surface over the leaf and its touching binary leaves of
    the same label pair (the vertex normals of the leaf's vertices gather their triangles from all
    incident cells); zero when the leaf has no surface yet. With ``need`` (or when the normal is
    computed) writes those neighbours to ``nb`` and returns their number, else returns -1."""
    epoch, gmod, gsh, E, nbo, nbn, pool, fill = memo
    known = stamp[i] == tick
    if not known and _kept(i, org, lev, N, epoch, gmod, gsh):
        stamp[i] = tick
        known = True
    if known and not need:
        return -1
    if known and nbo[i] >= 0:  # neighbour list kept with the normal: no leaf touching i changed
        o = nbo[i]
        m = np.int64(nbn[i])
        for q in range(m):
            nb[q] = pool[o + q]
        return m
    m = 0
    l0 = lab[i, 0]
    l1 = lab[i, 1]
    for ax in range(3):
        for ay in range(3):
            for az in range(3):
                if ax == 1 and ay == 1 and az == 1:
                    continue
                j = _near(i, ax, ay, az, org, lev, N, nk, nv)
                if j < 0 or kind[j] != 1 or lab[j, 0] != l0 or lab[j, 1] != l1:
                    continue
                nb[m] = j
                m += 1
    f = fill[0]
    if f + m <= pool.shape[0]:  # kept while the normal is (see _kept); a full pool keeps none
        for q in range(m):
            pool[f + q] = nb[q]
        nbo[i] = f
        nbn[i] = m
        fill[0] = f + m
    else:
        nbo[i] = -1
    if known:
        return m
    stamp[i] = tick
    epoch[i] = E
    a = area[i]
    rep[i, 0] = 0.0
    rep[i, 1] = 0.0
    rep[i, 2] = 0.0
    if a[0] == 0 and a[1] == 0 and a[2] == 0:
        return m
    sx = np.float64(a[0])
    sy = np.float64(a[1])
    sz = np.float64(a[2])
    for q in range(m):
        j = nb[q]
        sx += area[j, 0]
        sy += area[j, 1]
        sz += area[j, 2]
    ln = np.sqrt(sx * sx + sy * sy + sz * sz)
    if ln > 0:
        rep[i, 0] = sx / ln
        rep[i, 1] = sy / ln
        rep[i, 2] = sz / ln
    return m


@njit(cache=True)
def _best_cos(i, org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, nb, nb2, threshold):
    """Smallest cosine between leaf ``i``'s representative normal and those of its touching
    binary leaves with the same label pair (2.0: no normal or no such neighbour); stops at the
    first neighbour whose angle reaches ``threshold`` degrees (``inf``: never stops)."""
    m = _rep_normal(i, org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, nb, True)
    n0 = rep[i, 0]
    n1 = rep[i, 1]
    n2 = rep[i, 2]
    if n0 == 0 and n1 == 0 and n2 == 0:
        return 2.0
    best = 2.0
    for q in range(m):
        j = nb[q]
        if stamp[j] != tick:
            _rep_normal(j, org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, nb2, False)
        if rep[j, 0] == 0 and rep[j, 1] == 0 and rep[j, 2] == 0:
            continue
        d = np.float64(n0) * rep[j, 0] + np.float64(n1) * rep[j, 1] + np.float64(n2) * rep[j, 2]
        d = min(1.0, max(-1.0, d))
        if d < best:
            best = d
            if np.degrees(np.arccos(d)) >= threshold:
                break
    return best


@njit(cache=True, nogil=True)  # seconds on a large pass: the event loop runs meanwhile
def curvature(slots, org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo):
    """Largest angle (degrees) between a binary leaf's representative normal and those of its
    touching binary leaves with the same label pair; ``inf`` without a normal (not meshed yet) or
    without such neighbours (a closed piece inside the cell). ``rep``/``stamp`` are scratch kept
    by the caller across calls (a new ``tick`` per call), so a call costs only its own leaves."""
    out = np.zeros(slots.shape[0])
    nb = np.empty(26, np.int64)
    nb2 = np.empty(26, np.int64)
    for k in range(slots.shape[0]):
        best = _best_cos(slots[k], org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, nb, nb2, np.inf)
        out[k] = np.degrees(np.arccos(best)) if best <= 1.0 else np.inf
    return out


@njit(cache=True, nogil=True)  # seconds on a large pass: the event loop runs meanwhile
def curved(slots, org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, threshold):
    """``curvature(...) >= threshold`` without finishing a leaf once one neighbour's angle reaches
    the threshold (the angle is monotone in the cosine, so the answer is the same)."""
    out = np.zeros(slots.shape[0], np.bool_)
    nb = np.empty(26, np.int64)
    nb2 = np.empty(26, np.int64)
    for k in range(slots.shape[0]):
        best = _best_cos(slots[k], org, lev, kind, lab, area, N, nk, nv, rep, stamp, tick, memo, nb, nb2, threshold)
        out[k] = best > 1.0 or np.degrees(np.arccos(best)) >= threshold  # no neighbour normal: inf
    return out


