"""DH tables in every unit robokin reads, limits near the degree guard, and offsets too small to drop.

The expected values are written here from the units' definitions (1 cm = 0.01 m, 1 mm = 0.001 m,
1 deg = pi/180 rad) and from the reader's documented guard (a value above 2 pi, or 4 pi for a
revolute limit, in a table without an angle unit looks like degrees).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from robokin.dh import fk_dh, robot_from_dh
from robokin.errors import ParseError
from robokin.io.dh import read_dh_text

#: one table, with lengths in metres and angles in radians: (a, alpha, d, theta, lower, upper)
ROWS_SI = [("revolute", 0.3, math.pi / 2, 0.125, 0.5, -2.5, 2.5), ("prismatic", 0.02, 0.0, 0.05, 0.0, 0.0, 0.4)]
_LENGTH = {"m": 1.0, "cm": 100.0, "mm": 1000.0}
_ANGLE = {"rad": 1.0, "deg": 180.0 / math.pi}


def _table_text(length: str, angle: str) -> str:
    L, A = _LENGTH[length], _ANGLE[angle]
    rows = []
    for kind, a, alpha, d, theta, lo, hi in ROWS_SI:
        q = A if kind == "revolute" else L   # limits are angles on a revolute row, lengths on a prismatic one
        rows.append(f"  - {{type: {kind}, a: {a * L!r}, alpha: {alpha * A!r}, d: {d * L!r}, theta: {theta * A!r}, "
                    f"lower: {lo * q!r}, upper: {hi * q!r}}}\n")
    return f"convention: standard\nunits: {{length: {length}, angle: {angle}}}\njoints:\n" + "".join(rows)


@pytest.mark.parametrize("angle", ["rad", "deg"])
@pytest.mark.parametrize("length", ["m", "cm", "mm"])
def test_every_unit_reads_as_metres_and_radians(length, angle):
    table = read_dh_text(_table_text(length, angle), "yaml", path="t.dh.yaml")
    for row, (kind, a, alpha, d, theta, lo, hi) in zip(table.rows, ROWS_SI, strict=True):
        assert row.type.value == kind
        np.testing.assert_allclose([row.a, row.alpha, row.d, row.theta, row.lower, row.upper],
                                   [a, alpha, d, theta, lo, hi], rtol=1e-14, atol=1e-15)
    q = np.array([0.7, 0.1])
    reference = read_dh_text(_table_text("m", "rad"), "yaml", path="t.dh.yaml")
    np.testing.assert_allclose(fk_dh(table, q), fk_dh(reference, q), atol=1e-14, rtol=0)


@pytest.mark.parametrize("bound", [7.0, 4 * math.pi - 1e-6])
def test_revolute_limits_up_to_4_pi_are_radians_without_an_angle_unit(bound):
    text = ("convention: standard\nunits: {length: m}\njoints:\n"
            f"  - {{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: {-bound!r}, upper: {bound!r}}}\n")
    (row,) = read_dh_text(text, "yaml", path="t.dh.yaml").rows
    assert (row.lower, row.upper) == (-bound, bound)


def test_revolute_limits_beyond_4_pi_look_like_degrees():
    text = ("convention: standard\nunits: {length: m}\njoints:\n"
            f"  - {{type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: 0, upper: {4 * math.pi + 1e-6!r}}}\n")
    with pytest.raises(ParseError, match="upper .* looks like degrees"):
        read_dh_text(text, "yaml", path="t.dh.yaml")


def test_offsets_far_below_a_micrometre_survive_the_urdf():
    """dh2urdf's robot keeps a 3e-7 m link length and a 1e-7 rad twist: FK equals the table's."""
    text = ("convention: standard\nunits: {length: m, angle: rad}\njoints:\n"
            "  - {type: revolute, a: 3e-7, alpha: 1e-7, d: 2e-7, theta: 4e-7}\n"
            "  - {type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0}\n")
    table = read_dh_text(text, "yaml", path="t.dh.yaml")
    robot = robot_from_dh(table)
    tool = robot.link_names[-1]
    for q in ([0.0, 0.0], [0.9, -0.4]):
        expected = fk_dh(table, np.array(q))
        np.testing.assert_allclose(robot.fk(q, link=tool), expected, atol=1e-15, rtol=0)
    at_zero = robot.fk([0.0, 0.0], link=tool)
    assert at_zero[2, 3] == pytest.approx(2e-7, abs=1e-15)   # d of row 1
    assert at_zero[0, 3] == pytest.approx(0.5 + 3e-7, abs=1e-12)  # a of row 1 (cos(4e-7) = 1 - 8e-14)
