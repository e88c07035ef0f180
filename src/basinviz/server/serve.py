"""``basinviz serve``: run the app with uvicorn (safe defaults: loopback, token elsewhere)."""
from __future__ import annotations

import argparse
import sys

from .limits import Limits
from .security import bound_hosts, is_loopback, resolve_token

SHUTDOWN_GRACE = 2.0  #: seconds uvicorn waits for connections on SIGTERM; the process exits within ≈ 2× this


def add_serve_arguments(p: argparse.ArgumentParser) -> None:
    """Options of ``basinviz serve`` (shared by the CLI and ``python -m basinviz.server``)."""
    p.add_argument("--host", default="127.0.0.1", help="bind address (default 127.0.0.1; others need a token)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--data-dir", default=None, help="store directory (default $BASINVIZ_DATA or ./data)")
    p.add_argument("--scheduler", default=None, help="Dask scheduler address tcp://host:port for classification")
    p.add_argument("--token", default=None, help="access token (generated when binding to a non-loopback address)")
    p.add_argument("--max-level", type=int, default=Limits.max_level, help="deepest level a session may request")
    p.add_argument("--max-sessions", type=int, default=Limits.max_sessions)
    p.add_argument("--max-per-client", type=int, default=Limits.max_per_client,
                   help="concurrent sessions from one client address")
    p.add_argument("--start-timeout", type=float, default=Limits.start_timeout,
                   help="seconds a session may stay without a 'start' message")
    p.add_argument("--session-memory", type=int, default=Limits.session_memory_mb,
                   help="memory budget of one session in MB (octree + unsent changes)")
    p.add_argument("--memory-ceiling", type=int, default=Limits.memory_ceiling_mb,
                   help="server memory (RSS, MB) beyond which the largest refining session stops (0: no ceiling)")
    p.add_argument("--kernel-modules", type=int, default=Limits.kernel_modules,
                   help="generated kernel modules kept loaded (least recently used ones are unloaded)")
    p.add_argument("--resume-seconds", type=float, default=Limits.resume_seconds,
                   help="seconds a session whose connection dropped waits for its client to resume (0: end it)")
    p.add_argument("--ack-window", type=int, default=Limits.ack_window_frames,
                   help="geometry frames an acknowledging client may have unacknowledged before refinement pauses")
    p.add_argument("--stall-seconds", type=float, default=Limits.stall_seconds,
                   help="seconds a client may neither read nor acknowledge before its session is closed")
    p.add_argument("--allow-origin", action="append", default=[], metavar="ORIGIN",
                   help="browser origin allowed besides the server's own, e.g. https://lab.example (repeatable)")
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="Host name the server answers to besides the bound one (repeatable; behind a proxy)")
    p.add_argument("--no-warmup", dest="warmup", action="store_false",
                   help="do not compile/load the session kernels in the background at start (basinviz.warmup)")


def _background_warmup() -> None:
    """Compile or load the session kernels while nobody waits (a fresh process pays ~1 s, a fresh
    machine minutes, otherwise at the first session); errors only cost the head start."""
    import time

    from ..warmup import warm

    t0 = time.perf_counter()
    try:
        warm()
    except Exception as e:  # noqa: BLE001 — the first session compiles what is missing
        print(f"basinviz: background warm-up failed ({type(e).__name__}: {e}); sessions compile on demand",
              file=sys.stderr, flush=True)
        return
    print(f"basinviz: session kernels ready ({time.perf_counter() - t0:.1f} s)", file=sys.stderr, flush=True)


def serve(*, host: str = "127.0.0.1", port: int = 8000, data_dir=None, scheduler=None, token=None,
          max_level: int = Limits.max_level, max_sessions: int = Limits.max_sessions, log_level="info",
          warmup: bool = True, limits: Limits | None = None, allow_origins=(), allow_hosts=()) -> None:
    """Start uvicorn; prints the URL (with the token when one is required). With ``warmup`` the
    session kernels are compiled/loaded in a background thread meanwhile (``basinviz.warmup``).
    Only ``Host`` names of the bound address (plus ``allow_hosts``) and same-origin browsers (plus
    ``allow_origins``) are served (docs/SECURITY.md). SIGTERM stops the process within seconds even
    when a session's thread is deep in a computation."""
    import uvicorn

    from .app import create_app

    tok = resolve_token(host, token)
    if not is_loopback(host) and not tok:
        raise SystemExit("refusing to bind to a non-loopback address without an access token")
    limits = limits or Limits(max_level=max_level, max_sessions=max_sessions)
    from .memory import tune_malloc

    tune_malloc()  # before any thread starts: freed session memory goes back to the system
    app = create_app(data_dir=data_dir, token=tok, scheduler=scheduler, limits=limits,
                     hosts=bound_hosts(host, allow_hosts), allow_origins=allow_origins)
    shown = "127.0.0.1" if host in ("0.0.0.0", "::") else host
    url = f"http://{shown}:{port}/" + (f"?token={tok}" if tok else "")
    print(f"basinviz serving at {url}", file=sys.stderr, flush=True)
    if warmup:
        import threading

        threading.Thread(target=_background_warmup, name="basinviz-warmup", daemon=True).start()
    uvicorn.run(app, host=host, port=port, log_level=log_level, ws_max_size=Limits().max_message_bytes * 4,
                timeout_graceful_shutdown=SHUTDOWN_GRACE)
    _exit_when_idle(SHUTDOWN_GRACE)


def _exit_when_idle(grace: float) -> None:
    """After uvicorn stopped: give session threads ``grace`` seconds to notice their cancel flags,
    then end the process even if one is still inside a long kernel call (``os._exit``; the store
    is SQLite WAL, each batch committed in one transaction, so nothing committed is lost)."""
    import os
    import threading
    import time

    from ..classify.compile_worker import kill_children

    kill_children()
    deadline = time.monotonic() + grace
    for t in threading.enumerate():
        if t is not threading.current_thread() and not t.daemon:
            t.join(max(0.0, deadline - time.monotonic()))
    if any(t.is_alive() and not t.daemon for t in threading.enumerate() if t is not threading.current_thread()):
        sys.stderr.flush()
        sys.stdout.flush()
        os._exit(0)


def run_from_args(args: argparse.Namespace) -> int:
    limits = Limits(max_level=args.max_level, max_sessions=args.max_sessions, max_per_client=args.max_per_client,
                    start_timeout=args.start_timeout, session_memory_mb=args.session_memory,
                    resume_seconds=args.resume_seconds, kernel_modules=args.kernel_modules,
                    memory_ceiling_mb=args.memory_ceiling, ack_window_frames=args.ack_window,
                    stall_seconds=args.stall_seconds)
    serve(host=args.host, port=args.port, data_dir=args.data_dir, scheduler=args.scheduler, token=args.token,
          warmup=getattr(args, "warmup", True), limits=limits, allow_origins=args.allow_origin,
          allow_hosts=args.allow_host)
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="basinviz serve", description="serve the basinviz web app")
    add_serve_arguments(p)
    return run_from_args(p.parse_args(argv))
