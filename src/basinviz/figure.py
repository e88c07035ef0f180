"""The one-file figure: a model as a single self-contained HTML page that opens from disk, no server.

The page holds the client bundle (``web/static/figure_bundle.js``, gzip + base64, unpacked by a few
lines of script with the browser's ``DecompressionStream``), the basinviz stylesheet, and the session
as the web client receives it (§3.3, §5): the ``hello`` palette, ``started``, ``catalog`` and
``progress`` messages and the binary frames of one codec stream (the tables message and the model as
one change set, exactly what a fresh client gets on a resync), plus the octree's leaves and sample
labels for the page's own cutting-plane preview (:mod:`basinviz.octree.preview_data`) and the view
state (camera, cutting plane, legend choices). ``basinviz export FILE.bvz --out figure.html`` and the
web app's "Save figure" write it.
"""
from __future__ import annotations

import base64
import dataclasses
import gzip
import json
from pathlib import Path

import numpy as np

STATIC = Path(__file__).resolve().parent / "web" / "static"
BUNDLE = STATIC / "figure_bundle.js"
CSS = STATIC / "basinviz.css"


class FigureError(RuntimeError):
    """The figure cannot be written (no client bundle built, nothing computed yet)."""


def attractor_rows(catalog) -> list[dict]:
    """The catalog as the wire's ``catalog`` message lists it (id, kind, period, ≤ 64 points, colour, text)."""
    out = []
    if catalog is None:
        return out
    atts = catalog.attractors if hasattr(catalog, "attractors") else [catalog[i] for i in range(len(catalog))]
    for a in atts:
        out.append(dict(id=int(a.id), kind=a.kind, period=int(a.period),
                        points=np.round(np.asarray(a.points)[:64], 6).tolist(), color=a.color,
                        description=a.describe()))
    return out


def session_messages(refiner) -> list[dict]:
    """The messages a fresh client of a session on this refiner's model receives, frames base64-encoded
    (``{"type": "frames", "frames": [...]}``): hello (palette), started, catalog, frames, progress."""
    from . import palette
    from .codec import ChangesEncoder, encode_tables
    from .labels import SPECIAL_NAMES

    r = refiner
    if not r.initialized:
        raise FigureError("nothing to show: the model has not been computed (no refinement step yet)")
    spec, N = r.spec, r.max_level
    steps, emitted = r.steps, r.emitted.copy()
    try:  # a live session's refiner goes on as if nothing happened: its step count and emitted cells stay
        cs = r.full_changeset()
    finally:
        r.steps = steps
        if r.emitted.shape == emitted.shape:
            r.emitted[:] = emitted
    cs = dataclasses.replace(cs, removed=np.zeros(0, np.int64))  # a fresh stream: nothing to remove
    frames = [encode_tables(), ChangesEncoder(max_level=N).encode(cs)]
    triangles = int(cs.triangles.shape[0] + cs.boundary_triangles.shape[0])
    fractions = {str(k): float(v) for k, v in sorted(r.forest.label_volumes().items())}
    lo, hi = spec.domain
    started = {"type": "started", "generation": 1, "system": spec.name, "kind": spec.kind,
               "params": {k: float(v) for k, v in spec.param_values.items()},
               "domain": [[float(v) for v in lo], [float(v) for v in hi]], "variables": list(spec.variables),
               "hash": spec.hash, "max_level": N, "engine": "octree",
               "special": {str(k): v for k, v in SPECIAL_NAMES.items()}}
    level = N if r.done else int(r.upass[~r.udone].min())
    progress = {"type": "progress", "generation": 1, "level": level, "max_level": N,
                "classified": int(r.forest.cache.items()[0].shape[0]), "triangles": triangles, "done": bool(r.done),
                "work": 1.0 if r.done else None, "fractions": fractions}
    return [{"type": "hello", "palette": palette.palette_json()}, started,
            {"type": "catalog", "attractors": attractor_rows(r.catalog)},
            {"type": "frames", "frames": [base64.b64encode(f).decode("ascii") for f in frames]}, progress]


def _title(spec) -> str:
    return f"{spec.name} · " + " ".join(f"{k}={float(v):.4g}" for k, v in spec.param_values.items())


VIEW_KEYS = {"cam", "slice", "boundary", "glyphs", "axes", "legend"}
MAX_VIEW_BYTES = 65536


def check_view(view) -> dict:
    """A view state (``viewer.js`` ``viewState()``: cam, slice, boundary, glyphs, axes, legend) or a
    :class:`ValueError` naming what is wrong."""
    if view is None:
        return {}
    if not isinstance(view, dict):
        raise ValueError(f"view must be an object, got {type(view).__name__}")
    unknown = sorted(set(view) - VIEW_KEYS)
    if unknown:
        raise ValueError(f"view: unknown field(s) {', '.join(unknown)}; known: {', '.join(sorted(VIEW_KEYS))}")
    try:
        n = len(json.dumps(view, allow_nan=False))
    except (TypeError, ValueError) as e:
        raise ValueError(f"view: not plain finite JSON ({e})") from None
    if n > MAX_VIEW_BYTES:
        raise ValueError(f"view: {n} bytes, more than {MAX_VIEW_BYTES}")
    cam = view.get("cam")
    if cam is not None and (not isinstance(cam, list) or len(cam) != 6
                            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in cam)):
        raise ValueError("view.cam must be 6 numbers [px, py, pz, tx, ty, tz]")
    return dict(view)


def figure_data(refiner, *, view: dict | None = None) -> dict:
    """The JSON the page reads: messages, preview data, view state, title."""
    from .octree.preview_data import preview_data

    view = check_view(view)

    pd = preview_data(refiner.forest)
    return {"format": "basinviz-figure", "version": 1, "title": _title(refiner.spec),
            "messages": session_messages(refiner),
            "preview": {"levels": base64.b64encode(pd["levels"]).decode("ascii"),
                        "samples": base64.b64encode(pd["samples"]).decode("ascii")},
            "settings": refiner.settings.to_dict(), "view": view}


_LOADER = """(async () => {
  const b = Uint8Array.from(atob(document.getElementById('bv-code').textContent.trim()), (c) => c.charCodeAt(0));
  const js = await new Response(new Blob([b]).stream().pipeThrough(new DecompressionStream('gzip'))).text();
  const s = document.createElement('script');
  s.textContent = js;
  document.head.appendChild(s);
})().catch((e) => { document.body.textContent = 'basinviz figure: this browser cannot unpack the page (' + e + ')'; });"""


def _script_json(obj) -> str:
    """JSON safe inside a <script> element (no ``</`` and no HTML comment openers)."""
    return json.dumps(obj, separators=(",", ":"), allow_nan=False).replace("</", "<\\/").replace("<!--", "<\\!--")


def figure_html(refiner, *, view: dict | None = None) -> str:
    """The whole page as text (see the module docstring)."""
    import html

    if not BUNDLE.exists():
        raise FigureError(f"the figure client {BUNDLE} is not built (run make setup)")
    code = base64.b64encode(gzip.compress(BUNDLE.read_bytes(), compresslevel=9, mtime=0)).decode("ascii")
    data = figure_data(refiner, view=view)
    css = CSS.read_text(encoding="utf-8") if CSS.exists() else ""
    return ("<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{html.escape(data['title'])} — basinviz figure</title>\n<link rel=\"icon\" href=\"data:,\">\n"
            f"<meta name=\"generator\" content=\"basinviz\">\n<style>\n{css}\n</style>\n</head>\n<body>\n"
            f"<script id=\"bv-data\" type=\"application/json\">{_script_json(data)}</script>\n"
            f"<script id=\"bv-code\" type=\"text/plain\">{code}</script>\n"
            f"<script>\n{_LOADER}\n</script>\n</body>\n</html>\n")


def write_figure(refiner, path, *, view: dict | None = None) -> int:
    """Write the figure page to ``path``; returns its size in bytes."""
    text = figure_html(refiner, view=view)
    b = text.encode("utf-8")
    Path(path).write_bytes(b)
    return len(b)
