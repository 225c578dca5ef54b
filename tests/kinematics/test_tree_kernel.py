"""The compiled all-links FK kernel against the independent scipy reference, for random trees of every
joint type (mimic joints, planar, floating, general axes, signed-permutation and general origins), one
configuration and batches; and the models whose constants overflow are refused."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.errors import ModelError
from robokin.io.urdf_reader import robot_from_urdf_string
from robokin.kinematics.fk import kernel_poses
from tests.kinematics._random_robots import random_robots, reference_fk


@settings(max_examples=80, deadline=None)
@given(robot=random_robots(), data=st.data())
def test_kernel_equals_reference_fk(robot, data) -> None:  # type: ignore[no-untyped-def]
    cr = robot.compiled
    n = data.draw(st.integers(1, 5))
    Q = np.array(data.draw(st.lists(st.lists(st.floats(-3, 3), min_size=cr.dof, max_size=cr.dof),
                                    min_size=n, max_size=n)), dtype=float).reshape(n, cr.dof)
    batch = kernel_poses(cr, Q, None)
    assert batch.shape == (len(cr.links), n, 4, 4)
    for k in range(n):
        ref = reference_fk(robot, Q[k])
        one = kernel_poses(cr, Q[k], None)
        for i, name in enumerate(cr.link_names):
            np.testing.assert_allclose(batch[i, k], ref[name], atol=1e-9)
            np.testing.assert_allclose(one[i], batch[i, k], rtol=0, atol=1e-14)  # libm vs the block sincos


def test_kernel_chunks_cover_every_configuration() -> None:
    """N not a multiple of the kernel's chunk: every row computed, row by row as one configuration."""
    from robokin import load
    from tests.robots_test_helpers import ROBOTS_DIR

    robot = load(ROBOTS_DIR / "panda.urdf")
    cr = robot.compiled
    Q = np.random.default_rng(0).uniform(cr.lower, cr.upper, (4097, cr.dof))
    tip = (cr.link_index["panda_link8"],)
    batch = kernel_poses(cr, Q, tip)[0]
    for k in (0, 63, 64, 65, 4095, 4096):
        np.testing.assert_allclose(batch[k], robot.fk(Q[k], link="panda_link8"), atol=1e-12)


def _two_joints(origin2: str, mimic: str = "") -> str:
    return f"""<robot name="r"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/>
      <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="{origin2}"/>
      <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>{mimic}</joint>
    <joint name="j3" type="revolute"><parent link="c"/><child link="d"/>
      <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>{mimic.replace('j1', 'j2')}</joint></robot>"""


def test_overflowing_constants_are_refused_naming_the_joint() -> None:
    robot = robot_from_urdf_string(_two_joints("1e308 0 0"))
    with pytest.raises(ModelError, match="joint 'j2'.*not a finite number"):
        robot.fk(np.zeros(robot.dof))
    chained = robot_from_urdf_string(_two_joints("0 0 0", '<mimic joint="j1" multiplier="1e200"/>'))
    with pytest.raises(ModelError, match="joint 'j3'.*mimic multiplier"):
        chained.fk(np.zeros(chained.dof))


def test_huge_axis_components_are_a_direction_not_zero() -> None:
    text = _two_joints("0 0 0").replace('xyz="1e308 0 0"', 'xyz="0 0 0"').replace(
        '<axis xyz="0 0 1"/>', '<axis xyz="1e200 1e200 0"/>')
    robot = robot_from_urdf_string(text)
    T = robot.fk(np.array([0.5, 0.0, 0.0]), link="b")
    axis = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    np.testing.assert_allclose(T[:3, :3] @ axis, axis, atol=1e-12)   # the rotation axis is (1, 1, 0)
    assert abs(np.trace(T[:3, :3]) - (1 + 2 * np.cos(0.5))) < 1e-12
