"""The one label palette (basinviz/palette.py): colour-blind-safe, and the same in every output —
the catalog, the wire catalog, the GLB export, the CLI slice PNG, the server's slice PNG, the page."""
from __future__ import annotations

import io
import itertools

import numpy as np
import pytest
from colorspacious import cspace_convert, deltaE
from PIL import Image

from basinviz import palette, systems
from basinviz.classify import slice as slice_plane
from basinviz.classify.catalog import AttractorCatalog
from basinviz.labels import DIVERGED, UNDEFINED, UNRESOLVED

SPECIAL = [palette.SPECIAL_COLORS[k] for k in (DIVERGED, UNRESOLVED, UNDEFINED)]
CVD = ("protanomaly", "deuteranomaly", "tritanomaly")


def _seen(hexcol, cvd):
    c = np.array(palette.hex_rgb(hexcol)) / 255
    if cvd is None:
        return c
    return np.clip(cspace_convert(c, {"name": "sRGB1+CVD", "cvd_type": cvd, "severity": 100}, "sRGB1"), 0, 1)


def _min_delta(cols, cvds):
    return min(deltaE(_seen(a, v), _seen(b, v), input_space="sRGB1")
               for v in cvds for a, b in itertools.combinations(cols, 2))


def test_first_nine_basins_and_the_special_greys_stay_apart_for_colour_blind_viewers():
    # full dichromacy simulated (Machado et al. 2009), distances in CAM02-UCS: ΔE 10 is clearly distinct
    assert _min_delta(list(palette.BASIN_COLORS[:9]) + SPECIAL, (None, *CVD)) >= 10
    assert _min_delta(list(palette.BASIN_COLORS) + SPECIAL, (None,)) >= 15
    # every colour stands out from the page's dark background (#0e1116) too
    bg = np.array([14, 17, 22]) / 255
    assert min(deltaE(_seen(c, v), bg, input_space="sRGB1")
               for c in list(palette.BASIN_COLORS) + SPECIAL for v in (None, *CVD)) >= 20


def test_the_first_four_basin_colours_differ_in_hue():
    import colorsys

    hues = [360 * colorsys.rgb_to_hsv(*(np.array(palette.hex_rgb(c)) / 255))[0] for c in palette.BASIN_COLORS[:4]]
    assert min(abs((a - b + 180) % 360 - 180) for a, b in itertools.combinations(hues, 2)) >= 35


def test_color_cycles_and_rejects_bad_hex():
    n = len(palette.BASIN_COLORS)
    assert palette.color(n + 2) == palette.BASIN_COLORS[2]
    assert palette.color(DIVERGED) == palette.SPECIAL_COLORS[DIVERGED]
    assert palette.rgb(0) == palette.hex_rgb(palette.BASIN_COLORS[0])
    with pytest.raises(ValueError, match="not a #rrggbb colour"):
        palette.hex_rgb("#abc")


def test_catalog_wire_catalog_and_mesh_export_use_the_palette():
    from basinviz.codec.catalog_codec import catalog_dict
    from basinviz.mesh.export import label_colors

    cat = AttractorCatalog(spec_hash="x", grid_lo=(0, 0, 0), grid_hi=(1, 1, 1), grid_res=4)
    for k in range(3):
        cat.add("fixed point", 1, [[0.1 * k, 0, 0]])
    assert [a.color for a in cat.attractors] == list(palette.BASIN_COLORS[:3])
    assert cat.color(DIVERGED) == palette.color(DIVERGED) and cat.color(7) == palette.color(7)
    wire = catalog_dict(cat)
    assert {s["label"]: s["color"] for s in wire["special"]} == palette.SPECIAL_COLORS
    labels = [0, 1, 2, 3, DIVERGED, UNRESOLVED, UNDEFINED]
    expect = {L: palette.rgb(L) for L in labels}
    assert label_colors(labels) == expect          # no catalog: an analytic field's labels
    assert label_colors(labels, cat) == expect


def test_a_stored_catalog_with_old_colours_loads_with_the_palette():
    # seeded catalogs are cached on disk and kept in the SQLite store: an old colour must not come back
    cat = AttractorCatalog(spec_hash="x", grid_lo=(0, 0, 0), grid_hi=(1, 1, 1), grid_res=4)
    for k in range(4):
        cat.add("fixed point", 1, [[0.1 * k, 0, 0]])
    d = cat.to_dict()
    for a in d["attractors"]:
        a["color"] = "#4e79a7"
    again = AttractorCatalog.from_json(d)
    assert [a.color for a in again.attractors] == list(palette.BASIN_COLORS[:4])


def test_glb_of_an_analytic_field_has_one_distinct_palette_colour_per_label(tmp_path):
    import trimesh

    from basinviz.classify import classify
    from basinviz.mesh import extract
    from basinviz.mesh.export import export_mesh

    spec = systems.system("voronoi")
    g = np.linspace(-1, 1, 13)
    pts = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    mesh = extract(classify(spec, pts).labels.reshape(13, 13, 13), lo=(-1, -1, -1), hi=(1, 1, 1))
    p = export_mesh(mesh, tmp_path / "v.glb")
    scene = trimesh.load(p, force="scene", process=False)
    got = {}
    for name, geom in scene.geometry.items():
        rgba = np.unique(geom.visual.to_color().face_colors if hasattr(geom.visual, "to_color")
                         else geom.visual.face_colors, axis=0)
        assert len(rgba) == 1, name
        got[int(name.split("_")[1])] = tuple(int(v) for v in rgba[0][:3])
    assert set(got) >= {0, 1, 2, 3, 4}
    assert {L: got[L] for L in range(5)} == {L: palette.rgb(L) for L in range(5)}
    assert len(set(got.values())) == len(got)


def test_cli_slice_png_colours_diverged_and_basins_from_the_palette():
    from basinviz.render import slice_image

    spec = systems.system("voronoi")
    r = slice_plane(spec, axis="z", at=0.0, res=40)
    img = np.asarray(slice_image(r, min_size=40).convert("RGB"))
    colours = {tuple(int(v) for v in c) for c in img.reshape(-1, 3)}
    for L in np.unique(r.labels):
        assert palette.rgb(int(L)) in colours, L


def test_server_slice_png_uses_the_palette_for_special_labels():
    from basinviz.server.app import slice_png

    labels = np.array([[0, 1], [DIVERGED, UNRESOLVED]], np.int16)
    cat = [{"id": 0, "color": palette.color(0)}]
    img = np.asarray(Image.open(io.BytesIO(slice_png(labels, cat))).convert("RGB"))
    # row 0 is drawn at the bottom
    assert tuple(img[1, 0]) == palette.rgb(0) and tuple(img[1, 1]) == palette.rgb(1)
    assert tuple(img[0, 0]) == palette.rgb(DIVERGED) and tuple(img[0, 1]) == palette.rgb(UNRESOLVED)
