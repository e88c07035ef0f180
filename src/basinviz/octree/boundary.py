"""Domain-boundary caps of the octree leaves (§4), quadtree-merged, closed with the interior.

Public face: :func:`boundary_patch` (one patch) and :func:`boundary_faces` (all patches).

The box side ``face`` (``f = axis*2 + side``, ARCHITECTURE numbering) is covered by the faces
of the leaves touching it. Each such leaf face is sampled at its corners plus the cached
midpoints of its edges (a box face has no other side, so never a centre):

* **homogeneous** (one label at all its samples): a square of that label. Four sibling squares
  of one label merge into their parent square (quadtree, §4) up to the patch's root level.
* **mixed**: cut by the very segments the interior surface has on that face (same polygon
  rule and same global sub-edge vertices as :mod:`basinviz.octree.surface`); each label's
  region is a polygon, ear-clipped. Where three labels meet on a leaf face the part no label
  claims (the §2.2 not-defined region) is capped with ``back = -4``, so the caps tile the box.

Every cap triangle has ``back`` = the label, ``front`` = ``-3`` (``labels.OUTSIDE``), normal
out of the box. A square is triangulated over **all its perimeter points** (the cached
lattice points on its sides — exactly the vertices that neighbouring pieces have there;
crossings never lie on a homogeneous side), fanned from its centre when it has more than 4,
so caps and interior surface are closed per label with no T-junctions.

Patches and change sets: a patch is one (level-3 root touching the box, box face ``f``) pair,
``patch id = (root cell id << 3) | f`` (the forest's seam). A :class:`BoundaryPatch` holds

* ``rect_origin int64[R,3]`` (lattice, min corner, on the box plane), ``rect_size int64[R]``
  (lattice), ``rect_label int16[R]`` — the compact form for the codec: (face, square, label);
* ``triangles int32[T,3,3]`` fine units, ``back int16[T]``, ``front int16[T]`` (= -3) and
  ``tri_rect int64[T]`` (index of the square a triangle belongs to, ``-1`` for a piece of a
  mixed leaf face) — the exact closed geometry. A decoder given only the squares may draw each
  as two triangles (T-junctions inside one plane are invisible) or re-insert the perimeter
  points of its neighbours.

Re-emit a patch whenever any of its leaves changed *or* any leaf touching it changed its
sampling (the leaves you re-mesh beside a refined region): replace the whole patch.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numba import njit

from .. import lattice
from ..labels import OUTSIDE, UNDEFINED
from ..mesh import tables as T
from ..mesh.construct import edge_vertex, polygon_segments
from . import half_grid as hg
from .cache import hash_get
from .surface import label_ranks, leaf_samples
from .surface_edges import crossing_positions
from .transition import degenerate_through, polygon_connected

FINE = lattice.FINE


@dataclass(frozen=True)
class BoundaryPatch:
    """Caps of one box face of a patch (or of many, concatenated). See the module docstring."""

    face: np.ndarray  # uint8[R] box face of each square
    rect_origin: np.ndarray
    rect_size: np.ndarray
    rect_label: np.ndarray
    triangles: np.ndarray
    back: np.ndarray
    front: np.ndarray
    tri_rect: np.ndarray
    tri_face: np.ndarray  # uint8[T]
    tri_leaf: np.ndarray | None = None  # int64[T]: input leaf of a mixed face's triangle, -1 on a square


def _on_face(origin, size, face, max_level):
    a, side = face // 2, face % 2
    if side == 0:
        return origin[:, a] == 0
    return origin[:, a] + size == (1 << max_level)


def boundary_patch(leaves, *, face: int, cache, max_level: int, smoothing: float = 0.0,
                   edge_search: int = 0, sampler=None, merge_level: int = lattice.ROOT_LEVEL) -> BoundaryPatch:
    """Caps on box face ``face`` of the given leaves (those not on that face are ignored).

    Squares are merged by quadtree up to ``merge_level`` (the patch's root level by default);
    ``smoothing``/``edge_search``/``sampler`` must be those used for :func:`mesh_leaves`.
    """
    face = int(face)
    if not 0 <= face < 6:
        raise ValueError(f"box face must be 0..5, got {face}")
    origin = np.ascontiguousarray(leaves.origin, np.int64).reshape(-1, 3)
    level = np.ascontiguousarray(leaves.level, np.int64)
    size = np.left_shift(np.int64(1), max_level - level)
    sel = np.flatnonzero(_on_face(origin, size, face, max_level))
    origin, level, size = origin[sel], level[sel], size[sel]
    labels = np.asarray(leaves.labels)[sel]
    samples = leaf_samples(origin, level, labels, cache=cache, max_level=max_level)
    # only this face's samples: its 4 corners and 4 edge midpoints
    fc = [int(hg.CORNER_G[c]) for c in T.FACE_CORNERS[face]]
    fg = fc + [hg.grid_index((hg.GRID[fc[k]] + hg.GRID[fc[(k + 1) % 4]]) // 2) for k in range(4)]
    cols = np.array([hg.SAMPLE_OF_G[g] for g in fg])
    fs = samples[:, cols]
    present = fs != cache.MISSING
    lab_or = np.where(present, fs, fs[:, :1])
    homo = (lab_or == lab_or[:, :1]).all(axis=1)
    # --- homogeneous squares, quadtree-merged
    sq = _merge_squares(origin[homo], level[homo], fs[homo, 0].astype(np.int16), face, max_level, merge_level)
    r_origin, r_level, r_label = sq
    r_size = np.left_shift(np.int64(1), max_level - r_level)
    sq_tris, sq_rect = _square_caps(np.ascontiguousarray(r_origin, np.int64), np.ascontiguousarray(r_size, np.int64),
                                    _FACE_CORNER_OFFSETS[face], cache.keys_arr, cache.vals_arr)
    tris, backs, trect = [sq_tris], [r_label[sq_rect].astype(np.int16)], [sq_rect]
    mixed_tris, mixed_backs, mixed_leaf = [], [], []
    # --- mixed leaf faces
    mixed = np.flatnonzero(~homo)
    if mixed.size:
        ranks, labmap, _ = label_ranks(fs[mixed], cache.MISSING)
        pbits = present[mixed].astype(np.int64) @ (1 << np.arange(8, dtype=np.int64))
        tmpl = [_mixed_template(face, int(pbits[j]), ranks[j].tobytes()) for j in range(mixed.size)]
        exact_mid = not smoothing and not edge_search  # every crossing at its sub-edge's midpoint
        if not exact_mid:  # the smoothed / searched crossings of these faces, once per global sub-edge
            need = [(m, se) for t, m in zip(tmpl, mixed) for se in t[2]]
            need_leaf = np.array([n[0] for n in need], np.int64)
            need_se = np.array([n[1] for n in need], np.int64)
            p = origin[need_leaf] + (hg.GRID[hg.SUB_START[need_se]] * size[need_leaf][:, None]) // 2
            ax = hg.SUB_AXIS[need_se]
            ln = (hg.SUB_LEN[need_se] * size[need_leaf]) // 2
            pos, _ = crossing_positions(p, ax, ln, cache=cache, max_level=max_level, smoothing=smoothing,
                                        edge_search=edge_search, sampler=sampler)
            cpos = {(int(m), int(se)): pos[i] for i, (m, se) in enumerate(need)}
        for j, m in enumerate(mixed):
            coords, rank, subs, vsub = tmpl[j]
            if not len(rank):
                continue
            o, s = origin[m], int(size[m])
            t = o * FINE + coords * s  # template units: 1/32 of the leaf's edge (= FINE at edge 1)
            if not exact_mid:  # move each crossing vertex to its smoothed / searched position
                for (ti, vi), se in vsub.items():
                    t[ti, vi] = cpos[(int(m), se)]
            mixed_tris.extend(t)
            mixed_backs.extend(np.where(rank >= 0, labmap[j, np.maximum(rank, 0)], UNDEFINED).tolist())
            mixed_leaf.extend([int(sel[m])] * len(rank))
    tris.append(np.array(mixed_tris, np.int64).reshape(-1, 3, 3))
    backs.append(np.array(mixed_backs, np.int16))
    trect.append(np.full(len(mixed_tris), -1, np.int64))
    tri = np.concatenate(tris).astype(np.int32)
    Tn = tri.shape[0]
    return BoundaryPatch(
        face=np.full(r_origin.shape[0], face, np.uint8),
        rect_origin=r_origin, rect_size=r_size, rect_label=r_label,
        triangles=tri, back=np.concatenate(backs), front=np.full(Tn, OUTSIDE, np.int16),
        tri_rect=np.concatenate(trect), tri_face=np.full(Tn, face, np.uint8),
        tri_leaf=np.concatenate([np.full(len(sq_rect), -1, np.int64), np.array(mixed_leaf, np.int64)]),
    )


MIXED_TEMPLATES = 4096  #: cap templates of mixed leaf faces kept (LRU; a process-wide cache must be bounded)


def template_cache(*, clear: bool = False) -> int:
    """Entries of the process-wide cap-template cache (``clear``: drop them first; rebuilt on demand)."""
    if clear:
        _mixed_template.cache_clear()
    return _mixed_template.cache_info().currsize


@functools.lru_cache(maxsize=MIXED_TEMPLATES)
def _mixed_template(face: int, present_bits: int, ranks: bytes):
    """Caps of one mixed leaf face in template units (a leaf of edge 1 at the origin, ``FINE``
    per lattice unit; scale by the edge, add the origin), from the face's 8 sample ranks
    (``ABSENT`` where not sampled; corners, then edge midpoints, as ``boundary_patch`` orders them):
    (triangles int64[T,3,3], rank per triangle (-1: the not-defined region), the global sub-edges
    crossed, {(triangle, vertex): sub-edge} of each crossing vertex). Crossings sit at sub-edge
    midpoints here; smoothing / edge search move them afterwards. Each label's region is the same
    polygon-rule region as the interior surface's (§2.2), ear-clipped (ear clipping commutes with
    scaling and translation, so the template gives the same triangles as the leaf itself)."""
    fc = [int(hg.CORNER_G[c]) for c in T.FACE_CORNERS[face]]
    fg = fc + [hg.grid_index((hg.GRID[fc[k]] + hg.GRID[fc[(k + 1) % 4]]) // 2) for k in range(4)]
    rk = np.frombuffer(ranks, np.uint8)
    poly = []
    for k in range(4):
        poly.append(fc[k])
        if present_bits >> (4 + k) & 1:
            poly.append(fg[4 + k])
    rank_of_g = {g: int(r) for g, r in zip(fg, rk) if r != hg.ABSENT}
    subs = []
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        if rank_of_g[a] != rank_of_g[b]:
            subs.append(hg.SUB_OF_PAIR[edge_vertex(a, b)])
    half = FINE // 2

    def xyz(v):
        if isinstance(v, tuple):
            se = hg.SUB_OF_PAIR[v]
            q = hg.GRID[hg.SUB_START[se]] * half
            q[hg.SUB_AXIS[se]] += hg.SUB_LEN[se] * (half // 2)
            return q
        return hg.GRID[v] * half

    tris, rank, vsub = [], [], {}

    def add(region, r):
        pts = np.array([xyz(v) for v in region], np.int64)
        for tri in _ear_clip(pts, face):
            for vi, q in enumerate(tri):
                hit = [v for v, p in zip(region, pts) if isinstance(v, tuple) and (p == q).all()]
                if hit:
                    vsub[(len(tris), vi)] = hg.SUB_OF_PAIR[hit[0]]
            tris.append(tri)
            rank.append(r)

    chords = []
    for L in sorted(set(rank_of_g.values())):
        regions, ch = _regions(poly, rank_of_g, L)
        chords += ch
        for region in regions:
            add(region, L)
    for hole in _holes(chords):  # ≥ 3 labels: the not-defined region gets a -4 cap
        add(hole, -1)
    return (np.array(tris, np.int64).reshape(-1, 3, 3), np.array(rank, np.int64), tuple(subs), vsub)


def boundary_faces(leaves, *, cache, max_level: int, smoothing: float = 0.0, edge_search: int = 0,
                   sampler=None, merge_level: int = lattice.ROOT_LEVEL) -> BoundaryPatch:
    """All caps of all six box faces for the given leaves (normally all leaves), concatenated."""
    parts = [boundary_patch(leaves, face=f, cache=cache, max_level=max_level, smoothing=smoothing,
                            edge_search=edge_search, sampler=sampler, merge_level=merge_level) for f in range(6)]
    return concat_patches(parts)


def concat_patches(parts) -> BoundaryPatch:
    r_off = np.cumsum([0] + [p.rect_size.shape[0] for p in parts])[:-1]
    return BoundaryPatch(
        face=np.concatenate([p.face for p in parts]),
        rect_origin=np.concatenate([p.rect_origin.reshape(-1, 3) for p in parts]),
        rect_size=np.concatenate([p.rect_size for p in parts]),
        rect_label=np.concatenate([p.rect_label for p in parts]),
        triangles=np.concatenate([p.triangles for p in parts]),
        back=np.concatenate([p.back for p in parts]),
        front=np.concatenate([p.front for p in parts]),
        tri_rect=np.concatenate([np.where(p.tri_rect >= 0, p.tri_rect + o, -1) for p, o in zip(parts, r_off)]),
        tri_face=np.concatenate([p.tri_face for p in parts]),
    )


def _merge_squares(origin, level, label, face, max_level, merge_level):
    """Quadtree merge of homogeneous squares: 4 siblings of one label → parent (≥ merge_level)."""
    a = face // 2
    b, c = [x for x in range(3) if x != a]
    top = 1 << max_level
    origin = np.asarray(origin, np.int64).reshape(-1, 3).copy()
    level = np.asarray(level, np.int64).copy()
    label = np.asarray(label, np.int16).copy()
    while origin.shape[0]:
        deep = level > merge_level
        psize = np.left_shift(np.int64(1), max_level - (level - 1))
        pb = origin[:, b] // psize
        pc = origin[:, c] // psize
        # (level, parent b, parent c, label) packed: level ≤ 16, coords ≤ 2^16, label int16
        key = (level << 52) | (pb << 35) | (pc << 18) | (label.astype(np.int64) + 32768)
        key = np.where(deep, key, -1 - np.arange(origin.shape[0]))
        _, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
        full = (cnt[inv] == 4) & deep
        if not full.any():
            break
        grp = np.flatnonzero(full)
        _, first = np.unique(inv[grp], return_index=True)
        rep = grp[first]
        new_o = np.zeros((rep.size, 3), np.int64)
        new_o[:, b] = pb[rep] * psize[rep]
        new_o[:, c] = pc[rep] * psize[rep]
        new_o[:, a] = 0 if face % 2 == 0 else top - psize[rep]
        keep = ~full
        origin = np.concatenate([origin[keep], new_o])
        level = np.concatenate([level[keep], level[rep] - 1])
        label = np.concatenate([label[keep], label[rep]])
    o = np.lexsort((origin[:, 2], origin[:, 1], origin[:, 0], level)) if origin.shape[0] else np.zeros(0, np.int64)
    return origin[o], level[o], label[o]


# [face, k] -> corner offset (lattice units of the square's size) of the k-th corner, ccw from outside
_FACE_CORNER_OFFSETS = np.ascontiguousarray(T.CORNER_OFFSETS[T.FACE_CORNERS])


@njit(cache=True, inline="always")
def _pkey(x, y, z):
    return (x << 34) | (y << 17) | z


@njit(cache=True, inline="always")
def _push(poly, n, x, y, z):
    """Append point (x, y, z) to the first ``n`` rows of ``poly`` (grown ×2 when full)."""
    if n + 1 > poly.shape[0]:
        p2 = np.empty((2 * poly.shape[0], 3), np.int64)
        p2[:n] = poly[:n]
        poly = p2
    poly[n, 0] = x
    poly[n, 1] = y
    poly[n, 2] = z
    return poly, n + 1


@njit(cache=True)
def _square_caps(origin, size, corner_off, ck, cv):
    """Triangles (fine units, int64[T,3,3]) and their square index of homogeneous squares: each
    square's perimeter — its corners and, between them, every cached lattice point (in order; a
    cached point strictly inside an aligned side implies its midpoint is cached, so midpoint
    recursion finds them all) — fanned from the centre when it has more than 4 points, else two
    triangles (the reference in tests/test_octree_boundary_caps.py)."""
    n = origin.shape[0]
    cap = 16
    tri = np.empty((cap, 3, 3), np.int64)
    rect = np.empty(cap, np.int64)
    nt = 0
    poly = np.empty((64, 3), np.int64)
    st_a = np.empty((64, 3), np.int64)  # DFS stack of segments (a, b), right half pushed first
    st_b = np.empty((64, 3), np.int64)
    for i in range(n):
        s = size[i]
        npoly = 0
        for k in range(4):
            ax = origin[i, 0] + corner_off[k, 0] * s
            ay = origin[i, 1] + corner_off[k, 1] * s
            az = origin[i, 2] + corner_off[k, 2] * s
            k2 = (k + 1) % 4
            bx = origin[i, 0] + corner_off[k2, 0] * s
            by = origin[i, 1] + corner_off[k2, 1] * s
            bz = origin[i, 2] + corner_off[k2, 2] * s
            poly, npoly = _push(poly, npoly, ax, ay, az)
            # in-order walk of the midpoint tree of segment a -> b
            st_a[0, 0] = ax
            st_a[0, 1] = ay
            st_a[0, 2] = az
            st_b[0, 0] = bx
            st_b[0, 1] = by
            st_b[0, 2] = bz
            sp = 1
            while sp > 0:
                sp -= 1
                a0, a1, a2 = st_a[sp, 0], st_a[sp, 1], st_a[sp, 2]
                b0, b1, b2 = st_b[sp, 0], st_b[sp, 1], st_b[sp, 2]
                if b0 == -1:  # an emit marker: a is the point to output
                    poly, npoly = _push(poly, npoly, a0, a1, a2)
                    continue
                d0, d1, d2 = b0 - a0, b1 - a1, b2 - a2
                if max(abs(d0), abs(d1), abs(d2)) < 2:
                    continue
                m0, m1, m2 = a0 + d0 // 2, a1 + d1 // 2, a2 + d2 // 2
                if hash_get(ck, cv, _pkey(m0, m1, m2), np.int16(-32768)) == -32768:
                    continue
                if sp + 3 > st_a.shape[0]:
                    s2a = np.empty((2 * st_a.shape[0], 3), np.int64)
                    s2b = np.empty((2 * st_a.shape[0], 3), np.int64)
                    s2a[:sp] = st_a[:sp]
                    s2b[:sp] = st_b[:sp]
                    st_a, st_b = s2a, s2b
                # pushed in reverse of the output order: (m, b) last, marker m, then (a, m) on top
                st_a[sp, 0], st_a[sp, 1], st_a[sp, 2] = m0, m1, m2
                st_b[sp, 0], st_b[sp, 1], st_b[sp, 2] = b0, b1, b2
                st_a[sp + 1, 0], st_a[sp + 1, 1], st_a[sp + 1, 2] = m0, m1, m2
                st_b[sp + 1, 0], st_b[sp + 1, 1], st_b[sp + 1, 2] = -1, -1, -1
                st_a[sp + 2, 0], st_a[sp + 2, 1], st_a[sp + 2, 2] = a0, a1, a2
                st_b[sp + 2, 0], st_b[sp + 2, 1], st_b[sp + 2, 2] = m0, m1, m2
                sp += 3
        need = 2 if npoly == 4 else npoly
        if nt + need > cap:
            while nt + need > cap:
                cap *= 2
            t2 = np.empty((cap, 3, 3), np.int64)
            t2[:nt] = tri[:nt]
            tri = t2
            r2 = np.empty(cap, np.int64)
            r2[:nt] = rect[:nt]
            rect = r2
        if npoly == 4:
            for q in range(2):
                for c in range(3):
                    tri[nt, 0, c] = poly[0, c] * FINE
                    tri[nt, 1, c] = poly[1 + q, c] * FINE
                    tri[nt, 2, c] = poly[2 + q, c] * FINE
                rect[nt] = i
                nt += 1
        else:
            cx = cy = cz = np.int64(0)
            for k in range(4):
                cx += (origin[i, 0] + corner_off[k, 0] * s) * FINE
                cy += (origin[i, 1] + corner_off[k, 1] * s) * FINE
                cz += (origin[i, 2] + corner_off[k, 2] * s) * FINE
            cx //= 4
            cy //= 4
            cz //= 4
            for q in range(npoly):
                q2 = (q + 1) % npoly
                tri[nt, 0, 0], tri[nt, 0, 1], tri[nt, 0, 2] = cx, cy, cz
                for c in range(3):
                    tri[nt, 1, c] = poly[q, c] * FINE
                    tri[nt, 2, c] = poly[q2, c] * FINE
                rect[nt] = i
                nt += 1
    return tri[:nt], rect[:nt]


def _regions(poly, rank_of_g, L):
    """Region polygons of label ``L`` on a face polygon, ccw from outside, as vertex names:
    grid ids for sample points, ``(g_a, g_b)`` tuples for crossings."""
    n = len(poly)
    labs = [rank_of_g[g] for g in poly]
    ins = [lab == L for lab in labs]
    segs = polygon_segments(poly, ins, polygon_connected(labs, L))
    jump = dict(segs)  # leaving crossing -> entering crossing
    seq = []  # boundary sequence with crossings inserted
    for k in range(n):
        seq.append(poly[k])
        if ins[k] != ins[(k + 1) % n]:
            seq.append(edge_vertex(poly[k], poly[(k + 1) % n]))
    where = {v: i for i, v in enumerate(seq)}
    seen = set()
    out = []
    chords = []
    for k in range(n):
        if not ins[k] or poly[k] in seen:
            continue
        region = []
        i = where[poly[k]]
        while True:
            v = seq[i]
            if not isinstance(v, tuple):
                if v in seen:
                    break
                seen.add(v)
                region.append(v)
                i = (i + 1) % len(seq)
            else:
                region.append(v)  # leaving crossing
                w = jump[v]
                g = degenerate_through(v, w)
                if g is not None:
                    region.append(g)  # segment along the side through a one-point run
                    chords += [(v, g), (g, w)]
                else:
                    chords.append((v, w))
                region.append(w)  # entering crossing
                i = (where[w] + 1) % len(seq)
        out.append(region)
    return out, chords


def _holes(chords):
    """Polygons (ccw from outside) of the not-defined parts of a face (§2.2): bounded by the
    chords of the label regions that no other label's region shares (reversed)."""
    cnt: dict = {}
    for e in chords:
        cnt[e] = cnt.get(e, 0) + 1
    left = []
    for (a, b), n in cnt.items():
        k = n - cnt.get((b, a), 0)
        left.extend([(b, a)] * max(k, 0))
    nxt = {}
    for a, b in left:
        nxt.setdefault(a, []).append(b)
    loops = []
    while nxt:
        start = next(iter(nxt))
        loop = [start]
        v = start
        while True:
            w = nxt[v].pop()
            if not nxt[v]:
                del nxt[v]
            if w == start:
                break
            loop.append(w)
            v = w
        loops.append(loop)
    return loops


def _ear_clip(pts: np.ndarray, face: int) -> list:
    """Triangulate a simple polygon (fine units, ccw seen from outside the box face) by ear clipping.

    Keeps the vertex order so each triangle's right-hand normal points out of the box."""
    a = face // 2
    b, c = [x for x in range(3) if x != a]
    uv = pts[:, [b, c]].astype(np.int64)
    idx = list(range(len(pts)))
    area = 0
    for i in range(len(idx)):
        p, q = uv[idx[i - 1]], uv[idx[i]]
        area += int(p[0]) * int(q[1]) - int(q[0]) * int(p[1])
    if area == 0:
        return []  # a one-point run's sliver: no area
    sgn = 1 if area > 0 else -1
    out = []

    def cross(o, p, q):
        return int((p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]))

    guard = 0
    while len(idx) > 3 and guard < 10000:
        guard += 1
        n = len(idx)
        for i in range(n):
            i0, i1, i2 = idx[i - 1], idx[i], idx[(i + 1) % n]
            if sgn * cross(uv[i0], uv[i1], uv[i2]) <= 0:
                continue
            ok = True
            for j in idx:
                if j in (i0, i1, i2):
                    continue
                p = uv[j]
                d1, d2, d3 = sgn * cross(uv[i0], uv[i1], p), sgn * cross(uv[i1], uv[i2], p), sgn * cross(uv[i2], uv[i0], p)
                if d1 >= 0 and d2 >= 0 and d3 >= 0:
                    ok = False
                    break
            if ok:
                out.append((pts[i0], pts[i1], pts[i2]))
                idx.pop(i)
                break
        else:
            raise ValueError("ear clipping failed (polygon not simple)")
    if len(idx) == 3:
        if sgn * cross(uv[idx[0]], uv[idx[1]], uv[idx[2]]) > 0:
            out.append((pts[idx[0]], pts[idx[1]], pts[idx[2]]))
    return out
