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
from .mesh import KIND_BOUNDARY, Mesh
from .smoothing import FINE, PointCache, edge_search as _edge_search, smooth_shifts
from .volume import count_cells, edge_bits, emit_cells, smoothing_counts, vertex_list

JUNCTION_MODES = ("undefined",)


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
        bits, vlocal, vcount = edge_bits(lab)
        plane_base = np.zeros(lab.shape[0] + 1, np.int64)
        np.cumsum(vcount, out=plane_base[1:])
        nv = int(plane_base[-1])
        vpt, vax = vertex_list(bits, plane_base, nv)
        t1 = time.perf_counter()
        counts = count_cells(lab, bits, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES)
        slab_base = np.zeros(counts.size + 1, np.int64)
        np.cumsum(counts, out=slab_base[1:])
        nf = int(slab_base[-1])
        faces = np.empty((nf, 3), np.int32)
        back = np.empty(nf, np.int16)
        front = np.empty(nf, np.int16)
        kind = np.empty(nf, np.uint8)
        emit_cells(lab, bits, vlocal, plane_base, slab_base, _FACE_CORNERS, _TRI_COUNT, _TRI_EDGES, _EDGE_CORNERS, _EDGE_AXIS,
                   _CORNER_OFF, faces, back, front, kind)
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
        if boundary:
            bfaces, bfine, bback = _boundary(lab, bits, vlocal, plane_base, ncell, nv)
            fine = np.concatenate([fine, bfine])
            faces = np.concatenate([faces, bfaces])
            back = np.concatenate([back, bback])
            front = np.concatenate([front, np.full(bback.size, OUTSIDE, np.int16)])
            kind = np.concatenate([kind, np.full(bback.size, KIND_BOUNDARY, np.uint8)])
        t4 = time.perf_counter()
    verts = (lo + fine * ((hi - lo) / (ncell * FINE))).astype(np.float32)
    stats.update(vertices_s=t1 - t0, cells_s=t2 - t1, shifts_s=t3 - t2, boundary_s=t4 - t3,
                 total_s=time.perf_counter() - t0, cells=int(np.prod(ncell)), tables=T.TABLES_HASH)
    return Mesh(verts, fine, faces, front, back, kind, stats)


def _boundary(lab, bits, vlocal, plane_base, ncell, nv):
    """Caps on the 6 box sides; grid points welded across sides by fine position."""
    tri_all, lab_all, pts_all, cen_all = [], [], [], []
    code_vid = []
    n_cen = 0
    for a, side, ua, va in BOX_FACES:
        sl = [slice(None)] * 3
        sl[a] = -1 if side else 0
        G = lab[tuple(sl)]  # axes ordered by the two remaining axes (ascending)
        rem = [x for x in range(3) if x != a]
        if rem.index(ua) != 0:
            G = G.T
        G = np.ascontiguousarray(G)
        tris, blab, rects = face_caps(G)
        if tris.size == 0:
            continue
        W = G.shape[1]
        codes = tris.ravel()
        typ = codes & 3
        idx = codes >> 2
        u = idx // W
        v = idx % W
        p = np.zeros((codes.size, 3), np.int64)
        p[:, a] = ncell[a] if side else 0
        p[:, ua] = u
        p[:, va] = v
        vid = np.full(codes.size, -1, np.int64)
        # mid-points: the interior vertex of that lattice edge (edge-indexed welding)
        for t_, ax in ((1, ua), (2, va)):
            m = typ == t_
            q = p[m]
            b = bits[q[:, 0], q[:, 1], q[:, 2]].astype(np.int64)
            mask = b & ((1 << ax) - 1)
            vid[m] = plane_base[q[:, 0]] + vlocal[q[:, 0], q[:, 1], q[:, 2]] + (mask & 1) + (mask >> 1)
        m0 = typ == 0
        pts_all.append(p[m0] * FINE)
        m3 = typ == 3
        r = idx[m3]
        cen = np.zeros((r.size, 3), np.int64)
        cen[:, a] = (ncell[a] if side else 0) * FINE
        cen[:, ua] = rects[r, 0] * FINE + rects[r, 2] * (FINE // 2)
        cen[:, va] = rects[r, 1] * FINE + rects[r, 2] * (FINE // 2)
        ur, first, inv = np.unique(r, return_index=True, return_inverse=True)
        cen_all.append(cen[first])
        code_vid.append((vid, m0, m3, inv + n_cen))
        n_cen += ur.size
        tri_all.append(tris.shape[0])
        lab_all.append(blab)
    if not tri_all:
        return np.zeros((0, 3), np.int32), np.zeros((0, 3), np.int64), np.zeros(0, np.int16)
    pts = np.concatenate(pts_all)
    keys = PointCache.keys(pts)
    ukeys, ufirst, uinv = np.unique(keys, return_index=True, return_inverse=True)
    upts = pts[ufirst]
    cens = np.concatenate(cen_all) if cen_all else np.zeros((0, 3), np.int64)
    off = 0
    out = []
    for vid, m0, m3, cinv in code_vid:
        k = int(m0.sum())
        vid[m0] = nv + uinv[off: off + k]
        off += k
        vid[m3] = nv + ukeys.size + cinv
        out.append(vid.reshape(-1, 3))
    faces = np.concatenate(out).astype(np.int32)
    assert faces.min() >= 0
    return faces, np.concatenate([upts, cens]), np.concatenate(lab_all).astype(np.int16)
