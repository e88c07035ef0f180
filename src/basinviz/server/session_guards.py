"""What keeps a session within bounds, beside its protocol loop (``session.py``, issue 14, docs/SECURITY.md):

* **flow control** — a send blocked for ``BACKPRESSURE_SECONDS`` (``client_stalled``), the window of
  unacknowledged frames of an acking client (``flow.AckWindow``, ``on_ack``, docs/PROTOCOL.md);
* **stall and idle timeouts** — a client that neither reads nor acknowledges for
  ``Limits.stall_seconds`` is disconnected (``_stall_watch``); one that never sends ``start`` within
  ``Limits.start_timeout`` is closed (``_watchdog``);
* **resume** — a drop (any close but 1000/1001) detaches a started session for
  ``Limits.resume_seconds`` (``_lost``); ``reattach`` sends the reconnected client the frames it missed;
* **memory** — the session budget (``Limits.session_memory_mb``) and the server ceiling
  (``Limits.memory_ceiling_mb``): ``_check_memory``.

``SessionGuards`` is a mixin of :class:`~basinviz.server.session.Session`: it works on the session's
own state (socket, engine, window, locks, events) and calls its sending methods.
"""
from __future__ import annotations

import asyncio
import logging
import time

from . import protocol as P
from .flow import AckError
from .memory import rss_bytes, session_nbytes

BACKPRESSURE_SECONDS = 1.0  # a send blocked this long pauses refinement until the client reads again
CEILING_SHARE = 0.95  # sessions stop at this share of Limits.memory_ceiling_mb: room for the steps in flight
#: close codes of a client that leaves on purpose (the session ends at once); any other end of the
#: connection is a drop: a started session is kept ``Limits.resume_seconds`` for the client to resume
DELIBERATE_CLOSE = frozenset({1000, 1001})

log = logging.getLogger("basinviz.server")


class SessionGuards:
    """Flow control, stall / idle timeouts, resume after a drop, memory budget of a ``Session``."""

    # ------------------------------------------------------------------ flow control
    @property
    def client_stalled(self) -> bool:
        """A send has been blocked for more than BACKPRESSURE_SECONDS (the client is not reading)."""
        t = self._sending_since
        return t is not None and time.monotonic() - t > BACKPRESSURE_SECONDS

    def stalled_for(self) -> float:
        """Seconds the client has neither read (a send blocked) nor, with the window full, acknowledged."""
        now = time.monotonic()
        t = self._sending_since
        return max(0.0 if t is None else now - t, self.window.waited(now))

    async def _wait_ack(self, timeout: float = 0.5) -> None:
        """Wait until an ack moves the window (or ``timeout``): the worker and sender while it is full."""
        self._ack_evt.clear()
        try:
            await asyncio.wait_for(self._ack_evt.wait(), timeout)
        except asyncio.TimeoutError:
            pass

    def on_ack(self, m: P.Ack) -> None:
        """The client applied ``m.frames`` frames of its stream: the window moves, work goes on."""
        if m.generation != self.generation:
            self.window.active = True  # an acking client, still on an older generation's stream
            return
        try:
            moved = self.window.ack(m.stream, m.frames)
        except AckError as e:
            raise P.ProtocolError(str(e)) from None
        if moved:
            self._ack_evt.set()
            self._wake.set()
            self._send_evt.set()

    # ------------------------------------------------------------- stall, idle
    async def _stall_watch(self) -> None:
        """End a session whose client has neither read nor acknowledged for ``Limits.stall_seconds``
        (refinement is paused meanwhile: it costs no CPU, but it holds a slot and its memory)."""
        limit = self.limits.stall_seconds
        if not limit or limit <= 0:
            return
        while not self.closed:
            await asyncio.sleep(min(1.0, limit / 4))
            ws = self.ws
            if ws is None or self.closed:
                continue  # detached: the resume grace period ends it
            waited = self.stalled_for()
            if waited <= limit:
                continue
            what = ("acknowledged no geometry frame" if self._sending_since is None
                    else "read nothing")
            self.stall_error = (f"the client {what} for {waited:.0f} s (limit stall_seconds = {limit:g} s; "
                                f"{self.window.in_flight_frames} frames unacknowledged): closing the session")
            log.warning("session %s: %s", self.id, self.stall_error)
            if not self._out_lock.locked():  # a blocked send holds the lock: the error cannot go anyway
                try:
                    await asyncio.wait_for(self.error(self.stall_error, fatal=True, limit="stall_seconds"), 1.0)
                except (asyncio.TimeoutError, Exception):  # noqa: BLE001
                    pass

            async def hang_up():
                try:
                    await asyncio.wait_for(ws.close(code=1008), 2.0)
                except (asyncio.TimeoutError, Exception):  # noqa: BLE001 - the connection is given up anyway
                    pass
            self._hangup = asyncio.create_task(hang_up())  # not one of _tasks: close() cancels those
            self.close()
            return

    async def _watchdog(self) -> None:
        """Close a session that never sends a valid 'start' within ``Limits.start_timeout`` seconds."""
        await asyncio.sleep(self.limits.start_timeout)
        if not self.start_requested and not self.closed:
            await self.send_json({"type": "error", "fatal": True, "message":
                                  f"no 'start' message within {self.limits.start_timeout:g} s: closing the idle session"})
            await self.ws.close(code=1008)

    # ------------------------------------------------------------------ resume
    @property
    def detached(self) -> bool:
        """The connection dropped and the session waits for its client to resume (``reattach``)."""
        return self.ws is None and not self.closed

    def _lost(self, ws, code) -> None:
        """The connection ``ws`` ended: a deliberate close ends the session; a drop of a started
        session detaches it (refinement pauses after the step in flight) for the client to resume."""
        if self.ws is not ws or self.closed:
            return  # superseded by a resumed connection, or already closed
        eng = self.engine
        keep = (self.limits.resume_seconds > 0 and eng is not None and code not in DELIBERATE_CLOSE
                and not self.memory_error)
        if not keep:
            self.close()
            return
        self.ws = None
        self._attached.clear()
        self.drops += 1
        st = eng.stats()
        log.warning("session %s: connection dropped (close code %s) at level %d, %d triangles, generation %d; "
                    "kept %g s for the client to resume", self.id, code, st.level, st.triangles, self.generation,
                    self.limits.resume_seconds)

        async def expire():
            await asyncio.sleep(self.limits.resume_seconds)
            if self.ws is None and not self.closed:
                log.warning("session %s: not resumed within %g s; closed", self.id, self.limits.resume_seconds)
                self.close()
        self._grace = asyncio.create_task(expire())

    async def reattach(self, ws, *, generation: int, stream: int, frames: int) -> None:
        """A client whose connection dropped is back (``/ws?resume=…``): it has applied ``frames``
        frames of stream ``stream`` of ``generation``. It gets the frames it is missing from the
        engine's stream (or, if its stream is not the current one, a resync); the session goes on
        where it was: nothing is classified, refined or encoded again."""
        await ws.accept()
        old = self.ws
        if self._grace is not None:
            self._grace.cancel()
            self._grace = None
        async with self._geom_lock:  # no geometry goes to the new connection before the missing frames
            self.ws = ws
            if old is not None:  # the server had not noticed the drop: the new connection supersedes it
                try:
                    await old.close(code=4001)
                except Exception:  # noqa: BLE001
                    pass
            eng = self.engine
            have = eng.stream_frames(0) if eng is not None else []
            same = eng is not None and generation == self.generation and stream == self._stream
            replay = same and 0 <= frames <= len(have)
            await self.send_json(self._hello(resumed=True, generation=self.generation))
            if replay:
                missing = have[frames:]
                self.window.new_stream(self._stream, [len(f) for f in have[:frames]], acked=frames)
                await self._send_frames(missing)
            elif eng is not None and generation != self.generation and self._started_json is not None:
                await self.send_json(self._started_json)  # a start it never saw: that model from scratch
                self.window.new_stream(self._stream)
                await self._send_frames(have)
                replay, missing = True, have
        log.warning("session %s: resumed (generation %d, stream %d): %s", self.id, self.generation, self._stream,
                    f"{len(missing)} frames the client missed sent again" if replay else "resync")
        self._attached.set()
        if eng is not None and not replay:
            await self.resync()
        self._catalog_sent = None
        if eng is not None:
            await self._send_catalog_if_changed()
            await self.send_json(self.progress())
        self._wake.set()
        self._send_evt.set()
        await self._serve(ws)

    # ------------------------------------------------------------------ memory
    def session_nbytes(self) -> int:
        """Memory this session holds that grows with its work (``memory.session_nbytes``)."""
        return session_nbytes(self.engine, self.pending)

    async def _check_memory(self) -> bool:
        """Stop refinement with a clear error when the session would exceed its memory budget, or
        when the server's resident memory is past ``CEILING_SHARE`` of ``Limits.memory_ceiling_mb`` and this session
        holds the most of the sessions still refining (the largest stops first, each keeping its
        model; the next check stops the next one if the server is still above the ceiling)."""
        budget = self.limits.session_memory_mb * 2 ** 20
        used = self.session_nbytes()
        lv = self.engine.stats().level if self.engine is not None else 0
        if used > budget:
            msg = (f"session memory budget reached: {used / 2 ** 20:.0f} MB of {self.limits.session_memory_mb} MB "
                   f"(octree, labels and change frames) at level {lv}; refinement stopped — lower max_level "
                   "or raise the server's --session-memory")
            limit = "session_memory_mb"
        else:
            ceiling = self.limits.memory_ceiling_mb * 2 ** 20
            rss = rss_bytes()
            if not ceiling or rss <= CEILING_SHARE * ceiling or not self._holds_most(used):
                return True
            msg = (f"server memory ceiling reached: {rss / 2 ** 20:.0f} MB of {self.limits.memory_ceiling_mb} MB "
                   f"with {len(self.registry)} sessions; this session holds the most ({used / 2 ** 20:.0f} MB) at "
                   f"level {lv}: refinement stopped — lower max_level or try again when fewer sessions run")
            limit = "memory_ceiling_mb"
        self.paused = True
        self.memory_error = True
        await self.error(msg, limit=limit)
        await self.send_json({"type": "state", "paused": True})
        return False

    def _holds_most(self, used: int) -> bool:
        """No other session still refining holds more memory than ``used`` (this one's)."""
        for o in list(self.registry.values()):
            if o is self or o.memory_error or o.closed or o.engine is None or o.engine.stats().done:
                continue
            if o.session_nbytes() > used:
                return False
        return True
