"""numba kernels of the ``changes`` message: encoder and reference decoder (docs/FORMAT.md §4).

Both walk the same symbol sequence; ``web/src/decoder.js`` is a line-by-line port of
:func:`decode_changes_kernel`. Decoder errors are returned as codes (see ``ERRORS``), never raised
inside numba, so the Python wrapper can name them.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..lattice import _compact3, _spread3
from ..octree.cache import hash_get
from . import models as M
from .transitions import (CENT_V as TR_CENT_V, FACE_MIDS as TR_FACE_MIDS, GRID as TR_GRID, MID_FACES as TR_MID_FACES,
                          GRID_V as TR_GRID_V, OPT_ORDER as TR_OPT_ORDER, SAMPLE_G as TR_SAMPLE_G,
                          SUB_LINE as TR_SUB_LINE, SUB_M as TR_SUB_M, pattern_find)
from .rc import (UINT_GROUP as UG, dec_bit, dec_init, dec_sint, dec_tree, dec_uint, enc_bit, enc_flush,
                 enc_sint, enc_tree, enc_uint)

ERRORS = {
    1: "range-coded stream does not start with a 0 byte",
    2: "more cells in the removed-cell tree than the header declares",
    3: "more cells in the added-cell tree than the header declares",
    4: "palette is not strictly increasing or leaves the int16 range",
    5: "palette index out of range",
    6: "corner label index out of range",
    7: "implied (table) cell without two labels or without tables",
    8: "more triangles than the header declares",
    9: "vertex index out of range",
    10: "too many vertices in one cell",
    11: "invalid line id",
    12: "invalid segment selector",
    13: "vertex offset outside its line",
    14: "vertex outside the domain",
    15: "triangle label index out of range",
    16: "patch id out of range or not increasing",
    17: "patch vertex back-reference out of range",
    18: "stream overrun (truncated or corrupt payload)",
    19: "cell count does not match the header",
    20: "triangle count does not match the header",
    21: "patch counts do not match the header",
    22: "invalid cell kind",
    23: "cell level deeper than max_level",
    24: "fan centre without line vertices",
    25: "invalid transition pattern (implied transition cell)",
    # encoder-side
    101: "encoder buffer overflow",
    106: "(internal) vertex positions are not consistent across cells",
    107: "(internal) corner labels are not consistent across cells",
    108: "(internal) an implied-present optional sample is absent",
    109: "(internal) removed cells cannot be coded against the live cells",
    102: "cell set is not an antichain (a cell and its descendant / a duplicate id)",
    103: "a cell has more than 256 distinct vertices",
    104: "value too large to encode",
    105: "label not in palette",
}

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
def _bitlen(x):
    n = 0
    while (x >> n) != 0:
        n += 1
    return n


@njit(cache=True)
def _hslot(key, mask):
    h = key * np.int64(-7046029254386353131)
    return (h ^ (h >> 31)) & mask


@njit(cache=True)
def _hfind(hk, key):
    mask = hk.shape[0] - 1
    s = _hslot(key, mask)
    while hk[s] != -1 and hk[s] != key:
        s = (s + 1) & mask
    return s


CACHE_BITS = 18  # direct-mapped caches of 2**18 entries (docs/FORMAT.md, "Caches")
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
def _slot3(a, b, c):
    return _fold5(a, b, c)


@njit(cache=True)
def _seg_slot(px, py, pz, a):
    return _fold5(px >> 4, py >> 4, pz >> 4) ^ (a << 16)


@njit(cache=True)
def _seg_key(px, py, pz, a):
    return ((((px >> 3) << 19 | (py >> 3)) << 19 | (pz >> 3)) << 2) | a


# ------------------------------------------------------------------ shared cell helpers

@njit(cache=True)
def _classify_vertex(px, py, pz, ox, oy, oz, S):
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
def _centroid(tvi, nt, q, vline, vx, vy, vz, vmark):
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


# ------------------------------------------------------------------ encoder

@njit(cache=True)
def _rctx(r_key, r_lev, N, L, Mc):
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
def _split_extra(ck, cv, N, L, Mc, out, pat):
    """Per child of the split cell (L, Mc): 1 + intersected parent edges at that child's corner when
    all 8 parent corner labels are in the corner cache, else 0; ``pat``: bit j-1 = parent corner
    c^j has another label than corner c (j = 1…7) (FORMAT.md 4.3)."""
    sh = N - L
    x = _compact3(Mc) << sh
    y = _compact3(Mc >> 1) << sh
    z = _compact3(Mc >> 2) << sh
    sz = np.int64(1) << sh
    lab = np.zeros(8, np.int64)
    for c in range(8):
        px = x + (c & 1) * sz
        py = y + ((c >> 1) & 1) * sz
        pz = z + ((c >> 2) & 1) * sz
        key = (px << 34) | (py << 17) | pz
        slot = _slot3(px, py, pz)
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
def _enc_cellset(st, buf, pr, base, N, lev, fkey, n, r_key, r_lev, ck, cv, stats):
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
            rc = _rctx(r_key, r_lev, N, L, Mc)
            if rc == 1:
                b0 = _bits(st)
                enc_bit(st, buf, pr, M.TREE_X + (L * 3 + prevx2) * 3 + prevx, iscell)
                _acct(stats, 17, st, b0)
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
        split = _rctx(r_key, r_lev, N, L, Mc) == 1
        if split:
            _split_extra(ck, cv, N, L, Mc, extra, pat)
        else:
            for c in range(8):
                extra[c] = 0
        count = 0
        b0 = _bits(st)
        for c in range(8):
            ne = 1 if cr1[c] > cr0[c] else 0
            if not (c == 7 and count == 0):
                if extra[c] > 0:
                    enc_bit(st, buf, pr, M.TREE_S + min(count, 2) * 128 + pat[c], ne)
                else:
                    rc = _rctx(r_key, r_lev, N, L + 1, Mc * 8 + c)
                    enc_bit(st, buf, pr, base + 68 + ((((L + 1) * 3 + min(count, 2)) * 4 + rc) * 5), ne)
            count += ne
        _acct(stats, 18 if split else 19, st, b0)
        for c in range(7, -1, -1):
            if cr1[c] > cr0[c]:
                sl[sp] = L + 1
                sm[sp] = Mc * 8 + c
                s0[sp] = cr0[c]
                s1[sp] = cr1[c]
                sp += 1
    return 0



@njit(cache=True)
def _live_ctx(L1, child_live, count, prev):
    return M.TREE_L + (((L1 * 2 + child_live) * 3 + min(count, 2)) * 2 + prev)


@njit(cache=True)
def _enc_removed_live(st, buf, pr, N, lev, fkey, n, lk, lv):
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
                enc_bit(st, buf, pr, _live_ctx(L + 1, cl[c] & 1, count, prev), ne)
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


@njit(cache=True)
def _dec_removed_live(ds, buf, pr, N, out_lev, out_mor, n, lk, lv):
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
                ne[c] = dec_bit(ds, buf, pr, _live_ctx(L + 1, cl[c] & 1, count, prev))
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
def _pal_index(palette, v):
    i = np.searchsorted(palette, v)
    if i < palette.shape[0] and palette[i] == v:
        return i
    return -1


@njit(cache=True)
def _enc_line_vertex(st, buf, pr, hk, hv, line, m, t, ox, oy, oz, S, implied, exact):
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
    key = _seg_key(kx, ky, kz, a)
    s = _seg_slot(kx, ky, kz, a)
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
        g = min(max(_bitlen(seg) - 1 - 4, 0), M.DELTA_GROUPS - 1)
        enc_sint(st, buf, pr, M.VDELTA + g * UG, t - base)
    hk[s] = key
    hv[s] = t_abs
    return 0


@njit(cache=True)
def _choose_m(hk, hv, line, t, ox, oy, oz, S):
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
        key = _seg_key(kx, ky, kz, a)
        s = _seg_slot(kx, ky, kz, a)
        if hk[s] == key and hv[s] == st_a + t:
            return m
    if 8 * t < 3 * S:
        return 1
    if 8 * t > 5 * S:
        return 2
    return 0


# ------------------------------------------------------------------ transition cells and label prediction

MISSING = -32768  # absent sample (octree.cache.MISSING)


@njit(cache=True)
def _cache_get(ck, cv, px, py, pz):
    """(held, label) of lattice point p in the corner cache."""
    key = (px << 34) | (py << 17) | pz
    slot = _slot3(px, py, pz)
    if ck[slot] == key:
        return True, cv[slot]
    return False, 0


@njit(cache=True)
def _cache_put(ck, cv, px, py, pz, v):
    slot = _slot3(px, py, pz)
    ck[slot] = (px << 34) | (py << 17) | pz
    cv[slot] = v


@njit(cache=True)
def _predict(ck, cv, px, py, pz, h):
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
        held, lab = _cache_get(ck, cv, q0, q1, q2)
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


@njit(cache=True)
def _enc_pred(st, buf, pr, typ, cls, pred, pred2, has2, v):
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


@njit(cache=True)
def _dec_pred(ds, buf, pr, typ, cls, pred, pred2, has2):
    """(decoded, label) from the prediction bits."""
    if cls == 0:
        return False, 0
    if dec_bit(ds, buf, pr, M.CPRED + typ * 8 + cls):
        return True, pred
    if has2 and dec_bit(ds, buf, pr, M.CPRED2 + typ * 8 + cls):
        return True, pred2
    return False, 0


@njit(cache=True)
def _nadd(a_key, a_lev, px, py, pz, l1, sz, N):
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
        key = _spread3(qx) | (_spread3(qy) << 1) | (_spread3(qz) << 2)
        j = np.searchsorted(a_key, key)
        if j < a_key.shape[0] and a_key[j] == key and a_lev[j] == l1:
            n += 1
    return n


@njit(cache=True)
def _opt_point(ol0, ol1, ol2, sz, i):
    g = TR_SAMPLE_G[i]
    h = sz >> 1
    return ol0 + TR_GRID[g, 0] * h, ol1 + TR_GRID[g, 1] * h, ol2 + TR_GRID[g, 2] * h


@njit(cache=True)
def _opres_ctx(i, present, npc, npm, a_key, a_lev, px, py, pz, l1, sz, N):
    """Context of the presence bit of uncached optional sample i, or -1: implied present (a midpoint
    on a face whose centre is present). Face centres come first (FORMAT.md 4.4 step 1)."""
    if TR_FACE_MIDS[i, 0] >= 0:  # face centre
        return min(_nadd(a_key, a_lev, px, py, pz, l1, sz, N), 2) + 3 * min(npc, 1)
    if present[TR_MID_FACES[i, 0]] or present[TR_MID_FACES[i, 1]]:
        return -1
    return 6 + 2 * min(_nadd(a_key, a_lev, px, py, pz, l1, sz, N), 2) + min(npm, 1)


@njit(cache=True)
def _hopt(ck, ol0, ol1, ol2, sz):
    """1 if the cell (lattice origin, size) has size >= 2 and an optional point in the corner cache."""
    if sz < 2:
        return 0
    for i in range(8, 26):
        px, py, pz = _opt_point(ol0, ol1, ol2, sz, i)
        if ck[_slot3(px, py, pz)] == ((px << 34) | (py << 17) | pz):
            return 1
    return 0


@njit(cache=True)
def _ranks26(slab, present, rank, dl):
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
def _tr_pattern_ok(present):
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


@njit(cache=True)
def _line_start(line, ox, oy, oz, S):
    return (ox + LINE_START[line, 0] * (S >> 1), oy + LINE_START[line, 1] * (S >> 1),
            oz + LINE_START[line, 2] * (S >> 1))


@njit(cache=True)
def _tr_rule(u, j, hdr, cent, mem, vp, ox, oy, oz, S):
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


@njit(cache=True)
def transition_ranks_kernel(labels, optional, cells, ranks, dls, ok):
    """Patterns of the given cells (corner labels + optional samples); ok = pattern usable."""
    present = np.zeros(26, np.bool_)
    slab = np.zeros(26, np.int64)
    rank = np.zeros(26, np.int64)
    dl = np.zeros(26, np.int64)
    for r in range(cells.shape[0]):
        ci = cells[r]
        for i in range(26):
            v = np.int64(labels[ci, i]) if i < 8 else np.int64(optional[ci, i - 8])
            present[i] = v != MISSING
            slab[i] = v
        ok[r] = 1 if _tr_pattern_ok(present) else 0
        for i in range(8):
            if not present[i]:
                ok[r] = 0
        n = _ranks26(slab, present, rank, dl)
        for i in range(26):
            ranks[r, i] = rank[i]
            dls[r, i] = dl[i] if i < n else 0


@njit(cache=True)
def transition_verify_kernel(N, cells, tid, dls, lev, mor, offsets, tris, front, back, hdr, tri, se, cent, mem,
                             t_off, t_out, c_off, c_out, ok):
    """Per candidate cell: does the decoder's reconstruction (FORMAT.md 4.4 steps 3–5) give exactly
    the cell's triangles? Fills the sub-edge offsets t (line units) and centroid corrections."""
    vp = np.zeros((TR_GRID_V, 3), np.int64)
    vset = np.zeros(TR_GRID_V, np.int64)
    cp = np.zeros((64 * 3, 3), np.int64)
    cset = np.zeros(64 * 3, np.int64)
    for r in range(cells.shape[0]):
        ci = cells[r]
        u = tid[r]
        ok[r] = 0
        if u < 0 or hdr[u, 0] < 0 or hdr[u, 0] > M.MAX_TRANSITION_TRIS:
            continue
        nt = hdr[u, 0]
        t0 = offsets[ci]
        if offsets[ci + 1] - t0 != nt:
            continue
        sh = N - lev[ci]
        ox = _compact3(mor[ci]) << sh << 5
        oy = _compact3(mor[ci] >> 1) << sh << 5
        oz = _compact3(mor[ci] >> 2) << sh << 5
        S = np.int64(32) << sh
        if S < 64:
            continue
        for v in range(TR_GRID_V):
            vset[v] = 0
        ncent = hdr[u, 4]
        if ncent > cp.shape[0]:
            continue
        for j in range(ncent):
            cset[j] = 0
        good = True
        for j in range(nt):
            row = hdr[u, 1] + j
            b_ = dls[r, tri[row, 3]]
            f_ = -4 if tri[row, 4] < 0 else dls[r, tri[row, 4]]
            if np.int64(back[t0 + j]) != b_ or np.int64(front[t0 + j]) != f_:
                good = False
                break
            for w in range(3):
                v = tri[row, w]
                px = np.int64(tris[t0 + j, w, 0])
                py = np.int64(tris[t0 + j, w, 1])
                pz = np.int64(tris[t0 + j, w, 2])
                if v < TR_GRID_V:
                    if vset[v]:
                        if vp[v, 0] != px or vp[v, 1] != py or vp[v, 2] != pz:
                            good = False
                    else:
                        line = TR_SUB_LINE[v]
                        a = LINE_AXIS[line]
                        s0, s1, s2 = _line_start(line, ox, oy, oz, S)
                        if a == 0:
                            t = px - s0
                            on = py == s1 and pz == s2
                        elif a == 1:
                            t = py - s1
                            on = px == s0 and pz == s2
                        else:
                            t = pz - s2
                            on = px == s0 and py == s1
                        if not on or t < 0 or t > S:
                            good = False
                        vset[v] = 1
                        vp[v, 0] = px
                        vp[v, 1] = py
                        vp[v, 2] = pz
                elif v < TR_CENT_V:
                    g = v - TR_GRID_V
                    if (px != ox + TR_GRID[g, 0] * (S >> 1) or py != oy + TR_GRID[g, 1] * (S >> 1)
                            or pz != oz + TR_GRID[g, 2] * (S >> 1)):
                        good = False
                else:
                    c = v - TR_CENT_V
                    if c >= ncent:
                        good = False
                    elif cset[c]:
                        if cp[c, 0] != px or cp[c, 1] != py or cp[c, 2] != pz:
                            good = False
                    else:
                        cset[c] = 1
                        cp[c, 0] = px
                        cp[c, 1] = py
                        cp[c, 2] = pz
                if not good:
                    break
            if not good:
                break
        if not good:
            continue
        nse = hdr[u, 2]
        if t_off[ci + 1] - t_off[ci] != nse or c_off[ci + 1] - c_off[ci] != ncent:
            continue
        for q in range(nse):
            v = se[hdr[u, 3] + q]
            if not vset[v]:
                good = False
                break
            line = TR_SUB_LINE[v]
            s0, s1, s2 = _line_start(line, ox, oy, oz, S)
            a = LINE_AXIS[line]
            t_out[t_off[ci] + q] = vp[v, a] - (s0, s1, s2)[a]
        for c in range(ncent):
            if not good or not cset[c]:
                good = False
                break
            for m_ in range(cent[hdr[u, 5] + c, 0]):
                w_ = mem[cent[hdr[u, 5] + c, 1] + m_]
                if w_ < TR_GRID_V and not vset[w_]:
                    good = False
            if not good:
                break
            rx, ry, rz = _tr_rule(u, c, hdr, cent, mem, vp, ox, oy, oz, S)
            if not (ox <= cp[c, 0] <= ox + S and oy <= cp[c, 1] <= oy + S and oz <= cp[c, 2] <= oz + S):
                good = False
                break
            c_out[c_off[ci] + c, 0] = cp[c, 0] - rx
            c_out[c_off[ci] + c, 1] = cp[c, 1] - ry
            c_out[c_off[ci] + c, 2] = cp[c, 2] - rz
        ok[r] = 1 if good else 0


@njit(cache=True)
def _tr_cache_ok(ck, cv, ol0, ol1, ol2, sz, optrow, sk, sv, ss):
    """Dry run of the samples step: every cached optional point must be a present sample with the
    cached label (the cache is left as it was)."""
    nsave = 0
    good = True
    for idx in range(18):
        i = TR_OPT_ORDER[idx]
        px, py, pz = _opt_point(ol0, ol1, ol2, sz, i)
        key = (px << 34) | (py << 17) | pz
        slot = _slot3(px, py, pz)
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




ACCOUNT = {8: "tree_removed", 9: "tree_added", 10: "corner_labels", 11: "kind_mode", 12: "binary_vertices",
           13: "transition_samples", 14: "transition_vertices", 15: "explicit_cells", 16: "patches"}
ACCOUNT_DETAIL = {17: "tree_added_readded_or_split", 18: "tree_added_split_children", 19: "tree_other_children"}


@njit(cache=True)
def _bits(st):
    """Information coded so far, in bits (up to a constant): output bytes + pending, minus log2(range)."""
    return 8.0 * (st[4] + st[3]) - np.log2(float(st[1]))


@njit(cache=True)
def _acct(stats, i, st, b0):
    b = _bits(st)
    stats[i] += np.int64(1000.0 * (b - b0))
    return b

@njit(cache=True)
def _enc_transition(stats, st, buf, pr, ck, cv, hk, hv, ol0, ol1, ol2, sz, ox, oy, oz, S, optrow, palette, pbits,
                    tp_hdr, tp_se, u, tr_t, t0, tr_c, c0, pexact, a_key, a_lev, L, N):
    """Samples, sub-edge vertices and centroids of an implied transition cell (FORMAT.md 4.4)."""
    b0 = _bits(st)
    npm = 0
    npc = 0
    present = np.zeros(26, np.bool_)
    for i in range(8):
        present[i] = True
    for idx in range(18):
        i = TR_OPT_ORDER[idx]
        px, py, pz = _opt_point(ol0, ol1, ol2, sz, i)
        v = np.int64(optrow[i - 8])
        held, _ = _cache_get(ck, cv, px, py, pz)
        if not held:
            ctx = _opres_ctx(i, present, npc, npm, a_key, a_lev, px, py, pz, L + 1, sz, N)
            if ctx >= 0:
                enc_bit(st, buf, pr, M.OPRES + ctx, 1 if v != MISSING else 0)
            elif v == MISSING:
                return 108  # (internal) an implied-present midpoint is absent: checked by the prepass
            if v != MISSING:
                cls, pred, pred2, has2 = _predict(ck, cv, px, py, pz, sz >> 1)
                if not _enc_pred(st, buf, pr, 1, cls, pred, pred2, has2, v):
                    pi = _pal_index(palette, v)
                    if pi < 0:
                        return 105
                    enc_tree(st, buf, pr, M.OPAL, pbits, pi)
                _cache_put(ck, cv, px, py, pz, v)
        present[i] = v != MISSING
        if present[i]:
            if TR_FACE_MIDS[i, 0] < 0:
                npm += 1
            else:
                npc += 1
    _acct(stats, 13, st, b0)
    for q in range(tp_hdr[u, 2]):
        w = tp_se[tp_hdr[u, 3] + q]
        if _enc_line_vertex(st, buf, pr, hk, hv, TR_SUB_LINE[w], TR_SUB_M[w], tr_t[t0 + q], ox, oy, oz, S, 1, pexact):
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


@njit(cache=True, nogil=True)  # seconds on a large frame: the event loop runs meanwhile
def encode_changes_kernel(buf, N, r_lev, r_key, a_lev, a_key, a_mor, a_perm, kind, labels, offsets, tris,
                          front, back, palette, use_tables, tri_count, tri_edges,
                          pr_lev, pr_mor, pr_face, pa_lev, pa_mor, pa_face, pa_perm, p_offsets, p_tris,
                          p_front, p_back, flags, tr_ok, tr_tid, optional, tr_toff, tr_t, tr_coff, tr_c,
                          tp_hdr, tp_se, lk, lv, pr, ck, cv, hk, hv):
    lexact = (flags & 2) != 0
    pexact = (flags & 4) != 0
    sk = np.zeros(18, np.int64)
    sv = np.zeros(18, np.int64)
    ss = np.zeros(18, np.int64)
    st = np.zeros(6, np.int64)
    st[1] = 0xFFFFFFFF
    st[3] = 1
    stats = np.zeros(24, np.int64)  # implied, explicit, free vertices, implied transition cells, bytes after:
    # palette, trees, cells; centroid vertices; then millibits per part (see ACCOUNT)
    P = palette.shape[0]
    pbits = _bitlen(P - 1) if P > 1 else 0
    # palette
    enc_uint(st, buf, pr, M.PAL, P)
    for i in range(P):
        if i == 0:
            enc_sint(st, buf, pr, M.PAL, np.int64(palette[0]))
        else:
            enc_uint(st, buf, pr, M.PAL, np.int64(palette[i]) - np.int64(palette[i - 1]) - 1)
    stats[4] = st[4]
    z0 = np.zeros(0, np.int64)
    b0 = _bits(st)
    if (flags & 16) != 0:
        err = _enc_removed_live(st, buf, pr, N, r_lev, r_key, r_lev.shape[0], lk, lv)
    else:
        err = _enc_cellset(st, buf, pr, M.TREE_R, N, r_lev, r_key, r_lev.shape[0], z0, z0, ck, cv, stats)
    if err:
        return err, st, stats
    b1 = _acct(stats, 8, st, b0)
    err = _enc_cellset(st, buf, pr, M.TREE_A, N, a_lev, a_key, a_lev.shape[0], r_key, r_lev, ck, cv, stats)
    if err:
        return err, st, stats
    b1 = _acct(stats, 9, st, b1)
    stats[5] = st[4]
    prev_kind = 0
    run = np.zeros(8, np.int64)
    lst = np.zeros(8, np.int64)
    edge_t = np.zeros(12, np.int64)
    vx = np.zeros(256, np.int64)
    vy = np.zeros(256, np.int64)
    vz = np.zeros(256, np.int64)
    vline = np.zeros(256, np.int64)
    vt = np.zeros(256, np.int64)
    vmark = np.zeros(256, np.int64)
    maxnt = 1
    for ci_ in range(a_lev.shape[0]):
        maxnt = max(maxnt, offsets[ci_ + 1] - offsets[ci_])
    tvi = np.zeros(3 * maxnt, np.int64)
    for s in range(a_lev.shape[0]):
        ci = a_perm[s]
        L = a_lev[s]
        mor = a_mor[s]
        sh = N - L
        ox = _compact3(mor) << sh << 5
        oy = _compact3(mor >> 1) << sh << 5
        oz = _compact3(mor >> 2) << sh << 5
        S = np.int64(32) << sh
        # corner labels: known lattice points cost ~0 bits, others are coded against the cell's labels
        kk = 0
        ol0 = ox >> 5
        ol1 = oy >> 5
        ol2 = oz >> 5
        sz = np.int64(1) << sh
        b1 = _bits(st)
        for c in range(8):
            key = ((ol0 + (c & 1) * sz) << 34) | ((ol1 + ((c >> 1) & 1) * sz) << 17) | (ol2 + ((c >> 2) & 1) * sz)
            slot = _slot3(ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz, ol2 + ((c >> 2) & 1) * sz)
            v = np.int64(labels[ci, c])
            done = False
            if ck[slot] == key:
                ok = 1 if cv[slot] == v else 0
                if lexact:
                    if ok == 0:
                        return 107, st, stats
                    done = True
                else:
                    enc_bit(st, buf, pr, M.CKNOWN + min(kk, 2), ok)
                    done = ok == 1
            if not done:
                cls, pred, pred2, has2 = _predict(ck, cv, ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz,
                                                  ol2 + ((c >> 2) & 1) * sz, sz)
                # corners: only all-agreeing parents predict (class odd); else the cell's run codes better
                done = _enc_pred(st, buf, pr, 0, cls if (cls & 1) else 0, pred, pred2, has2, v)
            q = -1
            for u in range(kk):
                if run[u] == v:
                    q = u
                    break
            if not done:
                if kk > 0:
                    enc_bit(st, buf, pr, M.CINLIST + min(kk, 4) - 1, 1 if q >= 0 else 0)
                if q >= 0:
                    enc_tree(st, buf, pr, M.CLIDX + (kk - 1) * 8, 3, q)
                else:
                    pi = _pal_index(palette, v)
                    if pi < 0:
                        return 105, st, stats
                    enc_tree(st, buf, pr, M.CPAL + (1 if kk > 0 else 0) * M.MAX_PALETTE, pbits, pi)
            if q < 0:
                run[kk] = v
                kk += 1
            ck[slot] = key
            cv[slot] = v
        nl = kk
        for q in range(nl):
            lst[q] = run[q]
        for q in range(1, nl):
            u = q
            while u > 0 and lst[u - 1] > lst[u]:
                tmp = lst[u]
                lst[u] = lst[u - 1]
                lst[u - 1] = tmp
                u -= 1
        k = np.int64(kind[ci])
        b1 = _acct(stats, 10, st, b1)
        hopt = _hopt(ck, ol0, ol1, ol2, sz)
        enc_tree(st, buf, pr, M.KIND + ((hopt * 3 + min(nl, 3) - 1) * 4 + prev_kind) * 4, 2, k)
        prev_kind = k
        t0 = offsets[ci]
        t1 = offsets[ci + 1]
        implied = 0
        if use_tables and k == 3:
            ok = tr_ok[ci] == 1 and _tr_cache_ok(ck, cv, ol0, ol1, ol2, sz, optional[ci], sk, sv, ss)
            enc_bit(st, buf, pr, M.MODE + 3, 1 if ok else 0)
            if ok:
                implied = 2
        elif use_tables and nl == 2:
            A = lst[0]
            B = lst[1]
            case = 0
            for c in range(8):
                if labels[ci, c] == A:
                    case |= 1 << c
            idx = case * 64 + 63
            nt = np.int64(tri_count[idx])
            ok = (t1 - t0) == nt
            for e in range(12):
                edge_t[e] = -1
            j = 0
            while ok and j < nt:
                if front[t0 + j] != B or back[t0 + j] != A:
                    ok = False
                    break
                for vv in range(3):
                    e = tri_edges[idx, j, vv]
                    a = e // 4
                    jj = e % 4
                    rel0 = np.int64(tris[t0 + j, vv, 0]) - ox
                    rel1 = np.int64(tris[t0 + j, vv, 1]) - oy
                    rel2 = np.int64(tris[t0 + j, vv, 2]) - oz
                    rel = (rel0, rel1, rel2)
                    if a == 0:
                        b, cax = 1, 2
                    elif a == 1:
                        b, cax = 0, 2
                    else:
                        b, cax = 0, 1
                    if rel[b] != (jj & 1) * S or rel[cax] != (jj >> 1) * S or rel[a] < 0 or rel[a] > S:
                        ok = False
                        break
                    if edge_t[e] == -1:
                        edge_t[e] = rel[a]
                    elif edge_t[e] != rel[a]:
                        ok = False
                        break
                j += 1
            implied = 1 if ok else 0
            enc_bit(st, buf, pr, M.MODE + k, implied)
        b1 = _acct(stats, 11, st, b1)
        if implied == 2:
            stats[3] += 1
            err = _enc_transition(stats, st, buf, pr, ck, cv, hk, hv, ol0, ol1, ol2, sz, ox, oy, oz, S, optional[ci],
                                  palette, pbits, tp_hdr, tp_se, tr_tid[ci], tr_t, tr_toff[ci], tr_c, tr_coff[ci], pexact,
                                  a_key, a_lev, L, N)
            if err:
                return err, st, stats
            b1 = _acct(stats, 14, st, b1)
        elif implied:
            stats[0] += 1
            seen = 0
            for j in range(nt):
                for vv in range(3):
                    e = tri_edges[idx, j, vv]
                    if (seen >> e) & 1:
                        continue
                    seen |= 1 << e
                    if _enc_line_vertex(st, buf, pr, hk, hv, e, 0, edge_t[e], ox, oy, oz, S, 1, pexact):
                        return 106, st, stats
            b1 = _acct(stats, 12, st, b1)
        else:
            stats[1] += 1
            nt = t1 - t0
            enc_uint(st, buf, pr, M.NT + k * UG, nt)
            # pre-pass: distinct vertices (first-use order), their lines, centroid placeholders
            cnt = 0
            for j in range(nt):
                for vv in range(3):
                    px = np.int64(tris[t0 + j, vv, 0])
                    py = np.int64(tris[t0 + j, vv, 1])
                    pz = np.int64(tris[t0 + j, vv, 2])
                    found = -1
                    for q in range(cnt):
                        if vx[q] == px and vy[q] == py and vz[q] == pz:
                            found = q
                            break
                    if found < 0:
                        if cnt == M.MAX_CELL_VERTICES:
                            return 103, st, stats
                        vx[cnt] = px
                        vy[cnt] = py
                        vz[cnt] = pz
                        vline[cnt], vt[cnt] = _classify_vertex(px, py, pz, ox, oy, oz, S)
                        found = cnt
                        cnt += 1
                    tvi[3 * j + vv] = found
            for q in range(cnt):
                if vline[q] == M.FREE_LINE:
                    cx, cy, cz, n_ = _centroid(tvi, nt, q, vline, vx, vy, vz, vmark)
                    if n_ > 0:
                        cx = min(max(cx, ox + 1), ox + S - 1)
                        cy = min(max(cy, oy + 1), oy + S - 1)
                        cz = min(max(cz, oz + 1), oz + S - 1)
                        if cx == vx[q] and cy == vy[q] and cz == vz[q]:
                            vline[q] = M.CENTROID_LINE
            pf = lst[nl - 1]
            pb = lst[0]
            cnt2 = 0
            prevline = 26
            for j in range(nt):
                for vv in range(3):
                    q = tvi[3 * j + vv]
                    isnew = 1 if q == cnt2 else 0
                    if cnt2 > 0:
                        sym = 0
                        if isnew == 0:
                            sym = 4
                            if j > 0:
                                for u in range(3):
                                    if tvi[3 * (j - 1) + u] == q:
                                        sym = 1 + u
                                        break
                        enc_tree(st, buf, pr, M.VREF + (vv + (3 if j > 0 else 0)) * 8, 3, sym)
                        if sym == 4:
                            nb = _bitlen(cnt2 - 1)
                            enc_tree(st, buf, pr, M.VIDX + (vv * 9 + nb) * 256, nb, q)
                    if isnew == 0:
                        continue
                    cnt2 += 1
                    line = vline[q]
                    enc_tree(st, buf, pr, M.LINE + (k * 27 + prevline) * 32, 5, line)
                    prevline = line
                    if line < M.N_LINES:
                        t = vt[q]
                        m = _choose_m(hk, hv, line, t, ox, oy, oz, S)
                        enc_tree(st, buf, pr, M.MSEL + line * 4, 2, m)
                        if _enc_line_vertex(st, buf, pr, hk, hv, line, m, t, ox, oy, oz, S, 0, pexact):
                            return 106, st, stats
                    elif line == M.FREE_LINE:
                        stats[2] += 1
                        enc_sint(st, buf, pr, M.FREE + 0 * UG, vx[q] - ox - (S >> 1))
                        enc_sint(st, buf, pr, M.FREE + 1 * UG, vy[q] - oy - (S >> 1))
                        enc_sint(st, buf, pr, M.FREE + 2 * UG, vz[q] - oz - (S >> 1))
                    else:
                        stats[7] += 1
                f_ = np.int64(front[t0 + j])
                b_ = np.int64(back[t0 + j])
                same = 1 if (f_ == pf and b_ == pb) else 0
                enc_bit(st, buf, pr, M.TLSAME + k, same)
                if same == 0:
                    for w in range(2):
                        v = f_ if w == 0 else b_
                        ci_ = 15
                        for q in range(nl):
                            if lst[q] == v:
                                ci_ = q
                                break
                        if ci_ == 15:
                            if v == -4:
                                ci_ = nl
                            elif v == -3:
                                ci_ = nl + 1
                        enc_tree(st, buf, pr, M.TLIDX + w * 16, 4, ci_)
                        if ci_ == 15:
                            pi = _pal_index(palette, v)
                            if pi < 0:
                                return 105, st, stats
                            enc_tree(st, buf, pr, M.TLPAL + w * M.MAX_PALETTE, pbits, pi)
                pf = f_
                pb = b_
            b1 = _acct(stats, 15, st, b1)
    stats[6] = st[4]
    b1 = _bits(st)
    # ---- boundary patches
    for part in range(2):
        if part == 0:
            plev, pmor, pface = pr_lev, pr_mor, pr_face
        else:
            plev, pmor, pface = pa_lev, pa_mor, pa_face
        prev_l = -1
        prev_m = 0
        for i in range(plev.shape[0]):
            enc_tree(st, buf, pr, M.PLEVEL, 5, plev[i])
            if plev[i] == prev_l:
                d = pmor[i] - prev_m
                enc_uint(st, buf, pr, M.PMORTON, d)
                enc_tree(st, buf, pr, M.PFACE + (8 if d == 0 else 0), 3, pface[i])
            else:
                enc_uint(st, buf, pr, M.PMORTON + UG, pmor[i])
                enc_tree(st, buf, pr, M.PFACE, 3, pface[i])
            prev_l = plev[i]
            prev_m = pmor[i]
    # added patch triangles
    maxpt = 1
    for i in range(pa_lev.shape[0]):
        pi_ = pa_perm[i]
        maxpt = max(maxpt, p_offsets[pi_ + 1] - p_offsets[pi_])
    pcap = 16
    while pcap < 8 * maxpt:
        pcap *= 2
    pk = np.full(pcap, -1, np.int64)
    pkx = np.zeros(pcap, np.int64)
    pky = np.zeros(pcap, np.int64)
    pkz = np.zeros(pcap, np.int64)
    pki = np.zeros(pcap, np.int64)
    used = np.zeros(pcap, np.int64)
    ppx = np.zeros(3, np.int64)
    ppy = np.zeros(3, np.int64)
    ppz = np.zeros(3, np.int64)
    cpx = np.zeros(3, np.int64)
    cpy = np.zeros(3, np.int64)
    cpz = np.zeros(3, np.int64)
    for i in range(pa_lev.shape[0]):
        pi_ = pa_perm[i]
        t0 = p_offsets[pi_]
        t1 = p_offsets[pi_ + 1]
        L = pa_lev[i]
        mor = pa_mor[i]
        sh = N - L
        rx = _compact3(mor) << sh << 5
        ry = _compact3(mor >> 1) << sh << 5
        rz = _compact3(mor >> 2) << sh << 5
        enc_uint(st, buf, pr, M.PNT, t1 - t0)
        gran = 0
        if t1 > t0:  # granularity: every coordinate (and the root origin) is a multiple of 2^gran
            acc = rx | ry | rz
            for j in range(t0, t1):
                for vv in range(3):
                    acc |= np.int64(p_tris[j, vv, 0]) | np.int64(p_tris[j, vv, 1]) | np.int64(p_tris[j, vv, 2])
            while gran < 15 and ((acc >> gran) & 1) == 0:
                gran += 1
            enc_tree(st, buf, pr, M.PGRAN, 4, gran)
        nused = 0
        cnt = 0
        lx, ly, lz = rx, ry, rz
        pb = 0
        mask = pcap - 1
        for j in range(t1 - t0):
            qx, qy, qz = lx, ly, lz
            for vv in range(3):
                px = np.int64(p_tris[t0 + j, vv, 0])
                py = np.int64(p_tris[t0 + j, vv, 1])
                pz = np.int64(p_tris[t0 + j, vv, 2])
                key = (px * 4194304 + py) * 4194304 + pz
                s = _hslot(key, mask)
                found = -1
                while pk[s] != -1:
                    if pkx[s] == px and pky[s] == py and pkz[s] == pz:
                        found = pki[s]
                        break
                    s = (s + 1) & mask
                if cnt > 0:
                    sym = 0
                    if found >= 0:
                        sym = 4
                        if j > 0:
                            for u in range(3):
                                if ppx[u] == px and ppy[u] == py and ppz[u] == pz:
                                    sym = 1 + u
                                    break
                    enc_tree(st, buf, pr, M.PREF + (vv + (3 if j > 0 else 0)) * 8, 3, sym)
                    if sym == 4:
                        enc_uint(st, buf, pr, M.PBACK + vv * UG, cnt - 1 - found)
                if found >= 0:
                    pass
                else:
                    enc_sint(st, buf, pr, M.PCOORD + 0 * UG, (px - qx) >> gran)
                    enc_sint(st, buf, pr, M.PCOORD + 1 * UG, (py - qy) >> gran)
                    enc_sint(st, buf, pr, M.PCOORD + 2 * UG, (pz - qz) >> gran)
                    pk[s] = 1
                    pkx[s] = px
                    pky[s] = py
                    pkz[s] = pz
                    pki[s] = cnt
                    used[nused] = s
                    nused += 1
                    cnt += 1
                    lx, ly, lz = px, py, pz
                qx, qy, qz = px, py, pz
                cpx[vv] = px
                cpy[vv] = py
                cpz[vv] = pz
            for u in range(3):
                ppx[u] = cpx[u]
                ppy[u] = cpy[u]
                ppz[u] = cpz[u]
            b_ = np.int64(p_back[t0 + j])
            f_ = np.int64(p_front[t0 + j])
            bs = 0
            if j > 0:
                bs = 1 if b_ == pb else 0
                enc_bit(st, buf, pr, M.PBSAME, bs)
            if bs == 0:
                pi2 = _pal_index(palette, b_)
                if pi2 < 0:
                    return 105, st, stats
                enc_tree(st, buf, pr, M.PLPAL + M.MAX_PALETTE, pbits, pi2)
            pb = b_
            fo = 1 if f_ == -3 else 0
            enc_bit(st, buf, pr, M.PFOUT, fo)
            if fo == 0:
                pi2 = _pal_index(palette, f_)
                if pi2 < 0:
                    return 105, st, stats
                enc_tree(st, buf, pr, M.PLPAL, pbits, pi2)
        for q in range(nused):
            pk[used[q]] = -1
    b1 = _acct(stats, 16, st, b1)
    enc_flush(st, buf)
    if st[5]:
        return 101, st, stats
    return 0, st, stats


# ------------------------------------------------------------------ decoder

@njit(cache=True)
def _dec_cellset(ds, buf, pr, base, N, out_lev, out_mor, n, r_key, r_lev, ck, cv):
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
            rc = _rctx(r_key, r_lev, N, L, Mc)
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
        if _rctx(r_key, r_lev, N, L, Mc) == 1:
            _split_extra(ck, cv, N, L, Mc, extra, pat)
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
                    rc = _rctx(r_key, r_lev, N, L + 1, Mc * 8 + c)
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
def _dec_line_vertex(ds, buf, pr, hk, hv, line, m, ox, oy, oz, S, implied, exact):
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
    key = _seg_key(kx, ky, kz, a)
    s = _seg_slot(kx, ky, kz, a)
    t = -1
    if hk[s] == key:
        if exact or dec_bit(ds, buf, pr, M.VSAME + implied * 2 + (1 if m != 0 else 0)):
            t = hv[s] - s_a
    if t < 0:
        g = min(max(_bitlen(seg) - 1 - 4, 0), M.DELTA_GROUPS - 1)
        t = base + dec_sint(ds, buf, pr, M.VDELTA + g * UG)
    if t < 0 or t > S:
        return -1
    hk[s] = key
    hv[s] = s_a + t
    return t


@njit(cache=True)
def decode_changes_kernel(buf, start, N, n_rem, n_add, n_tri, n_prem, n_padd, n_ptri, n_pal, flags,
                          tri_count, tri_edges,
                          r_lev, r_mor, a_lev, a_mor, kind, labels, offsets, tris, front, back,
                          prr_lev, prr_mor, prr_face, pa_lev, pa_mor, pa_face, p_offsets, p_tris, p_front,
                          p_back, palette, optional, tp_hdr, tp_tri, tp_se, tp_cent, tp_mem, tp_pats, tp_hs,
                          rs, need, lk, lv, pr, ck, cv, hk, hv):
    """Returns 0, an error code, or -7: the topology of pattern ``need`` is unknown — add it to the
    tables and call again with the same arrays (``rs`` holds where to resume)."""
    use_tables = (flags & 1) != 0
    lexact = (flags & 2) != 0
    pexact = (flags & 4) != 0
    ds = np.zeros(4, np.int64)
    resume = rs[0] == 1
    s0 = 0
    if not resume:
        if not dec_init(ds, buf, start):
            return 1
        P = dec_uint(ds, buf, pr, M.PAL)
        if P != n_pal or P > M.MAX_PALETTE:
            return 4
        for i in range(P):
            if i == 0:
                v = dec_sint(ds, buf, pr, M.PAL)
            else:
                v = np.int64(palette[i - 1]) + 1 + dec_uint(ds, buf, pr, M.PAL)
            if v < -32768 or v > 32767:
                return 4
            palette[i] = v
            if ds[3] > 8:
                return 18
        z0 = np.zeros(0, np.int64)
        if (flags & 16) != 0:
            err = _dec_removed_live(ds, buf, pr, N, r_lev, r_mor, n_rem, lk, lv)
        else:
            err = _dec_cellset(ds, buf, pr, M.TREE_R, N, r_lev, r_mor, n_rem, z0, z0, ck, cv)
        if err:
            return 2 if err < 0 else err
        r_key = r_mor << (3 * (N - r_lev))
        err = _dec_cellset(ds, buf, pr, M.TREE_A, N, a_lev, a_mor, n_add, r_key, r_lev, ck, cv)
        if err:
            return 3 if err < 0 else err
    else:
        P = n_pal
        for i in range(4):
            ds[i] = rs[4 + i]
        s0 = rs[1]
    pbits = _bitlen(P - 1) if P > 1 else 0
    a_key = a_mor << (3 * (N - a_lev))
    prev_kind = 0 if not resume else rs[3]
    vp = np.zeros((TR_GRID_V, 3), np.int64)
    cp = np.zeros((64, 3), np.int64)
    present = np.zeros(26, np.bool_)
    slab = np.zeros(26, np.int64)
    rank = np.zeros(26, np.int64)
    dl = np.zeros(26, np.int64)
    pat = np.zeros(26, np.uint8)
    run = np.zeros(8, np.int64)
    lst = np.zeros(10, np.int64)
    edge_t = np.zeros(12, np.int64)
    vx = np.zeros(256, np.int64)
    vy = np.zeros(256, np.int64)
    vz = np.zeros(256, np.int64)
    dom = np.int64(32) << N
    vline = np.zeros(256, np.int64)
    vmark = np.zeros(256, np.int64)
    tvi = np.zeros(3 * n_tri + 3, np.int64)
    T = 0 if not resume else rs[2]
    offsets[0] = 0
    for s in range(s0, n_add):
        if ds[3] > 8:
            return 18
        headless = resume and s == s0  # resuming this cell after its samples (the pattern is now known)
        L = a_lev[s]
        mor = a_mor[s]
        sh = N - L
        ox = _compact3(mor) << sh << 5
        oy = _compact3(mor >> 1) << sh << 5
        oz = _compact3(mor >> 2) << sh << 5
        S = np.int64(32) << sh
        kk = 0
        ol0 = ox >> 5
        ol1 = oy >> 5
        ol2 = oz >> 5
        sz = np.int64(1) << sh
        for c in range(8):
            if headless:
                v = np.int64(labels[s, c])
                isnew = True
                for u in range(kk):
                    if run[u] == v:
                        isnew = False
                        break
                if isnew:
                    run[kk] = v
                    kk += 1
                continue
            key = ((ol0 + (c & 1) * sz) << 34) | ((ol1 + ((c >> 1) & 1) * sz) << 17) | (ol2 + ((c >> 2) & 1) * sz)
            slot = _slot3(ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz, ol2 + ((c >> 2) & 1) * sz)
            done = False
            v = 0
            if ck[slot] == key:
                if lexact or dec_bit(ds, buf, pr, M.CKNOWN + min(kk, 2)):
                    v = cv[slot]
                    done = True
            if not done:
                cls, pred, pred2, has2 = _predict(ck, cv, ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz,
                                                  ol2 + ((c >> 2) & 1) * sz, sz)
                done, v = _dec_pred(ds, buf, pr, 0, cls if (cls & 1) else 0, pred, pred2, has2)
            if not done:
                inl = 0
                if kk > 0:
                    inl = dec_bit(ds, buf, pr, M.CINLIST + min(kk, 4) - 1)
                if inl:
                    q = dec_tree(ds, buf, pr, M.CLIDX + (kk - 1) * 8, 3)
                    if q >= kk:
                        return 6
                    v = run[q]
                else:
                    q = dec_tree(ds, buf, pr, M.CPAL + (1 if kk > 0 else 0) * M.MAX_PALETTE, pbits)
                    if q >= P:
                        return 5
                    v = np.int64(palette[q])
            isnew = True
            for u in range(kk):
                if run[u] == v:
                    isnew = False
                    break
            if isnew:
                run[kk] = v
                kk += 1
            ck[slot] = key
            cv[slot] = v
            labels[s, c] = v
        nl = kk
        for q in range(nl):
            lst[q] = run[q]
        for q in range(1, nl):
            u = q
            while u > 0 and lst[u - 1] > lst[u]:
                tmp = lst[u]
                lst[u] = lst[u - 1]
                lst[u - 1] = tmp
                u -= 1
        lst[nl] = -4
        lst[nl + 1] = -3
        if headless:
            k = np.int64(kind[s])
            implied = 2
        else:
            hopt = _hopt(ck, ol0, ol1, ol2, sz)
            k = dec_tree(ds, buf, pr, M.KIND + ((hopt * 3 + min(nl, 3) - 1) * 4 + prev_kind) * 4, 2)
            kind[s] = k
            implied = 0
            if use_tables and k == 3:
                implied = 2 if dec_bit(ds, buf, pr, M.MODE + 3) else 0
            elif use_tables and nl == 2:
                implied = dec_bit(ds, buf, pr, M.MODE + k)
        prev_kind = k
        if implied == 2:
            # ---- implied transition cell: samples, pattern -> topology, vertices, centroids, triangles
            if sz < 2:
                return 25
            for i in range(8):
                present[i] = True
                slab[i] = labels[s, i]
            if not headless:
                npm = 0
                npc = 0
                for idx in range(18):
                    i = TR_OPT_ORDER[idx]
                    px, py, pz = _opt_point(ol0, ol1, ol2, sz, i)
                    held, v = _cache_get(ck, cv, px, py, pz)
                    if not held:
                        ctx = _opres_ctx(i, present, npc, npm, a_key, a_lev, px, py, pz, L + 1, sz, N)
                        if ctx < 0 or dec_bit(ds, buf, pr, M.OPRES + ctx):
                            held = True
                            cls, pred, pred2, has2 = _predict(ck, cv, px, py, pz, sz >> 1)
                            done, v = _dec_pred(ds, buf, pr, 1, cls, pred, pred2, has2)
                            if not done:
                                q = dec_tree(ds, buf, pr, M.OPAL, pbits)
                                if q >= P:
                                    return 5
                                v = np.int64(palette[q])
                            _cache_put(ck, cv, px, py, pz, v)
                    present[i] = held
                    slab[i] = v if held else 0
                    optional[s, i - 8] = v if held else MISSING
                    if held:
                        if TR_FACE_MIDS[i, 0] < 0:
                            npm += 1
                        else:
                            npc += 1
                if ds[3] > 8:
                    return 18
            else:
                for i in range(8, 26):
                    present[i] = optional[s, i - 8] != MISSING
                    slab[i] = optional[s, i - 8]
            if not _tr_pattern_ok(present):
                return 25
            nd = _ranks26(slab, present, rank, dl)
            for i in range(26):
                pat[i] = rank[i]
            u = pattern_find(tp_hs, tp_pats, pat)
            if u < 0:
                for i in range(26):
                    need[i] = pat[i]
                rs[0] = 1
                rs[1] = s
                rs[2] = T
                rs[3] = k
                for i in range(4):
                    rs[4 + i] = ds[i]
                return -7
            nt = tp_hdr[u, 0]
            if nt < 0 or nt > M.MAX_TRANSITION_TRIS:
                return 25
            if T + nt > n_tri:
                return 8
            for q in range(tp_hdr[u, 2]):
                w = tp_se[tp_hdr[u, 3] + q]
                line = TR_SUB_LINE[w]
                t = _dec_line_vertex(ds, buf, pr, hk, hv, line, TR_SUB_M[w], ox, oy, oz, S, 1, pexact)
                if t < 0:
                    return 13
                s0_, s1_, s2_ = _line_start(line, ox, oy, oz, S)
                vp[w, 0] = s0_
                vp[w, 1] = s1_
                vp[w, 2] = s2_
                vp[w, LINE_AXIS[line]] += t
            for j in range(tp_hdr[u, 4]):
                cx, cy, cz = _tr_rule(u, j, tp_hdr, tp_cent, tp_mem, vp, ox, oy, oz, S)
                if dec_bit(ds, buf, pr, M.CEQ) == 0:
                    cx += dec_sint(ds, buf, pr, M.CDELTA + 0 * UG)
                    cy += dec_sint(ds, buf, pr, M.CDELTA + 1 * UG)
                    cz += dec_sint(ds, buf, pr, M.CDELTA + 2 * UG)
                    if not (ox <= cx <= ox + S and oy <= cy <= oy + S and oz <= cz <= oz + S):
                        return 13
                cp[j, 0] = cx
                cp[j, 1] = cy
                cp[j, 2] = cz
            for j in range(nt):
                row = tp_hdr[u, 1] + j
                for w in range(3):
                    v = tp_tri[row, w]
                    if v < TR_GRID_V:
                        px = vp[v, 0]
                        py = vp[v, 1]
                        pz = vp[v, 2]
                    elif v < TR_CENT_V:
                        g = v - TR_GRID_V
                        px = ox + TR_GRID[g, 0] * (S >> 1)
                        py = oy + TR_GRID[g, 1] * (S >> 1)
                        pz = oz + TR_GRID[g, 2] * (S >> 1)
                    else:
                        px = cp[v - TR_CENT_V, 0]
                        py = cp[v - TR_CENT_V, 1]
                        pz = cp[v - TR_CENT_V, 2]
                    tris[T + j, w, 0] = px
                    tris[T + j, w, 1] = py
                    tris[T + j, w, 2] = pz
                back[T + j] = dl[tp_tri[row, 3]]
                front[T + j] = -4 if tp_tri[row, 4] < 0 else dl[tp_tri[row, 4]]
            T += nt
        elif implied:
            A = lst[0]
            B = lst[1]
            case = 0
            for c in range(8):
                if labels[s, c] == A:
                    case |= 1 << c
            idx = case * 64 + 63
            nt = np.int64(tri_count[idx])
            if T + nt > n_tri:
                return 8
            seen = 0
            for j in range(nt):
                for vv in range(3):
                    e = tri_edges[idx, j, vv]
                    if ((seen >> e) & 1) == 0:
                        seen |= 1 << e
                        t = _dec_line_vertex(ds, buf, pr, hk, hv, e, 0, ox, oy, oz, S, 1, pexact)
                        if t < 0:
                            return 13
                        edge_t[e] = t
                    a = e // 4
                    jj = e % 4
                    px = ox
                    py = oy
                    pz = oz
                    if a == 0:
                        px += edge_t[e]
                        py += (jj & 1) * S
                        pz += (jj >> 1) * S
                    elif a == 1:
                        py += edge_t[e]
                        px += (jj & 1) * S
                        pz += (jj >> 1) * S
                    else:
                        pz += edge_t[e]
                        px += (jj & 1) * S
                        py += (jj >> 1) * S
                    tris[T + j, vv, 0] = px
                    tris[T + j, vv, 1] = py
                    tris[T + j, vv, 2] = pz
                front[T + j] = B
                back[T + j] = A
            T += nt
        else:
            nt = dec_uint(ds, buf, pr, M.NT + k * UG)
            if T + nt > n_tri:
                return 8
            cnt = 0
            ncent = 0
            prevline = 26
            pf = lst[nl - 1]
            pb = lst[0]
            for j in range(nt):
                if ds[3] > 8:
                    return 18
                for vv in range(3):
                    isnew = 1
                    q = -1
                    if cnt > 0:
                        sym = dec_tree(ds, buf, pr, M.VREF + (vv + (3 if j > 0 else 0)) * 8, 3)
                        if sym > 4 or (j == 0 and 1 <= sym <= 3):
                            return 9
                        if sym != 0:
                            isnew = 0
                            if sym == 4:
                                nb = _bitlen(cnt - 1)
                                q = dec_tree(ds, buf, pr, M.VIDX + (vv * 9 + nb) * 256, nb)
                                if q >= cnt:
                                    return 9
                            else:
                                q = tvi[3 * (j - 1) + sym - 1]
                    if isnew == 0:
                        px = vx[q]
                        py = vy[q]
                        pz = vz[q]
                    else:
                        if cnt == M.MAX_CELL_VERTICES:
                            return 10
                        line = dec_tree(ds, buf, pr, M.LINE + (k * 27 + prevline) * 32, 5)
                        prevline = line
                        if line > M.CENTROID_LINE:
                            return 11
                        if line < M.N_LINES:
                            m = dec_tree(ds, buf, pr, M.MSEL + line * 4, 2)
                            if m > 2:
                                return 12
                            t = _dec_line_vertex(ds, buf, pr, hk, hv, line, m, ox, oy, oz, S, 0, pexact)
                            if t < 0:
                                return 13
                            px = ox + LINE_START[line, 0] * (S >> 1)
                            py = oy + LINE_START[line, 1] * (S >> 1)
                            pz = oz + LINE_START[line, 2] * (S >> 1)
                            a = LINE_AXIS[line]
                            if a == 0:
                                px += t
                            elif a == 1:
                                py += t
                            else:
                                pz += t
                        elif line == M.FREE_LINE:
                            px = ox + (S >> 1) + dec_sint(ds, buf, pr, M.FREE + 0 * UG)
                            py = oy + (S >> 1) + dec_sint(ds, buf, pr, M.FREE + 1 * UG)
                            pz = oz + (S >> 1) + dec_sint(ds, buf, pr, M.FREE + 2 * UG)
                            if px < 0 or px > dom or py < 0 or py > dom or pz < 0 or pz > dom:
                                return 14
                        else:
                            px = ox
                            py = oy
                            pz = oz
                            ncent += 1
                        q = cnt
                        vx[cnt] = px
                        vy[cnt] = py
                        vz[cnt] = pz
                        vline[cnt] = line
                        cnt += 1
                    tvi[3 * j + vv] = q
                    tris[T + j, vv, 0] = px
                    tris[T + j, vv, 1] = py
                    tris[T + j, vv, 2] = pz
                if dec_bit(ds, buf, pr, M.TLSAME + k) == 0:
                    for w in range(2):
                        q = dec_tree(ds, buf, pr, M.TLIDX + w * 16, 4)
                        if q == 15:
                            q2 = dec_tree(ds, buf, pr, M.TLPAL + w * M.MAX_PALETTE, pbits)
                            if q2 >= P:
                                return 15
                            v = np.int64(palette[q2])
                        elif q < nl + 2:
                            v = lst[q]
                        else:
                            return 15
                        if w == 0:
                            pf = v
                        else:
                            pb = v
                front[T + j] = pf
                back[T + j] = pb
            if ncent:  # fan centres: rounded mean of their line neighbours, strictly inside the cell
                for q in range(cnt):
                    if vline[q] == M.CENTROID_LINE:
                        cx, cy, cz, n_ = _centroid(tvi, nt, q, vline, vx, vy, vz, vmark)
                        if n_ == 0:
                            return 24
                        vx[q] = min(max(cx, ox + 1), ox + S - 1)
                        vy[q] = min(max(cy, oy + 1), oy + S - 1)
                        vz[q] = min(max(cz, oz + 1), oz + S - 1)
                for j in range(nt):
                    for vv in range(3):
                        q = tvi[3 * j + vv]
                        if vline[q] == M.CENTROID_LINE:
                            tris[T + j, vv, 0] = vx[q]
                            tris[T + j, vv, 1] = vy[q]
                            tris[T + j, vv, 2] = vz[q]
            T += nt
        offsets[s + 1] = T
    if T != n_tri:
        return 20
    # ---- boundary patches
    maxmor = np.int64(1)
    for part in range(2):
        n = n_prem if part == 0 else n_padd
        prev_l = -1
        prev_m = 0
        prev_f = 0
        for i in range(n):
            if ds[3] > 8:
                return 18
            lv = dec_tree(ds, buf, pr, M.PLEVEL, 5)
            if lv > N or lv < prev_l:
                return 16
            if lv == prev_l:
                d = dec_uint(ds, buf, pr, M.PMORTON)
                mo = prev_m + d
                f = dec_tree(ds, buf, pr, M.PFACE + (8 if d == 0 else 0), 3)
                if d == 0 and f <= prev_f:
                    return 16
            else:
                mo = dec_uint(ds, buf, pr, M.PMORTON + UG)
                f = dec_tree(ds, buf, pr, M.PFACE, 3)
            if f > 5 or mo >= (maxmor << (3 * lv)):
                return 16
            if part == 0:
                prr_lev[i] = lv
                prr_mor[i] = mo
                prr_face[i] = f
            else:
                pa_lev[i] = lv
                pa_mor[i] = mo
                pa_face[i] = f
            prev_l = lv
            prev_m = mo
            prev_f = f
    PT = 0
    p_offsets[0] = 0
    pv = np.zeros((3 * n_ptri + 3, 3), np.int64)
    for i in range(n_padd):
        L = pa_lev[i]
        mor = pa_mor[i]
        sh = N - L
        lx = _compact3(mor) << sh << 5
        ly = _compact3(mor >> 1) << sh << 5
        lz = _compact3(mor >> 2) << sh << 5
        nt = dec_uint(ds, buf, pr, M.PNT)
        if PT + nt > n_ptri:
            return 21
        gran = dec_tree(ds, buf, pr, M.PGRAN, 4) if nt > 0 else 0
        cnt = 0
        pb = 0
        for j in range(nt):
            if ds[3] > 8:
                return 18
            qx, qy, qz = lx, ly, lz
            for vv in range(3):
                sym = 0
                if cnt > 0:
                    sym = dec_tree(ds, buf, pr, M.PREF + (vv + (3 if j > 0 else 0)) * 8, 3)
                    if sym > 4 or (j == 0 and 1 <= sym <= 3):
                        return 17
                if 1 <= sym <= 3:
                    px = p_tris[PT + j - 1, sym - 1, 0]
                    py = p_tris[PT + j - 1, sym - 1, 1]
                    pz = p_tris[PT + j - 1, sym - 1, 2]
                elif sym == 4:
                    d = dec_uint(ds, buf, pr, M.PBACK + vv * UG)
                    if d >= cnt:
                        return 17
                    q = cnt - 1 - d
                    px = pv[q, 0]
                    py = pv[q, 1]
                    pz = pv[q, 2]
                else:
                    px = qx + (dec_sint(ds, buf, pr, M.PCOORD + 0 * UG) << gran)
                    py = qy + (dec_sint(ds, buf, pr, M.PCOORD + 1 * UG) << gran)
                    pz = qz + (dec_sint(ds, buf, pr, M.PCOORD + 2 * UG) << gran)
                    if px < 0 or px > dom or py < 0 or py > dom or pz < 0 or pz > dom:
                        return 14
                    pv[cnt, 0] = px
                    pv[cnt, 1] = py
                    pv[cnt, 2] = pz
                    cnt += 1
                    lx, ly, lz = px, py, pz
                p_tris[PT + j, vv, 0] = px
                p_tris[PT + j, vv, 1] = py
                p_tris[PT + j, vv, 2] = pz
                qx, qy, qz = px, py, pz
            bs = 0
            if j > 0:
                bs = dec_bit(ds, buf, pr, M.PBSAME)
            if bs == 0:
                q2 = dec_tree(ds, buf, pr, M.PLPAL + M.MAX_PALETTE, pbits)
                if q2 >= P:
                    return 15
                pb = np.int64(palette[q2])
            p_back[PT + j] = pb
            if dec_bit(ds, buf, pr, M.PFOUT):
                p_front[PT + j] = -3
            else:
                q2 = dec_tree(ds, buf, pr, M.PLPAL, pbits)
                if q2 >= P:
                    return 15
                p_front[PT + j] = palette[q2]
        PT += nt
        p_offsets[i + 1] = PT
    if PT != n_ptri:
        return 21
    if ds[3] > 8:
        return 18
    return 0


@njit(cache=True)
def _mix(h, v, m):
    h = (h ^ np.uint64(v & 0xFFFFFFFF)) * m
    return h ^ (h >> np.uint64(29))


@njit(cache=True)
def cell_hash_kernel(kind, labels, offsets, tris, front, back, out):
    """Two independent 64-bit hashes per cell of (kind, labels, triangles, front, back)."""
    m1 = np.uint64(0x100000001B3)
    m2 = np.uint64(0x9E3779B97F4A7C15)
    for k in range(kind.shape[0]):
        a = offsets[k]
        b = offsets[k + 1]
        h1 = np.uint64(0xCBF29CE484222325)
        h2 = np.uint64(0x84222325CBF29CE4)
        h1 = _mix(h1, np.int64(kind[k]), m1)
        h2 = _mix(h2, np.int64(kind[k]) + 7, m2)
        h1 = _mix(h1, b - a, m1)
        h2 = _mix(h2, b - a, m2)
        for c in range(8):
            h1 = _mix(h1, np.int64(labels[k, c]), m1)
            h2 = _mix(h2, np.int64(labels[k, c]), m2)
        for t in range(a, b):
            for j in range(9):
                h1 = _mix(h1, np.int64(tris[t, j]), m1)
                h2 = _mix(h2, np.int64(tris[t, j]), m2)
            h1 = _mix(h1, (np.int64(front[t]) << 16) ^ np.int64(back[t]), m1)
            h2 = _mix(h2, (np.int64(back[t]) << 16) ^ np.int64(front[t]), m2)
        out[k, 0] = h1
        out[k, 1] = h2
