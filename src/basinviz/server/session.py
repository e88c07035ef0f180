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
"""
from __future__ import annotations

import asyncio
import json
import secrets
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from starlette.websockets import WebSocket, WebSocketDisconnect

from .. import palette
from . import protocol as P
from .engines import EngineError, make_engine, orbit, full_slice
from .limits import LimitError, Limits

GEOM_AGE_FRACTION = 0.5  # geometry frame interval = this × session age …
GEOM_MAX_INTERVAL = 5.0  # … capped (seconds); progress JSON still goes every 0.5 s


def geom_interval(age: float) -> float:
    """Seconds between geometry frames ``age`` seconds into a generation (see ``_send_once``).

    Frames at geometrically growing ages: level-8 Game3D, stream encoder, same change sets
    (docs/PERFORMANCE.md "Web session"): min(2, age/10) → 14 frames, 1.46 B/final triangle;
    min(5, age/2) → 6 frames, 1.12; one frame at the end → 0.73."""
    return min(GEOM_MAX_INTERVAL, max(0.1, age * GEOM_AGE_FRACTION))


DEFAULTS = dict(max_level=8, curvature=20.0, smoothing=0.0, edge_search=0, max_iter=None)


class Session:
    def __init__(self, ws: WebSocket, *, pool: ThreadPoolExecutor, store, limits: Limits, registry: dict,
                 executor=None):
        self.ws = ws
        self.pool = pool
        self.store = store
        self.limits = limits
        self.registry = registry
        self.executor = executor  # lazily connected Dask executor (or None: local threads)
        self.id = secrets.token_urlsafe(9)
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
        self.busy = False  # a step is running in a thread (observable by tests)
        self._seq = 0  # step sequence number (under engine_lock)
        self._snap_seq = 0  # pending change sets up to this number are contained in the last snapshot

    # ------------------------------------------------------------------ sending
    async def send_json(self, obj: dict) -> None:
        async with self._out_lock:
            await self.ws.send_text(json.dumps(obj, separators=(",", ":")))

    async def error(self, message: str, **extra) -> None:
        await self.send_json({"type": "error", "message": message, **extra})

    async def _send_frames(self, frames: list[bytes]) -> None:
        async with self._out_lock:
            for f in frames:
                await self.ws.send_bytes(f)
                self.bytes_sent += len(f)
                self.frames_sent += 1

    def progress(self) -> dict:
        eng = self.engine
        if eng is None:
            return {"type": "progress", "level": 0, "classified": 0, "triangles": 0, "bytes": self.bytes_sent,
                    "done": False, "paused": self.paused}
        s = eng.stats()
        dt = max(time.monotonic() - self.started_at, 1e-6)
        return {
            "type": "progress", "generation": self.generation, "level": s.level, "max_level": eng.max_level,
            "classified": s.classified, "new_classified": s.new_classified, "reused": s.reused,
            "triangles": s.triangles, "bytes": self.bytes_sent, "rate": s.new_classified / dt,
            "work": s.work, "steps": self.steps, "coalesced": self.coalesced, "done": bool(s.done and not self.pending), "paused": self.paused,
            "fractions": {str(k): v for k, v in s.fractions.items()},
            "seconds": dt,
        }

    async def _send_catalog_if_changed(self) -> None:
        cat = self.engine.catalog()
        if cat != self._catalog_sent:
            self._catalog_sent = cat
            await self.send_json({"type": "catalog", "generation": self.generation, "attractors": cat})

    # ----------------------------------------------------------------- lifecycle
    async def run(self) -> None:
        await self.ws.accept()
        self.registry[self.id] = self
        tasks = [asyncio.create_task(self._worker()), asyncio.create_task(self._sender())]
        try:
            await self.send_json({"type": "hello", "session": self.id, "limits": self.limits.__dict__,
                                  "defaults": self.settings, "palette": palette.palette_json()})
            await self._receiver()
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            self.closed = True
            self.cancel.set()
            for t in tasks:
                t.cancel()
            self.registry.pop(self.id, None)
            eng = self.engine
            if eng is not None:
                eng.close()

    async def _receiver(self) -> None:
        while True:
            msg = await self.ws.receive()
            if msg["type"] == "websocket.disconnect":
                raise WebSocketDisconnect(msg.get("code", 1000))
            text = msg.get("text")
            if text is None:
                data = msg.get("bytes") or b""
                await self.error("binary client messages are not supported; send JSON text")
                continue
            if len(text.encode()) > self.limits.max_message_bytes:
                await self.error(f"message of {len(text.encode())} bytes exceeds the limit of "
                                 f"{self.limits.max_message_bytes} bytes")
                continue
            try:
                m = P.parse_message(text)
                await self.handle(m)
            except (P.ProtocolError, LimitError, EngineError) as e:
                await self.error(str(e), **getattr(e, "extra", {}))
            except (WebSocketDisconnect, asyncio.CancelledError):
                raise
            except Exception as e:  # a bug must not end the session
                await self.error(f"internal error handling the message: {type(e).__name__}: {e}")

    async def handle(self, m) -> None:
        if isinstance(m, P.Start):
            await self.start(m)
        elif isinstance(m, P.View):
            d = np.asarray(m.dir, np.float64)
            n = np.linalg.norm(d)
            if not np.isfinite(n) or n == 0:
                raise P.ProtocolError("view.dir must be a non-zero finite vector")
            self.view_dir = d / n
        elif isinstance(m, P.Pause):
            self.paused = True
            await self.send_json({"type": "state", "paused": True})
        elif isinstance(m, P.Resume):
            self.paused = False
            self._wake.set()
            await self.send_json({"type": "state", "paused": False})
        elif isinstance(m, P.SetSettings):
            await self.change_settings(m)
        elif isinstance(m, (P.SlicePreview, P.SliceFull)):
            await self.slice(m)
        elif isinstance(m, P.Pick):
            await self.pick(m)
        elif isinstance(m, P.Ping):
            await self.send_json({"type": "pong", "t": time.time()})
        elif isinstance(m, P.Resync):
            await self.resync()

    async def resync(self) -> None:
        """Send the whole current model as one change set after a ``reset`` (client lost sync)."""
        eng, gen = self.engine, self.generation
        if eng is None:
            raise P.ProtocolError("resync: no system started yet (send a 'start' message first)")
        loop = asyncio.get_running_loop()

        def snap():
            with self.engine_lock:
                return self._seq, eng.snapshot()
        async with self._geom_lock:
            if gen != self.generation:
                return
            seq, cs = await loop.run_in_executor(self.pool, snap)
            eng.reset_stream()  # the client makes a new Decoder on 'reset'
            frames = await loop.run_in_executor(self.pool, eng.encode, cs)
            self._snap_seq = seq
            self.pending = [(q, c) for q, c in self.pending if q > seq]
            await self.send_json({"type": "reset", "generation": gen})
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
        settings = dict(self.settings)
        settings.update({k: v for k, v in m.settings.model_dump().items() if v is not None})
        self._check_settings(settings)
        loop = asyncio.get_running_loop()
        # build the engine (spec compile, store load) off the loop
        engine = await loop.run_in_executor(
            self.pool, lambda: make_engine(m, settings=settings, store=self.store, cancel=self.cancel,
                                           executor=self.executor.get() if self.executor else None))
        async with self._geom_lock:  # no frame of the old generation goes after 'started'
            old = self.engine
            self.generation += 1
            self.cancel = threading.Event()
            engine.cancel = self.cancel
            self.engine = engine
            self.settings = settings
            self.start_msg = m
            self.pending = []
            self._snap_seq = self._seq
            self._last_geom = None
            self.steps = 0
            self.started_at = time.monotonic()
            self._catalog_sent = None
            if m.view is not None:
                self.view_dir = np.asarray(m.view, np.float64)
            if old is not None:
                old.close()
            await self.send_json({"type": "started", "generation": self.generation, **engine.describe(),
                                  "settings": settings})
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
        await self.start(self.start_msg.model_copy(update={"settings": merged}))

    # ------------------------------------------------------------------ workers
    async def _worker(self) -> None:
        loop = asyncio.get_running_loop()
        while True:
            await self._wake.wait()
            eng, gen = self.engine, self.generation
            if eng is None or self.paused or eng.stats().done:
                self._wake.clear()
                if eng is not None and eng.stats().done and gen == self.generation:
                    self._send_evt.set()
                continue
            view = self.view_dir

            def step():
                with self.engine_lock:
                    self.busy = True
                    try:
                        r = eng.step(view)
                        self._seq += 1
                        return self._seq, r
                    finally:
                        self.busy = False

            try:
                seq, res = await loop.run_in_executor(self.pool, step)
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
            self._send_evt.set()
            await asyncio.sleep(0)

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
        loop = asyncio.get_running_loop()
        await self._send_evt.wait()
        self._send_evt.clear()
        eng, gen = self.engine, self.generation
        if eng is None:
            return
        # pace geometry frames: the first of a generation goes at once, later ones at most every
        # `interval` (half the session's age, at most GEOM_MAX_INTERVAL); everything produced
        # meanwhile is merged into one frame. Fewer, larger frames cost fewer bytes: coarse cells
        # replaced before the next frame are never sent, and a slow client never builds a queue.
        if self._last_geom is not None and self.pending and not eng.stats().done:
            interval = geom_interval(time.monotonic() - self.started_at)
            while (wait := self._last_geom + interval - time.monotonic()) > 0:
                await asyncio.sleep(min(wait, 0.5))
                if gen != self.generation:
                    return
                if eng.stats().done:  # the last step is in: send the final model now
                    break
                if wait > 0.5:  # keep the progress panel live while geometry is held back
                    await self.send_json(self.progress())
        async with self._geom_lock:
            if gen != self.generation:
                return
            # merge first, encode last, send at once: an encoded frame continues the codec
            # stream, so it is never dropped or re-merged (start/resync wait for this lock)
            batch, self.pending = [c for q, c in self.pending if q > self._snap_seq], []
            if batch:
                merged = batch[0] if len(batch) == 1 else await loop.run_in_executor(self.pool, eng.merge, batch)
                frames = await loop.run_in_executor(self.pool, eng.encode, merged)
                self.coalesced += len(batch) - 1
                self._last_geom = time.monotonic()
                await self._send_catalog_if_changed()
                await self._send_frames(frames)
            elif self._catalog_sent is None:
                await self._send_catalog_if_changed()
        await self.send_json(self.progress())

    # ------------------------------------------------------------- slices, orbits
    async def slice(self, m) -> None:
        if self.engine is None:
            raise P.ProtocolError(f"{m.type}: no system started yet (send a 'start' message first)")
        eng = self.engine
        loop = asyncio.get_running_loop()
        meta = {"type": "slice", "axis": m.axis, "at": m.at, "res": m.res, "preview": m.type == "slice_preview"}
        if m.type == "slice_preview":
            def prev():
                with self.engine_lock:
                    return eng.preview_slice(m.axis, m.at, m.res)
            labels = await loop.run_in_executor(self.pool, prev)
            await self._send_slice(meta, labels)
            return
        if m.res > self.limits.max_slice_res:
            raise LimitError(f"slice res {m.res} exceeds the server limit {self.limits.max_slice_res}")
        # full slice: streamed in strips of rows so the client sees it grow
        out = np.full((m.res, m.res), -2, np.int16)
        strips = 8
        bounds = np.linspace(0, m.res, strips + 1).astype(int)
        for i in range(strips):
            r0, r1 = bounds[i], bounds[i + 1]
            def strip(r0=r0, r1=r1):
                with self.engine_lock:  # the catalog is shared with the refiner's classifications
                    return full_slice(eng, m.axis, m.at, m.res, r0, r1)
            part = await loop.run_in_executor(self.pool, strip)
            out[r0:r1] = part
            if self.closed:
                return
            await self._send_slice({**meta, "rows": [int(r0), int(r1)], "complete": i == strips - 1}, out)

    async def _send_slice(self, meta: dict, labels: np.ndarray) -> None:
        import base64

        self.last_slice = (meta, labels)
        lo, hi = self.engine.domain()
        await self.send_json({**meta, "domain": [list(lo), list(hi)],
                              "labels": base64.b64encode(np.ascontiguousarray(labels, "<i2").tobytes()).decode()})

    async def pick(self, m: P.Pick) -> None:
        if self.engine is None:
            raise P.ProtocolError("pick: no system started yet (send a 'start' message first)")
        if m.steps > self.limits.max_orbit_steps:
            raise LimitError(f"pick.steps {m.steps} exceeds the server limit {self.limits.max_orbit_steps}")
        loop = asyncio.get_running_loop()
        eng = self.engine

        def run():
            with self.engine_lock:
                return orbit(eng, np.asarray(m.point), m.steps)
        pts, label = await loop.run_in_executor(self.pool, run)
        await self.send_json({"type": "orbit", "start": list(m.point), "label": int(label),
                              "points": np.round(pts, 6).tolist()})
