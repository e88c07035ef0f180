"""The octree's stored classifications packed for a page's own cutting-plane preview (§4).

The one-file figure (``basinviz.figure``) has no server to ask for previews; it ships what
:mod:`.preview` reads — the live leaves and the labels of their sample points — and the page
(``web/src/octree_preview.js``) computes the same preview. Two zlib-compressed members:

- ``levels``: ``uint8`` per live leaf, leaves in Morton order of their origins (x in bit 0); the
  page rebuilds the origins from the levels alone (each leaf advances the Morton index by its volume).
- ``samples``: ``uint8`` per distinct sample point, in the order the points are first met walking the
  leaves in that order, each leaf's points in :func:`.preview._preview`'s ``(a, b, c)`` order (its
  corners and half-step points, the centre skipped; only corners for a finest-level leaf): the label
  ``+ 4``, or ``255`` for a point never classified.
"""
from __future__ import annotations

import zlib

import numpy as np

from .. import lattice

ABSENT = 255
OFFSET = 4  # labels -4 .. 250 fit a byte


def _offsets(size: int) -> np.ndarray:
    """Sample offsets (in half-steps of a leaf of edge ``size``) in the preview's order."""
    n = 3 if size > 1 else 2
    return np.array([(a, b, c) for a in range(n) for b in range(n) for c in range(n)
                     if not (size > 1 and a == b == c == 1)], np.int64)


def preview_data(forest) -> dict:
    """``{levels, samples}`` (zlib bytes) of the forest's live leaves; see the module docstring."""
    N = forest.max_level
    live = forest.live()
    org = forest.org[live].astype(np.int64)
    lev = forest.lev[live].astype(np.int64)
    order = np.argsort(lattice.morton_encode(org[:, 0], org[:, 1], org[:, 2]), kind="stable")
    org, lev = org[order], lev[order]
    size = np.int64(1) << (N - lev)
    fine = size == 1
    pts = np.empty((len(lev), 26, 3), np.int64)
    valid = np.zeros((len(lev), 26), bool)
    o26, o8 = _offsets(2), _offsets(1)
    half = np.where(fine, 1, size // 2)
    pts[~fine] = org[~fine, None, :] + o26[None] * half[~fine, None, None]
    valid[~fine] = True
    pts[fine, :8] = org[fine, None, :] + o8[None]
    valid[fine, :8] = True
    flat = pts[valid]  # row-major: leaf order, then each leaf's sample order
    keys = (flat[:, 0] << 34) | (flat[:, 1] << 17) | flat[:, 2]
    _, first = np.unique(keys, return_index=True)
    keys = keys[np.sort(first)]
    labels = forest.cache.get(keys)
    present = labels != forest.cache.missing
    if present.any() and (labels[present].min() < -OFFSET or labels[present].max() > ABSENT - 1 - OFFSET):
        raise ValueError(f"labels outside [-{OFFSET}, {ABSENT - 1 - OFFSET}] cannot be packed for the preview")
    out = np.where(present, labels.astype(np.int64) + OFFSET, ABSENT).astype(np.uint8)
    return {"levels": zlib.compress(lev.astype(np.uint8).tobytes(), 9), "samples": zlib.compress(out.tobytes(), 9),
            "leaves": int(len(lev)), "points": int(len(keys))}
