"""Acceptance: each built-in map/flow agrees with a slow, independent reference (plain numpy /
scipy, vectorised over points): iterate / integrate long, then assign by the nearest attractor
found by the reference itself (or divergence); label ids are matched by overlap."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from basinviz import systems
from basinviz.classify import classify

N = 2000


def _points(spec, n=N, seed=1):
    lo, hi = np.array(spec.domain)
    return lo + np.random.default_rng(seed).random((n, 3)) * (hi - lo)


def _agreement(labels, ref):
    """Fraction of points on which labels agree after matching ids by overlap (one-to-one)."""
    mapping = {}
    for lab in np.unique(labels):
        if lab < 0:
            mapping[int(lab)] = int(lab)
            continue
        vals, cnt = np.unique(ref[labels == lab], return_counts=True)
        mapping[int(lab)] = int(vals[np.argmax(cnt)])
    targets = [v for k, v in mapping.items() if k >= 0]
    assert len(targets) == len(set(targets)), f"two attractors map to one reference basin: {mapping}"
    mapped = np.array([mapping[int(v)] for v in labels])
    return float(np.mean(mapped == ref)), mapping


def _cluster(final, tol):
    """Reference attractor ids: cluster final states (greedy, in order of first appearance)."""
    centres = []
    ref = np.full(len(final), -1)
    for i, p in enumerate(final):
        if not np.all(np.isfinite(p)):
            continue
        for c, q in enumerate(centres):
            if np.linalg.norm(p - q) < tol:
                ref[i] = c
                break
        else:
            centres.append(p)
            ref[i] = len(centres) - 1
    return ref, np.array(centres)


def _iterate_map(f, pts, n):
    x = pts.T.copy()
    with np.errstate(all="ignore"):
        for _ in range(n):
            x = np.array(f(*x))
            x[:, ~np.all(np.isfinite(x), axis=0) | (np.abs(x).max(axis=0) > 1e6)] = np.nan
    return x.T


def test_game3d_reference():
    spec = systems.system("game3d")
    pts = _points(spec)
    mu, lam = 1.95, 0.5

    def f(x, y, z):
        return ((1 - lam) * x + lam * mu * (y * (1 - y) + z * (1 - z)),
                (1 - lam) * y + lam * mu * (z * (1 - z) + x * (1 - x)),
                (1 - lam) * z + lam * mu * (x * (1 - x) + y * (1 - y)))

    final = _iterate_map(f, pts, 3000)
    ref, centres = _cluster(final, 1e-4)
    assert len(centres) == 4  # Nash + 3 permutations
    c = classify(spec, pts)
    agree, mapping = _agreement(c.labels, ref)
    assert agree >= 0.99, (agree, mapping)
    assert len(c.catalog) == 4 and all(a.kind == "fixed point" for a in c.catalog.attractors)
    nash = 1 - 1 / (2 * mu)
    assert any(np.allclose(a.points[0], nash, atol=1e-6) for a in c.catalog.attractors)


def test_newton3d_reference():
    spec = systems.system("newton3d")
    pts = _points(spec)
    a = 2.0

    def f(x, y, z):
        F = np.array([x * x - y - a, y * y - z - a, z * z - x - a])
        J = np.empty((len(x), 3, 3))
        J[:] = 0
        J[:, 0, 0], J[:, 0, 1] = 2 * x, -1
        J[:, 1, 1], J[:, 1, 2] = 2 * y, -1
        J[:, 2, 0], J[:, 2, 2] = -1, 2 * z
        with np.errstate(all="ignore"):
            ok = np.abs(np.linalg.det(J)) > 1e-300
            d = np.full((len(x), 3), np.nan)
            d[ok] = np.linalg.solve(J[ok], F.T[ok][..., None])[..., 0]
        return x - d[:, 0], y - d[:, 1], z - d[:, 2]

    final = _iterate_map(f, pts, 200)
    # the 8 roots: t fixed point of g∘g∘g with g(t) = t² − a, root = (t, g(t), g(g(t)))
    g = np.polynomial.Polynomial([-a, 0, 1])
    ts = (g(g(g)) - np.polynomial.Polynomial([0, 1])).roots()
    ts = np.real(ts[np.abs(ts.imag) < 1e-9])
    roots = np.array([(t, g(t), g(g(t))) for t in ts])
    assert len(roots) == 8
    d = np.linalg.norm(final[:, None, :] - roots[None], axis=2)
    ref = np.where(np.isfinite(d).all(1) & (np.nan_to_num(d, nan=1).min(1) < 1e-6),
                   np.argmin(np.nan_to_num(d, nan=1e9), 1), -1)
    c = classify(spec, pts)
    agree, mapping = _agreement(c.labels, ref)
    assert agree >= 0.99, (agree, mapping)
    assert len(c.catalog) == 8


def _flow_reference(rhs, pts, T, *, rtol=1e-8):
    def F(t, u):
        return rhs(*u.reshape(3, -1)).ravel()

    sol = solve_ivp(F, (0, T), pts.T.ravel(), method="DOP853", rtol=rtol, atol=rtol)
    assert sol.success
    return sol.y[:, -1].reshape(3, -1).T


def _rk4_numpy(rhs, pts, dt, n):
    """Classical RK4 with a fixed step, vectorised over points in plain numpy (independent of the
    generated numba kernels; its accuracy is checked against solve_ivp in test_classify.py)."""
    u = pts.T.copy()
    h2, h6 = 0.5 * dt, dt / 6.0
    with np.errstate(all="ignore"):
        for _ in range(n):
            k1 = rhs(*u)
            k2 = rhs(*(u + h2 * k1))
            k3 = rhs(*(u + h2 * k2))
            k4 = rhs(*(u + dt * k3))
            u = u + h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return u.T


def test_lorenz_reference():
    # the default rho = 20 has a chaotic saddle (transient chaos): for ~2 % of random points the
    # fate depends on the integration error itself (two scipy references at rtol 1e-8 / 1e-10
    # disagree on 1.9 %), so the reference integrates with the documented method and step
    # (RK4, dt = settings.dt) — its own numpy code — for t = 150 (all orbits are within 0.5 of
    # C± by t = 82) and assigns each point to the nearer fixed point. See docs/CLASSIFY.md.
    spec = systems.system("lorenz")
    pts = _points(spec)
    s, r, b = 10.0, 20.0, 8 / 3
    assert dict(zip(spec.param_names, spec.param_array())) == {"sigma": s, "rho": r, "beta": b}

    def rhs(x, y, z):
        return np.array([s * (y - x), x * (r - z) - y, x * y - b * z])

    dt = spec.settings.dt
    final = _rk4_numpy(rhs, pts, dt, int(round(150.0 / dt)))
    c0 = np.sqrt(b * (r - 1))
    fixed = np.array([[-c0, -c0, r - 1], [c0, c0, r - 1]])
    d = np.linalg.norm(final[:, None] - fixed[None], axis=2)
    assert np.all(d.min(1) < 0.5)
    ref = np.argmin(d, 1)
    c = classify(spec, pts)
    agree, mapping = _agreement(c.labels, ref)
    assert agree >= 0.99, (agree, mapping)
    assert len(c.catalog) == 2


def test_thomas_reference():
    spec = systems.system("thomas")
    pts = _points(spec)
    b = 0.5

    def rhs(x, y, z):
        return np.array([np.sin(y) - b * x, np.sin(z) - b * y, np.sin(x) - b * z])

    final = _flow_reference(rhs, pts, 100.0, rtol=1e-7)
    ref, centres = _cluster(final, 1e-2)
    assert len(centres) == 2
    c = classify(spec, pts)
    agree, mapping = _agreement(c.labels, ref)
    assert agree >= 0.99, (agree, mapping)


@pytest.mark.slow
def test_lorenz84_reference():
    # at the defaults (dt = 0.0025, 80 steps per sample): with RK4 at dt = 0.01 the integration
    # error (~1e-7 by t = 2) flipped the fate of ~1.5 % of random points near the fractal basin
    # boundaries, hence that default (docs/SYSTEMS.md).
    spec = systems.system("lorenz84")
    assert spec.settings.dt == 0.0025
    pts = _points(spec)
    a, b, F, G = 0.25, 4.0, 6.846, 1.287

    def rhs(x, y, z):
        return np.array([-y * y - z * z - a * x + a * F, x * y - b * x * z - y + G, b * x * y + x * z - z])

    final = _flow_reference(rhs, pts, 500.0, rtol=1e-9)
    # reference attractor signature: x-range of the orbit over a further 60 time units
    sol = solve_ivp(lambda t, u: rhs(*u.reshape(3, -1)).ravel(), (0, 60), final.T.ravel(), method="DOP853",
                    rtol=1e-7, atol=1e-7, t_eval=np.linspace(0, 60, 1200))
    xs = sol.y.reshape(3, len(pts), -1)[0]
    sig = np.stack([xs.min(1), xs.max(1)], 1)
    ref, centres = _cluster(sig, 0.05)
    assert len(centres) == 4  # fixed point + three large orbits (x ranges ~[-0.43, 2.10], [-0.62, 2.18], [0.65, 1.42])
    c = classify(spec, pts)
    agree, mapping = _agreement(c.labels, ref)
    assert len(centres) == len(c.catalog), (centres, c.catalog)
    assert agree >= 0.99, (agree, mapping)
