"""The reference ``changes`` decoder kernel (docs/FORMAT.md §4): bytes → the change set's arrays.

It reads the symbol sequence :func:`.encode_kernel.encode_changes_kernel` writes;
``web/src/decoder.js`` is a line-by-line port. Errors are returned as codes (``errors.ERRORS``),
never raised inside numba, so the Python wrapper can name them.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..lattice import compact3
from . import models as M
from .decode_parts import dec_cellset, dec_line_vertex, dec_pred, dec_removed_live
from .kernel_primitives import (LINE_AXIS, LINE_START, MISSING, bitlen, cache_get, cache_put, centroid,
                                has_cached_optional, line_start, opres_ctx, opt_point, predict, ranks26, slot3,
                                tr_pattern_ok, tr_rule)
from .rc import UINT_GROUP as UG, dec_bit, dec_init, dec_sint, dec_tree, dec_uint
from .transitions import (CENT_V as TR_CENT_V, FACE_MIDS as TR_FACE_MIDS, GRID as TR_GRID, GRID_V as TR_GRID_V,
                          OPT_ORDER as TR_OPT_ORDER, SUB_LINE as TR_SUB_LINE, SUB_M as TR_SUB_M, pattern_find)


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
            err = dec_removed_live(ds, buf, pr, N, r_lev, r_mor, n_rem, lk, lv)
        else:
            err = dec_cellset(ds, buf, pr, M.TREE_R, N, r_lev, r_mor, n_rem, z0, z0, ck, cv)
        if err:
            return 2 if err < 0 else err
        r_key = r_mor << (3 * (N - r_lev))
        err = dec_cellset(ds, buf, pr, M.TREE_A, N, a_lev, a_mor, n_add, r_key, r_lev, ck, cv)
        if err:
            return 3 if err < 0 else err
    else:
        P = n_pal
        for i in range(4):
            ds[i] = rs[4 + i]
        s0 = rs[1]
    pbits = bitlen(P - 1) if P > 1 else 0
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
        ox = compact3(mor) << sh << 5
        oy = compact3(mor >> 1) << sh << 5
        oz = compact3(mor >> 2) << sh << 5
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
            slot = slot3(ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz, ol2 + ((c >> 2) & 1) * sz)
            done = False
            v = 0
            if ck[slot] == key:
                if lexact or dec_bit(ds, buf, pr, M.CKNOWN + min(kk, 2)):
                    v = cv[slot]
                    done = True
            if not done:
                cls, pred, pred2, has2 = predict(ck, cv, ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz,
                                                 ol2 + ((c >> 2) & 1) * sz, sz)
                done, v = dec_pred(ds, buf, pr, 0, cls if (cls & 1) else 0, pred, pred2, has2)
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
            hopt = has_cached_optional(ck, ol0, ol1, ol2, sz)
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
                    px, py, pz = opt_point(ol0, ol1, ol2, sz, i)
                    held, v = cache_get(ck, cv, px, py, pz)
                    if not held:
                        ctx = opres_ctx(i, present, npc, npm, a_key, a_lev, px, py, pz, L + 1, sz, N)
                        if ctx < 0 or dec_bit(ds, buf, pr, M.OPRES + ctx):
                            held = True
                            cls, pred, pred2, has2 = predict(ck, cv, px, py, pz, sz >> 1)
                            done, v = dec_pred(ds, buf, pr, 1, cls, pred, pred2, has2)
                            if not done:
                                q = dec_tree(ds, buf, pr, M.OPAL, pbits)
                                if q >= P:
                                    return 5
                                v = np.int64(palette[q])
                            cache_put(ck, cv, px, py, pz, v)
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
            if not tr_pattern_ok(present):
                return 25
            nd = ranks26(slab, present, rank, dl)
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
                t = dec_line_vertex(ds, buf, pr, hk, hv, line, TR_SUB_M[w], ox, oy, oz, S, 1, pexact)
                if t < 0:
                    return 13
                s0_, s1_, s2_ = line_start(line, ox, oy, oz, S)
                vp[w, 0] = s0_
                vp[w, 1] = s1_
                vp[w, 2] = s2_
                vp[w, LINE_AXIS[line]] += t
            for j in range(tp_hdr[u, 4]):
                cx, cy, cz = tr_rule(u, j, tp_hdr, tp_cent, tp_mem, vp, ox, oy, oz, S)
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
                        t = dec_line_vertex(ds, buf, pr, hk, hv, e, 0, ox, oy, oz, S, 1, pexact)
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
                                nb = bitlen(cnt - 1)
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
                            t = dec_line_vertex(ds, buf, pr, hk, hv, line, m, ox, oy, oz, S, 0, pexact)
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
                        cx, cy, cz, n_ = centroid(tvi, nt, q, vline, vx, vy, vz, vmark)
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
        lx = compact3(mor) << sh << 5
        ly = compact3(mor >> 1) << sh << 5
        lz = compact3(mor >> 2) << sh << 5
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
