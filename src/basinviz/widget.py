"""The notebook widget (anywidget): the web client's viewer inline, refined by a thread in the kernel (§3.2, §5).

``basinviz.show(spec_or_bvz, max_level=…, curvature=…)`` returns a :class:`BasinWidget`. A thread runs the
production engine (``server.refiner_engine.RefinerEngine``: octree refiner + codec) in this kernel — no server
process, no port — and sends what a web session sends over the widget's comm: the JSON messages as custom
messages, each binary change frame as a buffer. The page's part (``web/src/widget_page.js``, bundled to
``web/static/widget_bundle.js``) mounts the same ``Viewer`` as the web app and the one-file figure, decoding
on the page's thread. Each new view asks for the whole model (``view_ready``) and gets a fresh stream.

View state traitlets (set from Python, or by the user in the view): ``camera`` ``[px, py, pz, tx, ty, tz]``,
``visible`` (shown labels), ``slice`` ``{axis, at, on, clip}``; read-only progress: ``level``,
``triangles``, ``done``, ``stopped`` (why refinement ended short of done: ``'budget'`` / ``'view'`` — the
triangle budget, ``server/budget.py`` — or ``'user'`` after :meth:`BasinWidget.stop`; ``''`` otherwise),
``work`` (share of the refinement done), ``drawn`` (triangles the view draws). The view shows them as a
progress line under its top bar. As in the web app (``server/session.py``), a model the triangle budget
stopped refines on when the view turns — the view's camera moves, or ``camera`` set from Python — in the
budget's view order (the half facing the viewer, nearest first), within the budget. ``widget.model`` is the current model
(``octree.changes.Model``), ``widget.fractions`` the volume fraction per label, ``widget.full_slice(axis, at,
res)`` the exact cutting plane (also the view's "Compute full slice"). Orbits of clicked points are answered.
"""
from __future__ import annotations

import base64
import threading
import time
from pathlib import Path

import anywidget
import numpy as np
import traitlets

STATIC = Path(__file__).resolve().parent / "web" / "static"


class BasinWidget(anywidget.AnyWidget):
    """The 3D basins of one system, refined progressively in this kernel (see the module docstring)."""

    _esm = STATIC / "widget_bundle.js"
    _viewer_css = traitlets.Unicode("").tag(sync=True)
    height = traitlets.Int(600).tag(sync=True)
    camera = traitlets.List(traitlets.Float(), default_value=[]).tag(sync=True)
    visible = traitlets.List(traitlets.Int(), default_value=[]).tag(sync=True)
    slice = traitlets.Dict(default_value={}).tag(sync=True)
    level = traitlets.Int(0).tag(sync=True)
    max_level = traitlets.Int(0).tag(sync=True)
    triangles = traitlets.Int(0).tag(sync=True)
    done = traitlets.Bool(False).tag(sync=True)
    stopped = traitlets.Unicode("").tag(sync=True)
    work = traitlets.Float(0.0).tag(sync=True)
    drawn = traitlets.Int(0).tag(sync=True)
    error = traitlets.Unicode("").tag(sync=True)

    def __init__(self, engine, *, height: int = 600):
        css = (STATIC / "basinviz.css").read_text(encoding="utf-8") if (STATIC / "basinviz.css").exists() else ""
        super().__init__(_viewer_css=css, height=int(height), max_level=int(engine.max_level))
        self._engine = engine
        self._lock = threading.Lock()       # the engine: the refining thread, previews, picks, model reads
        self._send_lock = threading.Lock()  # one stream: a resync never interleaves with a step's frames
        self._view_dir = None  # where the viewer looks (unit vector; None: no view yet)
        self._turn = threading.Condition()  # guards the view direction and the budget stop's; wakes a stopped run
        self._stop_view = None  # the view direction the triangle budget stopped refinement for
        self._budget_idle = False  # stopped by the budget, waiting for the view to turn
        self._resync = threading.Event()
        self._stop = threading.Event()
        self._finished = threading.Event()  # the refining thread is not refining: done, stopped or failed
        self._catalog_sent = None
        self._slice_lock = threading.Lock()
        self._slice_gen = 0  # full-slice requests: a newer one stops an older one
        self.on_msg(self._on_msg)
        self._thread = threading.Thread(target=self._run, name="basinviz-widget", daemon=True)
        self._thread.start()

    # ------------------------------------------------------------------ Python face
    @property
    def model(self):
        """The current model (``octree.changes.Model``, re-triangulated from the octree)."""
        with self._lock:
            return self._engine.refiner.current_model()

    @property
    def fractions(self) -> dict:
        """Volume fraction per label (labels as ints; the legend's numbers)."""
        with self._lock:
            return {int(k): float(v) for k, v in self._engine.fractions().items()}

    @property
    def catalog(self):
        """The attractor catalog (``classify.AttractorCatalog``)."""
        return self._engine.refiner.catalog

    def wait(self, timeout: float | None = None) -> bool:
        """Block until the refinement is done, stopped (``stopped``) or failed; returns whether it ended in
        time. A model the triangle budget stopped refines on when the view turns: ``wait()`` after setting
        ``camera`` waits for that."""
        return self._finished.wait(timeout)

    def stop(self) -> None:
        """Stop refining (the model so far stays); a budget-stopped model no longer refines on a turn."""
        self._stop.set()
        with self._turn:
            self._turn.notify_all()

    def close(self) -> None:
        """Close the widget and end its refining thread."""
        self.stop()
        super().close()

    @traitlets.observe("camera")
    def _on_camera(self, change) -> None:
        c = change["new"]
        if len(c) == 6:
            self._set_view(np.asarray(c[3:], np.float64) - np.asarray(c[:3], np.float64))

    def _set_view(self, d) -> None:
        """The viewer looks along ``d``: later steps are ordered for it (§3.2); a model the triangle budget
        stopped for another direction tries to refine on for this one (``server/session.py`` does the same)."""
        d = np.asarray(d, np.float64)
        n = float(np.linalg.norm(d))
        if d.shape != (3,) or not np.isfinite(d).all() or n == 0.0:
            return
        with self._turn:
            self._view_dir = d / n
            if self._budget_idle and not self._stop.is_set() and not self._same_view(self._stop_view, self._view_dir):
                self._finished.clear()  # (before wait() can be called on it)
                self._turn.notify_all()

    @staticmethod
    def _same_view(a, b) -> bool:
        return a is not None and b is not None and np.array_equal(a, b)

    # ------------------------------------------------------------------ comm
    def _send_json(self, msg: dict) -> None:
        self.send({"kind": "json", "msg": msg})

    def _send_frames(self, frames) -> None:
        for f in frames:
            self.send({"kind": "frame"}, buffers=[bytes(f)])

    def _on_msg(self, _widget, content, buffers) -> None:
        t = content.get("type") if isinstance(content, dict) else None
        try:
            if t in ("view_ready", "resync"):
                self._resync.set()
                with self._turn:
                    idle = self._budget_idle
                    self._turn.notify_all()  # a budget-stopped thread sends it
                if not idle and (self._finished.is_set() or not self._thread.is_alive()):
                    self._do_resync()
            elif t == "view":
                d = content.get("dir")
                if isinstance(d, list) and len(d) == 3 and all(isinstance(v, (int, float)) for v in d):
                    self._set_view(d)
            elif t == "slice_preview":
                self._preview(int(content["axis"]), float(content["at"]), int(content["res"]))
            elif t == "slice_full":
                self.full_slice(int(content["axis"]), float(content["at"]), int(content["res"]), wait=False)
            elif t == "pick":
                self._pick(content["point"], int(content.get("steps", 600)))
        except (KeyError, TypeError, ValueError) as e:
            self._send_json({"type": "error", "message": f"bad {t!r} request from the view: {e}"})

    def _preview(self, axis: int, at: float, res: int) -> None:
        if axis not in (0, 1, 2) or not 0.0 <= at <= 1.0 or not 2 <= res <= 1024:
            raise ValueError(f"axis {axis}, at {at}, res {res} out of range")
        with self._lock:
            labels = self._engine.preview_slice(axis, at, res)
        lo, hi = self._engine.domain()
        self._send_json({"type": "slice", "axis": axis, "at": at, "res": res, "preview": True,
                         "domain": [list(lo), list(hi)],
                         "labels": base64.b64encode(np.ascontiguousarray(labels, "<i2").tobytes()).decode()})

    def full_slice(self, axis: int, at: float, res: int = 256, *, wait: bool = True):
        """The exact ``res × res`` cutting plane (§4: every pixel classified, the catalog shared with the
        refiner) at ``at`` (fraction of the domain) along ``axis``, streamed to the view in strips of rows as
        the web app's; the view's "Compute full slice" asks for it. Returns the labels (``wait``) or the
        thread computing them; a newer request stops an older one at its next strip."""
        if axis not in (0, 1, 2) or not 0.0 <= at <= 1.0 or not 2 <= res <= 1024:
            raise ValueError(f"axis {axis}, at {at}, res {res} out of range")
        with self._slice_lock:
            self._slice_gen += 1
            gen = self._slice_gen
        out = np.full((res, res), -2, np.int16)
        lo, hi = self._engine.domain()

        def run():
            try:
                strips()
            except Exception as e:  # noqa: BLE001 - reported in the view; the model is untouched
                self._send_json({"type": "error", "message": f"full slice failed: {type(e).__name__}: {e}"})
                if wait:
                    raise

        def strips():
            bounds = np.linspace(0, res, 9).astype(int)
            for i, (r0, r1) in enumerate(zip(bounds[:-1], bounds[1:])):
                if gen != self._slice_gen:
                    return
                with self._lock:  # the catalog is shared with the refiner's classifications
                    out[r0:r1] = self._engine.full_slice_rows(axis, at, res, int(r0), int(r1))
                self._send_json({"type": "slice", "axis": axis, "at": at, "res": res, "preview": False,
                                 "rows": [int(r0), int(r1)], "complete": i == 7, "domain": [list(lo), list(hi)],
                                 "labels": base64.b64encode(np.ascontiguousarray(out, "<i2").tobytes()).decode()})

        if wait:
            run()
            return out
        th = threading.Thread(target=run, name="basinviz-full-slice", daemon=True)
        th.start()
        return th

    def _pick(self, point, steps: int) -> None:
        p = np.asarray(point, np.float64)
        if p.shape != (3,) or not np.isfinite(p).all():
            raise ValueError("point must be 3 finite numbers")
        with self._lock:
            pts, label = self._engine.orbit(p, min(max(steps, 1), 5000))
        self._send_json({"type": "orbit", "start": p.tolist(), "points": np.round(pts, 6).tolist(), "label": int(label)})

    # ------------------------------------------------------------------ the refining thread
    def _messages_for_new_view(self) -> list[dict]:
        from . import palette

        eng = self._engine
        return [{"type": "hello", "palette": palette.palette_json()},
                {"type": "started", "generation": 1, **eng.describe()}]

    def _do_resync(self) -> None:
        """A fresh stream for every view: started, catalog, the tables and the whole model, progress."""
        with self._send_lock:
            self._resync.clear()
            eng = self._engine
            for m in self._messages_for_new_view():
                self._send_json(m)
            with self._lock:
                cs = eng.snapshot()
                eng.reset_stream()
                frames = eng.prologue() + eng.encode(cs)
                cat = eng.catalog()
            self._send_json({"type": "catalog", "attractors": cat})
            self._catalog_sent = len(cat)
            self._send_frames(frames)
            if not eng.triangles:  # a reopened .bvz: the engine counted no steps
                eng.triangles = int(cs.triangles.shape[0] + cs.boundary_triangles.shape[0])
            self._progress()

    def _progress(self) -> None:
        eng = self._engine
        s = eng.stats()
        stopped = s.stopped or ("user" if self._stop.is_set() and not s.done else "")
        self.level, self.triangles, self.done = int(s.level), int(eng.triangles), bool(s.done)
        self.stopped, self.work = stopped, float(s.work)
        self._send_json({"type": "progress", "generation": 1, "level": s.level, "max_level": eng.max_level,
                         "classified": s.classified, "triangles": int(eng.triangles), "done": bool(s.done),
                         "work": s.work, "stopped": stopped, "budget": s.budget, "next_level": s.next_level,
                         "fractions": {str(k): float(v) for k, v in s.fractions.items()}})

    def _await_turn(self, view) -> bool:
        """Stopped by the triangle budget for the view ``view``: wait until the viewer looks another way (or a
        view asks for the stream); False when refinement is to end (``stop()``)."""
        with self._turn:
            self._stop_view = None if view is None else view.copy()
            self._budget_idle = True
            if self._same_view(self._stop_view, self._view_dir) or self._view_dir is None:
                self._finished.set()
            try:
                while True:
                    if self._stop.is_set():
                        return False
                    if self._resync.is_set():
                        self._turn.release()
                        try:
                            self._do_resync()
                        finally:
                            self._turn.acquire()
                        continue
                    if self._view_dir is not None and not self._same_view(self._stop_view, self._view_dir):
                        self._finished.clear()
                        return True
                    self._turn.wait()
            finally:
                self._budget_idle = False

    def _run(self) -> None:
        eng = self._engine
        try:
            while not self._stop.is_set():
                if self._resync.is_set():
                    self._do_resync()
                with self._turn:
                    view = self._view_dir
                with self._lock:
                    res = eng.step(view)
                if res is None:
                    if eng.refiner.done or not eng.stats().stopped:
                        break  # done (or the engine was closed)
                    with self._send_lock:
                        self._progress()  # how it stopped, for this view
                    if not self._await_turn(view):
                        break
                    continue
                with self._send_lock:
                    if self._resync.is_set():
                        continue  # the next resync sends the model, this step included
                    with self._lock:
                        frames = eng.encode(res.changes)
                        cat = eng.catalog()
                    if len(cat) != self._catalog_sent:
                        self._send_json({"type": "catalog", "attractors": cat})
                        self._catalog_sent = len(cat)
                    self._send_frames(frames)
                    self._progress()
                time.sleep(0)
            with self._send_lock:
                if eng.refiner.done:  # (a stopped engine is not stepped again: its step would never be sent)
                    with self._lock:
                        eng.step(None)  # refreshes the stats of a finished engine
                self._progress()
        except Exception as e:  # noqa: BLE001 - reported in the view and on the widget; the model so far stays
            self.error = f"refinement failed: {type(e).__name__}: {e}"
            self._send_json({"type": "error", "message": self.error})
        finally:
            self._finished.set()
            if self._resync.is_set():
                self._do_resync()


def show(spec_or_bvz, *, max_level: int = 7, curvature: float = 20.0, smoothing: float = 0.0, edge_search: int = 0,
         triangle_budget: int | None = None, height: int = 600, **params) -> BasinWidget:
    """The basins of a system (a built-in name, a ``SystemSpec``) or of a saved ``.bvz``, inline in a notebook,
    refined progressively to ``max_level`` by a thread in this kernel. ``params`` set a built-in's parameters.
    ``triangle_budget``: refinement stops (``widget.stopped == 'budget'``) before the model would exceed it
    (default ``server.budget.DEFAULT_TRIANGLES``, as in the web app)."""
    from .server.refiner_engine import RefinerEngine
    from .systems import SystemSpec, system

    refiner = None
    if isinstance(spec_or_bvz, (str, Path)) and str(spec_or_bvz).endswith(".bvz"):
        from .octree import bvz

        refiner = bvz.load(spec_or_bvz)
        spec = refiner.spec
        st = refiner.settings.to_dict()
        settings = {"max_level": refiner.max_level, "curvature": st["curvature"], "smoothing": st["smoothing"],
                    "edge_search": st["edge_search"]}
    else:
        if isinstance(spec_or_bvz, SystemSpec):
            spec = spec_or_bvz.with_params(**params) if params else spec_or_bvz
        elif isinstance(spec_or_bvz, str):
            spec = system(spec_or_bvz, **params)
        else:
            raise TypeError(f"show() takes a system name, a SystemSpec or a .bvz path, got {type(spec_or_bvz).__name__}")
        if not 3 <= int(max_level) <= 12:
            raise ValueError(f"max_level must be in 3..12 for the widget, got {max_level}")
        settings = {"max_level": int(max_level), "curvature": float(curvature), "smoothing": float(smoothing),
                    "edge_search": int(edge_search)}
    if triangle_budget is not None:
        if not int(triangle_budget) >= 1:
            raise ValueError(f"triangle_budget must be a positive number of triangles, got {triangle_budget}")
        settings["triangle_budget"] = int(triangle_budget)
    return BasinWidget(RefinerEngine(spec, settings=settings, store=None, refiner=refiner), height=height)
