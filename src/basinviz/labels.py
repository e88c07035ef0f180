"""Special label values shared by every stage (see docs/ARCHITECTURE.md, "Labels").

Attractors are numbered ``0, 1, 2, …`` canonically by the attractor catalog; the
negative values below are regions too, each with its own surface.
"""
from __future__ import annotations

import numpy as np

LABEL_DTYPE = np.int16

DIVERGED = -1  #: orbit diverged (non-finite, norm above bound) or left the admissible box
UNRESOLVED = -2  #: no attractor recognised within the iteration budget
OUTSIDE = -3  #: outside the domain box (front side of domain-boundary faces)
UNDEFINED = -4  #: "not defined region" of a general cell (§2.2)

SPECIAL_NAMES = {
    DIVERGED: "diverged",
    UNRESOLVED: "unresolved",
    OUTSIDE: "outside",
    UNDEFINED: "not defined",
}
