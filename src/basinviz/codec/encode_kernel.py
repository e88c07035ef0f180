"""The ``changes`` encoder kernel (docs/FORMAT.md §4): one change set → range-coded bytes.

It walks the symbol sequence that :func:`.decode_kernel.decode_changes_kernel` reads back:
palette, removed and added cell sets, per added cell its corner labels, kind and mode and
then implied (table or transition) or explicit triangles, then the domain-boundary patches.
Errors are returned as codes (``errors.ERRORS``), never raised inside numba.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..lattice import compact3
from . import models as M
from .encode_parts import (account_bits, choose_m, coded_bits, enc_cellset, enc_line_vertex, enc_pred, enc_removed_live,
                           enc_transition, pal_index, tr_cache_ok)
from .kernel_primitives import bitlen, centroid, classify_vertex, has_cached_optional, predict, slot3
from .rc import UINT_GROUP as UG, enc_bit, enc_flush, enc_sint, enc_tree, enc_uint


@njit(cache=True)
def _hslot(key, mask):
    h = key * np.int64(-7046029254386353131)
    return (h ^ (h >> 31)) & mask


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
    pbits = bitlen(P - 1) if P > 1 else 0
    # palette
    enc_uint(st, buf, pr, M.PAL, P)
    for i in range(P):
        if i == 0:
            enc_sint(st, buf, pr, M.PAL, np.int64(palette[0]))
        else:
            enc_uint(st, buf, pr, M.PAL, np.int64(palette[i]) - np.int64(palette[i - 1]) - 1)
    stats[4] = st[4]
    z0 = np.zeros(0, np.int64)
    b0 = coded_bits(st)
    if (flags & 16) != 0:
        err = enc_removed_live(st, buf, pr, N, r_lev, r_key, r_lev.shape[0], lk, lv)
    else:
        err = enc_cellset(st, buf, pr, M.TREE_R, N, r_lev, r_key, r_lev.shape[0], z0, z0, ck, cv, stats)
    if err:
        return err, st, stats
    b1 = account_bits(stats, 8, st, b0)
    err = enc_cellset(st, buf, pr, M.TREE_A, N, a_lev, a_key, a_lev.shape[0], r_key, r_lev, ck, cv, stats)
    if err:
        return err, st, stats
    b1 = account_bits(stats, 9, st, b1)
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
        ox = compact3(mor) << sh << 5
        oy = compact3(mor >> 1) << sh << 5
        oz = compact3(mor >> 2) << sh << 5
        S = np.int64(32) << sh
        # corner labels: known lattice points cost ~0 bits, others are coded against the cell's labels
        kk = 0
        ol0 = ox >> 5
        ol1 = oy >> 5
        ol2 = oz >> 5
        sz = np.int64(1) << sh
        b1 = coded_bits(st)
        for c in range(8):
            key = ((ol0 + (c & 1) * sz) << 34) | ((ol1 + ((c >> 1) & 1) * sz) << 17) | (ol2 + ((c >> 2) & 1) * sz)
            slot = slot3(ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz, ol2 + ((c >> 2) & 1) * sz)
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
                cls, pred, pred2, has2 = predict(ck, cv, ol0 + (c & 1) * sz, ol1 + ((c >> 1) & 1) * sz,
                                                 ol2 + ((c >> 2) & 1) * sz, sz)
                # corners: only all-agreeing parents predict (class odd); else the cell's run codes better
                done = enc_pred(st, buf, pr, 0, cls if (cls & 1) else 0, pred, pred2, has2, v)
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
                    pi = pal_index(palette, v)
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
        b1 = account_bits(stats, 10, st, b1)
        hopt = has_cached_optional(ck, ol0, ol1, ol2, sz)
        enc_tree(st, buf, pr, M.KIND + ((hopt * 3 + min(nl, 3) - 1) * 4 + prev_kind) * 4, 2, k)
        prev_kind = k
        t0 = offsets[ci]
        t1 = offsets[ci + 1]
        implied = 0
        if use_tables and k == 3:
            ok = tr_ok[ci] == 1 and tr_cache_ok(ck, cv, ol0, ol1, ol2, sz, optional[ci], sk, sv, ss)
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
        b1 = account_bits(stats, 11, st, b1)
        if implied == 2:
            stats[3] += 1
            err = enc_transition(stats, st, buf, pr, ck, cv, hk, hv, ol0, ol1, ol2, sz, ox, oy, oz, S, optional[ci],
                                 palette, pbits, tp_hdr, tp_se, tr_tid[ci], tr_t, tr_toff[ci], tr_c, tr_coff[ci], pexact,
                                 a_key, a_lev, L, N)
            if err:
                return err, st, stats
            b1 = account_bits(stats, 14, st, b1)
        elif implied:
            stats[0] += 1
            seen = 0
            for j in range(nt):
                for vv in range(3):
                    e = tri_edges[idx, j, vv]
                    if (seen >> e) & 1:
                        continue
                    seen |= 1 << e
                    if enc_line_vertex(st, buf, pr, hk, hv, e, 0, edge_t[e], ox, oy, oz, S, 1, pexact):
                        return 106, st, stats
            b1 = account_bits(stats, 12, st, b1)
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
                        vline[cnt], vt[cnt] = classify_vertex(px, py, pz, ox, oy, oz, S)
                        found = cnt
                        cnt += 1
                    tvi[3 * j + vv] = found
            for q in range(cnt):
                if vline[q] == M.FREE_LINE:
                    cx, cy, cz, n_ = centroid(tvi, nt, q, vline, vx, vy, vz, vmark)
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
                            nb = bitlen(cnt2 - 1)
                            enc_tree(st, buf, pr, M.VIDX + (vv * 9 + nb) * 256, nb, q)
                    if isnew == 0:
                        continue
                    cnt2 += 1
                    line = vline[q]
                    enc_tree(st, buf, pr, M.LINE + (k * 27 + prevline) * 32, 5, line)
                    prevline = line
                    if line < M.N_LINES:
                        t = vt[q]
                        m = choose_m(hk, hv, line, t, ox, oy, oz, S)
                        enc_tree(st, buf, pr, M.MSEL + line * 4, 2, m)
                        if enc_line_vertex(st, buf, pr, hk, hv, line, m, t, ox, oy, oz, S, 0, pexact):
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
                            pi = pal_index(palette, v)
                            if pi < 0:
                                return 105, st, stats
                            enc_tree(st, buf, pr, M.TLPAL + w * M.MAX_PALETTE, pbits, pi)
                pf = f_
                pb = b_
            b1 = account_bits(stats, 15, st, b1)
    stats[6] = st[4]
    b1 = coded_bits(st)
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
        rx = compact3(mor) << sh << 5
        ry = compact3(mor >> 1) << sh << 5
        rz = compact3(mor >> 2) << sh << 5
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
                pi2 = pal_index(palette, b_)
                if pi2 < 0:
                    return 105, st, stats
                enc_tree(st, buf, pr, M.PLPAL + M.MAX_PALETTE, pbits, pi2)
            pb = b_
            fo = 1 if f_ == -3 else 0
            enc_bit(st, buf, pr, M.PFOUT, fo)
            if fo == 0:
                pi2 = pal_index(palette, f_)
                if pi2 < 0:
                    return 105, st, stats
                enc_tree(st, buf, pr, M.PLPAL, pbits, pi2)
        for q in range(nused):
            pk[used[q]] = -1
    b1 = account_bits(stats, 16, st, b1)
    enc_flush(st, buf)
    if st[5]:
        return 101, st, stats
    return 0, st, stats
