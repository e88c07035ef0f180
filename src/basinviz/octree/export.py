"""The current octree model as a welded :class:`basinviz.mesh.Mesh` (for export and rendering)."""
from __future__ import annotations

import numpy as np

from .. import lattice


def soup_to_mesh(tri, front, back, kind, *, domain, max_level: int):
    """Weld a fine-unit triangle soup (``int32[T,3,3]``) into a :class:`basinviz.mesh.Mesh`."""
    from ..mesh import Mesh

    tri = np.asarray(tri, np.int64).reshape(-1, 3, 3)
    lo, hi = (np.asarray(x, np.float64) for x in domain)
    if len(tri):
        fine, inv = np.unique(tri.reshape(-1, 3), axis=0, return_inverse=True)
        faces = inv.reshape(-1, 3).astype(np.int32)
    else:
        fine = np.zeros((0, 3), np.int64)
        faces = np.zeros((0, 3), np.int32)
    verts = lattice.lattice_to_domain(fine / lattice.FINE, lo, hi, max_level=max_level).astype(np.float32)
    return Mesh(vertices=verts, fine=fine, faces=faces, front=np.asarray(front, np.int16),
                back=np.asarray(back, np.int16), kind=np.asarray(kind, np.uint8),
                stats={"source": "octree", "max_level": max_level})


def model_mesh(refiner):
    """Welded mesh of the refiner's current model (interior surfaces + domain-boundary caps)."""
    tri, fr, bk, kd = refiner.current_model().soup()
    # junction faces (one side -4) keep their kind for the mesh conventions
    kd = np.where((kd == 0) & ((fr == -4) | (bk == -4)), 1, kd).astype(np.uint8)
    return soup_to_mesh(tri, fr, bk, kd, domain=refiner.spec.domain, max_level=refiner.max_level)
