"""Generated FK against an independent reference on random trees of every joint type."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.errors import ModelError, UnknownNameError
from robokin.kinematics import invert_transform

from ._random_robots import random_robots, reference_fk, serial_chain


@settings(max_examples=150, deadline=None)
@given(robot=random_robots(), seed=st.integers(0, 2**32 - 1))
def test_fk_matches_reference_for_every_link(robot, seed):
    q = np.random.default_rng(seed).uniform(-2, 2, robot.dof)
    expected = reference_fk(robot, q)
    got = robot.fk(q)
    assert list(got) == list(robot.link_names)
    for name, T in got.items():
        np.testing.assert_allclose(T, expected[name], atol=1e-12, rtol=0, err_msg=name)


@settings(max_examples=60, deadline=None)
@given(robot=random_robots(), seed=st.integers(0, 2**32 - 1))
def test_batched_fk_equals_one_by_one(robot, seed):
    Q = np.random.default_rng(seed).uniform(-2, 2, (7, robot.dof))
    batch = robot.fk(Q)
    for i in range(len(Q)):
        single = robot.fk(Q[i])
        for name in single:
            np.testing.assert_allclose(batch[name][i], single[name], atol=1e-13, rtol=0)


@settings(max_examples=60, deadline=None)
@given(robot=random_robots(), seed=st.integers(0, 2**32 - 1), data=st.data())
def test_relative_pose_is_inverse_base_times_link(robot, seed, data):
    names = robot.link_names
    link, base = data.draw(st.sampled_from(names)), data.draw(st.sampled_from(names))
    Q = np.random.default_rng(seed).uniform(-2, 2, (3, robot.dof))
    world = robot.fk(Q)
    expected = invert_transform(world[base]) @ world[link]
    np.testing.assert_allclose(robot.fk(Q, link=link, base=base), expected, atol=1e-12, rtol=0)
    np.testing.assert_allclose(robot.fk(Q[0], link=link, base=base), expected[0], atol=1e-12, rtol=0)


def test_named_configuration_and_errors():
    robot = serial_chain(["revolute"] * 4)
    name = robot.joint_names[0]
    q = np.zeros(robot.dof)
    q[0] = 0.7
    np.testing.assert_allclose(robot.fk({name: 0.7})[robot.link_names[-1]], robot.fk(q)[robot.link_names[-1]])
    with pytest.raises(ModelError, match="joint variables"):
        robot.fk(np.zeros(robot.dof + 1))
    with pytest.raises(UnknownNameError, match="valid links"):
        robot.fk(q, link="nope")
    with pytest.raises(ModelError, match="not finite"):
        robot.fk(np.full(robot.dof, np.nan))
