"""Expression language: accepted/rejected corpus, positions, text form, fuzzing (issue 2 §2, §5)."""
from __future__ import annotations

import ast
import builtins
import math
import string

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from basinviz.systems import (ExpressionError, Param, SpecError, compile_field, compile_rhs, rhs_source,
                              system_from_expressions)
from basinviz.systems.expr import MAX_DEPTH, MAX_NODES, check_expression

NAMES = {"x": "var", "y": "var", "z": "var", "a": "param", "b": "param", "r": "def"}

ACCEPTED = [
    "x", "1", "1.5e-3", "-x", "+x", "x + y * z - a / b", "x ** 2", "x**-2", "2 ** x", "(x)",
    "sin(x) + cos(y) * tan(z)", "arcsin(x) + arccos(y) + arctan(z) + arctan2(y, x)",
    "sinh(x) + cosh(y) + tanh(z)", "exp(x) + log(y) + log10(z) + sqrt(a)", "abs(x) + floor(y) + ceil(z)",
    "mod(x, 2) + sign(y)", "min(x, y)", "max(x, y, z, 1)", "where(x < 0, -x, x)", "where(0 < x < 1, 1, 0)",
    "x < y", "x == y", "x != y", "x >= y", "x <= y", "x > y", "(x < 0) and (y > 0)", "not x < 0",
    "x < 0 or y < 0 or z < 0", "pi * e", "r * 2", "1e300", "-1e300", "123456789012345678901234567890",
    "  x + 1", "x+1  ",
]

# (text, expected message fragment, expected 1-based column or None)
REJECTED = [
    ("foo + x", "unknown name 'foo'", 1),
    ("x + foo", "unknown name 'foo'", 5),
    ("x.real", "attribute access not allowed", 1),
    ("open('f')", "call of 'open' not allowed", 1),
    ("__import__('os')", "call of '__import__' not allowed", 1),
    ("x + eval('1')", "call of 'eval' not allowed", 5),
    ("(lambda: 1)()", "lambda not allowed", 2),
    ("lambda: 1", "lambda not allowed", 1),
    ("[x for x in y]", "comprehension not allowed", 1),
    ("sum(x for x in y)", "call of 'sum' not allowed", 1),
    ("min(*[x for x in y])", "starred argument not allowed", 5),
    ("'abc'", "string literal not allowed", 1),
    ("x + 'abc'", "string literal not allowed", 5),
    ("b'abc'", "string literal not allowed", 1),
    ("f'{x}'", "f-string not allowed", 1),
    ("x[0]", "subscript not allowed", 1),
    ("where(x, y)", "wrong argument count for where: expected 3, got 2", 1),
    ("sin(x, y)", "wrong argument count for sin: expected 1, got 2", 1),
    ("min(x)", "wrong argument count for min", 1),
    ("", "empty expression", None),
    ("   ", "empty expression", None),
    ("x +", "syntax error", None),
    ("x + * y", "syntax error", 5),
    ("(x", "syntax error", None),
    ("1e999", "numeric literal too large", 1),
    ("2e300", "numeric literal too large", 1),
    ("x + 1234567890123456789012345678901", "integer literal too large", 5),
    ("1j", "complex literal not allowed", 1),
    ("True", "literal True not allowed", 1),
    ("None", "literal None not allowed", 1),
    ("x // y", "operator '//' not allowed", 6),
    ("x % y", "operator '%' not allowed", 5),
    ("x @ y", "operator '@' not allowed", 5),
    ("x ^ y", "operator '^' not allowed", 5),
    ("~x", "operator '~' not allowed", 1),
    ("x if y else z", "conditional expression (use where(c, a, b)) not allowed", 1),
    ("(x := 1)", "assignment expression (:=) not allowed", 2),
    ("x in y", "comparison 'in' not allowed", 1),
    ("x is y", "comparison 'is' not allowed", 1),
    ("(x, y)", "tuple not allowed", 1),
    ("[x]", "list literal not allowed", 1),
    ("{x: y}", "dict literal not allowed", 1),
    ("{x}", "set literal not allowed", 1),
    ("sin", "'sin' is a function", 1),
    ("x(1)", "'x' is not a function", 1),
    ("sin(x=1)", "keyword arguments not allowed", 7),
    ("sin(x).y", "attribute access not allowed", 1),
    ("x.__class__.__bases__", "attribute access not allowed", 1),
    ("().__class__", "attribute access not allowed", 1),
    ("x\ny", "one line", None),
    ("x\x00", "null character", 2),
    ("µ + x", "non-ASCII character 'µ' not allowed", 1),
    ("x + ﬁ", "non-ASCII character", 5),
    ("yield x", "syntax error", None),
    ("await x", "await not allowed", 1),
    ("...", "literal Ellipsis not allowed", 1),
]


@pytest.mark.parametrize("text", ACCEPTED)
def test_accepted(text):
    tree = check_expression(text, names=NAMES)
    assert isinstance(tree, ast.Expression)


@pytest.mark.parametrize("text,fragment,col", REJECTED)
def test_rejected_names_problem_and_position(text, fragment, col):
    with pytest.raises(ExpressionError) as info:
        check_expression(text, names=NAMES, name="x'", expr_index=0)
    err = info.value
    assert isinstance(err, ValueError)
    assert fragment in err.message, err.message
    assert err.name == "x'" and err.expr_index == 0
    if col is not None:
        assert err.col == col, (err.col, str(err))
    assert fragment in str(err)


def test_size_and_depth_limits():
    deep = "(" * (MAX_DEPTH + 5) + "x" + ")" * (MAX_DEPTH + 5)  # parentheses add no nodes
    check_expression(deep, names=NAMES)
    nested = "sin(" * (MAX_DEPTH + 1) + "x" + ")" * (MAX_DEPTH + 1)
    with pytest.raises(ExpressionError, match="nested too deeply"):
        check_expression(nested, names=NAMES)
    big = "x"
    for _ in range(11):  # balanced: depth 12, 4095 nodes
        big = f"({big} + {big})"
    with pytest.raises(ExpressionError, match="too large"):
        check_expression(big, names=NAMES)
    with pytest.raises(ExpressionError):  # the parser's own limits become ExpressionError too
        check_expression("-" * 100000 + "x", names=NAMES)
    with pytest.raises(ExpressionError):
        check_expression("(" * 5000 + "x" + ")" * 5000, names=NAMES)


# ---- text form -------------------------------------------------------------------------

TEXT = """\
# Lorenz, user-written
r2 = x**2 + y**2      # a definition
x' = s * (y - x)
y' = x * (28 - z) - y
z' = x * y - 8/3 * z + 0 * r2
"""


def test_text_form_parses_and_compiles():
    spec = system_from_expressions(TEXT, kind="flow", params={"s": (10.0, 0.0, 100.0)}, name="mylorenz",
                                   domain=((-20, -20, 0), (20, 20, 40)))
    assert spec.definitions == (("r2", "x**2 + y**2"),)
    assert spec.equations[0] == "s * (y - x)"
    f = compile_rhs(spec)
    assert f(1.0, 2.0, 3.0, spec.param_array()) == pytest.approx((10.0, 1 * 25 - 2, 2 - 8.0))


def test_text_errors_map_to_user_line_and_column():
    text = "x' = x\ny' = y + foo\nz' = z\n"
    with pytest.raises(ExpressionError) as info:
        system_from_expressions(text)
    err = info.value
    assert (err.line, err.col, err.name) == (2, 10, "y'")
    assert "unknown name 'foo'" in str(err) and "line 2, col 10" in str(err)
    with pytest.raises(ExpressionError) as info:
        system_from_expressions("x' = x\n  y' = y.imag\nz' = z")
    assert (info.value.line, info.value.col) == (2, 8) and "attribute access" in info.value.message
    with pytest.raises(ExpressionError) as info:  # comments may hold anything; expressions are ASCII
        system_from_expressions("x' = x  # µ\ny' = 2 * μ\nz' = z")
    assert (info.value.line, info.value.col) == (2, 10) and "non-ASCII" in info.value.message


@pytest.mark.parametrize("text,fragment,line", [
    ("x' = x\ny' = y", "missing equation(s): z' = ...", None),
    ("x' = x\ny' = y\nz' = z\nx' = 1", "second equation for 'x'", 4),
    ("x' = x\ny' = y\nz' = z\nw' = 1", "unknown state variable 'w'", 4),
    ("x' = x\ny' = y\nz' = z\nq + 1", "expected a statement", 4),
    ("r = r + 1\nx' = r\ny' = y\nz' = z", "unknown name 'r'", 1),  # only earlier definitions
    ("r = s\ns = 1\nx' = r\ny' = y\nz' = z", "unknown name 's'", 1),
    ("x = 1\nx' = x\ny' = y\nz' = z", "is a state variable", 1),
    ("sin = 1\nx' = x\ny' = y\nz' = z", "reserved", 1),
    ("r = 1\nr = 2\nx' = x\ny' = y\nz' = z", "defined twice", 2),
    ("x' = x\ny' = y\nz' =", "empty expression", 3),
])
def test_text_structure_errors(text, fragment, line):
    with pytest.raises(ExpressionError) as info:
        system_from_expressions(text)
    assert fragment in str(info.value)
    assert info.value.line == line


def test_mapping_form_missing_and_ok():
    with pytest.raises(ExpressionError, match="missing equation"):
        system_from_expressions({"u": "v", "v'": "-u", "k": "u + 1"}, kind="flow", variables=("u", "v", "w"))
    spec = system_from_expressions({"s": "u + v", "u": "v", "v'": "-u", "w": "s * c"}, kind="flow",
                                   variables=("u", "v", "w"), params={"c": 2.0})
    assert spec.definitions == (("s", "u + v"),)
    assert compile_rhs(spec)(1.0, 2.0, 3.0, spec.param_array()) == (2.0, -1.0, 6.0)


def test_field_text_form():
    spec = system_from_expressions("r = sqrt(x**2 + y**2 + z**2)\nlabel = where(r < R, 1, 0)  # ball",
                                   kind="field", params={"R": (0.5, 0.0, 2.0)})
    g = compile_field(spec)
    assert g(0.0, 0.0, 0.0, spec.param_array()) == 1 and g(0.9, 0.0, 0.0, spec.param_array()) == 0
    with pytest.raises(ExpressionError, match="write `label = expression`"):
        system_from_expressions("x' = 1", kind="field")


def test_param_names_checked():
    with pytest.raises(SpecError, match="reserved"):
        system_from_expressions("x' = x\ny' = y\nz' = z", params={"sin": 1.0})
    with pytest.raises(SpecError, match="must be ASCII"):
        Param("_p", 0.0, -1.0, 1.0)
    with pytest.raises(SpecError, match="keyword"):
        Param("lambda", 0.0, -1.0, 1.0)


def test_user_name_cannot_inject_generated_code(tmp_path):
    sentinel = tmp_path / "sentinel"
    name = f'x"""\nopen({str(sentinel)!r}, "w")\n"""'
    spec = system_from_expressions("x' = x\ny' = y\nz' = z", name=name)
    src = rhs_source(spec)
    compile_rhs(spec)(0.0, 0.0, 0.0, spec.param_array())
    assert src.count('"""') == 2  # only rhs's own docstring opens and closes
    assert "\nopen(" not in src and not sentinel.exists()


# ---- fuzzing ---------------------------------------------------------------------------

def _sentinel_payloads(path: str) -> list[str]:
    p = repr(path)
    return [
        f"open({p}, 'w')",
        f"__import__('pathlib').Path({p}).touch()",
        f"(lambda: open({p}, 'w'))()",
        f"[open({p}, 'w') for _ in 'a']",
        f"x if open({p}, 'w') else y",
        f"where(open({p}, 'w'), x, y)",
        f"().__class__.__base__.__subclasses__()",
        f"sin(x).__class__(open({p}, 'w'))",
        f"{{open({p}, 'w')}}",
        f"x[open({p}, 'w')]",
        f"(q := open({p}, 'w'))",
        f"f'{{open({p}, \"w\")}}'",
        f"sin(x=open({p}, 'w'))",
        f"min(*[open({p}, 'w')])",
    ]


class _Forbidden(Exception):
    pass


@pytest.fixture
def no_eval(monkeypatch):
    def boom(*a, **k):
        raise _Forbidden("eval/exec called by the checker")

    monkeypatch.setattr(builtins, "eval", boom)
    monkeypatch.setattr(builtins, "exec", boom)


def test_rejected_payloads_never_run(tmp_path, no_eval):
    sentinel = tmp_path / "ran"
    for payload in _sentinel_payloads(str(sentinel)):
        for text in (payload, f"x' = x\ny' = {payload}\nz' = z"):
            with pytest.raises(ExpressionError):
                if "\n" in text:
                    system_from_expressions(text)
                else:
                    check_expression(text, names=NAMES)
    assert not sentinel.exists()


_TOKENS = ["x", "y", "z", "a", "r", "1", "2.5", "1e308", "+", "-", "*", "/", "**", "(", ")", ",", "<", "==",
           "and", "not", "sin(", "where(", "min(", "open(", ".", "[", "]", "'s'", "lambda", ":", "for", "in",
           "__import__(", "foo", " ", "=", "#", "'", "\\", "\n", "\x00", "€", "9" * 40, "1j", "if", "else"]


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(st.text(max_size=60), st.lists(st.sampled_from(_TOKENS), max_size=30).map("".join)))
def test_fuzz_text_only_expression_errors(text):
    try:
        tree = check_expression(text, names=NAMES)
    except ExpressionError as err:
        assert err.message
        return
    _assert_whitelisted(tree)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(_TOKENS), max_size=40).map("".join))
def test_fuzz_user_text_form(text):
    try:
        spec = system_from_expressions("r = 1\n" + text + "\nx' = x\ny' = y\nz' = z", params={"a": 1.0, "b": 2.0})
    except ExpressionError as err:
        assert err.line is None or err.line >= 1
        return
    compile(rhs_source(spec), "<generated>", "exec")  # generated code is valid Python


# random ASTs, including forbidden node kinds
_leaf = st.one_of(
    st.sampled_from(["x", "y", "a", "r", "pi", "foo", "open", "sin"]).map(lambda n: ast.Name(n, ast.Load())),
    st.one_of(st.integers(-10**35, 10**35), st.floats(allow_nan=True, allow_infinity=True),
              st.booleans(), st.text(max_size=3), st.complex_numbers(max_magnitude=3)).map(ast.Constant),
)


def _extend(children):
    binop = st.sampled_from([ast.Add(), ast.Sub(), ast.Mult(), ast.Div(), ast.Pow(), ast.Mod(), ast.BitXor()])
    cmpop = st.sampled_from([ast.Lt(), ast.GtE(), ast.Eq(), ast.In(), ast.Is()])
    fname = st.sampled_from(["sin", "where", "min", "arctan2", "open", "eval", "x", "mod"])
    return st.one_of(
        st.builds(ast.BinOp, children, binop, children),
        st.builds(ast.UnaryOp, st.sampled_from([ast.USub(), ast.Not(), ast.Invert()]), children),
        st.builds(lambda l, o, r: ast.Compare(l, [o], [r]), children, cmpop, children),
        st.builds(lambda v: ast.BoolOp(ast.And(), v), st.lists(children, min_size=2, max_size=3)),
        st.builds(lambda f, a: ast.Call(ast.Name(f, ast.Load()), a, []), fname, st.lists(children, max_size=4)),
        st.builds(lambda v: ast.Attribute(v, "real", ast.Load()), children),
        st.builds(lambda v: ast.Subscript(v, ast.Constant(0), ast.Load()), children),
        st.builds(lambda v: ast.Lambda(ast.arguments([], [], None, [], [], None, []), v), children),
        st.builds(lambda v: ast.List([v], ast.Load()), children),
        st.builds(lambda c, a, b: ast.IfExp(c, a, b), children, children, children),
    )


_trees = st.recursive(_leaf, _extend, max_leaves=25)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_trees)
def test_fuzz_random_asts(node):
    try:
        text = ast.unparse(ast.fix_missing_locations(ast.Expression(node)))
    except Exception:  # hypothesis built something unparse cannot print; not our concern
        return
    try:
        tree = check_expression(text, names=NAMES)
    except ExpressionError:
        return
    _assert_whitelisted(tree)
    spec = system_from_expressions({"r": "1", "x": text, "y": "y", "z": "z"}, params={"a": 1.0, "b": 2.0})
    compile(rhs_source(spec), "<generated>", "exec")


_ALLOWED_NODES = (ast.Expression, ast.Constant, ast.Name, ast.Load, ast.BinOp, ast.UnaryOp, ast.Compare,
                  ast.BoolOp, ast.Call, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.USub, ast.UAdd,
                  ast.Not, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.Eq, ast.NotEq, ast.And, ast.Or)


def _assert_whitelisted(tree):
    from basinviz.systems import CONSTANTS, FUNCTIONS

    for node in ast.walk(tree):
        assert isinstance(node, _ALLOWED_NODES), type(node).__name__
        if isinstance(node, ast.Call):
            assert isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS and not node.keywords
        elif isinstance(node, ast.Name) and node.id not in FUNCTIONS:
            assert node.id in NAMES or node.id in CONSTANTS
        elif isinstance(node, ast.Constant):
            assert type(node.value) in (int, float) and math.isfinite(node.value) and abs(node.value) <= 1e300


# ---- compiled semantics ----------------------------------------------------------------

def test_compiled_functions_agree_with_python_math():
    text = ("x' = sin(x) + cos(y) * tan(z) + arctan2(y, x) + sinh(x) * cosh(y) - tanh(z) + abs(x) * sign(y)\n"
            "y' = exp(x) + log(abs(y) + 1) + log10(abs(z) + 1) + sqrt(abs(x)) + floor(y) + ceil(z) + mod(x, 0.3)\n"
            "z' = where(x < y, min(x, y, z), max(x, y)) + (x < 0) * 2 + where(x > 0 and y > 0, 1, 0)"
            " + where(not x > 0 or z > 0, arcsin(x / 2), arccos(y / 2)) + arctan(z) + c ** 2 + x ** -2 + pi - e")
    spec = system_from_expressions(text, params={"c": 1.5})
    f = compile_rhs(spec)
    rng = np.random.default_rng(3)

    def ref(x, y, z, c):
        s = lambda v: (v > 0) - (v < 0)
        fx = (math.sin(x) + math.cos(y) * math.tan(z) + math.atan2(y, x) + math.sinh(x) * math.cosh(y)
              - math.tanh(z) + abs(x) * s(y))
        fy = (math.exp(x) + math.log(abs(y) + 1) + math.log10(abs(z) + 1) + math.sqrt(abs(x)) + math.floor(y)
              + math.ceil(z) + (x - 0.3 * math.floor(x / 0.3)))
        fz = ((min(x, y, z) if x < y else max(x, y)) + (x < 0) * 2 + (1 if x > 0 and y > 0 else 0)
              + (math.asin(x / 2) if (not x > 0 or z > 0) else math.acos(y / 2)) + math.atan(z) + c ** 2
              + x ** -2 + math.pi - math.e)
        return fx, fy, fz

    for x, y, z in rng.uniform(-1.9, 1.9, (200, 3)).tolist():
        assert f(x, y, z, spec.param_array()) == pytest.approx(ref(x, y, z, 1.5), rel=1e-12, abs=1e-12)


def test_nan_and_overflow_propagate_instead_of_raising():
    spec = system_from_expressions("x' = 1 / x\ny' = sqrt(y) + log(y)\nz' = exp(z) * 1e300")
    f = compile_rhs(spec)
    fx, fy, fz = f(0.0, -1.0, 1000.0, spec.param_array())
    assert math.isinf(fx) and math.isnan(fy) and math.isinf(fz)
    fx, fy, fz = f(-0.0, 0.0, float("nan"), spec.param_array())
    assert fx == -math.inf and fy == -math.inf and math.isnan(fz)
    pw = system_from_expressions("x' = x ** -1\ny' = y ** 0.5\nz' = z ** 2000")
    out = compile_rhs(pw)(0.0, -4.0, 10.0, pw.param_array())
    assert out[0] == math.inf and math.isnan(out[1]) and out[2] == math.inf
    mod0 = system_from_expressions("x' = mod(x, 0)\ny' = x / y\nz' = 0 / z")
    out = compile_rhs(mod0)(1.0, 0.0, 0.0, mod0.param_array())
    assert math.isnan(out[0]) and math.isinf(out[1]) and math.isnan(out[2])
    fld = system_from_expressions("label = 1 / x", kind="field")
    g = compile_field(fld)
    assert g(0.0, 0.0, 0.0, fld.param_array()) == -1  # inf -> diverged label
    assert g(float("nan"), 0.0, 0.0, fld.param_array()) == -1
    assert g(0.5, 0.0, 0.0, fld.param_array()) == 2
