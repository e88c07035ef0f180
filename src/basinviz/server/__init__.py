"""The basinviz web server (§5): FastAPI app, one refinement session per WebSocket.

Public face: :func:`create_app` (ASGI app for tests and embedding) and :func:`serve`
(what ``basinviz serve`` runs).
"""
from .app import create_app
from .limits import Limits
from .security import is_loopback, resolve_token, token_ok
from .serve import serve

__all__ = ["create_app", "serve", "Limits", "is_loopback", "resolve_token", "token_ok"]
