"""The refiner's model output (§2, §2.4, §3.3): meshing of changed leaves, domain-boundary caps,
change sets, and the whole current model.

:class:`ModelOutput` is mixed into :class:`~.refine.Refiner`; it reads the refiner's forest,
settings, edge-search ``sampler`` and per-slot arrays (``emitted``, ``ntri``, ``normal``,
``patch_ntri``) and keeps the curvature memo informed of re-meshed leaves (``_changed``). The
stepping itself (units, curvature, probes, subdivision rounds) is in :mod:`.refine`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import lattice
from ..lattice import ROOT_LEVEL
from .changes import ChangeSet, Model
from .curvature import vector_areas
from .units import subtree_leaves


@dataclass(frozen=True)
class _Mesh:
    offsets: np.ndarray
    triangles: np.ndarray
    front: np.ndarray
    back: np.ndarray
    cell_kind: np.ndarray


def _concat_mesh(parts, extra):
    """One mesh from per-chunk meshes; its triangles are a view of one array that also holds
    ``extra`` triangles after them (one copy of the soup, not two)."""
    offs = [np.zeros(1, np.int64)]
    base = 0
    for p in parts:
        o = np.asarray(p.offsets, np.int64)
        offs.append(o[1:] + base)
        base += int(o[-1])
    alltri = np.empty((base + len(extra), 3, 3), np.int32)
    k = 0
    for p in parts:
        t = np.asarray(p.triangles, np.int32).reshape(-1, 3, 3)
        alltri[k:k + len(t)] = t
        k += len(t)
    alltri[base:] = extra
    return _Mesh(np.concatenate(offs), alltri[:base], np.concatenate([p.front for p in parts]),
                 np.concatenate([p.back for p in parts]), np.concatenate([p.cell_kind for p in parts])), alltri


def _default_mesher():
    from .surface import mesh_leaves

    return mesh_leaves


def _default_boundary():
    from .boundary import boundary_patch

    return boundary_patch


class ModelOutput:
    """Meshing, caps, change sets and whole-model output of a :class:`~.refine.Refiner`."""

    def _mesh(self, slots, *, normals_only=False):
        """Triangulate leaves; returns (slots, ids, kind, labels, offsets, tris, front, back, optional) of
        non-empty ones (``optional``: int16[C,18] sample labels, None if the mesher gives none).
        Stores triangle counts and (if a curvature threshold is set) representative normals."""
        f = self.forest
        slots = np.asarray(slots, np.int64)
        slots = slots[f.kind[slots] > 0]
        chunk = 1 << 13  # normals only: bounded meshing temporaries (the peak of a batch run)
        if normals_only and len(slots) > chunk:
            for a in range(0, len(slots), chunk):
                self._mesh(slots[a:a + chunk], normals_only=True)
            return None
        mesher = self._mesher or _default_mesher()
        leaves = f.leaves(slots)
        res = mesher(leaves, cache=f.cache, max_level=self.max_level, smoothing=self.settings.smoothing,
                     edge_search=self.settings.edge_search, sampler=self.sampler)
        off = np.asarray(res.offsets, np.int64)
        tris = np.asarray(res.triangles, np.int32).reshape(-1, 3, 3)
        nt = np.diff(off)
        self._sync()
        if self.settings.curvature > 0:
            va = np.zeros((len(slots), 3))
            vector_areas(tris, off, np.asarray(res.front, np.int16), np.asarray(res.back, np.int16), va)
            self._changed(slots)
            self.normal[slots] = va
        if normals_only:
            return None
        self.ntri[slots] = nt
        keep = nt > 0
        cell_kind = np.asarray(res.cell_kind, np.uint8)
        offk = np.concatenate([[0], np.cumsum(nt[keep])]).astype(np.int64)
        tri_keep = np.repeat(keep, nt)
        smp = getattr(res, "samples", None)
        opt = None if smp is None else np.ascontiguousarray(np.asarray(smp, np.int16)[keep, 8:])
        return (slots[keep], leaves.id[keep], cell_kind[keep], leaves.labels[keep], offk,
                np.ascontiguousarray(tris[tri_keep]), np.asarray(res.front, np.int16)[tri_keep],
                np.asarray(res.back, np.int16)[tri_keep], opt)

    def _root_codes(self, slots) -> np.ndarray:
        """Morton codes (level 3) of the roots holding the given leaves."""
        o = self.forest.org[slots].astype(np.int64) >> (self.max_level - ROOT_LEVEL)
        return lattice.morton_encode(o[:, 0], o[:, 1], o[:, 2])

    def _patches_of_roots(self, codes: np.ndarray) -> np.ndarray:
        """Patch ids ``(root cell id << 3) | face`` of the given roots (level-3 Morton codes) on the box."""
        codes = np.unique(np.asarray(codes, np.int64))
        o = lattice.morton_decode(codes)
        rid = (np.int64(ROOT_LEVEL) << lattice.LEVEL_SHIFT) | codes
        out = []
        for f in range(6):
            a, side = f // 2, f % 2
            m = (o[:, a] == 0) if side == 0 else (o[:, a] == 7)
            out.append((rid[m] << 3) | f)
        return np.unique(np.concatenate(out))

    def _patches_of_targets(self, slots) -> np.ndarray:
        """Patch ids whose caps a subdivision of the given leaves changes. A cap depends only on
        the leaves of its root on that box face and the samples on it; new samples lie in the
        subdivided leaves, so only a leaf on the face adds any, and they reach the patches of the
        roots its face square touches (closed: a sample on a root's edge is on its perimeter)."""
        f = self.forest
        slots = np.asarray(slots, np.int64)
        if slots.size == 0:
            return np.zeros(0, np.int64)
        N = self.max_level
        top = 1 << N
        o = f.org[slots].astype(np.int64)
        s = f.size_of(slots)
        out = []
        for face in range(6):
            a, side = face // 2, face % 2
            m = (o[:, a] == 0) if side == 0 else (o[:, a] + s == top)
            if not m.any():
                continue
            om, sm = o[m], s[m]
            b, c = [x for x in range(3) if x != a]
            for db in (-1, 0, 1):  # before, at and after the square along each in-face axis: an
                for dc in (-1, 0, 1):  # aligned square no larger than a root touches ≤ 3 roots per axis
                    p = om.copy()
                    p[:, b] = np.clip(om[:, b] + (db * sm if db > 0 else db), 0, top - 1)
                    p[:, c] = np.clip(om[:, c] + (dc * sm if dc > 0 else dc), 0, top - 1)
                    p[:, a] = 0 if side == 0 else top - 1
                    r = p >> (N - ROOT_LEVEL)
                    code = lattice.morton_encode(r[:, 0], r[:, 1], r[:, 2])
                    out.append((((np.int64(ROOT_LEVEL) << lattice.LEVEL_SHIFT) | code) << 3) | face)
        return np.unique(np.concatenate(out)) if out else np.zeros(0, np.int64)

    def _build_patches(self, pids):
        """Caps of patches ``pids`` (§2.4 domain-boundary faces): (ids, offsets, triangles, backs).
        With the default cap builder all patches of one box face are built by one call over their
        roots' leaves and split by root afterwards (squares never merge across roots, so each
        patch's triangles and their order are those of a call of its own); a custom builder gets
        one call per patch."""
        N = self.max_level
        top = 1 << N
        f = self.forest
        pids = np.asarray(pids, np.int64)
        bfn = self._boundary or _default_boundary()
        if self._boundary is None:
            batches = [fp for fp in (pids[(pids & 7) == face] for face in range(6)) if fp.size]
        else:
            batches = [pids[k:k + 1] for k in range(pids.size)]
        parts: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        for fp in batches:
            face = int(fp[0] & 7)
            a, side = face // 2, face % 2
            _, ro = lattice.cell_from_ids(fp >> 3, max_level=N)
            groups = []  # each patch's leaves on the face, in its root's order
            for k in range(fp.size):
                sl = subtree_leaves(ROOT_LEVEL, ro[k, 0], ro[k, 1], ro[k, 2], N, f.nodes.keys_arr, f.nodes.vals_arr)
                oa = f.org[sl, a].astype(np.int64)
                groups.append(sl[(oa == 0) if side == 0 else (oa + f.size_of(sl) == top)])
            bp = bfn(f.leaves(np.concatenate(groups)), face=face, cache=f.cache, max_level=N,
                     smoothing=self.settings.smoothing, edge_search=self.settings.edge_search,
                     sampler=self.sampler)
            t = np.asarray(bp.triangles, np.int32).reshape(-1, 3, 3)
            b = np.asarray(bp.back, np.int16)
            if fp.size == 1:
                parts[int(fp[0])] = (t, b)
                continue
            # split by root: squares by their rectangle's root, mixed faces by their leaf's patch
            owner = np.repeat(np.arange(fp.size), [len(g) for g in groups])
            rr = np.asarray(bp.rect_origin, np.int64).reshape(-1, 3) >> (N - ROOT_LEVEL)
            rcode = lattice.morton_encode(rr[:, 0], rr[:, 1], rr[:, 2])
            pr = ro >> (N - ROOT_LEVEL)
            pcode = lattice.morton_encode(pr[:, 0], pr[:, 1], pr[:, 2])
            order = np.argsort(pcode, kind="stable")
            rect_pid = order[np.searchsorted(pcode[order], rcode)]
            leaf = np.asarray(bp.tri_leaf, np.int64)
            sq = leaf < 0
            tri_pid = np.where(sq, rect_pid[np.maximum(np.asarray(bp.tri_rect, np.int64), 0)],
                               owner[np.maximum(leaf, 0)])
            o = np.argsort(tri_pid * 2 + (~sq), kind="stable")  # per patch: squares, then mixed faces
            cut = np.searchsorted(tri_pid[o], np.arange(fp.size + 1))
            t, b = t[o], b[o]
            for k, pid in enumerate(fp.tolist()):
                parts[pid] = (t[cut[k]:cut[k + 1]], b[cut[k]:cut[k + 1]])
        ids, offs, tris, backs = [], [0], [], []
        for pid in pids.tolist():
            t, b = parts[pid]
            ids.append(pid)
            tris.append(t)
            backs.append(b)
            offs.append(offs[-1] + len(t))
            self.patch_ntri[pid] = len(t)
        if not ids:
            return np.zeros(0, np.int64), np.zeros(1, np.int64), np.zeros((0, 3, 3), np.int32), np.zeros(0, np.int16)
        return (np.array(ids, np.int64), np.array(offs, np.int64), np.concatenate(tris), np.concatenate(backs))

    def _changeset(self, level, unit, removed, mesh_slots, patch_ids) -> ChangeSet:
        sl, ids, kind, labels, off, tris, fr, bk, opt = self._mesh(mesh_slots)
        self.emitted[np.asarray(mesh_slots, np.int64)] = False
        self.emitted[sl] = True
        bids, boff, btri, bback = self._build_patches(patch_ids)
        cs = ChangeSet(step=self.steps, level=int(level), unit=int(unit), max_level=self.max_level,
                       removed=np.asarray(removed, np.int64), ids=ids, kind=kind, labels=labels, offsets=off,
                       triangles=tris, front=fr, back=bk, boundary_ids=bids, boundary_offsets=boff,
                       boundary_triangles=btri, boundary_back=bback, optional=opt)
        self.steps += 1
        return cs

    def full_changeset(self) -> ChangeSet:
        """A change set that removes everything emitted so far and adds the whole current model
        (a fresh client, a reopened ``.bvz``, or after a batch run with ``emit=False``)."""
        f = self.forest
        if not self.initialized:
            return self.step()
        self._sync()
        live = f.live()
        removed = f.cid[live[self.emitted[live]]]
        return self._changeset(int(self.upass[~self.udone].min()) if (~self.udone).any() else self.max_level, -1,
                               np.sort(removed), live, self._patches_of_roots(np.arange(512, dtype=np.int64)))

    def _empty(self) -> ChangeSet:
        z = np.zeros(0, np.int64)
        return ChangeSet(step=self.steps, level=self.max_level, unit=-1, max_level=self.max_level, removed=z, ids=z,
                         kind=np.zeros(0, np.uint8), labels=np.zeros((0, 8), np.int16), offsets=np.zeros(1, np.int64),
                         triangles=np.zeros((0, 3, 3), np.int32), front=np.zeros(0, np.int16),
                         back=np.zeros(0, np.int16))

    def soup(self):
        """Current model as arrays, re-triangulated from scratch: (triangles int32[T,3,3], front, back,
        kind uint8[T] (0 surface, 2 domain boundary), cell ids int64[T] (patch id for caps))."""
        f = self.forest
        live = f.live()
        sl = live[f.kind[live] > 0]
        mesher = self._mesher or _default_mesher()
        ids = f.cid[sl]
        parts = []
        chunk = 1 << 14  # bounded meshing temporaries
        for a in range(0, max(1, len(sl)), chunk):
            b = min(len(sl), a + chunk)
            part = f.leaves(sl[a:b])
            parts.append(mesher(part, cache=f.cache, max_level=self.max_level, smoothing=self.settings.smoothing,
                                edge_search=self.settings.edge_search, sampler=self.sampler))
        bids, boff, btri, bback = self._build_patches(self._patches_of_roots(np.arange(512, dtype=np.int64)))
        res, tris = _concat_mesh(parts, btri)
        del parts
        off = np.asarray(res.offsets, np.int64)
        self._sync()
        self.ntri[sl] = np.diff(off)
        front = np.concatenate([np.asarray(res.front, np.int16), np.full(len(btri), -3, np.int16)])
        back = np.concatenate([np.asarray(res.back, np.int16), bback])
        kind = np.concatenate([np.zeros(off[-1], np.uint8), np.full(len(btri), 2, np.uint8)])
        owner = np.concatenate([np.repeat(ids, np.diff(off)), np.repeat(bids, np.diff(boff))])
        return tris, front, back, kind, owner, (sl, ids, res, bids, boff, btri, bback)

    def current_model(self) -> Model:
        """The model re-triangulated from scratch (for checking change-set replay)."""
        tris_all, _, _, _, _, (sl, cids, res, bids, boff, btri, bback) = self.soup()
        labels = self.forest.labels_of(sl)
        off = np.asarray(res.offsets, np.int64)
        m = Model()
        tris = np.asarray(res.triangles, np.int32).reshape(-1, 3, 3)
        fr = np.asarray(res.front, np.int16)
        bk = np.asarray(res.back, np.int16)
        nz = np.flatnonzero(np.diff(off) > 0)
        ids = cids.tolist()
        ck = res.cell_kind
        for k in nz.tolist():
            a, b = off[k], off[k + 1]
            m.cells[ids[k]] = (int(ck[k]), labels[k], tris[a:b], fr[a:b], bk[a:b])
        for k, pid in enumerate(bids.tolist()):
            a, b = boff[k], boff[k + 1]
            if b > a:
                m.patches[pid] = (btri[a:b], bback[a:b])
        return m
