"""Context-model layout of the ``changes`` and ``tables`` streams (docs/FORMAT.md, "Contexts").

Every context group is a run of 11-bit probabilities inside one array; the offsets below are
computed in this exact order by the JavaScript decoder too (``layout()`` in decoder.js).
"""
from __future__ import annotations

from .rc import UINT_GROUP as UG

MAX_LEVELS = 17
MAX_PALETTE = 4096
MAX_CELL_VERTICES = 256
N_LINES = 24
FREE_LINE = 24
CENTROID_LINE = 25  # a fan centre: rounded mean of the line vertices sharing a triangle with it
DELTA_GROUPS = 18

_SIZES = [
    ("TREE_R", 1088),  # removed-cell tree: is-cell [17 levels * 4 rctx] + non-empty [17 * 3 count * 4 rctx * 5 split]
    ("TREE_A", 1088),  # added-cell tree (rctx: relation of the node to the removed cells)
    ("PAL", UG),  # palette size and label deltas
    ("CKNOWN", 3),  # corner label equals the label already known for that lattice point, ctx min(k, 2)
    ("CINLIST", 4),  # corner label is one of the cell's k labels so far, ctx min(k, 4) - 1
    ("CLIDX", 8 * 8),  # which of them (3-bit tree), ctx k - 1
    ("CPAL", 2 * MAX_PALETTE),  # a new label: palette index tree, ctx (k > 0)
    ("KIND", 2 * 3 * 4 * 4),  # 2-bit tree, ctx (hopt, min(nlab, 3) - 1, previous kind)
    ("MODE", 4),  # implied (1) / explicit (0), ctx kind
    ("VSAME", 4),  # cached position reused, ctx implied*2 + (m != 0)
    ("VDELTA", DELTA_GROUPS * UG),  # sint offset from the segment midpoint, ctx log2(seg)-4
    ("NT", 4 * UG),  # triangles of an explicit cell, ctx kind
    ("VREF", 6 * 8),  # vertex reference (3-bit tree: new, prev v0/v1/v2, index), ctx j + 3*(t>0)
    ("VIDX", 3 * 9 * 256),  # vertex index tree, ctx j, nbits
    ("LINE", 4 * 27 * 32),  # 5-bit tree, ctx (kind, line of the previous new vertex or 26)
    ("MSEL", 24 * 4),  # 2-bit tree, ctx line
    ("FREE", 3 * UG),  # sint free-vertex coordinate relative to the cell origin, ctx axis
    ("TLSAME", 4),  # triangle labels equal the previous triangle's, ctx kind
    ("TLIDX", 2 * 16),  # candidate index tree (4 bits), ctx front/back
    ("TLPAL", 2 * MAX_PALETTE),  # escape: palette index tree, ctx front/back
    ("PLEVEL", 32),  # patch root level, 5-bit tree
    ("PMORTON", 2 * UG),  # patch morton: delta (ctx 0) or absolute (ctx 1)
    ("PFACE", 2 * 8),  # 3-bit tree, ctx (morton delta == 0)
    ("PNT", UG),  # triangles per patch
    ("PREF", 6 * 8),  # vertex reference (3-bit tree: new, prev v0/v1/v2, back), ctx j + 3*has_prev
    ("PBACK", 3 * UG),  # vertex back-reference distance, ctx j
    ("PCOORD", 3 * UG),  # sint coordinate delta, ctx axis
    ("PBSAME", 1),  # back label equals previous triangle's
    ("PFOUT", 1),  # front label is -3 (outside)
    ("PLPAL", 2 * MAX_PALETTE),  # palette index tree, ctx front/back
    ("TREE_X", 17 * 9),  # added tree: is a removed cell re-added as itself? ctx (level, 2 previous answers)
    ("TREE_S", 3 * 128),  # added tree: child of a split cell non-empty, ctx (count, parent-label pattern)
    ("TREE_L", 17 * 2 * 3 * 2),  # removed cells against the live cells: ctx (level, child live, count, previous)  # added tree: is a removed cell re-added as itself? ctx level * 3 + previous such answer
    ("CPRED", 16),  # label equals the parents' first candidate, ctx type * 8 + class (FORMAT.md 4.4)
    ("CPRED2", 16),  # label equals the parents' second candidate, ctx type * 8 + class
    ("OPRES", 12),  # optional sample present (FORMAT.md 4.4 step 1)
    ("OPAL", MAX_PALETTE),  # optional sample label: palette index tree
    ("CEQ", 1),  # transition centroid equals the rule
    ("CDELTA", 3 * UG),  # centroid correction, ctx axis
    ("PGRAN", 16),  # patch coordinate granularity (4-bit tree)
]


def _layout():
    off = {}
    pos = 0
    for name, size in _SIZES:
        off[name] = pos
        pos += size
    return off, pos


OFFSETS, N_PROBS = _layout()
TREE_R = OFFSETS["TREE_R"]
TREE_A = OFFSETS["TREE_A"]
PAL = OFFSETS["PAL"]
KIND = OFFSETS["KIND"]
CKNOWN = OFFSETS["CKNOWN"]
CINLIST = OFFSETS["CINLIST"]
CLIDX = OFFSETS["CLIDX"]
CPAL = OFFSETS["CPAL"]
MODE = OFFSETS["MODE"]
VSAME = OFFSETS["VSAME"]
VDELTA = OFFSETS["VDELTA"]
NT = OFFSETS["NT"]
VREF = OFFSETS["VREF"]
VIDX = OFFSETS["VIDX"]
LINE = OFFSETS["LINE"]
MSEL = OFFSETS["MSEL"]
FREE = OFFSETS["FREE"]
TLSAME = OFFSETS["TLSAME"]
TLIDX = OFFSETS["TLIDX"]
TLPAL = OFFSETS["TLPAL"]
PLEVEL = OFFSETS["PLEVEL"]
PMORTON = OFFSETS["PMORTON"]
PFACE = OFFSETS["PFACE"]
PNT = OFFSETS["PNT"]
PREF = OFFSETS["PREF"]
PBACK = OFFSETS["PBACK"]
PCOORD = OFFSETS["PCOORD"]
PBSAME = OFFSETS["PBSAME"]
PFOUT = OFFSETS["PFOUT"]
PLPAL = OFFSETS["PLPAL"]
TREE_X = OFFSETS["TREE_X"]
TREE_S = OFFSETS["TREE_S"]
TREE_L = OFFSETS["TREE_L"]
CPRED = OFFSETS["CPRED"]
CPRED2 = OFFSETS["CPRED2"]
OPRES = OFFSETS["OPRES"]
OPAL = OFFSETS["OPAL"]
CEQ = OFFSETS["CEQ"]
CDELTA = OFFSETS["CDELTA"]
PGRAN = OFFSETS["PGRAN"]
MAX_TRANSITION_TRIS = 64  # an implied transition cell has at most this many triangles
