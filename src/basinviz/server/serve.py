"""``basinviz serve``: run the app with uvicorn (safe defaults: loopback, token elsewhere)."""
from __future__ import annotations

import argparse
import sys

from .limits import Limits
from .security import is_loopback, resolve_token


def add_serve_arguments(p: argparse.ArgumentParser) -> None:
    """Options of ``basinviz serve`` (shared by the CLI and ``python -m basinviz.server``)."""
    p.add_argument("--host", default="127.0.0.1", help="bind address (default 127.0.0.1; others need a token)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--data-dir", default=None, help="store directory (default $BASINVIZ_DATA or ./data)")
    p.add_argument("--scheduler", default=None, help="Dask scheduler address tcp://host:port for classification")
    p.add_argument("--token", default=None, help="access token (generated when binding to a non-loopback address)")
    p.add_argument("--max-level", type=int, default=Limits.max_level, help="deepest level a session may request")
    p.add_argument("--max-sessions", type=int, default=Limits.max_sessions)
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
          warmup: bool = True) -> None:
    """Start uvicorn; prints the URL (with the token when one is required). With ``warmup`` the
    session kernels are compiled/loaded in a background thread meanwhile (``basinviz.warmup``)."""
    import uvicorn

    from .app import create_app

    tok = resolve_token(host, token)
    if not is_loopback(host) and not tok:
        raise SystemExit("refusing to bind to a non-loopback address without an access token")
    app = create_app(data_dir=data_dir, token=tok, scheduler=scheduler,
                     limits=Limits(max_level=max_level, max_sessions=max_sessions))
    shown = "127.0.0.1" if host in ("0.0.0.0", "::") else host
    url = f"http://{shown}:{port}/" + (f"?token={tok}" if tok else "")
    print(f"basinviz serving at {url}", file=sys.stderr, flush=True)
    if warmup:
        import threading

        threading.Thread(target=_background_warmup, name="basinviz-warmup", daemon=True).start()
    uvicorn.run(app, host=host, port=port, log_level=log_level, ws_max_size=Limits().max_message_bytes * 4)


def run_from_args(args: argparse.Namespace) -> int:
    serve(host=args.host, port=args.port, data_dir=args.data_dir, scheduler=args.scheduler, token=args.token,
          max_level=args.max_level, max_sessions=args.max_sessions, warmup=getattr(args, "warmup", True))
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="basinviz serve", description="serve the basinviz web app")
    add_serve_arguments(p)
    return run_from_args(p.parse_args(argv))
