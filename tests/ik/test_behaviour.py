"""What users were let down by elsewhere: limits, mimic and continuous joints, unreachable targets,
determinism, batches, free axes, every solution, and backends that lie."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.errors import ModelError, UnknownNameError
from robokin.ik import Backend, Candidates, IKTargetError, register, unregister
from robokin.kinematics.transforms import matrix_from_xyz_rpy
from tests.ik.conftest import load, random_q

PANDA, TIP = "panda.urdf", "panda_link8"


def _targets(robot, tip, n, seed):  # type: ignore[no-untyped-def]
    Q = random_q(robot, n, seed)
    return Q, robot.fk(Q, link=tip)


def test_unreachable_target_fails_with_the_distance_beyond_reach(solver: str) -> None:
    robot = load(PANDA)
    T = matrix_from_xyz_rpy([2.5, 0.0, 0.3], [0, 0, 0])
    res = robokin.ik(robot, T, tip=TIP, solver=solver, max_attempts=20)
    assert not res.success
    assert res.solutions.shape == (0, robot.dof)
    assert "beyond the chain's reach" in res.reason
    # the closest configuration is reported with its true (large) error, within the limits
    assert res.position_error > 1.0
    assert np.all(res.q >= robot.compiled.lower) and np.all(res.q <= robot.compiled.upper)


def test_reachable_position_but_impossible_orientation_is_not_a_success() -> None:
    """A planar 3R arm cannot tilt its tool out of its plane: no false success."""
    robot = load("planar3r.urdf")
    tip = robot.compiled.links[-1].name
    T = robot.fk(np.array([0.3, 0.4, -0.2]), link=tip)
    T_tilted = T @ matrix_from_xyz_rpy([0, 0, 0], [0.3, 0, 0])
    res = robokin.ik(robot, T_tilted, tip=tip, max_attempts=50)
    assert not res.success and res.rotation_error > 0.1
    assert robokin.ik(robot, T, tip=tip).success


def _seeded(solver: str, q: np.ndarray, robot) -> dict:  # type: ignore[no-untyped-def]
    """Newton (KDL's) is local and has no restarts: give it a start near the answer."""
    if solver != "newton":
        return {}
    return {"seed": np.clip(q + 0.05, robot.compiled.lower, robot.compiled.upper)}


def test_limits_hold_when_the_unconstrained_answer_is_outside_them(solver: str) -> None:
    """Narrow limits that exclude the seed's nearby solutions: the answer respects them."""
    robot = load("puma560.urdf")
    q = np.array([0.3, -0.6, 0.4, 0.5, 0.6, 0.7])
    T = robot.fk(q, link="flange")
    limits = {"joint1": (0.25, 0.35), "joint5": (0.55, 0.65)}
    res = robokin.ik(robot, T, tip="flange", limits=limits, solver=solver, **(_seeded(solver, q, robot) or
                                                                              {"seed": np.zeros(6)}))
    assert res.success
    assert 0.25 <= res.q[0] <= 0.35 and 0.55 <= res.q[4] <= 0.65
    res = robokin.ik(robot, T, tip="flange", limits={"joint1": (1.0, 1.2)}, max_attempts=30, solver=solver)
    assert not res.success and 1.0 <= res.q[0] <= 1.2


def test_mimic_joints_follow_their_source_and_their_own_limits() -> None:
    robot = load("gripper_arm.urdf")
    cr = robot.compiled
    mimics = [link.joint for link in cr.links if link.joint is not None and link.joint.mimic is not None]
    assert mimics, "gripper_arm.urdf should have mimic joints"
    for joint in mimics:
        ch = cr.chain(None, joint.child)
        source = joint.mimic.joint
        assert source in ch.names, "the mimic's source drives the chain"
        assert joint.name not in ch.names, "a mimic joint is not a variable"
        Q = random_q(robot, 3, seed=3)
        for q in Q:
            T = robot.fk(q, link=joint.child)
            res = robokin.ik(robot, T, tip=joint.child, seed=np.zeros(robot.dof))
            assert res.success, res.reason
            np.testing.assert_allclose(robot.fk(res.q, link=joint.child), T, atol=1e-6)


def test_continuous_joint_crosses_pi_and_is_reported_near_the_seed(solver: str) -> None:
    robot = load("gripper_arm.urdf")
    cr = robot.compiled
    cont = [i for i, n in enumerate(cr.joint_names) if robot.joint(n).type == "continuous"]
    assert cont, "gripper_arm.urdf should have a continuous joint"
    j = cont[0]
    tip = next(link.name for link in cr.links if j in cr.chain(None, link.name).variables)
    q = np.zeros(robot.dof)
    q[j] = -3.1                       # just past -pi from +3.0
    T = robot.fk(q, link=tip)
    seed = np.zeros(robot.dof)
    seed[j] = 3.0
    try:
        res = robokin.ik(robot, T, tip=tip, seed=seed, solver=solver)
    except ModelError as exc:  # pinocchio has no mimic joints; gripper_arm has some; nor a closed form here
        assert (solver == "pinocchio" and "mimic" in str(exc)) or (solver == "analytic" and "cannot solve" in str(exc))
        return
    assert res.success
    assert abs(res.q[j] - seed[j]) <= np.pi
    assert res.q[j] == pytest.approx(-3.1 + 2 * np.pi, abs=1e-6)   # the same angle, near the seed


def test_same_random_state_same_answer_and_batch_equals_single(solver: str) -> None:
    robot = load(PANDA)
    _, T = _targets(robot, TIP, 12, seed=11)
    options = {"random_state": 5, "solver": solver, **({"max_attempts": 200} if solver == "newton" else {})}
    batch = robokin.ik(robot, T, tip=TIP, **options)
    again = robokin.ik(robot, T, tip=TIP, **options)
    np.testing.assert_array_equal(batch.q, again.q)
    assert batch.success.all()
    closed_form = solver == "analytic"  # no restarts, nothing random
    assert closed_form or batch.restarts.max() > 0, "some targets should need restarts, or this test proves little"
    for i in range(len(T)):
        single = robokin.ik(robot, T[i], tip=TIP, **options)
        np.testing.assert_array_equal(single.q, batch.q[i])
        assert single.restarts == batch.restarts[i]
    other = robokin.ik(robot, T, tip=TIP, **{**options, "random_state": 6})
    assert np.array_equal(other.q, batch.q) if closed_form else not np.array_equal(other.q, batch.q)


def test_position_only_and_free_axes() -> None:
    robot = load(PANDA)
    _, T = _targets(robot, TIP, 3, seed=12)
    for Ti in T:
        res = robokin.ik(robot, Ti[:3, 3], tip=TIP)
        assert res.success and res.position_only
        np.testing.assert_allclose(robot.fk(res.q, link=TIP)[:3, 3], Ti[:3, 3], atol=1e-6)
        # rotation about the tool's z is free; the tool's z axis and the position are not
        spun = Ti @ matrix_from_xyz_rpy([0, 0, 0], [0, 0, 1.0])
        res = robokin.ik(robot, spun, tip=TIP, weights=[1, 1, 1, 1, 1, 0])
        assert res.success
        reached = robot.fk(res.q, link=TIP)
        np.testing.assert_allclose(reached[:3, 3], Ti[:3, 3], atol=1e-6)
        np.testing.assert_allclose(reached[:3, 2], Ti[:3, 2], atol=1e-6)


def test_all_solutions_are_distinct_valid_and_ordered_from_the_seed() -> None:
    robot = load("puma560.urdf")
    q = np.array([0.2, -0.7, 0.5, 0.4, 0.8, -0.3])
    T = robot.fk(q, link="flange")
    res = robokin.ik(robot, T, tip="flange", all_solutions=True, seed=q)
    assert res.success and len(res.solutions) >= 4, "the PUMA has up to 8 solutions; restarts find several"
    for sol in res.solutions:
        np.testing.assert_allclose(robot.fk(sol, link="flange"), T, atol=1e-6)
    d = np.abs(res.solutions[:, None, :] - res.solutions[None, :, :]).max(axis=2)
    assert np.all(d[~np.eye(len(d), dtype=bool)] > 1e-6)
    dist = np.linalg.norm(res.solutions - q, axis=1)
    assert np.all(np.diff(dist) >= 0) and dist[0] < 1e-5
    batch = robokin.ik(robot, T[None], tip="flange", all_solutions=True, seed=q)
    assert batch.valid.shape == batch.solutions.shape[:2] and batch.valid[0].sum() == len(res.solutions)
    assert np.isnan(batch.solutions[0][~batch.valid[0]]).all()


class _Liar(Backend):
    """Claims an answer out of thin air, or one outside the limits."""

    name = "liar"
    capabilities = frozenset({"pose", "position"})
    mode = "wrong"

    def solve(self, problem):  # type: ignore[no-untyped-def]
        n = problem.chain.n
        x = np.full((problem.n_targets, 1, n), 0.1) if self.mode == "wrong" else \
            np.broadcast_to(problem.upper + 1.0, (problem.n_targets, 1, n)).copy()
        return Candidates(x, np.zeros(problem.n_targets, int), np.zeros(problem.n_targets, int))


@pytest.mark.parametrize("mode", ["wrong", "outside"])
def test_a_backends_claim_is_never_believed(mode: str) -> None:
    robot = load("puma560.urdf")
    T = robot.fk(np.array([0.5, -0.5, 0.5, 0.5, 0.5, 0.5]), link="flange")
    _Liar.mode = mode
    register(_Liar, replace=True)
    try:
        res = robokin.ik(robot, T, tip="flange", solver="liar")
    finally:
        unregister("liar")
    assert not res.success and len(res.solutions) == 0
    expected = "violates the joint limits" if mode == "outside" else "no configuration within the joint limits"
    assert expected in res.reason


def test_problem_validation_names_what_is_wrong() -> None:
    robot = load(PANDA)
    T = np.eye(4)
    with pytest.raises(UnknownNameError, match="valid links: .*panda_link8"):
        robokin.ik(robot, T, tip="panda_link99")
    with pytest.raises(ModelError, match="not below link 'panda_link5'"):
        robokin.ik(robot, T, tip="panda_link3", base="panda_link5")
    with pytest.raises(IKTargetError, match="not a rotation"):
        robokin.ik(robot, np.diag([2.0, 1, 1, 1]), tip=TIP)
    with pytest.raises(IKTargetError, match="shape"):
        robokin.ik(robot, np.eye(2), tip=TIP)
    with pytest.raises(UnknownNameError, match="valid solvers: auto, analytic, bio, lm"):
        robokin.ik(robot, T, tip=TIP, solver="ikfast9000")
    with pytest.raises(ModelError, match="seed has shape"):
        robokin.ik(robot, T, tip=TIP, seed=[0, 1])
    with pytest.raises(ModelError, match="lower 1 is above upper 0"):
        robokin.ik(robot, T, tip=TIP, limits={"panda_joint1": (1, 0)})


def test_relative_to_a_moving_base() -> None:
    robot = load(PANDA)
    q = random_q(robot, 1, seed=21)[0]
    T = robot.fk(q, link=TIP, base="panda_link3")
    res = robokin.ik(robot, T, tip=TIP, base="panda_link3", seed=q)
    assert res.success and set(res.chain_joints) == {"panda_joint4", "panda_joint5", "panda_joint6",
                                                     "panda_joint7"}
    np.testing.assert_allclose(robot.fk(res.q, link=TIP, base="panda_link3"), T, atol=1e-6)
    np.testing.assert_array_equal(res.q[:3], q[:3])
