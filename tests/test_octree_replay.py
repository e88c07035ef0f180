"""Every change set brings a client to exactly the refiner's current model (cells and caps)."""
from __future__ import annotations

import numpy as np
import pytest

from basinviz.octree import Refiner
from basinviz.octree.changes import Model
from basinviz.systems import system


@pytest.mark.parametrize("name, kw, view", [
    ("voronoi", dict(smoothing=0.5), (1.0, 0.3, 0.2)),   # every region reaches the box faces
    ("game3d", dict(curvature=20.0), (-0.5, 0.7, -0.4)),
    ("spheres", dict(edge_search=1), None),
])
def test_replay_equals_current_model_after_every_step(name, kw, view):
    r = Refiner(system(name), max_level=5, **kw)
    m = Model()
    steps = 0
    while not r.done:
        m.apply(r.step(view, units=16, order="leveled"))
        a, b = m.soup(), r.current_model().soup()
        assert all(np.array_equal(x, y) for x, y in zip(a, b)), f"{name}: step {steps} differs"
        steps += 1
        assert steps < 400
    caps = (m.soup()[3] == 2).sum()
    assert caps > 0 and steps > 3
