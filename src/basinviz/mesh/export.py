"""Mesh export through trimesh: binary PLY (face properties ``front``/``back``/``kind``), GLB
(one primitive per label side, coloured from the attractor catalog), OBJ."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import palette
from ..labels import OUTSIDE

FORMATS = (".ply", ".glb", ".obj")


def label_colors(labels, catalog=None) -> dict[int, tuple[int, int, int]]:
    """RGB per label: ``catalog.colors_rgb`` (AttractorCatalog), a mapping label → RGB/'#hex',
    or the shared palette (basinviz/palette.py)."""
    labels = [int(v) for v in labels]
    if catalog is not None and hasattr(catalog, "colors_rgb"):
        return {k: tuple(int(c) for c in v) for k, v in catalog.colors_rgb(labels).items()}
    out = {}
    for L in labels:
        c = None
        if catalog is not None and L in catalog:
            c = catalog[L]
            if isinstance(c, str):
                c = palette.hex_rgb(c)
        if c is None:
            c = palette.rgb(L)
        out[L] = tuple(int(v) for v in c)
    return out


def _trimesh(mesh):
    import trimesh

    tm = trimesh.Trimesh(vertices=np.asarray(mesh.vertices, np.float64), faces=np.asarray(mesh.faces, np.int64),
                         process=False, validate=False)
    tm.face_attributes["front"] = np.asarray(mesh.front, np.int16)
    tm.face_attributes["back"] = np.asarray(mesh.back, np.int16)
    tm.face_attributes["kind"] = np.asarray(mesh.kind, np.uint8)
    return tm


def side_meshes(mesh, catalog=None):
    """One trimesh per label: the faces showing that label's colour (``back == L`` as is,
    ``front == L`` flipped), i.e. the label's skin seen from outside (ARCHITECTURE.md)."""
    import trimesh

    labels = [int(v) for v in mesh.labels() if int(v) not in (OUTSIDE,)]
    colors = label_colors(labels, catalog)
    out = {}
    for L in labels:
        f = mesh.faces_of_label(L, oriented_out=True)
        if f.size == 0:
            continue
        used, inv = np.unique(f, return_inverse=True)
        tm = trimesh.Trimesh(vertices=np.asarray(mesh.vertices[used], np.float64), faces=inv.reshape(-1, 3),
                             process=False, validate=False)
        rgba = np.array(colors[L] + (255,), np.uint8)
        tm.visual = trimesh.visual.ColorVisuals(tm, face_colors=np.tile(rgba, (len(f), 1)))
        out[L] = tm
    return out


def export_mesh(mesh, path, *, catalog=None) -> Path:
    """Write ``mesh`` as .ply (binary, face properties front/back/kind), .glb or .obj."""
    path = Path(path)
    ext = path.suffix.lower()
    if ext not in FORMATS:
        raise ValueError(f"unsupported mesh format {ext!r}; use one of {', '.join(FORMATS)}")
    import trimesh

    if ext == ".ply":
        data = trimesh.exchange.ply.export_ply(_trimesh(mesh), encoding="binary", include_attributes=True)
        path.write_bytes(data)
    elif ext == ".glb":
        scene = trimesh.Scene()
        for L, tm in side_meshes(mesh, catalog).items():
            scene.add_geometry(tm, node_name=f"label_{L}", geom_name=f"label_{L}")
        path.write_bytes(scene.export(file_type="glb"))
    else:
        tm = _trimesh(mesh)
        path.write_text(trimesh.exchange.obj.export_obj(tm, include_normals=False, include_color=False))
    return path
