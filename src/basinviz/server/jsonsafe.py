"""Server → client JSON that is always valid (RFC 8259 has no NaN or Infinity).

``json.dumps`` writes ``NaN``/``Infinity`` by default, which a browser's ``JSON.parse``
rejects; here non-finite floats (Python floats and numpy scalars/arrays) become ``null``.
"""
from __future__ import annotations

import json
import math

import numpy as np


def finite_or_none(obj):
    """``obj`` with every non-finite float replaced by ``None`` (numpy values made plain)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite_or_none(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_none(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return finite_or_none(obj.tolist())
    if isinstance(obj, np.generic):
        return finite_or_none(obj.item())
    return obj


def dumps(obj) -> str:
    """Compact, strictly valid JSON text of ``obj`` (non-finite numbers → ``null``)."""
    try:
        return json.dumps(obj, separators=(",", ":"), allow_nan=False)
    except (ValueError, TypeError):  # NaN/Infinity somewhere, or numpy values: clean, then write
        return json.dumps(finite_or_none(obj), separators=(",", ":"), allow_nan=False)
