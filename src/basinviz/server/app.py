"""The FastAPI application: static client, REST endpoints, one session per WebSocket (§5)."""
from __future__ import annotations

import asyncio
import functools
from contextlib import asynccontextmanager
import io
import json
import os
from concurrent.futures import ThreadPoolExecutor
from http.cookies import SimpleCookie
from pathlib import Path
from urllib.parse import parse_qs

import numpy as np
from fastapi import FastAPI, HTTPException, Request, WebSocket
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles

from .. import __version__
from ..octree.pattern_cache import save_pattern_cache
from ..store import Store
from ..systems import set_module_cache_size
from .analysis_api import add_analysis_routes
from .limits import Limits
from .memory import breakdown, drop_caches, rss_bytes, trim
from .security import (COOKIE, content_disposition, header_text, host_ok, normalize_origin, origin_ok,
                       token_ok)
from .session import Session

STATIC = Path(__file__).resolve().parent.parent / "web" / "static"


class AccessGate:
    """ASGI middleware in front of every HTTP and WebSocket request (docs/SECURITY.md):
    the ``Host`` must name this server (DNS rebinding), a browser's ``Origin`` must be this
    server or an allowed one (cross-site pages), and the token must be present (if one is set).
    Headers are decoded as ISO-8859-1, so no byte sequence can make the gate fail."""

    def __init__(self, app, token: str | None, *, hosts: frozenset[str] | None = None,
                 origins: frozenset[str] = frozenset()):
        self.app = app
        self.token = token
        self.hosts = hosts
        self.origins = frozenset(normalize_origin(o) for o in origins)

    async def __call__(self, scope, receive, send):
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        headers = {header_text(k).lower(): header_text(v) for k, v in scope.get("headers", [])}
        if not host_ok(headers.get("host"), self.hosts):
            return await self._refuse(scope, send, 421, "host not allowed: this server answers to "
                                      + ", ".join(sorted(self.hosts or ())))
        if not origin_ok(headers.get("origin"), host=headers.get("host"), scheme=scope.get("scheme", "http"),
                         allowed=self.origins):
            return await self._refuse(scope, send, 403, f"origin {headers['origin']!r} not allowed "
                                      "(same origin only; start the server with --allow-origin to add one)")
        if self.token is None:
            return await self.app(scope, receive, send)
        qs = header_text(scope.get("query_string", b""))
        q = parse_qs(qs).get("token", [None])[0]
        cookie = None
        if "cookie" in headers:
            c = SimpleCookie()
            try:
                c.load(headers["cookie"])
                cookie = c[COOKIE].value if COOKIE in c else None
            except Exception:
                cookie = None
        if token_ok(self.token, query=q, header=headers.get("authorization"), cookie=cookie):
            if scope["type"] == "http" and q is not None:
                async def send_with_cookie(msg):
                    if msg["type"] == "http.response.start":
                        msg = dict(msg)
                        msg["headers"] = list(msg.get("headers", [])) + [
                            (b"set-cookie", f"{COOKIE}={self.token}; HttpOnly; SameSite=Strict; Path=/".encode())]
                    await send(msg)
                return await self.app(scope, receive, send_with_cookie)
            return await self.app(scope, receive, send)
        await self._refuse(scope, send, 401, "access token required: open the URL printed by 'basinviz serve' "
                                             "(…/?token=…) or send 'Authorization: Bearer <token>'")

    @staticmethod
    async def _refuse(scope, send, status: int, message: str) -> None:
        if scope["type"] == "websocket":  # closed before the handshake: the browser sees a failed connection
            await send({"type": "websocket.close", "code": 1008, "reason": message[:120]})
            return
        body = json.dumps({"error": message}).encode()
        await send({"type": "http.response.start", "status": status,
                    "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})


def create_app(*, data_dir: str | os.PathLike | None = None, token: str | None = None,
               limits: Limits | None = None, scheduler: str | None = None, workers: int | None = None,
               hosts: frozenset[str] | None = None, allow_origins=()) -> FastAPI:
    """Build the app. ``token=None`` means no token (only sensible on loopback); ``hosts``: the
    ``Host`` names accepted (``None``: any; ``serve`` passes the bound names); ``allow_origins``:
    browser origins accepted besides the server's own."""
    limits = limits or Limits()
    set_module_cache_size(limits.kernel_modules)  # the loaded-kernel LRU (systems.codegen)
    store = Store(data_dir)
    sessions: dict[str, Session] = {}

    @asynccontextmanager
    async def lifespan(_app):
        yield
        for s in list(sessions.values()) + list(_closing):
            s.close()
        pool.shutdown(wait=False, cancel_futures=True)
        if executor is not None and executor._ex is not None:
            executor._ex.close()
        try:  # keep the transition topologies this server built (octree/pattern_cache.py)
            save_pattern_cache()
        except Exception as e:  # noqa: BLE001 — a cache is never worth failing a shutdown
            print(f"basinviz: could not save the pattern cache: {e}")

    app = FastAPI(title="basinviz", version=__version__, lifespan=lifespan)
    pool = ThreadPoolExecutor(max_workers=workers or max(2, (os.cpu_count() or 2)), thread_name_prefix="basinviz")
    _closing: set = set()  # sessions whose threads may still run (removed when they are idle)
    app.state.store = store
    app.state.sessions = sessions
    app.state.limits = limits
    app.state.scheduler = scheduler
    app.state.pool = pool
    executor = _LazyDask(scheduler) if scheduler else None

    add_analysis_routes(app, pool=pool, store=store, executor=executor)

    @app.get("/api/health")
    def health(memory: bool = False):
        extra = {"memory": breakdown()} if memory else {}  # where the memory is (server/memory.py)
        return {**extra, "status": "ok", "version": __version__, "sessions": sum(1 for s in list(sessions.values()) if not s.detached),
                "detached": sum(1 for s in list(sessions.values()) if s.detached),
                "busy": sum(1 for s in set(sessions.values()) | set(_closing) if s.busy),
                "stalled": sum(1 for s in list(sessions.values()) if s.client_stalled),
                "acking": sum(1 for s in list(sessions.values()) if s.window.active),  # flow control (flow.py)
                "window_full": sum(1 for s in list(sessions.values()) if s.window.full),
                "closing": len(set(_closing) - set(sessions.values())),  # ended; threads, save, trim still running
                "rss_mb": round(rss_bytes() / 2 ** 20, 1),
                "held_mb": round(sum(s.session_nbytes() for s in list(sessions.values())) / 2 ** 20, 1),
                "max_sessions": limits.max_sessions, "store": str(store.path)}

    @app.get("/api/systems")
    def systems():
        return {"systems": list_systems_json()}

    def _session(sid: str) -> Session:
        s = sessions.get(sid)
        if s is None or s.engine is None:
            raise HTTPException(404, f"no active session {sid!r} with a started system")
        return s

    @app.get("/api/session/{sid}/model.{fmt}")
    async def export_model(sid: str, fmt: str):
        if fmt not in ("glb", "ply"):
            raise HTTPException(400, f"unknown model format {fmt!r}; use glb or ply")
        s = _session(sid)

        def build():
            with s.engine_lock:
                if fmt == "glb":  # with the system, parameters and attractor names in the glTF extras
                    return glb_bytes(s.engine.mesh(), s.engine.catalog(), s.engine.describe())
                return s.engine.export(fmt)
        data = await asyncio.get_running_loop().run_in_executor(pool, build)
        name = f"{s.engine.describe()['system']}.{fmt}"
        mt = "model/gltf-binary" if fmt == "glb" else "application/octet-stream"
        return Response(data, media_type=mt, headers={"content-disposition": content_disposition(name)})

    @app.post("/api/session/{sid}/figure.html")
    async def save_figure(sid: str, request: Request):
        """The one-file figure (basinviz.figure) of the session's current model; body: {"view": viewState}."""
        from ..figure import FigureError, check_view, figure_html

        s = _session(sid)
        raw = await request.body()
        if len(raw) > 2 * 65536:
            raise HTTPException(413, "figure request body too large")
        try:
            body = json.loads(raw) if raw.strip() else {}
            if not isinstance(body, dict):
                raise ValueError("the body must be a JSON object {\"view\": …}")
            view = check_view(body.get("view"))
        except ValueError as e:
            raise HTTPException(400, f"bad figure request: {e}") from None

        def build():
            with s.engine_lock:
                return figure_html(s.engine.refiner, view=view)
        try:
            page = await asyncio.get_running_loop().run_in_executor(pool, build)
        except FigureError as e:
            raise HTTPException(409, str(e)) from None
        name = f"{s.engine.describe()['system']}-figure.html"
        return Response(page, media_type="text/html; charset=utf-8",
                        headers={"content-disposition": content_disposition(name)})

    @app.get("/api/session/{sid}/slice.{fmt}")
    def export_slice(sid: str, fmt: str):
        if fmt not in ("png", "npy"):
            raise HTTPException(400, f"unknown slice format {fmt!r}; use png or npy")
        s = _session(sid)
        if s.last_slice is None:
            raise HTTPException(404, "no slice computed in this session yet")
        meta, labels = s.last_slice
        if fmt == "npy":
            buf = io.BytesIO()
            np.save(buf, labels)
            data, mt = buf.getvalue(), "application/octet-stream"
        else:
            data, mt = slice_png(labels, s.engine.catalog()), "image/png"
        kind = "preview" if meta.get("preview") else "slice"
        name = f"{kind}-axis{meta['axis']}-{meta['at']:.3f}.{fmt}"
        return Response(data, media_type=mt, headers={"content-disposition": content_disposition(name)})

    @app.websocket("/ws")
    async def ws_endpoint(ws: WebSocket):
        refuse = None
        peer = ws.client.host if ws.client else None
        old = _resumable(ws)
        if old is not None:  # a client whose connection dropped: its session goes on (Session.reattach)
            q = ws.query_params
            await old.reattach(ws, generation=_int(q.get("generation")), stream=_int(q.get("stream")),
                               frames=_int(q.get("frames")))
            return
        if len(sessions) >= limits.max_sessions:
            refuse = f"too many sessions: the server limit is {limits.max_sessions}"
        elif peer is not None and sum(1 for o in sessions.values() if o.peer == peer) >= limits.max_per_client:
            refuse = f"too many sessions from {peer}: the per-client limit is {limits.max_per_client}"
        if refuse:
            await ws.accept()
            await ws.send_text(json.dumps({"type": "error", "fatal": True, "message": refuse}))
            await ws.close(code=1013)
            return
        s = Session(ws, store=store, limits=limits, registry=sessions, executor=executor, peer=peer,
                    on_closed=_closed)
        _closing.add(s)  # until its threads are idle (Session.close → on_closed)
        await s.run()

    def _closed(s: Session) -> None:
        """A session's threads are idle and its memory trimmed; the last one trims once more (what
        other sessions freed meanwhile: their release threads ran concurrently)."""
        _closing.discard(s)
        if not _closing and not sessions:
            drop_caches()  # nothing refines now: the memo caches go, and what they pinned is trimmed
        if not _closing:
            trim()

    def _resumable(ws: WebSocket):
        """The session a ``/ws?resume=<id>&key=<resume key>`` connection resumes, or None (then it
        starts a new session, as after a server restart)."""
        import secrets

        q = ws.query_params
        s = sessions.get(q.get("resume") or "")
        if s is None or s.closed or not secrets.compare_digest(str(q.get("key") or ""), s.resume_key):
            return None
        return s

    @app.get("/")
    def index():
        return FileResponse(STATIC / "index.html", headers={"cache-control": "no-cache"})

    if STATIC.is_dir():
        app.mount("/static", StaticFiles(directory=STATIC), name="static")

    gated = AccessGate(app, token, hosts=hosts, origins=frozenset(allow_origins))
    gated.state = app.state  # convenient for tests
    gated.fastapi = app
    return gated


def _int(v) -> int:
    """A query parameter as an int (-1 when missing or malformed: the resume then resyncs)."""
    try:
        return int(v)
    except (TypeError, ValueError):
        return -1


class _LazyDask:
    """One ``DaskExecutor`` per app, connected on first use (``--scheduler tcp://…``)."""

    def __init__(self, address: str):
        self.address = address
        self._ex = None

    def get(self):
        if self._ex is None:
            from ..classify import DaskExecutor

            self._ex = DaskExecutor(self.address)
        return self._ex


def glb_bytes(mesh, catalog: list[dict], described: dict) -> bytes:
    """A GLB of the session's model whose scene ``extras`` name the system, its parameters, domain, variables
    and attractors (mesh.export)."""
    import tempfile

    from ..mesh import export_mesh

    meta = {"generator": "basinviz", "system": described.get("system"), "kind": described.get("kind"),
            "parameters": {k: float(v) for k, v in (described.get("params") or {}).items()},
            "domain": described.get("domain"), "variables": described.get("variables"),
            "max_level": described.get("max_level"),
            "attractors": [{"label": int(a["id"]), "kind": a.get("kind"), "name": a.get("description") or a.get("kind"),
                            "color": a.get("color")} for a in catalog]}
    with tempfile.TemporaryDirectory() as d:
        path = export_mesh(mesh, f"{d}/model.glb", catalog=catalog, metadata=meta)
        return path.read_bytes()


def slice_png(labels: np.ndarray, catalog: list[dict]) -> bytes:
    """Colour a label image with the catalog colours, others from the shared palette (row 0 at the bottom:
    v grows upward)."""
    from PIL import Image

    from .. import palette

    present = np.unique(labels)
    lut = np.zeros((70000, 3), np.uint8)
    for k in present:
        lut[int(k)] = palette.rgb(int(k))
    for a in catalog:
        lut[a["id"]] = palette.hex_rgb(a["color"])
    img = lut[labels.astype(np.int64)][::-1]
    buf = io.BytesIO()
    Image.fromarray(img, "RGB").save(buf, format="PNG")
    return buf.getvalue()


@functools.lru_cache(maxsize=1)
def _systems_cached() -> tuple:
    return tuple(_list_systems())


def list_systems_json() -> list[dict]:
    """Built-in systems with their parameters (built once per process)."""
    return [dict(s) for s in _systems_cached()]


def _list_systems() -> list[dict]:
    from ..systems import list_systems, system

    out = []
    for name in list_systems():
        out.append(describe_spec(system(name)))
    return out


def describe_spec(spec) -> dict:
    params = [p.to_dict() for p in spec.params]
    for p in params:
        p["value"] = spec.param_values.get(p["name"], p["default"])
    return {"name": spec.name, "kind": spec.kind, "params": params,
            "aliases": [[a, list(t)] for a, t in getattr(spec, "aliases", ())],
            "variables": list(getattr(spec, "variables", ("x", "y", "z"))),
            "domain": [list(spec.domain[0]), list(spec.domain[1])],
            "equations": list(getattr(spec, "equations", ())),
            "doc": getattr(spec, "description", ""), "source": getattr(spec, "source", "")}
