"""The expression guard of xacro expressions, in process (no subprocess needed): the static
whitelist, and the run-time checks of guarded code set up exactly as the worker sets them up."""

from __future__ import annotations

import ast
import math
import re

import pytest
import xacro

from robokin.io import _xacro_worker as worker
from robokin.io._xacro_guard import (
    ForbiddenExpression,
    Scope,
    check_expression,
    compile_expression,
    evaluate,
    guard_tree,
    make_helpers,
)
from robokin.io._xacro_guard import __name__ as guard_module_name

ACCEPTED = [
    "pi/2", "radians(90)", "math.pi * 2", "math.sin(0.5) ** 2 + cos(0.5) ** 2",
    "-a if flag else +b", "x > 1 and not y or z", "1 < x <= 3", "'left' in side",
    "abs(-1)", "min(1, 2)", "max([1, 2])", "round(0.123456, 3)", "int('3')", "float(x)",
    "len(names)", "str(3) + 'm'", "bool(0)", "list((1, 2))", "dict(a=1)",
    "python.sorted([3, 1])", "python.sum([1, 2])", "python.range(3)",
    "xacro.load_yaml('dims.yaml')", "load_yaml('d.yaml')", "xacro.arg('name')",
    "cfg.arm.length", "cfg['arm']['length']", "values[1:3]", "values[-1]",
    "[1, 2, 3]", "(1, 2)", "{'a': 1}", "{1, 2}", "'a_b'.split('_')", "', '.join(names)",
    "name.upper().startswith('L')", "d.get('k', 0)", "f'{x}_link'", "2 ** 10",
    "x // 2 % 3", "None is None",
    "arg('x') + 1", "env('X')", "optenv('X', 'd')", "find('pkg')",
]

REJECTED = [
    ("(lambda: 1)()", "lambda"),
    ("(lambda: __import__('os').system('touch X'))()", "lambda"),
    ("[x for x in range(3)]", "list comprehension"),
    ("{x for x in y}", "set comprehension"),
    ("{k: v for k, v in y}", "dict comprehension"),
    ("sum(x for x in y)", "generator expression"),
    ("(y := 3)", "assignment expression"),
    ("max(*values)", "star unpacking"),
    ("dict(**options)", "keyword unpacking"),
    ("{**options}", "dict unpacking"),
    ("''.__class__", "dunder attribute '__class__'"),
    ("''.__class__.__mro__", "dunder attribute"),
    ("().__class__.__base__.__subclasses__()", "dunder attribute"),
    ("__import__('os')", "dunder name '__import__'"),
    ("__builtins__", "dunder name"),
    ("__robokin_call(open, '/etc/passwd')", "dunder name '__robokin_call'"),
    ("cfg._args", "private attribute '_args'"),
    ("'{0.__class__}'.format(1)", "'format'"),
    ("'{x}'.format_map(d)", "'format_map'"),
    ("int.mro()", "'mro'"),
    ("python.type(1)", "python.type"),
    ("python.vars(x)", "python.vars"),
    ("python.map(str, x)", "python.map"),
    ("python.filter(None, x)", "python.filter"),
    ("python.issubclass(x, y)", "python.issubclass"),
    ("xacro.parse('x')", "xacro.parse"),
    ("math.nosuch", "math.nosuch"),
    ("getattr(x, 'y')", "the builtin 'getattr'"),
    ("eval('1')", "the builtin 'eval'"),
    ("exec('x')", "the builtin 'exec'"),
    ("open('/etc/passwd')", "calling 'open'"),
    # the payloads: map over callables, getattr passed as a value
    ("list(map(getattr, [getattr], ['_'+'_self_'+'_']))[0]", "the builtin 'map'"),
    ("xacro.load_yaml(list(map(str.encode, [xacro.abs_filename('evil/package.xml')]))[0])",
     "the builtin 'map'"),
    ("len(list(map(xacro.message, ['x'*10**8]*30)))", "the builtin 'map'"),
    ("max([1], key=getattr)", "the builtin 'getattr'"),
    ("some_property(1)", "calling 'some_property'"),
    ("cfg.items()[0]()", "calling the result of Subscript"),
    ("names.append(1)", "calling the method 'append'"),
    ("f'{x.__class__}'", "dunder attribute"),
    ("f'{(lambda: 1)()}'", "lambda"),
    ("x = 1", "invalid expression"),
    ("import os", "invalid expression"),
    ("'a\0b'", "invalid expression"),
]

#: The attributes refused by name although they have no leading underscore. Spelled out here
#: (not imported) so that dropping one from the guard fails this test.
DENIED_ATTRIBUTES = ["format", "format_map", "mro", "gi_frame", "gi_code", "gi_yieldfrom",
                     "cr_frame", "cr_code", "ag_frame", "ag_code", "f_globals", "f_locals",
                     "f_builtins", "f_back", "f_code", "tb_frame", "tb_next", "func_globals",
                     "func_code"]


@pytest.mark.parametrize("source", ACCEPTED)
def test_expressions_descriptions_need_are_accepted(source):
    tree = check_expression(source)
    assert isinstance(tree, ast.Expression)
    compile(guard_tree(tree), "<test>", "eval")  # the guarded tree is compilable


@pytest.mark.parametrize("source, construct", REJECTED)
def test_dangerous_constructs_are_refused_by_name(source, construct):
    with pytest.raises(ForbiddenExpression) as info:
        check_expression(source)
    message = str(info.value)
    assert construct in message
    assert "\n" not in message


@pytest.mark.parametrize("attr", DENIED_ATTRIBUTES)
def test_every_denied_attribute_is_refused_in_the_tree_and_at_run_time(attr):
    with pytest.raises(ForbiddenExpression, match=f"the attribute '{attr}' is not allowed"):
        check_expression(f"thing.{attr}")
    with pytest.raises(ForbiddenExpression, match=f"the attribute '{attr}'"):
        make_helpers([]).attr("text", attr)  # a guarded tree built by other means: still refused


def test_message_says_where_the_expression_was_written():
    with pytest.raises(ForbiddenExpression, match=r"in \$\(eval \.\.\.\)"):
        check_expression("[c for c in 'ab']", "$(eval ...)")


def test_long_expressions_are_clipped_in_the_message():
    with pytest.raises(ForbiddenExpression) as info:
        check_expression("(lambda: 1)() + " + " + ".join(["1"] * 200))
    assert len(str(info.value)) < 300


@pytest.mark.parametrize("source", ["'a b'.split()", "cfg.arm", "x.real", "python.len([1])",
                                    "xacro.arg('a')"])
def test_eval_allows_no_attribute_access_but_math(source):
    with pytest.raises(ForbiddenExpression, match=r"attribute access .* \(only math\.NAME\)"):
        check_expression(source, "$(eval ...)", attributes=False)
    check_expression("math.pi * math.cos(x) + sin(y)", "$(eval ...)", attributes=False)


def test_guard_module_is_standalone():
    import sys

    module = sys.modules[guard_module_name]
    assert not [name for name in vars(module) if name == "robokin"]
    source = open(module.__file__).read()
    assert not re.search(r"^\s*(from|import)\s+(robokin|\.)", source, re.M)  # loaded by path


# -- run time: the helpers, set up as the worker sets them up -------------------------------------

@pytest.fixture(scope="module")
def env():
    """The worker's pruned symbol table and its run-time helpers for ``${...}``."""
    from robokin.io import _xacro_guard as guard

    symbols = xacro.create_global_symbols()
    namespaces = worker._prune_symbols(symbols, guard)
    helpers = make_helpers(worker._callables(symbols, namespaces), namespaces,
                           (xacro.YamlDictWrapper,), (xacro.NameSpace,))
    table = xacro.Table(symbols)
    table["cfg"] = xacro.YamlDictWrapper({"arm": {"length": 0.5, "items": [1, 2]}, "keys": 3})
    table["name"] = "left_arm"
    table["values"] = [3, 1, 2]
    return table, helpers


def run(env, source, **extra):
    table, helpers = env
    return evaluate(compile_expression(source), Scope(extra, table), helpers)


@pytest.mark.parametrize("source, expected", [
    ("'a_b'.split('_')", ["a", "b"]),
    ("cfg.arm.length * 2", 1.0),
    ("cfg['arm']['items'][1]", 2),
    ("cfg.get('none', 7)", 7),
    ("sorted(cfg.keys())", ["arm", "keys"]),  # a dict method comes before the key of that name
    ("name.upper().startswith('LEFT')", True),
    ("math.pi / 2 == pi / 2", True),
    ("python.sorted(values)", [1, 2, 3]),
    ("max(values) + min(1, 2)", 4),
    ("len(python.range(4))", 4),
    ("f'{name}_link'", "left_arm_link"),
    ("python.isinstance(values, list)", True),
    ("(2.5).is_integer() or (3).bit_length()", 2),
    ("xacro.dotify({'a': 1}).a", 1),
    ("round(radians(180), 4)", round(math.pi, 4)),
])
def test_guarded_code_computes_what_xacro_computes(env, source, expected):
    assert run(env, source) == expected


@pytest.mark.parametrize("source, reason", [
    ("str.upper('a')", "the attribute 'upper' of the type 'str'"),  # methods of types: no
    ("str.encode", "the attribute 'encode' of the type 'str'"),
    ("name.encode", "the attribute 'encode' of a str value"),
    ("values.count.real", "the attribute 'real' of the function 'count'"),
    ("sorted(values, key=len)", "passing the function 'len' as an argument"),
    ("max(values, key=round)", "passing the function 'round' as an argument"),
    ("max(values, key=python.abs)", "passing the function 'abs' as an argument"),
    ("min(values, default=str)", None),  # a whitelisted type is data, it is never called
    ("python.parent", "python.parent"),
    ("xacro.load_yaml.real", "the attribute 'real' of the function 'load_yaml'"),
    ("list[int]", "subscripting the type 'list'"),
    ("dict[str, int]", "subscripting the type 'dict'"),
    ("python.type", "python.type"),
    # found by the fuzz test: `|` on types builds a types.UnionType, an object outside the whitelist
    ("None | str", "the type 'str' as an operand of an operator"),
    ("int | float", "the type 'int' as an operand of an operator"),
    ("len + 1", "the function 'len' as an operand of an operator"),
])
def test_what_the_tree_cannot_show_is_refused_when_it_runs(env, source, reason):
    if reason is None:
        assert run(env, source) == 1
        return
    with pytest.raises(ForbiddenExpression) as info:
        run(env, source)
    assert reason in str(info.value)


def test_strings_that_spell_names_reach_nothing(env):
    # the name ban cannot be walked around with strings: there is no getattr, and a key of a
    # data namespace is data, never an attribute
    assert run(env, "'_' + '_class_' + '_'") == "__class__"
    with pytest.raises(ForbiddenExpression, match="the builtin 'getattr'"):
        run(env, "getattr(name, '_' + '_class_' + '_')")
    with pytest.raises(NameError):
        run(env, "gettattr")  # an unknown name stays unknown
    with pytest.raises((KeyError, AttributeError)):
        run(env, "cfg['_' + '_class_' + '_']")


def test_the_removed_builtins_are_not_in_the_table(env):
    table, _ = env
    for name in ("map", "filter", "type", "vars", "issubclass", "getattr", "open", "object"):
        with pytest.raises((NameError, ForbiddenExpression)):
            run(env, f"[{name}][0]")  # not even as a value
        assert name not in table["python"] and name not in table


def test_helpers_cannot_be_shadowed_by_the_scope(env):
    # a symbol table that holds the helper's name (a macro parameter, a namespace) is never asked
    calls = []

    def impostor(*args):
        calls.append(args)
        return "impostor"

    assert run(env, "len('abc')", __robokin_call=impostor, __builtins__={"open": open}) == 3
    assert calls == []


def test_evaluation_has_no_builtins(env):
    _, helpers = env
    with pytest.raises(NameError):
        evaluate(compile_expression("len('x')"), Scope({}), helpers)  # nothing unless given


def test_a_function_outside_the_whitelist_is_not_called_under_a_whitelisted_name(env):
    import os

    _, helpers = env
    with pytest.raises(ForbiddenExpression, match="calling the function 'system'"):
        evaluate(compile_expression("len('true')"), Scope({"len": os.system}), helpers)
