"""Acknowledgement-based flow control of a session's geometry frames (docs/PROTOCOL.md "Flow control").

The client acknowledges the frames of the current codec stream it has applied
(``{"type": "ack", "generation": g, "stream": s, "frames": n}``: ``n`` frames of stream ``s``
decoded into its model). Once a client has sent its first ack the window applies: at most
``frames`` frames and ``nbytes`` bytes (one frame may exceed it when nothing else is in flight)
may be sent and not yet acknowledged; while the window is full the session sends no geometry
*and refines no further* (``Session._worker``), so a client whose decoder falls behind costs
neither CPU nor memory. A client that never acks (an older one) is throttled by TCP alone
(``Session.client_stalled``). A window that stays full for ``Limits.stall_seconds`` ends the
session like a client that stopped reading.
"""
from __future__ import annotations

import time


class AckError(ValueError):
    """An ack that cannot be right (more frames than were sent); ``str()`` names the problem."""


class AckWindow:
    """The unacknowledged frames of one session's current codec stream."""

    def __init__(self, *, frames: int, nbytes: int):
        self.max_frames = max(1, int(frames))
        self.max_bytes = max(1, int(nbytes))
        self.active = False  # the client has acknowledged once: the window applies from then on
        self.acks = 0  # acks received (any stream)
        self.new_stream(0)

    def new_stream(self, stream: int, sizes=(), acked: int = 0) -> None:
        """A new codec stream ``stream`` begins (a 'started', a 'reset' or a resume): ``sizes`` are the
        bytes of its frames already sent, of which the client holds the first ``acked``."""
        self.stream = int(stream)
        self.sizes = [int(s) for s in sizes]
        self.acked = min(max(0, int(acked)), len(self.sizes))
        self._sent_bytes = sum(self.sizes)
        self._acked_bytes = sum(self.sizes[:self.acked])
        self.waiting_since = time.monotonic() if self.full else None

    # ------------------------------------------------------------------ bookkeeping
    def sent(self, nbytes: int) -> None:
        """One more frame of the current stream went to the client."""
        was = self.full
        self.sizes.append(int(nbytes))
        self._sent_bytes += int(nbytes)
        if self.full and not was:
            self.waiting_since = time.monotonic()

    def ack(self, stream: int, frames: int) -> bool:
        """The client has applied ``frames`` frames of ``stream``. Returns whether the window moved
        (an ack of an older stream is ignored); raises :class:`AckError` for more frames than sent."""
        self.active = True
        self.acks += 1
        if int(stream) != self.stream:
            return False
        n = int(frames)
        if n > len(self.sizes):
            raise AckError(f"ack.frames {n} exceeds the {len(self.sizes)} frames sent on stream {self.stream}")
        if n <= self.acked:
            return False
        self._acked_bytes += sum(self.sizes[self.acked:n])
        self.acked = n
        self.waiting_since = time.monotonic() if self.full else None
        return True

    # ------------------------------------------------------------------ state
    @property
    def in_flight_frames(self) -> int:
        return len(self.sizes) - self.acked

    @property
    def in_flight_bytes(self) -> int:
        return self._sent_bytes - self._acked_bytes

    @property
    def full(self) -> bool:
        """No further frame may be sent (and no step taken) until the client acknowledges."""
        return self.active and (self.in_flight_frames >= self.max_frames or self.in_flight_bytes >= self.max_bytes)

    def waited(self, now: float | None = None) -> float:
        """Seconds the window has been full without the client acknowledging anything (0 when not full)."""
        t = self.waiting_since
        if t is None or not self.full:
            return 0.0
        return (time.monotonic() if now is None else now) - t

    def state(self) -> dict:
        """What ``progress`` and ``/api/health`` report."""
        return {"active": self.active, "frames": self.in_flight_frames, "bytes": self.in_flight_bytes,
                "max_frames": self.max_frames, "max_bytes": self.max_bytes, "full": self.full}
