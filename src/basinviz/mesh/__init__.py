"""Surface extraction (§2, §4): generated MC tables, binary/general cells, smoothing, edge
search, domain boundary, :class:`Mesh`, export.

Public face:

* :func:`extract` — uniform label volume → welded :class:`Mesh` (binary + general cells,
  smoothing, edge search, domain-box caps).
* Cell kernels for the octree: :func:`triangulate_cells` (vectorised cells → fine-unit
  triangles), :func:`cell_triangle_edges`, :func:`face_bits_for`, :func:`smooth_shifts`,
  :func:`edge_search`, :func:`split_square` / :func:`face_caps` (boundary caps),
  :func:`split_cell` / :func:`apex_position` (junctions="split", cell-local).
* Reusable construction for transition cells: :mod:`basinviz.mesh.construct`
  (:func:`surface_from_polygons`).
* Tables: :mod:`basinviz.mesh.tables` (:func:`tables_as_data` for the client).
* :func:`export_mesh` — PLY (binary, face properties front/back), GLB, OBJ via trimesh.
"""
from __future__ import annotations

from .boundary import face_caps, split_square
from .cells import CellTriangles, cell_triangle_edges, face_bits_for, triangulate_cells
from .construct import surface_from_polygons
from .extract import extract
from .junctions import apex_position, face_interfaces, split_cell
from .mesh import KIND_BOUNDARY, KIND_INTERFACE, KIND_JUNCTION, Mesh
from .smoothing import PointCache, edge_search, smooth_shifts
from .tables import tables_as_data


def export_mesh(mesh, path, *, catalog=None, metadata=None):
    """Write ``mesh`` to ``path`` (.ply, .glb or .obj) with trimesh; see :mod:`.export`."""
    from .export import export_mesh as _export

    return _export(mesh, path, catalog=catalog, metadata=metadata)


__all__ = ["extract", "Mesh", "export_mesh", "triangulate_cells", "CellTriangles", "cell_triangle_edges",
           "face_bits_for", "smooth_shifts", "edge_search", "PointCache", "split_square", "face_caps",
           "surface_from_polygons", "tables_as_data", "split_cell", "apex_position", "face_interfaces", "KIND_INTERFACE", "KIND_JUNCTION", "KIND_BOUNDARY"]
