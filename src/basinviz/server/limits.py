"""Server-side limits (clear errors when a client asks for more); docs/SECURITY.md says what each guards."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    max_level: int = 10  #: deepest octree level a session may request
    max_iter: int = 100_000  #: iteration budget per classified point
    max_message_bytes: int = 64 * 1024  #: largest client control message
    max_sessions: int = 8  #: concurrent WebSocket sessions
    max_per_client: int = 4  #: concurrent WebSocket sessions from one client address
    start_timeout: float = 60.0  #: seconds a session may stay without a 'start' before it is closed
    seed_seconds: float = 120.0  #: time budget to build one system's attractor catalog
    compile_seconds: float = 300.0  #: time budget to compile one system's kernels (in a child process)
    session_memory_mb: int = 1024  #: octree + unsent change sets of one session
    memory_ceiling_mb: int = 3072  #: server RSS beyond which the largest refining session stops (0: none)
    kernel_modules: int = 64  #: generated kernel modules kept loaded (LRU; custom systems beyond it are unloaded)
    max_slice_res: int = 1024  #: full-slice resolution
    max_orbit_steps: int = 20_000
    resume_seconds: float = 60.0  #: a session whose connection dropped waits this long for its client to resume
    ack_window_frames: int = 4  #: geometry frames sent and not yet acknowledged by an acking client (server/flow.py)
    ack_window_mb: float = 8.0  #: … and their bytes (one frame may exceed it when nothing else is in flight)
    stall_seconds: float = 120.0  #: a client that neither reads nor acknowledges for this long is disconnected


class LimitError(ValueError):
    """A request beyond a server limit; ``str()`` names the limit."""
