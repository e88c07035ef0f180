"""Tables as ``pandas.DataFrame`` (pandas is optional: ``pip install 'basinviz[pandas]'``)."""
from __future__ import annotations


def pandas():
    """The pandas module, or an ImportError saying how to install it."""
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("this table needs pandas, which is not installed: pip install 'basinviz[pandas]'") from None
    return pd


def fractions_frame(fractions: dict, catalog=None):
    """Volume fraction per label (``{label: fraction}``) as a DataFrame indexed by ``label`` with
    columns ``name`` (the attractor's description, or the special region: diverged, unresolved),
    ``kind`` (fixed point, k-cycle, …, or ``special``), ``fraction`` and ``color`` (``#rrggbb``, the
    palette of the web client and the exports)."""
    from . import palette
    from .labels import SPECIAL_NAMES

    pd = pandas()
    rows = []
    by_id = {a.id: a for a in getattr(catalog, "attractors", ()) or ()}
    for label, frac in sorted(fractions.items()):
        label = int(label)
        a = by_id.get(label)
        if a is not None:
            name, kind, color = a.describe(), a.kind, a.color
        else:
            name = SPECIAL_NAMES.get(label, f"label {label}")
            kind, color = ("special" if label < 0 else "attractor"), palette.color(label)
        rows.append({"label": label, "name": name, "kind": kind, "fraction": float(frac), "color": color})
    return pd.DataFrame(rows, columns=["label", "name", "kind", "fraction", "color"]).set_index("label")
