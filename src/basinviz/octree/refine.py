"""Progressive adaptive refinement (§3, §3.1, §3.2, §3.4).

One :meth:`Refiner.step` refines one **progressive unit** — a cell of ``unit_level`` (default 3:
the 512 forest roots, so the per-unit leaf set is small and its neighbours are found through the
forest's node hash; see :mod:`.forest`) — by one level ("pass" ``p``), following the §3.4
pseudo-code:

1. *Refinement*: leaves of the unit with level ≤ ``p`` are subdivided if they are general, or
   binary with a curvature estimate ≥ ``curvature`` degrees (§3.1.1). Representative normal of a
   binary cell: the normalised sum of the area-weighted normals of the discrete surface over the
   cell and its touching binary cells of the same label pair (what summing the vertex normals of
   the cell's vertices gathers, since those normals take their triangles from every incident
   cell); per cell only the *vector area* ``Σ ½ (b−a)×(c−a)`` of its piece is stored, and that
   depends only on the piece's boundary loops, not on the triangulation (MC table, root fan or
   centroid fan of a transition cell give the same value). The estimate is the **maximum** angle
   between the cell's representative normal and those of its touching surface cells. The paper
   says "minimum"; read literally, a cell on any smooth surface has some neighbour with almost
   the same normal (along the less curved direction, or beside it), so the minimum stays small on
   a torus or sphere and refinement stopped at level 3–4 — the opposite of what a user asking
   for 20° expects. The maximum refines wherever the surface turns by more than the threshold
   towards any neighbour and keeps planes coarse (tests/test_octree_curvature.py); averaging over
   the 1-ring keeps the staircase of unsmoothed label surfaces from looking curved. A cell not
   meshed yet, or without such neighbours (a small closed piece inside one cell), counts as
   infinitely curved.
   ``curvature=0`` refines every surface cell. Simple
   leaves get ``probes`` deterministic quasi-random interior probe points (missed-parts guard, not
   in the paper); a probe with another label makes the leaf containing it subdivide until the
   probe point is a corner.
2. *Surface tracking and consistency* (§3, §3.1.2; :mod:`.consistency`): repeated rounds until no
   rule fires; each round classifies all its new points in one batch.
3. *Surface extraction* (:mod:`.emit`): every leaf whose boundary samples changed (the new children and the
   leaves touching a subdivided leaf, at most one level finer) is re-triangulated by the surface
   code; domain-boundary patches of touched roots are rebuilt. The step returns a
   :class:`~.changes.ChangeSet`.

Order (§3.2): without a view direction ("smooth") every unit is refined to level ``p`` before any
goes to ``p+1``; with ``view_dir`` ("selective") the unit nearest the viewer (smallest
``centre · view_dir``) is refined to completion first. Units reopen when tracking creates new
surface leaves in them, which realises the pseudo-code's "restart refinement".
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .. import lattice
from ..lattice import ROOT_LEVEL
from .cache import MISSING, HashTable, LabelCache
from .changes import ChangeSet
from .consistency import check
from .curvature import curvature, curved, grid_size, mark
from .emit import ModelOutput
from .forest import Forest
from .units import subtree_leaves, unit_slots

_ALPHA = np.array([0.8191725133961645, 0.6710436067037893, 0.5497004779019703])  # R3 sequence (Roberts)


@dataclass(frozen=True)
class RefinerSettings:
    max_level: int
    start_level: int = ROOT_LEVEL
    curvature: float = 0.0
    smoothing: float = 0.0
    edge_search: int = 0
    probes: int = 0
    unit_level: int = ROOT_LEVEL

    def to_dict(self) -> dict:
        return dict(self.__dict__)


class Refiner(ModelOutput):
    """Adaptive, progressive construction of the basin-boundary model of ``spec`` (§3.4)."""

    def __init__(self, spec, *, max_level: int, start_level: int = ROOT_LEVEL, curvature: float = 0.0,
                 smoothing: float = 0.0, edge_search: int = 0, probes: int = 0, unit_level: int = ROOT_LEVEL,
                 executor=None, catalog=None, mesher=None, boundary=None):
        N = int(max_level)
        if not (ROOT_LEVEL <= N <= lattice.MAX_LEVEL):
            raise ValueError(f"max_level must be in [{ROOT_LEVEL}, {lattice.MAX_LEVEL}], got {max_level}")
        if not (ROOT_LEVEL <= int(start_level) <= N):
            raise ValueError(f"start_level must be in [{ROOT_LEVEL}, max_level={N}], got {start_level}")
        if not (ROOT_LEVEL <= int(unit_level) <= N):
            raise ValueError(f"unit_level must be in [{ROOT_LEVEL}, max_level={N}], got {unit_level}")
        if not (0.0 <= float(curvature) <= 180.0):
            raise ValueError(f"curvature threshold must be in [0, 180] degrees, got {curvature}")
        if int(probes) < 0 or int(edge_search) < 0:
            raise ValueError("probes and edge_search must be ≥ 0")
        if not (0.0 <= float(smoothing) <= 4.0):
            raise ValueError(f"smoothing factor must be in [0, 4], got {smoothing}")
        if int(edge_search) > 0 and N > 15:
            raise ValueError("edge_search needs max_level ≤ 15 (fine-unit keys of 21 bits per axis)")
        self.spec = spec
        self.settings = RefinerSettings(N, int(start_level), float(curvature), float(smoothing), int(edge_search),
                                        int(probes), int(unit_level))
        self.executor = executor
        self.catalog = catalog
        self._mesher = mesher
        self._boundary = boundary
        self.forest = Forest(N)
        self.probes = LabelCache()
        self.edge_cache = LabelCache()
        self._probed = HashTable(np.int8, 0)
        self.normal = np.zeros((0, 3), np.float32)
        self._rep = np.zeros((0, 3), np.float32)  # curvature scratch, see curvature_of
        self._stamp = np.zeros(0, np.int32)
        self._epoch = np.zeros(0, np.int32)  # modification stamp at which each leaf's normal was computed
        self._gsh = N - min(N, 7)  # modification grid (≤ 128³ cells) for the normals kept across calls
        self._gmod = np.zeros(grid_size(1 << (N - self._gsh)), np.int32)  # + its max-stamp pyramid
        self._E = 1
        self._tick = 0
        self._nbo = np.zeros(0, np.int64)  # kept neighbour lists of binary leaves (see _memo)
        self._nbn = np.zeros(0, np.int8)
        self._pool = np.zeros(0, np.int32)
        self._fill = np.zeros(1, np.int64)
        self.emitted = np.zeros(0, bool)
        self.ntri = np.zeros(0, np.int32)
        self.patch_ntri: dict[int, int] = {}
        nu = 1 << (3 * self.settings.unit_level)
        self.upass = np.full(nu, self.settings.start_level, np.int16)
        self.udone = np.zeros(nu, bool)
        self.steps = 0
        self.initialized = False
        self.counters = dict(classified_points=0, classify_batches=0, probe_points=0, probe_hits=0,
                             probe_subdivisions=0, rounds=0, sampler_points=0)
        self.seconds = 0.0
        self.history: list[tuple[int, int]] = []  # (unit, pass level) of every unit pass, in order
        self.emit = True  # False: steps build no change sets (batch compute); see full_changeset()
        self._touched = np.zeros(0, np.int64)

    # ------------------------------------------------------------------ classification
    @property
    def max_level(self) -> int:
        return self.settings.max_level

    def _classify_domain(self, X: np.ndarray) -> np.ndarray:
        """Labels of domain points (one batch through ``basinviz.classify.classify``)."""
        from ..classify import classify

        r = classify(self.spec, X, catalog=self.catalog, executor=self.executor)
        self.catalog = r.catalog
        return np.asarray(r.labels, np.int16)

    def _classify_lattice(self, P: np.ndarray) -> np.ndarray:
        P = np.asarray(P, np.int64)
        keys = lattice.point_keys(P)
        lab = self.probes.get(keys) if len(self.probes) else np.full(len(P), MISSING, np.int16)
        need = lab == MISSING
        if need.any():
            lo, hi = self.spec.domain
            X = lattice.lattice_to_domain(P[need], lo, hi, max_level=self.max_level)
            lab[need] = self._classify_domain(X)
            self.counters["classified_points"] += int(need.sum())
            self.counters["classify_batches"] += 1
        return lab

    def sampler(self, fine: np.ndarray) -> np.ndarray:
        """Labels of fine-unit points (edge search, §2.1); cached, one batch per call."""
        F = np.asarray(fine, np.int64).reshape(-1, 3)
        keys = (F[:, 0] << 42) | (F[:, 1] << 21) | F[:, 2]
        lab = self.edge_cache.get(keys)
        on_lat = (F % lattice.FINE == 0).all(axis=1)
        if on_lat.any():
            lk = lattice.point_keys(F[on_lat] // lattice.FINE)
            got = self.forest.cache.get(lk)
            got2 = self.probes.get(lk)
            lab[on_lat] = np.where(got != MISSING, got, got2)
        need = lab == MISSING
        if need.any():
            uk, inv = np.unique(keys[need], return_inverse=True)
            first = np.zeros(len(uk), np.int64)
            first[inv] = np.flatnonzero(need)
            lo, hi = self.spec.domain
            X = lattice.lattice_to_domain(F[first] / lattice.FINE, lo, hi, max_level=self.max_level)
            ul = self._classify_domain(X)
            self.counters["sampler_points"] += len(uk)
            self.edge_cache.put(uk, ul)
            lab[need] = ul[inv]
        return lab

    # ------------------------------------------------------------------ per-slot arrays
    def _sync(self):
        n = self.forest.cid.shape[0]
        if self.normal.shape[0] < n:
            for name, shape in (("normal", (n, 3)), ("emitted", (n,)), ("ntri", (n,))):
                old = getattr(self, name)
                new = np.zeros(shape, old.dtype)
                new[: old.shape[0]] = old
                setattr(self, name, new)

    # ------------------------------------------------------------------ units
    def _unit_origin(self, u: int) -> np.ndarray:
        ul = self.settings.unit_level
        return lattice.morton_decode(np.array([u], np.int64))[0] << (self.max_level - ul)

    def _unit_of(self, slots) -> np.ndarray:
        sh = self.max_level - self.settings.unit_level
        o = self.forest.org[slots].astype(np.int64) >> sh
        return lattice.morton_encode(o[:, 0], o[:, 1], o[:, 2])

    def unit_leaves(self, u: int) -> np.ndarray:
        o = self._unit_origin(u)
        f = self.forest
        return subtree_leaves(self.settings.unit_level, o[0], o[1], o[2], self.max_level, f.nodes.keys_arr,
                        f.nodes.vals_arr)

    def _leaves_of_units(self, us, ps):
        """Leaf slots of units ``us`` and each one's unit pass level (from ``ps``). A few units:
        their subtrees through the node hash; many: one scan of the slot arrays."""
        if len(us) <= 8:
            parts = [self.unit_leaves(int(u)) for u in us]
            return np.concatenate(parts), np.repeat(ps, [len(x) for x in parts])
        f = self.forest
        want = np.full(self.upass.shape[0], -1, np.int64)
        want[us] = ps
        return unit_slots(f.n, f.alive, f.org, np.int64(self.max_level - self.settings.unit_level), want)

    @property
    def done(self) -> bool:
        return self.initialized and bool(self.udone.all())

    # ------------------------------------------------------------------ stepping
    def _initial(self) -> ChangeSet:
        f = self.forest
        f.init_uniform(self.settings.start_level, self._classify_lattice)
        self._sync()
        self.initialized = True
        if self.settings.start_level >= self.max_level:
            self.udone[:] = True
        live = f.live()
        if not self.emit:
            if self.settings.curvature > 0:
                self._mesh(live[f.kind[live] == 1], normals_only=True)
            cs = self._empty()
            self.steps += 1
            return cs
        cs = self._changeset(self.settings.start_level, -1, np.zeros(0, np.int64), live,
                             self._patches_of_roots(np.arange(512, dtype=np.int64)))
        return cs

    def step(self, view_dir=None, *, units: int = 1, order: str = "selective") -> ChangeSet:
        """Refine the next progressive unit by one level; the first call returns the initial model.

        ``units > 1`` refines up to that many units of the same pass level in one step (one change
        set; fewer, larger steps — what :meth:`run` uses for batch computation). With ``view_dir``,
        ``order="selective"`` refines the unit nearest the viewer to completion first (§3.2);
        ``order="leveled"`` takes open units by pass level, lowest first, and within a pass nearest
        the viewer first (each unit refined from its own pass), so the region in view is one level
        ahead of its surroundings ("visualized with a higher level of detail than its
        surrounding", §3.2) while levels still grow smoothly everywhere.
        """
        if order not in ("selective", "leveled"):
            raise ValueError(f"order must be 'selective' or 'leveled', got {order!r}")
        t0 = time.perf_counter()
        try:
            if not self.initialized:
                return self._initial()
            while not self.udone.all():
                us = self._pick(view_dir, max(1, int(units)), order)
                ps = self.upass[us].astype(np.int64)
                cs = self._unit_pass(us, ps)
                self.history.extend(zip(us.tolist(), ps.tolist()))  # also units with nothing to refine
                if cs is not None:
                    return cs
            return self._empty()
        finally:
            self.seconds += time.perf_counter() - t0

    def unit_order(self, view_dir) -> np.ndarray:
        """All unit indices, nearest the viewer first (smallest ``centre · view_dir``)."""
        d = np.asarray(view_dir, np.float64).reshape(3)
        if not np.isfinite(d).all() or not np.any(d):
            raise ValueError(f"view_dir must be a finite non-zero 3-vector, got {view_dir!r}")
        key = d.tobytes()
        if getattr(self, "_order_key", None) != key:  # one sort per view direction, not per step
            allu = np.arange(self.upass.shape[0], dtype=np.int64)
            o = lattice.morton_decode(allu).astype(np.float64) + 0.5
            lo, hi = (np.asarray(x, np.float64) for x in self.spec.domain)
            c = lo + o / (1 << self.settings.unit_level) * (hi - lo)
            self._order, self._order_key = allu[np.lexsort((allu, c @ d))], key
        return self._order.copy()

    def _pick(self, view_dir, k: int, order: str = "selective") -> np.ndarray:
        open_ = np.flatnonzero(~self.udone)
        if order == "leveled":  # lowest pass first, then nearest the viewer (or index order)
            uo = open_ if view_dir is None else self.unit_order(view_dir)
            uo = uo[~self.udone[uo]]
            return uo[np.argsort(self.upass[uo], kind="stable")][:k]
        if view_dir is None:
            p = self.upass[open_].min()
            return open_[self.upass[open_] == p][:k]
        uo = self.unit_order(view_dir)
        uo = uo[~self.udone[uo]]
        p = self.upass[uo[0]]
        return uo[self.upass[uo] == p][:k]

    def _advance(self, u, p):
        N = self.max_level
        if p >= N - 1:
            self.udone[u] = True
            self.upass[u] = N
        else:
            self.upass[u] = p + 1

    def curvature_of(self, slots) -> np.ndarray:
        """Curvature estimate (degrees, §3.1.1) of binary leaves ``slots``; see the module docstring."""
        f = self.forest
        N = self.max_level
        slots = np.ascontiguousarray(slots, np.int64)
        self._sync()
        self._scratch()
        return curvature(slots, f.org, f.lev, f.kind, f.lab, self.normal, N, f.nodes.keys_arr, f.nodes.vals_arr,
                         self._rep, self._stamp, self._tick, self._memo())

    def _curved(self, slots) -> np.ndarray:
        """``curvature_of(slots) >= curvature`` (§3.1.1), stopping at the first neighbour over it."""
        f = self.forest
        slots = np.ascontiguousarray(slots, np.int64)
        self._sync()
        self._scratch()
        return curved(slots, f.org, f.lev, f.kind, f.lab, self.normal, self.max_level, f.nodes.keys_arr,
                      f.nodes.vals_arr, self._rep, self._stamp, self._tick, self._memo(), self.settings.curvature)

    def _scratch(self) -> None:
        """Curvature scratch at least as long as the slot arrays (kept normals carried over), with a
        fresh stamp value."""
        n = self.normal.shape[0]
        if self._tick >= np.iinfo(np.int32).max:
            self._stamp[:] = 0
            self._tick = 0
        if self._rep.shape[0] < n:
            k = self._rep.shape[0]
            for name, shape, dt in (("_rep", (n, 3), np.float32), ("_stamp", (n,), np.int32),
                                    ("_epoch", (n,), np.int32)):
                new = np.zeros(shape, dt)
                new[:k] = getattr(self, name)[:k]
                setattr(self, name, new)
        if self._nbo.shape[0] < n:
            k = self._nbo.shape[0]
            self._nbo = np.concatenate([self._nbo, np.full(n - k, -1, np.int64)])
            self._nbn = np.concatenate([self._nbn, np.zeros(n - k, np.int8)])
        if self._pool.shape[0] == 0 or self._fill[0] > 0.8 * self._pool.shape[0]:  # never freed one by one: anew
            self._pool = np.empty(max(1 << 16, 12 * n), np.int32)
            self._nbo[:] = -1
            self._fill[0] = 0
        self._tick += 1

    def _memo(self):
        """The curvature kernels' memo across calls (see :mod:`.curvature`)."""
        return (self._epoch, self._gmod, np.int64(self._gsh), np.int32(self._E), self._nbo, self._nbn, self._pool,
                self._fill)

    def _changed(self, slots) -> None:
        """Leaves ``slots`` are subdivided or re-meshed now: normals computed near them are stale."""
        if self.settings.curvature > 0 and len(slots):
            f = self.forest
            if self._E >= np.iinfo(np.int32).max - 1:  # stamps exhausted: forget every kept normal
                self._gmod[:] = 0
                self._epoch[:] = 0
                self._nbo[:] = -1
                self._E = 1
            mark(np.ascontiguousarray(slots, np.int64), f.org, f.lev, self.max_level, self._gmod,
                 np.int64(self._gsh), np.int32(self._E))
            self._E += 1

    def _probe(self, slots) -> np.ndarray:
        """Probe simple leaves (missed-parts guard); returns probe points (lattice) that disagree."""
        k = self.settings.probes
        f = self.forest
        s = f.size_of(slots)
        slots = slots[s >= 2]
        if k == 0 or slots.size == 0:
            return np.zeros((0, 3), np.int64)
        ids = f.cid[slots]
        seen = self._probed.get(ids) != 0
        slots, ids = slots[~seen], ids[~seen]
        if slots.size == 0:
            return np.zeros((0, 3), np.int64)
        self._probed.put(ids, np.int8(1))
        s = f.size_of(slots)
        seed = ((ids * np.int64(0x9E3779B1)) & 0xFFFF).astype(np.float64)
        j = np.arange(1, k + 1, dtype=np.float64)
        frac = np.mod((seed[:, None, None] + j[None, :, None]) * _ALPHA[None, None, :], 1.0)
        P = f.org[slots].astype(np.int64)[:, None, :] + 1 + np.floor(frac * (s[:, None, None] - 1)).astype(np.int64)
        P = P.reshape(-1, 3)
        own = np.repeat(f.lab[slots, 0], k)
        keys = lattice.point_keys(P)
        keys, first = np.unique(keys, return_index=True)
        P, own = P[first], own[first]
        new = self.probes.get(keys) == MISSING
        lab = self.probes.get(keys)
        if new.any():
            lo, hi = self.spec.domain
            X = lattice.lattice_to_domain(P[new], lo, hi, max_level=self.max_level)
            lab[new] = self._classify_domain(X)
            self.probes.put(keys[new], lab[new])
            self.counters["probe_points"] += int(new.sum())
            self.counters["classify_batches"] += 1
            self.counters["classified_points"] += int(new.sum())
        hit = lab != own
        self.counters["probe_hits"] += int(hit.sum())
        return P[hit]

    def _unit_pass(self, us, p) -> ChangeSet | None:
        """Refine units ``us`` by one level; ``p``: their pass level (one int, or one per unit)."""
        f = self.forest
        N = self.max_level
        us = np.atleast_1d(np.asarray(us, np.int64))
        ps = np.broadcast_to(np.asarray(p, np.int64), us.shape).copy()
        slots, sp = self._leaves_of_units(us, ps)
        lev = f.lev[slots].astype(np.int64)
        kind = f.kind[slots]
        cand = (lev <= sp) & (lev < N)
        gen = slots[cand & (kind == 2)]
        binm = cand & (kind == 1)
        binary = slots[binm]
        if self.settings.curvature > 0 and binary.size:
            binary = binary[self._curved(binary)]
        focus = self._probe(slots[cand & (kind == 0)])
        targets = np.concatenate([gen, binary])
        if targets.size == 0 and len(focus) == 0:
            for u, q in zip(us.tolist(), ps.tolist()):
                self._advance(u, q)
            return None
        cs = self._refine(targets, focus, level=int(ps.min()), unit=int(us[0]) if len(us) == 1 else -2)
        for u, q in zip(us.tolist(), ps.tolist()):
            self._advance(u, q)
        self._reopen(self._touched)
        return cs

    def _reopen(self, slots):
        """Units with new surface leaves below max level are refined again ("restart refinement")."""
        f = self.forest
        slots = slots[f.lev[slots] < self.max_level]
        if slots.size == 0:
            return
        sh = self.max_level - self.settings.unit_level
        o = f.org[slots].astype(np.int64) >> sh
        uu = lattice.morton_encode(o[:, 0], o[:, 1], o[:, 2])
        lv = f.lev[slots].astype(np.int16)
        best = np.full(self.upass.shape[0], np.iinfo(np.int16).max, np.int16)
        np.minimum.at(best, uu, lv)
        hit = best < np.iinfo(np.int16).max
        reopen = hit & self.udone
        self.udone[reopen] = False
        self.upass[reopen] = best[reopen]
        keep = hit & ~reopen
        self.upass[keep] = np.minimum(self.upass[keep], best[keep])

    def _refine(self, targets, focus, *, level, unit) -> ChangeSet | None:
        f = self.forest
        N = self.max_level
        removed = []
        remesh = []
        roots = []
        targets = f.unique_slots(np.asarray(targets, np.int64))
        focus = np.asarray(focus, np.int64).reshape(-1, 3)
        while True:
            if len(focus):
                fk = f.cache.get(lattice.point_keys(focus))
                focus = focus[fk == MISSING]
                if len(focus):
                    fs = f.locate(focus)
                    fs = fs[fs >= 0]
                    self.counters["probe_subdivisions"] += len(f.unique_slots(fs))
                    targets = f.unique_slots(targets, fs)
            targets = targets[f.lev[targets] < N] if targets.size else targets
            if targets.size == 0:
                break
            self.counters["rounds"] += 1
            self._sync()
            nb = f.touching(targets, max_dlev=1)
            removed.append(f.cid[targets[self.emitted[targets]]])
            self.emitted[targets] = False
            remesh.append(nb)
            roots.append(self._patches_of_targets(targets))
            self._changed(targets)
            children = f.subdivide(targets, self._classify_lattice)
            self._sync()
            self.emitted[children] = False
            self.normal[children] = 0
            self.ntri[children] = 0
            remesh.append(children)
            targets, _ = check(f, f.unique_slots(children, nb))
        # slots are reused by child 0, so a slot set stays valid across rounds
        sl = f.unique_slots(*remesh) if remesh else np.zeros(0, np.int64)
        sl = sl[f.kind[sl] > 0]
        self._touched = sl
        self._sync()
        removed.append(f.cid[sl[self.emitted[sl]]])
        removed = np.unique(np.concatenate(removed))
        patches = np.unique(np.concatenate(roots)) if roots else np.zeros(0, np.int64)
        uid = (int(lattice.cell_ids([self.settings.unit_level], self._unit_origin(unit)[None], max_level=N)[0])
               if unit >= 0 else -2)
        if not self.emit:
            if self.settings.curvature > 0:
                self._mesh(sl[f.kind[sl] == 1], normals_only=True)
            cs = self._empty()
            self.steps += 1
            return cs
        return self._changeset(level, uid, removed, sl, patches)

    def run(self, *, until_level: int | None = None, view_dir=None, units: int | None = None, progress=None,
            on_change=None, emit: bool | None = None) -> "Refiner":
        """Step until done (or every open unit's pass reached ``until_level``). ``units``: units per
        step (default: all units of a pass at once without a view direction, 1 with one);
        ``progress(refiner)`` after each step; ``on_change(change_set)`` receives every change set.
        ``emit=False`` builds no change sets during this call (batch computation; a client then needs
        :meth:`full_changeset`)."""
        prev = self.emit
        if emit is not None:
            self.emit = bool(emit)
        lim = self.max_level if until_level is None else int(until_level)
        k = units if units is not None else (1 if view_dir is not None else self.upass.shape[0])
        try:
            while True:
                if self.initialized:
                    open_ = ~self.udone
                    if not open_.any() or self.upass[open_].min() >= lim:
                        break
                cs = self.step(view_dir, units=k)
                if on_change is not None:
                    on_change(cs)
                if progress is not None:
                    progress(self)
        finally:
            self.emit = prev
        return self

    def preview_slice(self, axis, at, res, extent=None, *, res_v=None) -> np.ndarray:
        """Cutting-plane preview (§4) from stored classifications only; see :mod:`.preview`."""
        from .preview import preview_slice

        if not self.initialized:
            raise RuntimeError("nothing classified yet: step() the refiner first")
        return preview_slice(self.forest, self.spec.domain, axis=axis, at=at, res=res, res_v=res_v, extent=extent)

    # ------------------------------------------------------------------ stats
    def stats(self) -> dict:
        f = self.forest
        live = f.live()
        levels = np.bincount(f.lev[live], minlength=self.max_level + 1)
        kinds = f.kind_counts()
        n = max(1, len(live))
        return dict(
            max_level=self.max_level, steps=self.steps, done=self.done,
            classified_points=self.counters["classified_points"], corner_points=len(f.cache),
            probe_points=self.counters["probe_points"], probe_hits=self.counters["probe_hits"],
            probe_subdivisions=self.counters["probe_subdivisions"],
            sampler_points=self.counters["sampler_points"],
            classify_batches=self.counters["classify_batches"], rounds=self.counters["rounds"],
            leaves=len(live), leaves_by_kind=kinds,
            kind_share={k: v / n for k, v in kinds.items()},
            levels={int(l): int(c) for l, c in enumerate(levels) if c},
            triangles=int(self.ntri[live].sum()) + int(sum(self.patch_ntri.values())),
            pass_level=int(self.upass[~self.udone].min()) if (~self.udone).any() else self.max_level,
            seconds=self.seconds, memory_bytes=self.nbytes,
            catalog_size=len(self.catalog) if self.catalog is not None else 0,
        )

    @property
    def nbytes(self) -> int:
        return (self.forest.nbytes + self.probes.nbytes + self.edge_cache.nbytes + self._probed.nbytes
                + self.normal.nbytes + self.emitted.nbytes + self.ntri.nbytes + self._pool.nbytes + self._nbo.nbytes
                + self._gmod.nbytes + self._rep.nbytes + self._stamp.nbytes + self._epoch.nbytes)
