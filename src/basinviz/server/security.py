"""Safe by default: loopback needs no token; any other bind address requires one.

The token (generated like Jupyter's, or given with ``--token``) is accepted from the
``token`` query parameter, an ``Authorization: Bearer`` header or the ``basinviz_token``
cookie that the server sets after a successful query-token visit, on every HTTP and
WebSocket request.
"""
from __future__ import annotations

import ipaddress
import secrets

COOKIE = "basinviz_token"


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback IPv4/IPv6 addresses (127.0.0.0/8, ::1)."""
    h = host.strip().strip("[]").lower()
    if h == "localhost":
        return True
    try:
        return ipaddress.ip_address(h).is_loopback
    except ValueError:
        return False


def resolve_token(host: str, token: str | None) -> str | None:
    """The token the server must demand: the given one, none on loopback, else a new one."""
    if token:
        return token
    if is_loopback(host):
        return None
    return secrets.token_urlsafe(24)


def token_ok(expected: str | None, *, query: str | None = None, header: str | None = None,
             cookie: str | None = None) -> bool:
    """Whether a request carrying these credentials may pass (constant-time compare)."""
    if expected is None:
        return True
    candidates = [query, cookie]
    if header and header.lower().startswith("bearer "):
        candidates.append(header[7:].strip())
    return any(c is not None and secrets.compare_digest(c.encode(), expected.encode()) for c in candidates)
