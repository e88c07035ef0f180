"""The encoder's coders of the parts of a ``changes`` message (docs/FORMAT.md §4): the
octree-coded cell sets (4.3), corner-label prediction bits, line vertices, the samples,
sub-edge vertices and centroids of an implied transition cell (4.4), and the per-part bit
accounting of ``return_stats``. Their decoding mirrors are in :mod:`.decode_parts`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..octree.cache import hash_get
from . import models as M
from .kernel_primitives import (LINE_AXIS, LINE_START, MISSING, bitlen, cache_get, cache_put, live_ctx, opres_ctx,
                                opt_point, predict, rctx, seg_key, seg_slot, slot3, split_extra)
from .rc import UINT_GROUP as UG, enc_bit, enc_sint, enc_tree
from .transitions import (FACE_MIDS as TR_FACE_MIDS, OPT_ORDER as TR_OPT_ORDER, SUB_LINE as TR_SUB_LINE,
                          SUB_M as TR_SUB_M)

# ------------------------------------------------------------------ accounting

ACCOUNT = {8: "tree_removed", 9: "tree_added", 10: "corner_labels", 11: "kind_mode", 12: "binary_vertices",
           13: "transition_samples", 14: "transition_vertices", 15: "explicit_cells", 16: "patches"}
ACCOUNT_DETAIL = {17: "tree_added_readded_or_split", 18: "tree_added_split_children", 19: "tree_other_children"}


@njit(cache=True)
def coded_bits(st):
    """Information coded so far, in bits (up to a constant): output bytes + pending, minus log2(range)."""
    return 8.0 * (st[4] + st[3]) - np.log2(float(st[1]))


@njit(cache=True)
def account_bits(stats, i, st, b0):
    b = coded_bits(st)
    stats[i] += np.int64(1000.0 * (b - b0))
    return b


# ------------------------------------------------------------------ cell sets

@njit(cache=True)
def enc_cellset(st, buf, pr, base, N, lev, fkey, n, r_key, r_lev, ck, cv, stats):
    if n == 0:
        return 0
    sl = np.zeros(8 * 20, np.int64)
    sm = np.zeros(8 * 20, np.int64)
    s0 = np.zeros(8 * 20, np.int64)
    s1 = np.zeros(8 * 20, np.int64)
    sp = 1
    sl[0] = 0
    sm[0] = 0
    s0[0] = 0
    s1[0] = n
    cr0 = np.zeros(8, np.int64)
    cr1 = np.zeros(8, np.int64)
    extra = np.zeros(8, np.int64)
    pat = np.zeros(8, np.int64)
    prevx = 0
    prevx2 = 0
    while sp > 0:
        sp -= 1
        L = sl[sp]
        Mc = sm[sp]
        i0 = s0[sp]
        i1 = s1[sp]
        iscell = 1 if (i1 - i0 == 1 and lev[i0] == L) else 0
        if L < N:
            rc = rctx(r_key, r_lev, N, L, Mc)
            if rc == 1:
                b0 = coded_bits(st)
                enc_bit(st, buf, pr, M.TREE_X + (L * 3 + prevx2) * 3 + prevx, iscell)
                account_bits(stats, 17, st, b0)
                prevx2 = prevx
                prevx = 1 + iscell
            else:
                enc_bit(st, buf, pr, base + L * 4 + rc, iscell)
        elif iscell == 0:
            return 102
        if iscell == 1:
            continue
        if lev[i0] == L:
            return 102
        shift = 3 * (N - L - 1)
        j = i0
        for c in range(8):
            hi = (Mc * 8 + c + 1) << shift
            j1 = j
            while j1 < i1 and fkey[j1] < hi:
                j1 += 1
            cr0[c] = j
            cr1[c] = j1
            j = j1
        split = rctx(r_key, r_lev, N, L, Mc) == 1
        if split:
            split_extra(ck, cv, N, L, Mc, extra, pat)
        else:
            for c in range(8):
                extra[c] = 0
        count = 0
        b0 = coded_bits(st)
        for c in range(8):
            ne = 1 if cr1[c] > cr0[c] else 0
            if not (c == 7 and count == 0):
                if extra[c] > 0:
                    enc_bit(st, buf, pr, M.TREE_S + min(count, 2) * 128 + pat[c], ne)
                else:
                    rc = rctx(r_key, r_lev, N, L + 1, Mc * 8 + c)
                    enc_bit(st, buf, pr, base + 68 + ((((L + 1) * 3 + min(count, 2)) * 4 + rc) * 5), ne)
            count += ne
        account_bits(stats, 18 if split else 19, st, b0)
        for c in range(7, -1, -1):
            if cr1[c] > cr0[c]:
                sl[sp] = L + 1
                sm[sp] = Mc * 8 + c
                s0[sp] = cr0[c]
                s1[sp] = cr1[c]
                sp += 1
    return 0


@njit(cache=True)
def enc_removed_live(st, buf, pr, N, lev, fkey, n, lk, lv):
    """Removed cells against the stream's live cells (flag LIVE, FORMAT.md 4.3): only nodes holding
    live cells are visited; a live node reached is a removed cell. 109: not codable this way."""
    if n == 0:
        return 0
    sl = np.zeros(8 * 20, np.int64)
    sm = np.zeros(8 * 20, np.int64)
    s0 = np.zeros(8 * 20, np.int64)
    s1 = np.zeros(8 * 20, np.int64)
    sp = 1
    s1[0] = n
    cr0 = np.zeros(8, np.int64)
    cr1 = np.zeros(8, np.int64)
    cl = np.zeros(8, np.int64)
    while sp > 0:
        sp -= 1
        L = sl[sp]
        Mc = sm[sp]
        i0 = s0[sp]
        i1 = s1[sp]
        v = hash_get(lk, lv, (L << 48) | Mc, 0)
        if v & 1:
            if i1 - i0 == 1 and lev[i0] == L and v == 3:
                continue
            return 109
        if L >= N:
            return 109
        shift = 3 * (N - L - 1)
        j = i0
        last = -1
        for c in range(8):
            hi = (Mc * 8 + c + 1) << shift
            j1 = j
            while j1 < i1 and fkey[j1] < hi:
                j1 += 1
            cr0[c] = j
            cr1[c] = j1
            j = j1
            cl[c] = hash_get(lk, lv, ((L + 1) << 48) | (Mc * 8 + c), 0)
            if cl[c] >= 2:
                last = c
            elif j1 > cr0[c]:
                return 109  # a removed cell that is not live
        count = 0
        prev = 0
        for c in range(8):
            if cl[c] < 2:
                continue
            ne = 1 if cr1[c] > cr0[c] else 0
            if not (c == last and count == 0):
                enc_bit(st, buf, pr, live_ctx(L + 1, cl[c] & 1, count, prev), ne)
            count += ne
            prev = ne
        for c in range(7, -1, -1):
            if cr1[c] > cr0[c]:
                sl[sp] = L + 1
                sm[sp] = Mc * 8 + c
                s0[sp] = cr0[c]
                s1[sp] = cr1[c]
                sp += 1
    return 0


# ------------------------------------------------------------------ labels

@njit(cache=True)
def pal_index(palette, v):
    i = np.searchsorted(palette, v)
    if i < palette.shape[0] and palette[i] == v:
        return i
    return -1


@njit(cache=True)
def enc_pred(st, buf, pr, typ, cls, pred, pred2, has2, v):
    """Prediction bits of label v; returns True if v was coded (equals a candidate)."""
    if cls == 0:
        return False
    hit = 1 if v == pred else 0
    enc_bit(st, buf, pr, M.CPRED + typ * 8 + cls, hit)
    if hit:
        return True
    if has2:
        hit = 1 if v == pred2 else 0
        enc_bit(st, buf, pr, M.CPRED2 + typ * 8 + cls, hit)
        return hit == 1
    return False


# ------------------------------------------------------------------ vertices

@njit(cache=True)
def enc_line_vertex(st, buf, pr, hk, hv, line, m, t, ox, oy, oz, S, implied, exact):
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
        t_abs = sx + t
    elif a == 1:
        ky += base
        t_abs = sy + t
    else:
        kz += base
        t_abs = sz + t
    key = seg_key(kx, ky, kz, a)
    s = seg_slot(kx, ky, kz, a)
    done = False
    if hk[s] == key:
        same = 1 if hv[s] == t_abs else 0
        if exact:
            if same == 0:
                return 106
            done = True
        else:
            enc_bit(st, buf, pr, M.VSAME + implied * 2 + (1 if m != 0 else 0), same)
            done = same == 1
    if not done:
        g = min(max(bitlen(seg) - 1 - 4, 0), M.DELTA_GROUPS - 1)
        enc_sint(st, buf, pr, M.VDELTA + g * UG, t - base)
    hk[s] = key
    hv[s] = t_abs
    return 0


@njit(cache=True)
def choose_m(hk, hv, line, t, ox, oy, oz, S):
    a = LINE_AXIS[line]
    st_a = (ox, oy, oz)[a] + LINE_START[line, a] * (S >> 1)
    for m in range(3):
        base = S >> 1 if m == 0 else (S >> 2 if m == 1 else 3 * (S >> 2))
        kx = ox + LINE_START[line, 0] * (S >> 1)
        ky = oy + LINE_START[line, 1] * (S >> 1)
        kz = oz + LINE_START[line, 2] * (S >> 1)
        if a == 0:
            kx += base
        elif a == 1:
            ky += base
        else:
            kz += base
        key = seg_key(kx, ky, kz, a)
        s = seg_slot(kx, ky, kz, a)
        if hk[s] == key and hv[s] == st_a + t:
            return m
    if 8 * t < 3 * S:
        return 1
    if 8 * t > 5 * S:
        return 2
    return 0


# ------------------------------------------------------------------ transition

@njit(cache=True)
def tr_cache_ok(ck, cv, ol0, ol1, ol2, sz, optrow, sk, sv, ss):
    """Dry run of the samples step: every cached optional point must be a present sample with the
    cached label (the cache is left as it was)."""
    nsave = 0
    good = True
    for idx in range(18):
        i = TR_OPT_ORDER[idx]
        px, py, pz = opt_point(ol0, ol1, ol2, sz, i)
        key = (px << 34) | (py << 17) | pz
        slot = slot3(px, py, pz)
        v = np.int64(optrow[i - 8])
        if ck[slot] == key:
            if v == MISSING or cv[slot] != v:
                good = False
                break
        elif v != MISSING:
            sk[nsave] = ck[slot]
            sv[nsave] = cv[slot]
            ss[nsave] = slot
            nsave += 1
            ck[slot] = key
            cv[slot] = v
    for q in range(nsave - 1, -1, -1):
        ck[ss[q]] = sk[q]
        cv[ss[q]] = sv[q]
    return good


@njit(cache=True)
def enc_transition(stats, st, buf, pr, ck, cv, hk, hv, ol0, ol1, ol2, sz, ox, oy, oz, S, optrow, palette, pbits,
                   tp_hdr, tp_se, u, tr_t, t0, tr_c, c0, pexact, a_key, a_lev, L, N):
    """Samples, sub-edge vertices and centroids of an implied transition cell (FORMAT.md 4.4)."""
    b0 = coded_bits(st)
    npm = 0
    npc = 0
    present = np.zeros(26, np.bool_)
    for i in range(8):
        present[i] = True
    for idx in range(18):
        i = TR_OPT_ORDER[idx]
        px, py, pz = opt_point(ol0, ol1, ol2, sz, i)
        v = np.int64(optrow[i - 8])
        held, _ = cache_get(ck, cv, px, py, pz)
        if not held:
            ctx = opres_ctx(i, present, npc, npm, a_key, a_lev, px, py, pz, L + 1, sz, N)
            if ctx >= 0:
                enc_bit(st, buf, pr, M.OPRES + ctx, 1 if v != MISSING else 0)
            elif v == MISSING:
                return 108  # (internal) an implied-present midpoint is absent: checked by the prepass
            if v != MISSING:
                cls, pred, pred2, has2 = predict(ck, cv, px, py, pz, sz >> 1)
                if not enc_pred(st, buf, pr, 1, cls, pred, pred2, has2, v):
                    pi = pal_index(palette, v)
                    if pi < 0:
                        return 105
                    enc_tree(st, buf, pr, M.OPAL, pbits, pi)
                cache_put(ck, cv, px, py, pz, v)
        present[i] = v != MISSING
        if present[i]:
            if TR_FACE_MIDS[i, 0] < 0:
                npm += 1
            else:
                npc += 1
    account_bits(stats, 13, st, b0)
    for q in range(tp_hdr[u, 2]):
        w = tp_se[tp_hdr[u, 3] + q]
        if enc_line_vertex(st, buf, pr, hk, hv, TR_SUB_LINE[w], TR_SUB_M[w], tr_t[t0 + q], ox, oy, oz, S, 1, pexact):
            return 106
    for j in range(tp_hdr[u, 4]):
        dx = tr_c[c0 + j, 0]
        dy = tr_c[c0 + j, 1]
        dz = tr_c[c0 + j, 2]
        eq = 1 if (dx == 0 and dy == 0 and dz == 0) else 0
        enc_bit(st, buf, pr, M.CEQ, eq)
        if eq == 0:
            enc_sint(st, buf, pr, M.CDELTA + 0 * UG, dx)
            enc_sint(st, buf, pr, M.CDELTA + 1 * UG, dy)
            enc_sint(st, buf, pr, M.CDELTA + 2 * UG, dz)
    return 0
