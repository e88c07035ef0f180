"""Constructive Marching-Cubes surface builder (§2.1, §2.2, §3.1.2) — reusable at run time.

This is the *generator* of the look-up tables in :mod:`basinviz.mesh.tables`, written so the
octree's transition cells (§3.1.2: a coarse face sampled at 3×3 points next to finer
neighbours) can call the very same construction on other cell boundaries.

The cell boundary is described as a closed set of convex planar **polygons** (cube faces, or
the four sub-squares of a subdivided face), each given by its corner ids listed
**counter-clockwise seen from outside the cell**, an ``inside`` flag per corner and one
``connected`` decision (the face-ambiguity rule of docs/ARCHITECTURE.md: when the inside
corners form several runs around the polygon, ``connected=True`` joins them across the
polygon, i.e. the segments cut off the *outside* runs; ``False`` cuts off each inside run).

Vertices of the surface are polygon edges that change inside/outside; a vertex is named by
the sorted pair of its corner ids ``(min, max)`` so that the two polygons sharing an edge
name it alike.

Pipeline (each step a public function):

1. :func:`polygon_segments` — directed segments per polygon, inside on the left seen from
   outside (from the crossing that *leaves* an inside run to the crossing that *enters* the
   next inside run).
2. :func:`chain_loops` — join the segments of all polygons into closed loops (each vertex
   has exactly one outgoing and one incoming segment).
3. :func:`triangulate_loop` — canonical minimum-area triangulation with no triangle lying in
   a cell face (a plain fan fails for some 9-vertex loops), oriented along the *reverse*
   loop so the right-hand normal points out of the inside region.

:func:`surface_from_polygons` runs all three. Example (a transition-cell face split into 4
sub-squares of the 3×3 point grid ``g[i][j]``): pass the four sub-squares as four polygons
(corner ids = lattice point keys), each with its own ``connected`` flag decided by the
face-ambiguity rule from that sub-square's four labels, plus the cell's other faces.
"""
from __future__ import annotations

from collections.abc import Hashable, Sequence

Vertex = tuple  # (corner_id_a, corner_id_b) with a < b


def edge_vertex(a: Hashable, b: Hashable) -> Vertex:
    """Canonical name of the surface vertex on the polygon edge joining corners ``a`` and ``b``."""
    return (a, b) if a < b else (b, a)


def polygon_segments(corners: Sequence[Hashable], inside: Sequence[bool], connected: bool) -> list[tuple[Vertex, Vertex]]:
    """Directed surface segments on one convex polygon of the cell boundary.

    ``corners`` are listed counter-clockwise seen from outside the cell; polygon edge ``k``
    joins ``corners[k]`` and ``corners[k+1]``. Returns ``[(v_from, v_to), …]`` with the inside
    region on the left of each segment (seen from outside). Segments always run from an
    in→out crossing to an out→in crossing; with several inside runs, ``connected`` chooses
    whether the outside runs (``True``) or the inside runs (``False``) are cut off.
    """
    n = len(corners)
    ins = [bool(v) for v in inside]
    if all(ins) or not any(ins):
        return []
    # crossings in ccw order: (k, leaving) with leaving = inside->outside along ccw
    cross = [(k, ins[k]) for k in range(n) if ins[k] != ins[(k + 1) % n]]
    verts = {k: edge_vertex(corners[k], corners[(k + 1) % n]) for k, _ in cross}
    m = len(cross)
    segs = []
    if m == 2 or connected:
        # leaving crossing -> next entering crossing (cut off the outside run in between)
        for i, (k, leaving) in enumerate(cross):
            if leaving:
                k2, lv2 = cross[(i + 1) % m]
                assert not lv2
                segs.append((verts[k], verts[k2]))
    else:
        # leaving crossing -> the entering crossing that started the same inside run
        for i, (k, leaving) in enumerate(cross):
            if leaving:
                k2, lv2 = cross[(i - 1) % m]
                assert not lv2
                segs.append((verts[k], verts[k2]))
    return segs


def chain_loops(segments: Sequence[tuple[Vertex, Vertex]]) -> list[list[Vertex]]:
    """Chain directed segments into closed loops; each loop starts at its smallest vertex.

    Raises ``ValueError`` if a vertex has not exactly one outgoing and one incoming segment
    (the boundary description is not closed / not consistently oriented).
    """
    nxt: dict = {}
    incoming: dict = {}
    for a, b in segments:
        if a in nxt or b in incoming:
            raise ValueError(f"surface vertex {a if a in nxt else b} used twice in one direction")
        nxt[a] = b
        incoming[b] = a
    if set(nxt) != set(incoming):
        raise ValueError("open surface boundary: segments do not form closed loops")
    loops = []
    seen = set()
    for start in sorted(nxt):
        if start in seen:
            continue
        loop = [start]
        seen.add(start)
        v = nxt[start]
        while v != start:
            loop.append(v)
            seen.add(v)
            v = nxt[v]
        loops.append(loop)
    return loops


def triangulate_loop(loop: Sequence[Vertex], *, positions=None, planes=None) -> list[tuple[Vertex, Vertex, Vertex]]:
    """Triangulate one loop canonically, right-hand normal out of the inside region.

    The loop runs counter-clockwise around the *inside* part of the cell boundary (seen
    from outside), so triangles follow the reversed loop. A plain fan fails for some loops
    (every root gives a triangle lying *in* a cell face), so the triangulation is the
    minimum-area one (area from ``positions``, vertex → xyz; without positions every
    triangle weighs 1) among those with no triangle lying in a boundary plane (its three
    vertices share a plane id; ``planes``: vertex → set of plane ids, e.g. the two cube faces
    of its edge) and no zero-area triangle. (Minimum area also avoids folds: the tests check
    with winding numbers that every generated table entry is fold-free.) The search runs on the canonical form of the cycle (smallest rotation of
    either direction), so the same loop traversed the other way (the other dissection of a
    general cell, §2.2) yields exactly the same triangles with opposite orientation.
    """
    loop = list(loop)
    n = len(loop)
    if n < 3:
        raise ValueError("loop with fewer than 3 vertices")
    rev = loop[::-1]
    cands = [tuple(seq[i:] + seq[:i]) for seq in (rev, loop) for i in range(n)]
    canon = min(cands)
    same_dir = cands.index(canon) < n  # canon follows the reversed loop (wanted orientation)
    c = list(canon)

    def weight(i, k, j):
        if planes is not None and planes[c[i]] & planes[c[k]] & planes[c[j]]:
            return None  # the triangle would lie in a cell face
        if positions is None:
            return 1.0
        a2 = _area2(positions, (c[i], c[k], c[j]))
        return None if a2 <= 1e-18 else a2 ** 0.5

    inf = float("inf")
    cost = {}
    split = {}
    for span in range(2, n):
        for i in range(0, n - span):
            j = i + span
            best, arg = inf, -1
            for k in range(i + 1, j):
                w = weight(i, k, j)
                if w is None:
                    continue
                tot = cost.get((i, k), 0.0) + cost.get((k, j), 0.0) + w
                if tot < best - 1e-12:
                    best, arg = tot, k
            cost[(i, j)] = best
            split[(i, j)] = arg
    if cost[(0, n - 1)] == inf:
        raise ValueError(f"no triangulation avoids degenerate or in-face triangles for loop {loop}")
    tris = []
    stack = [(0, n - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2:
            continue
        k = split[(i, j)]
        tris.append((c[i], c[k], c[j]))
        stack.append((i, k))
        stack.append((k, j))
    if not same_dir:
        tris = [(a, cc, b) for a, b, cc in tris]
    return sorted(tris)


def _area2(pos, tri):
    a, b, c = (pos[v] for v in tri)
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    cx = u[1] * w[2] - u[2] * w[1]
    cy = u[2] * w[0] - u[0] * w[2]
    cz = u[0] * w[1] - u[1] * w[0]
    return cx * cx + cy * cy + cz * cz


def surface_from_polygons(polygons, *, positions=None, plane_ids=None):
    """Triangulate the surface of the inside region inside a cell bounded by ``polygons``.

    ``polygons``: sequence of ``(corners, inside, connected)`` as in :func:`polygon_segments`
    (together they must tile the closed cell boundary). ``plane_ids`` (optional, one per
    polygon) names the plane each polygon lies in — give coplanar polygons (the sub-squares
    of a subdivided face) the same id; by default every polygon is its own plane. Returns
    ``(triangles, loops, segments)``: triangles as vertex triples with the right-hand normal
    pointing out of the inside region, the loops, and the per-polygon segment lists.
    """
    polygons = list(polygons)
    if plane_ids is None:
        plane_ids = list(range(len(polygons)))
    per_poly = [polygon_segments(c, i, conn) for c, i, conn in polygons]
    planes: dict = {}
    for (corners, _, _), pid in zip(polygons, plane_ids):
        n = len(corners)
        for k in range(n):
            planes.setdefault(edge_vertex(corners[k], corners[(k + 1) % n]), set()).add(pid)
    segs = [s for ps in per_poly for s in ps]
    loops = chain_loops(segs)
    tris = [t for lp in loops for t in triangulate_loop(lp, positions=positions, planes=planes)]
    return tris, loops, per_poly
