"""The production session engine: octree ``Refiner`` (§3) + ``codec`` (§3.3) + the store.

Store reuse: the refiner classifies through ``Refiner._classify_domain(X)``; this engine wraps
that one method per instance so lattice points already in the store are answered from it
and only the misses reach :func:`basinviz.classify.classify`. Every new batch is committed
to the store in one transaction together with the catalog it refers to. (Proposed to the
octree engineer as a public hook ``Refiner(..., known_labels=(keys, labels))``.)

Model reuse: when a session whose refinement is done closes, the refiner's state (``.bvz``) and the
change frames of its stream are kept in the store under the refinement settings
(:meth:`RefinerEngine.model_key`). A later session with the same system and settings restores
that refiner (done, nothing to refine) and replays the frames after the tables message: the
client decodes the same stream the first session sent, and the server classifies, refines,
meshes and encodes nothing (§3: reuse every classification — here every result).

A model the triangle budget stopped (``server/budget.py``) is kept too, under the same settings plus
the budget (``model_key(budget=…)``), with the planner's state (reason, next level, growth, per-unit
triangles): a revisit with the same settings and budget replays it and shows the same "stopped"
reason, never "done". A finished model is preferred when one is kept and fits the budget. A replayed
stopped model refines on when the view turns to a part that still fits, as a live one does; its
per-cell triangle counts are then rebuilt from the replayed stream (``_recount``).
"""
from __future__ import annotations

import contextlib
import io
import json
import threading
import time

import numpy as np

from .. import lattice
from ..labels import SPECIAL_NAMES
from .budget import DEFAULT_TRIANGLES, BudgetPlanner, units_of_cells, units_of_patches
from .engine import EngineStats, StepResult
from .engines import EngineError, slice_points
from .known import KnownLabels


def build_spec(m):
    """A ``SystemSpec`` from a ``start`` message (errors → :class:`EngineError`)."""
    from ..systems import ExpressionError, SpecError, system, system_from_expressions

    try:
        if m.custom is not None:
            c = m.custom
            spec = system_from_expressions(c.equations, kind=c.kind, params=dict(c.params), name=c.name or "custom",
                                           domain=c.domain)
            if m.params:
                spec = spec.with_params(**m.params)
        else:
            spec = system(m.system or "game3d", **m.params)
        if m.domain is not None:
            spec = spec.with_domain(*m.domain)
        classifier = {k: getattr(m.settings, k) for k in ("max_iter", "check_every", "tol", "dt")
                      if getattr(m.settings, k) is not None}
        if classifier:  # the custom tab's classifier settings (docs/CLASSIFY.md)
            spec = spec.with_settings(**classifier)
    except ExpressionError as e:
        raise EngineError(str(e), field="custom.equations", line=e.line, col=e.col, name=e.name,
                          detail=e.message) from None
    except SpecError as e:
        raise EngineError(str(e)) from None
    return spec


def _refiner_class():
    try:
        from ..octree import Refiner
    except ImportError:
        from ..octree.refine import Refiner
    return Refiner


# Session schedule (§3.2), see RefinerEngine.step: once any unit is at pass SPLIT_FROM, a step takes
# 1/STEPS_PER_PASS of the open units, lowest pass first, then nearest the viewer ("leveled" order)
SPLIT_FROM = 4
STEPS_PER_PASS = 2
ORDER = "leveled"
ROOT_PASS = 3
FRACTIONS_INTERVAL = 0.25  # seconds (progress goes every 0.5 s)
PARALLEL_CLASSIFY_MIN = 16384  # classification batches at least this large use all numba threads


@contextlib.contextmanager
def numba_threads(n: int | None):
    """Run the block with ``n`` numba threads in this thread (``None``: the process default).

    A session step is many small kernel calls (meshing, patches, checks); launching a parallel
    region for each costs more than the work on a shared 2-core machine (a step waits for every
    worker thread to be scheduled), so steps run single-threaded and only large classification
    batches fan out. ``numba.set_num_threads`` is thread-local."""
    import numba

    old = numba.get_num_threads()
    numba.set_num_threads(max(1, min(int(n if n is not None else numba.config.NUMBA_NUM_THREADS),
                                     numba.config.NUMBA_NUM_THREADS)))
    try:
        yield
    finally:
        numba.set_num_threads(old)


class RefinerEngine:
    def __init__(self, spec, *, settings: dict, store=None, cancel: threading.Event | None = None, executor=None,
                 refiner=None):
        """``refiner``: continue this refiner (a reopened ``.bvz``) instead of building one."""
        from ..classify import AttractorCatalog

        self.spec = spec
        self.max_level = N = int(settings["max_level"])
        self.settings = settings
        self.cancel = cancel
        ds = store.dataset(spec.hash, spec_json=spec.to_json()) if store is not None else None
        self.known = KnownLabels(ds, max_level=N)
        catalog = None
        if ds is not None:
            cj = ds.load_catalog()
            if cj:
                try:
                    catalog = AttractorCatalog.from_json(cj)
                except Exception:
                    catalog = None
                    self.known = KnownLabels(None, max_level=N)  # labels refer to a lost catalog
        self.dataset = ds
        self._replay: list[bytes] | None = None  # frames of a kept model, sent once by prologue()
        self._frames: list[bytes] = []  # this stream's change frames, in order (kept when done)
        self._kept = -1  # number of frames of the last kept model (-1: none kept)
        self._complete = 0  # frames up to the one holding the final change set (0: not done yet)
        self._keep_lock = threading.Lock()
        self.triangles = 0
        # triangle budget (issue 15): plans each step, see server/budget.py
        self.planner = BudgetPlanner(int(settings.get("triangle_budget") or DEFAULT_TRIANGLES))
        self.unit_tri = np.zeros(1 << 9, np.float64)  # triangles per progressive unit (level-3 roots)
        self._remeshed = False  # a remesh changed smoothing / edge search after refinement decisions
        self._sent_steps = -1  # refiner steps the frames so far hold (-1: a change set is not encoded yet)
        self._interrupted = False  # a step was cancelled part-way: the refiner is not kept
        self._uncounted = False  # a replayed stopped model: per-cell counts not rebuilt yet
        self._step_lock = threading.Lock()
        restored = self._restore(executor) if ds is not None and catalog is not None and refiner is None else None
        if refiner is not None:
            self.refiner = refiner
        elif restored is not None:
            self.refiner = restored
        else:
            Refiner = _refiner_class()
            self.refiner = Refiner(spec, max_level=N, curvature=float(settings.get("curvature") or 0.0),
                                   smoothing=float(settings.get("smoothing") or 0.0),
                                   edge_search=int(settings.get("edge_search") or 0), catalog=catalog,
                                   executor=executor)
        self._orig_classify = self.refiner._classify_domain
        self.refiner._classify_domain = self._classify_domain
        self._catalog_json = ds.load_catalog() if ds is not None else None
        self.new_classified = 0
        self.ntri: dict[int, int] = {}
        self.npatch: dict[int, int] = {}
        self._stats = EngineStats(reused=self.known.loaded)
        self._fractions_at = -1e9
        self._closed = False
        from ..codec import ChangesEncoder

        self.encoder = ChangesEncoder(max_level=N)  # one stream per session generation
        if restored is not None and not restored.done:
            self._refresh_stats()  # a replayed stopped model says "stopped" from the start

    # -------------------------------------------------------------- kept models
    def model_key(self, *, budget: int | None = None) -> str:
        """The settings a kept model is stored under: refinement settings + wire and state formats;
        a model the budget stopped also under that ``budget`` (triangles)."""
        from ..codec.framing import VERSION as WIRE
        from ..octree.bvz import VERSION as BVZ

        st = self.settings
        key = {"max_level": self.max_level, "curvature": float(st.get("curvature") or 0.0),
               "smoothing": float(st.get("smoothing") or 0.0),
               "edge_search": int(st.get("edge_search") or 0), "wire": WIRE, "bvz": BVZ,
               "held": 1}  # held 1: the state records the leaves its stream holds
        if budget is not None:
            key["stopped_at_budget"] = int(budget)
        return json.dumps(key, sort_keys=True)

    def _restore(self, executor):
        """The refiner kept for these settings (its frames go to ``_replay``), or None: the finished
        one if it fits the budget, else the one this budget stopped (planner state restored)."""
        r = self._load_kept(self.model_key(), executor, done=True)
        if r is None:
            r = self._load_kept(self.model_key(budget=self.planner.budget), executor, done=False)
        return r

    def _load_kept(self, key: str, executor, *, done: bool):
        from ..octree.bvz import BVZError, load

        kept = self.dataset.load_model(key)
        if kept is None:
            return None
        state, frames, meta = kept
        if int(meta.get("triangles", 0)) > self.planner.budget:
            return None  # more than this session may draw: refine anew within the budget
        stop = meta.get("stopped")
        if not done and not (isinstance(stop, dict) and stop.get("reason") in ("budget", "view")):
            return None
        try:
            r = load(io.BytesIO(state), executor=executor)
            unit_tri = None if done else np.asarray(stop["unit_tri"], np.float64)
            if unit_tri is not None and unit_tri.shape != self.unit_tri.shape:
                return None
        except (BVZError, ValueError, KeyError, TypeError, OSError):
            return None  # a damaged row is ignored: the session refines anew and replaces it
        if r.done != done or r.spec.hash != self.spec.hash or r.max_level != self.max_level:
            return None
        self._replay = frames
        self.triangles = int(meta.get("triangles", 0))
        if not done:  # the planner as it stopped: the same reason, and the same plans for the same view
            pl = self.planner
            pl.mode, pl.reason = "stopped", str(stop["reason"])
            pl.next_level, pl.needed = int(stop["next_level"]), int(stop["needed"])
            pl.deepest, pl.growth = int(stop["deepest"]), float(stop["growth"])
            self.unit_tri[:] = unit_tri
            self._uncounted = True
        return r

    def _recount(self) -> None:
        """Per-cell and per-patch triangle counts of a replayed stopped model, from its stream (what
        the client holds), before refinement goes on from it."""
        from ..codec import ClientModel

        c = ClientModel()
        for f in self.stream_frames(0):
            c.feed(f)
        self.ntri = {cid: len(v[2]) for cid, v in c.cells.items()}
        self.npatch = {pid: len(v[0]) for pid, v in c.patches.items()}
        self.triangles = int(c.n_triangles)
        self.unit_tri[:] = 0
        if self.ntri:
            np.add.at(self.unit_tri, units_of_cells(np.fromiter(self.ntri, np.int64)),
                      np.fromiter(self.ntri.values(), np.float64))
        if self.npatch:
            np.add.at(self.unit_tri, units_of_patches(np.fromiter(self.npatch, np.int64)),
                      np.fromiter(self.npatch.values(), np.float64))
        self._uncounted = False

    def _keep_model(self) -> None:
        """Store the finished model (state + this stream's frames up to the final change set), or the
        model the budget stopped (state + every frame, when they hold every step taken), once, in a
        background thread (a level-8 ``.bvz`` takes about a second to write). Called when the
        engine closes, so the work never competes with the session's own last frames."""
        ds = self.dataset
        if self._remeshed or self._interrupted:  # other smoothing / edge search, or a step cut short
            return
        if ds is None:
            return
        r, pl = self.refiner, self.planner
        if r.done:
            n, key, meta = self._complete, self.model_key(), {"triangles": int(self.triangles)}
        elif pl.mode == "stopped" and self._sent_steps == r.steps and not self._step_lock.locked():
            n, key = len(self._frames), self.model_key(budget=pl.budget)
            meta = {"triangles": int(self.triangles),
                    "stopped": {"reason": pl.reason, "next_level": int(pl.next_level), "needed": int(pl.needed),
                                "deepest": int(pl.deepest), "growth": float(pl.growth),
                                "unit_tri": self.unit_tri.tolist()}}
        else:
            return
        if n <= 0 or n == self._kept:
            return
        self._kept = n
        frames = list(self._frames[:n])
        steps = r.steps

        def run():
            from ..octree.bvz import save

            with self._keep_lock, self._step_lock:  # saves in order; no step runs while one saves
                if len(frames) < self._kept or r.steps != steps or self._interrupted:  # overtaken / cut short
                    return
                try:
                    b = io.BytesIO()
                    save(self.refiner, b)
                    ds.save_model(key, state=b.getvalue(), frames=frames, meta=meta)
                except Exception:  # noqa: BLE001 - keeping the model is an optimisation, never an error
                    pass

        self._keeper = threading.Thread(target=run, name="keep-model", daemon=True)
        self._keeper.start()

    def wait_kept(self, timeout: float | None = None) -> bool:
        """Wait for the background save of the kept model (if one runs); False if still running."""
        t = getattr(self, "_keeper", None)
        if t is not None:
            t.join(timeout)
            return not t.is_alive()
        return True

    # -------------------------------------------------------------- classification
    def _classify_domain(self, X: np.ndarray) -> np.ndarray:
        if self._closed or (self.cancel is not None and self.cancel.is_set()):
            raise _Cancelled()
        X = np.asarray(X, np.float64)
        lo, hi = (np.asarray(v, np.float64) for v in self.spec.domain)
        F = (X - lo) / (hi - lo) * float(1 << self.max_level)
        P = np.rint(F)
        exact = np.all(np.abs(F - P) < 1e-6, axis=1) & np.all((P >= 0) & (P <= (1 << self.max_level)), axis=1)
        lab = np.empty(len(X), np.int16)
        keys = lattice.point_keys(P[exact].astype(np.int64))
        got, known = self.known.lookup(keys)
        ex_idx = np.flatnonzero(exact)
        lab[ex_idx[known]] = got[known]
        need = np.ones(len(X), bool)
        need[ex_idx[known]] = False
        if need.any():
            big = int(need.sum()) >= PARALLEL_CLASSIFY_MIN
            with numba_threads(None if big else 1):
                new = np.asarray(self._orig_classify(X[need]), np.int16)
            lab[need] = new
            self.new_classified += int(need.sum())
            # commit lattice points (not edge-search samples) with the catalog they refer to
            sel = np.zeros(len(X), bool)
            sel[ex_idx[~known]] = True
            cat = self.refiner.catalog
            cj = cat.to_json() if cat is not None else None
            if cj is not None and cj != self._catalog_json and self.known.dataset is not None:
                self.known.dataset.save_catalog(cj)
                self._catalog_json = cj
            kk = lattice.point_keys(P[sel].astype(np.int64))
            self.known.record(kk, lab[sel])
        return lab

    # --------------------------------------------------------------------- steps
    def prologue(self) -> list[bytes]:
        """The frames a new stream starts with: the tables message, then (once, for a restored
        model) the kept model's change frames."""
        from ..codec import encode_tables

        frames = [encode_tables()]
        if self._replay is not None:
            frames += self._replay
            self._frames = list(self._replay)
            self._kept = len(self._frames)
            self._complete = self._kept if self.refiner.done else 0
            self._sent_steps = self.refiner.steps
            self._replay = None
        return frames

    def step(self, view_dir=None):
        r = self.refiner
        if r.done:
            self._refresh_stats()
            return None
        # Schedule (§3.2): the first pass is one step; after it every step takes half of the open
        # units (STEPS_PER_PASS = 2), ordered by pass level, lowest first, then nearest the viewer
        # (Refiner order "leveled", each unit refined from its own pass). So the half of the model
        # facing the viewer gets each level first ("visualized with a higher level of detail than
        # its surrounding") while levels grow everywhere, and units reopened by tracking are taken
        # with the next group instead of in chains of tiny steps. Level-8 Game3D in-process, warm
        # (docs/PERFORMANCE.md, history 2026-12-13): 64–81 steps, 6.2 s CPU; lowest pass only:
        # 250–572 steps, 7.7–14.4 s; depth-first (nearest unit to completion): 654 steps, 25 s.
        # Deterministic given the view directions: the final model depends on the grouping.
        open_ = ~r.udone
        n = int(open_.sum()) if r.initialized else int(r.upass.shape[0])
        p = int(r.upass[open_].max()) if r.initialized and n else ROOT_PASS  # split once any unit is past
        units = max(1, -(-n // (STEPS_PER_PASS if p >= SPLIT_FROM else 1)))
        plan = self.planner.plan(r, unit_tri=self.unit_tri, triangles=self.triangles, view_dir=view_dir,
                                 units=units, order=ORDER)
        if plan is None:  # the triangle budget stops refinement here (server/budget.py)
            self._refresh_stats()
            return None
        with self._step_lock:
            if self._closed:
                return None
            if self._uncounted:  # a replayed stopped model refines on: count what its stream holds
                self._recount()
            try:
                with numba_threads(1):
                    cs = r.step(view_dir, units=plan.units, order=plan.order)
            except _Cancelled:
                self._interrupted = True
                return None
        self._account(cs)
        self.planner.observe(self.triangles)
        self._refresh_stats()
        return StepResult(changes=cs, level=int(cs.level), done=r.done)

    def _account(self, cs) -> None:
        """Triangle counts (total, per cell, per patch, per unit) after change set ``cs``."""
        rem = [self.ntri.pop(cid, 0) for cid in cs.removed.tolist()]
        if rem:
            self.triangles -= sum(rem)
            np.subtract.at(self.unit_tri, units_of_cells(cs.removed), rem)
        n = np.diff(cs.offsets)
        for cid, k in zip(cs.ids.tolist(), n.tolist()):
            self.ntri[cid] = k
        self.triangles += int(n.sum())
        np.add.at(self.unit_tri, units_of_cells(cs.ids), n)
        if cs.ids.size:
            self.planner.deepest = max(self.planner.deepest, int((np.asarray(cs.ids, np.int64) >> 48).max()))
        bn = np.diff(cs.boundary_offsets)
        dk = [k - self.npatch.get(pid, 0) for pid, k in zip(cs.boundary_ids.tolist(), bn.tolist())]
        for pid, k in zip(cs.boundary_ids.tolist(), bn.tolist()):
            self.npatch[pid] = k
        if dk:
            self.triangles += sum(dk)
            np.add.at(self.unit_tri, units_of_patches(cs.boundary_ids), dk)

    def remesh(self, *, smoothing: float, edge_search: int):
        """The whole model triangulated anew with other §2.3 smoothing / §2.1 edge search: the octree
        and every label stay (no point is classified again; edge search classifies only bisection
        samples it has not seen), only vertex positions change. Returns the change set that replaces
        every emitted cell (``Refiner.full_changeset``); refinement goes on with the new settings."""
        import dataclasses

        r = self.refiner
        r.settings = dataclasses.replace(r.settings, smoothing=float(smoothing), edge_search=int(edge_search))
        self.settings = {**self.settings, "smoothing": float(smoothing), "edge_search": int(edge_search)}
        self._remeshed = True
        with numba_threads(1):
            cs = r.full_changeset()
        # the change set replaces the whole model: count it from nothing (a restored kept model has
        # no per-cell counts, only its total)
        self.triangles, self.ntri, self.npatch = 0, {}, {}
        self.unit_tri[:] = 0
        self._account(cs)
        self._refresh_stats()
        return cs

    def set_budget(self, triangles: int) -> None:
        """A new triangle budget for the rest of the run (no restart)."""
        self.settings = {**self.settings, "triangle_budget": int(triangles)}
        self.planner.set_budget(int(triangles))
        self._refresh_stats()

    def stream_frames(self, start: int = 0) -> list[bytes]:
        """The codec stream sent so far from frame ``start`` on: the tables message, then every change
        frame (a kept model's replay included); a client that lost its connection resumes from here."""
        from ..codec import encode_tables

        return ([encode_tables()] + list(self._frames))[max(0, int(start)):]

    def snapshot(self):
        """The whole current model as one change set for a fresh client (nothing removed)."""
        import dataclasses

        cs = self.refiner.full_changeset()
        return dataclasses.replace(cs, removed=np.zeros(0, np.int64))

    def merge(self, changes: list):
        """Coalesce consecutive change sets: apply order removed → added → patches, per set.

        Vectorised over all sets: every removal and addition is an event (set order, removals
        before additions within a set); per cell id the last event decides whether it is added
        (its last addition's data), and a removal counts once, at the first removal not directly
        preceded by an addition of the same cell (a cell added and then removed within the
        merged span never reaches the client)."""
        from ..octree.changes import ChangeSet, gather_segments

        if len(changes) == 1:
            return changes[0]
        cat = np.concatenate
        # ---- events: removed (is_add 0) then ids (is_add 1) of each set, in order
        ev_id, ev_add, row_base, tri_base = [], [], [], []
        nrow = ntri = 0
        for cs in changes:
            ev_id.append(np.asarray(cs.removed, np.int64).ravel()); ev_add.append(np.zeros(cs.removed.size, bool))
            ev_id.append(np.asarray(cs.ids, np.int64)); ev_add.append(np.ones(cs.ids.size, bool))
            row_base.append(nrow); tri_base.append(ntri)
            nrow += cs.ids.size; ntri += cs.triangles.shape[0]
        ev_id, ev_add = cat(ev_id), cat(ev_add)
        # row of each addition event in the concatenated per-cell arrays (-1 for removals)
        ev_row = np.full(ev_id.size, -1, np.int64)
        ev_row[ev_add] = np.arange(nrow)
        order = np.argsort(ev_id, kind="stable")  # by cell id, then event order
        sid, sadd, srow = ev_id[order], ev_add[order], ev_row[order]
        same_prev = np.zeros(sid.size, bool)
        same_prev[1:] = sid[1:] == sid[:-1]
        prev_add = np.zeros(sid.size, bool)
        prev_add[1:] = same_prev[1:] & sadd[:-1]
        qual = ~sadd & ~prev_add  # removals that reach the client
        qpos = order[qual]
        qid = sid[qual]
        first_q = np.ones(qid.size, bool)
        first_q[1:] = qid[1:] != qid[:-1]  # first qualifying removal per cell
        removed = ev_id[np.sort(qpos[first_q])]
        last = np.ones(sid.size, bool)
        last[:-1] = sid[:-1] != sid[1:]
        keep = last & sadd
        ids = sid[keep]
        rows = srow[keep]  # rows of the final additions, ascending id
        # ---- per-cell arrays gathered by row
        kind = cat([np.asarray(cs.kind, np.uint8) for cs in changes])[rows]
        labels = np.ascontiguousarray(cat([np.asarray(cs.labels, np.int16).reshape(-1, 8) for cs in changes])[rows])
        starts = cat([np.asarray(cs.offsets[:-1], np.int64) + b for cs, b in zip(changes, tri_base)])[rows]
        lens = cat([np.diff(np.asarray(cs.offsets, np.int64)) for cs in changes])[rows]
        offs, tidx = gather_segments(starts, lens)
        triangles = np.ascontiguousarray(cat([np.asarray(cs.triangles, np.int32).reshape(-1, 3, 3) for cs in changes])[tidx])
        front = cat([np.asarray(cs.front, np.int16) for cs in changes])[tidx]
        back = cat([np.asarray(cs.back, np.int16) for cs in changes])[tidx]
        has_opt = cat([np.full(cs.ids.size, getattr(cs, "optional", None) is not None) for cs in changes])
        if not has_opt[rows].all():
            optional = None  # optional samples only if known for every cell
        else:
            optional = np.ascontiguousarray(cat(
                [np.asarray(cs.optional, np.int16) if getattr(cs, "optional", None) is not None
                 else np.zeros((cs.ids.size, 18), np.int16) for cs in changes])[rows])
        # ---- boundary patches: last wins, ascending id
        pid = cat([np.asarray(cs.boundary_ids, np.int64) for cs in changes])
        porder = np.argsort(pid, kind="stable")
        sp = pid[porder]
        plast = np.ones(sp.size, bool)
        plast[:-1] = sp[:-1] != sp[1:]
        pids, prow = sp[plast], porder[plast]
        bbase = np.cumsum([0] + [cs.boundary_triangles.shape[0] for cs in changes[:-1]])
        bstarts = cat([np.asarray(cs.boundary_offsets[:-1], np.int64) + b for cs, b in zip(changes, bbase)])[prow]
        blens = cat([np.diff(np.asarray(cs.boundary_offsets, np.int64)) for cs in changes])[prow]
        boffs, bidx = gather_segments(bstarts, blens)
        btris = np.ascontiguousarray(cat([np.asarray(cs.boundary_triangles, np.int32).reshape(-1, 3, 3)
                                          for cs in changes])[bidx])
        bback = cat([np.asarray(cs.boundary_back, np.int16) for cs in changes])[bidx]
        lastcs = changes[-1]
        return ChangeSet(
            step=lastcs.step, level=lastcs.level, unit=lastcs.unit, max_level=lastcs.max_level,
            removed=removed, ids=ids, kind=kind, labels=labels, offsets=offs, triangles=triangles,
            front=front, back=back, boundary_ids=pids, boundary_offsets=boffs, boundary_triangles=btris,
            boundary_back=bback, optional=optional)

    def encode(self, cs) -> list[bytes]:
        """Frames for one change set on this engine's stream (``codec.ChangesEncoder``): the
        adaptive models and caches continue from the previous message (§3.3), so every frame
        returned here must reach the client, in order — encode only what is sent right away."""
        frame = self.encoder.encode(cs)
        self._frames.append(frame)
        r = self.refiner
        if int(cs.step) >= r.steps - 1:  # the frames now hold every step taken
            self._sent_steps = r.steps
            if r.done:  # this frame holds the final change set
                self._complete = len(self._frames)
        return [frame]

    @property
    def nbytes(self) -> int:
        """Memory this engine holds that grows with its work (the session memory budget): the
        octree (``Refiner.nbytes``), the labels loaded from the store and classified since, the
        encoded frames of its stream (kept for a resume and the kept model) and the codec stream's
        state (what the client holds)."""
        from .memory import arrays_nbytes

        k = self.known
        frames = sum(len(f) for f in self._frames) + sum(len(f) for f in (self._replay or ()))
        return (int(self.refiner.nbytes) + int(k.keys.nbytes + k.labels.nbytes) + int(k.new.nbytes)
                + int(frames) + arrays_nbytes(self.encoder) + self.unit_tri.nbytes)

    def reset_stream(self) -> None:
        """Start a fresh stream (client resync: it makes a new ``Decoder``)."""
        self.encoder.reset()
        self._frames = []
        self._complete = 0
        self._sent_steps = -1

    # --------------------------------------------------------------------- state
    def stats(self) -> EngineStats:
        """Counters as of the last step (computed in the worker thread; safe to read anywhere)."""
        return self._stats

    def _refresh_stats(self) -> None:
        r = self.refiner
        s = EngineStats(reused=self._stats.reused)
        s.done = bool(r.done)
        s.level = self.max_level if r.done else (int(r.upass[~r.udone].min()) if r.initialized else 0)
        s.work = 1.0 if r.done else max(self._stats.work, self.work_done())
        s.classified = int(self.known.count)
        s.new_classified = self.new_classified
        s.triangles = int(self.triangles)
        pl = self.planner
        s.budget = pl.budget
        s.budget_mode = pl.mode if not r.done else "full"
        s.stopped = pl.reason if pl.mode == "stopped" and not r.done else ""
        s.next_level, s.needed = (pl.next_level, pl.needed) if s.stopped else (0, 0)
        s.deepest = int(pl.deepest)
        s.projected = int(self.triangles) if r.done else pl.projected(r, unit_tri=self.unit_tri,
                                                                      triangles=self.triangles)
        # the legend's volume fractions scan every leaf: at most every FRACTIONS_INTERVAL seconds
        now = time.monotonic()
        if s.done or now - self._fractions_at >= FRACTIONS_INTERVAL or not self._stats.fractions:
            s.fractions = self.fractions()
            self._fractions_at = now
        else:
            s.fractions = self._stats.fractions
        self._stats = s  # replaced atomically

    def work_done(self) -> float:
        """Estimated share of the refinement done (§3.2 progressive units): pass ``p`` of a unit costs
        about 4× pass ``p - 1`` (a surface has 4× the cells one level finer), so a unit at pass ``p``
        (levels below ``p`` complete) has done ``(4^(p - s) - 1) / (4^(N - s) - 1)`` of its work, ``s``
        the start level; averaged over the units. Units reopened by surface tracking count again."""
        r = self.refiner
        if not r.initialized:
            return 0.0
        st, N = r.settings.start_level, self.max_level
        if N <= st:
            return 1.0 if r.done else 0.0
        p = np.where(r.udone, N, np.clip(r.upass, st, N)).astype(np.float64)
        return float(np.mean((4.0 ** (p - st) - 1.0) / (4.0 ** (N - st) - 1.0)))

    def fractions(self) -> dict:
        """Volume fraction per label: each leaf's corners share its volume (§6 legend)."""
        if not self.refiner.initialized:
            return {}
        return self.refiner.forest.label_volumes()

    def catalog(self) -> list[dict]:
        cat = self.refiner.catalog
        out = []
        if cat is not None:
            for a in cat.attractors if hasattr(cat, "attractors") else [cat[i] for i in range(len(cat))]:
                out.append(dict(id=int(a.id), kind=a.kind, period=int(a.period),
                                points=np.round(np.asarray(a.points)[:64], 6).tolist(), color=a.color,
                                description=a.describe()))
        return out

    def describe(self) -> dict:
        from .app import describe_spec

        d = describe_spec(self.spec)
        return {"system": self.spec.name, "kind": self.spec.kind, "params": self.spec.param_values,
                "param_info": d["params"], "domain": d["domain"], "variables": list(self.spec.variables),
                "hash": self.spec.hash, "max_level": self.max_level, "engine": "octree",
                "special": {str(k): v for k, v in SPECIAL_NAMES.items()}}

    def domain(self):
        return [list(self.spec.domain[0]), list(self.spec.domain[1])]

    def preview_slice(self, axis: int, at: float, res: int) -> np.ndarray:
        """§4 preview from stored classifications only: nearest corner of the leaf containing each pixel."""
        r = self.refiner
        if not r.initialized:
            return np.full((res, res), -2, np.int16)
        if hasattr(r, "preview_slice"):  # the octree stage's preview (§4), sampled at pixel centres
            lo, hi = (np.asarray(v, np.float64) for v in self.spec.domain)
            ua, va = [k for k in range(3) if k != axis]
            du, dv = (hi[ua] - lo[ua]) / res, (hi[va] - lo[va]) / res
            ext = (lo[ua] + du / 2, hi[ua] - du / 2, lo[va] + dv / 2, hi[va] - dv / 2)
            at_d = float(lo[axis] + at * (hi[axis] - lo[axis]))
            return np.asarray(r.preview_slice(axis, at_d, res, ext), np.int16)
        N = self.max_level
        lo, hi = self.spec.domain
        pts = slice_points((0, 0, 0), (1, 1, 1), axis, at, res, 0, res) * float(1 << N)
        p = np.clip(np.floor(pts), 0, (1 << N) - 1).astype(np.int64)
        f = r.forest
        slots = f.locate(p)
        lab = f.labels_of(slots)
        size = f.size_of(slots).astype(np.float64)
        off = np.rint((pts - f.org[slots]) / size[:, None]).astype(np.int64).clip(0, 1)
        corner = off[:, 0] + 2 * off[:, 1] + 4 * off[:, 2]
        return lab[np.arange(len(slots)), corner].reshape(res, res).astype(np.int16)

    def full_slice_rows(self, axis, at, res, r0, r1) -> np.ndarray:
        from ..classify import classify

        pts = slice_points(*self.spec.domain, axis, at, res, r0, r1)
        c = classify(self.spec, pts, catalog=self.refiner.catalog)
        return np.asarray(c.labels, np.int16).reshape(r1 - r0, res)

    def orbit(self, point, steps):
        from ..classify import classify
        from ..systems import compile_rhs

        rhs = compile_rhs(self.spec)
        p = self.spec.param_array()
        x = np.asarray(point, np.float64).copy()
        out = [x.copy()]
        if self.spec.kind == "map":
            for _ in range(steps):
                x = np.array(rhs(x[0], x[1], x[2], p), np.float64)
                if not np.all(np.isfinite(x)) or np.abs(x).max() > 1e6:
                    break
                out.append(x.copy())
        elif self.spec.kind == "flow":
            dt = self.spec.settings.dt
            sub = self.spec.settings.sample_steps
            f = lambda v: np.array(rhs(v[0], v[1], v[2], p), np.float64)  # noqa: E731
            for _ in range(steps):
                for _ in range(sub):
                    k1 = f(x); k2 = f(x + dt / 2 * k1); k3 = f(x + dt / 2 * k2); k4 = f(x + dt * k3)
                    x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
                if not np.all(np.isfinite(x)) or np.abs(x).max() > 1e6:
                    break
                out.append(x.copy())
        label = int(classify(self.spec, np.asarray(point, np.float64)[None], catalog=self.refiner.catalog).labels[0])
        return np.array(out), label

    def mesh(self):
        from ..mesh import Mesh

        m = self.refiner.current_model()
        tris, front, back, kind = m.soup()
        N = self.max_level
        fine = tris.reshape(-1, 3).astype(np.int64)
        uniq, inv = np.unique(fine, axis=0, return_inverse=True)
        lo, hi = self.spec.domain
        verts = lattice.lattice_to_domain(uniq / float(lattice.FINE), lo, hi, max_level=N).astype(np.float32)
        return Mesh(vertices=verts, fine=uniq, faces=inv.reshape(-1, 3).astype(np.int32), front=front, back=back,
                    kind=kind)

    def export(self, fmt: str) -> bytes:
        import os
        import tempfile

        m = self.mesh()
        try:
            from ..mesh import export_mesh
            from ..mesh import export as _check  # noqa: F401  (the mesh stage's exporter)
        except ImportError:  # mesh exporter not available: plain trimesh, no per-label primitives
            import trimesh

            return trimesh.Trimesh(m.vertices, m.faces, process=False).export(file_type=fmt)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, f"model.{fmt}")
            export_mesh(m, path, catalog=self.refiner.catalog)
            with open(path, "rb") as fh:
                return fh.read()

    def close(self) -> None:
        self._keep_model()
        self._closed = True
        if self.cancel is not None:
            self.cancel.set()


class _Cancelled(Exception):
    pass
