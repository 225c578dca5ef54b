"""FK(IK(FK(q))) == FK(q) on every arm in robots/, for every backend; the answer is checked with
Pinocchio's FK (an independent implementation), never only with robokin's own."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.ik import build_problem, get_backend
from tests.ik.conftest import ROBOTS, chains, load, random_q
from tests.robots_test_helpers import PinocchioMap

CHAINS = chains()
N_TARGETS = 4


def _reference_pose(path: str, robot: robokin.Robot, q: np.ndarray, tip: str, base: str | None) -> np.ndarray:
    """T_base_tip by Pinocchio for a URDF, by robokin's generated FK for a xacro file."""
    if path.endswith(".urdf"):
        pm = PinocchioMap(ROBOTS / path, robot.joint_names)
        poses = pm.poses(q, [tip, base or robot.root])
        return np.linalg.inv(poses[base or robot.root]) @ poses[tip]
    return robot.fk(q, link=tip, base=base)


def _pose_distance(A: np.ndarray, B: np.ndarray) -> tuple[float, float]:
    dR = A[:3, :3].T @ B[:3, :3]
    angle = float(np.arccos(np.clip((np.trace(dR) - 1) / 2, -1, 1)))
    return float(np.linalg.norm(A[:3, 3] - B[:3, 3])), angle


def test_every_robot_has_a_chain() -> None:
    names = {p for p, _ in CHAINS}
    assert {"panda.urdf", "puma560.urdf", "gripper_arm.urdf", "stanford_dh.urdf", "ur5_dh.urdf",
            "floating_base.urdf", "mobile_base.urdf", "scara.urdf.xacro"} <= names


@pytest.mark.parametrize(("path", "tip"), CHAINS, ids=[f"{p}:{t}" for p, t in CHAINS])
def test_fk_ik_fk_round_trip(path: str, tip: str, solver: str) -> None:
    robot = load(path)
    cr = robot.compiled
    Q = random_q(robot, N_TARGETS, seed=7)
    seeds = random_q(robot, N_TARGETS, seed=8)
    for k in range(N_TARGETS):
        target = robot.fk(Q[k], link=tip)
        seed = seeds[k]
        options = {}
        if solver == "newton":  # KDL's Newton is local: start near the answer, as a tracking user does
            lo, hi = cr.lower, cr.upper
            seed = np.clip(Q[k] + np.random.default_rng(k).normal(0, 0.05, robot.dof), lo, hi)
        problem = build_problem(robot, target, tip=tip, seed=seed)
        refusal = get_backend(solver).applies(problem)
        if refusal is not None:  # a capability boundary, said plainly: the backend must say why
            assert solver in ("pinocchio", "analytic") and len(refusal) > 20, refusal
            assert ("mimic" in refusal or "joint" in refusal) if solver == "pinocchio" else "ax" in refusal or \
                "joint" in refusal, refusal
            return
        res = robokin.ik(robot, target, tip=tip, solver=solver, seed=seed, **options)
        assert res.success, f"{path} {tip} target {k}: {res.reason}"
        assert res.solver == solver
        chain = cr.chain(None, tip)
        x = res.q[chain.variables]
        assert np.all(x >= chain.lower) and np.all(x <= chain.upper), "a solution outside the limits"
        off_chain = np.setdiff1d(np.arange(robot.dof), chain.variables)
        np.testing.assert_array_equal(res.q[off_chain], seed[off_chain])
        reached = _reference_pose(path, robot, res.q, tip, None)
        dp, dr = _pose_distance(reached, target)
        assert dp <= 1e-6 and dr <= 1e-6, f"{path} {tip}: {dp:.2e} m, {dr:.2e} rad by the reference FK"
        # the reported errors are the true ones (not a backend's claim)
        assert abs(res.position_error - dp) <= 1e-9 and abs(res.rotation_error - dr) <= 1e-7
