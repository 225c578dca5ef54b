"""The AST whitelist applied to xacro expressions, in process (no subprocess needed)."""

from __future__ import annotations

import ast

import pytest

from robokin.io._xacro_guard import ForbiddenExpression, check_expression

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
    ("cfg._args", "private attribute '_args'"),
    ("'{0.__class__}'.format(1)", "'format'"),
    ("'{x}'.format_map(d)", "'format_map'"),
    ("int.mro()", "'mro'"),
    ("python.type(1)", "python.type"),
    ("python.vars(x)", "python.vars"),
    ("xacro.parse('x')", "xacro.parse"),
    ("getattr(x, 'y')", "calling 'getattr'"),
    ("eval('1')", "calling 'eval'"),
    ("open('/etc/passwd')", "calling 'open'"),
    ("exec('x')", "calling 'exec'"),
    ("some_property(1)", "calling 'some_property'"),
    ("cfg.items()[0]()", "calling the result of Subscript"),
    ("names.append(1)", "calling the method 'append'"),
    ("f'{x.__class__}'", "dunder attribute"),
    ("f'{(lambda: 1)()}'", "lambda"),
    ("x = 1", "invalid expression"),
    ("import os", "invalid expression"),
]


@pytest.mark.parametrize("source", ACCEPTED)
def test_expressions_descriptions_need_are_accepted(source):
    tree = check_expression(source)
    assert isinstance(tree, ast.Expression)
    compile(tree, "<test>", "eval")  # the returned tree is compilable as it stands


@pytest.mark.parametrize("source, construct", REJECTED)
def test_dangerous_constructs_are_refused_by_name(source, construct):
    with pytest.raises(ForbiddenExpression) as info:
        check_expression(source)
    message = str(info.value)
    assert construct in message
    assert "\n" not in message


def test_message_says_where_the_expression_was_written():
    with pytest.raises(ForbiddenExpression, match=r"in \$\(eval \.\.\.\)"):
        check_expression("[c for c in 'ab']", "$(eval ...)")


def test_long_expressions_are_clipped_in_the_message():
    with pytest.raises(ForbiddenExpression) as info:
        check_expression("(lambda: 1)() + " + " + ".join(["1"] * 200))
    assert len(str(info.value)) < 300
