"""Octree forest over the integer lattice (§3) — structure of arrays, no Python object per node.

SEAM with the octree-surface engineer (``surface*.py``, ``transition*.py``, ``boundary*.py``)
============================================================================================

The forest is 8×8×8 roots (level 3) over ``[0, 2^N]^3`` (``N = max_level ≤ 16``), refined by
binary subdivision. All leaves together tile the box. A leaf's corners are always classified.

``forest.leaves(idx) -> Leaves`` returns a frozen batch (numpy, C-contiguous) for leaf indices
``idx`` (``idx=None``: all live leaves):

* ``index  int64[M]``     leaf slot in the forest (stable until the leaf is subdivided)
* ``id     int64[M]``     cell id, ``lattice.cell_ids(level, origin, max_level=N)``
* ``origin int64[M,3]``   lattice origin; edge ``size = 1 << (N - level)``
* ``level  int64[M]``
* ``kind   uint8[M]``     from the 8 corner labels: 0 simple, 1 binary, 2 general
* ``labels int16[M,8]``   corner labels, corner ``i`` at offset ``(i&1, (i>>1)&1, (i>>2)&1)``

(The forest itself stores labels compactly as in §3: one label for simple leaves, two labels +
the 8-bit MC case for binary leaves, eight labels only for general leaves; ``labels`` is derived.)

``forest.cache`` is a :class:`~basinviz.octree.cache.LabelCache`: ``cache.get(keys int64[n]) ->
int16[n]`` with keys from ``lattice.point_keys`` (lattice points) and ``cache.MISSING = -32768``
for a point that is not there. Numba kernels may use ``cache.keys_arr, cache.vals_arr`` with
``basinviz.octree.cache.hash_get(keys_arr, vals_arr, key) -> int16`` (open addressing).

Invariants the surface code may rely on (after ``Forest`` construction and after every
``Refiner.step``):

1. The cache holds **exactly the corners of current leaves** (probe points of the missed-parts
   guard live in a separate cache, edge-search points too). So a lattice point on a leaf's
   boundary is in the cache ⇔ some leaf has a corner there ⇔ a finer neighbour touches it.
2. **Boundary samples.** For a leaf ``L`` call *S(L)* the cached points on its closed boundary.
   ``L`` is *non-empty* when S(L) holds more than one label. Every non-empty leaf has no
   neighbour more than one level finer, so S(L) ⊆ the 3×3×3 half-step grid of L: each face is
   sampled at most at 3×3 points (corners, edge midpoints, face centre; a face centre is present
   ⇔ all 4 of that face's edge midpoints are present).
3. A non-empty leaf with any sample besides its 8 corners (a *transition* leaf) has exactly
   two labels in S(L) and passes :func:`basinviz.octree.validity.mc_valid` or
   :func:`basinviz.octree.validity.adaptive_valid` (§3.1.2); general leaves (≥ 3 labels) never
   have finer neighbours. ``validity.face_samples(leaves, cache, max_level) -> int16[M,6,3,3]``
   gives the per-face sample grids (``MISSING`` where absent) in a fixed (u, v) order: for face
   axis ``a`` the in-face axes are ``b < c``; grid ``[i, j]`` sits at ``b = i/2, c = j/2`` of the
   edge.
4. A leaf whose corners are one label and whose S(L) is one label has no surface; leaves that
   are simple by their corners but non-empty by S(L) never exist (they are subdivided).

What the octree needs from the surface side (proposed; the surface engineer owns it):

``surface.mesh_leaves(leaves: Leaves, *, cache, max_level, smoothing=0.0, edge_search=0,
sampler=None) -> LeafMesh`` with ``offsets int64[M+1]`` (triangles of leaf ``k`` are
``offsets[k]:offsets[k+1]``), ``triangles int32[T,3,3]`` (fine units, ``lattice.FINE``),
``front int16[T]``, ``back int16[T]``, ``cell_kind uint8[M]`` (0 empty, 1 binary, 2 general,
3 transition). ``sampler(fine int64[n,3]) -> int16[n]`` classifies fine-unit points for edge
search (the octree provides it, with its own cache; it is batched per call).

Domain boundary (§4): the boundary is cut into *patches*: one per (level-3 root touching the box,
box face ``f``), patch id ``(root cell id << 3) | f``. When any leaf of a patch changes, the
octree asks ``boundary.boundary_patch(leaves_of_patch: Leaves, *, face, cache, max_level) ->
(triangles int32[T,3,3], back int16[T])`` (front is -3, quadtree-merged inside the patch) and
re-emits that whole patch in the change set.

Neighbour access: leaves and their ancestors live in one open-addressing hash ``cell id → slot``
(ancestors map to -1); point location walks down from the root (≤ 13 probes). See
:meth:`Forest.locate`.
"""
from __future__ import annotations
