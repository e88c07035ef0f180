"""The encoder's prepass over candidate implied transition cells (docs/FORMAT.md §4.4): their
sample patterns, and whether the decoder's reconstruction from the pattern's topology gives
exactly each cell's triangles (else the cell is sent explicitly).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..lattice import compact3
from . import models as M
from .kernel_primitives import LINE_AXIS, MISSING, line_start, ranks26, tr_pattern_ok, tr_rule
from .transitions import CENT_V as TR_CENT_V, GRID as TR_GRID, GRID_V as TR_GRID_V, SUB_LINE as TR_SUB_LINE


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
        ok[r] = 1 if tr_pattern_ok(present) else 0
        for i in range(8):
            if not present[i]:
                ok[r] = 0
        n = ranks26(slab, present, rank, dl)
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
        ox = compact3(mor[ci]) << sh << 5
        oy = compact3(mor[ci] >> 1) << sh << 5
        oz = compact3(mor[ci] >> 2) << sh << 5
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
                        s0, s1, s2 = line_start(line, ox, oy, oz, S)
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
            s0, s1, s2 = line_start(line, ox, oy, oz, S)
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
            rx, ry, rz = tr_rule(u, c, hdr, cent, mem, vp, ox, oy, oz, S)
            if not (ox <= cp[c, 0] <= ox + S and oy <= cp[c, 1] <= oy + S and oz <= cp[c, 2] <= oz + S):
                good = False
                break
            c_out[c_off[ci] + c, 0] = cp[c, 0] - rx
            c_out[c_off[ci] + c, 1] = cp[c, 1] - ry
            c_out[c_off[ci] + c, 2] = cp[c, 2] - rz
        ok[r] = 1 if good else 0
