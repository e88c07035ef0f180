"""Mesh export through trimesh: binary PLY (face properties ``front``/``back``/``kind``), GLB
(one primitive per label side, coloured from the attractor catalog, each named in its glTF ``extras``;
the system, parameters and attractors in the scene's ``extras``), OBJ."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import palette
from ..labels import OUTSIDE, SPECIAL_NAMES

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


def label_names(labels, catalog=None) -> dict[int, str]:
    """Text per label: ``catalog.describe`` (AttractorCatalog), ``description`` of wire-form attractor dicts
    (``[{"id", "description", …}]``), else the special names or ``label L``."""
    out = {}
    wire = {int(a["id"]): a for a in catalog} if isinstance(catalog, (list, tuple)) else {}
    for L in (int(v) for v in labels):
        if L < 0:
            out[L] = SPECIAL_NAMES.get(L, f"label {L}")
        elif hasattr(catalog, "describe"):
            out[L] = catalog.describe(L)
        elif L in wire:
            out[L] = str(wire[L].get("description") or wire[L].get("kind") or f"label {L}")
        else:
            out[L] = f"label {L}"
    return out


def spec_metadata(spec, catalog=None) -> dict:
    """GLB scene ``extras`` of a system spec (duck-typed: name, kind, param_values, domain, variables) and
    the attractors of an ``AttractorCatalog``."""
    atts = getattr(catalog, "attractors", None) or []
    return {"generator": "basinviz", "system": spec.name, "kind": spec.kind,
            "parameters": {k: float(v) for k, v in spec.param_values.items()},
            "domain": [[float(v) for v in b] for b in spec.domain], "variables": list(spec.variables),
            "attractors": [{"label": int(a.id), "kind": a.kind, "name": a.describe(), "color": a.color} for a in atts]}


def to_trimesh(mesh):
    """``mesh`` as one ``trimesh.Trimesh`` (domain coordinates, unprocessed) with face attributes
    ``front``/``back``/``kind``."""
    import trimesh

    tm = trimesh.Trimesh(vertices=np.asarray(mesh.vertices, np.float64), faces=np.asarray(mesh.faces, np.int64),
                         process=False, validate=False)
    tm.face_attributes["front"] = np.asarray(mesh.front, np.int16)
    tm.face_attributes["back"] = np.asarray(mesh.back, np.int16)
    tm.face_attributes["kind"] = np.asarray(mesh.kind, np.uint8)
    return tm


def _pyvista():
    try:
        import pyvista
    except ImportError:
        raise ImportError("to_pyvista needs PyVista, which is not installed: pip install 'basinviz[pyvista]'") from None
    return pyvista


def to_pyvista(mesh, *, catalog=None, by_label: bool = False):
    """``mesh`` as a ``pyvista.PolyData`` with cell data ``front``, ``back``, ``kind`` and ``rgb`` (the
    colour a face shows from its front side: its ``back`` label's, ARCHITECTURE.md "Triangles"); or,
    ``by_label=True``, a ``pyvista.MultiBlock`` with one block per label (its closed skin, normals
    outward, named ``"L: name"``, cell data ``rgb``). Colours come from ``catalog`` or the palette."""
    pv = _pyvista()
    if by_label:
        parts = side_meshes(mesh, catalog)
        names = label_names(parts, catalog)
        blocks = pv.MultiBlock()
        for L, tm in parts.items():
            pd = pv.PolyData.from_regular_faces(np.asarray(tm.vertices), np.asarray(tm.faces))
            pd.cell_data["rgb"] = np.asarray(tm.visual.face_colors[:, :3], np.uint8)
            pd.field_data["label"] = np.array([L])
            blocks.append(pd, name=f"{L}: {names[L]}")
        return blocks
    faces = np.asarray(mesh.faces, np.int64)
    pd = pv.PolyData.from_regular_faces(np.asarray(mesh.vertices, np.float64), faces)
    pd.cell_data["front"] = np.asarray(mesh.front, np.int16)
    pd.cell_data["back"] = np.asarray(mesh.back, np.int16)
    pd.cell_data["kind"] = np.asarray(mesh.kind, np.uint8)
    keys, inv = np.unique(np.asarray(mesh.back), return_inverse=True)
    cols = label_colors(keys, catalog)
    lut = np.array([cols[int(k)] for k in keys], np.uint8).reshape(-1, 3)
    pd.cell_data["rgb"] = lut[inv.reshape(-1)]
    return pd


def side_meshes(mesh, catalog=None):
    """One trimesh per label: the faces showing that label's colour (``back == L`` as is,
    ``front == L`` flipped), i.e. the label's skin seen from outside (ARCHITECTURE.md)."""
    import trimesh

    labels = [int(v) for v in mesh.labels() if int(v) not in (OUTSIDE,)]
    if isinstance(catalog, (list, tuple)):  # wire-form attractors: their colours
        catalog = {int(a["id"]): a["color"] for a in catalog}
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


def export_mesh(mesh, path, *, catalog=None, metadata: dict | None = None) -> Path:
    """Write ``mesh`` as .ply (binary, face properties front/back/kind), .glb or .obj. ``catalog``: an
    ``AttractorCatalog``, wire-form attractor dicts or a label → colour mapping. GLB: each label's mesh has
    ``extras`` ``{"label", "name"}``, and ``metadata`` (JSON-able: system, parameters, …) goes into the
    scene's ``extras`` with the attractors' names (glTF 2.0 §5.17 "extras")."""
    path = Path(path)
    ext = path.suffix.lower()
    if ext not in FORMATS:
        raise ValueError(f"unsupported mesh format {ext!r}; use one of {', '.join(FORMATS)}")
    import trimesh

    if ext == ".ply":
        data = trimesh.exchange.ply.export_ply(to_trimesh(mesh), encoding="binary", include_attributes=True)
        path.write_bytes(data)
    elif ext == ".glb":
        scene = trimesh.Scene()
        parts = side_meshes(mesh, catalog)
        names = label_names(parts, catalog)
        for L, tm in parts.items():
            tm.metadata = {"label": L, "name": names[L]}
            scene.add_geometry(tm, node_name=f"label_{L}", geom_name=f"label_{L}")
        scene.metadata.update(metadata or {})
        scene.metadata["labels"] = {str(L): names[L] for L in parts}
        path.write_bytes(scene.export(file_type="glb"))
    else:
        tm = to_trimesh(mesh)
        path.write_text(trimesh.exchange.obj.export_obj(tm, include_normals=False, include_color=False))
    return path
