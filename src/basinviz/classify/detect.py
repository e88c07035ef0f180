"""Attractor discovery for orbits that settled on nothing known (§1; Datseris & Wagemakers 2022).

An "unknown" orbit (iteration budget spent without confirming a known attractor) is
analysed centrally, one point at a time in point-index order:

1. record ``record`` further samples; any non-finite / too large / out-of-box sample → diverged;
2. period detection: the smallest ``k ≤ max_period`` (maps; flows: only k = 1, a fixed
   point of the flow) with ``|x_n − x_{n−k}| ≤ tol·(1+|x|)`` over the last ``max(4k, 32)``
   samples — or, for an orbit still creeping towards its cycle (weak damping), with
   ``≤ SLOW·(1+|x|)`` and a Newton iteration on ``F^k(x) − x`` that converges from the last
   sample (the orbit's end must then lie inside the cycle's validated trapping radius); the cycle's stability is the spectral radius of the numerical Jacobian (central
   differences) of the k-fold sample map at a cycle point: ``< 1`` → attractor, otherwise a
   *saddle* (the start point lies on its stable manifold, e.g. Game3D at μ=2.1 on the
   diagonal) — recorded in the catalog so the kernel restarts such orbits from a tiny
   deterministic perturbation of their start point;
3. otherwise recurrence on the coarse cell grid: the orbit is a (quasi-periodic / chaotic)
   attractor when ≥ 99 % of the samples of the second half of the record fall into cells
   already visited in the first half; its cells are recorded;
4. if the candidate's cells already belong to a known attractor, it is that attractor.
"""
from __future__ import annotations

import math

import numpy as np

from .catalog import AttractorCatalog

SLOW = 1e-2  #: relative per-period motion below which a creeping orbit's cycle is polished by Newton
NEWTON_STEPS = 40  #: Newton iterations of :func:`polish_cycle`
SHRINK = 8.0  #: trapping tests wait until the linearisation shrinks distances this much (weak damping)
RECUR = 100  #: consecutive revisits of visited coarse cells that mark an attractor
EXTEND = 7  #: further records an orbit may take to show RECUR revisits (a large chaotic set on a fine grid)
SET_RECORD = 16384  #: samples recorded to map the cells of a chaotic / other attractor


def halton(n: int, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The first ``n`` points (index 1..n) of the unscrambled Halton sequence (bases 2, 3, 5) in a box."""
    out = np.empty((n, 3))
    idx = np.arange(1, n + 1)
    for d, b in enumerate((2, 3, 5)):
        f = np.ones(n)
        r = np.zeros(n)
        i = idx.copy()
        while np.any(i > 0):
            f = f / b
            r = r + f * (i % b)
            i = i // b
        out[:, d] = r
    return lo + out * (hi - lo)


def _first_recurrent_run(cells: np.ndarray, k: int) -> int:
    """Index where the first run of ``k`` consecutive visits of already-visited cells ends, or -1."""
    _, first, inv = np.unique(cells, return_index=True, return_inverse=True)
    hit = first[inv] < np.arange(cells.size)  # this cell was visited before
    if cells.size < k:
        return -1
    # run length of hits ending at each index
    idx = np.arange(cells.size)
    last_miss = np.maximum.accumulate(np.where(hit, -1, idx))
    run = idx - last_miss
    ok = np.flatnonzero(run >= k)
    return int(ok[0]) if ok.size else -1


def spectral_radius(mod, pt, p, st, k) -> float:
    """Spectral radius of the Jacobian of the k-fold sample map at ``pt`` (central differences)."""
    J = np.empty((3, 3))
    for j in range(3):
        h = 1e-6 * (1.0 + abs(pt[j]))
        a = pt.copy()
        b = pt.copy()
        a[j] += h
        b[j] -= h
        fa = np.array(mod.advance_k(a[0], a[1], a[2], p, st.dt, st.sample_steps, k))
        fb = np.array(mod.advance_k(b[0], b[1], b[2], p, st.dt, st.sample_steps, k))
        J[:, j] = (fa - fb) / (2 * h)
    if not np.all(np.isfinite(J)):
        return np.inf
    return float(np.max(np.abs(np.linalg.eigvals(J))))


_DIRS = np.array([(i, j, k) for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1) if (i, j, k) != (0, 0, 0)],
                 np.float64)
_DIRS /= np.linalg.norm(_DIRS, axis=1)[:, None]


def settle_samples(st, rho: float, k: int) -> int:
    """Samples the trapping tests wait before asking "closer than at the start?".

    ``2·confirm·check_every`` (the kernel's confirmation span), or longer for a weakly
    contracting cycle: the samples the linearisation (spectral radius ``rho`` of the k-fold
    sample map) needs to shrink distances ``SHRINK``-fold, capped at ``max_iter``. A fixed
    span made the test scale-free for a weakly damped focus — it failed at every radius, so
    the focus was never accepted and all its basin read "unresolved" (issue 15: the spiral
    flow with damping 0.15 needs ~280 samples, the fixed span was 96)."""
    m = 2 * st.confirm * st.check_every
    if 0.0 < rho < 1.0:
        need = k * math.ceil(math.log(1.0 / SHRINK) / math.log(rho))
        m = max(m, min(need, st.max_iter))
    return int(m)


def polish_cycle(mod, x0: np.ndarray, p, st, k: int, step_cap: float):
    """Newton's method on ``G(x) = F^k(x) − x`` (``F`` the sample map) from ``x0``.

    Returns the converged cycle point, or ``None`` when Newton does not converge within
    ``NEWTON_STEPS`` steps, a step exceeds ``step_cap`` or the Jacobian is singular."""
    x = np.array(x0, np.float64)
    scale = 1.0 + float(np.max(np.abs(x)))
    for _ in range(NEWTON_STEPS):
        g = np.array(mod.advance_k(x[0], x[1], x[2], p, st.dt, st.sample_steps, k)) - x
        J = np.empty((3, 3))
        for j in range(3):
            h = 1e-7 * (1.0 + abs(x[j]))
            a = x.copy()
            b = x.copy()
            a[j] += h
            b[j] -= h
            fa = np.array(mod.advance_k(a[0], a[1], a[2], p, st.dt, st.sample_steps, k))
            fb = np.array(mod.advance_k(b[0], b[1], b[2], p, st.dt, st.sample_steps, k))
            J[:, j] = (fa - fb) / (2 * h)
        J -= np.eye(3)
        if not (np.all(np.isfinite(J)) and np.all(np.isfinite(g))):
            return None
        try:
            dx = np.linalg.solve(J, -g)
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(dx)) or np.max(np.abs(dx)) > step_cap:
            return None
        x = x + dx
        if np.max(np.abs(dx)) <= 1e-13 * scale:
            return x
    g = np.array(mod.advance_k(x[0], x[1], x[2], p, st.dt, st.sample_steps, k)) - x
    return x if np.max(np.abs(g)) <= 1e-10 * scale else None


def trapping_radius(mod, cyc: np.ndarray, p, st, r0: float, *, samples: int | None = None) -> float:
    """Largest ``r = r0 / 2^j`` such that start points at distance ``r`` from every cycle point
    (26 directions) come within ``r/2`` of the cycle after ``samples`` samples (default
    ``2·confirm·check_every``; see :func:`settle_samples`).

    The kernel labels an orbit by a fixed point / cycle only inside this validated radius,
    so a coarse cell that also holds points of other basins cannot mislabel them."""
    m = samples or 2 * st.confirm * st.check_every
    buf = np.empty((m, 3))
    r = r0
    for _ in range(20):
        ok = True
        for c in cyc:
            for d in _DIRS:
                q = c + r * d
                n = mod.trajectory(q[0], q[1], q[2], p, st.dt, st.sample_steps, buf)
                if n < m or np.sqrt(((buf[-1] - cyc) ** 2).sum(1)).min() > 0.5 * r:
                    ok = False
                    break
            if not ok:
                break
        if ok:
            return r
        r *= 0.5
    return 0.0


def _sphere_dirs(n: int) -> np.ndarray:
    """``n`` quasi-uniform unit vectors (Fibonacci sphere), deterministic."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    phi = np.pi * (1.0 + 5.0 ** 0.5) * i
    rr = np.sqrt(1.0 - z * z)
    return np.stack([rr * np.cos(phi), rr * np.sin(phi), z], 1)


_TRAP_DIRS = np.concatenate([_DIRS, _sphere_dirs(74)])  # 100 directions


def fast_trap_radius(mod, fp: np.ndarray, p, st, radius: float, *, samples: int | None = None) -> float:
    """Early-trap radius of a stable fixed point of a flow with validated trapping radius
    ``radius``: the largest ``rho = radius / 2^j`` (j >= 1) such that orbits started at distance
    ``rho`` and ``rho/2`` in 100 directions stay within ``0.75·radius`` at *every* sample of the
    next ``samples`` samples (default ``2·confirm·check_every``) and end within ``rho/2``.

    Such an orbit is within the trapping radius at every later check (the end point is back
    inside the validated ball, so the argument repeats), so the kernel's confirmation rule
    (``confirm`` consecutive checks within ``radius``) would label it this fixed point anyway:
    the kernel labels an orbit at once when a check finds it within ``rho`` (same label,
    fewer samples). 0 when no such radius is found."""
    m = samples or 2 * st.confirm * st.check_every
    buf = np.empty((m, 3))
    rho = 0.5 * radius
    for _ in range(12):
        ok = True
        for shell in (rho, 0.5 * rho):
            for d in _TRAP_DIRS:
                q = fp + shell * d
                n = mod.trajectory(q[0], q[1], q[2], p, st.dt, st.sample_steps, buf)
                if n < m:
                    ok = False
                    break
                dist = np.sqrt(((buf - fp) ** 2).sum(1))
                if not (dist.max() <= 0.75 * radius and dist[-1] <= 0.5 * rho):
                    ok = False
                    break
            if not ok:
                break
        if ok:
            return rho
        rho *= 0.5
    return 0.0


def _canonical_cycle(cyc: np.ndarray) -> np.ndarray:
    """The cycle's points rotated to start at the lexicographically smallest one."""
    first = np.lexsort(cyc.T[::-1])[0]
    return np.roll(cyc, -first, axis=0)


def _cycle_from(mod, x, p, st, k) -> np.ndarray:
    """The ``k`` points of the cycle through ``x`` (``x`` and its next ``k − 1`` samples)."""
    cyc = np.empty((k, 3))
    cyc[0] = x
    for j in range(1, k):
        cyc[j] = mod.advance_k(cyc[j - 1, 0], cyc[j - 1, 1], cyc[j - 1, 2], p, st.dt, st.sample_steps, 1)
    return cyc


def _polished(mod, cyc, p, st, k, cap):
    """The cycle through the Newton-polished last point when Newton converges within ``cap`` of
    it (a weakly contracting orbit stops moving well before it reaches its cycle), else ``cyc``."""
    x = polish_cycle(mod, cyc[-1], p, st, k, step_cap=cap)
    if x is None or np.max(np.abs(x - cyc[-1])) > cap:
        return cyc
    return _cycle_from(mod, x, p, st, k)


def _min_period(cyc: np.ndarray, tol: float) -> int:
    """Smallest ``j`` with the cycle's points repeating after ``j`` (within ``tol``)."""
    k = len(cyc)
    for j in range(1, k):
        if k % j == 0 and np.max(np.abs(cyc - np.roll(cyc, -j, axis=0))) <= tol:
            return j
    return k


def _new_cycle(mod, cyc, p, st, catalog, k, rho, r0):
    """Verdict for a stable cycle not yet known: its validated trapping (and early-trap) radius,
    waiting :func:`settle_samples` samples for weakly contracting ones."""
    if np.any(catalog.cell_of(cyc) < 0):
        return "unresolved", None
    wait = settle_samples(st, rho, k)
    rad = trapping_radius(mod, cyc, p, st, r0, samples=wait)
    if rad <= 0.0:
        return "unresolved", None
    trap = fast_trap_radius(mod, cyc[0], p, st, rad, samples=wait) if st.kind == "flow" and k == 1 else 0.0
    return "new", ("fixed point" if k == 1 else "cycle", k, cyc, None, rad, trap)


def analyse(mod, state: np.ndarray, p: np.ndarray, st, catalog: AttractorCatalog, *, extend: int = EXTEND,
            earlier: np.ndarray | None = None):
    """Classify the long-time behaviour of one orbit from ``state``.

    Returns ``(verdict, info)``: ``('diverged', None)``, ``('unresolved', None)``,
    ``('known', (id, fine cells or None))``, ``('saddle', (points, radius))`` or
    ``('new', (kind, period, points, cells, radius[, trap]))``.

    An orbit that shows neither a cycle nor ``RECUR`` consecutive revisits within its record is
    followed for up to ``extend`` further records (each tested for a cycle again; the revisits are
    counted over all of them, ``earlier`` holding the previous samples), as Attractors.jl's
    recurrence search runs until it finds its revisits: the Hénon-like map of issue 15 on ±1.5 has a
    chaotic set over so many grid cells that 4096 samples rarely showed 100 revisits in a row.
    """
    R = st.record
    traj = np.empty((R, 3))
    n = mod.trajectory(state[0], state[1], state[2], p, st.dt, st.sample_steps, traj)
    if n < R:
        return "diverged", None
    r2 = np.einsum("ij,ij->i", traj, traj)
    if np.any(r2 > st.diverge_norm ** 2) or np.any(traj < st.box_lo) or np.any(traj > st.box_hi):
        return "diverged", None
    scale = 1.0 + float(np.max(np.abs(traj[-1])))
    r0 = float(np.min(catalog.cell_size))
    creeping = []  # periods at which the orbit still moves, but slowly (weak damping)
    for k in range(1, st.max_period + 1):
        m = max(4 * k, 32)
        d = np.max(np.abs(traj[R - m:] - traj[R - m - k:R - k]))
        if d <= st.tol * scale:
            cyc = _polished(mod, traj[R - k:].copy(), p, st, k, 100 * st.tol * scale)
            known = catalog.near_point_entry(cyc, slack=10 * st.tol * scale)
            if known is not None:
                return "known", (known, None)
            rho = spectral_radius(mod, cyc[0].copy(), p, st, k)
            if not rho < 1.0:
                return "saddle", (_canonical_cycle(cyc), 1e-6 * scale)
            return _new_cycle(mod, _canonical_cycle(cyc), p, st, catalog, k, rho, r0)
        if d <= SLOW * scale:
            creeping.append(k)
    for k in creeping:  # polish the cycle the orbit creeps towards, then the strict rules
        x = polish_cycle(mod, traj[-1], p, st, k, step_cap=max(r0, 4 * SLOW * scale))
        if x is None:
            continue
        cyc = _cycle_from(mod, x, p, st, k)
        if k > 1 and _min_period(cyc, st.tol * scale) < k:
            continue  # a shorter cycle: its own k is tried (or was)
        tail = traj[R - k:]
        known = catalog.near_point_entry(tail)  # the orbit itself within a known radius
        if known is not None:
            return "known", (known, None)
        if catalog.near_point_entry(cyc) is not None:
            return "unresolved", None  # creeping towards a known cycle, not yet inside its radius
        rho = spectral_radius(mod, x.copy(), p, st, k)
        if not rho < 1.0:
            continue  # an unstable cycle the orbit passes near: not its fate
        cyc = _canonical_cycle(cyc)
        verdict = _new_cycle(mod, cyc, p, st, catalog, k, rho, r0)
        if verdict[0] == "new" and np.sqrt(((tail[:, None, :] - cyc[None]) ** 2).sum(-1)).min() <= verdict[1][4]:
            return verdict
    # recurrence on the coarse cell grid (Datseris & Wagemakers 2022): the orbit has reached an
    # attractor once it visits RECUR consecutive already-visited cells; the attractor's cells
    # are then recorded along a further SET_RECORD samples
    if earlier is not None:
        traj = np.concatenate([earlier, traj])
    cells = catalog.cell_of(traj)
    if np.any(cells < 0):
        return "unresolved", None
    found = _first_recurrent_run(cells, RECUR)
    if found < 0:
        if extend > 0:
            return analyse(mod, traj[-1], p, st, catalog, extend=extend - 1, earlier=traj)
        return "unresolved", None
    more = np.empty((SET_RECORD, 3))
    n = mod.trajectory(traj[-1, 0], traj[-1, 1], traj[-1, 2], p, st.dt, st.sample_steps, more)
    if n < SET_RECORD:
        return "diverged", None
    orbit = np.concatenate([traj[found - RECUR + 1:], more])
    if np.any(catalog.cell_of(orbit) < 0):
        return "unresolved", None
    fine = np.unique(catalog.cell_of(orbit, fine=True))
    known, frac = catalog.set_overlap(fine)
    if known is not None and frac >= 0.5:
        return "known", (known, fine)
    step = max(1, len(orbit) // 64)
    reps = orbit[::step][:64].copy()
    return "new", ("chaotic/other", 0, reps, fine, 0.0)
