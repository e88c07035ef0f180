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


# ---- origins, hosts, headers (issue 14) ----------------------------------------------------

def header_text(raw: bytes) -> str:
    """A header name or value as text: ISO-8859-1 (RFC 9110 §5.5), so any byte sequence decodes."""
    return raw.decode("latin-1")


def split_host(host: str) -> str:
    """The name part of a ``Host`` header value (no port, no IPv6 brackets), lower-case."""
    h = host.strip().lower()
    if h.startswith("["):
        return h[1:h.find("]")] if "]" in h else h[1:]
    return h.rsplit(":", 1)[0] if h.count(":") == 1 else h


def bound_hosts(bind: str, extra=()) -> frozenset[str] | None:
    """Host names a server bound to ``bind`` answers to (DNS-rebinding guard); ``None`` = any
    (a wildcard bind, ``0.0.0.0`` / ``::``, where the token is what protects the server)."""
    b = split_host(bind) if not bind.startswith("[") else bind.strip("[]").lower()
    if b in ("0.0.0.0", "::", "") and not extra:
        return None
    names = {b, *(split_host(e) for e in extra)} - {"0.0.0.0", "::", ""}
    if is_loopback(b):
        names |= {"localhost", "127.0.0.1", "::1"}
    return frozenset(names)


def host_ok(host: str | None, allowed: frozenset[str] | None) -> bool:
    """Whether a request's ``Host`` header names this server (always true when ``allowed`` is None)."""
    if allowed is None:
        return True
    return host is not None and split_host(host) in allowed


def normalize_origin(origin: str) -> str:
    """``scheme://host[:port]`` lower-case, without a trailing slash (how browsers send ``Origin``)."""
    return origin.strip().rstrip("/").lower()


def origin_ok(origin: str | None, *, host: str | None, scheme: str, allowed: frozenset[str] = frozenset()) -> bool:
    """Same-origin policy for requests that carry ``Origin`` (browsers always do for WebSockets):
    the origin must be this server (``scheme://Host``) or in ``allowed`` (``--allow-origin``).
    Requests without ``Origin`` (command-line clients) pass; ``Origin: null`` does not."""
    if origin is None:
        return True
    o = normalize_origin(origin)
    if o in allowed or "*" in allowed:
        return True
    if host is None:
        return False
    web = {"ws": "http", "wss": "https"}.get(scheme, scheme)
    return o == f"{web}://{host.strip().lower()}"


def content_disposition(filename: str, *, kind: str = "attachment") -> str:
    """An RFC 6266 ``Content-Disposition`` value: an ASCII ``filename`` fallback (quotes, controls
    and non-ASCII replaced by ``_``) and the exact name as ``filename*=UTF-8''…`` (RFC 8187)."""
    from urllib.parse import quote

    fallback = "".join(c if 32 <= ord(c) < 127 and c not in '"\\' else "_" for c in filename) or "download"
    return f"{kind}; filename=\"{fallback}\"; filename*=UTF-8''{quote(filename, safe='')}"
