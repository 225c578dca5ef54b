"""Fuzzing the expression guard: random expressions built from the node types the whitelist
allows, over the symbol table the worker really uses, never yield an object outside the
whitelist, at any node of the expression.

Each generated expression that passes the static check is guarded as the worker guards it; then
every sub-expression is wrapped in a recorder (this test's own transform, after the guard's), and
the recorder checks each value against this test's own notion of "allowed". The objects a
successful escape reaches first (a module, a frame, a code object, a non-whitelisted function, a
type's method, a generic alias, the planted secret) all fail that check, and
``test_the_recorder_catches_an_unguarded_escape`` shows it on an expression run without the guard.
"""

from __future__ import annotations

import ast
import math
import types

import pytest
import xacro
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robokin.io import _xacro_guard as guard
from robokin.io import _xacro_worker as worker

SECRET = object()
_RECORD = "rk_record"
#: Method names that are whitelisted for some plain value type (the test's copy).
_METHOD_NAMES = {
    "upper", "lower", "strip", "lstrip", "rstrip", "split", "rsplit", "splitlines", "join",
    "replace", "startswith", "endswith", "find", "rfind", "index", "rindex", "count",
    "capitalize", "title", "casefold", "swapcase", "zfill", "center", "ljust", "rjust",
    "partition", "rpartition", "removeprefix", "removesuffix", "isdigit", "isdecimal",
    "isnumeric", "isalpha", "isalnum", "isspace", "islower", "isupper", "get", "keys", "values",
    "items", "copy", "union", "intersection", "difference", "issubset", "issuperset",
    "is_integer", "conjugate", "bit_length",
}
#: Builtin types whose instances are plain data or iterators over plain data.
_DATA_TYPE_NAMES = {
    "NoneType", "bool", "int", "float", "complex", "str", "list", "tuple", "dict", "set",
    "frozenset", "range", "slice", "enumerate", "zip", "reversed", "list_reverseiterator",
    "dict_keys", "dict_values", "dict_items", "range_iterator",
}


def _inert(*args, **kwargs):
    return ""


_inert.secret = SECRET  # reachable only through a function's attributes


def _environment():
    """The worker's pruned symbols (with inert stand-ins for the functions that touch files or
    print), its helpers, and the objects a value may legitimately be."""
    symbols = xacro.create_global_symbols()
    for name in ("load_yaml", "message", "warning", "error", "print_location", "fatal"):
        if name in symbols["xacro"]:
            dict.__setitem__(symbols["xacro"], name, _inert)
        if name in symbols:
            dict.__setitem__(symbols, name, _inert)
    namespaces = worker._prune_symbols(symbols, guard)
    callables = worker._callables(symbols, namespaces)
    helpers = guard.make_helpers(callables, namespaces, (xacro.YamlDictWrapper,),
                                 (xacro.NameSpace,))
    table = xacro.Table(symbols)
    table["cfg"] = xacro.YamlDictWrapper({"arm": {"length": 0.5, "names": ["a", "b"]}, "n": 3})
    table["s"] = "a_b"
    table["lst"] = [1, 2, 3]
    table["x"] = 1.5
    allowed_ids = {id(c) for c in callables} | set(namespaces)
    return table, helpers, allowed_ids


TABLE, HELPERS, ALLOWED_IDS = _environment()


def is_allowed(value, depth: int = 0) -> bool:
    """This test's own notion of what evaluated code may hold."""
    if depth > 20:
        return True
    if value is SECRET:
        return False
    if id(value) in ALLOWED_IDS:
        return True
    kind = type(value)
    if isinstance(value, types.BuiltinMethodType):
        owner = value.__self__
        return not isinstance(owner, (type, types.ModuleType)) and \
            value.__name__ in _METHOD_NAMES and is_allowed(owner, depth + 1)
    if isinstance(value, (xacro.YamlDictWrapper, xacro.YamlListWrapper)) or (
            kind.__module__ == "builtins" and kind.__name__ in _DATA_TYPE_NAMES):
        if isinstance(value, dict):
            return all(is_allowed(k, depth + 1) and is_allowed(v, depth + 1)
                       for k, v in list(value.items())[:50])
        if isinstance(value, (list, tuple, set, frozenset)):
            return all(is_allowed(v, depth + 1) for v in list(value)[:50])
        return True
    return False


class _Recorder(ast.NodeTransformer):
    """Wrap every value-producing node of a guarded tree in ``rk_record(...)``."""

    def visit_JoinedStr(self, node: ast.JoinedStr) -> ast.AST:
        for value in node.values:
            if isinstance(value, ast.FormattedValue):
                value.value = self.visit(value.value)
        return self._wrap(node)

    def generic_visit(self, node: ast.AST) -> ast.AST:
        super().generic_visit(node)
        if isinstance(node, ast.expr) and not isinstance(node, (ast.Slice, ast.FormattedValue)):
            if isinstance(node, ast.Name) and node.id.startswith("__robokin"):
                return node
            return self._wrap(node)
        return node

    @staticmethod
    def _wrap(node: ast.expr) -> ast.expr:
        return ast.copy_location(ast.Call(ast.Name(_RECORD, ast.Load()), [node], []), node)


def run_recorded(tree: ast.Expression, *, guarded: bool = True) -> list:
    """Evaluate ``tree`` (guarded as the worker does, or not at all) and return every value seen
    at a node that is not allowed."""
    bad: list = []

    def record(value):
        if not is_allowed(value):
            bad.append(value)
        return value

    prepared = guard.guard_tree(tree) if guarded else tree
    code = compile(ast.fix_missing_locations(_Recorder().visit(prepared)), "<fuzz>", "eval")
    scope = guard.Scope({_RECORD: record}, TABLE)
    try:
        guard.evaluate(code, scope, HELPERS)
    except guard.ForbiddenExpression:
        pass
    except (ArithmeticError, AttributeError, KeyError, IndexError, LookupError, NameError,
            TypeError, ValueError, RecursionError):
        pass
    return bad


# --- the strategy: random trees of the allowed node types ----------------------------------------

_NAMES = ["len", "str", "int", "float", "list", "dict", "tuple", "sorted", "max", "min", "round",
          "bool", "python", "math", "xacro", "cfg", "s", "lst", "x", "pi", "sin", "radians",
          "abs_filename", "dotify", "load_yaml", "True", "False", "undefined_name", "range"]
_ATTRS = ["split", "upper", "join", "get", "keys", "items", "values", "real", "imag", "arm",
          "length", "names", "n", "len", "str", "sorted", "isinstance", "abs", "zip", "enumerate",
          "reversed", "slice", "pi", "sin", "cos", "message", "dotify", "load_yaml", "arg",
          "tokenize", "fatal", "encode", "decode", "parent", "root", "top", "secret", "copy",
          "index", "count", "fromkeys", "maketrans", "from_bytes", "hex", "append", "pop",
          "update", "setdefault", "translate", "is_integer", "conjugate", "bit_length",
          "unevaluated", "recursive", "depth"]
_KEYWORDS = ["key", "default", "sep", "f", "start", "reverse"]

_constants = st.one_of(
    st.integers(-3, 3), st.sampled_from([0.5, -1.25, 2.0]), st.booleans(), st.none(),
    st.sampled_from(["a_b", "_", "__class__", "split", "", "arm", "secret", "__globals__"]))
_leaves = st.one_of(st.builds(ast.Constant, _constants),
                    st.builds(lambda n: ast.Name(n, ast.Load()), st.sampled_from(_NAMES)))
_binops = st.sampled_from([ast.Add, ast.Sub, ast.Mult, ast.Div, ast.FloorDiv, ast.Mod,
                           ast.BitAnd, ast.BitOr, ast.BitXor])  # no Pow, no LShift: no hangs
_unaryops = st.sampled_from([ast.UAdd, ast.USub, ast.Not, ast.Invert])
_cmpops = st.sampled_from([ast.Eq, ast.NotEq, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.In, ast.NotIn,
                           ast.Is, ast.IsNot])


def _extend(children):
    names = st.builds(lambda n: ast.Name(n, ast.Load()), st.sampled_from(_NAMES))
    attribute = st.builds(lambda v, a: ast.Attribute(v, a, ast.Load()), children,
                          st.sampled_from(_ATTRS))
    funcs = st.one_of(names, attribute, children)
    keyword = st.builds(ast.keyword, st.sampled_from(_KEYWORDS), children)
    index = st.one_of(children, st.builds(ast.Slice, st.none() | children, st.none() | children,
                                          st.none()))
    fstring = st.builds(lambda v, c: ast.JoinedStr([ast.Constant("<"),
                                                    ast.FormattedValue(v, c, None)]),
                        children, st.sampled_from([-1, 114, 115]))
    return st.one_of(
        st.builds(lambda l, o, r: ast.BinOp(l, o(), r), children, _binops, children),
        st.builds(lambda o, v: ast.UnaryOp(o(), v), _unaryops, children),
        st.builds(lambda l, o, r: ast.Compare(l, [o()], [r]), children, _cmpops, children),
        st.builds(lambda o, vs: ast.BoolOp(o(), vs), st.sampled_from([ast.And, ast.Or]),
                  st.lists(children, min_size=2, max_size=3)),
        st.builds(ast.IfExp, children, children, children),
        st.builds(ast.Call, funcs, st.lists(children, max_size=3), st.lists(keyword, max_size=1)),
        attribute,
        st.builds(lambda v, i: ast.Subscript(v, i, ast.Load()), children, index),
        st.builds(lambda es: ast.List(es, ast.Load()), st.lists(children, max_size=3)),
        st.builds(lambda es: ast.Tuple(es, ast.Load()), st.lists(children, max_size=3)),
        st.builds(ast.Set, st.lists(children, min_size=1, max_size=3)),
        st.builds(lambda ks, vs: ast.Dict(ks, vs[:len(ks)]), st.lists(children, max_size=2),
                  st.lists(children, min_size=2, max_size=2)),
        fstring,
    )


expressions = st.recursive(_leaves, _extend, max_leaves=14).map(
    lambda e: ast.fix_missing_locations(ast.Expression(e)))


@settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(expressions)
def test_random_allowed_expressions_never_reach_an_object_outside_the_whitelist(tree):
    source = ast.unparse(tree)
    try:
        checked = guard.check_expression(source)
    except guard.ForbiddenExpression:
        return
    bad = run_recorded(checked)
    assert not bad, f"{source!r} reached {bad[0]!r}"


@settings(max_examples=300, deadline=None)
@given(expressions)
def test_every_generated_node_type_is_one_the_whitelist_names(tree):
    # the generator stays inside the allowed node types, so the fuzz above explores what the
    # static check lets through rather than what it refuses outright
    for node in ast.walk(tree):
        assert isinstance(node, guard.ALLOWED_NODES), type(node)


@pytest.mark.parametrize("source", [
    "len.__self__",                        # the builtins module
    "xacro.message.secret",                # an attribute planted on a function
    "(1).__class__.__subclasses__",        # a type's method
    "list[int]",                           # a generic alias
    "str.encode",                          # an unbound method of a type
])
def test_the_recorder_catches_an_unguarded_escape(source):
    tree = ast.parse(source, mode="eval")
    assert run_recorded(tree, guarded=False), "the recorder must see the escape"
    with pytest.raises(guard.ForbiddenExpression):  # and the real path refuses it
        guard.evaluate(guard.compile_expression(source), guard.Scope(TABLE), HELPERS)


def test_the_fuzz_environment_evaluates_ordinary_expressions():
    # a sanity check on the set-up: the same path computes real answers
    code = guard.compile_expression("round(cfg.arm.length * 2 + math.pi, 3)")
    assert guard.evaluate(code, guard.Scope(TABLE), HELPERS) == round(1.0 + math.pi, 3)
