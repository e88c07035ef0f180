"""Numba code generation from checked expression trees, and the on-disk kernel cache.

Source is generated from the trees that passed :func:`.expr.check_spec`, never from raw
text. Generated modules are written to a cache directory (env ``BASINVIZ_CACHE``, default
``~/.cache/basinviz/kernels``) under the sha256 of their source and imported from there,
so numba's ``cache=True`` persists the machine code and a second process does not
recompile. All functions use ``error_model='numpy'``: division by zero gives ±inf/NaN
instead of raising, so diverging orbits become non-finite and are labelled -1.
"""
from __future__ import annotations

import ast
import hashlib
import importlib.util
import math
import os
import re
import sys
import tempfile
import threading
from collections import OrderedDict
from pathlib import Path

import numpy as np

from .expr import CONSTANTS, CheckedSystem, chain_continues, check_spec

__all__ = ["rhs_source", "field_source", "module_source", "load_module", "compile_rhs", "compile_field", "orbit_kernel",
           "cache_dir", "module_path", "JIT_OPTIONS", "evaluate_rhs", "evaluate_field", "module_cache_size",
           "set_module_cache_size", "loaded_modules", "DEFAULT_MODULE_CACHE"]

#: options of every generated function (callers that inline rhs should use error_model='numpy' too)
JIT_OPTIONS = "cache=True, inline='always', error_model='numpy'"

_HEADER = f"""\
import math as _bv_math
import numpy as _bv_np
import numba as _bv_numba


@_bv_numba.njit({JIT_OPTIONS})
def _bv_mod(a, b):
    return a - b * _bv_np.floor(a / b)
"""

_FUNC = {
    "sin": "_bv_math.sin", "cos": "_bv_math.cos", "tan": "_bv_math.tan",
    "arcsin": "_bv_math.asin", "arccos": "_bv_math.acos", "arctan": "_bv_math.atan",
    "arctan2": "_bv_math.atan2", "sinh": "_bv_math.sinh", "cosh": "_bv_math.cosh",
    "tanh": "_bv_math.tanh", "exp": "_bv_math.exp", "log": "_bv_math.log",
    "log10": "_bv_math.log10", "sqrt": "_bv_math.sqrt", "abs": "abs",
    "floor": "_bv_np.floor", "ceil": "_bv_np.ceil", "sign": "_bv_np.sign",
    "mod": "_bv_mod", "min": "min", "max": "max",
}
_BIN = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}
_UN = {ast.USub: "-", ast.UAdd: "+", ast.Not: "not "}
_CMP = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==", ast.NotEq: "!="}


class _Emitter:
    """Turn a checked tree into a Python/numba expression string (nothing else is accepted)."""

    def __init__(self, system: CheckedSystem):
        self.names = {v: f"v_{v}" for v in system.variables}
        self.names.update({p: f"_bv_p[{i}]" for i, p in enumerate(system.params)})
        self.names.update({d.name: f"d_{d.name}" for d in system.definitions})
        self.names.update({c: repr(float(v)) for c, v in CONSTANTS.items()})

    def __call__(self, node, exponent: bool = False) -> str:
        e = self
        if isinstance(node, ast.Expression):
            return e(node.body)
        if isinstance(node, ast.Constant):
            v = node.value
            if exponent and isinstance(v, int) and abs(v) <= 64:
                return str(int(v))  # float ** small int: numba multiplies, exact and fast
            return repr(float(v))
        if isinstance(node, ast.Name):
            return self.names[node.id]
        if isinstance(node, ast.BinOp):
            # a flat chain (a + b - c …) is written flat: no recursion, no nested parentheses
            # (Python's parser allows 200), and the same left-to-right evaluation
            spine = [node]
            while chain_continues(spine[-1], spine[-1].left):
                spine.append(spine[-1].left)
            parts = [e(spine[-1].left)]
            for b in reversed(spine):
                op = _BIN[type(b.op)]
                parts.append(f"{op} {e(b.right, exponent=op == '**')}")
            return "(" + " ".join(parts) + ")"
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, ast.Not):
                return f"((not {e(node.operand)}) * 1.0)"
            return f"({_UN[type(node.op)]}{e(node.operand)})"
        if isinstance(node, ast.Compare):
            parts = [e(node.left)]
            for op, c in zip(node.ops, node.comparators):
                parts += [_CMP[type(op)], e(c)]
            return "((" + " ".join(parts) + ") * 1.0)"  # truth values are the floats 1.0 / 0.0
        if isinstance(node, ast.BoolOp):
            word = " and " if isinstance(node.op, ast.And) else " or "
            return "((" + word.join(f"bool({e(v)})" for v in node.values) + ") * 1.0)"
        if isinstance(node, ast.Call):
            name = node.func.id
            args = [e(a) for a in node.args]
            if name == "where":
                c, a, b = args
                return f"(({a}) * 1.0 if {c} else ({b}) * 1.0)"
            if name in ("min", "max"):
                return f"{name}(" + ", ".join(f"({a}) * 1.0" for a in args) + ")"
            return f"{_FUNC[name]}(" + ", ".join(args) + ")"
        raise TypeError(f"unchecked node {type(node).__name__} reached code generation")  # pragma: no cover


def _body(system: CheckedSystem, emit: _Emitter) -> list[str]:
    lines = []
    for d in system.definitions:
        lines.append(f"    d_{d.name} = {emit(d.tree)}  # {d.name}")
    return lines


def _unparse(tree, limit: int = 400) -> str:
    """The expression as text for a comment (cut after ``limit`` characters; long chains are deep trees)."""
    try:
        text = ast.unparse(tree)
    except RecursionError:
        return "(long expression)"
    return text if len(text) <= limit else text[:limit] + " ..."


def _comment(s: str) -> str:
    """Text safe inside a generated comment or docstring (user names never inject code)."""
    return re.sub(r"[^A-Za-z0-9_.,:;=<>!+\-*/() ]", "_", s)


def rhs_source(spec) -> str:
    """Source of ``rhs(x, y, z, p) -> (fx, fy, fz)`` with its imports and helpers.

    ``p`` is float64[P] in ``spec.param_names`` order. For maps the result is the next
    state, for flows the vector field. Embeddable in other generated kernel modules.
    """
    if spec.kind == "field":
        raise ValueError(f"system {spec.name!r} is a field; use field_source()")
    system = check_spec(spec)
    emit = _Emitter(system)
    args = ", ".join(f"v_{v}" for v in system.variables)
    lines = [_HEADER, "", f"@_bv_numba.njit({JIT_OPTIONS})",
             f"def rhs({args}, _bv_p):",
             f'    """{spec.kind} {_comment(spec.name)}: generated by basinviz.systems.codegen"""']
    lines += _body(system, emit)
    outs = [emit(eq.tree) for eq in system.equations]
    for eq, out in zip(system.equations, outs):
        lines.append(f"    # {eq.name} = {_comment(_unparse(eq.tree))}")
    # ``* 1.0`` makes comparisons (bools) floats; numba's float() rejects bools; exact for floats
    lines.append(f"    return (({outs[0]}) * 1.0, ({outs[1]}) * 1.0, ({outs[2]}) * 1.0)")
    return "\n".join(lines) + "\n"


def field_source(spec) -> str:
    """Source of ``field(x, y, z, p) -> int`` (a label; non-finite values give -1)."""
    if spec.kind != "field":
        raise ValueError(f"system {spec.name!r} is a {spec.kind}, not a field; use rhs_source()")
    system = check_spec(spec)
    emit = _Emitter(system)
    args = ", ".join(f"v_{v}" for v in system.variables)
    lines = [_HEADER, "", f"@_bv_numba.njit({JIT_OPTIONS})",
             f"def field({args}, _bv_p):",
             f'    """field {_comment(spec.name)}: generated by basinviz.systems.codegen"""']
    lines += _body(system, emit)
    lines.append(f"    # label = {_comment(_unparse(system.equations[0].tree))}")
    lines.append(f"    _bv_v = ({emit(system.equations[0].tree)}) * 1.0")
    lines.append("    if not (_bv_v > -32768.5 and _bv_v < 32767.5):")
    lines.append("        return -1")
    lines.append("    return int(_bv_math.floor(_bv_v + 0.5))")
    return "\n".join(lines) + "\n"


_RHS_MANY = f"""

@_bv_numba.njit(cache=True, error_model='numpy')
def rhs_many(pts, _bv_p):
    out = _bv_np.empty((pts.shape[0], 3), dtype=_bv_np.float64)
    for i in range(pts.shape[0]):
        a, b, c = rhs(pts[i, 0], pts[i, 1], pts[i, 2], _bv_p)
        out[i, 0] = a
        out[i, 1] = b
        out[i, 2] = c
    return out


@_bv_numba.njit(cache=True, error_model='numpy')
def orbit(x0, _bv_p, n, flow, dt, sub, escape):
    out = _bv_np.empty((n, 3), dtype=_bv_np.float64)
    x, y, z = x0[0], x0[1], x0[2]
    k = 0
    for i in range(n):
        if flow:
            for s in range(sub):
                a1, b1, c1 = rhs(x, y, z, _bv_p)
                a2, b2, c2 = rhs(x + dt / 2 * a1, y + dt / 2 * b1, z + dt / 2 * c1, _bv_p)
                a3, b3, c3 = rhs(x + dt / 2 * a2, y + dt / 2 * b2, z + dt / 2 * c2, _bv_p)
                a4, b4, c4 = rhs(x + dt * a3, y + dt * b3, z + dt * c3, _bv_p)
                x = x + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
                y = y + dt / 6 * (b1 + 2 * b2 + 2 * b3 + b4)
                z = z + dt / 6 * (c1 + 2 * c2 + 2 * c3 + c4)
        else:
            x, y, z = rhs(x, y, z, _bv_p)
        if not (abs(x) <= escape and abs(y) <= escape and abs(z) <= escape):
            break
        out[k, 0] = x
        out[k, 1] = y
        out[k, 2] = z
        k += 1
    return out[:k]
"""

_FIELD_MANY = f"""

@_bv_numba.njit(cache=True, error_model='numpy')
def field_many(pts, _bv_p):
    out = _bv_np.empty(pts.shape[0], dtype=_bv_np.int16)
    for i in range(pts.shape[0]):
        out[i] = field(pts[i, 0], pts[i, 1], pts[i, 2], _bv_p)
    return out
"""


def module_source(spec) -> str:
    """A complete module for ``spec``: ``rhs`` + ``rhs_many`` (maps, flows) or ``field`` + ``field_many``."""
    head = f"# generated by basinviz.systems.codegen for {_comment(spec.name)} ({spec.kind}); do not edit\n"
    if spec.kind == "field":
        return head + field_source(spec) + _FIELD_MANY
    return head + rhs_source(spec) + _RHS_MANY


# ---- disk cache + import --------------------------------------------------------------

_lock = threading.Lock()
#: loaded kernel modules, least recently used first: sha256 of the source -> (module, sys.modules name)
_modules: OrderedDict[str, tuple[object, str]] = OrderedDict()
#: default bound of ``_modules`` (env ``BASINVIZ_KERNEL_MODULES``; the server sets ``Limits.kernel_modules``)
DEFAULT_MODULE_CACHE = 64
_module_cache_size: int | None = None


def module_cache_size() -> int:
    """How many generated modules stay loaded (LRU): ``set_module_cache_size``, else env
    ``BASINVIZ_KERNEL_MODULES``, else ``DEFAULT_MODULE_CACHE``."""
    if _module_cache_size is not None:
        return _module_cache_size
    try:
        return max(1, int(os.environ.get("BASINVIZ_KERNEL_MODULES", DEFAULT_MODULE_CACHE)))
    except ValueError:
        return DEFAULT_MODULE_CACHE


def set_module_cache_size(n: int | None) -> None:
    """Bound the loaded-module LRU to ``n`` (≥ 1; ``None``: back to the default), evicting at once."""
    global _module_cache_size
    if n is not None and int(n) < 1:
        raise ValueError(f"kernel module cache size must be at least 1, got {n}")
    with _lock:
        _module_cache_size = None if n is None else int(n)
        _evict()


def loaded_modules() -> int:
    """Number of generated modules loaded now (at most ``module_cache_size()``)."""
    return len(_modules)


def _evict() -> None:
    """Drop the least recently used modules beyond the bound (callers hold ``_lock``): out of this
    cache and ``sys.modules``; a module still in use (a running session's kernels) lives on until
    its last reference goes, and a later ``load_module`` loads it again from numba's disk cache."""
    size = module_cache_size()
    while len(_modules) > size:
        _, (_, name) = _modules.popitem(last=False)
        sys.modules.pop(name, None)


def cache_dir() -> Path:
    """The kernel cache directory (env ``BASINVIZ_CACHE``; default ``~/.cache/basinviz/kernels``)."""
    env = os.environ.get("BASINVIZ_CACHE")
    d = Path(env).expanduser() if env else Path.home() / ".cache" / "basinviz" / "kernels"
    try:
        d.mkdir(parents=True, exist_ok=True)
        if os.access(d, os.W_OK):
            return d
    except OSError:
        pass
    d = Path(tempfile.gettempdir()) / f"basinviz-kernels-{os.getuid() if hasattr(os, 'getuid') else 'user'}"
    d.mkdir(parents=True, exist_ok=True)
    return d


def module_path(source: str) -> Path:
    """Where :func:`load_module` keeps the module of ``source`` (numba's cache sits beside it)."""
    return cache_dir() / f"bvk_{hashlib.sha256(source.encode('utf-8')).hexdigest()}.py"


def load_module(source: str, *, tag: str):
    """Write ``source`` to the cache dir under its sha256 (once), import it, return the module.

    The file is never rewritten once present with the same content (numba's cache index is
    keyed by the file's timestamp), so compiled code is reused across processes. Loaded modules
    are kept in a bounded LRU (``module_cache_size``): custom systems cannot grow the process
    without bound.
    """
    sha = hashlib.sha256(source.encode("utf-8")).hexdigest()
    safe = re.sub(r"[^A-Za-z0-9_]", "_", tag)[:40] or "k"
    with _lock:
        hit = _modules.get(sha)
        if hit is not None:
            _modules.move_to_end(sha)
            return hit[0]
        d = cache_dir()
        path = d / f"bvk_{sha}.py"
        try:
            current = path.read_text(encoding="utf-8") if path.exists() else None
        except OSError:
            current = None
        if current != source:
            fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp_", suffix=".py")
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(source)
            os.replace(tmp, path)
        modname = f"basinviz_kernel_{safe}_{sha[:16]}"
        spec = importlib.util.spec_from_file_location(modname, path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[modname] = mod
        try:
            spec.loader.exec_module(mod)
        except BaseException:
            sys.modules.pop(modname, None)
            raise
        _modules[sha] = (mod, modname)
        _evict()
        return mod


def compile_rhs(spec):
    """The numba-jitted ``rhs(x, y, z, p) -> (fx, fy, fz)`` of a map or flow spec."""
    return load_module(module_source(spec), tag=f"rhs_{spec.name}").rhs


def orbit_kernel(spec):
    """The numba-jitted ``orbit(x0, p, n, flow, dt, sub, escape) -> float64[k, 3]`` of a map or flow:
    up to ``n`` samples after ``x0`` (maps: iterates; flows: ``sub`` RK4 steps of ``dt`` per sample),
    stopping before the first sample with a coordinate outside ±``escape`` or not finite."""
    return load_module(module_source(spec), tag=f"rhs_{spec.name}").orbit


def compile_field(spec):
    """The numba-jitted ``field(x, y, z, p) -> int`` of a field spec."""
    return load_module(module_source(spec), tag=f"field_{spec.name}").field


def _points(points) -> np.ndarray:
    pts = np.ascontiguousarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"points must have shape (N, 3), got {pts.shape}")
    return pts


def evaluate_rhs(spec, points) -> np.ndarray:
    """``rhs`` at every row of ``points`` float64[N,3] → float64[N,3] (next states / velocities)."""
    mod = load_module(module_source(spec), tag=f"rhs_{spec.name}")
    return mod.rhs_many(_points(points), spec.param_array())


def evaluate_field(spec, points) -> np.ndarray:
    """Labels int16[N] of a field spec at ``points`` float64[N,3] (no classification needed)."""
    if spec.kind != "field":
        raise ValueError(f"system {spec.name!r} is a {spec.kind}, not a field")
    mod = load_module(module_source(spec), tag=f"field_{spec.name}")
    return mod.field_many(_points(points), spec.param_array())
