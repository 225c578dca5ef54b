"""Geometric Jacobians against central finite differences of FK; manipulability identities."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import robokin
from robokin.kinematics import jacobian, manipulability

from ._random_robots import random_robots, serial_chain


def finite_difference_jacobian(robot, q, link, base=None, frame="base", h=1e-6):
    """Twist from dT/dq: v = dp/dq, [w]x = dR/dq R^T, optionally rotated into the tip frame."""
    T0 = robot.fk(q, link=link, base=base)
    J = np.zeros((6, len(q)))
    for i in range(len(q)):
        dq = np.zeros(len(q))
        dq[i] = h
        Tp, Tm = robot.fk(q + dq, link=link, base=base), robot.fk(q - dq, link=link, base=base)
        v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T0[:3, :3].T
        w = np.array([W[2, 1], W[0, 2], W[1, 0]])
        if frame == "tip":
            v, w = T0[:3, :3].T @ v, T0[:3, :3].T @ w
        J[:3, i], J[3:, i] = v, w
    return J


@settings(max_examples=80, deadline=None)
@given(robot=random_robots(), seed=st.integers(0, 2**32 - 1), frame=st.sampled_from(["base", "tip"]), data=st.data())
def test_jacobian_matches_finite_differences(robot, seed, frame, data):
    q = np.random.default_rng(seed).uniform(-1.5, 1.5, robot.dof)
    link = data.draw(st.sampled_from(robot.link_names))
    base = data.draw(st.sampled_from([None, *robot.link_names]))
    J = jacobian(robot, q, link, base=base, frame=frame)
    assert J.shape == (6, robot.dof)
    np.testing.assert_allclose(J, finite_difference_jacobian(robot, q, link, base, frame), atol=2e-7, rtol=0)


def test_batched_jacobian_equals_one_by_one():
    robot = serial_chain(["revolute", "prismatic", "continuous", "revolute", "planar", "revolute"])
    Q = np.random.default_rng(4).uniform(-1, 1, (9, robot.dof))
    JB = jacobian(robot, Q, "l6", base="l2", frame="tip")
    assert JB.shape == (9, 6, robot.dof)
    for i in range(len(Q)):
        np.testing.assert_allclose(JB[i], jacobian(robot, Q[i], "l6", base="l2", frame="tip"), atol=1e-14)


def test_manipulability_is_product_of_singular_values_and_zero_at_singularity():
    # planar 2R arm in the xy plane: position manipulability |l1 l2 sin(q2)| (Yoshikawa)
    from robokin.model import Joint, JointLimit, Link, Pose, Robot

    lim = JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)
    robot = Robot(name="2r", links=(Link(name="a"), Link(name="b"), Link(name="c"), Link(name="tip")), joints=(
        Joint(name="q1", type="revolute", parent="a", child="b", axis=(0, 0, 1), limit=lim),
        Joint(name="q2", type="revolute", parent="b", child="c", origin=Pose(xyz=(0.7, 0, 0)), axis=(0, 0, 1), limit=lim),
        Joint(name="t", type="fixed", parent="c", child="tip", origin=Pose(xyz=(0.4, 0, 0)))))
    for q2 in (0.3, 1.2, -2.0):
        J = jacobian(robot, [0.5, q2], "tip")[:2]
        assert abs(np.linalg.det(J)) == pytest.approx(0.7 * 0.4 * abs(np.sin(q2)), rel=1e-12)
    Q = np.array([[0.1, 0.0], [0.2, 0.9]])
    w = manipulability(robot, Q, "tip", part="position")
    # the 3x2 position Jacobian has a zero z row: its singular values are those of the 2x2 block
    assert w[0] == pytest.approx(0.0, abs=1e-15)
    assert w[1] == pytest.approx(0.28 * np.sin(0.9), rel=1e-12)


def test_square_manipulability_is_the_product_of_the_singular_values():
    # a 6-joint arm's full Jacobian is square (|det J|, by LU): equal to the SVD product, also at and
    # next to the wrist singularity (joint 5 at 0), where it must vanish rather than keep noise
    robot = robokin.load(Path(__file__).resolve().parents[2] / "robots" / "ur5_dh.urdf")
    rng = np.random.default_rng(4)
    Q = rng.uniform(-3, 3, (200, 6))
    Q[:20, 4] = 0.0
    Q[20:40, 4] = rng.choice([-1, 1], 20) * 10.0 ** rng.uniform(-9, -3, 20)
    w = manipulability(robot, Q, "flange")
    J = np.stack([jacobian(robot, q, "flange") for q in Q])
    s = np.linalg.svd(J, compute_uv=False)
    expected = np.prod(s, axis=1)
    np.testing.assert_allclose(w, expected, rtol=1e-9, atol=1e-15 * s[:, 0].max() ** 6)
    assert np.all(w[:20] < 1e-14) and np.all(w[40:] > 0)
