"""System files: a system given to the command line as a built-in name, a file or ``-`` (stdin).

Two file forms (docs/SYSTEMS.md, "System files"):

* the **text form** of the web editor (``x' = …`` lines, ``name = …`` definitions, ``#`` comments)
  with optional header comments that carry what the editor's other fields hold::

      # kind: flow
      # name: lorenz-like
      # variables: x y z
      # param rho = 28 in [0, 100]       (range optional: [-1e12, 1e12] as in the web editor)
      # domain: -30 -30 0 30 30 50       (XLO YLO ZLO XHI YHI ZHI)
      # set dt = 0.005                   (a classifier setting, docs/CLASSIFY.md)

* **JSON**: a ``SystemSpec.to_json()`` object, the server's ``custom`` object or ``start`` message
  (``{"kind", "equations": "…", "params": {…}, "domain"}``), the web app's link state, or the
  "Copy link" URL itself (``…#s=…``).

Expressions are checked by :func:`.expr.parse_text` / :func:`.spec.SystemSpec` (no second parser);
errors are :class:`SystemFileError` with ``file:line:col: message``. Overrides (``kind``,
``params``, ``domain``) are applied last, with the same validation.
"""
from __future__ import annotations

import ast
import base64
import dataclasses
import json
import math
import os
import re
import sys
import urllib.parse

from .builtins import BUILTINS, builtin
from .expr import ExpressionError, check_spec, parse_text
from .spec import KINDS, ClassifierSettings, Param, SpecError, SystemSpec

__all__ = ["SystemFileError", "load_system", "read_system", "system_text", "DEFAULT_DOMAIN", "PARAM_RANGE"]

DEFAULT_DOMAIN = ((-1.5, -1.5, -1.5), (1.5, 1.5, 1.5))  #: the web editor's default custom domain
PARAM_RANGE = (-1e12, 1e12)  #: range of a parameter declared without one (as the web editor's)
BOX_SETTINGS = ("admissible", "grid_box")


class SystemFileError(SpecError):
    """A system file that cannot be used: ``where`` (file name, plus the JSON field when the text
    sits inside JSON), 1-based ``line``/``col`` when known; ``str()`` is ``where:line:col: message``."""

    def __init__(self, message: str, *, where: str, line: int | None = None, col: int | None = None):
        self.message, self.where, self.line, self.col = message, where, line, col
        pos = "".join(f":{v}" for v in (line, col) if v is not None) if line is not None else ""
        super().__init__(f"{where}{pos}: {message}")


# --------------------------------------------------------------------------- header lines
_DIRECTIVE = re.compile(r"\s*#\s*(?:(name|kind|variables|domain)\s*:|(param|set)\s+(?=[A-Za-z_]\w*\s*=(?!=)))")
_ASSIGN = re.compile(r"\s*([A-Za-z_]\w*)\s*=\s*")
_RANGE = re.compile(r"\s+in\s+\[\s*([^,\]]*?)\s*,\s*([^\]]*?)\s*\]\s*$")


@dataclasses.dataclass
class _Header:
    name: str | None = None
    kind: str | None = None
    variables: tuple[str, ...] | None = None
    params: dict = dataclasses.field(default_factory=dict)  # name -> (Param, line)
    domain: tuple | None = None
    settings: dict = dataclasses.field(default_factory=dict)


def _number(text: str, what: str, fail) -> float:
    try:
        v = float(text)
    except ValueError:
        raise fail(f"{what}: {text.strip()!r} is not a number") from None
    if not math.isfinite(v):
        raise fail(f"{what}: must be finite, got {text.strip()!r}")
    return v


def _numbers(text: str, n: int, what: str, fail) -> list[float]:
    parts = text.replace(",", " ").split()
    if len(parts) != n:
        raise fail(f"{what} needs {n} numbers, got {len(parts)}")
    return [_number(p, what, fail) for p in parts]


def _read_header(text: str, where: str) -> _Header:
    """The ``# key: …`` / ``# param …`` / ``# set …`` lines of a text-form file."""
    h = _Header()
    for lineno, raw in enumerate(text.splitlines(), start=1):
        m = _DIRECTIVE.match(raw)
        if not m:
            continue
        key = m.group(1) or m.group(2)
        body = raw[m.end():]
        col0 = m.end() + (len(body) - len(body.lstrip())) + 1  # 1-based column of the value

        def fail(msg, col=col0):
            return SystemFileError(msg, where=where, line=lineno, col=col)

        value = body.strip()
        if key == "name":
            if not value:
                raise fail("# name: needs a name")
            h.name = value
        elif key == "kind":
            if value not in KINDS:
                raise fail(f"# kind: must be one of {', '.join(KINDS)}, got {value!r}")
            h.kind = value
        elif key == "variables":
            names = value.replace(",", " ").split()
            if len(names) != 3:
                raise fail(f"# variables: needs three names, got {len(names)}")
            h.variables = tuple(names)
        elif key == "domain":
            vals = _numbers(value, 6, "# domain: XLO YLO ZLO XHI YHI ZHI", fail)
            h.domain = _checked_domain(vals, fail)
        else:
            a = _ASSIGN.match(body)
            pname = a.group(1)
            rest = body[a.end():]
            vcol = m.end() + a.end() + 1
            if key == "param":
                if pname in h.params:
                    raise fail(f"parameter {pname!r} declared twice", m.end() + 1)
                r = _RANGE.search(rest)
                lo, hi = PARAM_RANGE
                if r:
                    lo = _number(r.group(1), f"parameter {pname!r}: lo", fail)
                    hi = _number(r.group(2), f"parameter {pname!r}: hi", fail)
                    rest = rest[:r.start()]
                v = _number(rest, f"parameter {pname!r}", lambda msg: fail(msg, vcol))
                try:
                    h.params[pname] = (Param(pname, v, lo, hi), lineno)
                except SpecError as e:
                    raise fail(str(e), m.end() + 1) from None
            else:
                if pname in BOX_SETTINGS:
                    vals = _numbers(rest, 6, f"# set {pname} = XLO YLO ZLO XHI YHI ZHI", lambda msg: fail(msg, vcol))
                    h.settings[pname] = (vals[:3], vals[3:])
                else:
                    v = _number(rest, f"# set {pname}", lambda msg: fail(msg, vcol))
                    h.settings[pname] = int(v) if v.is_integer() and "." not in rest and "e" not in rest.lower() else v
                try:
                    ClassifierSettings.from_dict({**h.settings})
                except SpecError as e:
                    raise fail(str(e), m.end() + 1) from None
    return h


def _checked_domain(vals, fail):
    lo, hi = tuple(vals[:3]), tuple(vals[3:])
    try:
        from .spec import check_domain

        return check_domain((lo, hi))
    except SpecError as e:
        raise fail(str(e)) from None


# --------------------------------------------------------------------------- building a spec
def _used_names(spec: SystemSpec) -> set[str]:
    """Every name the (checked) expressions of ``spec`` refer to."""
    chk = check_spec(spec)
    return {n.id for e in chk.definitions + chk.equations for n in ast.walk(e.tree) if isinstance(n, ast.Name)}


def _expr_error(e: ExpressionError, where: str) -> SystemFileError:
    msg = e.message if e.name is None else f"{e.message} (in {e.name})"
    return SystemFileError(msg, where=where, line=e.line, col=e.col)


def _from_text(text: str, *, where: str, name: str, kind=None, params=None, domain=None, settings=None,
               extra_params=None) -> SystemSpec:
    """A spec from the text form: header lines, then the given fields (JSON), then ``extra_params``
    (command-line ``--param``: new names become parameters if the expressions use them)."""
    h = _read_header(text, where)
    kind = kind or h.kind or "map"
    if kind not in KINDS:
        raise SystemFileError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}", where=where)
    plist = {n: p for n, (p, _) in h.params.items()}
    try:
        for pname, v in (params or {}).items():  # JSON params: defaults of new parameters, or values
            plist[pname] = Param(pname, v, *PARAM_RANGE) if pname not in plist else plist[pname]
    except SpecError as e:
        raise SystemFileError(str(e), where=where) from None
    values = {n: v for n, v in (params or {}).items()}
    extra = dict(extra_params or {})
    new = [n for n in extra if n not in plist]
    for n in new:
        try:
            plist[n] = Param(n, extra[n], *PARAM_RANGE)
        except SpecError as e:
            raise SystemFileError(f"--param {n}: {e}", where=where) from None
    values.update(extra)
    variables = h.variables or ("x", "y", "z")
    try:
        equations, definitions = parse_text(text, kind=kind, variables=variables, params=list(plist))
    except ExpressionError as e:
        raise _expr_error(e, where) from None
    except SpecError as e:
        raise SystemFileError(str(e), where=where) from None
    st = {**h.settings, **(settings or {})}
    try:
        spec = SystemSpec(name=h.name or name, kind=kind, variables=variables, equations=equations,
                          definitions=definitions, params=tuple(plist.values()),
                          domain=domain or h.domain or DEFAULT_DOMAIN, settings=ClassifierSettings.from_dict(st))
        if new:
            unused = [n for n in new if n not in _used_names(spec)]
            if unused:
                raise SpecError(f"unknown parameter(s) {', '.join(map(repr, unused))} for system {spec.name!r}: "
                                "neither declared (`# param NAME = VALUE`) nor used by its expressions; "
                                f"parameters: {', '.join(n for n in plist if n not in unused) or '(none)'}")
        return spec.with_params(**values) if values else spec
    except ExpressionError as e:
        raise _expr_error(e, where) from None
    except SpecError as e:
        bad = next((ln for n, (_, ln) in h.params.items() if f"{n!r}" in str(e) and n not in extra), None)
        raise SystemFileError(str(e), where=where, line=bad, col=1 if bad else None) from None


def _param_string(text: str, where: str) -> dict:
    """The web editor's parameter field ``h = 0.3, a = 0.2`` (``systems.js`` parseCustomParams)."""
    out = {}
    for part in re.split(r"[,;\n]+", text or ""):
        if not part.strip():
            continue
        m = re.fullmatch(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*", part)
        if not m:
            raise SystemFileError(f'parameters: cannot read "{part.strip()}" (expected name = number)', where=where)
        out[m.group(1)] = float(m.group(2))
    return out


def _classifier(d, where) -> dict:
    if d is None:
        return {}
    if not isinstance(d, dict):
        raise SystemFileError("classifier settings must be an object", where=where)
    return {k: v for k, v in d.items() if v is not None and k in ("max_iter", "check_every", "tol", "dt")}


def _json_domain(d, where):
    if d is None:
        return None
    try:
        from .spec import check_domain

        return check_domain(d)
    except SpecError as e:
        raise SystemFileError(str(e), where=where) from None


def _builtin(name, params, domain, settings, where) -> SystemSpec:
    if not isinstance(name, str) or name not in BUILTINS:
        raise SystemFileError(f"unknown system {name!r}; built-ins: {', '.join(BUILTINS)}", where=where)
    spec = builtin(name)
    try:
        if params:
            spec = spec.with_params(**params)
        if domain is not None:
            spec = spec.with_domain(*domain)
        if settings:
            spec = spec.with_settings(**settings)
    except SpecError as e:
        raise SystemFileError(str(e), where=where) from None
    return spec


def _from_json(d, *, where: str, name: str, kind, extra_params) -> tuple[SystemSpec, bool]:
    """A spec from one of the JSON forms; the flag says whether ``kind``/``extra_params`` were applied."""
    if not isinstance(d, dict):
        raise SystemFileError("expected a JSON object describing a system", where=where)
    if d.get("type") == "start" or "mode" in d:  # a start message, or the web app's link state
        link = "mode" in d
        custom = d.get("custom") if not link or d.get("mode") == "custom" else None
        settings = _classifier(d.get("classifier") if link else d.get("settings"), where)
        if custom is None:
            dom = _json_domain(d.get("domain"), where)
            params = d.get("params") or {}
            return _builtin(d.get("system") or "game3d", params, dom, settings, where), False
        if not isinstance(custom, dict):
            raise SystemFileError('"custom" must be an object', where=where)
        eq = custom.get("eq" if link else "equations")
        params = _param_string(custom.get("params"), where) if link else dict(custom.get("params") or {})
        if not link:
            params.update(d.get("params") or {})
        dom = _json_domain(d.get("customDomain") if link else (d.get("domain") or custom.get("domain")), where)
        d = {"kind": custom.get("kind", "map"), "equations": eq, "params": params, "domain": dom,
             "name": custom.get("name") or name, "settings": settings}
    eqs = d.get("equations")
    if isinstance(eqs, list):  # SystemSpec.to_json()
        try:
            return SystemSpec.from_dict(d), False
        except ExpressionError as e:
            raise _expr_error(e, f"{where}: equations") from None
        except SpecError as e:
            raise SystemFileError(str(e), where=where) from None
    if not isinstance(eqs, str):
        raise SystemFileError('not a system: expected "equations" (the text form, or a list as '
                              'SystemSpec.to_json writes), a start message or a basinviz link', where=where)
    params = d.get("params") or {}
    if not isinstance(params, dict) or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                               for v in params.values()):
        raise SystemFileError('"params" must be an object of numbers', where=where)
    spec = _from_text(eqs, where=f"{where}: equations", name=str(d.get("name") or name), kind=kind or d.get("kind"),
                      params=params, domain=_json_domain(d.get("domain"), where),
                      settings=_classifier(d.get("settings"), where), extra_params=extra_params)
    return spec, True


def _link_state(text: str, where: str) -> dict:
    frag = urllib.parse.urlsplit(text.strip()).fragment  # base64 may hold '+': no parse_qs
    s = [part[2:] for part in frag.split("&") if part.startswith("s=")]
    if not s:
        raise SystemFileError("a basinviz link must carry its state after '#s='", where=where)
    try:
        return json.loads(urllib.parse.unquote(base64.b64decode(s[0]).decode("latin-1")))
    except (ValueError, UnicodeDecodeError) as e:
        raise SystemFileError(f"malformed basinviz link state: {e}", where=where) from None


def _checked_options(kind, domain, where: str):
    """The ``--kind`` and ``--domain`` overrides checked before anything is read; returns the domain
    as ``check_domain`` normalises it (or None)."""
    if kind is not None and kind not in KINDS:
        raise SystemFileError(f"--kind must be one of {', '.join(KINDS)}, got {kind!r}", where=where)
    if domain is not None:
        from .spec import check_domain

        try:
            domain = check_domain(domain, "--domain")
        except SpecError as e:
            raise SystemFileError(str(e), where=where) from None
    return domain


def read_system(text: str, *, where: str = "<system>", name: str = "custom", kind: str | None = None,
                params: dict | None = None, domain=None) -> SystemSpec:
    """A spec from the contents of a system file (text form, JSON or a link), then the overrides:
    ``kind`` (``map``/``flow``/``field``), ``params`` (name → value; in the text form a new name
    becomes a parameter if the expressions use it) and ``domain`` ``((lo,lo,lo),(hi,hi,hi))``."""
    domain = _checked_options(kind, domain, where)
    stripped = text.lstrip()
    if stripped.startswith(("http://", "https://")) or stripped.startswith("#s="):
        spec, applied = _from_json(_link_state(stripped if "://" in stripped else "x:" + stripped, where),
                                   where=where, name=name, kind=kind, extra_params=params)
    elif stripped.startswith(("{", "[")):
        try:
            d = json.loads(text)
        except json.JSONDecodeError as e:
            raise SystemFileError(f"malformed JSON: {e.msg}", where=where, line=e.lineno, col=e.colno) from None
        spec, applied = _from_json(d, where=where, name=name, kind=kind, extra_params=params)
    else:
        return _override(_from_text(text, where=where, name=name, kind=kind, extra_params=params), where,
                         domain=domain)
    if applied:
        return _override(spec, where, domain=domain)
    return _override(spec, where, kind=kind, params=params, domain=domain)


def _override(spec: SystemSpec, where: str, *, kind=None, params=None, domain=None) -> SystemSpec:
    try:
        if kind is not None and kind != spec.kind:
            spec = dataclasses.replace(spec, kind=kind)
        if params:
            spec = spec.with_params(**params)
        if domain is not None:
            spec = spec.with_domain(*domain)
    except ExpressionError as e:
        raise _expr_error(e, where) from None
    except SpecError as e:
        raise SystemFileError(str(e), where=where) from None
    return spec


def override(spec: SystemSpec, *, kind=None, params=None, domain=None, where: str = "") -> SystemSpec:
    """``spec`` with the command line's ``--kind``, ``--param`` and ``--domain`` applied (checked)."""
    where = where or spec.name
    domain = _checked_options(kind, domain, where)
    return _override(spec, where, kind=kind, params=params, domain=domain)


def load_system(source: str, *, kind: str | None = None, params: dict | None = None, domain=None,
                stdin=None) -> SystemSpec:
    """``source``: a built-in name, a system file path, or ``-`` (read ``stdin``, default
    ``sys.stdin``). A built-in name wins over a file of that name in the current directory
    (write ``./NAME``). Overrides as in :func:`read_system`."""
    if source == "-":
        text = (stdin or sys.stdin).read()
        return read_system(text, where="<stdin>", kind=kind, params=params, domain=domain)
    if source in BUILTINS:
        return override(builtin(source), kind=kind, params=params, domain=domain, where=source)
    if not os.path.exists(source):
        if os.path.sep in source or os.path.splitext(source)[1]:
            raise SpecError(f"system file {source!r} does not exist")
        raise SpecError(f"unknown system {source!r}: not a built-in ({', '.join(BUILTINS)}) and no such file")
    if os.path.isdir(source):
        raise SystemFileError("is a directory, not a system file", where=source)
    try:
        with open(source, encoding="utf-8") as f:
            text = f.read()
    except UnicodeDecodeError as e:
        raise SystemFileError(f"not a text file ({e.reason} at byte {e.start})", where=source) from None
    stem = os.path.splitext(os.path.basename(source))[0] or "custom"
    return read_system(text, where=source, name=stem, kind=kind, params=params, domain=domain)


# --------------------------------------------------------------------------- writing
def _g(v: float) -> str:
    return repr(float(v)) if not float(v).is_integer() or abs(v) >= 1e16 else f"{float(v):.1f}"


def system_text(spec: SystemSpec) -> str:
    """``spec`` in the text form with header lines: :func:`read_system` of it gives back the same
    spec (same :attr:`SystemSpec.hash`; aliases, description and citation are not carried)."""
    lines = [f"# name: {spec.name}", f"# kind: {spec.kind}"]
    if tuple(spec.variables) != ("x", "y", "z"):
        lines.append(f"# variables: {' '.join(spec.variables)}")
    values = dict(spec.values)
    for p in spec.params:
        rng = "" if (p.lo, p.hi) == PARAM_RANGE else f" in [{_g(p.lo)}, {_g(p.hi)}]"
        lines.append(f"# param {p.name} = {_g(values[p.name])}{rng}")
    lines.append("# domain: " + " ".join(_g(v) for v in (*spec.domain[0], *spec.domain[1])))
    default = ClassifierSettings()
    for f in dataclasses.fields(ClassifierSettings):
        v = getattr(spec.settings, f.name)
        if v == getattr(default, f.name):
            continue
        if f.name in BOX_SETTINGS:
            lines.append(f"# set {f.name} = " + " ".join(_g(x) for x in (*v[0], *v[1])))
        else:
            lines.append(f"# set {f.name} = {v if isinstance(v, int) else _g(v)}")
    return "\n".join(lines) + "\n" + spec.to_text()
