"""Render a cutting plane (§4) to a PNG: basin colours, axis ticks and labels, a legend."""
from __future__ import annotations

import numpy as np


def _font(size):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def _ticks(lo: float, hi: float, n: int = 6) -> np.ndarray:
    span = hi - lo
    raw = span / max(1, n - 1)
    mag = 10 ** np.floor(np.log10(raw))
    step = min((m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw), default=raw)
    t0 = np.ceil(lo / step - 1e-9) * step
    return np.arange(t0, hi + 1e-9 * span, step)


def _fmt(v: float) -> str:
    s = f"{v:.4g}"
    return "0" if s in ("-0", "0") else s


def slice_image(result, *, colors: dict[int, tuple[int, int, int]] | None = None, min_size: int = 512,
                title: str | None = None):
    """A PIL image of a :class:`~basinviz.classify.SliceResult` (v grows upwards)."""
    from PIL import Image, ImageDraw

    labels = np.asarray(result.labels)
    m, n = labels.shape
    present = [int(v) for v in np.unique(labels)]
    cat = result.catalog
    colors = dict(colors or {})
    for lab, rgb in cat.colors_rgb(present).items():
        colors.setdefault(lab, rgb)
    lut_keys = np.array(sorted(colors))
    lut = np.array([colors[k] for k in lut_keys], np.uint8)
    rgb = lut[np.searchsorted(lut_keys, labels)]
    img = Image.fromarray(rgb[::-1])  # row 0 of the array is v[0]: put it at the bottom
    scale = max(1, int(np.ceil(min_size / max(m, n))))
    if scale > 1:
        img = img.resize((n * scale, m * scale), Image.NEAREST)
    pw, ph = img.size
    fs = 14
    font, small = _font(fs), _font(fs - 2)
    left, bottom, top = 70, 55, 36 if title else 14
    fr = result.fractions()
    legend = [(lab, f"{cat.describe(lab)}  {100 * fr.get(lab, 0):.1f}%") for lab in present]
    dummy = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    lw = max([dummy.textlength(t, font=small) for _, t in legend] + [80]) + 50
    W, H = int(left + pw + 20 + lw), int(top + ph + bottom)
    H = max(H, top + 24 * len(legend) + 40)
    canvas = Image.new("RGB", (W, H), (255, 255, 255))
    canvas.paste(img, (left, top))
    d = ImageDraw.Draw(canvas)
    d.rectangle([left - 1, top - 1, left + pw, top + ph], outline=(0, 0, 0))
    ua, va = getattr(result, "names_uv", result.axes_uv)
    u, v = result.u, result.v
    for t in _ticks(u[0], u[-1]):
        x = left + (t - u[0]) / (u[-1] - u[0]) * (pw - 1)
        d.line([x, top + ph, x, top + ph + 5], fill=(0, 0, 0))
        d.text((x, top + ph + 8), _fmt(t), fill=(0, 0, 0), font=small, anchor="mt")
    for t in _ticks(v[0], v[-1]):
        y = top + ph - 1 - (t - v[0]) / (v[-1] - v[0]) * (ph - 1)
        d.line([left - 6, y, left - 1, y], fill=(0, 0, 0))
        d.text((left - 9, y), _fmt(t), fill=(0, 0, 0), font=small, anchor="rm")
    d.text((left + pw / 2, top + ph + 30), ua, fill=(0, 0, 0), font=font, anchor="mt")
    d.text((14, top + ph / 2), va, fill=(0, 0, 0), font=font, anchor="lm")
    if title:
        d.text((left, 10), title, fill=(0, 0, 0), font=font)
    x0 = left + pw + 20
    d.text((x0, top), f"{getattr(result, 'name_axis', result.axis)} = {_fmt(result.at)}", fill=(0, 0, 0), font=font)
    for k, (lab, text) in enumerate(legend):
        y = top + 28 + 24 * k
        d.rectangle([x0, y, x0 + 16, y + 16], fill=colors[lab], outline=(0, 0, 0))
        d.text((x0 + 24, y + 8), f"{lab}: {text}", fill=(0, 0, 0), font=small, anchor="lm")
    return canvas


def save_slice_png(result, path, **kw) -> None:
    """Write :func:`slice_image` of ``result`` to ``path`` (PNG)."""
    slice_image(result, **kw).save(path, format="PNG")
