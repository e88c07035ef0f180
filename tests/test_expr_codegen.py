"""Property test of code generation: compiled numba code of random accepted expressions agrees
with an independent tree-walking interpreter written here (numpy float64 semantics)."""
from __future__ import annotations

import ast
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from basinviz.systems import compile_rhs, system_from_expressions

_UN = ["sin", "cos", "tan", "arctan", "sinh", "tanh", "exp", "log", "sqrt", "abs", "floor", "ceil", "sign",
       "arcsin", "arccos", "log10", "cosh"]
_BIN_F = ["arctan2", "mod", "min", "max"]
_OPS = ["+", "-", "*", "/", "**"]
_CMP = ["<", "<=", ">", ">=", "==", "!="]


@st.composite
def _expr(draw, depth=0, names=("x", "y", "z", "c", "pi", "d")):
    """A random accepted expression (text), at most 4 levels deep."""
    if depth >= 4 or draw(st.integers(0, 3)) == 0:
        kind = draw(st.integers(0, 2))
        if kind == 0:
            return draw(st.sampled_from(names))
        if kind == 1:
            return repr(round(draw(st.floats(-5, 5, allow_nan=False)), 3))
        return str(draw(st.integers(0, 4)))
    sub = lambda: draw(_expr(depth + 1, names))
    form = draw(st.integers(0, 6))
    if form == 0:
        return f"({sub()} {draw(st.sampled_from(_OPS))} {sub()})"
    if form == 1:
        return f"{draw(st.sampled_from(_UN))}({sub()})"
    if form == 2:
        return f"{draw(st.sampled_from(_BIN_F))}({sub()}, {sub()})"
    if form == 3:
        return f"where({sub()} {draw(st.sampled_from(_CMP))} {sub()}, {sub()}, {sub()})"
    if form == 4:
        return f"(-{sub()})"
    if form == 5:
        return f"({sub()} < 0 {draw(st.sampled_from(['and', 'or']))} {sub()} > 0)"
    return f"(not {sub()} < {sub()})"


_F1 = {"sin": np.sin, "cos": np.cos, "tan": np.tan, "arctan": np.arctan, "sinh": np.sinh, "tanh": np.tanh,
       "exp": np.exp, "log": np.log, "sqrt": np.sqrt, "abs": np.abs, "floor": np.floor, "ceil": np.ceil,
       "sign": np.sign, "arcsin": np.arcsin, "arccos": np.arccos, "log10": np.log10, "cosh": np.cosh}


def interp(node, env):
    """Reference semantics (float64, IEEE: no exceptions)."""
    f = np.float64
    if isinstance(node, ast.Expression):
        return interp(node.body, env)
    if isinstance(node, ast.Constant):
        return f(node.value)
    if isinstance(node, ast.Name):
        return f(env[node.id])
    if isinstance(node, ast.UnaryOp):
        v = interp(node.operand, env)
        if isinstance(node.op, ast.Not):
            return f(not bool(v))
        return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        a, b = interp(node.left, env), interp(node.right, env)
        op = type(node.op)
        if op is ast.Add:
            return a + b
        if op is ast.Sub:
            return a - b
        if op is ast.Mult:
            return a * b
        if op is ast.Div:
            return np.divide(a, b)
        return np.power(a, b)
    if isinstance(node, ast.Compare):
        vals = [interp(node.left, env)] + [interp(c, env) for c in node.comparators]
        ok = True
        for op, a, b in zip(node.ops, vals, vals[1:]):
            ok = ok and {ast.Lt: a < b, ast.LtE: a <= b, ast.Gt: a > b, ast.GtE: a >= b, ast.Eq: a == b,
                         ast.NotEq: a != b}[type(op)]
        return f(ok)
    if isinstance(node, ast.BoolOp):
        vals = [bool(interp(v, env)) for v in node.values]
        return f(all(vals) if isinstance(node.op, ast.And) else any(vals))
    if isinstance(node, ast.Call):
        name = node.func.id
        if name == "where":
            c = interp(node.args[0], env)
            return interp(node.args[1] if c else node.args[2], env)
        args = [interp(a, env) for a in node.args]
        if name in _F1:
            return f(_F1[name](args[0]))
        if name == "arctan2":
            return f(np.arctan2(*args))
        if name == "mod":
            a, b = args
            return a - b * np.floor(np.divide(a, b))
        if name in ("min", "max"):
            return f(min(args) if name == "min" else max(args))  # Python's order semantics, as numba
    raise AssertionError(type(node).__name__)


def _close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b or (abs(a) > 1e300 and abs(b) > 1e300 and np.sign(a) == np.sign(b))
    return abs(a - b) <= 1e-9 * (1 + abs(a) + abs(b))


@pytest.fixture(scope="module", autouse=True)
def _private_kernel_cache(tmp_path_factory):
    """Random systems: keep their generated modules out of the user's kernel cache."""
    import os

    old = os.environ.get("BASINVIZ_CACHE")
    os.environ["BASINVIZ_CACHE"] = str(tmp_path_factory.mktemp("kernels"))
    yield
    if old is None:
        os.environ.pop("BASINVIZ_CACHE", None)
    else:
        os.environ["BASINVIZ_CACHE"] = old


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(_expr(names=("x", "y", "z", "c", "pi")), st.lists(_expr(), min_size=3, max_size=3),
       st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(-3, 3)), min_size=8, max_size=8))
def test_compiled_matches_interpreter(d_expr, exprs, points):
    ex, ey, ez = exprs
    text = f"d = {d_expr}\nx' = {ex}\ny' = {ey}\nz' = {ez}"
    spec = system_from_expressions(text, params={"c": (1.25, -10.0, 10.0)}, name="prop")
    f = compile_rhs(spec)
    trees = [ast.parse(e, mode="eval") for e in (d_expr, ex, ey, ez)]
    with np.errstate(all="ignore"):
        for x, y, z in points:
            env = {"x": x, "y": y, "z": z, "c": 1.25, "pi": math.pi}
            env["d"] = interp(trees[0], env)
            want = [interp(t, env) for t in trees[1:]]
            got = f(x, y, z, spec.param_array())
            for g, w, e in zip(got, want, (ex, ey, ez)):
                assert _close(float(g), float(w)), (e, (x, y, z), g, w)
