"""The expression whitelist for xacro's ``${...}`` and ``$(eval ...)``, checked on Python's AST.

xacro evaluates its expressions with Python's ``eval``, guarded only by a ban on names that start
with ``__``, which ``${(lambda: ...)()}`` and friends walk around. :func:`check_expression` parses
an expression and accepts only what robot descriptions need: arithmetic, comparisons, boolean
logic, conditional expressions, names, constants, literal lists/tuples/dicts/sets, subscripts and
slices, attribute access without ``_``-prefixed names, and calls of whitelisted functions
(``math``, a few builtins, xacro's own helpers) or harmless ``str``/``list``/``dict`` methods.
Everything else (lambdas, comprehensions, ``:=``, ``*``/``**`` unpacking, ``str.format``, dunder
and private attributes) is refused with a message naming the construct.

Pure and standalone (imports nothing from robokin): the sandboxed worker loads it by file path.
"""

from __future__ import annotations

import ast
import math

__all__ = ["ForbiddenExpression", "check_expression", "PYTHON_NAMESPACE", "CALLABLE_NAMES"]


class ForbiddenExpression(Exception):
    """An expression that uses a construct outside the whitelist; the message names it."""


#: Constructs refused outright, with the name used in the message.
_FORBIDDEN_NODES: dict[type[ast.AST], str] = {
    ast.Lambda: "lambda",
    ast.ListComp: "list comprehension",
    ast.SetComp: "set comprehension",
    ast.DictComp: "dict comprehension",
    ast.GeneratorExp: "generator expression",
    ast.NamedExpr: "assignment expression (:=)",
    ast.Starred: "star unpacking (*x)",
    ast.Await: "await",
    ast.Yield: "yield",
    ast.YieldFrom: "yield from",
}

_ALLOWED_NODES: tuple[type[ast.AST], ...] = (
    ast.Expression, ast.BoolOp, ast.And, ast.Or, ast.BinOp, ast.UnaryOp, ast.Compare, ast.IfExp,
    ast.Call, ast.keyword, ast.Constant, ast.Attribute, ast.Subscript, ast.Slice, ast.Name,
    ast.Load, ast.List, ast.Tuple, ast.Dict, ast.Set, ast.JoinedStr, ast.FormattedValue,
    # operators
    ast.Add, ast.Sub, ast.Mult, ast.Div, ast.FloorDiv, ast.Mod, ast.Pow, ast.BitAnd, ast.BitOr,
    ast.BitXor, ast.LShift, ast.RShift, ast.UAdd, ast.USub, ast.Not, ast.Invert,
    ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.In, ast.NotIn, ast.Is, ast.IsNot,
)

_MATH_FUNCTIONS = frozenset(k for k, v in vars(math).items()
                            if not k.startswith("_") and callable(v))

#: Builtins kept in xacro's ``python`` namespace (``type`` and ``vars`` are dropped).
PYTHON_NAMESPACE = frozenset({
    "list", "dict", "map", "len", "str", "float", "int", "bool", "True", "False", "min", "max",
    "round", "abs", "all", "any", "complex", "divmod", "enumerate", "filter", "frozenset", "hash",
    "isinstance", "ord", "repr", "reversed", "slice", "set", "sum", "tuple", "zip", "sorted",
    "range",
})

#: Functions that may be called by bare name: builtins xacro exposes, math, xacro's helpers
#: (``load_yaml`` and friends) and the functions of ``$(eval ...)`` (``arg``, ``env``, ...).
CALLABLE_NAMES = frozenset(PYTHON_NAMESPACE - {"True", "False"}) | _MATH_FUNCTIONS | frozenset({
    "load_yaml", "dotify", "abs_filename", "arg", "dirname", "env", "optenv", "find",
})

_XACRO_NAMESPACE = frozenset({
    "load_yaml", "dotify", "abs_filename", "arg", "tokenize", "fatal", "message", "warning",
    "error", "print_location",
})

#: Methods of str, list, dict and numbers that may be called on any value.
_SAFE_METHODS = frozenset({
    # str
    "upper", "lower", "strip", "lstrip", "rstrip", "split", "rsplit", "splitlines", "join",
    "replace", "startswith", "endswith", "find", "rfind", "index", "rindex", "count",
    "capitalize", "title", "casefold", "swapcase", "zfill", "center", "ljust", "rjust",
    "partition", "rpartition", "removeprefix", "removesuffix", "isdigit", "isdecimal",
    "isnumeric", "isalpha", "isalnum", "isspace", "islower", "isupper",
    # dict, list
    "get", "keys", "values", "items", "copy",
    # numbers
    "is_integer", "conjugate", "bit_length",
})

#: Attribute names refused even without a leading underscore (format strings reach dunders;
#: frames, generators and tracebacks reach globals).
_DENIED_ATTRIBUTES = frozenset({
    "format", "format_map", "mro", "gi_frame", "gi_code", "gi_yieldfrom", "cr_frame", "cr_code",
    "ag_frame", "ag_code", "f_globals", "f_locals", "f_builtins", "f_back", "f_code", "tb_frame",
    "tb_next", "func_globals", "func_code",
})


def check_expression(source: str, where: str = "${...}") -> ast.Expression:
    """Parse ``source`` as one Python expression and check it against the whitelist.

    Args:
        source: the expression text, after xacro's substitutions.
        where: how the expression was written, for the message (``"${...}"`` or ``"$(eval ...)"``).

    Returns:
        The parsed expression, ready for ``compile(tree, filename, "eval")``.

    Raises:
        ForbiddenExpression: a construct outside the whitelist, or a syntax error.
    """
    text = source.strip()
    try:
        tree = ast.parse(text, "<robokin-check>", mode="eval")
    except SyntaxError as exc:
        raise ForbiddenExpression(f"invalid expression in {where}: {exc.msg}: {_clip(text)!r}") \
            from None
    nodes = list(ast.walk(tree))
    # the most telling problem first: "lambda" before "dunder attribute" before "calling ..."
    tiers = ((_FORBIDDEN_NODES.get(type(n)) for n in nodes), (_problem(n) for n in nodes),
             (_call_problem(n.func) for n in nodes if isinstance(n, ast.Call)))
    for problem in (p for tier in tiers for p in tier):
        if problem is not None:
            raise ForbiddenExpression(f"forbidden expression in {where}: {problem} is not allowed"
                                      f" in {_clip(text)!r}")
    return tree


def _clip(text: str, limit: int = 120) -> str:
    return text if len(text) <= limit else text[:limit] + "..."


def _problem(node: ast.AST) -> str | None:
    """What is wrong with this one node (calls aside: see :func:`_call_problem`), or None."""
    for kind, name in _FORBIDDEN_NODES.items():
        if isinstance(node, kind):
            return name
    if not isinstance(node, _ALLOWED_NODES):
        return f"the construct {type(node).__name__}"
    if isinstance(node, ast.Name) and node.id.startswith("__"):
        return f"the dunder name {node.id!r}"
    if isinstance(node, ast.Attribute):
        return _attribute_problem(node)
    if isinstance(node, ast.Dict) and any(k is None for k in node.keys):
        return "dict unpacking (**x)"
    if isinstance(node, ast.keyword) and node.arg is None:
        return "keyword unpacking (**x)"
    return None


def _attribute_problem(node: ast.Attribute) -> str | None:
    attr = node.attr
    if attr.startswith("__"):
        return f"the dunder attribute {attr!r}"
    if attr.startswith("_"):
        return f"the private attribute {attr!r}"
    if attr in _DENIED_ATTRIBUTES:
        return f"the attribute {attr!r}"
    if isinstance(node.value, ast.Name):
        allowed = {"python": PYTHON_NAMESPACE, "xacro": _XACRO_NAMESPACE}.get(node.value.id)
        if allowed is not None and attr not in allowed:
            return f"{node.value.id}.{attr}"
    return None


def _call_problem(func: ast.expr) -> str | None:
    if isinstance(func, ast.Name):
        if func.id in CALLABLE_NAMES:
            return None
        return f"calling {func.id!r} (only math functions, xacro's helpers and the builtins " \
               "xacro exposes may be called)"
    if isinstance(func, ast.Attribute):
        owner = func.value.id if isinstance(func.value, ast.Name) else None
        if owner == "math" and func.attr in _MATH_FUNCTIONS:
            return None
        if owner in ("python", "xacro"):
            return None  # the attribute check already limited it to the namespace whitelist
        if func.attr in _SAFE_METHODS:
            return None
        return f"calling the method {func.attr!r}"
    return f"calling the result of {type(func).__name__}"
