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


BUILTINS: dict[str, Callable[[], SystemSpec]] = {
    "game3d": _game3d,
    "lorenz": _lorenz,
}

_cache: dict[str, SystemSpec] = {}


def builtin(name: str) -> SystemSpec:
    """The default spec of a built-in (constructed once per process)."""
    spec = _cache.get(name)
    if spec is None:
        spec = _cache[name] = BUILTINS[name]()
    return spec
