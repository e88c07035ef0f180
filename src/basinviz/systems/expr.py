"""The safe expression language of user-defined systems.

Expressions are Python-syntax arithmetic parsed with :mod:`ast` (``mode='eval'``) and
checked against a whitelist *before* anything else happens to them; code is generated
from the checked tree only (:mod:`.codegen`), never from the raw text. Nothing here
evaluates user text.

Grammar (informally)::

    expr   := number | name | expr (+ - * / **) expr | (- + not) expr
            | expr (< <= > >= == !=) expr [...chained] | expr (and | or) expr
            | where(cond, a, b) | func(expr, ...) | ( expr )
    name   := a state variable, a parameter, an earlier definition, pi, e

A user text has one statement per line, ``#`` starts a comment::

    r   = sqrt(x**2 + y**2)      # definition (let-binding), evaluated in order
    x'  = sigma * (y - x)        # one equation per state variable
    label = where(r < 1, 1, 0)   # fields: one label expression
"""
from __future__ import annotations

import ast
import keyword
import math
import re
import warnings
from dataclasses import dataclass
from typing import Mapping

__all__ = [
    "ExpressionError",
    "FUNCTIONS",
    "CONSTANTS",
    "CheckedExpr",
    "CheckedSystem",
    "check_expression",
    "check_identifier",
    "check_spec",
    "parse_text",
    "MAX_NODES",
    "MAX_DEPTH",
    "MAX_CHARS",
]

#: whitelisted functions: name -> (min args, max args)
FUNCTIONS: dict[str, tuple[int, int]] = {
    **{f: (1, 1) for f in (
        "sin", "cos", "tan", "arcsin", "arccos", "arctan", "sinh", "cosh", "tanh",
        "exp", "log", "log10", "sqrt", "abs", "floor", "ceil", "sign",
    )},
    "arctan2": (2, 2),
    "mod": (2, 2),
    "min": (2, 32),
    "max": (2, 32),
    "where": (3, 3),
}
CONSTANTS: dict[str, float] = {"pi": math.pi, "e": math.e}

MAX_NODES = 2000  #: most AST nodes in one expression
MAX_DEPTH = 100  #: deepest nesting of one expression (a flat chain a + b - c + … or a * b / c counts once)
MAX_CHARS = 20000  #: longest expression text
MAX_ABS_LITERAL = 1e300
MAX_INT_DIGITS = 30

_IDENT = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")

_OPS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}
#: operators of one precedence level that associate to the left: a chain of them is flat, not nested
CHAIN = {ast.Add: 0, ast.Sub: 0, ast.Mult: 1, ast.Div: 1}


def chain_continues(node, child) -> bool:
    """Whether ``child`` is the left operand of ``node`` in one flat left-associative chain
    (``a + b - c``: the inner ``a + b``), which counts as no extra nesting."""
    return (isinstance(node, ast.BinOp) and isinstance(child, ast.BinOp) and child is node.left
            and CHAIN.get(type(node.op), -1) == CHAIN.get(type(child.op), -2))
_BAD_OPS = {
    ast.FloorDiv: "//", ast.Mod: "%", ast.MatMult: "@", ast.LShift: "<<", ast.RShift: ">>",
    ast.BitAnd: "&", ast.BitOr: "|", ast.BitXor: "^",
}
_UNARY = {ast.USub: "-", ast.UAdd: "+", ast.Not: "not"}
_CMP = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==", ast.NotEq: "!="}
_BAD_CMP = {ast.Is: "is", ast.IsNot: "is not", ast.In: "in", ast.NotIn: "not in"}
_BOOL = {ast.And: "and", ast.Or: "or"}

_NODE_WORDS = {
    "Attribute": "attribute access",
    "Subscript": "subscript",
    "Slice": "slice",
    "Lambda": "lambda",
    "ListComp": "comprehension",
    "SetComp": "comprehension",
    "DictComp": "comprehension",
    "GeneratorExp": "comprehension",
    "List": "list literal",
    "Tuple": "tuple",
    "Set": "set literal",
    "Dict": "dict literal",
    "JoinedStr": "f-string",
    "FormattedValue": "f-string",
    "NamedExpr": "assignment expression (:=)",
    "Starred": "starred expression",
    "Await": "await",
    "Yield": "yield",
    "YieldFrom": "yield",
    "IfExp": "conditional expression (use where(c, a, b))",
}


class ExpressionError(ValueError):
    """An expression was rejected. ``line``/``col`` are 1-based positions in the user's text
    (or in the single expression); ``name`` is the equation/definition it belongs to
    (``"x'"``, a definition name, ``"label"``) and ``expr_index`` its index."""

    def __init__(self, message: str, *, line: int | None = None, col: int | None = None,
                 name: str | None = None, expr_index: int | None = None, text: str | None = None):
        self.message = message
        self.line = line
        self.col = col
        self.name = name
        self.expr_index = expr_index
        self.text = text
        where = []
        if line is not None:
            where.append(f"line {line}")
        if col is not None:
            where.append(f"col {col}")
        prefix = ", ".join(where)
        if name is not None:
            prefix = f"{prefix} (in {name})" if prefix else f"in {name}"
        full = f"{prefix}: {message}" if prefix else message
        if text is not None and col is not None and "\n" not in text and len(text) <= 200:
            full += f"\n    {text}\n    {' ' * (col - 1)}^"
        super().__init__(full)


def check_identifier(name: str, *, what: str = "name") -> str:
    """Validate a user-chosen name (parameter, variable, definition)."""
    from .spec import SpecError

    if not isinstance(name, str) or not _IDENT.match(name):
        raise SpecError(f"{what} {name!r} must be ASCII letters, digits and '_' and start with a letter")
    if keyword.iskeyword(name) or name in ("True", "False", "None"):
        raise SpecError(f"{what} {name!r} is a Python keyword")
    if name in FUNCTIONS or name in CONSTANTS:
        raise SpecError(f"{what} {name!r} is reserved (a function or constant of the expression language)")
    return name


@dataclass(frozen=True)
class CheckedExpr:
    """One checked expression: ``tree`` is the validated ``ast.Expression``."""

    name: str
    text: str
    tree: ast.Expression


@dataclass(frozen=True)
class CheckedSystem:
    """All checked expressions of a spec, with the name roles codegen needs."""

    kind: str
    variables: tuple[str, str, str]
    params: tuple[str, ...]
    definitions: tuple[CheckedExpr, ...]
    equations: tuple[CheckedExpr, ...]


def _char_col(text: str, byte_col: int) -> int:
    """ast col_offset is a UTF-8 byte offset; convert it to a character offset."""
    return len(text.encode("utf-8")[:byte_col].decode("utf-8", errors="ignore"))


def check_expression(text: str, *, names: Mapping[str, str], name: str | None = None,
                     expr_index: int | None = None, line: int = 1, col0: int = 0,
                     full_line: str | None = None) -> ast.Expression:
    """Parse and check one expression; return its validated tree.

    ``names`` maps every allowed name to its role (``'var'``, ``'param'``, ``'def'``).
    ``line``/``col0`` place the expression in a larger text for error positions.
    """
    shown = full_line if full_line is not None else text

    def fail(msg: str, col: int | None = None) -> ExpressionError:
        return ExpressionError(msg, line=line, col=None if col is None else col0 + col + 1,
                               name=name, expr_index=expr_index, text=shown)

    if not isinstance(text, str):
        raise ExpressionError(f"expression must be a string, got {type(text).__name__}",
                              name=name, expr_index=expr_index)
    if not text.strip():
        raise fail("empty expression")
    if len(text) > MAX_CHARS:
        raise fail(f"expression too long ({len(text)} characters > {MAX_CHARS})")
    if any(c in text for c in "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"):
        raise fail("an expression must be on one line")
    if "\x00" in text:
        raise fail("null character in expression", text.index("\x00"))
    if not text.isascii():  # names are ASCII; this also keeps columns = characters = bytes
        i = next(k for k, ch in enumerate(text) if not ch.isascii())
        raise fail(f"non-ASCII character {text[i]!r} not allowed", i)
    stripped = text.lstrip()
    lead = len(text) - len(stripped)  # ast.parse rejects leading blanks; keep columns right
    try:
        with warnings.catch_warnings():  # e.g. SyntaxWarning for '1if': user text must not warn
            warnings.simplefilter("ignore")
            tree = ast.parse(stripped, mode="eval")
    except SyntaxError as exc:
        off = (exc.offset or 1) - 1
        raise fail(f"syntax error: {exc.msg}", lead + max(0, min(off, len(stripped)))) from None
    except (RecursionError, MemoryError):
        raise fail("expression nested too deeply") from None
    except Exception as exc:  # e.g. ValueError from the tokenizer: never crash the caller
        raise fail(f"cannot parse expression: {exc}") from None

    def pos(node) -> int | None:
        c = getattr(node, "col_offset", None)
        return None if c is None else lead + _char_col(stripped, c)

    # size and depth first, iteratively (the tree may be deep; do not recurse on it yet)
    count = 0
    stack = [(tree.body, 1)]
    while stack:
        node, depth = stack.pop()
        count += 1
        if count > MAX_NODES:
            raise fail(f"expression too large (more than {MAX_NODES} nodes)")
        if depth > MAX_DEPTH:
            raise fail(f"expression nested too deeply (more than {MAX_DEPTH} levels)", pos(node))
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.expr_context, ast.operator, ast.unaryop, ast.cmpop, ast.boolop)):
                continue
            stack.append((child, depth if chain_continues(node, child) else depth + 1))

    def visit(node, *, exponent: bool = False) -> None:
        kind = type(node).__name__
        if isinstance(node, ast.Constant):
            v = node.value
            if isinstance(v, bool) or v is None or v is Ellipsis:
                raise fail(f"literal {v!r} not allowed (use numbers)", pos(node))
            if isinstance(v, (str, bytes)):
                raise fail("string literal not allowed", pos(node))
            if isinstance(v, complex):
                raise fail("complex literal not allowed", pos(node))
            if isinstance(v, int):
                if len(str(abs(v))) > MAX_INT_DIGITS:
                    raise fail(f"integer literal too large (more than {MAX_INT_DIGITS} digits)", pos(node))
                if abs(v) > MAX_ABS_LITERAL:
                    raise fail(f"numeric literal too large (|value| > {MAX_ABS_LITERAL:g})", pos(node))
            elif isinstance(v, float):
                if not math.isfinite(v) or abs(v) > MAX_ABS_LITERAL:
                    raise fail(f"numeric literal too large (|value| > {MAX_ABS_LITERAL:g})", pos(node))
            else:
                raise fail(f"literal of type {type(v).__name__} not allowed", pos(node))
            return
        if isinstance(node, ast.Name):
            ident = node.id
            if ident in names or ident in CONSTANTS:
                return
            if ident in FUNCTIONS:
                raise fail(f"'{ident}' is a function; call it, e.g. {ident}(x)", pos(node))
            known = sorted(names) + sorted(CONSTANTS)
            raise fail(f"unknown name '{ident}' (known names: {', '.join(known)})", pos(node))
        if isinstance(node, ast.BinOp):
            spine = [node]  # the left spine of a (long, flat) chain, walked without recursion
            while isinstance(spine[-1].left, ast.BinOp):
                spine.append(spine[-1].left)
            for b in spine:
                op = type(b.op)
                if op not in _OPS:
                    sym = _BAD_OPS.get(op, op.__name__)
                    hint = " (use mod(a, b))" if op is ast.Mod else " (use floor(a / b))" if op is ast.FloorDiv else ""
                    raise fail(f"operator '{sym}' not allowed{hint}", pos(b.right) if pos(b.right) else pos(b))
            visit(spine[-1].left)
            for b in reversed(spine):
                visit(b.right, exponent=type(b.op) is ast.Pow)
            return
        if isinstance(node, ast.UnaryOp):
            op = type(node.op)
            if op not in _UNARY:
                raise fail("operator '~' not allowed", pos(node))
            visit(node.operand)
            return
        if isinstance(node, ast.Compare):
            for op in node.ops:
                if type(op) not in _CMP:
                    raise fail(f"comparison '{_BAD_CMP.get(type(op), type(op).__name__)}' not allowed", pos(node))
            visit(node.left)
            for c in node.comparators:
                visit(c)
            return
        if isinstance(node, ast.BoolOp):
            for v in node.values:
                visit(v)
            return
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name):
                what = _NODE_WORDS.get(type(node.func).__name__, "this kind of call")
                raise fail(f"{what} not allowed (only whitelisted functions can be called)", pos(node.func))
            fname = node.func.id
            if fname not in FUNCTIONS:
                if fname in names or fname in CONSTANTS:
                    raise fail(f"'{fname}' is not a function", pos(node))
                raise fail(f"call of '{fname}' not allowed (functions: {', '.join(sorted(FUNCTIONS))})", pos(node))
            if node.keywords:
                raise fail(f"keyword arguments not allowed in call of '{fname}'", pos(node.keywords[0].value))
            for a in node.args:
                if isinstance(a, ast.Starred):
                    raise fail(f"starred argument not allowed in call of '{fname}'", pos(a))
            lo, hi = FUNCTIONS[fname]
            n = len(node.args)
            if not lo <= n <= hi:
                want = str(lo) if lo == hi else f"{lo} to {hi}"
                raise fail(f"wrong argument count for {fname}: expected {want}, got {n}", pos(node))
            for a in node.args:
                visit(a)
            return
        what = _NODE_WORDS.get(kind, f"{kind} expression")
        raise fail(f"{what} not allowed", pos(node))

    visit(tree.body)
    return tree


def _roles(variables, params, defs) -> dict[str, str]:
    roles = {v: "var" for v in variables}
    roles.update({p: "param" for p in params})
    roles.update({d: "def" for d in defs})
    return roles


def _check_names(variables, params, def_names) -> None:
    from .spec import SpecError

    for v in variables:
        check_identifier(v, what="state variable name")
    for d in def_names:
        check_identifier(d, what="definition name")
    seen: dict[str, str] = {}
    for role, group in (("state variable", variables), ("parameter", params), ("definition", def_names)):
        for n in group:
            if n in seen:
                raise SpecError(f"name {n!r} used twice (as {seen[n]} and as {role})")
            seen[n] = role
    if "label" in def_names:
        raise SpecError("'label' is reserved for a field's label expression")


def equation_name(kind: str, variables, i: int) -> str:
    return "label" if kind == "field" else f"{variables[i]}'"


def check_spec(spec) -> CheckedSystem:
    """Check every expression of a :class:`~.spec.SystemSpec`; raise ExpressionError/SpecError."""
    variables = tuple(spec.variables)
    params = tuple(spec.param_names)
    def_names = [n for n, _ in spec.definitions]
    _check_names(variables, params, def_names)
    defs = []
    for i, (dname, text) in enumerate(spec.definitions):
        roles = _roles(variables, params, def_names[:i])
        defs.append(CheckedExpr(dname, text, check_expression(text, names=roles, name=dname, expr_index=i)))
    roles = _roles(variables, params, def_names)
    eqs = []
    for i, text in enumerate(spec.equations):
        ename = equation_name(spec.kind, variables, i)
        eqs.append(CheckedExpr(ename, text, check_expression(text, names=roles, name=ename, expr_index=i)))
    return CheckedSystem(spec.kind, variables, params, tuple(defs), tuple(eqs))


_STMT = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(')?\s*=(?!=)")


def parse_text(text: str | Mapping[str, str], *, kind: str, variables, params=()) -> tuple[tuple[str, ...], tuple[tuple[str, str], ...]]:
    """Split a user text (or mapping) into ``(equations, definitions)`` and check each
    expression, reporting errors at the user's line and column.

    Text form: lines ``x' = …`` (one per state variable; ``label = …`` for fields),
    ``name = …`` definitions, ``#`` comments, blank lines. Mapping form: keys ``"x"`` or
    ``"x'"`` (or ``"label"``) are equations, any other key a definition (in order).
    """
    from .spec import SpecError

    variables = tuple(variables)
    params = tuple(params)
    for v in variables:
        check_identifier(v, what="state variable name")
    if len(variables) != 3:
        raise SpecError(f"exactly three state variables are needed, got {variables!r}")
    eq_keys = ["label"] if kind == "field" else list(variables)
    # statements: (target, is_equation, expr text, line, col0, full line)
    stmts: list[tuple[str, bool, str, int, int, str]] = []
    if isinstance(text, Mapping):
        for key, expr in text.items():
            key = str(key).strip()
            is_eq = key.rstrip("'") in eq_keys and (kind != "field" or key == "label")
            target = key.rstrip("'") if is_eq else key
            if not is_eq and key.endswith("'"):
                raise ExpressionError(f"unknown state variable '{key[:-1]}' (variables: {', '.join(variables)})", name=key)
            stmts.append((target, is_eq, expr, 1, 0, expr if isinstance(expr, str) else ""))
    elif isinstance(text, str):
        for lineno, raw in enumerate(text.splitlines(), start=1):
            body = raw.split("#", 1)[0]
            if not body.strip():
                continue
            m = _STMT.match(body)
            if not m:
                col = len(body) - len(body.lstrip()) + 1
                raise ExpressionError(
                    "expected a statement `x' = expression` or `name = expression`",
                    line=lineno, col=col, text=raw)
            target, prime = m.group(1), m.group(2)
            if prime:
                if kind == "field":
                    raise ExpressionError("a field has no equations x' = ...; write `label = expression`",
                                          line=lineno, col=m.start(1) + 1, text=raw)
                if target not in variables:
                    raise ExpressionError(f"unknown state variable '{target}' (variables: {', '.join(variables)})",
                                          line=lineno, col=m.start(1) + 1, text=raw)
                is_eq = True
            else:
                is_eq = kind == "field" and target == "label"
            stmts.append((target, is_eq, body[m.end():], lineno, m.end(), raw))
    else:
        raise ExpressionError(f"expressions must be a text or a mapping, got {type(text).__name__}")

    def_names: list[str] = []
    eqs: dict[str, str] = {}
    definitions: list[tuple[str, str]] = []
    # first pass: names (definitions may only use earlier ones; equations all of them)
    for target, is_eq, expr, lineno, col0, raw in stmts:
        if is_eq:
            if target in eqs:
                raise ExpressionError(f"second equation for '{target}'", line=lineno, col=1, text=raw,
                                      name=equation_name(kind, variables, 0) if kind == "field" else f"{target}'")
            eqs[target] = expr
        else:
            if target in def_names:
                raise ExpressionError(f"'{target}' defined twice", line=lineno, col=1, text=raw, name=target)
            if target in variables:
                raise ExpressionError(f"'{target}' is a state variable; write its equation as {target}' = ...",
                                      line=lineno, col=1, text=raw, name=target)
            if target in params:
                raise ExpressionError(f"'{target}' is a parameter and cannot be redefined",
                                      line=lineno, col=1, text=raw, name=target)
            try:
                check_identifier(target, what="definition name")
            except SpecError as exc:
                raise ExpressionError(str(exc), line=lineno, col=1, text=raw, name=target) from None
            def_names.append(target)
    missing = [k for k in eq_keys if k not in eqs]
    if missing:
        what = "label = ..." if kind == "field" else ", ".join(f"{k}' = ..." for k in missing)
        raise ExpressionError(f"missing equation(s): {what}")
    seen_defs: list[str] = []
    for target, is_eq, expr, lineno, col0, raw in stmts:
        roles = _roles(variables, params, def_names if is_eq else seen_defs)
        ename = equation_name(kind, variables, 0) if kind == "field" else (f"{target}'" if is_eq else target)
        idx = eq_keys.index(target) if is_eq else len(seen_defs)
        check_expression(expr, names=roles, name=ename, expr_index=idx, line=lineno, col0=col0,
                         full_line=raw if isinstance(raw, str) and raw else None)
        if not is_eq:
            seen_defs.append(target)
            definitions.append((target, expr.strip()))
    return tuple(eqs[k].strip() for k in eq_keys), tuple(definitions)
