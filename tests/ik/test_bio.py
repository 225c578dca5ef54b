"""The bio backend: several goals over the whole tree, checked against Pinocchio's FK of the answer
(an independent implementation), on a dual-arm robot and hands from the corpus and robots/."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.errors import ModelError, UnknownNameError
from robokin.ik import goals as G
from tests.references import require_pinocchio
from tests.robots_test_helpers import PinocchioMap

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"
BAXTER = ROOT / "tests/corpus/example-robot-data/baxter_description/urdf/baxter.urdf"
ALLEGRO = ROOT / "tests/corpus/example-robot-data/allegro_hand_description/urdf/allegro_right_hand.urdf"
HAND5 = ROBOTS / "hand5.urdf"


def _load(path: Path) -> robokin.Robot:
    return robokin.load(path, problems=[])


def _pin_poses(path: Path, robot: robokin.Robot, q: np.ndarray, links: list[str]) -> dict[str, np.ndarray]:
    """T_root_link of ``links`` at robokin's q, by Pinocchio."""
    require_pinocchio()
    pm = PinocchioMap(path, robot.joint_names)
    pin = pm.pin
    pin.framesForwardKinematics(pm.model, pm.data, pm.q(q))
    root = pm.data.oMf[pm.model.getFrameId(robot.root)].homogeneous
    return {link: np.linalg.solve(root, pm.data.oMf[pm.model.getFrameId(link)].homogeneous) for link in links}


def _random_q(robot: robokin.Robot, seed: int) -> np.ndarray:
    cr = robot.compiled
    lo = np.where(np.isfinite(cr.lower), cr.lower, -np.pi)
    hi = np.where(np.isfinite(cr.upper), cr.upper, np.pi)
    return np.random.default_rng(seed).uniform(lo, hi)


def _within_limits(robot: robokin.Robot, q: np.ndarray) -> bool:
    cr = robot.compiled
    return bool(np.all(q >= cr.lower - 1e-10) and np.all(q <= cr.upper + 1e-10))


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_dual_arm_reaches_two_poses_at_once(seed: int) -> None:
    robot = _load(BAXTER)
    links = ["left_gripper", "right_gripper"]
    truth = _random_q(robot, seed)
    T = {link: robot.fk(truth, link=link) for link in links}
    res = robokin.ik(robot, goals=[G.Pose(link, T[link]) for link in links], solver="bio")
    assert res.success, res.reason
    assert _within_limits(robot, res.q)
    pin = _pin_poses(BAXTER, robot, res.q, links)
    for link in links:
        assert np.abs(pin[link][:3, 3] - T[link][:3, 3]).max() < 2e-6
        assert np.abs(pin[link][:3, :3] - T[link][:3, :3]).max() < 2e-6
    assert res.goal_errors.shape == (2, 2) and np.all(res.goal_errors <= 1e-6)


@pytest.mark.parametrize("path, tips", [
    (HAND5, ["thumb_tip", "index_tip", "middle_tip", "ring_tip", "little_tip"]),
    (ALLEGRO, ["link_3.0_tip", "link_7.0_tip", "link_11.0_tip", "link_15.0_tip"]),
])
def test_fingertips_on_points_of_a_grasp(path: Path, tips: list[str]) -> None:
    robot = _load(path)
    truth = _random_q(robot, 7)
    points = {t: robot.fk(truth, link=t)[:3, 3] for t in tips}
    res = robokin.ik(robot, goals=[G.Position(t, points[t]) for t in tips], solver="bio")
    assert res.success, res.reason
    assert _within_limits(robot, res.q)
    pin = _pin_poses(path, robot, res.q, tips)   # Pinocchio applies the mimic joints from the URDF text
    for t in tips:
        assert np.linalg.norm(pin[t][:3, 3] - points[t]) < 2e-6
    assert np.all(np.isnan(res.goal_errors[:, 1]))   # a position goal has no rotation error


def test_look_at_and_direction_point_the_axes() -> None:
    robot = _load(ROBOTS / "panda.urdf")
    target = np.array([0.6, 0.3, 0.2])
    goals = [G.LookAt("panda_link8", [0, 0, 1], target), G.Direction("panda_link5", [0, 0, 1], [0, 0, 1],
                                                                     tol_rot=None, weight=0.01)]
    res = robokin.ik(robot, goals=goals, solver="bio")
    assert res.success, res.reason
    T = _pin_poses(ROBOTS / "panda.urdf", robot, res.q, ["panda_link8"])["panda_link8"]
    sight = (target - T[:3, 3]) / np.linalg.norm(target - T[:3, 3])
    assert np.degrees(np.arccos(np.clip(T[:3, 2] @ sight, -1, 1))) < 1e-4
    assert res.met == (True, None)   # the soft goal shapes the answer, success does not ask it


def _centre_distance(robot: robokin.Robot, q: np.ndarray) -> float:
    cr = robot.compiled
    return float(np.max(np.abs(q - 0.5 * (cr.lower + cr.upper)) / (0.5 * (cr.upper - cr.lower))))


def test_joint_centre_keeps_a_redundant_arm_away_from_its_limits() -> None:
    """Pose plus joint-centre against pose alone, on the 7-DOF Panda: the pose is met by both, and
    the largest normalised distance from the centre of the limits is smaller with the secondary goal."""
    robot = _load(ROBOTS / "panda.urdf")
    alone, centred = [], []
    for seed in range(4):
        T = robot.fk(_random_q(robot, 100 + seed), link="panda_link8")
        a = robokin.ik(robot, goals=[G.Pose("panda_link8", T)], solver="bio", random_state=seed)
        b = robokin.ik(robot, goals=[G.Pose("panda_link8", T), G.JointCentre(weight=0.1)], solver="bio",
                       random_state=seed)
        assert a.success and b.success, (a.reason, b.reason)
        alone.append(_centre_distance(robot, a.q))
        centred.append(_centre_distance(robot, b.q))
    assert np.mean(centred) < np.mean(alone)


def test_minimal_displacement_prefers_the_answer_near_the_reference() -> None:
    robot = _load(ROBOTS / "panda.urdf")
    ref = _random_q(robot, 11)
    T = robot.fk(ref, link="panda_link8")
    far = robokin.ik(robot, goals=[G.Pose("panda_link8", T)], solver="bio")
    near = robokin.ik(robot, goals=[G.Pose("panda_link8", T), G.MinimalDisplacement(ref, weight=1.0)], solver="bio")
    assert near.success and far.success
    assert np.linalg.norm(near.q - ref) <= np.linalg.norm(far.q - ref) + 1e-9
    assert np.linalg.norm(near.q - ref) < 1e-3


def test_manipulability_goal_moves_away_from_a_singular_stretch() -> None:
    """UR5 position of the flange with and without the manipulability goal: the goal's cost (which
    falls as Yoshikawa's measure grows) is no higher with it, computed here from robokin's Jacobian."""
    robot = _load(ROBOTS / "ur5.urdf")
    target = robot.fk(np.zeros(6), link="wrist_3_link")[:3, 3] * 0.9
    plain = robokin.ik(robot, goals=[G.Position("wrist_3_link", target)], solver="bio")
    manip = robokin.ik(robot, goals=[G.Position("wrist_3_link", target), G.Manipulability("wrist_3_link", weight=0.05)],
                       solver="bio")
    assert plain.success and manip.success

    def measure(q):  # type: ignore[no-untyped-def]
        J = robot.jacobian(q, "wrist_3_link")[:3]
        return float(np.sqrt(np.linalg.det(J @ J.T)))

    assert measure(manip.q) >= measure(plain.q) - 1e-9


def test_conflicting_goals_fail_and_say_which() -> None:
    robot = _load(ROBOTS / "panda.urdf")
    goals = [G.Position("panda_link8", [0.5, 0.0, 0.4]), G.Position("panda_link8", [0.5, 0.1, 0.4])]
    res = robokin.ik(robot, goals=goals, solver="bio", timeout=0.2)
    assert not res.success
    assert "goal 1" in res.reason or "goal 2" in res.reason
    assert res.met.count(False) >= 1
    # 0.1 m apart: the weighted optimum sits half way, each goal ~0.05 m off
    assert np.allclose(res.goal_errors[:, 0], 0.05, atol=1e-3)


def test_the_same_random_state_gives_the_same_answer() -> None:
    robot = _load(HAND5)
    tips = ["thumb_tip", "index_tip", "middle_tip"]
    truth = _random_q(robot, 3)
    goals = [G.Position(t, robot.fk(truth, link=t)[:3, 3]) for t in tips] + [G.JointCentre(weight=0.01)]
    a = robokin.ik(robot, goals=goals, solver="bio", random_state=5)
    b = robokin.ik(robot, goals=goals, solver="bio", random_state=5)
    assert np.array_equal(a.q, b.q) and a.iterations == b.iterations


def test_single_pose_problems_go_through_the_ordinary_result() -> None:
    robot = _load(ROBOTS / "ur5.urdf")
    targets = [robot.fk(_random_q(robot, s), link="tool0") for s in range(5)]
    for T in targets:
        res = robokin.ik(robot, T, tip="tool0", solver="bio")
        assert res.solver == "bio" and res.success, res.reason
        pin = _pin_poses(ROBOTS / "ur5.urdf", robot, res.q, ["tool0"])["tool0"]
        assert np.abs(pin - T).max() < 2e-6
    pos = robokin.ik(robot, targets[0][:3, 3], tip="tool0", solver="bio")
    assert pos.success and pos.position_only
    # relative to a link above the tip: the variables above the base keep the seed's values
    seed = _random_q(robot, 9)
    T_rel = robot.fk(_random_q(robot, 10), link="tool0", base="upper_arm_link")
    rel = robokin.ik(robot, T_rel, tip="tool0", base="upper_arm_link", solver="bio", seed=seed)
    assert rel.success, rel.reason
    assert np.array_equal(rel.q[:2], seed[:2])
    assert np.abs(robot.fk(rel.q, link="tool0", base="upper_arm_link") - T_rel).max() < 2e-6


def test_bad_goals_are_clear_errors() -> None:
    robot = _load(ROBOTS / "panda.urdf")
    with pytest.raises(UnknownNameError, match="no_such_link"):
        robokin.ik(robot, goals=[G.Position("no_such_link", [0, 0, 0])], solver="bio")
    with pytest.raises(ModelError, match="solvers that can: bio"):
        robokin.ik(robot, goals=[G.Position("panda_link8", [0.4, 0, 0.4])], solver="lm")
    with pytest.raises(ModelError, match="no goal"):
        robokin.ik(robot, goals=[], solver="bio")
    with pytest.raises(ModelError, match="not a goal"):
        robokin.ik(robot, goals=[np.eye(4)], solver="bio")
    with pytest.raises(ModelError, match="rigid transform"):
        G.Pose("panda_link8", np.ones((4, 4)))
    with pytest.raises(ModelError, match="unknown option"):
        robokin.ik(robot, goals=[G.JointCentre()], solver="bio", objective="speed")


def test_bio_is_registered_as_a_stochastic_goals_backend() -> None:
    entry = next(e for e in robokin.available_solvers() if e.name == "bio")
    assert entry.kind == "stochastic" and "goals" in entry.capabilities and entry.available


@pytest.mark.parametrize("q", [
    [-2.8229, -0.717, -2.8405, -0.5877, -2.2578, 0.1991, 2.7923],
    [1.8776, 0.165, 1.6946, -1.853, 2.7494, 2.264, 2.7101],
    [-1.4994, -1.2227, -0.6339, -1.3642, 2.6686, 2.6611, 1.3817],
])
def test_a_soft_goal_never_costs_the_answer(q) -> None:  # type: ignore[no-untyped-def]
    # poses near the Panda's limits, where a joint-centre goal of weight 0.1 held the whole population
    # in a region the pose cannot be reached from (0.1-0.18 m away)
    robot = _load(ROBOTS / "panda.urdf")
    T = robot.fk(np.array(q), link="panda_link8")
    res = robokin.ik(robot, goals=[G.Pose("panda_link8", T), G.JointCentre(weight=0.1)], solver="bio")
    assert res.success, res.reason
    assert _within_limits(robot, res.q)
    np.testing.assert_allclose(robot.fk(res.q, link="panda_link8"), T, atol=2e-6)


@pytest.mark.parametrize("q", [
    [-0.1231, 0.2945, 0.535, 1.3834, 0.9238, -0.3157, -0.2233, -2.3876, 0.0042, -0.7358, -1.1437, -1.142, 1.4886,
     2.8858, 1.2682, 1.7812, 0.0158],
    [0.7213, -0.4772, -0.098, -0.727, 0.9678, 0.0233, -1.5095, -0.0393, 0.0202, -0.7301, 0.2428, -0.3495, 0.5084,
     2.4778, -1.5091, -1.2021, 0.0208],
    [-0.3193, -1.6342, -1.8855, -1.732, 1.0563, -0.2249, 1.6708, -1.1217, 0.0004, 1.1103, -1.9495, -2.4862, 2.5198,
     1.5501, -0.3326, -2.2503, 0.0081],
])
def test_two_arms_stuck_apart_are_restarted_apart(q) -> None:  # type: ignore[no-untyped-def]
    # dual-arm reaches where one arm sat in a local minimum 1-4 cm away for all 300 generations
    robot = _load(BAXTER)
    goals = [G.Pose(link, robot.fk(np.array(q), link=link)) for link in ("left_gripper", "right_gripper")]
    res = robokin.ik(robot, goals=goals, solver="bio")
    assert res.success, res.reason
    assert _within_limits(robot, res.q)
    for goal in goals:
        np.testing.assert_allclose(robot.fk(res.q, link=goal.link), goal.T, atol=2e-6)
