"""Offscreen preview of a :class:`Mesh` as a PNG (numba z-buffer rasteriser + Pillow).

For looking at what the mesher builds (tests, CLI, docs) without a GPU. Flat shading with
the rendering rule of ARCHITECTURE.md: a face seen from its front side shows the ``back``
label's colour, seen from behind the ``front`` label's colour.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .export import label_colors


@njit(cache=True)
def _raster(p2, depth, shade_f, shade_b, facing, W, H, img, zbuf):
    for t in range(p2.shape[0]):
        x0, y0 = p2[t, 0, 0], p2[t, 0, 1]
        x1, y1 = p2[t, 1, 0], p2[t, 1, 1]
        x2, y2 = p2[t, 2, 0], p2[t, 2, 1]
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if area == 0.0:
            continue
        xmin = max(int(np.floor(min(x0, min(x1, x2)))), 0)
        xmax = min(int(np.ceil(max(x0, max(x1, x2)))), W - 1)
        ymin = max(int(np.floor(min(y0, min(y1, y2)))), 0)
        ymax = min(int(np.ceil(max(y0, max(y1, y2)))), H - 1)
        for y in range(ymin, ymax + 1):
            for x in range(xmin, xmax + 1):
                px, py = x + 0.5, y + 0.5
                w0 = ((x1 - px) * (y2 - py) - (x2 - px) * (y1 - py)) / area
                w1 = ((x2 - px) * (y0 - py) - (x0 - px) * (y2 - py)) / area
                w2 = 1.0 - w0 - w1
                if w0 < 0 or w1 < 0 or w2 < 0:
                    continue
                z = w0 * depth[t, 0] + w1 * depth[t, 1] + w2 * depth[t, 2]
                if z < zbuf[y, x]:
                    zbuf[y, x] = z
                    c = shade_f[t] if facing[t] else shade_b[t]
                    img[y, x, 0] = c[0]
                    img[y, x, 1] = c[1]
                    img[y, x, 2] = c[2]


def render_png(mesh, path, *, azimuth=35.0, elevation=25.0, size=(900, 700), catalog=None, hide=(-3,),
               title=None):
    """Render ``mesh`` to ``path`` (PNG). ``hide``: labels whose colour is not drawn (default:
    the outside, so box caps show their label from outside)."""
    from PIL import Image, ImageDraw

    W, H = size
    v = mesh.vertices.astype(np.float64)
    c = (v.min(axis=0) + v.max(axis=0)) / 2
    r = np.linalg.norm(v.max(axis=0) - v.min(axis=0)) / 2 or 1.0
    a, e = np.radians(azimuth), np.radians(elevation)
    fwd = -np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])  # view direction
    right = np.cross(fwd, [0, 0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    q = (v - c) / r
    sx = q @ right
    sy = q @ up
    sz = q @ fwd
    scale = 0.45 * min(W, H)
    p = np.stack([W / 2 + sx * scale, H / 2 - sy * scale], axis=1)
    f = mesh.faces
    n = mesh.normals()
    facing = (n @ fwd) < 0  # seeing the front side
    labels = [int(x) for x in mesh.labels()]
    colors = label_colors(labels, catalog)
    light = -fwd * 0.6 + up * 0.5 + right * 0.3
    light /= np.linalg.norm(light)
    lam = 0.35 + 0.65 * np.abs(n @ light)
    lut_lab = np.array(labels)

    def shade(lab):
        rgb = np.array([colors[int(x)] for x in lut_lab], np.float64)[np.searchsorted(lut_lab, lab)]
        return np.clip(rgb * lam[:, None], 0, 255).astype(np.uint8)

    shade_f, shade_b = shade(mesh.back), shade(mesh.front)
    keep_f = ~np.isin(mesh.back, hide)
    keep_b = ~np.isin(mesh.front, hide)
    keep = np.where(facing, keep_f, keep_b)
    img = np.full((H, W, 3), 245, np.uint8)
    zbuf = np.full((H, W), np.inf)
    idx = np.flatnonzero(keep)
    _raster(p[f[idx]], sz[f[idx]], shade_f[idx], shade_b[idx], facing[idx], W, H, img, zbuf)
    im = Image.fromarray(img)
    if title:
        ImageDraw.Draw(im).text((10, 10), title, fill=(0, 0, 0))
    im.save(path)
    return path
