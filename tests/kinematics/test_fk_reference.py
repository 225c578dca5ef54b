"""Generated FK against an independent reference on random trees of every joint type."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.errors import ModelError, UnknownNameError
from robokin.kinematics import invert_transform
from robokin.model import Joint, JointLimit, Link, Mimic, Robot

from ._random_robots import mimic_chain_robots, random_robots, reference_fk, serial_chain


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
@given(robot=mimic_chain_robots(), seed=st.integers(0, 2**32 - 1))
def test_mimic_of_mimic_chains_match_reference(robot, seed):
    """Chains of 2 to 4 mimic levels, multipliers away from 1 and offsets away from 0, mimics
    written before their sources and on other branches: every link as the reference has it."""
    q = np.random.default_rng(seed).uniform(-2, 2, robot.dof)
    expected = reference_fk(robot, q)
    for name, T in robot.fk(q).items():
        np.testing.assert_allclose(T, expected[name], atol=1e-11, rtol=0, err_msg=name)
    Q = np.random.default_rng(seed + 1).uniform(-2, 2, (5, robot.dof))
    batch = robot.fk(Q)
    for i, q in enumerate(Q):
        expected = reference_fk(robot, q)
        for name in batch:
            np.testing.assert_allclose(batch[name][i], expected[name], atol=1e-11, rtol=0, err_msg=name)


def test_mimic_chain_values_in_closed_form():
    """c mimics b mimics a, each a slide along its own axis from the root: the positions are the
    joint values, b = 2 a + 0.5 and c = -3 b + 0.25 = -6 a - 1.25 (the offset of b scaled by -3)."""
    lim = JointLimit(lower=-9.0, upper=9.0, effort=1.0, velocity=1.0)
    robot = Robot(name="m", links=tuple(Link(name=n) for n in ("o", "la", "lb", "lc")), joints=(
        Joint(name="c", type="prismatic", parent="o", child="lc", axis=(0, 0, 1), limit=lim,
              mimic=Mimic(joint="b", multiplier=-3.0, offset=0.25)),
        Joint(name="a", type="prismatic", parent="o", child="la", axis=(1, 0, 0), limit=lim),
        Joint(name="b", type="prismatic", parent="o", child="lb", axis=(0, 1, 0), limit=lim,
              mimic=Mimic(joint="a", multiplier=2.0, offset=0.5))))
    assert robot.joint_names == ("a",)
    for a in (0.7, -1.3):
        poses = robot.fk([a])
        np.testing.assert_allclose(poses["la"][:3, 3], [a, 0, 0], atol=1e-15)
        np.testing.assert_allclose(poses["lb"][:3, 3], [0, 2 * a + 0.5, 0], atol=1e-15)
        np.testing.assert_allclose(poses["lc"][:3, 3], [0, 0, -6 * a - 1.25], atol=1e-14)
        batched = robot.fk(np.array([[a], [a]]), link="lc")
        np.testing.assert_allclose(batched[:, 2, 3], [-6 * a - 1.25] * 2, atol=1e-14)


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


@pytest.mark.parametrize("kind", ["revolute", "prismatic"])
def test_any_axis_longer_than_1e_12_is_a_direction(kind):
    """KN01 calls an axis zero below a length of 1e-12; kinematics agrees: a 2e-12 axis moves the
    joint exactly as its unit axis, a 5e-13 one is refused naming the joint."""
    lim = JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)

    def robot(axis):
        return Robot(name="a", links=(Link(name="o"), Link(name="e")), joints=(
            Joint(name="j", type=kind, parent="o", child="e", axis=axis, limit=lim),))

    for tiny in [(0.0, 2e-12, 0.0), (1.2e-12, 0.0, -1.6e-12), (1e-11, 1e-11, 1e-11)]:
        unit = tuple(np.asarray(tiny) / np.linalg.norm(tiny))
        np.testing.assert_allclose(robot(tiny).fk([0.8], link="e"), robot(unit).fk([0.8], link="e"),
                                   atol=1e-15, rtol=0)
    with pytest.raises(ModelError, match="'j'.*zero length"):
        robot((5e-13, 0.0, 0.0)).fk([0.8])
