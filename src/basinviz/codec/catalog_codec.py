"""``catalog`` message (docs/FORMAT.md §3): attractors and special labels as UTF-8 JSON."""
from __future__ import annotations

import json
import math

from .. import palette
from ..labels import SPECIAL_NAMES
from .errors import CodecError
from .framing import T_CATALOG, frame

def catalog_dict(catalog, *, extra: dict | None = None) -> dict:
    """Wire form of an ``AttractorCatalog`` (or an already wire-shaped dict)."""
    if isinstance(catalog, dict) and "attractors" in catalog and "special" in catalog:
        d = dict(catalog)
    else:
        atts = []
        for a in getattr(catalog, "attractors", catalog or []):
            g = (lambda k: a[k]) if isinstance(a, dict) else (lambda k: getattr(a, k))
            pts = [[float(v) for v in p] for p in (g("points").tolist() if hasattr(g("points"), "tolist")
                                                    else g("points"))]
            desc = a.describe() if hasattr(a, "describe") else None
            atts.append({"id": int(g("id")), "kind": str(g("kind")), "period": int(g("period")),
                         "points": pts, "color": str(g("color")),
                         **({"description": desc} if desc else {})})
        colors = dict(palette.SPECIAL_COLORS)
        if hasattr(catalog, "color"):
            for lab in (-1, -2):
                colors[lab] = catalog.color(lab)
        d = {"attractors": atts,
             "special": [{"label": k, "name": SPECIAL_NAMES[k], "color": colors[k]} for k in sorted(SPECIAL_NAMES)]}
    if extra:
        d.update(extra)
    return d


def _check_finite(x, path="catalog"):
    if isinstance(x, float) and not math.isfinite(x):
        raise CodecError(f"{path}: non-finite number cannot be sent")
    if isinstance(x, dict):
        for k, v in x.items():
            _check_finite(v, f"{path}.{k}")
    elif isinstance(x, list):
        for i, v in enumerate(x):
            _check_finite(v, f"{path}[{i}]")


def encode_catalog(catalog, *, extra: dict | None = None) -> bytes:
    """The ``catalog`` message. ``extra``: more top-level JSON fields (e.g. ``domain``)."""
    d = catalog_dict(catalog, extra=extra)
    _check_finite(d)
    return frame(T_CATALOG, json.dumps(d, separators=(",", ":"), allow_nan=False).encode("utf-8"))


def decode_catalog_body(body) -> dict:
    try:
        d = json.loads(bytes(body).decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise CodecError(f"corrupt catalog message: {e}") from None
    if not isinstance(d, dict) or not isinstance(d.get("attractors"), list) or not isinstance(d.get("special"), list):
        raise CodecError("corrupt catalog message: expected an object with 'attractors' and 'special' lists")
    return d
