"""FK(table) == FK(dh2urdf(table)); urdf2dh(dh2urdf(table)) moves like the table; conversions."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings

from robokin.dh import DHConvention, convert_convention, dh_from_robot, fk_dh, robot_from_dh
from robokin.dh.urdf_text import urdf_text_from_dh
from robokin.io.urdf_reader import robot_from_urdf_string

from ._tables import configurations, tables

_settings = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@_settings
@given(tables())
def test_urdf_of_table_has_the_tables_fk(table) -> None:  # type: ignore[no-untyped-def]
    q = configurations(table.dof)
    expected = fk_dh(table, q)
    robot = robot_from_dh(table)
    np.testing.assert_allclose(robot.fk(q, link="tool"), expected, rtol=0, atol=1e-12)
    # and through the written text, read back by robokin's URDF reader
    reread = robot_from_urdf_string(urdf_text_from_dh(table), None)
    np.testing.assert_allclose(reread.fk(q, link="tool"), expected, rtol=0, atol=1e-12)


@_settings
@given(tables())
def test_urdf2dh_of_dh2urdf_moves_like_the_table(table) -> None:  # type: ignore[no-untyped-def]
    robot = robot_from_dh(table)
    q = configurations(table.dof, seed=1)
    for convention in DHConvention:
        back = dh_from_robot(robot, "link_0", "tool", convention)
        assert back.convention is convention
        assert [r.type for r in back.rows] == [r.type for r in table.rows]
        np.testing.assert_allclose(fk_dh(back, q), fk_dh(table, q), rtol=0, atol=1e-9)


@_settings
@given(tables())
def test_convert_convention_keeps_fk_and_round_trips(table) -> None:  # type: ignore[no-untyped-def]
    q = configurations(table.dof, seed=2)
    to = DHConvention.MODIFIED if table.convention is DHConvention.STANDARD else DHConvention.STANDARD
    other = convert_convention(table, to)
    assert other.convention is to
    np.testing.assert_allclose(fk_dh(other, q), fk_dh(table, q), rtol=0, atol=1e-12)
    again = convert_convention(other, table.convention)
    np.testing.assert_allclose(fk_dh(again, q), fk_dh(table, q), rtol=0, atol=1e-12)
    # joint variables, offsets and names stay where they were; only a and alpha move
    assert [(r.type, r.d, r.theta, r.name) for r in other.rows] == \
        [(r.type, r.d, r.theta, r.name) for r in table.rows]
