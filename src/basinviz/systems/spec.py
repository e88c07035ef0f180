"""System specifications: what to iterate (maps) or integrate (flows), or which label
field to sample (analytic test fields), plus the classifier's settings.

A :class:`SystemSpec` is a small frozen dataclass; every stage receives it unchanged.
Its :attr:`SystemSpec.hash` is a stable content hash of everything that affects labels
(equations, definitions, parameter values, domain, settings) and keys the store.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["SpecError", "Param", "ClassifierSettings", "SystemSpec", "KINDS", "check_domain", "MAX_COORD",
           "MIN_EXTENT", "REL_EXTENT"]

KINDS = ("map", "flow", "field")


class SpecError(ValueError):
    """Invalid system specification: unknown parameter, value out of range, bad domain, ..."""


def _finite(value: Any, what: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise SpecError(f"{what} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise SpecError(f"{what} must be finite, got {v!r}")
    return v


@dataclass(frozen=True)
class Param:
    """A named parameter with its default and allowed closed range ``[lo, hi]``."""

    name: str
    default: float
    lo: float
    hi: float
    doc: str = ""

    def __post_init__(self):
        from .expr import check_identifier

        check_identifier(self.name, what="parameter name")
        lo = _finite(self.lo, f"parameter {self.name!r}: lo")
        hi = _finite(self.hi, f"parameter {self.name!r}: hi")
        d = _finite(self.default, f"parameter {self.name!r}: default")
        if lo > hi:
            raise SpecError(f"parameter {self.name!r}: lo={lo!r} > hi={hi!r}")
        if not lo <= d <= hi:
            raise SpecError(f"parameter {self.name!r}: default {d!r} outside [{lo!r}, {hi!r}]")
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)
        object.__setattr__(self, "default", d)
        object.__setattr__(self, "doc", str(self.doc))

    def to_dict(self) -> dict:
        return {"name": self.name, "default": self.default, "lo": self.lo, "hi": self.hi, "doc": self.doc}


_Box = tuple[tuple[float, float, float], tuple[float, float, float]]


def _box(value: Any, what: str) -> _Box:
    """Validate a box ``((lo,lo,lo),(hi,hi,hi))``: shape (2, 3), finite, lo < hi per axis."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise SpecError(f"{what} must be ((lo, lo, lo), (hi, hi, hi)), got {value!r}") from None
    if arr.shape != (2, 3):
        raise SpecError(f"{what} must have shape (2, 3) = ((lo, lo, lo), (hi, hi, hi)), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise SpecError(f"{what} must be finite, got {arr.tolist()}")
    for axis in range(3):
        if not arr[0, axis] < arr[1, axis]:
            raise SpecError(
                f"{what}: lo must be < hi on every axis; axis {axis} has lo={float(arr[0, axis])!r}, hi={float(arr[1, axis])!r}"
            )
    return (tuple(float(v) for v in arr[0]), tuple(float(v) for v in arr[1]))  # type: ignore[return-value]


MAX_COORD = 1e12  #: largest |coordinate| of a domain corner a front end accepts
MIN_EXTENT = 1e-12  #: smallest domain extent on any axis (absolute) …
REL_EXTENT = 1e-6  #: … and relative to the largest |coordinate| (the lattice needs 2^16 distinct steps)


def check_domain(value: Any, what: str = "domain") -> _Box:
    """A domain a front end accepts (web start message, command line, system files): a valid box
    with corners within ±:data:`MAX_COORD` and a usable extent on every axis."""
    lo, hi = _box(value, what)
    for a, (l, h) in enumerate(zip(lo, hi)):
        if max(abs(l), abs(h)) > MAX_COORD:
            raise SpecError(f"{what} corner coordinates must be within ±{MAX_COORD:g}")
        ext = h - l
        need = max(MIN_EXTENT, REL_EXTENT * max(abs(l), abs(h)))
        if not ext >= need:
            raise SpecError(f"{what} extent on axis {'xyz'[a]} is {ext:g}; it must be at least {need:g} "
                            "(hi > lo with a usable extent)")
    return lo, hi


@dataclass(frozen=True)
class ClassifierSettings:
    """Settings of the long-time classification (consumed by :mod:`basinviz.classify`).

    For flows one "iteration" is one *sample*: ``sample_steps`` integration steps of ``dt``.
    """

    max_iter: int = 2000  #: budget of map iterations (or flow samples) before "unresolved"
    check_every: int = 16  #: iterations between divergence / attractor checks
    diverge_norm: float = 1e6  #: max-norm above which an orbit counts as diverged
    admissible: _Box | None = None  #: leaving this box counts as diverged (None: no box)
    dt: float = 0.01  #: flows: integration step
    sample_steps: int = 10  #: flows: integration steps per sample
    tol: float = 1e-6  #: fixed point / cycle tolerance
    max_period: int = 16  #: longest cycle detected as a k-cycle
    grid_res: int = 64  #: recurrence cell grid, cells per axis
    grid_box: _Box | None = None  #: box of the recurrence grid (None: the domain, enlarged)
    confirm: int = 3  #: consecutive checks near one attractor before labelling

    def __post_init__(self):
        for name in ("max_iter", "check_every", "sample_steps", "max_period", "grid_res", "confirm"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or int(v) < 1:
                raise SpecError(f"classifier setting {name} must be a positive integer, got {v!r}")
            object.__setattr__(self, name, int(v))
        for name in ("diverge_norm", "dt", "tol"):
            v = _finite(getattr(self, name), f"classifier setting {name}")
            if v <= 0:
                raise SpecError(f"classifier setting {name} must be > 0, got {v!r}")
            object.__setattr__(self, name, v)
        if self.diverge_norm > 1e150:  # kernels compare squared norms: keep the square finite
            raise SpecError(f"classifier setting diverge_norm must be <= 1e150, got {self.diverge_norm!r}")
        for name in ("admissible", "grid_box"):
            v = getattr(self, name)
            if v is not None:
                object.__setattr__(self, name, _box(v, f"classifier setting {name}"))

    def to_dict(self) -> dict:
        d = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            d[f.name] = [list(v[0]), list(v[1])] if f.name in ("admissible", "grid_box") and v is not None else v
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "ClassifierSettings":
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise SpecError(f"unknown classifier setting(s) {unknown}; valid: {sorted(known)}")
        return cls(**d)


@dataclass(frozen=True)
class SystemSpec:
    """A dynamical system (``kind='map'|'flow'``) or an analytic label field (``'field'``).

    ``equations`` are the three right-hand sides in the expression language (next state
    for maps, vector field for flows); for ``'field'`` one label expression. ``definitions``
    are ``(name, expression)`` let-bindings evaluated in order before the equations.
    ``values`` holds the current parameter values (missing ones take their defaults).
    ``aliases`` map a convenience name to several parameters (``mu`` → ``mu1, mu2, mu3``);
    they only affect :meth:`with_params`.
    """

    name: str
    kind: str
    equations: tuple[str, ...]
    params: tuple[Param, ...] = ()
    values: tuple[tuple[str, float], ...] = ()
    domain: _Box = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
    settings: ClassifierSettings = field(default_factory=ClassifierSettings)
    variables: tuple[str, str, str] = ("x", "y", "z")
    definitions: tuple[tuple[str, str], ...] = ()
    aliases: tuple[tuple[str, tuple[str, ...]], ...] = ()
    description: str = ""
    source: str = ""

    def __post_init__(self):
        s = object.__setattr__
        if not isinstance(self.name, str) or not self.name.strip():
            raise SpecError(f"system name must be a non-empty string, got {self.name!r}")
        if self.kind not in KINDS:
            raise SpecError(f"kind must be one of {KINDS}, got {self.kind!r}")
        s(self, "variables", tuple(self.variables))
        if len(self.variables) != 3:
            raise SpecError(f"exactly three state variables are needed, got {self.variables!r}")
        s(self, "equations", tuple(str(e) for e in self.equations))
        need = 1 if self.kind == "field" else 3
        if len(self.equations) != need:
            raise SpecError(f"kind {self.kind!r} needs {need} equation(s), got {len(self.equations)}")
        s(self, "definitions", tuple((str(n), str(e)) for n, e in self.definitions))
        params = tuple(p if isinstance(p, Param) else Param(**p) for p in self.params)
        s(self, "params", params)
        names = [p.name for p in params]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise SpecError(f"duplicate parameter name(s) {dup}")
        s(self, "values", self._resolve_values(dict(self.values) if not isinstance(self.values, dict) else self.values))
        s(self, "domain", _box(self.domain, "domain"))
        if isinstance(self.settings, dict):
            s(self, "settings", ClassifierSettings.from_dict(self.settings))
        elif not isinstance(self.settings, ClassifierSettings):
            raise SpecError(f"settings must be ClassifierSettings, got {type(self.settings).__name__}")
        aliases = tuple((str(a), tuple(str(t) for t in targets)) for a, targets in self.aliases)
        for a, targets in aliases:
            bad = [t for t in targets if t not in names]
            if bad or a in names:
                raise SpecError(f"alias {a!r} must name existing parameters and not shadow one; bad: {bad or [a]}")
        s(self, "aliases", aliases)
        s(self, "description", str(self.description))
        s(self, "source", str(self.source))
        # the expressions must pass the checker (raises ExpressionError naming the problem)
        from .expr import check_spec

        check_spec(self)

    # ---- parameters ---------------------------------------------------------------------
    def _resolve_values(self, given: dict) -> tuple[tuple[str, float], ...]:
        by_name = {p.name: p for p in self.params}
        unknown = [k for k in given if k not in by_name]
        if unknown:
            raise SpecError(
                f"unknown parameter(s) {', '.join(map(repr, unknown))} for system {self.name!r}; "
                f"valid: {', '.join(self._valid_names()) or '(none)'}"
            )
        out = []
        for p in self.params:
            v = _finite(given.get(p.name, p.default), f"parameter {p.name!r}")
            if not p.lo <= v <= p.hi:
                raise SpecError(f"parameter {p.name!r} = {v!r} outside its range [{p.lo!r}, {p.hi!r}]")
            out.append((p.name, v))
        return tuple(out)

    def _valid_names(self) -> list[str]:
        return [p.name for p in self.params] + [a for a, _ in self.aliases]

    @property
    def param_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.params)

    @property
    def param_values(self) -> dict[str, float]:
        return dict(self.values)

    def param_array(self) -> np.ndarray:
        """Parameter values as float64[P] in :attr:`param_names` order (the kernels' ``p``)."""
        return np.array([v for _, v in self.values], dtype=np.float64)

    def with_params(self, **kw) -> "SystemSpec":
        """A copy with some parameters changed; aliases set all their targets first."""
        valid = set(self._valid_names())
        unknown = [k for k in kw if k not in valid]
        if unknown:
            raise SpecError(
                f"unknown parameter(s) {', '.join(map(repr, unknown))} for system {self.name!r}; "
                f"valid: {', '.join(self._valid_names()) or '(none)'}"
            )
        vals = dict(self.values)
        alias = dict(self.aliases)
        for k, v in kw.items():
            if k in alias:
                for t in alias[k]:
                    vals[t] = v
        for k, v in kw.items():
            if k not in alias:
                vals[k] = v
        return dataclasses.replace(self, values=tuple(vals.items()))

    def with_domain(self, lo, hi) -> "SystemSpec":
        return dataclasses.replace(self, domain=(tuple(lo), tuple(hi)))

    def with_settings(self, **kw) -> "SystemSpec":
        known = {f.name for f in dataclasses.fields(ClassifierSettings)}
        unknown = sorted(set(kw) - known)
        if unknown:
            raise SpecError(f"unknown classifier setting(s) {unknown}; valid: {sorted(known)}")
        return dataclasses.replace(self, settings=dataclasses.replace(self.settings, **kw))

    def to_text(self) -> str:
        """The expressions in the user text form (``name = …`` definitions, ``x' = …``
        equations or ``label = …``), as accepted by ``system_from_expressions``."""
        lines = [f"{n} = {e}" for n, e in self.definitions]
        if self.kind == "field":
            lines.append(f"label = {self.equations[0]}")
        else:
            lines += [f"{v}' = {e}" for v, e in zip(self.variables, self.equations)]
        return "\n".join(lines) + "\n"

    # ---- serialisation and hash ---------------------------------------------------------
    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "kind": self.kind,
            "variables": list(self.variables),
            "equations": list(self.equations),
            "definitions": [list(d) for d in self.definitions],
            "params": [p.to_dict() for p in self.params],
            "values": [list(v) for v in self.values],
            "domain": [list(self.domain[0]), list(self.domain[1])],
            "settings": self.settings.to_dict(),
            "aliases": [[a, list(t)] for a, t in self.aliases],
            "description": self.description,
            "source": self.source,
        }

    def to_json(self, *, indent: int | None = None) -> str:
        return json.dumps(self.to_dict(), indent=indent, sort_keys=True, allow_nan=False)

    @classmethod
    def from_dict(cls, d: dict) -> "SystemSpec":
        d = dict(d)
        try:
            settings = d.pop("settings", {})
            d["settings"] = ClassifierSettings.from_dict(settings)
            d["params"] = tuple(Param(**p) for p in d.get("params", ()))
            d["values"] = tuple((str(n), v) for n, v in d.get("values", ()))
            d["definitions"] = tuple((str(n), str(e)) for n, e in d.get("definitions", ()))
            d["aliases"] = tuple((str(a), tuple(t)) for a, t in d.get("aliases", ()))
            d["variables"] = tuple(d.get("variables", ("x", "y", "z")))
            d["equations"] = tuple(d["equations"])
            d["domain"] = tuple(tuple(r) for r in d["domain"])
            return cls(**d)
        except (KeyError, TypeError) as exc:
            raise SpecError(f"malformed system specification: {exc}") from None

    @classmethod
    def from_json(cls, text: str) -> "SystemSpec":
        try:
            d = json.loads(text)
        except json.JSONDecodeError as exc:
            raise SpecError(f"malformed system JSON: {exc}") from None
        if not isinstance(d, dict):
            raise SpecError("malformed system JSON: expected an object")
        return cls.from_dict(d)

    def label_dict(self) -> dict:
        """Everything that affects labels (input of :attr:`hash`): not description/source/ranges."""
        return {
            "name": self.name,
            "kind": self.kind,
            "variables": list(self.variables),
            "equations": list(self.equations),
            "definitions": [list(d) for d in self.definitions],
            "values": [list(v) for v in self.values],
            "domain": [list(self.domain[0]), list(self.domain[1])],
            "settings": self.settings.to_dict(),
        }

    @property
    def hash(self) -> str:
        """Stable sha256 hex digest of :meth:`label_dict` as canonical JSON."""
        text = json.dumps(self.label_dict(), sort_keys=True, separators=(",", ":"), allow_nan=False)
        return hashlib.sha256(text.encode("utf-8")).hexdigest()
