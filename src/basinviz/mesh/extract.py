"""``extract``: surfaces of a uniform label volume (§2.1–2.3, §4) as one welded :class:`Mesh`."""
from __future__ import annotations

import time
from contextlib import contextmanager

import numba
import numpy as np

from ..labels import OUTSIDE
from . import tables as T
from .boundary import BOX_FACES, face_caps
from .cells import _CORNER_OFF, _EDGE_AXIS, _EDGE_CORNERS, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES
from .junctions import split_junction_cells
from .mesh import KIND_BOUNDARY, Mesh
from .smoothing import FINE, PointCache, edge_search as _edge_search, smooth_shifts
from .volume import count_cells, edge_bits, edge_vids, emit_cells, smoothing_counts, vertex_list

JUNCTION_MODES = ("undefined", "split")


@contextmanager
def _threads(n):
    if n is None:
        yield
        return
    n = int(n)
    if not 1 <= n <= numba.config.NUMBA_NUM_THREADS:
        raise ValueError(f"threads must be in 1..{numba.config.NUMBA_NUM_THREADS}, got {n}")
    old = numba.get_num_threads()
    numba.set_num_threads(n)
    try:
        yield
    finally:
        numba.set_num_threads(old)


def extract(labels_volume, *, lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0), smoothing: float = 0.0, boundary: bool = True,
            edge_search: int = 0, classify_points=None, junctions: str = "undefined", threads: int | None = None,
            cache: PointCache | None = None) -> Mesh:
    """Mesh every basin surface of a label volume sampled on a uniform lattice.

    ``labels_volume int16[nx+1, ny+1, nz+1]``: labels at the lattice points of the box
    ``[lo, hi]`` (point ``(i,j,k)`` at ``lo + (i/nx, j/ny, k/nz) * (hi - lo)``). Cells are binary
    (§2.1) or general (§2.2, junction faces with a -4 side); ``smoothing`` is the §2.3 factor
    (0 = off); ``edge_search = k`` runs k ≤ 5 bisection steps per intersected edge through
    ``classify_points(points float64[n,3]) -> int16[n]`` (overrides smoothing, counted in
    ``mesh.stats["extra_classifications"]``); ``boundary`` adds the §4 domain-box caps.
    ``junctions="split"`` resolves general cells exactly (face- and cell-centre vertices, see
    :mod:`basinviz.mesh.junctions`) so no -4 faces remain; ``"undefined"`` is the paper's §2.2.
    """
    t0 = time.perf_counter()
    lab = np.asarray(labels_volume)
    if lab.ndim != 3 or min(lab.shape) < 2:
        raise ValueError(f"labels_volume must be a 3D array with at least 2 points per axis, got shape {lab.shape}")
    if not np.issubdtype(lab.dtype, np.integer):
        raise ValueError(f"labels_volume must hold integer labels, got dtype {lab.dtype}")
    if lab.dtype != np.int16:
        if lab.size and (lab.min() < -32768 or lab.max() > 32767):
            raise ValueError("labels do not fit int16")
        lab = lab.astype(np.int16)
    lab = np.ascontiguousarray(lab)
    if lab.size and lab.min() < -2:
        raise ValueError(f"label {int(lab.min())} in labels_volume: -3 (outside) and -4 (not defined) are reserved "
                         "for the mesh; region labels are >= -2")
    if junctions not in JUNCTION_MODES:
        raise ValueError(f"junctions must be one of {JUNCTION_MODES}, got {junctions!r}")
    if edge_search and classify_points is None:
        raise ValueError("edge_search needs classify_points")
    if not np.isfinite(smoothing):
        raise ValueError("smoothing must be finite")
    lo = np.asarray(lo, np.float64).reshape(3)
    hi = np.asarray(hi, np.float64).reshape(3)
    if np.any(hi <= lo):
        raise ValueError(f"need lo < hi on every axis, got lo={lo}, hi={hi}")
    ncell = np.array(lab.shape, np.int64) - 1
    stats: dict = {}
    with _threads(threads):
        bits, numbering, nv = edge_bits(lab)
        vpt, vax = vertex_list(bits, numbering, nv)
        t1 = time.perf_counter()
        split = junctions == "split"
        counts = count_cells(lab, bits, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES, split)
        slab_base = np.zeros(counts.size + 1, np.int64)
        np.cumsum(counts, out=slab_base[1:])
        nf = int(slab_base[-1])
        faces = np.empty((nf, 3), np.int32)
        back = np.empty(nf, np.int16)
        front = np.empty(nf, np.int16)
        kind = np.empty(nf, np.uint8)
        emit_cells(lab, bits, numbering, slab_base, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES, _EDGE_CORNERS, _EDGE_AXIS,
                   _CORNER_OFF, faces, back, front, kind, split)
        t2 = time.perf_counter()
        shifts = np.full(nv, 16, np.int16)
        if edge_search:
            start = vpt.astype(np.int64) * FINE
            lab_start = lab[vpt[:, 0], vpt[:, 1], vpt[:, 2]]
            scale = (hi - lo) / (ncell * FINE)

            def classify_fine(p):
                got = np.asarray(classify_points(lo + p * scale), np.int64)
                return got

            shifts, extra = _edge_search(start, vax, FINE, lab_start, int(edge_search), classify_fine, cache=cache)
            stats["extra_classifications"] = int(extra)
        elif smoothing:
            shifts = smooth_shifts(smoothing_counts(bits, vpt, vax), smoothing)
        fine = vpt.astype(np.int64) * FINE
        fine[np.arange(nv), vax] += shifts
        t3 = time.perf_counter()
        parts, extra_back, extra_front, extra_kind = [], [], [], []
        if split:
            sref, sext, sback, sfront, ncells = split_junction_cells(lab, bits, numbering, fine)
            parts.append((sref, sext))
            extra_back.append(sback)
            extra_front.append(sfront)
            extra_kind.append(np.zeros(sback.size, np.uint8))
            stats["split_cells"] = int(ncells)
            stats["split_faces"] = (int(faces.shape[0]), int(faces.shape[0] + sback.size))  # face index range
        if boundary:
            bref, bext, bback = _boundary(lab, bits, numbering, ncell, split)
            parts.append((bref, bext))
            extra_back.append(bback)
            extra_front.append(np.full(bback.size, OUTSIDE, np.int16))
            extra_kind.append(np.full(bback.size, KIND_BOUNDARY, np.uint8))
        if parts:
            pf, efine = _weld_extras(nv, parts)
            fine = np.concatenate([fine, efine])
            faces = np.concatenate([faces] + pf)
            back = np.concatenate([back] + extra_back)
            front = np.concatenate([front] + extra_front)
            kind = np.concatenate([kind] + extra_kind)
        t4 = time.perf_counter()
    verts = (lo + fine * ((hi - lo) / (ncell * FINE))).astype(np.float32)
    stats.update(vertices_s=t1 - t0, cells_s=t2 - t1, shifts_s=t3 - t2, boundary_s=t4 - t3,
                 total_s=time.perf_counter() - t0, cells=int(np.prod(ncell)), tables=T.TABLES_HASH)
    return Mesh(verts, fine, faces, front, back, kind, stats)


def edge_vertex_ids(q, ax, bits, numbering):
    """Vertex ids of lattice edges (start points q int[n,3], axes ax) — edge-indexed welding."""
    q = np.ascontiguousarray(q, np.int64).reshape(-1, 3)
    return edge_vids(bits, numbering, q, np.ascontiguousarray(np.broadcast_to(np.asarray(ax, np.int64), (q.shape[0],))))


def _boundary(lab, bits, numbering, ncell, split):
    """Caps on the 6 box sides (§4). Returns ``(refs int64[T,3], extras int64[E,3], back)``:
    ``refs >= 0`` are interior vertex ids, ``refs < 0`` extra vertex ``-1 - ref`` (fine coords;
    grid points, rectangle and square centres), welded later by position."""
    ref_all, lab_all, ext_all = [], [], []
    n_ext = 0
    for a, side, ua, va in BOX_FACES:
        sl = [slice(None)] * 3
        sl[a] = -1 if side else 0
        G = lab[tuple(sl)]  # axes ordered by the two remaining axes (ascending)
        rem = [x for x in range(3) if x != a]
        if rem.index(ua) != 0:
            G = G.T
        G = np.ascontiguousarray(G)
        tris, blab, rects = face_caps(G, split=split)
        if tris.size == 0:
            continue
        W = G.shape[1]
        nr = rects.shape[0]
        codes = tris.ravel()
        typ = codes & 3
        idx = codes >> 2
        m3 = typ == 3
        sq = np.where(m3, np.maximum(idx - nr, 0), idx)
        u = sq // W
        v = sq % W
        p = np.zeros((codes.size, 3), np.int64)
        p[:, a] = ncell[a] if side else 0
        p[:, ua] = u
        p[:, va] = v
        ref = np.full(codes.size, -1, np.int64)
        for t_, ax in ((1, ua), (2, va)):
            m = typ == t_
            ref[m] = edge_vertex_ids(p[m], ax, bits, numbering)
        ext = p * FINE
        rc = m3 & (idx < nr)  # rectangle centres
        r = idx[rc]
        ext[rc, ua] = rects[r, 0] * FINE + rects[r, 2] * (FINE // 2)
        ext[rc, va] = rects[r, 1] * FINE + rects[r, 2] * (FINE // 2)
        sc = m3 & (idx >= nr)  # square centres (split mode)
        ext[sc, ua] += FINE // 2
        ext[sc, va] += FINE // 2
        me = (typ == 0) | m3
        ref[me] = -1 - (n_ext + np.arange(int(me.sum())))
        n_ext += int(me.sum())
        ext_all.append(ext[me])
        ref_all.append(ref.reshape(-1, 3))
        lab_all.append(blab)
    if not ref_all:
        return np.zeros((0, 3), np.int64), np.zeros((0, 3), np.int64), np.zeros(0, np.int16)
    return np.concatenate(ref_all), np.concatenate(ext_all), np.concatenate(lab_all).astype(np.int16)


def _weld_extras(nv, parts):
    """Weld extra vertices of several parts by fine position; returns (faces list, fine)."""
    exts = [e for _, e in parts]
    allext = np.concatenate(exts) if exts else np.zeros((0, 3), np.int64)
    if allext.shape[0] == 0:
        return [r.astype(np.int32) for r, _ in parts], allext
    ukeys, ufirst, uinv = np.unique(PointCache.keys(allext), return_index=True, return_inverse=True)
    out, off = [], 0
    for ref, e in parts:
        r = ref.copy()
        neg = r < 0
        r[neg] = nv + uinv[off + (-1 - r[neg])]
        off += e.shape[0]
        out.append(r.astype(np.int32))
    return out, allext[ufirst]
