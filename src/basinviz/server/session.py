"""One session per WebSocket: refinement off the event loop, coalesced sends (§3.2, §5).

Three coroutines per session:

* the *receiver* validates control messages and applies them (an invalid one gets an
  ``error`` frame; the session goes on);
* the *worker* asks the engine for one step at a time in a thread executor (numba releases
  the GIL), always with the latest view direction (selective refinement: a step is a group of
  progressive units, nearest the viewer first; see ``RefinerEngine.step``);
* the *sender* takes every change set produced since its last send, merges them into one
  (backpressure: a slow client gets fewer, larger updates instead of an unbounded queue),
  encodes and sends them. Geometry frames are one ``codec.ChangesEncoder`` stream per
  generation (models and caches continue across frames, §3.3): a change set is encoded only
  right before it is sent, every encoded frame is sent in order, and a ``resync`` resets the
  stream before the snapshot (the client makes a new ``Decoder`` on ``reset``/``started``).

Closing the socket cancels the coroutines and sets the engine's cancel flag; at most the
step in flight finishes (a level-8 Game3D step takes at most ≈ 0.5 s; the engine also aborts
at its next classification batch).

Hardening (issue 14, docs/SECURITY.md): the receiver only reads and validates; a handler task
applies messages, picks and full slices run as cancellable jobs, so a client that leaves frees its
slot at once. Each session has its own threads; a start prepares its system (``prepare.py``) under
the session's cancel event. Sessions that never start close after ``Limits.start_timeout``;
refinement pauses while a send is blocked (the client does not read) or, for a client that
acknowledges what it applied, while its window of unacknowledged frames is full (``flow.py``);
a client that does neither for ``Limits.stall_seconds`` is disconnected; refinement stops with an
error beyond ``Limits.session_memory_mb``. Those bounds, and the resume after a drop, are
``session_guards.SessionGuards`` (a mixin of ``Session``); this module holds the protocol loop.
"""
from __future__ import annotations

import asyncio
import logging
import secrets
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from starlette.websockets import WebSocket, WebSocketDisconnect

from .. import palette
from . import protocol as P
from .budget import DEFAULT_TRIANGLES, eta_seconds
from .engines import EngineError, make_engine, full_slice
from .flow import AckWindow
from .jsonsafe import dumps
from .limits import LimitError, Limits
from .memory import trim
from .picks import PickCancelled, orbit_chunks
from .prepare import prepare_system
from .session_guards import SessionGuards

GEOM_AGE_FRACTION = 0.5  # geometry frame interval = this × session age …
GEOM_MAX_INTERVAL = 5.0  # … capped (seconds); progress JSON still goes every 0.5 s


def geom_interval(age: float) -> float:
    """Seconds between geometry frames ``age`` seconds into a generation (see ``_send_once``).

    Frames at geometrically growing ages: level-8 Game3D, stream encoder, same change sets, codec
    v1 (docs/PERFORMANCE.md, history 2026-12-13): min(2, age/10) → 14 frames, 1.46 B/final
    triangle; min(5, age/2) → 6 frames, 1.04–1.12; the final model's snapshot alone 0.69."""
    return min(GEOM_MAX_INTERVAL, max(0.1, age * GEOM_AGE_FRACTION))


QUEUE_MAX = 64  # control messages waiting to be handled (more: rejected with an error)
PART_INTERVAL = 0.25  # seconds between streamed orbit parts
HEARTBEAT = 1.0  # seconds between progress messages while one step runs
KEEP_WAIT = 60.0  # seconds a closed session waits for its kept model's save before a first trim (closing until it ends)

log = logging.getLogger("basinviz.server")


DEFAULTS = dict(max_level=8, curvature=20.0, smoothing=0.0, edge_search=0, max_iter=None,
                triangle_budget=DEFAULT_TRIANGLES)
#: settings a running session applies in place (no restart, no point classified again): the triangle
#: budget (plans the next steps) and the surface's vertex positions (smoothing, edge search: a remesh)
IN_PLACE = frozenset({"triangle_budget", "smoothing", "edge_search"})


class Session(SessionGuards):
    """One WebSocket session: its protocol loop (receiver, handler, worker, sender, jobs); flow control,
    timeouts, resume and memory budget are :class:`~basinviz.server.session_guards.SessionGuards`."""

    def __init__(self, ws: WebSocket, *, store, limits: Limits, registry: dict, executor=None,
                 peer: str | None = None, on_closed=None):
        self.ws = ws
        self.peer = peer  # client address (per-client session limit)
        # own threads: one for engine work (steps, picks, slices: serialised by engine_lock anyway),
        # one for encoding; a slow or stuck session never takes threads from the others
        self.pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="basinviz-session")
        self.on_closed = on_closed  # called (in a thread) once the session's threads are idle
        self.store = store
        self.limits = limits
        self.registry = registry
        self.executor = executor  # lazily connected Dask executor (or None: local threads)
        self.id = secrets.token_urlsafe(9)
        self.resume_key = secrets.token_urlsafe(18)  # proves a reconnecting client is this session's
        self._attached = asyncio.Event()  # a client is connected (cleared while detached after a drop)
        self._attached.set()
        self._grace: asyncio.Task | None = None  # closes a detached session not resumed in time
        self._tasks: list[asyncio.Task] = []
        self._stream = 0  # codec stream number (one per 'started' / 'reset'), sent with both
        self._started_json: dict | None = None  # the last 'started' message (sent again on a resume)
        self.drops = 0  # connections lost and resumed (health, tests)
        self.engine = None
        self.engine_lock = threading.Lock()
        self.generation = 0
        self.settings = dict(DEFAULTS, max_level=min(DEFAULTS["max_level"], limits.max_level))
        self.start_msg: P.Start | None = None
        self.view_dir: np.ndarray | None = None
        self.paused = False
        self.closed = False
        self.cancel = threading.Event()
        self.pending: list = []
        self._wake = asyncio.Event()
        self._send_evt = asyncio.Event()
        self._out_lock = asyncio.Lock()
        # geometry frames continue one codec stream (engine.encode): encoding and sending them,
        # resyncs (stream reset) and generation switches are serialised by this lock, so every
        # encoded frame is sent, in encoding order, and none is encoded before it can be sent
        self._geom_lock = asyncio.Lock()
        self.bytes_sent = 0
        self.frames_sent = 0
        self._last_geom = None  # time of the last geometry frame of this generation
        self.coalesced = 0  # change sets merged into others because the client was slower
        self.steps = 0
        self.started_at = time.monotonic()
        self.last_slice: tuple[dict, np.ndarray] | None = None
        self._catalog_sent = None
        self._active = 0  # thread jobs of this session running now (``busy``)
        self._active_lock = threading.Lock()
        self._seq = 0  # step sequence number (under engine_lock)
        self._queue: asyncio.Queue = asyncio.Queue(QUEUE_MAX)
        self._jobs: set[asyncio.Task] = set()  # running picks / full slices (cancelled by start, close)
        self._job_cancel = threading.Event()  # set to stop the running pick
        self._sending_since: float | None = None  # a send to the client is in progress since
        self.start_requested = False
        self._start_cancel = threading.Event()  # of the start being prepared
        self.memory_error = False
        self._snap_seq = 0  # pending change sets up to this number are contained in the last snapshot
        self._stop_view = None  # the view direction the budget stopped refinement for
        self._encoding = False  # the sender holds a batch it merges / encodes (not sent yet)
        # flow control (flow.py): frames of the current stream sent and not yet acknowledged
        self.window = AckWindow(frames=limits.ack_window_frames, nbytes=int(limits.ack_window_mb * 2 ** 20))
        self._ack_evt = asyncio.Event()  # set by every ack that moves the window
        self.stall_error: str | None = None  # why the session was ended for not reading / acknowledging
        self._hangup: asyncio.Task | None = None

    # ------------------------------------------------------------------ sending
    async def send_json(self, obj: dict) -> None:
        text = dumps(obj)  # always valid JSON: non-finite numbers become null
        async with self._out_lock:
            ws = self.ws
            if ws is None:  # detached: progress and state are sent afresh on a resume
                return
            self._sending_since = time.monotonic()
            try:
                await ws.send_text(text)
            except Exception:  # noqa: BLE001 - the connection dropped: the receiver sees it and detaches
                pass
            finally:
                self._sending_since = None

    async def error(self, message: str, **extra) -> None:
        await self.send_json({"type": "error", "message": message, **extra})

    async def _send_frames(self, frames: list[bytes]) -> None:
        """Send geometry frames (callers hold ``_geom_lock``). A frame that cannot go because the
        connection dropped stays in the engine's stream (``stream_frames``): a resume sends it."""
        async with self._out_lock:
            for f in frames:
                ws = self.ws
                if ws is None:
                    return
                self._sending_since = time.monotonic()
                self.window.sent(len(f))  # before the send: the client may ack it before the send returns
                try:
                    await ws.send_bytes(f)
                except Exception:  # noqa: BLE001 - dropped: the receiver detaches the session
                    return
                finally:
                    self._sending_since = None
                self.bytes_sent += len(f)
                self.frames_sent += 1

    @property
    def busy(self) -> bool:
        """Some work of this session runs in one of its threads (observable by tests, /api/health)."""
        return self._active > 0

    async def _in_thread(self, fn, *args):
        """``fn(*args)`` in this session's threads; counted in ``busy`` while it runs."""
        def job():
            with self._active_lock:
                self._active += 1
            try:
                return fn(*args)
            finally:
                with self._active_lock:
                    self._active -= 1
        return await asyncio.get_running_loop().run_in_executor(self.pool, job)

    @property
    def _unsent(self) -> bool:
        """Change sets not yet sent: pending, or being merged / encoded by the sender."""
        return bool(self.pending) or self._encoding

    def progress(self) -> dict:
        eng = self.engine
        if eng is None:
            return {"type": "progress", "level": 0, "classified": 0, "triangles": 0, "bytes": self.bytes_sent,
                    "done": False, "paused": self.paused}
        s = eng.stats()
        dt = max(time.monotonic() - self.started_at, 1e-6)
        live = max(s.new_classified, int(getattr(eng, "new_classified", 0) or 0))  # also within a step
        return {
            "type": "progress", "generation": self.generation, "level": s.level, "max_level": eng.max_level,
            "classified": s.classified, "new_classified": live, "reused": s.reused,
            "triangles": s.triangles, "bytes": self.bytes_sent, "rate": live / dt,
            "work": s.work, "steps": self.steps, "coalesced": self.coalesced, "done": bool(s.done and not self._unsent), "paused": self.paused,
            "fractions": {str(k): v for k, v in s.fractions.items()},
            "seconds": dt,
            # triangle budget and time estimate (server/budget.py)
            "budget": s.budget, "budget_mode": s.budget_mode, "stopped": s.stopped if not self._unsent else "",
            "projected": s.projected, "next_level": s.next_level, "needed": s.needed,
            "deepest": s.deepest, "window_full": self.window.full, "unacked": self.window.in_flight_frames,
            "eta": eta_seconds(elapsed=dt, triangles=s.triangles, target=min(s.projected, s.budget or s.projected),
                               done=s.done or bool(s.stopped)),
        }

    async def _send_catalog_if_changed(self) -> None:
        cat = self.engine.catalog()
        if cat != self._catalog_sent:
            self._catalog_sent = cat
            await self.send_json({"type": "catalog", "generation": self.generation, "attractors": cat})

    # ----------------------------------------------------------------- lifecycle
    def _hello(self, **extra) -> dict:
        return {"type": "hello", "session": self.id, "resume_key": self.resume_key, "limits": self.limits.__dict__,
                "defaults": self.settings, "palette": palette.palette_json(), **extra}

    async def run(self) -> None:
        await self.ws.accept()
        self.registry[self.id] = self
        self._tasks = [asyncio.create_task(self._worker()), asyncio.create_task(self._sender()),
                       asyncio.create_task(self._handler()), asyncio.create_task(self._watchdog()),
                       asyncio.create_task(self._stall_watch())]
        await self.send_json(self._hello())
        await self._serve(self.ws)

    async def _serve(self, ws) -> None:
        """Receive from ``ws`` until it ends; then end or detach the session (``_lost``)."""
        code = None
        try:
            await self._receiver(ws)
        except WebSocketDisconnect as e:
            code = e.code
        except RuntimeError:
            pass
        finally:
            self._lost(ws, code)

    def close(self) -> None:
        """Release everything at once (slot, tasks, jobs) and cancel the engine's work; the
        threads stop at their next cancel check, then memory is returned (``memory.trim``)."""
        if self.closed:
            return
        self.closed = True
        if self._grace is not None:
            self._grace.cancel()
        for t in self._tasks:
            t.cancel()
        self.cancel.set()
        self._start_cancel.set()
        self._job_cancel.set()
        for j in list(self._jobs):
            j.cancel()
        self.registry.pop(self.id, None)
        eng = self.engine
        if eng is not None:
            eng.close()
        pool, done = self.pool, self.on_closed
        held = [eng]  # no reference to the engine may outlive the save: trim() must find it freed

        def release():
            pool.shutdown(wait=True, cancel_futures=True)
            wait_kept = getattr(held.pop(), "wait_kept", None)
            saved = True
            if wait_kept is not None:  # the kept model's save allocates the whole .bvz
                saved = wait_kept(KEEP_WAIT)
            self.engine = None
            self.pending = []
            self.last_slice = None
            trim()
            if not saved:  # a slow save (8 level-10 saves queue on the store) holds the whole engine:
                wait_kept()  # the session is closing until it ends, then its memory is returned
                trim()
            del wait_kept
            if done is not None:
                done(self)
        threading.Thread(target=release, name="basinviz-session-release", daemon=True).start()

    async def _receiver(self, ws) -> None:
        """Read and validate; cheap messages are applied here, the rest queued for the handler
        (so the receiver always sees a disconnect at once)."""
        while True:
            msg = await ws.receive()
            if msg["type"] == "websocket.disconnect":
                raise WebSocketDisconnect(msg.get("code", 1000))
            text = msg.get("text")
            if text is None:
                await self.error("binary client messages are not supported; send JSON text")
                continue
            if len(text.encode()) > self.limits.max_message_bytes:
                await self.error(f"message of {len(text.encode())} bytes exceeds the limit of "
                                 f"{self.limits.max_message_bytes} bytes")
                continue
            try:
                m = P.parse_message(text)
                if isinstance(m, (P.View, P.Pause, P.Resume, P.Ping, P.Ack)):
                    await self.handle(m)
                    continue
                if isinstance(m, P.Start):
                    self.start_requested = True
                    self._start_cancel.set()  # a start still being prepared is superseded
                    self._cancel_jobs()
                self._queue.put_nowait(m)
            except asyncio.QueueFull:
                await self.error(f"too many messages waiting (more than {QUEUE_MAX}); this one was dropped")
            except (P.ProtocolError, LimitError, EngineError) as e:
                await self.error(str(e), **getattr(e, "extra", {}))

    async def _handler(self) -> None:
        """Handle queued messages in order (a start, settings, resync, slices, picks)."""
        while True:
            m = await self._queue.get()
            try:
                await self.handle(m)
            except (P.ProtocolError, LimitError, EngineError) as e:
                await self.error(str(e), **getattr(e, "extra", {}))
            except (WebSocketDisconnect, asyncio.CancelledError):
                raise
            except Exception as e:  # a bug must not end the session
                if self.closed:
                    return
                await self.error(f"internal error handling the message: {type(e).__name__}: {e}")

    def _cancel_jobs(self) -> None:
        self._job_cancel.set()
        for j in list(self._jobs):
            j.cancel()

    def _job(self, coro) -> None:
        """Run a pick or full slice as its own task (the handler goes on; start/close cancel it)."""
        async def guarded():
            try:
                await coro
            except (P.ProtocolError, LimitError, EngineError) as e:
                await self.error(str(e), **getattr(e, "extra", {}))
            except (asyncio.CancelledError, WebSocketDisconnect, PickCancelled):
                pass
            except Exception as e:  # noqa: BLE001
                if not self.closed:
                    await self.error(f"internal error: {type(e).__name__}: {e}")
        t = asyncio.create_task(guarded())
        self._jobs.add(t)
        t.add_done_callback(self._jobs.discard)

    async def handle(self, m) -> None:
        if isinstance(m, P.Start):
            await self.start(m)
        elif isinstance(m, P.View):
            d = np.asarray(m.dir, np.float64)
            self.view_dir = d / np.linalg.norm(d)
            if self.engine is not None and self.engine.stats().stopped:
                self._wake.set()  # stopped by the budget: the half facing the new view may still fit
        elif isinstance(m, P.Pause):
            self.paused = True
            await self.send_json({"type": "state", "paused": True})
        elif isinstance(m, P.Resume):
            self.paused = False
            self._wake.set()
            await self.send_json({"type": "state", "paused": False})
        elif isinstance(m, P.SetSettings):
            await self.change_settings(m)
        elif isinstance(m, P.SlicePreview):
            await self.slice(m)
        elif isinstance(m, P.SliceFull):
            self._check_ready(m.type)
            if m.res > self.limits.max_slice_res:
                raise LimitError(f"slice res {m.res} exceeds the server limit {self.limits.max_slice_res}")
            self._job(self.slice(m))
        elif isinstance(m, P.Pick):
            self._check_ready("pick")
            if m.steps > self.limits.max_orbit_steps:
                raise LimitError(f"pick.steps {m.steps} exceeds the server limit {self.limits.max_orbit_steps}")
            self._job_cancel.set()  # a new pick replaces a running one
            self._job_cancel = threading.Event()
            self._job(self.pick(m, self._job_cancel))
        elif isinstance(m, P.Ping):
            await self.send_json({"type": "pong", "t": time.time()})
        elif isinstance(m, P.Ack):
            self.on_ack(m)
        elif isinstance(m, P.Resync):
            await self.resync()

    def _check_ready(self, what: str) -> None:
        if self.engine is None:
            raise P.ProtocolError(f"{what}: no system started yet (send a 'start' message first)")

    async def resync(self) -> None:
        """Send the whole current model as one change set after a ``reset`` (client lost sync)."""
        eng, gen = self.engine, self.generation
        if eng is None:
            raise P.ProtocolError("resync: no system started yet (send a 'start' message first)")

        def snap():
            with self.engine_lock:
                return self._seq, eng.snapshot()
        async with self._geom_lock:
            if gen != self.generation:
                return
            seq, cs = await self._in_thread(snap)
            eng.reset_stream()  # the client makes a new Decoder on 'reset'
            frames = await self._in_thread(eng.encode, cs)
            self._snap_seq = seq
            self.pending = [(q, c) for q, c in self.pending if q > seq]
            self._stream += 1
            self.window.new_stream(self._stream)
            await self.send_json({"type": "reset", "generation": gen, "stream": self._stream})
            await self._send_frames(eng.prologue() + frames)
            self._last_geom = time.monotonic()
        await self.send_json(self.progress())

    def _check_settings(self, s: dict) -> dict:
        if s.get("max_level") is not None and s["max_level"] > self.limits.max_level:
            raise LimitError(f"max_level {s['max_level']} exceeds the server limit {self.limits.max_level}")
        if s.get("max_iter") is not None and s["max_iter"] > self.limits.max_iter:
            raise LimitError(f"max_iter {s['max_iter']} exceeds the server limit {self.limits.max_iter}")
        return s

    async def start(self, m: P.Start) -> None:
        from ..classify.compile_worker import CompileCancelled
        from ..classify.engine import SeedingCancelled

        settings = dict(self.settings)
        settings.update({k: v for k, v in m.settings.model_dump().items() if v is not None})
        self._check_settings(settings)
        cancel = self._start_cancel = threading.Event()  # set by a newer start or close
        if self.closed:
            return
        # prepare the system (compile, seed its catalog: single flight, budgets) and build the
        # engine (store load) off the loop, in this session's threads, cancellable
        try:
            await self._in_thread(
                lambda: prepare_system(m, cancel=cancel, limits=self.limits))
            engine = await self._in_thread(
                lambda: make_engine(m, settings=settings, store=self.store, cancel=cancel,
                                               executor=self.executor.get() if self.executor else None))
        except (SeedingCancelled, CompileCancelled):
            return
        if cancel.is_set() or self.closed:
            engine.close()
            return
        async with self._geom_lock:  # no frame of the old generation goes after 'started'
            old = self.engine
            self.generation += 1
            self.cancel = cancel
            self.engine = engine
            self.settings = settings
            self.start_msg = m
            self.pending = []
            self._snap_seq = self._seq
            self._last_geom = None
            self.steps = 0
            self.started_at = time.monotonic()
            self._catalog_sent = None
            self.memory_error = False
            if m.view is not None:
                self.view_dir = np.asarray(m.view, np.float64) / np.linalg.norm(m.view)
            if old is not None:
                old.close()
            self._stream += 1
            self.window.new_stream(self._stream)
            self._started_json = {"type": "started", "generation": self.generation, **engine.describe(),
                                  "settings": settings, "stream": self._stream}
            await self.send_json(self._started_json)
            frames = engine.prologue()
            if frames:
                await self._send_frames(frames)
        self._wake.set()

    async def change_settings(self, m: P.SetSettings) -> None:
        new = {k: v for k, v in m.model_dump().items() if k != "type" and v is not None}
        self._check_settings(new)
        if self.start_msg is None:
            self.settings.update(new)
            await self.send_json({"type": "state", "settings": self.settings})
            return
        merged = self.start_msg.settings.model_copy(update={**self.start_msg.settings.model_dump(), **new})
        changed = {k for k, v in new.items() if self.settings.get(k) != v}
        eng = self.engine
        if eng is not None and changed <= IN_PLACE:
            await self._apply_in_place(eng, {k: new[k] for k in changed})
            self.start_msg = self.start_msg.model_copy(update={"settings": merged})
            return
        await self.start(self.start_msg.model_copy(update={"settings": merged}))

    async def _apply_in_place(self, eng, new: dict) -> None:
        """Budget, smoothing, edge search of the running model: no restart, nothing classified again
        (a remesh sends the whole surface with its new vertex positions as one change set)."""
        gen = self.generation
        self.settings = {**self.settings, **new}
        if "triangle_budget" in new:
            eng.set_budget(int(new["triangle_budget"]))
        if "smoothing" in new or "edge_search" in new:
            def remesh():
                with self.engine_lock:
                    cs = eng.remesh(smoothing=float(self.settings["smoothing"] or 0.0),
                                    edge_search=int(self.settings["edge_search"] or 0))
                    self._seq += 1
                    return self._seq, cs
            seq, cs = await self._with_heartbeat(self._in_thread(remesh), gen)
            if gen != self.generation or self.closed:
                return
            self.pending.append((seq, cs))
            self._send_evt.set()
        self._stop_view = None
        self._wake.set()
        await self.send_json({"type": "state", "settings": self.settings})
        await self.send_json(self.progress())

    # ------------------------------------------------------------------ workers
    async def _worker(self) -> None:
        while True:
            await self._wake.wait()
            await self._attached.wait()  # detached after a drop: refinement pauses until a resume
            eng, gen = self.engine, self.generation
            if eng is None or self.paused or eng.stats().done or self._stopped_here(eng):
                self._wake.clear()
                if eng is not None and eng.stats().done and gen == self.generation:
                    self._send_evt.set()
                continue
            if self.client_stalled:  # backpressure: the client is not reading; wait (frames would pile up)
                await asyncio.sleep(0.1)
                continue
            if self.window.full:  # flow control: the client has not applied what it got; no step until it acks
                await self._wait_ack()
                continue
            if self.memory_error:
                self.paused = True
                continue
            view = self.view_dir

            def step():
                with self.engine_lock:
                    r = eng.step(view)
                    self._seq += 1
                    return self._seq, r

            try:
                seq, res = await self._step_with_heartbeat(step, gen)
            except Exception as e:  # engine failure: report, keep the session
                if gen == self.generation:
                    self.paused = True
                    await self.error(f"refinement failed: {type(e).__name__}: {e}")
                continue
            if gen != self.generation or self.closed:
                continue
            self.steps += 1
            if res is not None:
                self.pending.append((seq, res.changes))
            await self._check_memory()
            self._send_evt.set()
            await asyncio.sleep(0)

    def _stopped_here(self, eng) -> bool:
        """Stopped by the triangle budget for the current view (a view message wakes the worker)."""
        st = eng.stats()
        if not st.stopped:
            self._stop_view = None
            return False
        if self._stop_view is not None and self.view_dir is not None and np.array_equal(self._stop_view, self.view_dir):
            return True
        self._stop_view = None if self.view_dir is None else self.view_dir.copy()
        return False

    async def _step_with_heartbeat(self, step, gen: int):
        """Run one step; while it lasts, send progress every HEARTBEAT seconds (a Lorenz84 level-6
        step can take half a minute: the client sees the live classification count meanwhile)."""
        return await self._with_heartbeat(self._in_thread(step), gen)

    async def _with_heartbeat(self, work, gen: int):
        """Await ``work`` (a thread's future), sending progress every HEARTBEAT seconds meanwhile."""
        fut = asyncio.ensure_future(work)
        while True:
            done, _ = await asyncio.wait({fut}, timeout=HEARTBEAT)
            if done:
                return fut.result()
            # best effort: never wait behind a send in progress (a client that stopped reading would
            # hold the worker here; backpressure is the worker's own check, ``client_stalled``)
            if gen == self.generation and not self.paused and not self.closed and not self._out_lock.locked():
                await self.send_json({**self.progress(), "working": True})

    async def _sender(self) -> None:
        while True:
            try:
                await self._send_once()
            except (WebSocketDisconnect, asyncio.CancelledError):
                raise
            except Exception as e:  # never let the sender die silently
                if self.closed:
                    return
                try:
                    await self.error(f"internal error while sending: {type(e).__name__}: {e}")
                except Exception:
                    return

    async def _send_once(self) -> None:
        """Wait for new change sets; merge all pending ones (coalescing), encode, send, report."""
        await self._send_evt.wait()
        await self._attached.wait()
        self._send_evt.clear()
        eng, gen = self.engine, self.generation
        if eng is None:
            return
        # pace geometry frames: the first of a generation goes at once, later ones at most every
        # `interval` (half the session's age, at most GEOM_MAX_INTERVAL); everything produced
        # meanwhile is merged into one frame. Fewer, larger frames cost fewer bytes: coarse cells
        # replaced before the next frame are never sent, and a slow client never builds a queue.
        if self._last_geom is not None and self.pending and not eng.stats().done and not eng.stats().stopped:
            interval = geom_interval(time.monotonic() - self.started_at)
            while (wait := self._last_geom + interval - time.monotonic()) > 0:
                await asyncio.sleep(min(wait, 0.5))
                if gen != self.generation:
                    return
                if eng.stats().done or eng.stats().stopped or self.paused:  # the last step is in: send it now
                    break
                if wait > 0.5:  # keep the progress panel live while geometry is held back
                    await self.send_json(self.progress())
        while self.window.full:  # flow control: nothing more goes before the client acknowledges
            if gen != self.generation or self.closed:
                return
            await self._wait_ack()
        async with self._geom_lock:
            if gen != self.generation:
                return
            # merge first, encode last, send at once: an encoded frame continues the codec
            # stream, so it is never dropped or re-merged (start/resync wait for this lock)
            batch, self.pending = [c for q, c in self.pending if q > self._snap_seq], []
            if batch:
                # a large final frame takes seconds to merge and encode: progress keeps coming meanwhile
                # (never 'done' / 'stopped' before the frame is sent: _unsent)
                self._encoding = True
                try:
                    merged = batch[0] if len(batch) == 1 else await self._with_heartbeat(
                        self._in_thread(eng.merge, batch), gen)
                    frames = await self._with_heartbeat(self._in_thread(eng.encode, merged), gen)
                    self.coalesced += len(batch) - 1
                    self._last_geom = time.monotonic()
                    await self._send_catalog_if_changed()
                    await self._send_frames(frames)
                finally:
                    self._encoding = False
            elif self._catalog_sent is None:
                await self._send_catalog_if_changed()
        await self.send_json(self.progress())

    # ------------------------------------------------------------- slices, orbits
    async def slice(self, m) -> None:
        self._check_ready(m.type)
        eng, gen = self.engine, self.generation
        meta = {"type": "slice", "axis": m.axis, "at": m.at, "res": m.res, "preview": m.type == "slice_preview"}
        if m.type == "slice_preview":
            def prev():
                with self.engine_lock:
                    return eng.preview_slice(m.axis, m.at, m.res)
            labels = await self._in_thread(prev)
            await self._send_slice(meta, labels)
            return
        # full slice: streamed in strips of rows so the client sees it grow
        out = np.full((m.res, m.res), -2, np.int16)
        strips = 8
        bounds = np.linspace(0, m.res, strips + 1).astype(int)
        for i in range(strips):
            r0, r1 = bounds[i], bounds[i + 1]
            def strip(r0=r0, r1=r1):
                with self.engine_lock:  # the catalog is shared with the refiner's classifications
                    return full_slice(eng, m.axis, m.at, m.res, r0, r1)
            part = await self._in_thread(strip)
            out[r0:r1] = part
            if self.closed or gen != self.generation:
                return
            await self._send_slice({**meta, "rows": [int(r0), int(r1)], "complete": i == strips - 1}, out)

    async def _send_slice(self, meta: dict, labels: np.ndarray) -> None:
        import base64

        self.last_slice = (meta, labels)
        lo, hi = self.engine.domain()
        await self.send_json({**meta, "domain": [list(lo), list(hi)],
                              "labels": base64.b64encode(np.ascontiguousarray(labels, "<i2").tobytes()).decode()})

    async def pick(self, m: P.Pick, cancel: threading.Event) -> None:
        """The orbit of a picked point, streamed: ``orbit_part`` messages with the new points every
        PART_INTERVAL seconds, then one ``orbit`` with all points and the label. Stops when a new
        pick or start arrives or the client leaves (``cancel``)."""
        from ..classify import classify

        eng = self.engine
        spec = eng.spec
        chunks = orbit_chunks(spec, m.point, m.steps, cancel=cancel)
        parts, shown, last = [], 0, time.monotonic()
        while (part := await self._in_thread(next, chunks, None)) is not None:
            parts.append(np.round(part, 6))
            if time.monotonic() - last >= PART_INTERVAL:
                new = np.concatenate(parts[shown:])
                shown = len(parts)
                last = time.monotonic()
                await self.send_json({"type": "orbit_part", "start": list(m.point), "points": new.tolist()})
        if cancel.is_set() or self.closed:
            raise PickCancelled("pick cancelled")

        def label():
            with self.engine_lock:  # the catalog is shared with the refiner's classifications
                cat = getattr(getattr(eng, "refiner", None), "catalog", None)
                return int(classify(spec, np.asarray(m.point, np.float64)[None], catalog=cat).labels[0])
        lab = await self._in_thread(label)
        pts = np.concatenate(parts)
        await self.send_json({"type": "orbit", "start": list(m.point), "label": lab, "points": pts.tolist()})
