"""IK on long chains keeps its time budget, and its LM step is the 6 x 6 task-space form there."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin import _jit
from robokin.io.urdf_reader import robot_from_urdf_string


def _chain(n: int) -> robokin.Robot:
    joints = "".join(f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
                     f'<origin xyz="0.01 0 0.001" rpy="0 0.3 0"/><axis xyz="0 0 1"/>'
                     '<limit lower="-3" upper="3" effort="1" velocity="1"/></joint>' for i in range(n))
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    return robot_from_urdf_string(f'<robot name="long">{links}{joints}</robot>', None)


@pytest.mark.parametrize("n", [9, 40, 300])
def test_the_task_space_lm_step_equals_the_normal_equations(n: int) -> None:
    K = _jit.kernel_module("robokin.ik._kernel", compiled=False)
    rng = np.random.default_rng(n)
    Je, err = rng.normal(size=(6, n)), rng.normal(size=6)
    w = np.array([1.0, 2.0, 0.5, 1.0, 0.0, 3.0])   # one free axis
    lam = 0.03
    dx = np.empty(n)
    assert n > K.DUAL_ABOVE and K._lm_step(Je, err, w, lam, np.empty((6, 6)), np.empty(n), dx)
    W = np.diag(w)
    expected = -np.linalg.solve(Je.T @ W @ Je + lam * np.eye(n), Je.T @ W @ err)
    np.testing.assert_allclose(dx, expected, rtol=1e-9, atol=1e-12)


def test_ik_on_a_1000_joint_chain_keeps_its_timeout() -> None:
    robot = _chain(1000)
    T = np.eye(4)
    T[:3, 3] = [3.0, 1.0, 0.5]
    res = robokin.ik(robot, T, tip="l1000", timeout=0.5)
    # the search (loading the kernels left out) stops within the budget and one block's pace; the
    # bound leaves room for a loaded machine and the first import of scipy for the reason's reach
    # (the n x n normal equations and unsized blocks took minutes)
    assert res.time_s < 5.0, res.time_s
    again = robokin.ik(robot, robot.fk(np.full(1000, 0.001), link="l1000"), tip="l1000", timeout=0.5)
    assert again.success and again.time_s < 5.0
