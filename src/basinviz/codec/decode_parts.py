"""The decoder's readers of the parts of a ``changes`` message (docs/FORMAT.md §4): the
octree-coded cell sets (4.3), label prediction bits and line vertices (4.4) — the mirrors
of :mod:`.encode_parts`, ported line by line in ``web/src/decoder.js``.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..octree.cache import hash_get
from . import models as M
from .kernel_primitives import LINE_AXIS, LINE_START, bitlen, live_ctx, rctx, seg_key, seg_slot, split_extra
from .rc import UINT_GROUP as UG, dec_bit, dec_sint


@njit(cache=True)
def dec_cellset(ds, buf, pr, base, N, out_lev, out_mor, n, r_key, r_lev, ck, cv):
    if n == 0:
        return 0
    sl = np.zeros(8 * 20, np.int64)
    sm = np.zeros(8 * 20, np.int64)
    ne = np.zeros(8, np.int64)
    extra = np.zeros(8, np.int64)
    sp = 1
    sl[0] = 0
    sm[0] = 0
    got = 0
    prevx = 0
    prevx2 = 0
    pat = np.zeros(8, np.int64)
    while sp > 0:
        if ds[3] > 8:
            return 18
        sp -= 1
        L = sl[sp]
        Mc = sm[sp]
        iscell = 1
        if L < N:
            rc = rctx(r_key, r_lev, N, L, Mc)
            if rc == 1:
                iscell = dec_bit(ds, buf, pr, M.TREE_X + (L * 3 + prevx2) * 3 + prevx)
                prevx2 = prevx
                prevx = 1 + iscell
            else:
                iscell = dec_bit(ds, buf, pr, base + L * 4 + rc)
        if iscell:
            if got >= n:
                return -1
            out_lev[got] = L
            out_mor[got] = Mc
            got += 1
            continue
        if rctx(r_key, r_lev, N, L, Mc) == 1:
            split_extra(ck, cv, N, L, Mc, extra, pat)
        else:
            for c in range(8):
                extra[c] = 0
        count = 0
        for c in range(8):
            if c == 7 and count == 0:
                ne[c] = 1
            else:
                if extra[c] > 0:
                    ne[c] = dec_bit(ds, buf, pr, M.TREE_S + min(count, 2) * 128 + pat[c])
                else:
                    rc = rctx(r_key, r_lev, N, L + 1, Mc * 8 + c)
                    ne[c] = dec_bit(ds, buf, pr, base + 68 + ((((L + 1) * 3 + min(count, 2)) * 4 + rc) * 5))
            count += ne[c]
        for c in range(7, -1, -1):
            if ne[c]:
                sl[sp] = L + 1
                sm[sp] = Mc * 8 + c
                sp += 1
    if got != n:
        return 19
    return 0


@njit(cache=True)
def dec_removed_live(ds, buf, pr, N, out_lev, out_mor, n, lk, lv):
    if n == 0:
        return 0
    sl = np.zeros(8 * 20, np.int64)
    sm = np.zeros(8 * 20, np.int64)
    cl = np.zeros(8, np.int64)
    ne = np.zeros(8, np.int64)
    sp = 1
    got = 0
    while sp > 0:
        if ds[3] > 8:
            return 18
        sp -= 1
        L = sl[sp]
        Mc = sm[sp]
        v = hash_get(lk, lv, (L << 48) | Mc, 0)
        if v & 1:
            if got >= n:
                return -1
            out_lev[got] = L
            out_mor[got] = Mc
            got += 1
            continue
        if L >= N or v < 2:
            return 2
        last = -1
        for c in range(8):
            cl[c] = hash_get(lk, lv, ((L + 1) << 48) | (Mc * 8 + c), 0)
            if cl[c] >= 2:
                last = c
        count = 0
        prev = 0
        for c in range(8):
            ne[c] = 0
            if cl[c] < 2:
                continue
            if c == last and count == 0:
                ne[c] = 1
            else:
                ne[c] = dec_bit(ds, buf, pr, live_ctx(L + 1, cl[c] & 1, count, prev))
            count += ne[c]
            prev = ne[c]
        for c in range(7, -1, -1):
            if ne[c]:
                sl[sp] = L + 1
                sm[sp] = Mc * 8 + c
                sp += 1
    if got != n:
        return 19
    return 0


@njit(cache=True)
def dec_pred(ds, buf, pr, typ, cls, pred, pred2, has2):
    """(decoded, label) from the prediction bits."""
    if cls == 0:
        return False, 0
    if dec_bit(ds, buf, pr, M.CPRED + typ * 8 + cls):
        return True, pred
    if has2 and dec_bit(ds, buf, pr, M.CPRED2 + typ * 8 + cls):
        return True, pred2
    return False, 0


@njit(cache=True)
def dec_line_vertex(ds, buf, pr, hk, hv, line, m, ox, oy, oz, S, implied, exact):
    """Returns t (offset from the line start) or -1 on a range error."""
    a = LINE_AXIS[line]
    sx = ox + LINE_START[line, 0] * (S >> 1)
    sy = oy + LINE_START[line, 1] * (S >> 1)
    sz = oz + LINE_START[line, 2] * (S >> 1)
    if m == 0:
        base = S >> 1
        seg = S
    elif m == 1:
        base = S >> 2
        seg = S >> 1
    else:
        base = 3 * (S >> 2)
        seg = S >> 1
    kx, ky, kz = sx, sy, sz
    if a == 0:
        kx += base
        s_a = sx
    elif a == 1:
        ky += base
        s_a = sy
    else:
        kz += base
        s_a = sz
    key = seg_key(kx, ky, kz, a)
    s = seg_slot(kx, ky, kz, a)
    t = -1
    if hk[s] == key:
        if exact or dec_bit(ds, buf, pr, M.VSAME + implied * 2 + (1 if m != 0 else 0)):
            t = hv[s] - s_a
    if t < 0:
        g = min(max(bitlen(seg) - 1 - 4, 0), M.DELTA_GROUPS - 1)
        t = base + dec_sint(ds, buf, pr, M.VDELTA + g * UG)
    if t < 0 or t > S:
        return -1
    hk[s] = key
    hv[s] = s_a + t
    return t
