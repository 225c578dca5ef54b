"""KN01 / KN02 over the whole float range: the length of an axis is computed without overflow or
underflow, checked against exact rational arithmetic (fractions and decimals, not floats)."""

from __future__ import annotations

import math
from decimal import Decimal, getcontext
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.checks.rule import CheckContext
from robokin.checks.rules.kn01_axis_zero import JointAxisZero
from robokin.checks.rules.kn02_axis_not_unit import JointAxisNotUnit
from robokin.io import robot_from_urdf_string


def findings(axis: tuple[float, float, float]) -> tuple[list[str], list[str]]:
    xyz = " ".join(repr(float(c)) for c in axis)
    text = ('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="prismatic">'
            f'<parent link="a"/><child link="b"/><axis xyz="{xyz}"/>'
            '<limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>')
    robot = robot_from_urdf_string(text, "axis.urdf")
    out = []
    for rule in (JointAxisZero, JointAxisNotUnit):
        ctx = CheckContext(path="axis.urdf", kind="urdf", robot=robot, text=text)
        ctx.options = dict(rule.options)
        out.append([f.message for f in rule().check(ctx)])
    return out[0], out[1]


def exact_length(axis) -> Decimal:
    getcontext().prec = 60
    square = sum(Fraction(float(c)) ** 2 for c in axis)
    return Decimal(square.numerator).sqrt() / Decimal(square.denominator).sqrt()


@pytest.mark.parametrize("axis, length", [
    ((1e200, 1e200, 0.0), "1.41421e+200"),          # the axis: squares overflow
    ((1.7e308, 1.7e308, 0.0), "beyond the largest float"),
    ((-1e300, 1e300, 1e300), "1.73205e+300"),
    ((3e-150, 4e-150, 0.0), None),                  # squares underflow; the length is 5e-150
])
def test_huge_and_tiny_axes(axis, length):
    zero, not_unit = findings(axis)
    if length is None:
        assert zero and "is zero" in zero[0] and not not_unit  # too short to give a direction
        return
    assert zero == []  # never "zero length"
    assert len(not_unit) == 1 and f"has length {length}" in not_unit[0]
    unit = not_unit[0].rsplit("write (", 1)[1].rstrip(")").split()
    expected = [float(c) / float(exact_length(axis)) if math.isfinite(float(exact_length(axis)))
                else float(Decimal(c) / exact_length(axis)) for c in axis]
    assert [float(u) for u in unit] == pytest.approx(expected, rel=1e-5, abs=1e-6)


def test_just_above_and_below_the_zero_threshold():
    assert findings((1.01e-12, 0.0, 0.0))[0] == []
    assert findings((0.99e-12, 0.0, 0.0))[0] != []
    assert findings((0.0, -0.0, 0.0))[0] != []


finite = st.floats(allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None)
@given(st.tuples(finite, finite, finite))
def test_both_rules_agree_with_exact_arithmetic(axis):
    length = exact_length(axis)
    zero, not_unit = findings(axis)
    if abs(length - Decimal("1e-12")) < Decimal("1e-20") or abs(abs(length - 1) - Decimal("1e-3")) \
            < Decimal("1e-12"):
        return  # on a boundary, within rounding: either answer is right
    assert bool(zero) == (length < Decimal("1e-12")), (axis, length, zero)
    should_warn = length >= Decimal("1e-12") and abs(length - 1) > Decimal("1e-3")
    assert bool(not_unit) == should_warn, (axis, length, not_unit)
    if not_unit:
        unit = [float(u) for u in not_unit[0].rsplit("write (", 1)[1].rstrip(")").split()]
        exact = [float(Decimal(float(c)) / length) for c in axis]
        assert unit == pytest.approx(exact, rel=2e-5, abs=2e-6)
