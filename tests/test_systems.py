"""SystemSpec validation, hash, JSON, disk cache, and every built-in's documented attractors."""
from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from basinviz.systems import (ClassifierSettings, ExpressionError, Param, SpecError, SystemSpec, compile_field,
                              compile_rhs, evaluate_field, evaluate_rhs, list_systems, load_module, rhs_source,
                              system, system_from_expressions)

FLOWS = [n for n in list_systems() if system(n).kind == "flow"]
MAPS = [n for n in list_systems() if system(n).kind == "map"]
FIELDS = [n for n in list_systems() if system(n).kind == "field"]


def test_builtin_list():
    assert set(list_systems()) >= {"game3d", "lorenz", "thomas", "lorenz84", "newton3d", "spheres", "torus",
                                   "voronoi"}
    assert not any("quad3d" in n.lower() for n in list_systems())
    for n in list_systems():
        s = system(n)
        assert s.name == n and s.description and s.source
        lo, hi = np.array(s.domain)
        assert np.all(lo < hi)


# ---- validation ------------------------------------------------------------------------

def test_unknown_parameter_names_it_and_lists_valid():
    with pytest.raises(SpecError) as info:
        system("lorenz", rh=3.0)
    msg = str(info.value)
    assert "'rh'" in msg and "sigma" in msg and "rho" in msg and "beta" in msg
    with pytest.raises(SpecError, match="unknown system 'quad3d'"):
        system("quad3d")


def test_out_of_range_and_non_finite_values():
    with pytest.raises(SpecError) as info:
        system("game3d", mu=9.0)
    assert "mu1" in str(info.value) and "9.0" in str(info.value) and "[0.0, 4.0]" in str(info.value)
    with pytest.raises(SpecError, match="finite"):
        system("lorenz", rho=float("nan"))
    with pytest.raises(SpecError, match="finite"):
        system("lorenz", rho=float("inf"))
    with pytest.raises(SpecError, match="must be a number"):
        system("lorenz", rho="big")
    with pytest.raises(SpecError, match="default 5.0 outside"):
        Param("k", 5.0, 0.0, 1.0)


@pytest.mark.parametrize("lo,hi,fragment", [
    ((0, 0, 0), (1, 0, 1), "axis 1 has lo=0.0, hi=0.0"),
    ((0, 2, 0), (1, 1, 1), "axis 1"),
    ((0, 0, float("nan")), (1, 1, 1), "finite"),
    ((0, 0, 0), (1, 1, float("inf")), "finite"),
    ((0, 0), (1, 1), "shape (2, 3)"),
    (("a", 0, 0), (1, 1, 1), "must be ((lo"),
])
def test_bad_domains(lo, hi, fragment):
    with pytest.raises(SpecError) as info:
        system("lorenz").with_domain(lo, hi)
    assert fragment in str(info.value)


def test_settings_validation():
    with pytest.raises(SpecError, match="max_iter must be a positive integer"):
        ClassifierSettings(max_iter=0)
    with pytest.raises(SpecError, match="dt must be > 0"):
        system("lorenz").with_settings(dt=-1.0)
    with pytest.raises(SpecError, match="diverge_norm must be <= 1e150"):
        ClassifierSettings(diverge_norm=1e200)
    with pytest.raises(SpecError, match="unknown classifier setting"):
        system("lorenz").with_settings(speed=3)
    with pytest.raises(SpecError, match="admissible"):
        ClassifierSettings(admissible=((0, 0, 0), (0, 1, 1)))
    s = system("game3d").with_settings(admissible=((-1, -1, -1), (2, 2, 2)))
    assert s.settings.admissible == ((-1.0, -1.0, -1.0), (2.0, 2.0, 2.0))


def test_spec_construction_checks_expressions():
    with pytest.raises(ExpressionError, match="unknown name 'w'"):
        SystemSpec(name="bad", kind="map", equations=("x", "y", "w"))
    with pytest.raises(SpecError, match="needs 3 equation"):
        SystemSpec(name="bad", kind="map", equations=("x", "y"))
    with pytest.raises(SpecError, match="kind must be one of"):
        SystemSpec(name="bad", kind="ode", equations=("x", "y", "z"))
    with pytest.raises(SpecError, match="used twice"):
        SystemSpec(name="bad", kind="map", equations=("x", "y", "z"), params=(Param("x", 0, 0, 1),))


def test_game3d_aliases_and_overrides():
    s = system("game3d", mu=2.1, lam2=0.3)
    assert s.param_values == {"mu1": 2.1, "mu2": 2.1, "mu3": 2.1, "lam1": 0.5, "lam2": 0.3, "lam3": 0.5}
    s = system("game3d", mu1=1.8, mu=2.0)  # explicit per-firm value wins regardless of order
    assert s.param_values["mu1"] == 1.8 and s.param_values["mu2"] == 2.0
    np.testing.assert_array_equal(s.param_array(), [1.8, 2.0, 2.0, 0.5, 0.5, 0.5])
    assert s.param_array().dtype == np.float64


# ---- hash and JSON ---------------------------------------------------------------------

def test_hash_changes_with_everything_that_affects_labels():
    base = system("lorenz")
    variants = [
        base.with_params(rho=21.0),
        base.with_domain((-30, -30, -10), (30, 30, 51)),
        base.with_settings(max_iter=3001),
        base.with_settings(dt=0.005),
        base.with_settings(grid_box=((-40, -40, -20), (40, 40, 60))),
        dataclasses.replace(base, equations=("sigma * (y - x)", "x * (rho - z) - y", "x * y - beta * z + 0")),
        dataclasses.replace(base, definitions=(("q", "1"),)),
        dataclasses.replace(base, kind="map"),
    ]
    hashes = {v.hash for v in variants} | {base.hash}
    assert len(hashes) == len(variants) + 1
    same = dataclasses.replace(base, description="other words", source="elsewhere")
    assert same.hash == base.hash
    assert base.with_params(rho=20.0).hash == base.hash
    assert len(base.hash) == 64 and int(base.hash, 16) >= 0


def test_hash_stable_across_processes():
    code = "from basinviz.systems import system, list_systems; print(' '.join(system(n).hash for n in list_systems()))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONHASHSEED": "123"})
    assert out.stdout.split() == [system(n).hash for n in list_systems()]


@pytest.mark.parametrize("name", list_systems())
def test_json_round_trip_exact(name):
    s = system(name)
    if s.params:
        p = s.params[0]
        s = s.with_params(**{p.name: (p.lo + p.hi) / 3})  # a float with a long repr
    s = s.with_settings(admissible=((-1e5, -1e5, -1e5), (1e5, 1e5, 1e5)))
    back = SystemSpec.from_json(s.to_json())
    assert back == s and back.hash == s.hash
    assert json.loads(back.to_json()) == json.loads(s.to_json())


def test_json_errors():
    with pytest.raises(SpecError, match="malformed system JSON"):
        SystemSpec.from_json("{nope")
    d = json.loads(system("lorenz").to_json())
    d["values"] = [["rho", 500.0]]
    with pytest.raises(SpecError, match="outside its range"):
        SystemSpec.from_json(json.dumps(d))
    del d["equations"]
    with pytest.raises(SpecError, match="malformed"):
        SystemSpec.from_json(json.dumps(d))


@pytest.mark.parametrize("name", list_systems())
def test_to_text_round_trip(name):
    s = system(name)
    back = system_from_expressions(s.to_text(), kind=s.kind, variables=s.variables, params=s.params,
                                   domain=s.domain, name=s.name, settings=s.settings)
    assert back.equations == s.equations and back.definitions == s.definitions
    assert back.hash == s.hash


def test_custom_system_round_trip():
    s = system_from_expressions("r = x*x\nx' = a*r\ny' = y\nz' = where(z > 0, z, -z)",
                                params={"a": (0.5, 0.0, 1.0)}, name="c", domain=((0, 0, 0), (1, 2, 3)))
    assert SystemSpec.from_json(s.to_json()) == s


# ---- code generation and the disk cache ------------------------------------------------

def test_rhs_source_is_embeddable(tmp_path):
    s = system("game3d")
    src = rhs_source(s) + textwrap.dedent("""
        @_bv_numba.njit(cache=True, error_model='numpy')
        def orbit_end(x, y, z, p, n):
            for _ in range(n):
                x, y, z = rhs(x, y, z, p)
            return x, y, z
        """)
    mod = load_module(src, tag="test_embed")
    end = mod.orbit_end(0.7, 0.75, 0.73, s.param_array(), 2000)  # slowest eigenvalue 0.975
    assert end == pytest.approx((1 - 1 / 3.9,) * 3, abs=1e-9)
    assert load_module(src, tag="again") is mod


def test_second_process_loads_from_disk_cache(tmp_path):
    code = textwrap.dedent("""
        import sys
        from basinviz.systems import system, compile_rhs, cache_dir
        s = system('thomas')
        f = compile_rhs(s)
        f(0.1, 0.2, 0.3, s.param_array())
        print(sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values()), cache_dir())
        """)
    env = {**os.environ, "BASINVIZ_CACHE": str(tmp_path / "kc")}
    first = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
    second = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
    h1, m1, d1 = first.stdout.split()
    h2, m2, d2 = second.stdout.split()
    assert d1 == d2 == str(tmp_path / "kc")
    assert (int(h1), int(m1)) == (0, 1) and (int(h2), int(m2)) == (1, 0)
    assert any(p.suffix == ".nbi" for p in (tmp_path / "kc").rglob("*"))


# ---- references (plain Python) for every built-in --------------------------------------

def ref_game3d(q, p):
    mu, lam = p[:3], p[3:]
    out = []
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        out.append((1 - lam[i]) * q[i] + lam[i] * mu[i] * (q[j] * (1 - q[j]) + q[k] * (1 - q[k])))
    return out


def ref_lorenz(u, p):
    s, r, b = p
    x, y, z = u
    return [s * (y - x), x * (r - z) - y, x * y - b * z]


def ref_thomas(u, p):
    x, y, z = u
    return [math.sin(y) - p[0] * x, math.sin(z) - p[0] * y, math.sin(x) - p[0] * z]


def ref_lorenz84(u, p):
    a, b, F, G = p
    x, y, z = u
    return [-y * y - z * z - a * x + a * F, x * y - b * x * z - y + G, b * x * y + x * z - z]


def newton_F(u, a):
    x, y, z = u
    return np.array([x * x - y - a, y * y - z - a, z * z - x - a])


def newton_J(u):
    x, y, z = u
    return np.array([[2 * x, -1, 0], [0, 2 * y, -1], [-1, 0, 2 * z]], dtype=float)


def ref_newton3d(u, p):
    u = np.asarray(u, dtype=float)
    return list(u - np.linalg.solve(newton_J(u), newton_F(u, p[0])))


def ref_sierpinski(u, p):
    x, y, z = u
    fx, fy = x % 1.0, y % 1.0
    if abs(z) > 0.6:
        return [0.0, 0.0, 0.8 if z > 0 else -0.8]
    if fx >= 0.5 and fy >= 0.5:
        return [0.0, 0.0, 0.8 if fx < 0.75 else -0.8]
    return [(2 * fx) % 1.0, (2 * fy) % 1.0, z / 2]


REFS = {"sierpinski": ref_sierpinski, "game3d": ref_game3d, "lorenz": ref_lorenz, "thomas": ref_thomas, "lorenz84": ref_lorenz84,
        "newton3d": ref_newton3d}


@pytest.mark.parametrize("name", MAPS + FLOWS)
def test_compiled_rhs_agrees_with_reference(name):
    assert name in REFS
    rng = np.random.default_rng(7)
    for trial in range(2):
        s = system(name)
        if trial:  # random parameters within the ranges
            s = s.with_params(**{p.name: rng.uniform(p.lo, p.hi) for p in s.params})
        lo, hi = np.array(s.domain)
        pts = rng.uniform(lo, hi, (300, 3))
        got = evaluate_rhs(s, pts)
        f = compile_rhs(s)
        p = s.param_array()
        for u, g in zip(pts, got):
            want = REFS[name](list(u), list(p))
            np.testing.assert_allclose(g, want, rtol=1e-11, atol=1e-11)
            np.testing.assert_allclose(f(*u, p), want, rtol=1e-11, atol=1e-11)


def num_jacobian(f, u, p, h=1e-6):
    J = np.empty((3, 3))
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        J[:, k] = (np.array(f(*(u + e), p)) - np.array(f(*(u - e), p))) / (2 * h)
    return J


def test_game3d_fixed_points_and_five_regions():
    s = system("game3d")
    f, p = compile_rhs(s), s.param_array()
    nash = np.full(3, 1 - 1 / (2 * 1.95))
    assert nash == pytest.approx(np.full(3, 0.7436), abs=5e-5)
    # the off-diagonal fixed points: solve from the documented approximation (scipy independent of us)
    from scipy.optimize import fsolve

    offs = [fsolve(lambda u: np.array(ref_game3d(u, p)) - u, np.roll([0.5461, 0.5461, 0.9667], k), xtol=1e-14)
            for k in range(3)]
    for fp in [nash] + offs:
        assert np.allclose(f(*fp, p), fp, atol=1e-12)
        rho = max(abs(np.linalg.eigvals(num_jacobian(f, fp, p))))
        assert rho < 1, rho
    np.testing.assert_allclose(offs[0], [0.5461, 0.5461, 0.9667], atol=1e-4)
    # all five regions in the default domain (numpy iteration, independent of compile_rhs)
    rng = np.random.default_rng(0)
    q = rng.uniform(*np.array(s.domain), (20000, 3))
    with np.errstate(all="ignore"):
        for _ in range(600):
            a = q * (1 - q)
            q = 0.5 * q + 0.5 * 1.95 * (a.sum(1, keepdims=True) - a)
    finite = np.all(np.isfinite(q), 1) & (np.abs(q).max(1) < 1e6)
    assert 0.05 < 1 - finite.mean() < 0.95
    for fp in [nash] + offs:
        frac = np.mean(np.linalg.norm(q - fp, axis=1) < 1e-6)
        assert frac > 0.02, (fp, frac)


def test_game3d_mu_override_breaks_symmetry():
    s = system("game3d", mu1=2.0)
    f, p = compile_rhs(s), s.param_array()
    a, b, c = f(0.3, 0.4, 0.5, p)
    assert a == pytest.approx(0.5 * 0.3 + 0.5 * 2.0 * (0.4 * 0.6 + 0.5 * 0.5))
    assert b == pytest.approx(0.5 * 0.4 + 0.5 * 1.95 * (0.5 * 0.5 + 0.3 * 0.7))


def rk4(fun, u, dt, n):
    for _ in range(n):
        k1 = fun(u)
        k2 = fun(u + dt / 2 * k1)
        k3 = fun(u + dt / 2 * k2)
        k4 = fun(u + dt * k3)
        u = u + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return u


def test_lorenz_fixed_points_stable_and_symmetric():
    s = system("lorenz")
    f, p = compile_rhs(s), s.param_array()
    c = math.sqrt(8 / 3 * 19)
    for sign in (1, -1):
        fp = np.array([sign * c, sign * c, 19.0])
        assert np.allclose(f(*fp, p), 0, atol=1e-12)
        assert np.linalg.eigvals(num_jacobian(f, fp, p)).real.max() < 0
    assert np.linalg.eigvals(num_jacobian(f, np.zeros(3), p)).real.max() > 0  # origin: saddle
    u = np.array([3.0, -7.0, 12.0])
    fx = np.array(f(*u, p))
    fm = np.array(f(-u[0], -u[1], u[2], p))
    np.testing.assert_allclose(fm, [-fx[0], -fx[1], fx[2]])


def test_thomas_two_fixed_points_attract_everything():
    s = system("thomas")
    f, p = compile_rhs(s), s.param_array()
    from scipy.optimize import brentq

    t = brentq(lambda t: math.sin(t) - 0.5 * t, 1.0, 2.5)
    assert t == pytest.approx(1.8955, abs=1e-4)
    for fp in (np.full(3, t), np.full(3, -t)):
        assert np.allclose(f(*fp, p), 0, atol=1e-12)
        assert np.linalg.eigvals(num_jacobian(f, fp, p)).real.max() < 0
    assert np.linalg.eigvals(num_jacobian(f, np.zeros(3), p)).real.max() > 0
    rng = np.random.default_rng(2)
    u = rng.uniform(*np.array(s.domain), (400, 3))
    fun = lambda u: np.stack([np.sin(u[:, 1]) - 0.5 * u[:, 0], np.sin(u[:, 2]) - 0.5 * u[:, 1],
                              np.sin(u[:, 0]) - 0.5 * u[:, 2]], 1)
    u = rk4(fun, u, 0.1, 1500)
    d = np.minimum(np.linalg.norm(u - t, axis=1), np.linalg.norm(u + t, axis=1))
    assert np.all(d < 1e-4)
    frac = np.mean(u[:, 0] > 0)
    assert 0.3 < frac < 0.7


def test_lorenz84_fixed_point_and_two_large_attractors():
    from basinviz.classify import classify
    from basinviz.systems.codegen import orbit_kernel

    s = system("lorenz84")
    f, p = compile_rhs(s), s.param_array()
    from scipy.optimize import fsolve

    fp = fsolve(lambda u: np.array(ref_lorenz84(u, p)), [0.0175, 1.3033, 0.0926], xtol=1e-12)
    np.testing.assert_allclose(fp, [0.0175, 1.3033, 0.0926], atol=1e-4)
    assert np.allclose(f(*fp, p), 0, atol=1e-10)
    assert np.linalg.eigvals(num_jacobian(f, fp, p)).real.max() < 0
    # two large-amplitude attractors (docs/SYSTEMS.md): start on each and record the extent of
    # basinviz's own orbit integrator (the kernel behind picked orbits: RK4, dt 0.02) after a transient
    starts = np.array([[1.1876, -0.4172, 0.0133], [-0.3723, 0.8613, -0.7941], [1.5, 0.0, 0.0]])
    orbit = orbit_kernel(s)
    lo, hi = [], []
    for x0 in starts:
        u = orbit(x0, p, 2500, True, 0.02, 1, 1e6)
        assert len(u) == 2500  # stays bounded
        o = orbit(u[-1].copy(), p, 1500, True, 0.02, 4, 1e6)
        lo.append(o.min(0))
        hi.append(o.max(0))
    lo, hi = np.array(lo), np.array(hi)
    # the documented extents (x in [-0.62, 2.18] and [-0.43, 2.10]); 0.03: the orbit's samples
    # every 0.08 time units over 120 time units reach the extremes to about 0.01
    np.testing.assert_allclose(lo[0], [-0.62, -1.70, -1.72], atol=0.03)
    np.testing.assert_allclose(hi[0], [2.18, 2.06, 1.58], atol=0.03)
    np.testing.assert_allclose(lo[1], [-0.43, -1.76, -1.65], atol=0.03)
    np.testing.assert_allclose(hi[1], [2.10, 1.85, 1.67], atol=0.03)
    assert np.all(hi - lo > 1.0)  # large amplitude, not converging to the fixed point
    dlo, dhi = np.array(s.domain)
    assert np.all(lo > dlo) and np.all(hi < dhi)  # the attractors lie in the default domain
    # an independent integrator (this file's numpy RK4 of the reference equations) agrees
    fun = lambda u: np.array(ref_lorenz84(u.T, p)).T
    u = rk4(fun, starts, 0.02, 2500)
    rlo, rhi = u.copy(), u.copy()
    for _ in range(1500):
        u = rk4(fun, u, 0.02, 4)
        rlo, rhi = np.minimum(rlo, u), np.maximum(rhi, u)
    np.testing.assert_allclose(lo, rlo, atol=0.02)
    np.testing.assert_allclose(hi, rhi, atol=0.02)
    # and basinviz's classifier tells the three apart: the fixed point, and two different attractors
    c = classify(s, np.vstack([fp, starts[:2]]))
    kinds = [c.catalog.attractors[k].kind for k in c.labels.tolist()]
    assert kinds[0] == "fixed point" and len(set(c.labels.tolist())) == 3, (c.labels, kinds)
    assert kinds[1] != "fixed point" and kinds[2] != "fixed point", kinds


def newton_roots(a=2.0):
    th = [2 * math.pi * k / 7 for k in range(4)] + [2 * math.pi * k / 9 for k in (1, 2, 3, 4)]
    g = lambda t: t * t - a
    return np.array([[2 * math.cos(t), g(2 * math.cos(t)), g(g(2 * math.cos(t)))] for t in th])


def test_newton3d_roots_are_superattracting_fixed_points():
    s = system("newton3d")
    f, p = compile_rhs(s), s.param_array()
    roots = newton_roots()
    assert len(np.unique(np.round(roots, 8), axis=0)) == 8
    for r in roots:
        assert np.allclose(newton_F(r, 2.0), 0, atol=1e-12)
        assert np.allclose(f(*r, p), r, atol=1e-12)
        assert np.abs(num_jacobian(f, r, p)).max() < 1e-6  # Newton: zero derivative at a simple root
    rng = np.random.default_rng(5)
    pts = rng.uniform(*np.array(s.domain), (3000, 3))
    for _ in range(80):
        pts = evaluate_rhs(s, pts)
    d = np.linalg.norm(pts[:, None, :] - roots[None], axis=2).min(1)
    conv = d < 1e-9
    assert conv.mean() > 0.98
    hits = np.bincount(np.linalg.norm(pts[conv, None, :] - roots[None], axis=2).argmin(1), minlength=8)
    assert np.all(hits > 0)  # every root has a basin in the domain
    sing = f(0.5, 0.5, 0.5, p)  # 8xyz = 1: singular Jacobian -> non-finite, the classifier says -1
    assert not np.all(np.isfinite(sing))


# ---- analytic label fields -------------------------------------------------------------

def test_spheres_field():
    s = system("spheres")
    v = s.param_values
    g, p = compile_field(s), s.param_array()
    ca = (-v["sep"] / 2, v["yoff"], v["zoff"])
    cb = (v["sep"] / 2, v["yoff"], v["zoff"])
    assert g(*ca, p) == 2 and g(ca[0] - 0.4, ca[1], ca[2], p) == 1 and g(*cb, p) == 3 and g(0.9, 0.9, 0.9, p) == 0
    rng = np.random.default_rng(0)
    pts = rng.uniform(-1, 1, (5000, 3))
    da = ((pts - ca) ** 2).sum(1)
    db = ((pts - cb) ** 2).sum(1)
    want = np.where(da < v["ra"] ** 2, np.where(da < v["rin"] ** 2, 2, 1), np.where(db < v["rb"] ** 2, 3, 0))
    got = evaluate_field(s, pts)
    assert got.dtype == np.int16
    np.testing.assert_array_equal(got, want)
    assert set(np.unique(got)) == {0, 1, 2, 3}


def test_torus_field():
    s = system("torus", R=0.5, r=0.2)
    pts = np.random.default_rng(1).uniform(-1, 1, (5000, 3))
    want = ((np.hypot(pts[:, 0], pts[:, 1]) - 0.5) ** 2 + pts[:, 2] ** 2 < 0.04).astype(np.int16)
    np.testing.assert_array_equal(evaluate_field(s, pts), want)
    assert evaluate_field(s, np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0]])).tolist() == [0, 1]


def test_voronoi_field_has_quadruple_points():
    s = system("voronoi")
    v = s.param_values
    seeds = np.array([[v[f"s{i}{a}"] for a in "xyz"] for i in range(1, 6)])
    pts = np.random.default_rng(2).uniform(-1, 1, (20000, 3))
    want = np.argmin(((pts[:, None, :] - seeds[None]) ** 2).sum(2), axis=1)
    got = evaluate_field(s, pts)
    np.testing.assert_array_equal(got, want)
    assert set(np.unique(got)) == set(range(5))
    # quadruple points (docs/SYSTEMS.md: "four cells meet at quadruple points"): the Voronoi vertices, i.e. circumcentres of four seeds with no seed nearer.
    # Every such vertex inside the domain must show exactly its four labels in a small ball around it
    # (radius below a quarter of the gap to the fifth seed's distance, so no other label can appear)
    import itertools

    found = []
    for quad in itertools.combinations(range(5), 4):
        q = seeds[list(quad)]
        A = 2 * (q[1:] - q[0])
        if abs(np.linalg.det(A)) < 1e-9:
            continue  # four coplanar seeds: no common circumcentre
        c = np.linalg.solve(A, (q[1:] ** 2).sum(1) - (q[0] ** 2).sum())
        dist = np.linalg.norm(seeds - c, axis=1)
        other = [k for k in range(5) if k not in quad]
        gap = dist[other].min() - dist[list(quad)].max()
        if gap <= 0 or not np.all(np.abs(c) < 1):
            continue  # not a Voronoi vertex (a fifth seed is nearer), or outside the domain
        found.append(quad)
        r = min(0.01, gap / 4)
        ball = c + np.random.default_rng(3).uniform(-1, 1, size=(4000, 3)) * r / np.sqrt(3)
        assert set(np.unique(evaluate_field(s, ball)).tolist()) == set(quad), (quad, c)
    # the defaults (seed 5 near the centre, four seeds around it) have four, one per outer triple
    assert len(found) == 4, found
