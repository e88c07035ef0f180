"""Honest status of a classification: how much is unresolved (label −2), why, and what to change.

A picture whose basins are mostly "unresolved" must not read as finished (issue 15). Every
front end reports the same thing when more than :data:`WARN_FRACTION` of the classified
points are −2: the Python API (:class:`UnresolvedWarning` and the result's ``unresolved``
field), the CLI (a line on stderr, a field in ``--json``) and the web page (a banner beside
"done", built from the same rule in ``web/src/status.js``).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

WARN_FRACTION = 0.01  #: share of unresolved points above which every front end warns

#: how each front end names a classifier setting (``{name}``, ``{value}``)
HOW = {
    "api": "spec.with_settings({name}=…)",
    "cli": "--set {name}=…",
    "web": "the classifier settings ({name})",
}


class UnresolvedWarning(UserWarning):
    """More than :data:`WARN_FRACTION` of the classified points are unresolved (label −2)."""


@dataclass(frozen=True)
class Unresolved:
    """Unresolved share of a result: ``fraction`` of ``total`` classified points (``count``)
    and, when it exceeds :data:`WARN_FRACTION`, a ``message`` naming the likely cause and the
    setting to change (``''`` otherwise)."""

    fraction: float
    count: int
    total: int
    message: str = ""

    @property
    def warn(self) -> bool:
        return self.fraction > WARN_FRACTION

    def to_dict(self) -> dict:
        return {"fraction": self.fraction, "count": self.count, "total": self.total, "warning": self.message or None}


def _settings(spec) -> dict:
    s = getattr(spec, "settings", None)
    return {k: getattr(s, k) for k in ("max_iter", "check_every", "dt", "sample_steps", "tol")
            if s is not None and hasattr(s, k)}


def explain(spec, fraction: float, *, n_attractors: int | None, how: str = "api", total: int | None = None) -> str:
    """The warning text for an unresolved ``fraction`` of ``spec``'s points (see :data:`HOW`)."""
    st = _settings(spec)
    kind = getattr(spec, "kind", "map")
    unit = "samples" if kind == "flow" else "iterations"
    fmt = HOW.get(how, HOW["api"])
    of = f" of the {total:,} classified points" if total else ""
    head = (f"{100 * fraction:.1f} %{of} are unresolved (label -2): their orbits settled on no attractor "
            f"within max_iter = {st.get('max_iter', '?')} {unit}.")
    if n_attractors == 0:
        cause = ("No attractor was found at all: the orbits converge too slowly for the budget, or their "
                 "attractors lie outside the classifier's grid box (the domain enlarged 2x about its centre).")
    else:
        cause = ("Likely cause: slowly converging orbits (weak damping, long transients) or an attractor "
                 "the discovery did not accept.")
    fixes = [fmt.format(name="max_iter", value=st.get("max_iter")) + f" (now {st.get('max_iter', '?')})",
             fmt.format(name="check_every", value=st.get("check_every")) + f" (now {st.get('check_every', '?')})"]
    if kind == "flow":
        fixes.append(fmt.format(name="dt", value=st.get("dt")) + f" (now {st.get('dt', '?')}; a longer sample)")
    return f"{head} {cause} Raise " + ", or ".join(fixes) + "."


def unresolved_status(spec, labels, *, n_attractors: int | None = None, how: str = "api") -> Unresolved:
    """The :class:`Unresolved` share of ``labels`` (int array of classified points)."""
    lab = np.asarray(labels).reshape(-1)
    total = int(lab.size)
    count = int(np.count_nonzero(lab == -2))
    frac = count / total if total else 0.0
    msg = explain(spec, frac, n_attractors=n_attractors, how=how, total=total) if frac > WARN_FRACTION else ""
    return Unresolved(fraction=frac, count=count, total=total, message=msg)


def warn_unresolved(status: Unresolved, *, stacklevel: int = 3) -> None:
    """Emit :class:`UnresolvedWarning` when ``status`` exceeds :data:`WARN_FRACTION`."""
    if status.warn:
        warnings.warn(status.message, UnresolvedWarning, stacklevel=stacklevel)
