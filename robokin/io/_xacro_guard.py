"""The expression guard for xacro's ``${...}`` and ``$(eval ...)``: a whitelist on Python's AST,
then code in which every call and every attribute access is checked when it runs.

xacro evaluates its expressions with Python's ``eval``, guarded only by a ban on names that start
with ``__``. Two layers replace that here:

1. :func:`check_expression` parses the final expression text (after xacro's property
   substitution) and accepts only what robot descriptions need: arithmetic, comparisons, boolean
   logic, conditional expressions, names, constants, literal lists/tuples/dicts/sets, subscripts
   and slices, f-strings, attribute access without ``_``-prefixed names, and calls of whitelisted
   functions (``math``, a few builtins, xacro's own helpers) or harmless ``str``/``list``/``dict``
   methods. ``$(eval ...)`` is stricter: no attribute access but ``math.NAME``. Lambdas,
   comprehensions, ``:=``, unpacking, ``str.format``, dunder and private names and higher-order
   builtins (``map``, ``filter``, ``getattr``, ...) are refused with a message naming the
   construct.
2. :func:`compile_expression` rewrites the checked tree so that ``f(x)`` runs as
   ``__robokin_call(f, x)``, ``a.b`` as ``__robokin_attr(a, 'b')`` and ``a[k]`` as
   ``__robokin_item(a)[k]``, and each operand of a binary operator passes ``__robokin_operand``,
   which refuses types and functions (``None | str`` would build a ``types.UnionType``, an object
   no xacro file needs). The helpers come from :func:`make_helpers`: a call goes through only
   to a whitelisted function (by identity), a whitelisted type, or a whitelisted method bound to a
   plain value, and never with a function as an argument (so nothing calls back); an attribute is
   served only from a whitelisted namespace, a data namespace (YAML, ``xacro:include ns=``) or a
   whitelisted method of a plain value; only plain values and namespaces are subscripted (not
   types). What a name cannot reach at run time, a string that spells it cannot reach either:
   there is no ``getattr``. :func:`evaluate` runs the code with empty ``__builtins__`` and a scope
   that never serves a ``__`` name, so the helpers cannot be shadowed.

Pure and standalone (imports nothing from robokin): the sandboxed worker loads it by file path.
"""

from __future__ import annotations

import ast
import math
import types
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

__all__ = [
    "ForbiddenExpression", "check_expression", "guard_tree", "compile_expression", "make_helpers",
    "evaluate", "Scope", "Helpers", "PYTHON_NAMESPACE", "CALLABLE_NAMES", "XACRO_NAMESPACE",
    "MATH_NAMES", "SAFE_METHODS", "VALUE_TYPES", "CALL_HELPER", "ATTR_HELPER", "ITEM_HELPER",
    "OPERAND_HELPER",
]


class ForbiddenExpression(Exception):
    """An expression that uses a construct outside the whitelist; the message names it."""


CALL_HELPER = "__robokin_call"
ATTR_HELPER = "__robokin_attr"
ITEM_HELPER = "__robokin_item"
OPERAND_HELPER = "__robokin_operand"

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

#: Every node type an accepted expression may hold.
ALLOWED_NODES: tuple[type[ast.AST], ...] = (
    ast.Expression, ast.BoolOp, ast.And, ast.Or, ast.BinOp, ast.UnaryOp, ast.Compare, ast.IfExp,
    ast.Call, ast.keyword, ast.Constant, ast.Attribute, ast.Subscript, ast.Slice, ast.Name,
    ast.Load, ast.List, ast.Tuple, ast.Dict, ast.Set, ast.JoinedStr, ast.FormattedValue,
    # operators
    ast.Add, ast.Sub, ast.Mult, ast.Div, ast.FloorDiv, ast.Mod, ast.Pow, ast.BitAnd, ast.BitOr,
    ast.BitXor, ast.LShift, ast.RShift, ast.UAdd, ast.USub, ast.Not, ast.Invert,
    ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.In, ast.NotIn, ast.Is, ast.IsNot,
)

#: The public names of ``math`` (functions and constants).
MATH_NAMES = frozenset(k for k in vars(math) if not k.startswith("_"))
_MATH_FUNCTIONS = frozenset(k for k in MATH_NAMES if callable(getattr(math, k)))

#: Builtins kept in xacro's ``python`` namespace: no ``type``, ``vars``, ``issubclass``, and no
#: higher-order ones (``map``, ``filter``).
PYTHON_NAMESPACE = frozenset({
    "list", "dict", "len", "str", "float", "int", "bool", "True", "False", "min", "max",
    "round", "abs", "all", "any", "complex", "divmod", "enumerate", "frozenset", "hash",
    "isinstance", "ord", "repr", "reversed", "slice", "set", "sum", "tuple", "zip", "sorted",
    "range",
})

#: Functions that may be called by bare name: builtins xacro exposes, math, xacro's helpers
#: (``load_yaml`` and friends) and the functions of ``$(eval ...)`` (``arg``, ``env``, ...).
CALLABLE_NAMES = frozenset(PYTHON_NAMESPACE - {"True", "False"}) | _MATH_FUNCTIONS | frozenset({
    "load_yaml", "dotify", "abs_filename", "arg", "dirname", "env", "optenv", "find",
})

#: What ``xacro.NAME`` may name.
XACRO_NAMESPACE = frozenset({
    "load_yaml", "dotify", "abs_filename", "arg", "tokenize", "fatal", "message", "warning",
    "error", "print_location",
})

#: Names refused wherever they appear, called or not (higher-order or reflective builtins).
_UNAVAILABLE_NAMES = frozenset({
    "map", "filter", "getattr", "setattr", "delattr", "hasattr", "eval", "exec", "compile",
    "globals", "locals", "vars", "breakpoint", "memoryview", "issubclass", "callable",
})

#: Methods of plain values that may be called, per type (looked up on the builtin type itself,
#: so a subclass cannot override them).
_METHODS: dict[type, frozenset[str]] = {
    str: frozenset({
        "upper", "lower", "strip", "lstrip", "rstrip", "split", "rsplit", "splitlines", "join",
        "replace", "startswith", "endswith", "find", "rfind", "index", "rindex", "count",
        "capitalize", "title", "casefold", "swapcase", "zfill", "center", "ljust", "rjust",
        "partition", "rpartition", "removeprefix", "removesuffix", "isdigit", "isdecimal",
        "isnumeric", "isalpha", "isalnum", "isspace", "islower", "isupper"}),
    dict: frozenset({"get", "keys", "values", "items", "copy"}),
    list: frozenset({"index", "count", "copy"}),
    tuple: frozenset({"index", "count"}),
    set: frozenset({"union", "intersection", "difference", "issubset", "issuperset", "copy"}),
    frozenset: frozenset({"union", "intersection", "difference", "issubset", "issuperset",
                          "copy"}),
    float: frozenset({"is_integer", "conjugate", "real", "imag"}),
    int: frozenset({"conjugate", "bit_length", "real", "imag", "numerator", "denominator"}),
    complex: frozenset({"conjugate", "real", "imag"}),
}
#: Every method name a call may name (the static check; the run-time check is per type).
SAFE_METHODS = frozenset().union(*_METHODS.values())
#: The plain value types (their instances may be passed around, their methods above called).
VALUE_TYPES: tuple[type, ...] = (str, dict, list, tuple, set, frozenset, float, int, complex, bool)
#: What may be subscripted (a dict: also xacro's namespaces and YAML's wrappers, dict subclasses).
_SUBSCRIPTABLE = (str, list, tuple, dict, range)

#: Attribute names refused even without a leading underscore (format strings reach dunders;
#: frames, generators and tracebacks reach globals; functions reach their closures).
_DENIED_ATTRIBUTES = frozenset({
    "format", "format_map", "mro", "gi_frame", "gi_code", "gi_yieldfrom", "cr_frame", "cr_code",
    "ag_frame", "ag_code", "f_globals", "f_locals", "f_builtins", "f_back", "f_code", "tb_frame",
    "tb_next", "func_globals", "func_code",
})


# --- layer 1: the whitelist on the tree --------------------------------------------------------

def check_expression(source: str, where: str = "${...}", *, attributes: bool = True
                     ) -> ast.Expression:
    """Parse ``source`` as one Python expression and check it against the whitelist.

    Args:
        source: the final expression text, after xacro's substitutions.
        where: how the expression was written, for the message (``"${...}"`` or ``"$(eval ...)"``).
        attributes: allow attribute access (``${...}``); False allows only ``math.NAME``
            (``$(eval ...)``).

    Returns:
        The parsed expression (unguarded; :func:`compile_expression` adds the run-time checks).

    Raises:
        ForbiddenExpression: a construct outside the whitelist, or a syntax error.
    """
    if not isinstance(source, str):
        raise ForbiddenExpression(f"invalid expression in {where}: not text")
    text = source.strip()
    try:
        tree = ast.parse(text, "<robokin-check>", mode="eval")
    except (SyntaxError, ValueError) as exc:  # ValueError: NUL bytes
        reason = getattr(exc, "msg", None) or str(exc)
        raise ForbiddenExpression(f"invalid expression in {where}: {reason}: {_clip(text)!r}") \
            from None
    nodes = list(ast.walk(tree))
    # the most telling problem first: "lambda" before "dunder attribute" before "calling ..."
    tiers = ((_FORBIDDEN_NODES.get(type(n)) for n in nodes),
             (_problem(n, attributes) for n in nodes),
             (_call_problem(n.func) for n in nodes if isinstance(n, ast.Call)))
    for problem in (p for tier in tiers for p in tier):
        if problem is not None:
            raise ForbiddenExpression(f"forbidden expression in {where}: {problem} is not allowed"
                                      f" in {_clip(text)!r}")
    return tree


def _clip(text: str, limit: int = 120) -> str:
    return text if len(text) <= limit else text[:limit] + "..."


def _problem(node: ast.AST, attributes: bool) -> str | None:
    """What is wrong with this one node (calls aside: see :func:`_call_problem`), or None."""
    for kind, name in _FORBIDDEN_NODES.items():
        if isinstance(node, kind):
            return name
    if not isinstance(node, ALLOWED_NODES):
        return f"the construct {type(node).__name__}"
    if isinstance(node, ast.Name):
        if node.id.startswith("__"):
            return f"the dunder name {node.id!r}"
        if node.id in _UNAVAILABLE_NAMES:
            return f"the builtin {node.id!r} (no higher-order or reflective builtins)"
    if isinstance(node, ast.Attribute):
        return _attribute_problem(node, attributes)
    if isinstance(node, ast.Dict) and any(k is None for k in node.keys):
        return "dict unpacking (**x)"
    if isinstance(node, ast.keyword) and node.arg is None:
        return "keyword unpacking (**x)"
    return None


def _attribute_problem(node: ast.Attribute, attributes: bool) -> str | None:
    attr = node.attr
    if attr.startswith("__"):
        return f"the dunder attribute {attr!r}"
    if attr.startswith("_"):
        return f"the private attribute {attr!r}"
    if attr in _DENIED_ATTRIBUTES:
        return f"the attribute {attr!r}"
    owner = node.value.id if isinstance(node.value, ast.Name) else None
    if not attributes and not (owner == "math" and attr in MATH_NAMES):
        return f"the attribute access .{attr} (only math.NAME)"
    allowed = {"python": PYTHON_NAMESPACE, "xacro": XACRO_NAMESPACE, "math": MATH_NAMES}.get(owner)
    if allowed is not None and attr not in allowed:
        return f"{owner}.{attr}"
    return None


def _call_problem(func: ast.expr) -> str | None:
    if isinstance(func, ast.Name):
        if func.id in CALLABLE_NAMES:
            return None
        return f"calling {func.id!r} (only math functions, xacro's helpers and the builtins " \
               "xacro exposes may be called)"
    if isinstance(func, ast.Attribute):
        owner = func.value.id if isinstance(func.value, ast.Name) else None
        if owner == "math":
            return None if func.attr in _MATH_FUNCTIONS else f"calling math.{func.attr}"
        if owner in ("python", "xacro"):
            return None  # the attribute check already limited it to the namespace whitelist
        if func.attr in SAFE_METHODS:
            return None
        return f"calling the method {func.attr!r}"
    return f"calling the result of {type(func).__name__}"


# --- layer 2: every call and attribute checked when it runs ------------------------------------

class _Guarded(ast.NodeTransformer):
    def visit_Call(self, node: ast.Call) -> ast.AST:
        func = self.visit(node.func)
        args = [self.visit(a) for a in node.args]
        keywords = [self.visit(k) for k in node.keywords]
        return ast.copy_location(ast.Call(ast.Name(CALL_HELPER, ast.Load()), [func, *args],
                                          keywords), node)

    def visit_Attribute(self, node: ast.Attribute) -> ast.AST:
        value = self.visit(node.value)
        return ast.copy_location(ast.Call(ast.Name(ATTR_HELPER, ast.Load()),
                                          [value, ast.Constant(node.attr)], []), node)

    def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
        def operand(value: ast.expr) -> ast.expr:
            return ast.copy_location(ast.Call(ast.Name(OPERAND_HELPER, ast.Load()), [self.visit(value)], []),
                                     value)

        return ast.copy_location(ast.BinOp(operand(node.left), node.op, operand(node.right)), node)

    def visit_Subscript(self, node: ast.Subscript) -> ast.AST:
        value = self.visit(node.value)
        subject = ast.copy_location(ast.Call(ast.Name(ITEM_HELPER, ast.Load()), [value], []), node)
        return ast.copy_location(ast.Subscript(subject, self.visit(node.slice), node.ctx), node)


def guard_tree(tree: ast.Expression) -> ast.Expression:
    """``tree`` with every call ``f(x)`` turned into ``__robokin_call(f, x)``, every attribute
    ``a.b`` into ``__robokin_attr(a, 'b')``, every subscript ``a[k]`` into
    ``__robokin_item(a)[k]`` and every operand ``a`` of ``a + b`` into ``__robokin_operand(a)``
    (a new tree; ``tree`` is left as it was)."""
    import copy

    return ast.fix_missing_locations(_Guarded().visit(copy.deepcopy(tree)))


def compile_expression(source: str, where: str = "${...}", filename: str = "<expression>", *,
                       attributes: bool = True) -> Any:
    """Check ``source`` (:func:`check_expression`), guard it (:func:`guard_tree`) and compile it
    for ``eval``; run the result with :func:`evaluate`.

    Raises:
        ForbiddenExpression: as :func:`check_expression`.
    """
    return compile(guard_tree(check_expression(source, where, attributes=attributes)), filename,
                   "eval")


class Scope:
    """A read-only view of a symbol table for ``eval``: never serves a name that starts with
    ``__`` (the helpers and the builtins always come from the globals)."""

    __slots__ = ("_tables",)

    def __init__(self, *tables: Any) -> None:
        self._tables = tables

    def __getitem__(self, key: str) -> Any:
        if not isinstance(key, str) or key.startswith("__"):
            raise KeyError(key)
        for table in self._tables:
            try:
                return table[key]
            except KeyError:
                continue
        raise KeyError(key)


@dataclass(frozen=True)
class Helpers:
    """The run-time checks guarded code calls (see :func:`make_helpers`)."""

    call: Callable[..., Any]
    attr: Callable[[Any, str], Any]
    item: Callable[[Any], Any]
    operand: Callable[[Any], Any]


def evaluate(code: Any, scope: Any, helpers: Helpers) -> Any:
    """Run ``code`` from :func:`compile_expression` with empty ``__builtins__``.

    Args:
        code: the compiled, guarded expression.
        scope: the :class:`Scope` its names are looked up in.
        helpers: from :func:`make_helpers`.
    """
    return eval(code, {"__builtins__": {}, CALL_HELPER: helpers.call, ATTR_HELPER: helpers.attr,
                       ITEM_HELPER: helpers.item, OPERAND_HELPER: helpers.operand}, scope)


def make_helpers(callables: Iterable[Any], namespaces: Mapping[int, frozenset[str]] | None = None,
                 data_types: tuple[type, ...] = (), namespace_types: tuple[type, ...] = (),
                 where: str = "${...}") -> Helpers:
    """The run-time checks of guarded code.

    Args:
        callables: the functions and types that may be called (compared by identity).
        namespaces: ``id(namespace) -> names`` for the namespaces whose attributes are restricted
            (xacro's ``python``, ``xacro`` and ``math``); ``namespace[name]`` serves them.
        data_types: dict types whose attributes are their keys (YAML's dict wrapper); their
            dict methods (``get``, ``keys``, ...) come first.
        namespace_types: symbol tables whose attributes are their keys and nothing else
            (``xacro:include ns=...``).
        where: for messages.
    """
    allowed = {id(c): c for c in callables}  # the values keep the objects (and their ids) alive
    restricted = dict(namespaces or {})
    allowed_types = tuple(c for c in allowed.values() if isinstance(c, type))

    def refuse(what: str) -> ForbiddenExpression:
        return ForbiddenExpression(f"forbidden expression in {where}: {what} is not allowed")

    def call(f: Any, /, *args: Any, **kwargs: Any) -> Any:
        if id(f) not in allowed and not _is_safe_method(f):
            raise refuse(f"calling {_describe(f)}")
        for a in (*args, *kwargs.values()):
            if callable(a) and not (isinstance(a, type) and a in allowed_types):
                raise refuse(f"passing {_describe(a)} as an argument (no callbacks)")
        return f(*args, **kwargs)

    def attr(obj: Any, name: str) -> Any:
        if not isinstance(name, str) or name.startswith("_") or name in _DENIED_ATTRIBUTES:
            raise refuse(f"the attribute {name!r}")
        names = restricted.get(id(obj))
        if names is not None:
            if name not in names:
                raise refuse(f"the attribute {name!r} of this namespace")
            return _lookup(obj, name)
        if isinstance(obj, namespace_types):
            return _lookup(obj, name)
        if isinstance(obj, data_types):
            if name in _METHODS[dict]:
                return vars(dict)[name].__get__(obj, dict)
            return obj[name]
        method = _value_method(obj, name)
        if method is None:
            raise refuse(f"the attribute {name!r} of {_describe(obj)}")
        return method

    def item(obj: Any) -> Any:
        if isinstance(obj, _SUBSCRIPTABLE) and not isinstance(obj, type):
            return obj
        raise refuse(f"subscripting {_describe(obj)}")

    def operand(value: Any) -> Any:
        if isinstance(value, (type, types.ModuleType)) or callable(value):
            raise refuse(f"{_describe(value)} as an operand of an operator")
        return value

    return Helpers(call, attr, item, operand)


def _lookup(table: Any, name: str) -> Any:
    try:
        return table[name]
    except KeyError:
        raise NameError(f"name {name!r} is not defined") from None


def _value_method(obj: Any, name: str) -> Any:
    """``obj.name`` for a whitelisted method (or number attribute) of a plain value, from the
    builtin type itself; None when there is none."""
    if isinstance(obj, type):
        return None
    for base in VALUE_TYPES[:-1]:  # a bool has int's methods
        if isinstance(obj, base):
            descriptor = vars(base).get(name) if name in _METHODS[base] else None
            return None if descriptor is None else descriptor.__get__(obj, base)
    return None


def _is_safe_method(f: Any) -> bool:
    """A builtin method bound to a plain value, with a whitelisted name for the value's type."""
    if not isinstance(f, types.BuiltinMethodType):
        return False
    owner = getattr(f, "__self__", None)
    if isinstance(owner, type):
        return False
    for base in VALUE_TYPES[:-1]:
        if isinstance(owner, base):
            return getattr(f, "__name__", None) in _METHODS[base]
    return False


def _describe(obj: Any) -> str:
    if isinstance(obj, type):
        return f"the type {obj.__name__!r}"
    name = getattr(obj, "__name__", None)
    if callable(obj):
        return f"the function {name!r}" if isinstance(name, str) else "a function"
    return f"a {type(obj).__name__} value"
