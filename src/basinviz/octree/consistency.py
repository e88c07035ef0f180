"""Surface tracking (§3) and consistency criteria (§3.1.2) over a set of leaves.

For a leaf ``L`` (level ``l``, edge ``s``) the kernel reads its boundary samples on the half-step
grid and decides:

* *empty* — one label on the whole boundary: nothing to do.
* *simple by corners but not empty* — a finer neighbour's surface reaches ``L``: subdivide
  (surface tracking; such leaves never persist).
* *balance* — a cached point on the quarter-step grid of its boundary (a neighbour ≥ 2 levels
  finer, §3.1.2 rule 1): subdivide.
* *transition* (samples besides the 8 corners) with more than two labels (rule 3), or neither
  :func:`~.validity.mc_valid` nor :func:`~.validity.adaptive_valid` (rule 2), or MC-valid with an
  ambiguous face that has a centre sample: subdivide.
* *tracking* (§3): for every face / edge of ``L`` that carries an intersection, the leaf across
  it must be at most one level coarser; a coarser one is subdivided (it is simple-looking but
  must contain the continuation of the surface).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .cache import hash_get
from .forest import cell_key, finest_near, locate_one
from .validity import adaptive_valid_faces, ambiguous_centre_face, face_grids_from_cube, mc_valid_faces

M = -32768
NONEMPTY = 1
TRANSITION = 2


@njit(cache=True, inline="always")
def _key(x, y, z):
    return (np.int64(x) << 34) | (np.int64(y) << 17) | np.int64(z)


@njit(cache=True)
def _coarser(x, y, z, level, N, nk, nv):
    """True if the leaf containing (x, y, z) is coarser than ``level`` (the level cell is no node)."""
    top = np.int64(1) << N
    if x < 0 or y < 0 or z < 0 or x >= top or y >= top or z >= top:
        return False
    return hash_get(nk, nv, cell_key(level, x, y, z, N), np.int32(-2)) == -2


@njit(cache=True, inline="always")
def _in_parent(qx, qy, qz, ox, oy, oz, s):
    """(q) lies in the parent cell of the leaf at ``o`` with edge ``s``: that cell is an internal
    node, so the leaf there is at least as fine as this one (never coarser)."""
    m = ~(2 * s - 1)
    return (qx & m) == (ox & m) and (qy & m) == (oy & m) and (qz & m) == (oz & m) and qx >= 0 and qy >= 0 and qz >= 0


@njit(cache=True, nogil=True)  # seconds on a large pass: the event loop runs meanwhile
def check_leaves(slots, org, lev, N, ck, cv, nk, nv, kind, lab, mcase, gidx, glab, root_max):
    """Returns (leaf slots to subdivide (may repeat), flags uint8[len(slots)]). Corner labels come
    from the leaves' compact labels (``kind``, ``lab``, ``mcase``, ``gidx``/``glab``), the other
    boundary samples from the corner cache ``ck``/``cv``; where no finer leaf was ever placed
    nearby (``root_max``) they cannot exist and are not looked up."""
    flags = np.zeros(slots.shape[0], np.uint8)
    out = np.empty(64 + slots.shape[0] // 8, np.int64)
    nout = 0
    g = np.empty((3, 3, 3), np.int16)
    faces = np.empty((6, 3, 3), np.int16)
    sub = np.empty(19, np.int64)
    idx = np.zeros(3, np.int64)  # scratch of the edge test, allocated once (not per edge and leaf)
    qo = np.zeros(3, np.int64)
    ns = 0
    for k in range(slots.shape[0]):
        if nout + 19 > out.shape[0]:
            out2 = np.empty(2 * out.shape[0], np.int64)
            out2[:nout] = out[:nout]
            out = out2
        for t in range(ns):
            out[nout] = sub[t]
            nout += 1
        ns = 0
        i = slots[k]
        l = np.int64(lev[i])
        s = np.int64(1) << (N - l)
        ox = np.int64(org[i, 0])
        oy = np.int64(org[i, 1])
        oz = np.int64(org[i, 2])
        h = s // 2
        finer = finest_near(ox, oy, oz, s, N, root_max) > l  # a half-grid sample may exist
        # --- half-grid samples
        la = M
        lb = M
        nd = 0
        extra = False
        c0 = M
        corners_uniform = True
        for a in range(3):
            for b in range(3):
                for c in range(3):
                    if a == 1 and b == 1 and c == 1:
                        g[a, b, c] = M
                        continue
                    is_corner = a != 1 and b != 1 and c != 1
                    if (s == 1 or not finer) and not is_corner:
                        g[a, b, c] = M
                        continue
                    if is_corner:
                        ci = (a >> 1) | ((b >> 1) << 1) | ((c >> 1) << 2)
                        kd = kind[i]
                        if kd == 0:
                            v = lab[i, 0]
                        elif kd == 1:
                            v = lab[i, 1] if (mcase[i] >> ci) & 1 else lab[i, 0]
                        else:
                            v = glab[gidx[i], ci]
                    else:
                        v = hash_get(ck, cv, _key(ox + a * h, oy + b * h, oz + c * h), np.int16(M))
                    g[a, b, c] = v
                    if v == M:
                        continue
                    if is_corner:
                        if c0 == M:
                            c0 = v
                        elif v != c0:
                            corners_uniform = False
                    else:
                        extra = True
                    if nd == 0:
                        la = v
                        nd = 1
                    elif v != la:
                        if nd == 1:
                            lb = v
                            nd = 2
                        elif v != lb:
                            nd = 3
        if nd < 2:
            continue
        fl = NONEMPTY
        if extra:
            fl |= TRANSITION
        flags[k] = fl
        if l >= N:
            pass
        else:
            bad = corners_uniform
            # --- balance: any cached point on the quarter grid that is not on the half grid
            if not bad and extra and s >= 4:  # a finer-by-2 neighbour implies half-grid samples
                q = s // 4
                for a in range(5):
                    if bad:
                        break
                    for b in range(5):
                        if bad:
                            break
                        for c in range(5):
                            if 0 < a < 4 and 0 < b < 4 and 0 < c < 4:
                                continue
                            if a % 2 == 0 and b % 2 == 0 and c % 2 == 0:
                                continue
                            if hash_get(ck, cv, _key(ox + a * q, oy + b * q, oz + c * q), np.int16(M)) != M:
                                bad = True
                                break
            if not bad and extra:
                if nd > 2:
                    bad = True
                else:
                    face_grids_from_cube(g, faces)
                    if adaptive_valid_faces(faces):
                        pass
                    elif mc_valid_faces(faces) and not ambiguous_centre_face(faces):
                        pass
                    else:
                        bad = True
            if bad:
                sub[ns] = i
                ns += 1
        # --- tracking: neighbours across intersected faces and edges must be ≥ level l-1
        if l <= 4 or ns > 0:
            continue  # roots are level 3: nothing coarser than l-1 can exist; a subdivided leaf's
            # children repeat the check
        face_grids_from_cube(g, faces)
        for f in range(6):
            F = faces[f]
            v0 = M
            het = False
            for u in range(3):
                for w in range(3):
                    v = F[u, w]
                    if v == M:
                        continue
                    if v0 == M:
                        v0 = v
                    elif v != v0:
                        het = True
            if not het:
                continue
            ax = f // 2
            off = -1 if f % 2 == 0 else s
            qx = ox + (off if ax == 0 else 0)
            qy = oy + (off if ax == 1 else 0)
            qz = oz + (off if ax == 2 else 0)
            if _in_parent(qx, qy, qz, ox, oy, oz, s):
                continue
            if _coarser(qx, qy, qz, l - 1, N, nk, nv):
                sub[ns] = locate_one(qx, qy, qz, N, nk, nv)
                ns += 1
        for e in range(12):
            ax = e // 4
            jj = e % 4
            bb = jj & 1
            cc = jj >> 1
            # the two other axes, in x,y,z order
            if ax == 0:
                p1, p2 = 1, 2
            elif ax == 1:
                p1, p2 = 0, 2
            else:
                p1, p2 = 0, 1
            idx[p1] = 2 * bb
            idx[p2] = 2 * cc
            v0 = M
            het = False
            for t in range(3):
                idx[ax] = t
                v = g[idx[0], idx[1], idx[2]]
                if v == M:
                    continue
                if v0 == M:
                    v0 = v
                elif v != v0:
                    het = True
            if not het:
                continue
            qo[ax] = 0
            qo[p1] = -1 if bb == 0 else s
            qo[p2] = -1 if cc == 0 else s
            if _in_parent(ox + qo[0], oy + qo[1], oz + qo[2], ox, oy, oz, s):
                continue
            if _coarser(ox + qo[0], oy + qo[1], oz + qo[2], l - 1, N, nk, nv):
                sub[ns] = locate_one(ox + qo[0], oy + qo[1], oz + qo[2], N, nk, nv)
                ns += 1
    if nout + 19 > out.shape[0]:
        out2 = np.empty(nout + 19, np.int64)
        out2[:nout] = out[:nout]
        out = out2
    for t in range(ns):
        out[nout] = sub[t]
        nout += 1
    return out[:nout], flags


SPLIT_MIN = 1 << 15  # leaves per check above which both halves run at once (numba threads > 1)
_pool = None


def _two_threads():
    global _pool
    if _pool is None:
        from concurrent.futures import ThreadPoolExecutor

        _pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="basinviz-check")
    return _pool


def check(forest, slots):
    """(unique slots to subdivide, flags uint8[len(slots)]) for the given live leaves.

    The kernel only reads the forest, so a large call is split in two halves run at once (the
    second in a helper thread; the kernel releases the GIL) when numba may use more than one
    thread here — a server step, pinned to one thread, stays on one."""
    import numba

    slots = np.ascontiguousarray(slots, np.int64)
    f = forest
    args = (f.org, f.lev, f.max_level, f.cache.keys_arr, f.cache.vals_arr, f.nodes.keys_arr, f.nodes.vals_arr,
            f.kind, f.lab, f.mcase, f.gidx, f.glab, f.root_max)
    if slots.size >= SPLIT_MIN and numba.get_num_threads() > 1:
        h = slots.size // 2
        other = _two_threads().submit(check_leaves, slots[h:], *args)
        sub0, fl0 = check_leaves(slots[:h], *args)
        sub1, fl1 = other.result()
        sub, flags = np.concatenate([sub0, sub1]), np.concatenate([fl0, fl1])
    else:
        sub, flags = check_leaves(slots, *args)
    sub = forest.unique_slots(sub)
    sub = sub[forest.lev[sub] < forest.max_level]
    return sub, flags
