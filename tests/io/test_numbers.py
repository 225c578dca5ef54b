"""URDF's number grammar: accepted spellings, refused ones with their reasons, vectors."""

from __future__ import annotations

import math
import sys

import pytest
from hypothesis import given
from hypothesis import strategies as st

from robokin.errors import ParseError
from robokin.io.numbers import NumberError, parse_number, parse_vector, read_number, read_vector
from robokin.io.problems import ParseProblem
from robokin.model import SourceSpan


@pytest.mark.parametrize("text, value", [
    ("1", 1.0), ("-0.5", -0.5), ("+.5", 0.5), ("3.", 3.0), (" 1e-3\n", 1e-3), ("2.5E+02", 250.0),
    ("0", 0.0), ("-0", 0.0), ("1e-400", 0.0), ("1.7976931348623157e308", sys.float_info.max),
])
def test_accepted(text, value):
    assert parse_number(text) == value


@pytest.mark.parametrize("text, reason", [
    ("1_000", "digit separators"), ("0,5", "decimal separator is '.'"), ("nan", "not finite"),
    ("-inf", "not finite"), ("Infinity", "not finite"), ("1e999", "overflows"),
    ("0x1A", "hexadecimal"), ("\u0661\u0662", "ASCII"), ("", "empty"), ("1 2", "several"),
    ("e5", "expected digits"), (".", "expected digits"), ("1e", "expected digits"),
    ("1.2.3", "expected digits"), ("--1", "expected digits"), ("1f", "expected digits"),
])
def test_refused_with_reason(text, reason):
    with pytest.raises(NumberError) as info:
        parse_number(text)
    assert info.value.kind == "number"
    assert reason in info.value.reason


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_repr_of_any_finite_float_reads_back_exactly(x):
    assert parse_number(repr(x)) == x


def test_vector_exact_count():
    assert parse_vector(" 1\t2\n 3 ", 3) == (1.0, 2.0, 3.0)
    for text, count in [("1 2", 3), ("1 2 3 4", 3), ("", 3)]:
        with pytest.raises(NumberError) as info:
            parse_vector(text, count)
        assert info.value.kind == "count"
    with pytest.raises(NumberError, match="not commas"):
        parse_vector("1,2,3", 3)
    with pytest.raises(NumberError) as info:
        parse_vector("1 nan 3", 3)
    assert info.value.kind == "number"


def test_vector_splits_on_ascii_whitespace_only():
    with pytest.raises(NumberError):
        parse_vector("1\u00a02 3", 3)  # a no-break space does not separate


SPAN = SourceSpan("f.urdf", 12, 7, "link[@name='a']/inertial/mass")


def test_read_number_raises_with_location_without_a_list():
    with pytest.raises(ParseError) as info:
        read_number("1_000", element="mass", attribute="value", span=SPAN, problems=None)
    err = info.value
    assert (err.path, err.line, err.column) == ("f.urdf", 12, 7)
    assert "'value'" in err.reason and "'1_000'" in err.reason


def test_read_number_records_with_a_list():
    problems: list[ParseProblem] = []
    assert read_number("0,5", element="mass", attribute="value", span=SPAN, problems=problems) is None
    assert read_vector("1 2", 3, element="origin", attribute="xyz", span=SPAN, problems=problems) is None
    assert [(p.kind, p.attribute, p.span) for p in problems] == [("number", "value", SPAN),
                                                                ("count", "xyz", SPAN)]
    assert read_number(None, element="mass", attribute="value", span=SPAN, problems=problems) is None
    assert len(problems) == 2
    assert math.isclose(read_number("2", element="m", attribute="v", span=SPAN, problems=problems), 2.0)
