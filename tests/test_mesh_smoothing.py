"""Smoothing (§2.3) and edge search (§2.1) against an analytic sphere."""
from __future__ import annotations

import numpy as np
import pytest

from basinviz.mesh import KIND_INTERFACE, PointCache, extract, smooth_shifts

N = 40
R = 0.31
C = np.array([0.513, 0.507, 0.491])


def _sphere_volume():
    ax = np.linspace(0, 1, N + 1)
    p = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), axis=-1)
    return (np.linalg.norm(p - C, axis=-1) < R).astype(np.int16)


def _classify(points):
    return (np.linalg.norm(points - C, axis=1) < R).astype(np.int16)


def _vertex_error(m):
    """Distances (in cells) of the interface vertices to the true sphere."""
    used = np.unique(m.faces[m.kind == KIND_INTERFACE])
    return np.abs(np.linalg.norm(m.vertices[used].astype(np.float64) - C, axis=1) - R) * N


def test_smoothing_reduces_distance_to_sphere():
    lab = _sphere_volume()
    e0 = _vertex_error(extract(lab))
    e_half = _vertex_error(extract(lab, smoothing=0.5))
    e_one = _vertex_error(extract(lab, smoothing=1.0))
    e_neg = _vertex_error(extract(lab, smoothing=-0.5))
    assert e_half.mean() < 0.8 * e0.mean()
    assert e_one.mean() < 0.6 * e0.mean()
    assert e_neg.mean() > e0.mean()  # the other sign is worse: the sign is not arbitrary


def test_smoothing_keeps_positions_on_the_32_grid_inside_edges():
    lab = _sphere_volume()
    m = extract(lab, smoothing=1.0, boundary=False)
    off = m.fine % 32
    moved = (off != 0).sum(axis=1)
    assert np.all(moved == 1)  # each vertex lies on exactly one lattice edge, strictly inside
    assert len(np.unique(off[off != 0])) > 3  # and smoothing did move vertices


def test_smooth_shifts_quantised_and_clamped():
    s = smooth_shifts(np.arange(-4, 5), 1.0)
    assert s.dtype == np.int16
    assert list(s) == [1, 1, 1, 8, 16, 24, 31, 31, 31]
    assert np.all(smooth_shifts(np.arange(-4, 5), 0.0) == 16)


@pytest.mark.parametrize("k", [1, 3, 5])
def test_edge_search_accuracy_and_cost(k):
    lab = _sphere_volume()
    m = extract(lab, edge_search=k, classify_points=_classify)
    err = _vertex_error(m)
    nv = np.unique(m.faces[m.kind == KIND_INTERFACE]).size
    assert m.stats["extra_classifications"] == k * nv  # one new point per edge and step
    # bisection bound: after k steps the crossing lies in an interval of 2^-k cells and the vertex
    # sits at its middle, at most 2^-(k+1) away along the edge (k = 5: the middle is rounded to the
    # 1/32 grid, +1/64); the distance to the sphere is at most the distance along the edge. Achieved:
    # 0.2476 / 0.0618 / 0.0309 cells for k = 1 / 3 / 5, so the bound is nearly tight (margin: float32
    # vertex rounding only)
    bound = 2.0 ** -(k + 1) if k < 5 else 1 / 32
    assert err.max() <= bound + 1e-5, (err.max(), bound)
    assert err.mean() < 0.4 * bound  # and most vertices are far closer (achieved 0.33 / 0.33 / 0.34 × bound)


def test_edge_search_cache_reuses_classifications():
    lab = _sphere_volume()
    calls = []

    def counting(p):
        calls.append(len(p))
        return _classify(p)

    cache = PointCache()
    a = extract(lab, edge_search=3, classify_points=counting, cache=cache)
    n1 = sum(calls)
    b = extract(lab, edge_search=3, classify_points=counting, cache=cache)
    assert sum(calls) == n1 and b.stats["extra_classifications"] == 0
    assert np.array_equal(a.fine, b.fine)
    assert len(cache) == n1


def test_edge_search_rejects_wrong_classifier_output():
    lab = _sphere_volume()
    with pytest.raises(ValueError, match="wrong number"):
        extract(lab, edge_search=1, classify_points=lambda p: np.zeros(3, np.int16))
