"""What the ``changes`` kernels' encoder and decoder compute alike (docs/FORMAT.md §4).

Pure functions of the cell and the stream's caches, called by both directions so that they
derive the same contexts and positions: the cell's 24 surface lines (FORMAT.md "Lines") and
the centroid rules, the direct-mapped corner and segment caches ("Caches") with the parent
prediction of labels (4.4), the contexts of the octree-coded cell sets (4.3) and of the
optional samples of implied transition cells (4.4). ``web/src/decoder.js`` ports each.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..lattice import compact3, spread3
from . import models as M
from .transitions import (FACE_MIDS as TR_FACE_MIDS, GRID as TR_GRID, GRID_V as TR_GRID_V, MID_FACES as TR_MID_FACES,
                          SAMPLE_G as TR_SAMPLE_G)


# ------------------------------------------------------------------ lines
# Lines of a cell's surface half-grid (docs/FORMAT.md, "Lines"): 12 edges, then 2 cross lines per face.

def _lines():
    axis = np.zeros(24, np.int64)
    start = np.zeros((24, 3), np.int64)  # half-edge units
    for e in range(12):
        a = e // 4
        b, c = [x for x in range(3) if x != a]
        j = e % 4
        axis[e] = a
        start[e, b] = (j & 1) * 2
        start[e, c] = (j >> 1) * 2
    for f in range(6):
        fa, fs = f // 2, f % 2
        b, c = [x for x in range(3) if x != fa]
        for k in range(2):
            ln = 12 + 2 * f + k
            start[ln, fa] = 2 * fs
            if k == 0:
                axis[ln] = b
                start[ln, c] = 1
            else:
                axis[ln] = c
                start[ln, b] = 1
    return axis, start


LINE_AXIS, LINE_START = _lines()


@njit(cache=True)
def line_start(line, ox, oy, oz, S):
    return (ox + LINE_START[line, 0] * (S >> 1), oy + LINE_START[line, 1] * (S >> 1),
            oz + LINE_START[line, 2] * (S >> 1))


@njit(cache=True)
def classify_vertex(px, py, pz, ox, oy, oz, S):
    """(line, t) of a fine-unit point on the cell's surface lines, else (FREE_LINE, 0)."""
    r0 = px - ox
    r1 = py - oy
    r2 = pz - oz
    if not (0 <= r0 <= S and 0 <= r1 <= S and 0 <= r2 <= S):
        return M.FREE_LINE, 0
    rel = (r0, r1, r2)
    on0 = r0 == 0 or r0 == S
    on1 = r1 == 0 or r1 == S
    on2 = r2 == 0 or r2 == S
    nbd = int(on0) + int(on1) + int(on2)
    if nbd >= 2:
        if on1 and on2:
            a = 0
        elif on0 and on2:
            a = 1
        else:
            a = 2
        if a == 0:
            b, cax = 1, 2
        elif a == 1:
            b, cax = 0, 2
        else:
            b, cax = 0, 1
        return a * 4 + (1 if rel[b] == S else 0) + (2 if rel[cax] == S else 0), rel[a]
    if nbd == 1:
        fa = 0 if on0 else (1 if on1 else 2)
        fs = 1 if rel[fa] == S else 0
        if fa == 0:
            b, cax = 1, 2
        elif fa == 1:
            b, cax = 0, 2
        else:
            b, cax = 0, 1
        f = 2 * fa + fs
        if 2 * rel[cax] == S:
            return 12 + 2 * f, rel[b]
        if 2 * rel[b] == S:
            return 12 + 2 * f + 1, rel[cax]
    return M.FREE_LINE, 0


@njit(cache=True)
def centroid(tvi, nt, q, vline, vx, vy, vz, vmark):
    """Rounded mean of the distinct line vertices sharing a triangle with vertex q (FORMAT.md 4.4)."""
    sx = 0
    sy = 0
    sz = 0
    n = 0
    for j in range(nt):
        if tvi[3 * j] == q or tvi[3 * j + 1] == q or tvi[3 * j + 2] == q:
            for w in range(3):
                r = tvi[3 * j + w]
                if r != q and vline[r] < M.N_LINES and vmark[r] != q + 1:
                    vmark[r] = q + 1
                    sx += vx[r]
                    sy += vy[r]
                    sz += vz[r]
                    n += 1
    for j in range(nt):
        for w in range(3):
            vmark[tvi[3 * j + w]] = 0
    if n == 0:
        return 0, 0, 0, 0
    return (2 * sx + n) // (2 * n), (2 * sy + n) // (2 * n), (2 * sz + n) // (2 * n), n


@njit(cache=True)
def tr_rule(u, j, hdr, cent, mem, vp, ox, oy, oz, S):
    """Centroid rule of loop j of topology u: rounded mean of its members, clamped inside the cell."""
    c = hdr[u, 5] + j
    n = cent[c, 0]
    m0 = cent[c, 1]
    sx = 0
    sy = 0
    sz = 0
    for q in range(n):
        v = mem[m0 + q]
        if v < TR_GRID_V:
            sx += vp[v, 0]
            sy += vp[v, 1]
            sz += vp[v, 2]
        else:
            g = v - TR_GRID_V
            sx += ox + TR_GRID[g, 0] * (S >> 1)
            sy += oy + TR_GRID[g, 1] * (S >> 1)
            sz += oz + TR_GRID[g, 2] * (S >> 1)
    cx = min(max((2 * sx + n) // (2 * n), ox + 1), ox + S - 1)
    cy = min(max((2 * sy + n) // (2 * n), oy + 1), oy + S - 1)
    cz = min(max((2 * sz + n) // (2 * n), oz + 1), oz + S - 1)
    return cx, cy, cz


# ------------------------------------------------------------------ caches

@njit(cache=True)
def bitlen(x):
    n = 0
    while (x >> n) != 0:
        n += 1
    return n


CACHE_BITS = 18  # direct-mapped caches of 2**18 entries (docs/FORMAT.md, "Caches")


MISSING = -32768  # absent sample (octree.cache.MISSING)


_SPREAD6 = np.array([sum(((v >> i) & 1) << (3 * i) for i in range(6)) for v in range(64)], np.int64)


@njit(cache=True)
def _fold5(a, b, c):
    """Cache slot: XOR of the 18-bit Morton codes of the 6-bit chunks of (a, b, c) (each < 2**18)."""
    h = 0
    for _ in range(3):
        h ^= _SPREAD6[a & 63] | (_SPREAD6[b & 63] << 1) | (_SPREAD6[c & 63] << 2)
        a >>= 6
        b >>= 6
        c >>= 6
    return h


@njit(cache=True)
def slot3(a, b, c):
    return _fold5(a, b, c)


@njit(cache=True)
def seg_slot(px, py, pz, a):
    return _fold5(px >> 4, py >> 4, pz >> 4) ^ (a << 16)


@njit(cache=True)
def seg_key(px, py, pz, a):
    return ((((px >> 3) << 19 | (py >> 3)) << 19 | (pz >> 3)) << 2) | a


@njit(cache=True)
def cache_get(ck, cv, px, py, pz):
    """(held, label) of lattice point p in the corner cache."""
    key = (px << 34) | (py << 17) | pz
    slot = slot3(px, py, pz)
    if ck[slot] == key:
        return True, cv[slot]
    return False, 0


@njit(cache=True)
def cache_put(ck, cv, px, py, pz, v):
    slot = slot3(px, py, pz)
    ck[slot] = (px << 34) | (py << 17) | pz
    cv[slot] = v


@njit(cache=True)
def predict(ck, cv, px, py, pz, h):
    """(class, first candidate, second candidate, has second) of lattice point p from its parents at
    step h (FORMAT.md 4.4 "Parent prediction")."""
    ax = np.zeros(3, np.int64)
    n = 0
    if (px // h) & 1:
        ax[n] = 0
        n += 1
    if (py // h) & 1:
        ax[n] = 1
        n += 1
    if (pz // h) & 1:
        ax[n] = 2
        n += 1
    if n == 0:
        return 0, 0, 0, False
    labs = np.zeros(8, np.int64)
    cnts = np.zeros(8, np.int64)
    nd = 0
    nf = 0
    for j in range(1 << n):
        q0 = px
        q1 = py
        q2 = pz
        for i in range(n):
            d = h if (j >> i) & 1 else -h
            if ax[i] == 0:
                q0 += d
            elif ax[i] == 1:
                q1 += d
            else:
                q2 += d
        held, lab = cache_get(ck, cv, q0, q1, q2)
        if held:
            nf += 1
            k = 0
            while k < nd and labs[k] != lab:
                k += 1
            if k == nd:
                labs[nd] = lab
                nd += 1
            cnts[k] += 1
    if nf == 0:
        return 0, 0, 0, False
    b1 = 0
    for k in range(1, nd):
        if cnts[k] > cnts[b1]:
            b1 = k
    b2 = -1
    for k in range(nd):
        if k != b1 and (b2 < 0 or cnts[k] > cnts[b2]):
            b2 = k
    u = 0 if (nd == 1 and nf == (1 << n)) else 1
    if b2 < 0:
        return 1 + 2 * (n - 1) + u, labs[b1], 0, False
    return 1 + 2 * (n - 1) + u, labs[b1], labs[b2], True


# ------------------------------------------------------------------ cell sets

@njit(cache=True)
def rctx(r_key, r_lev, N, L, Mc):
    """Relation of node (L, Mc) to the removed cells: 0 none, 1 equal, 2 inside one, 3 contains some."""
    R = r_key.shape[0]
    if R == 0:
        return 0
    lo = Mc << (3 * (N - L))
    hi = (Mc + 1) << (3 * (N - L))
    j = np.searchsorted(r_key, lo)
    if j < R and r_key[j] < hi:
        if r_key[j] == lo and r_lev[j] == L:
            return 1
        if r_key[j] == lo and r_lev[j] < L:
            return 2
        return 3
    if j > 0 and r_key[j - 1] + (np.int64(1) << (3 * (N - r_lev[j - 1]))) > lo:
        return 2
    return 0


@njit(cache=True)
def split_extra(ck, cv, N, L, Mc, out, pat):
    """Per child of the split cell (L, Mc): 1 + intersected parent edges at that child's corner when
    all 8 parent corner labels are in the corner cache, else 0; ``pat``: bit j-1 = parent corner
    c^j has another label than corner c (j = 1…7) (FORMAT.md 4.3)."""
    sh = N - L
    x = compact3(Mc) << sh
    y = compact3(Mc >> 1) << sh
    z = compact3(Mc >> 2) << sh
    sz = np.int64(1) << sh
    lab = np.zeros(8, np.int64)
    for c in range(8):
        px = x + (c & 1) * sz
        py = y + ((c >> 1) & 1) * sz
        pz = z + ((c >> 2) & 1) * sz
        key = (px << 34) | (py << 17) | pz
        slot = slot3(px, py, pz)
        if ck[slot] != key:
            for q in range(8):
                out[q] = 0
            return
        lab[c] = cv[slot]
    for c in range(8):
        n = 0
        for a in range(3):
            if lab[c] != lab[c ^ (1 << a)]:
                n += 1
        out[c] = 1 + n
        q = 0
        for j in range(1, 8):
            if lab[c ^ j] != lab[c]:
                q |= 1 << (j - 1)
        pat[c] = q


@njit(cache=True)
def live_ctx(L1, child_live, count, prev):
    return M.TREE_L + (((L1 * 2 + child_live) * 3 + min(count, 2)) * 2 + prev)


# ------------------------------------------------------------------ samples

@njit(cache=True)
def nadd(a_key, a_lev, px, py, pz, l1, sz, N):
    """How many level-l1 cells (edge sz/2... lattice step h = sz/2) with lattice point p as a corner are
    among this message's added cells (a_key: ascending Morton keys at level N)."""
    h = sz >> 1
    top = (np.int64(1) << N) - h
    n = 0
    for c in range(8):
        qx = px - (c & 1) * h
        qy = py - ((c >> 1) & 1) * h
        qz = pz - ((c >> 2) & 1) * h
        if qx < 0 or qy < 0 or qz < 0 or qx > top or qy > top or qz > top:
            continue
        key = spread3(qx) | (spread3(qy) << 1) | (spread3(qz) << 2)
        j = np.searchsorted(a_key, key)
        if j < a_key.shape[0] and a_key[j] == key and a_lev[j] == l1:
            n += 1
    return n


@njit(cache=True)
def opt_point(ol0, ol1, ol2, sz, i):
    g = TR_SAMPLE_G[i]
    h = sz >> 1
    return ol0 + TR_GRID[g, 0] * h, ol1 + TR_GRID[g, 1] * h, ol2 + TR_GRID[g, 2] * h


@njit(cache=True)
def opres_ctx(i, present, npc, npm, a_key, a_lev, px, py, pz, l1, sz, N):
    """Context of the presence bit of uncached optional sample i, or -1: implied present (a midpoint
    on a face whose centre is present). Face centres come first (FORMAT.md 4.4 step 1)."""
    if TR_FACE_MIDS[i, 0] >= 0:  # face centre
        return min(nadd(a_key, a_lev, px, py, pz, l1, sz, N), 2) + 3 * min(npc, 1)
    if present[TR_MID_FACES[i, 0]] or present[TR_MID_FACES[i, 1]]:
        return -1
    return 6 + 2 * min(nadd(a_key, a_lev, px, py, pz, l1, sz, N), 2) + min(npm, 1)


@njit(cache=True)
def has_cached_optional(ck, ol0, ol1, ol2, sz):
    """1 if the cell (lattice origin, size) has size >= 2 and an optional point in the corner cache."""
    if sz < 2:
        return 0
    for i in range(8, 26):
        px, py, pz = opt_point(ol0, ol1, ol2, sz, i)
        if ck[slot3(px, py, pz)] == ((px << 34) | (py << 17) | pz):
            return 1
    return 0


@njit(cache=True)
def ranks26(slab, present, rank, dl):
    """Pattern of 26 samples: rank per sample (255 absent), dl = sorted distinct labels; returns their count."""
    n = 0
    for j in range(26):
        if not present[j]:
            continue
        v = slab[j]
        k = 0
        while k < n and dl[k] < v:
            k += 1
        if k < n and dl[k] == v:
            continue
        for m in range(n, k, -1):
            dl[m] = dl[m - 1]
        dl[k] = v
        n += 1
    for j in range(26):
        if present[j]:
            k = 0
            while dl[k] != slab[j]:
                k += 1
            rank[j] = k
        else:
            rank[j] = 255
    return n


@njit(cache=True)
def tr_pattern_ok(present):
    """At least one optional sample, and every present face centre has its face's 4 edge midpoints."""
    anyopt = False
    for i in range(8, 26):
        if present[i]:
            anyopt = True
            if TR_FACE_MIDS[i, 0] >= 0:
                for q in range(4):
                    if not present[TR_FACE_MIDS[i, q]]:
                        return False
    return anyopt
