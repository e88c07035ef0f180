"""Weakly damped and slowly converging systems at the default classifier settings (issue 15).

Each system's foci contract by only ~1 % per sample, so an orbit needs hundreds of samples to
halve its distance: the trapping-radius test used to wait a fixed ``2·confirm·check_every``
samples and rejected every radius, leaving the whole domain unresolved (−2). The labels are
checked against an independent reference: a long scipy DOP853 integration (flows) or a plain
numpy iteration (the map), assigned to the nearest reference focus."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from basinviz import systems
from basinviz.classify import classify
from basinviz.classify import detect

N = 1000


def _points(spec, n=N, seed=3):
    lo, hi = np.array(spec.domain)
    return lo + np.random.default_rng(seed).random((n, 3)) * (hi - lo)


def _agreement(labels, ref):
    """Fraction of points whose label matches the reference after matching ids by overlap."""
    mapping = {}
    for lab in np.unique(labels):
        vals, cnt = np.unique(ref[labels == lab], return_counts=True)
        mapping[int(lab)] = int(vals[np.argmax(cnt)]) if lab >= 0 else int(lab)
    targets = [v for k, v in mapping.items() if k >= 0]
    assert len(targets) == len(set(targets)), f"two attractors map to one reference basin: {mapping}"
    return float(np.mean(np.array([mapping[int(v)] for v in labels]) == ref)), mapping


def _flow_final(rhs, pts, T):
    sol = solve_ivp(lambda t, u: rhs(*u.reshape(3, -1)).ravel(), (0, T), pts.T.ravel(), method="DOP853",
                    rtol=1e-9, atol=1e-9)
    assert sol.success
    return sol.y[:, -1].reshape(3, -1).T


def _nearest(final, foci, tol):
    d = np.linalg.norm(final[:, None, :] - foci[None], axis=2)
    assert np.all(d.min(1) < tol), "the reference has not converged"
    return np.argmin(d, 1)


def _check(spec, pts, ref, foci, *, agree_min):
    c = classify(spec, pts)
    frac_unres = float(np.mean(c.labels == -2))
    assert frac_unres == 0.0, f"{frac_unres:.1%} unresolved"
    assert len(c.catalog) == len(foci)
    for a in c.catalog.attractors:
        assert a.kind == "fixed point"
        assert np.min(np.linalg.norm(foci - a.points[0], axis=1)) < 1e-6, a.points[0]
    agree, mapping = _agreement(c.labels, ref)
    assert agree >= agree_min, (agree, mapping)
    return c


def spiral_flow():
    """The weakly damped spiral flow of issue 15 (Duffing oscillator + a slaved z)."""
    return systems.system_from_expressions(
        "x' = y\ny' = x - x**3 - d*y\nz' = -z + c*x", kind="flow",
        params={"d": (0.15, 0.0, 1.0), "c": (0.5, 0.0, 2.0)}, domain=((-2, -2, -1), (2, 2, 1)))


def test_spiral_flow_of_issue_15_finds_both_foci_at_defaults():
    spec = spiral_flow()
    pts = _points(spec)
    d, c = 0.15, 0.5
    final = _flow_final(lambda x, y, z: np.array([y, x - x ** 3 - d * y, -z + c * x]), pts, 400.0)
    foci = np.array([[-1.0, 0.0, -c], [1.0, 0.0, c]])
    _check(spec, pts, _nearest(final, foci, 1e-3), foci, agree_min=0.99)


def test_damped_pendulum_creeping_towards_its_foci():
    """Damping 0.03: after the kernel's budget and the discovery record (≈ 610 time units) the
    orbits are still ~1e-4 from their focus — the period test's tolerance (1e-6) is not met and
    the focus is found by Newton polishing of the creeping orbit."""
    d = 0.03
    spec = systems.system_from_expressions(
        "x' = y\ny' = -sin(x) - d*y\nz' = -z + 0.3*sin(x)", kind="flow",
        params={"d": (d, 0.0, 1.0)}, domain=((-3.3, -0.6, -1), (3.3, 0.6, 1)))
    pts = _points(spec)
    final = _flow_final(lambda x, y, z: np.array([y, -np.sin(x) - d * y, -z + 0.3 * np.sin(x)]), pts, 1500.0)
    foci = np.array([[k * 2 * np.pi, 0.0, 0.0] for k in (-1, 0, 1)])
    ref = _nearest(final, foci, 1e-3)
    assert len(np.unique(ref)) == 3
    _check(spec, pts, ref, foci, agree_min=0.98)


def test_weakly_damped_map_with_two_foci():
    """A map: the semi-implicit Euler step of the Duffing oscillator (Jacobian determinant
    1 − h·d, so the foci contract by 0.75 % per iteration)."""
    h, d, c = 0.1, 0.15, 0.5
    spec = systems.system_from_expressions(
        "v = y + h*(x - x**3 - d*y)\nx' = x + h*v\ny' = v\nz' = 0.5*z + c*x", kind="map",
        params={"h": (h, 0.0, 1.0), "d": (d, 0.0, 1.0), "c": (c, 0.0, 1.0)},
        domain=((-2, -2, -1), (2, 2, 1)))
    pts = _points(spec)
    x, y, z = pts.T.copy()
    for _ in range(6000):
        v = y + h * (x - x ** 3 - d * y)
        x, y, z = x + h * v, v, 0.5 * z + c * x
    foci = np.array([[-1.0, 0.0, -2 * c], [1.0, 0.0, 2 * c]])  # z = c·x / (1 − 0.5)
    _check(spec, pts, _nearest(np.stack([x, y, z], 1), foci, 1e-3), foci, agree_min=0.99)


def test_settle_samples_grow_with_weak_contraction():
    st = type("S", (), {"confirm": 3, "check_every": 16, "max_iter": 2000})()
    assert detect.settle_samples(st, 0.5, 1) == 96  # strong contraction: the confirmation span
    assert detect.settle_samples(st, 0.9925, 1) == int(np.ceil(np.log(8) / -np.log(0.9925)))
    assert detect.settle_samples(st, 0.99999, 1) == 2000  # capped at the budget


def test_henon_map_chaotic_set_is_found_on_a_fine_grid():
    """Issue 15's 3-D Hénon map on ±1.5 (the domain a broken link reopened it on): its chaotic set
    covers so many cells of the finer recurrence grid that one 4096-sample record rarely showed 100
    revisits in a row, and 99.6 % of the domain read unresolved. Reference: plain numpy iteration,
    bounded after 3000 iterations (the one attractor) or diverged."""
    spec = systems.system_from_expressions("x' = a - y**2 - b*z\ny' = x\nz' = y", kind="map",
                                           params={"a": (1.76, 0.0, 3.0), "b": (0.1, 0.0, 1.0)},
                                           domain=((-1.5,) * 3, (1.5,) * 3))
    pts = _points(spec)
    x, y, z = pts.T.copy()
    with np.errstate(all="ignore"):
        for _ in range(3000):
            x, y, z = 1.76 - y ** 2 - 0.1 * z, x, y
            x, y, z = (np.where(np.abs(v) > 1e6, np.inf, v) for v in (x, y, z))
    ref = np.where(np.isfinite(x), 0, -1)
    assert 0.9 < np.mean(ref == 0) < 1.0
    c = classify(spec, pts)
    assert np.mean(c.labels == -2) == 0.0
    assert [a.kind for a in c.catalog.attractors] == ["chaotic/other"]
    agree, mapping = _agreement(c.labels, ref)
    assert agree >= 0.99, (agree, mapping)
