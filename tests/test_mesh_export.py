"""Export through trimesh: PLY (binary, front/back face properties), GLB per label side, OBJ."""
from __future__ import annotations

import numpy as np
import pytest
import trimesh

from basinviz.mesh import export_mesh, extract
from basinviz.mesh.export import label_colors


@pytest.fixture(scope="module")
def mesh():
    rng = np.random.default_rng(1)
    return extract(rng.integers(0, 3, (6, 5, 7)).astype(np.int16), smoothing=0.5)


def test_ply_binary_with_front_back(tmp_path, mesh):
    p = export_mesh(mesh, tmp_path / "m.ply")
    head = p.read_bytes()[:400].decode("ascii", "replace")
    assert "format binary_little_endian" in head
    assert "property short front" in head and "property short back" in head
    t = trimesh.load(p, process=False)
    raw = t.metadata["_ply_raw"]["face"]["data"]
    assert np.array_equal(raw["front"], mesh.front) and np.array_equal(raw["back"], mesh.back)
    assert np.array_equal(t.faces, mesh.faces)
    np.testing.assert_allclose(t.vertices, mesh.vertices, atol=1e-6)


def test_glb_one_primitive_per_label_side(tmp_path, mesh):
    p = export_mesh(mesh, tmp_path / "m.glb", catalog={0: "#ff0000", 1: (0, 255, 0)})
    s = trimesh.load(p)
    names = set(s.geometry)
    labels = {int(v) for v in mesh.labels() if v != -3}
    assert names == {f"label_{L}" for L in labels}
    g0 = s.geometry["label_0"]
    assert len(g0.faces) == len(mesh.faces_of_label(0))
    assert tuple(g0.visual.face_colors[0][:3]) == (255, 0, 0)
    assert tuple(s.geometry["label_1"].visual.face_colors[0][:3]) == (0, 255, 0)
    ax = np.linspace(-1, 1, 13)
    ball = (np.linalg.norm(np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1), axis=-1) < 0.6).astype(np.int16)
    s2 = trimesh.load(export_mesh(extract(ball), tmp_path / "b.glb"))
    for g in s2.geometry.values():  # each label's outward skin (caps included) is watertight
        assert g.is_watertight and g.is_winding_consistent
    assert s2.geometry["label_1"].volume > 0  # normals point out of the label


def test_obj_and_bad_format(tmp_path, mesh):
    p = export_mesh(mesh, tmp_path / "m.obj")
    t = trimesh.load(p, process=False)
    assert len(t.faces) == mesh.n_faces
    with pytest.raises(ValueError, match="unsupported mesh format"):
        export_mesh(mesh, tmp_path / "m.stl")


def test_label_colors_default_and_catalog_like():
    class Cat:
        def colors_rgb(self, labels):
            return {L: (1, 2, 3) for L in labels}

    assert label_colors([0, 5], Cat()) == {0: (1, 2, 3), 5: (1, 2, 3)}
    c = label_colors([0, 1, -1, -4])
    assert len(set(c.values())) == 4


def test_preview_png_shows_label_colours(tmp_path):
    from PIL import Image

    from basinviz.mesh.preview import render_png

    ax = np.linspace(-1, 1, 17)
    p = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1)
    lab = (np.linalg.norm(p, axis=-1) < 0.6).astype(np.int16)
    m = extract(lab, smoothing=0.5)
    out = render_png(m, tmp_path / "ball.png", size=(200, 160), hide=(-3, 0), catalog={1: (200, 30, 30)})
    img = np.asarray(Image.open(out))
    red = (img[..., 0] > 2 * img[..., 1].astype(int) + 20)
    assert 0.05 < red.mean() < 0.6  # the ball is drawn, the hidden box caps are not
    assert tuple(img[0, 0]) == (245, 245, 245)


def glb_json(data: bytes) -> dict:
    """The JSON chunk of a GLB (glTF 2.0 binary: 12-byte header, then chunk length, type 'JSON', data)."""
    import json
    import struct

    magic, version, _ = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2
    n, kind = struct.unpack_from("<I4s", data, 12)
    assert kind == b"JSON"
    return json.loads(data[20:20 + n])


def test_glb_names_every_label_and_carries_the_metadata_in_extras(tmp_path):
    from basinviz import palette, systems
    from basinviz.classify import classify

    spec = systems.system("game3d")
    g = np.linspace(-0.5, 1.8, 9)
    c = classify(spec, np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3))
    vol = c.labels
    m = extract(vol.reshape(9, 9, 9), lo=(-0.5,) * 3, hi=(1.8,) * 3)
    meta = {"system": "game3d", "parameters": {"mu": 1.95}}
    doc = glb_json(export_mesh(m, tmp_path / "g.glb", catalog=c.catalog, metadata=meta).read_bytes())
    extras = doc["scenes"][0]["extras"]
    assert extras["system"] == "game3d" and extras["parameters"] == {"mu": 1.95}
    present = sorted(int(v) for v in np.unique(vol))
    assert sorted(int(k) for k in extras["labels"]) == sorted(set(present) | {-4})  # -4: junction faces
    assert extras["labels"]["-1"] == "diverged" and extras["labels"]["-4"] == "not defined"
    assert extras["labels"]["0"] == c.catalog.describe(0) and "fixed point" in extras["labels"]["0"]
    by_mesh = {mm["extras"]["label"]: mm["extras"]["name"] for mm in doc["meshes"]}
    assert by_mesh == {int(k): v for k, v in extras["labels"].items()}
    # wire-form attractors (the server's catalog) give the same names and the palette colours
    wire = [{"id": a.id, "kind": a.kind, "description": a.describe(), "color": a.color} for a in c.catalog.attractors]
    doc2 = glb_json(export_mesh(m, tmp_path / "w.glb", catalog=wire).read_bytes())
    assert doc2["scenes"][0]["extras"]["labels"] == extras["labels"]
    assert wire[0]["color"] == palette.color(0)
