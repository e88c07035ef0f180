"""The one label palette: attractor basins and special regions, the same colours in the web client
(sent in the session's ``hello`` message), the CLI's slice PNG (``render.py``), the server's slice PNG
and the mesh exports (``mesh/export.py``).

Basin colours are the colour-blind-safe set of Okabe & Ito, "Color Universal Design" (2008), without
black, followed by three of Tol's schemes (Tol, "Colour Schemes", SRON/EPS/TN/09-002, 2021). The
first nine and the special greys stay at least ΔE 10 (CAM02-UCS) apart under simulated full protan-,
deutan- and tritanopia (Machado et al. 2009; tests/test_palette.py); past ten basins the colours repeat. The special regions are greys of different lightness, so they
read as "not an attractor" for every viewer: diverged mid grey, unresolved white, the not-defined
region of junction cells (§2.2) light grey.
"""
from __future__ import annotations

from .labels import DIVERGED, OUTSIDE, UNDEFINED, UNRESOLVED

#: attractor colours, basin 0, 1, 2, … (cycled past the end); the first four also differ in hue by 35° or more
#: (most systems have a few basins, and hue survives shading)
BASIN_COLORS = (
    "#e69f00",  # orange            (Okabe-Ito)
    "#56b4e9",  # sky blue          (Okabe-Ito)
    "#009e73",  # bluish green      (Okabe-Ito)
    "#cc79a7",  # reddish purple    (Okabe-Ito)
    "#f0e442",  # yellow            (Okabe-Ito)
    "#0072b2",  # blue              (Okabe-Ito)
    "#d55e00",  # vermillion        (Okabe-Ito)
    "#99ddff",  # light blue        (Tol light)
    "#332288",  # indigo            (Tol muted)
    "#882255",  # wine              (Tol muted; apart from the others for normal vision only)
)

#: colours of the special labels (labels.py)
SPECIAL_COLORS = {
    DIVERGED: "#707070",
    UNRESOLVED: "#ffffff",
    OUTSIDE: "#000000",
    UNDEFINED: "#c0c0c0",
}


def color(label: int) -> str:
    """``'#rrggbb'`` of a label: special colour, or basin colour ``label mod 10``."""
    label = int(label)
    if label in SPECIAL_COLORS:
        return SPECIAL_COLORS[label]
    return BASIN_COLORS[label % len(BASIN_COLORS)]


def hex_rgb(hexcol: str) -> tuple[int, int, int]:
    """``'#rrggbb'`` → ``(r, g, b)``."""
    h = hexcol.lstrip("#")
    if len(h) != 6:
        raise ValueError(f"not a #rrggbb colour: {hexcol!r}")
    return tuple(int(h[k:k + 2], 16) for k in (0, 2, 4))


def rgb(label: int) -> tuple[int, int, int]:
    """``(r, g, b)`` of :func:`color`."""
    return hex_rgb(color(label))


def palette_json() -> dict:
    """The palette for the web client: ``{"basins": [...], "special": {"-1": ..., ...}}``."""
    return {"basins": list(BASIN_COLORS), "special": {str(k): v for k, v in SPECIAL_COLORS.items()}}
