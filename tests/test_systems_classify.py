"""User-defined systems through the whole classification path: NaN/overflow orbits get -1,
user fields label like their reference (issue 2 §5, expression-language acceptance)."""
from __future__ import annotations

import numpy as np
import pytest

import basinviz
from basinviz.labels import DIVERGED


def _classify(spec, pts):
    from basinviz.classify import classify  # (basinviz.classify becomes the subpackage once imported)

    return classify(spec, pts, threads=1)


def test_nan_overflow_and_division_by_zero_are_diverged():
    # attractor (-0.2, 0, 0); x > 0.5 overflows to inf (exp), x < -0.5 divides by zero in y,
    # z < -1 takes the square root of a negative number (NaN)
    spec = basinviz.system_from_expressions(
        "x' = where(x > 0.5, exp(700 * x), 0.5 * x - 0.1)\n"
        "y' = 0.5 * y + where(x < -0.5, 1 / (z - z), 0)\n"
        "z' = 0.5 * z + where(z < -1, sqrt(z), 0)",
        domain=((-2, -2, -2), (2, 2, 2)), name="blowup", settings={"max_iter": 200, "diverge_norm": 1e150})
    pts = np.array([[1.5, 0.0, 0.3], [-0.9, 0.1, 0.3], [0.0, 0.0, -1.5], [-0.1, 0.1, 0.3], [0.4, -1.0, 1.0]])
    res = _classify(spec, pts)
    assert res.labels.tolist()[:3] == [DIVERGED, DIVERGED, DIVERGED]
    assert res.labels[3] >= 0 and res.labels[4] == res.labels[3]
    att = res.catalog.attractors[int(res.labels[3])]
    np.testing.assert_allclose(np.asarray(att.points)[0], [-0.2, 0.0, 0.0], atol=1e-6)


def test_user_field_classifies_like_its_reference():
    spec = basinviz.system_from_expressions(
        "r2 = x**2 + y**2 + z**2\nlabel = where(r2 < R**2, 1, where(x > 0.5, 2, 0))",
        kind="field", params={"R": (0.4, 0.0, 1.0)})
    pts = np.random.default_rng(0).uniform(-1, 1, (3000, 3))
    r2 = (pts ** 2).sum(1)
    want = np.where(r2 < 0.16, 1, np.where(pts[:, 0] > 0.5, 2, 0))
    np.testing.assert_array_equal(_classify(spec, pts).labels, want)


def test_custom_map_two_fixed_points():
    # x' = x^3-like contraction towards +-1 along x; y, z contract to 0: two attractors
    spec = basinviz.system_from_expressions(
        "x' = where(x > 0, 1 + 0.5 * (x - 1), -1 + 0.5 * (x + 1))\ny' = 0.3 * y\nz' = 0.3 * z",
        domain=((-2, -2, -2), (2, 2, 2)), name="twofp", settings={"max_iter": 400, "tol": 1e-9})
    pts = np.random.default_rng(1).uniform(-2, 2, (2000, 3))
    res = _classify(spec, pts)
    labels = res.labels
    assert set(np.unique(labels)) == {0, 1}
    pos = pts[:, 0] > 0
    assert len(np.unique(labels[pos])) == 1 and len(np.unique(labels[~pos])) == 1
    assert labels[pos][0] != labels[~pos][0]
