"""Game3D (Agiza et al., the paper's §6 example) meshed on the uniform 65³ lattice."""
from __future__ import annotations

import numpy as np
import pytest

from basinviz.labels import OUTSIDE
from basinviz.mesh import KIND_BOUNDARY, extract


@pytest.fixture(scope="module")
def game3d_labels():
    from basinviz.classify import classify
    from basinviz.systems import system

    spec = system("game3d")
    lo, hi = (np.asarray(b, np.float64) for b in spec.domain)
    n = 64
    axes = [np.linspace(lo[i], hi[i], n + 1) for i in range(3)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return classify(spec, pts).labels.reshape(n + 1, n + 1, n + 1), lo, hi


@pytest.mark.parametrize("smoothing", [0.0, 1.0])
def test_game3d_res64_every_label_closed(game3d_labels, smoothing):
    lab, lo, hi = game3d_labels
    present = np.unique(lab)
    assert present.size == 5  # the five regions: diverged + four attractors at default parameters
    m = extract(lab, lo=lo, hi=hi, smoothing=smoothing)
    for L in present:
        assert m.is_closed_for(int(L)), f"label {L} not closed"
        assert np.any(m.back == L) or np.any(m.front == L)
    assert m.is_closed_for(OUTSIDE)
    s = np.sort(m.faces, axis=1)
    assert np.unique(s, axis=0).shape[0] == m.n_faces
    assert np.any(m.kind == KIND_BOUNDARY)
    np.testing.assert_allclose(m.vertices.min(axis=0), lo, atol=1e-5)
    np.testing.assert_allclose(m.vertices.max(axis=0), hi, atol=1e-5)
