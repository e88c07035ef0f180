"""Built-in systems, every one written in the expression language (one compile path).

See docs/SYSTEMS.md for equations, parameters, domains, attractors and sources.
"""
from __future__ import annotations

import math
from typing import Callable

from .spec import ClassifierSettings, Param, SystemSpec

__all__ = ["BUILTINS", "builtin"]


def _game3d() -> SystemSpec:
    eqs = tuple(
        f"(1 - lam{i}) * q{i} + lam{i} * mu{i} * (q{j} * (1 - q{j}) + q{k} * (1 - q{k}))"
        for i, j, k in ((1, 2, 3), (2, 3, 1), (3, 1, 2))
    )
    params = tuple(Param(f"mu{i}", 1.95, 0.0, 4.0, f"reaction strength of firm {i} (set all with mu)") for i in (1, 2, 3))
    params += tuple(Param(f"lam{i}", 0.5, 0.0, 1.0, f"adjustment speed of firm {i} (set all with lam)") for i in (1, 2, 3))
    return SystemSpec(
        name="game3d",
        kind="map",
        variables=("q1", "q2", "q3"),
        equations=eqs,
        params=params,
        aliases=(("mu", ("mu1", "mu2", "mu3")), ("lam", ("lam1", "lam2", "lam3"))),
        domain=((-0.5, -0.5, -0.5), (1.8, 1.8, 1.8)),
        settings=ClassifierSettings(max_iter=4000, check_every=16, diverge_norm=1e6, tol=1e-9,
                                    max_period=16, grid_res=64, confirm=3),
        description=(
            "Cournot duopoly game with three oligopolists and adaptive expectations. At the defaults "
            "four stable fixed points coexist: the Nash point (0.7436,)*3 and the three permutations of "
            "(0.5461, 0.5461, 0.9667); infeasible orbits diverge."
        ),
        source=("G. I. Bischi, H. N. Agiza, M. Kopel, 'Multistability in a dynamic Cournot game with three "
                "oligopolists', Mathematics and Computers in Simulation 51 (1999) 63-90."),
    )


def _lorenz() -> SystemSpec:
    return SystemSpec(
        name="lorenz",
        kind="flow",
        equations=("sigma * (y - x)", "x * (rho - z) - y", "x * y - beta * z"),
        params=(
            Param("sigma", 10.0, 0.1, 50.0, "Prandtl number"),
            Param("rho", 20.0, 0.0, 100.0, "Rayleigh number (C± stable for 1 < rho < 24.74)"),
            Param("beta", 8.0 / 3.0, 0.1, 10.0, "geometric factor"),
        ),
        domain=((-30.0, -30.0, -10.0), (30.0, 30.0, 50.0)),
        settings=ClassifierSettings(max_iter=3000, check_every=16, diverge_norm=1e6, dt=0.01,
                                    sample_steps=10, tol=1e-4, max_period=16, grid_res=64, confirm=3),
        description=("Lorenz convection model. For 1 < rho < 24.74 the two fixed points "
                     "C± = (±sqrt(beta(rho-1)), ±sqrt(beta(rho-1)), rho-1) are stable attractors; "
                     "at rho=20 orbits may wander on a chaotic saddle (transient chaos) before settling."),
        source="E. N. Lorenz, 'Deterministic nonperiodic flow', J. Atmos. Sci. 20 (1963) 130-141.",
    )


def _thomas() -> SystemSpec:
    return SystemSpec(
        name="thomas",
        kind="flow",
        equations=("sin(y) - b * x", "sin(z) - b * y", "sin(x) - b * z"),
        params=(Param("b", 0.5, 0.01, 1.5, "damping (two stable fixed points for 0.33 < b < 1)"),),
        domain=((-4.0, -4.0, -4.0), (4.0, 4.0, 4.0)),
        settings=ClassifierSettings(max_iter=2000, check_every=16, diverge_norm=1e6, dt=0.05,
                                    sample_steps=10, tol=1e-5, max_period=16, grid_res=64, confirm=3),
        description=("Thomas' cyclically symmetric flow. At b=0.5 the origin is unstable and the two "
                     "symmetric fixed points ±(t, t, t), sin t = b t (t = 1.8955), are the only attractors."),
        source=("R. Thomas, 'Deterministic chaos seen in terms of feedback circuits: analysis, synthesis, "
                "labyrinth chaos', Int. J. Bifurcation and Chaos 9 (1999) 1889-1905."),
    )


def _lorenz84() -> SystemSpec:
    return SystemSpec(
        name="lorenz84",
        kind="flow",
        equations=("-y**2 - z**2 - a * x + a * F", "x * y - b * x * z - y + G", "b * x * y + x * z - z"),
        params=(
            Param("a", 0.25, 0.01, 2.0, "damping of the westerly wind"),
            Param("b", 4.0, 0.1, 10.0, "displacement of waves by the westerly"),
            Param("F", 6.846, 0.0, 20.0, "symmetric thermal forcing"),
            Param("G", 1.287, 0.0, 5.0, "asymmetric thermal forcing"),
        ),
        domain=((-1.5, -2.5, -2.5), (2.5, 2.5, 2.5)),
        settings=ClassifierSettings(max_iter=3000, check_every=16, diverge_norm=1e6, dt=0.0025,
                                    sample_steps=80, tol=1e-5, max_period=16, grid_res=64, confirm=3),
        description=("Lorenz' 1984 low-order model of the general circulation. At the defaults a stable "
                     "fixed point near (0.0175, 1.3033, 0.0926) coexists with two large-amplitude attractors "
                     "(x in [-0.62, 2.18] and x in [-0.43, 2.10]; nearby orbits do not separate exponentially) "
                     "and a small one (x in [0.65, 1.42]) with a tiny basin."),
        source=("E. N. Lorenz, 'Irregularity: a fundamental property of the atmosphere', Tellus 36A (1984) "
                "98-110; coexisting attractors at F=6.846, G=1.287 as in the basinviz issue."),
    )


def _newton3d() -> SystemSpec:
    # Newton's method for F(x,y,z) = (x^2 - y - a, y^2 - z - a, z^2 - x - a) = 0.
    # J = [[2x, -1, 0], [0, 2y, -1], [-1, 0, 2z]]; the step J d = F is solved by Cramer's rule.
    defs = (
        ("f1", "x**2 - y - a"), ("f2", "y**2 - z - a"), ("f3", "z**2 - x - a"),
        ("j11", "2 * x"), ("j12", "-1"), ("j13", "0"),
        ("j21", "0"), ("j22", "2 * y"), ("j23", "-1"),
        ("j31", "-1"), ("j32", "0"), ("j33", "2 * z"),
        ("det", "j11 * (j22 * j33 - j23 * j32) - j12 * (j21 * j33 - j23 * j31) + j13 * (j21 * j32 - j22 * j31)"),
        ("dx", "(f1 * (j22 * j33 - j23 * j32) - j12 * (f2 * j33 - j23 * f3) + j13 * (f2 * j32 - j22 * f3)) / det"),
        ("dy", "(j11 * (f2 * j33 - j23 * f3) - f1 * (j21 * j33 - j23 * j31) + j13 * (j21 * f3 - f2 * j31)) / det"),
        ("dz", "(j11 * (j22 * f3 - f2 * j32) - j12 * (j21 * f3 - f2 * j31) + f1 * (j21 * j32 - j22 * j31)) / det"),
    )
    return SystemSpec(
        name="newton3d",
        kind="map",
        equations=("x - dx", "y - dy", "z - dz"),
        definitions=defs,
        params=(Param("a", 2.0, 1.76, 4.0, "shift of the cyclic quadratic system (8 real roots for a > 1.75)"),),
        domain=((-3.0, -3.0, -3.0), (3.0, 3.0, 3.0)),
        settings=ClassifierSettings(max_iter=500, check_every=8, diverge_norm=1e8, tol=1e-10,
                                    max_period=16, grid_res=64, confirm=2),
        description=("Newton's method for the coupled system x^2 - y = a, y^2 - z = a, z^2 - x = a. Its roots "
                     "are (t, g(t), g(g(t))) for the fixed points t of g∘g∘g, g(t) = t^2 - a: at a=2 "
                     "t = 2cos(2πk/7) (k=0..3) and 2cos(2πk/9) (k=1..4), eight real roots, each a "
                     "superattracting fixed point of the Newton map; singular Jacobian (8xyz = 1) gives NaN."),
        source=("Newton's method in R^3; the system's roots are the fixed points and 3-cycles of the "
                "quadratic map t -> t^2 - a (Chebyshev map at a=2), see R. L. Devaney, An Introduction to "
                "Chaotic Dynamical Systems (1989)."),
    )


def _sierpinski() -> SystemSpec:
    return SystemSpec(
        name="sierpinski",
        kind="map",
        equations=(
            "where(out or esc, 0, mod(2 * fx, 1))",
            "where(out or esc, 0, mod(2 * fy, 1))",
            "where(out, where(z > 0, 0.8, -0.8), where(esc, where(fx < 0.75, 0.8, -0.8), z / 2))",
        ),
        definitions=(
            ("fx", "mod(x, 1)"),
            ("fy", "mod(y, 1)"),
            ("esc", "(fx >= 0.5) and (fy >= 0.5)"),
            ("out", "abs(z) > 0.6"),
        ),
        domain=((0.00314159, 0.00314159, -0.5), (1.00314159, 1.00314159, 0.5)),
        settings=ClassifierSettings(max_iter=400, check_every=4, diverge_norm=1e6, tol=1e-9,
                                    max_period=4, grid_res=16, confirm=1),
        description=("Test map with a provably fractal basin boundary: the doubling map on the unit "
                     "square (mod 1) until (x, y) enters the quadrant [1/2, 1)^2, which sends it to the "
                     "fixed point (0, 0, 0.8) (x < 3/4) or (0, 0, -0.8). The boundary is the binary "
                     "Sierpinski set {no binary digit position where x and y are both 1} times the z "
                     "interval: box-counting dimension 1 + log2(3) = 2.585."),
        source=("self-similar set of 3 maps of ratio 1/2 with the open-set condition: dimension "
                "log 3 / log 2 (J. E. Hutchinson, 'Fractals and self-similarity', Indiana Univ. Math. J. "
                "30 (1981) 713-747); uncertainty exponent after C. Grebogi, S. W. McDonald, E. Ott, "
                "J. A. Yorke, Phys. Lett. A 99 (1983) 415-418."),
    )


_FIELD_SETTINGS = ClassifierSettings(max_iter=1, check_every=1, confirm=1)


def _spheres() -> SystemSpec:
    return SystemSpec(
        name="spheres",
        kind="field",
        equations=("where(da < ra**2, where(da < rin**2, 2, 1), where(db < rb**2, 3, 0))",),
        definitions=(
            ("da", "(x + sep / 2)**2 + (y - yoff)**2 + (z - zoff)**2"),
            ("db", "(x - sep / 2)**2 + (y - yoff)**2 + (z - zoff)**2"),
        ),
        params=(
            Param("ra", 0.5, 0.05, 1.0, "radius of ball A (label 1)"),
            Param("rin", 0.25, 0.0, 1.0, "radius of the ball nested in A (label 2; only inside A)"),
            Param("rb", 0.45, 0.05, 1.0, "radius of ball B (label 3)"),
            Param("sep", 0.9, 0.0, 2.0, "distance of the centres A=(-sep/2, yoff, zoff), B=(sep/2, yoff, zoff)"),
            Param("yoff", 0.031, -0.5, 0.5, "y offset of both centres (off the lattice's symmetry planes)"),
            Param("zoff", -0.017, -0.5, 0.5, "z offset of both centres"),
        ),
        domain=((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0)),
        settings=_FIELD_SETTINGS,
        description=("Analytic label field: ball A (label 1) with a nested ball (label 2), overlapping "
                     "ball B (label 3; A wins where they overlap), background 0. Triple line where the "
                     "spheres of A and B meet."),
        source="analytic test field of basinviz",
    )


def _torus() -> SystemSpec:
    return SystemSpec(
        name="torus",
        kind="field",
        equations=("where((sqrt(x**2 + y**2) - R)**2 + z**2 < r**2, 1, 0)",),
        params=(
            Param("R", 0.6, 0.0, 1.0, "distance of the tube centre from the z axis"),
            Param("r", 0.25, 0.01, 1.0, "tube radius"),
        ),
        domain=((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0)),
        settings=_FIELD_SETTINGS,
        description="Analytic label field: a solid torus around the z axis (label 1) in background 0 (genus 1).",
        source="analytic test field of basinviz",
    )


_SEEDS = ((0.55, 0.45, 0.5), (0.5, -0.55, -0.45), (-0.45, 0.5, -0.55), (-0.5, -0.45, 0.55), (0.08, -0.05, 0.03))


def _voronoi() -> SystemSpec:
    params = []
    defs = []
    for i, seed in enumerate(_SEEDS, start=1):
        for axis, v in zip("xyz", seed):
            params.append(Param(f"s{i}{axis}", v, -1.5, 1.5, f"seed {i}, {axis} coordinate (label {i - 1})"))
        defs.append((f"d{i}", f"(x - s{i}x)**2 + (y - s{i}y)**2 + (z - s{i}z)**2"))
    n = len(_SEEDS)
    defs.append(("m", "min(" + ", ".join(f"d{i}" for i in range(1, n + 1)) + ")"))
    label = str(n - 1)
    for i in range(n - 1, 0, -1):
        label = f"where(d{i} <= m, {i - 1}, {label})"
    return SystemSpec(
        name="voronoi",
        kind="field",
        equations=(label,),
        definitions=tuple(defs),
        params=tuple(params),
        domain=((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0)),
        settings=_FIELD_SETTINGS,
        description=("Analytic label field: Voronoi cells of five seeds (label = index of the nearest seed, "
                     "ties to the lower index). Four cells meet at quadruple points, three along triple lines."),
        source="analytic test field of basinviz",
    )


BUILTINS: dict[str, Callable[[], SystemSpec]] = {
    "game3d": _game3d,
    "lorenz": _lorenz,
    "thomas": _thomas,
    "lorenz84": _lorenz84,
    "newton3d": _newton3d,
    "sierpinski": _sierpinski,
    "spheres": _spheres,
    "torus": _torus,
    "voronoi": _voronoi,
}

_cache: dict[str, SystemSpec] = {}


def builtin(name: str) -> SystemSpec:
    """The default spec of a built-in (constructed once per process)."""
    spec = _cache.get(name)
    if spec is None:
        spec = _cache[name] = BUILTINS[name]()
    return spec
