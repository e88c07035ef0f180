"""Full cutting planes (§4): grid orientation, inclusive ranges, defaults, rendering."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from basinviz import systems
from basinviz.classify import classify, slice
from basinviz.render import save_slice_png, slice_image


@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_orientation_and_inclusive_ranges(axis):
    spec = systems.system("voronoi")
    r = slice(spec, axis=axis, at=0.13, extent=(-0.9, 0.7, -0.6, 0.95), res=23, res_v=17)
    assert r.labels.shape == (17, 23) and r.labels.dtype == np.int16
    assert r.u[0] == -0.9 and r.u[-1] == 0.7 and r.v[0] == -0.6 and r.v[-1] == 0.95
    a = "xyz".index(axis)
    ua, va = [k for k in range(3) if k != a]
    assert r.axes_uv == ("xyz"[ua], "xyz"[va])
    rng = np.random.default_rng(0)
    for _ in range(40):
        i, j = rng.integers(17), rng.integers(23)
        p = np.zeros(3)
        p[a], p[ua], p[va] = 0.13, r.u[j], r.v[i]
        assert r.labels[i, j] == systems.evaluate_field(spec, p[None])[0]


def test_default_extent_is_domain_and_game3d_regions():
    spec = systems.system("game3d")
    r = slice(spec, axis="z", at=1 - 1 / 3.9, res=64, res_v=48)
    lo, hi = np.array(spec.domain)
    assert (r.u[0], r.u[-1], r.v[0], r.v[-1]) == (lo[0], hi[0], lo[1], hi[1])
    assert r.variables == ("q1", "q2", "q3") and r.names_uv == ("q1", "q2")
    pts = np.stack(np.broadcast_arrays(r.u[None, :], r.v[:, None], r.at), -1).reshape(-1, 3)
    assert np.array_equal(classify(spec, pts).labels.reshape(48, 64), r.labels)
    fr = r.fractions()
    assert set(fr) == {-1, 0, 1, 2, 3} and abs(sum(fr.values()) - 1) < 1e-12


def test_bad_slice_arguments():
    spec = systems.system("game3d")
    with pytest.raises(ValueError, match="axis"):
        slice(spec, axis="w", at=0, res=10)
    with pytest.raises(ValueError, match="resolution"):
        slice(spec, axis="x", at=0, res=1)
    with pytest.raises(ValueError, match="extent"):
        slice(spec, axis="x", at=0, res=10, extent=(1, 0, 0, 1))


def test_png_colours_legend_and_orientation(tmp_path):
    spec = systems.system("game3d")
    r = slice(spec, axis="z", at=1 - 1 / 3.9, res=128)
    path = tmp_path / "s.png"
    save_slice_png(r, path, title="game3d")
    img = Image.open(path)
    assert img.format == "PNG"
    arr = np.asarray(img.convert("RGB"))
    cols = r.catalog.colors_rgb(np.unique(r.labels))
    for lab, rgb in cols.items():  # every basin colour is on the picture (plot + legend)
        assert np.any(np.all(arr == rgb, axis=-1)), lab
    # bottom-left corner of the plot is (u0, v0): diverged for game3d's domain corner
    im = slice_image(r, min_size=128)
    assert im.size[0] > 128 + 100 and im.size[1] > 128
    assert r.labels[0, 0] == -1
