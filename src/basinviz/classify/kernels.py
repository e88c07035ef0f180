"""Generated numba kernels: iterate (maps) or integrate (flows) blocks of points (§1, §3).

One module per system is generated from ``systems.rhs_source(spec)`` plus the template
below and loaded through ``systems.load_module`` (cached on disk by content hash, so
numba's ``cache=True`` works across processes and Dask workers).

The kernel follows the "fast blocked" style: each parallel task owns a chunk of points
and iterates ``BLOCK`` of them in lockstep (an inner loop LLVM can vectorise); every
``check_every`` samples each lane is tested for divergence and looked up in the
attractor-cell grid (see ``catalog.py``); lanes that finished are refilled from the
chunk, or compacted away when the chunk is exhausted.
"""
from __future__ import annotations

import re
from contextlib import contextmanager

import numpy as np

# grid cell values (internal to the catalog grid; never labels): entry index >= 0, or
EMPTY = -1  # no catalog entry near this cell
MULTI = -6  # several point entries near this cell: scan them

# integer / float settings vectors passed to the kernel
I_MAX_ITER, I_CHECK, I_CONFIRM, I_NSUB, I_TRIES, I_CHUNK, I_NATTR, I_SUB, I_HOLD = range(9)
F_DT, F_DIV2, F_BLO, F_BHI, F_GLO, F_GINV, F_DELTA = 0, 1, 2, 5, 8, 11, 14
N_ISET, N_FSET = 9, 15

_HEADER = '''\
import math
import numpy as np
from numba import njit, prange
'''

_ADVANCE_MAP = '''
@njit(cache=True, inline='always', error_model='numpy')
def advance(x, y, z, p, dt, nsub):
    """One sample of the map: x_{n+1} = F(x_n)."""
    return rhs(x, y, z, p)
'''

_ADVANCE_FLOW = '''
@njit(cache=True, inline='always', error_model='numpy')
def _rk4(x, y, z, p, dt, h2, h6):
    """One classical RK4 step of size ``dt`` (``h2 = dt/2``, ``h6 = dt/6``)."""
    k1x, k1y, k1z = rhs(x, y, z, p)
    k2x, k2y, k2z = rhs(x + h2 * k1x, y + h2 * k1y, z + h2 * k1z, p)
    k3x, k3y, k3z = rhs(x + h2 * k2x, y + h2 * k2y, z + h2 * k2z, p)
    k4x, k4y, k4z = rhs(x + dt * k3x, y + dt * k3y, z + dt * k3z, p)
    return (x + h6 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
            y + h6 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y),
            z + h6 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z))


@njit(cache=True, inline='always', error_model='numpy')
def advance(x, y, z, p, dt, nsub):
    """One sample of the flow: ``nsub`` classical RK4 steps of size ``dt``."""
    h2 = 0.5 * dt
    h6 = dt / 6.0
    for _ in range(nsub):
        x, y, z = _rk4(x, y, z, p, dt, h2, h6)
    return x, y, z
'''

# lockstep section of ``_run_chunk``: maps iterate lane by lane (the lane loop is innermost and
# vectorises); flows put the RK4 step loop *outside* the lane loop so that the innermost loop is
# again over independent lanes (one RK4 step of 32 lanes: LLVM vectorises it). With the step loop
# inside each lane (``advance``) the code was a scalar dependency chain per lane: 6.8x slower on
# Lorenz84 / Lorenz, same results bit for bit (same operations in the same order per lane).
_LOCKSTEP_MAP = '''
        if 4 * na > BLOCK:
            for s in range(sub):
                for l in range(BLOCK):
                    x, y, z = advance(bx[l], by[l], bz[l], pt, dt, nsub)
                    bx[l] = x
                    by[l] = y
                    bz[l] = z
        else:
            for s in range(sub):
                for l in range(na):
                    x, y, z = advance(bx[l], by[l], bz[l], pt, dt, nsub)
                    bx[l] = x
                    by[l] = y
                    bz[l] = z
'''

_LOCKSTEP_FLOW = '''
        if 4 * na > BLOCK:
            for s in range(sub * nsub):
                for l in range(BLOCK):
                    x, y, z = _rk4(bx[l], by[l], bz[l], pt, dt, h2, h6)
                    bx[l] = x
                    by[l] = y
                    bz[l] = z
        else:
            for s in range(sub * nsub):
                for l in range(na):
                    x, y, z = _rk4(bx[l], by[l], bz[l], pt, dt, h2, h6)
                    bx[l] = x
                    by[l] = y
                    bz[l] = z
'''

_TEMPLATE = '''
BLOCK = 32
EMPTY = -1
MULTI = -6
FINE = 4


@njit(cache=True, inline='always', error_model='numpy')
def _perturb(x0, y0, z0, t, delta):
    """Deterministic tiny restart offset number ``t`` (1, 2, ...) of a start point."""
    dx = math.sin(1.3 * t + 0.1)
    dy = math.cos(2.1 * t + 0.7)
    dz = math.sin(0.7 * t + 2.3)
    s = delta / math.sqrt(dx * dx + dy * dy + dz * dz)
    return x0 + s * dx, y0 + s * dy, z0 + s * dz


@njit(cache=True, inline='always', error_model='numpy')
def _lookup(x, y, z, grid, g):
    """Coarse grid cell value at (x, y, z); ``g`` = (lo0, lo1, lo2, inv0, inv1, inv2)."""
    fx = (x - g[0]) * g[3]
    fy = (y - g[1]) * g[4]
    fz = (z - g[2]) * g[5]
    if fx >= 0.0 and fx < grid.shape[0] and fy >= 0.0 and fy < grid.shape[1] and fz >= 0.0 and fz < grid.shape[2]:
        return np.int64(grid[int(fx), int(fy), int(fz)])
    return np.int64(EMPTY)


@njit(cache=True, inline='always', error_model='numpy')
def _dist2(x, y, z, e, epts, eper):
    d = np.inf
    for k in range(eper[e]):
        dx = x - epts[e, k, 0]
        dy = y - epts[e, k, 1]
        dz = z - epts[e, k, 2]
        d = min(d, dx * dx + dy * dy + dz * dz)
    return d


@njit(cache=True, inline='always', error_model='numpy')
def _in_set(x, y, z, e, grid, g, ecoff, ecells):
    """Is the point's fine cell among the (dilated, sorted) fine cells of cell-set entry e?"""
    r0 = grid.shape[0] * FINE
    r1 = grid.shape[1] * FINE
    r2 = grid.shape[2] * FINE
    ix = min(r0 - 1, max(0, int((x - g[0]) * g[3] * FINE)))
    iy = min(r1 - 1, max(0, int((y - g[1]) * g[4] * FINE)))
    iz = min(r2 - 1, max(0, int((z - g[2]) * g[5] * FINE)))
    key = (ix * r1 + iy) * r2 + iz
    lo = ecoff[e]
    hi = ecoff[e + 1]
    while lo < hi:
        mid = (lo + hi) >> 1
        if ecells[mid] < key:
            lo = mid + 1
        else:
            hi = mid
    return lo < ecoff[e + 1] and ecells[lo] == key


@njit(cache=True, inline='always', error_model='numpy')
def _near(x, y, z, g, grid, gb, epts, eper, erad2, ecoff, ecells):
    """Catalog entry the point is near: cell sets by their fine cells, fixed points / cycles
    only within their validated trapping radius; ``MULTI`` cells are resolved by scanning."""
    if g >= 0:
        if eper[g] == 0:
            if _in_set(x, y, z, g, grid, gb, ecoff, ecells):
                return g
        elif _dist2(x, y, z, g, epts, eper) <= erad2[g]:
            return g
        return EMPTY
    if g == MULTI:
        for e in range(eper.shape[0]):
            if eper[e] > 0:
                if _dist2(x, y, z, e, epts, eper) <= erad2[e]:
                    return e
            elif _in_set(x, y, z, e, grid, gb, ecoff, ecells):
                return e
    return EMPTY


@njit(cache=True, nogil=True, error_model='numpy')
def _run_chunk(start, end, pts, starts, tries_in, p, iset, fset, grid, epts, eper, erad2, ecoff, ecells, eexcl,
               etrap2, labels, state, iters, tries_out):
    max_iter = iset[0]
    check = iset[1]
    confirm = iset[2]
    nsub = iset[3]
    max_tries = iset[4]
    n_attr = iset[6]
    sub = iset[7]
    hold_cap = 2 * confirm if iset[8] != 0 else 0  # flow
    dt = fset[0]
    div2 = fset[1]
    delta = fset[14]
    h2 = 0.5 * dt  # flow
    h6 = dt / 6.0  # flow
    pt = _ptuple(p)  # parameters as SSA values: no reloads in the lockstep loop
    gb = (fset[8], fset[9], fset[10], fset[11], fset[12], fset[13])  # grid box, hoisted
    gb0 = fset[8]
    gb1 = fset[9]
    gb2 = fset[10]
    gi0 = fset[11]
    gi1 = fset[12]
    gi2 = fset[13]
    gs0 = float(grid.shape[0])
    gs1 = float(grid.shape[1])
    gs2 = float(grid.shape[2])
    blo0 = fset[2]
    blo1 = fset[3]
    blo2 = fset[4]
    bhi0 = fset[5]
    bhi1 = fset[6]
    bhi2 = fset[7]
    use_box = (blo0 > -np.inf or blo1 > -np.inf or blo2 > -np.inf or bhi0 < np.inf or bhi1 < np.inf
               or bhi2 < np.inf)
    bx = np.zeros(BLOCK)
    by = np.zeros(BLOCK)
    bz = np.zeros(BLOCK)
    bi = np.empty(BLOCK, np.int64)
    bit = np.empty(BLOCK, np.int64)
    bwork = np.empty(BLOCK, np.int64)
    bcnt = np.empty(BLOCK, np.int64)
    bhold = np.zeros(BLOCK, np.int64)  # flow
    blab = np.empty(BLOCK, np.int64)
    btry = np.empty(BLOCK, np.int64)
    nxt = start
    na = 0
    while na < BLOCK and nxt < end:
        bx[na] = pts[nxt, 0]
        by[na] = pts[nxt, 1]
        bz[na] = pts[nxt, 2]
        bi[na] = nxt
        bit[na] = 0
        bwork[na] = 0
        bcnt[na] = 0
        bhold[na] = 0  # flow
        blab[na] = EMPTY
        btry[na] = tries_in[nxt]
        na += 1
        nxt += 1
    while na > 0:
        # lockstep: all active lanes advance ``sub`` samples (``sub`` divides ``check``; a lane's
        # full check comes when its own sample count is a multiple of ``check``, the checks in
        # between only test the early trap). A constant trip count lets LLVM
        # unroll and vectorise completely, so while at least a quarter of the block is active the
        # whole block is advanced (lanes >= na hold copies of active lanes: harmless finite work)
#LOCKSTEP#
        l = 0
        while l < na:
            bit[l] += sub
            bwork[l] += sub
            x = bx[l]
            y = by[l]
            z = bz[l]
            lab = -3
            if #SUBCHECK#:  # flows: a lane between two full checks (maps: False, pruned)
                # between full checks only the early trap (docs/CLASSIFY.md): within the validated
                # fast-trap radius of an attractor fixed point the lane would be confirmed there
                # at its next full checks anyway; nothing else changes (no counts, no divergence)
                fx = (x - gb0) * gi0
                fy = (y - gb1) * gi1
                fz = (z - gb2) * gi2
                if fx >= 0.0 and fx < gs0 and fy >= 0.0 and fy < gs1 and fz >= 0.0 and fz < gs2:
                    g = np.int64(grid[int(fx), int(fy), int(fz)])
                    if g >= 0 and g < n_attr and etrap2[g] > 0.0:
                        dx = x - epts[g, 0, 0]
                        dy = y - epts[g, 0, 1]
                        dz = z - epts[g, 0, 2]
                        if dx * dx + dy * dy + dz * dz <= etrap2[g]:
                            lab = g
            else:
                r2 = x * x + y * y + z * z
                if not (r2 <= div2) or (use_box and not (x >= blo0 and x <= bhi0 and y >= blo1 and y <= bhi1
                                                          and z >= blo2 and z <= bhi2)):
                    lab = -1
                else:
                    # the entry this lane was near at its previous check first: when that entry is
                    # exclusive (catalog.exclusive_entries) being within its radius decides the
                    # grid test's answer, so the lookup is skipped (same labels, fewer loads).
                    # Written out inline: a helper taking arrays costs an atomic incref/decref pair
                    # per call and spills the lane registers.
                    g = blab[l]
                    hit = False
                    hold = False  # flow
                    if g >= 0 and eexcl[g] != 0:
                        d = np.inf
                        for k in range(eper[g]):
                            dx = x - epts[g, k, 0]
                            dy = y - epts[g, k, 1]
                            dz = z - epts[g, k, 2]
                            d = min(d, dx * dx + dy * dy + dz * dz)
                        hit = d <= erad2[g]
                    if not hit:
                        fx = (x - gb0) * gi0
                        fy = (y - gb1) * gi1
                        fz = (z - gb2) * gi2
                        g = EMPTY
                        if fx >= 0.0 and fx < gs0 and fy >= 0.0 and fy < gs1 and fz >= 0.0 and fz < gs2:
                            g = np.int64(grid[int(fx), int(fy), int(fz)])
                        if g >= 0 and eper[g] > 0:
                            d = np.inf
                            for k in range(eper[g]):
                                dx = x - epts[g, k, 0]
                                dy = y - epts[g, k, 1]
                                dz = z - epts[g, k, 2]
                                d = min(d, dx * dx + dy * dy + dz * dz)
                            if not (d <= erad2[g]):
                                g = EMPTY
                        elif g != EMPTY:  # a cell set or a MULTI cell (rare): the general test
                            gm = g  # flow
                            g = _near(x, y, z, g, grid, gb, epts, eper, erad2, ecoff, ecells)
                            #[flow
                            hb = blab[l]
                            # overlap hold: in a cell of several cell sets the scan answers the
                            # first; a lane counting a later set that contains the point too keeps
                            # its count (no increment, no reset), at most 2*confirm checks in a row.
                            # (Lorenz84: 21 % of attractor 2's samples lie in attractor 1's cells;
                            # 6 consecutive checks outside them took 33 checks on average.)
                            if (gm == MULTI and g >= 0 and hb >= 0 and g != hb and eper[g] == 0 and eper[hb] == 0
                                    and bhold[l] < hold_cap and _in_set(x, y, z, hb, grid, gb, ecoff, ecells)):
                                hold = True
                            #flow]
                    if hold:  # flow
                        bhold[l] += 1  # flow
                    elif g == EMPTY:  # flow
                    if g == EMPTY:  # map
                        bhold[l] = 0  # flow
                        bcnt[l] = 0
                        blab[l] = EMPTY
                    else:
                        bhold[l] = 0  # flow
                        if g == blab[l]:
                            bcnt[l] += 1
                        else:
                            blab[l] = g
                            bcnt[l] = 1
                        # cell sets (chaotic/other) need twice the consecutive checks
                        if bcnt[l] >= (confirm if eper[g] > 0 else 2 * confirm):
                            if g < n_attr:
                                lab = g
                            elif btry[l] < max_tries:
                                # settled on a saddle (§ "unstable attractors" in docs/CLASSIFY.md):
                                # restart from the start point moved by a tiny deterministic offset
                                btry[l] += 1
                                i = bi[l]
                                bx[l], by[l], bz[l] = _perturb(starts[i, 0], starts[i, 1], starts[i, 2],
                                                               btry[l], delta)
                                bit[l] = 0
                                bcnt[l] = 0
                                bhold[l] = 0  # flow
                                blab[l] = EMPTY
                    #[flow
                    if lab == -3 and g >= 0 and g < n_attr and etrap2[g] > 0.0:
                        # the early trap at a full check too (near g, not yet confirmed)
                        dx = x - epts[g, 0, 0]
                        dy = y - epts[g, 0, 1]
                        dz = z - epts[g, 0, 2]
                        if dx * dx + dy * dy + dz * dz <= etrap2[g]:
                            lab = g
                    #flow]
                    if lab == -3 and bit[l] >= max_iter:
                        lab = -2
            if lab != -3:
                i = bi[l]
                labels[i] = lab
                if lab == -2:  # only unresolved orbits are continued (engine.resolve)
                    state[i, 0] = x
                    state[i, 1] = y
                    state[i, 2] = z
                iters[i] = bwork[l]
                tries_out[i] = btry[l]
                if nxt < end:
                    bx[l] = pts[nxt, 0]
                    by[l] = pts[nxt, 1]
                    bz[l] = pts[nxt, 2]
                    bi[l] = nxt
                    bit[l] = 0
                    bwork[l] = 0
                    bcnt[l] = 0
                    bhold[l] = 0  # flow
                    blab[l] = EMPTY
                    btry[l] = tries_in[nxt]
                    nxt += 1
                    l += 1
                else:
                    na -= 1
                    bx[l] = bx[na]
                    by[l] = by[na]
                    bz[l] = bz[na]
                    if na > 0 and l < na:  # the vacated lane repeats an active one
                        bx[na] = bx[l]
                        by[na] = by[l]
                        bz[na] = bz[l]
                    bi[l] = bi[na]
                    bit[l] = bit[na]
                    bwork[l] = bwork[na]
                    bcnt[l] = bcnt[na]
                    bhold[l] = bhold[na]  # flow
                    blab[l] = blab[na]
                    btry[l] = btry[na]
            else:
                l += 1


@njit(cache=True, parallel=True, nogil=True, error_model='numpy')
def run_points(pts, starts, tries_in, p, iset, fset, grid, epts, eper, erad2, ecoff, ecells, eexcl, etrap2, labels,
               state, iters, tries_out):
    """Classify ``pts`` (current states; ``starts`` are the original start points used for
    saddle restarts). Catalog entries ``0..n_attr-1`` are attractors, the rest saddles
    (``epts`` points, ``eper`` period or 0 for cell sets, ``erad2`` squared radius).
    Writes labels (>=0 attractor, -1 diverged, -2 budget exhausted), final states, sample
    counts and restart counts."""
    n = pts.shape[0]
    chunk = iset[5]
    nchunks = (n + chunk - 1) // chunk
    for c in prange(nchunks):
        s = c * chunk
        e = min(n, s + chunk)
        _run_chunk(s, e, pts, starts, tries_in, p, iset, fset, grid, epts, eper, erad2, ecoff, ecells, eexcl,
                   etrap2, labels, state, iters, tries_out)


@njit(cache=True, nogil=True, error_model='numpy')
def trajectory(x, y, z, p, dt, nsub, out):
    """Record ``out.shape[0]`` samples after (x, y, z); returns how many are finite."""
    n = out.shape[0]
    pt = _ptuple(p)
    for i in range(n):
        x, y, z = advance(x, y, z, pt, dt, nsub)
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
            return i
        out[i, 0] = x
        out[i, 1] = y
        out[i, 2] = z
    return n


@njit(cache=True, nogil=True, error_model='numpy')
def advance_k(x, y, z, p, dt, nsub, k):
    """k samples of the map / flow (used for numerical Jacobians of cycles)."""
    pt = _ptuple(p)
    for _ in range(k):
        x, y, z = advance(x, y, z, pt, dt, nsub)
    return x, y, z
'''


def _ptuple_source(n: int) -> str:
    items = "".join(f"p[{i}], " for i in range(n))
    return f"""
@njit(cache=True, inline='always', error_model='numpy')
def _ptuple(p):
    return ({items})
"""


def module_source(spec) -> str:
    """Full kernel module source for ``spec`` (rhs + advance + blocked kernel)."""
    from .. import systems

    flow = spec.kind == "flow"
    adv = _ADVANCE_FLOW if flow else _ADVANCE_MAP
    body = _TEMPLATE.replace("#LOCKSTEP#\n", _LOCKSTEP_FLOW if flow else _LOCKSTEP_MAP)
    # the early trap and the overlap hold are rules for flows; map kernels keep the plain
    # confirmation rule without their code: lines tagged ``# flow`` / ``# map`` and ``#[flow ... #flow]``
    # blocks are kept for their kind only
    body = body.replace("#SUBCHECK#", "sub != check and bit[l] % check != 0" if flow else "False")
    drop = "map" if flow else "flow"
    if not flow:
        body = re.sub(r"\n *#\[flow\n.*?#flow\]\n", "\n", body, flags=re.S)
    body = re.sub(rf"^.*  # {drop}\n", "", body, flags=re.M)
    body = re.sub(r"^ *#\[flow\n|^ *#flow\]\n", "", body, flags=re.M)
    body = re.sub(r"  # (flow|map)$", "", body, flags=re.M)
    return _HEADER + "\n" + systems.rhs_source(spec) + "\n" + _ptuple_source(len(spec.param_names)) + adv + body


def kernel_module(spec):
    """The compiled kernel module for ``spec`` (kept in ``systems.load_module``'s bounded LRU)."""
    from .. import systems

    return systems.load_module(module_source(spec), tag="classify")


@contextmanager
def thread_count(threads: int | None):
    """Run numba parallel code with ``threads`` threads (restored afterwards)."""
    import numba

    old = numba.get_num_threads()
    if threads:
        numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
    old_chunk = numba.get_parallel_chunksize()
    numba.set_parallel_chunksize(1)  # dynamic scheduling: chunks differ a lot in cost
    try:
        yield
    finally:
        numba.set_parallel_chunksize(old_chunk)
        numba.set_num_threads(old)
