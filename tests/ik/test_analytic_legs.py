"""Position-only closed forms of 3R legs (hip abduction, hip flexion, knee) on example-robot-data's
quadrupeds (tests/corpus): detection, every solution of a reachable foot position, the 2 pi copies of wide
limits (solo12: +-10 rad) in one target and in a batch that must not size an allocation by them."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import robokin
from robokin.ik.backends.analytic import analyse, describe
from tests.ik.test_analytic_random import wrapped_distance

ERD = Path(__file__).resolve().parents[1] / "corpus" / "example-robot-data"
LEGS = [("solo_description/robots/solo12.urdf", "FL_FOOT", "axes 1, 2 meet"),
        ("solo_description/robots/solo12.urdf", "HR_FOOT", "axes 1, 2 meet"),
        ("a1_description/urdf/a1.urdf", "FR_foot", "axes 1, 2 meet"),
        ("go1_description/urdf/go1.urdf", "RL_foot", "axes 1, 2 meet"),
        ("anymal_b_simple_description/robots/anymal.urdf", "LF_FOOT", "axes 1, 2 meet"),
        ("hyq_description/robots/hyq_no_sensors.urdf", "lf_foot", "axes 2, 3 parallel")]
SOLO = ERD / "solo_description/robots/solo12.urdf"


def _load(path: str) -> robokin.Robot:
    return robokin.load(ERD / path)


def _leg_q(robot: robokin.Robot, tip: str, rng: np.random.Generator, n: int) -> tuple[np.ndarray, list[int]]:
    cr = robot.compiled
    idx = [cr.joint_names.index(j) for j in cr.chain(None, tip).joints]
    lo, hi = np.maximum(cr.lower, -math.pi) + 1e-3, np.minimum(cr.upper, math.pi) - 1e-3
    Q = np.zeros((n, len(cr.joint_names)))
    Q[:, idx] = rng.uniform(lo[idx], hi[idx], (n, 3))
    return Q, idx


@pytest.mark.parametrize(("path", "tip", "case"), LEGS)
def test_a_leg_has_a_position_closed_form(path: str, tip: str, case: str) -> None:
    robot = _load(path)
    chain = robot.compiled.chain(None, tip)
    fam = analyse(chain, position_only=True).family
    assert fam is not None and fam.summary == f"3R position (leg): {case}", fam
    d = describe(chain)   # info: the pose has no closed form, the position has
    assert d["family"] == "3R position" and d["detail"].startswith("position only: 3R position (leg)"), d


@pytest.mark.parametrize(("path", "tip", "case"), LEGS)
def test_every_foot_position_of_an_in_limit_configuration_is_solved(path: str, tip: str, case: str) -> None:
    """The issue's reproduction on solo12 (a false 'no solution' before): FK of random in-limit
    configurations, IK with every solution: each places the foot to 1e-10 m (by Pinocchio too) and the
    configuration is among them."""
    robot = _load(path)
    model = pin.buildModelFromUrdf(str(ERD / path))
    data = model.createData()
    frame = model.getFrameId(tip)
    pin_index = [model.joints[model.getJointId(j)].idx_q for j in robot.compiled.joint_names]
    Q, idx = _leg_q(robot, tip, np.random.default_rng(2), 8)
    for q in Q:
        p = robot.fk(q, tip)[:3, 3]
        res = robokin.ik(robot, p, tip=tip, solver="analytic", all_solutions=True, position_only=True)
        assert res.success, res.reason
        sols = np.asarray(res.solutions)
        assert wrapped_distance(sols[:, idx], q[idx]).max(axis=1).min() <= 1e-9
        for s in sols:
            qp = np.zeros(model.nq)
            qp[pin_index] = s
            pin.framesForwardKinematics(model, data, qp)
            assert np.linalg.norm(data.oMf[frame].translation - p) <= 1e-10
            assert np.linalg.norm(robot.fk(s, tip)[:3, 3] - p) <= 1e-10


def test_wide_limits_list_every_copy_for_one_target() -> None:
    """solo12's +-10 rad: each solution's copies within the limits (3 or 4 a joint), all distinct."""
    robot = _load("solo_description/robots/solo12.urdf")
    Q, idx = _leg_q(robot, "FL_FOOT", np.random.default_rng(4), 1)
    p = robot.fk(Q[0], "FL_FOOT")[:3, 3]
    res = robokin.ik(robot, p, tip="FL_FOOT", solver="analytic", all_solutions=True, position_only=True)
    sols = np.asarray(res.solutions)[:, idx]
    bases = {tuple(np.round(np.mod(s, 2 * math.pi), 6)) for s in sols}
    assert len(np.unique(np.round(sols, 9), axis=0)) == len(sols)
    per_base = np.prod([np.floor((10 - x) / (2 * math.pi)) + np.floor((x + 10) / (2 * math.pi)) + 1
                        for x in _wrapped(Q[0][idx])])
    assert len(sols) >= per_base and len(sols) <= 4 * 64
    assert len(bases) <= 4


def _wrapped(q: np.ndarray) -> np.ndarray:
    return (q + math.pi) % (2 * math.pi) - math.pi


def test_a_large_batch_with_wide_limits_does_not_size_an_allocation_by_the_copies() -> None:
    """50,000 targets x 4 solutions x 64 copies passes the copy budget: each solution's copy nearest the
    seed (before: MemoryError asking for (N, 17484, 3)); every target still has a copy of its configuration."""
    robot = _load("solo_description/robots/solo12.urdf")
    Q, idx = _leg_q(robot, "FL_FOOT", np.random.default_rng(6), 500)
    P = np.array([robot.fk(q, "FL_FOOT")[:3, 3] for q in Q])
    reps = 100
    res = robokin.ik(robot, np.tile(P, (reps, 1)), tip="FL_FOOT", solver="analytic", all_solutions=True,
                     position_only=True)
    assert res.solutions.shape[0] == 500 * reps and res.solutions.shape[1] <= 4
    assert np.all(res.success)
    for i in range(0, 500 * reps, 997):
        sols = res.solutions[i][res.valid[i]]
        assert wrapped_distance(sols[:, idx], Q[i % 500][idx]).max(axis=1).min() <= 1e-9


def test_three_axes_meeting_in_a_point_are_refused_with_the_reason() -> None:
    """A spherical 3R placing a point off the centre: the tip moves on a sphere, a continuum of solutions."""
    from robokin.io import robot_from_urdf_string

    joints = "".join(
        f'<link name="l{i}"/><joint name="j{i}" type="revolute"><parent link="{"base" if i == 1 else f"l{i - 1}"}"/>'
        f'<child link="l{i}"/><origin xyz="0 0 0"/><axis xyz="{axis}"/>'
        f'<limit lower="-3" upper="3" effort="1" velocity="1"/></joint>'
        for i, axis in ((1, "1 0 0"), (2, "0 1 0"), (3, "0 0 1")))
    text = (f'<robot name="s"><link name="base"/>{joints}<link name="foot"/><joint name="f" type="fixed">'
            '<parent link="l3"/><child link="foot"/><origin xyz="0.1 0.2 0.3"/></joint></robot>')
    robot = robot_from_urdf_string(text)
    a = analyse(robot.compiled.chain(None, "foot"), position_only=True)
    assert a.family is None and "meet in a point" in a.reason
    with pytest.raises(robokin.errors.ModelError, match="meet in a point"):
        robokin.ik(robot, [0.1, 0.2, 0.3], tip="foot", solver="analytic", position_only=True)
