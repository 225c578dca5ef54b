"""The analytic backend on the shipped robots: detection, completeness against a dense numeric search,
branches, batches, limits and 2 pi copies, continuous joints, singular targets, the free joint, the CLI."""

from __future__ import annotations

import math

import numpy as np
import pytest

import robokin
from robokin.dh import DHConvention, DHJointType, DHRow, DHTable, robot_from_dh
from robokin.errors import ModelError, UnknownNameError
from robokin.ik.backends.analytic import analyse
from robokin.io import robot_from_urdf_string
from tests.ik.conftest import ROBOTS, load
from tests.ik.test_analytic_random import pose_errors, wrapped_distance
from tests.robots_test_helpers import PinocchioMap

PUMA, UR5, PLANAR, SRS7 = "puma560.urdf", "ur5_dh.urdf", "planar3r.urdf", "srs7_dh.urdf"


def _within_pi(robot: robokin.Robot) -> dict[str, tuple[float, float]]:
    """The robot's limits cut to [-pi, pi]: one copy of each solution."""
    cr = robot.compiled
    return {n: (max(-math.pi, cr.lower[i]), min(math.pi, cr.upper[i])) for i, n in enumerate(cr.joint_names)}


def _random_in(limits: dict[str, tuple[float, float]], names, n: int, seed: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    lo = np.array([limits[k][0] for k in names]) + 1e-3
    hi = np.array([limits[k][1] for k in names]) - 1e-3
    return np.random.default_rng(seed).uniform(lo, hi, (n, len(names)))


def _pin_pose(path: str, robot: robokin.Robot, q: np.ndarray, tip: str) -> np.ndarray:
    pm = PinocchioMap(ROBOTS / path, robot.joint_names)
    return pm.poses(q, [tip])[tip]


@pytest.mark.parametrize(("path", "tip", "expected"), [
    (PUMA, "flange", "spherical wrist: axes 4, 5, 6 meet in a point; axes 1, 2 meet"),
    ("puma560.dh.yaml", "flange", "spherical wrist: axes 4, 5, 6 meet in a point; axes 1, 2 meet"),
    (UR5, "flange", "three parallel axes: axes 2, 3, 4 parallel, axes 5, 6 meet"),
    ("ur5.dh.yaml", "flange", "three parallel axes: axes 2, 3, 4 parallel, axes 5, 6 meet"),
    (PLANAR, "tool", "planar 3R: axes 1, 2, 3 parallel"),
    (SRS7, "flange", "spherical wrist with joint 3 free: axes 5, 6, 7 meet in a point; axes 1, 2 meet"),
    ("panda.urdf", "panda_link8", "spherical shoulder with joint 7 free: axes 1, 2, 3 meet in a point"),
])
def test_the_family_is_read_from_the_geometry(path: str, tip: str, expected: str) -> None:
    robot = load(path)
    fam = analyse(robot.compiled.chain(None, tip)).family
    assert fam is not None and fam.summary.startswith(expected), fam


@pytest.mark.parametrize(("path", "tip", "why"), [
    ("stanford_dh.urdf", None, "is not a rotation"),
    ("scara.urdf.xacro", "tool0", "is not a rotation"),
    ("gripper_arm.urdf", "camera_optical_frame", "not all parallel"),
])
def test_a_chain_without_a_closed_form_is_refused_with_the_reason(path: str, tip: str | None, why: str) -> None:
    robot = load(path)
    tip = tip or robot.compiled.links[-1].name
    a = analyse(robot.compiled.chain(None, tip))
    assert a.family is None and why in a.reason
    T = robot.fk(np.zeros(robot.dof), link=tip)
    with pytest.raises(ModelError, match=f"solver 'analytic' cannot solve this problem: .*{why}"):
        robokin.ik(robot, T, tip=tip, solver="analytic")
    assert robokin.ik(robot, T, tip=tip).solver == "lm", "auto falls back to the numeric backend"


def _clusters(Q: np.ndarray, tol: float) -> list[np.ndarray]:
    out: list[np.ndarray] = []
    for q in Q:
        if all(np.abs(q - c).max() > tol for c in out):
            out.append(q)
    return out


@pytest.mark.parametrize(("path", "tip"), [(PUMA, "flange"), (UR5, "flange"), (PLANAR, "tool")])
def test_every_solution_a_dense_numeric_search_finds_and_no_other(path: str, tip: str) -> None:
    """Many LM runs from random seeds, clustered, find exactly the analytic solutions (limits cut to one
    turn so that both count the same copies)."""
    robot = load(path)
    limits = _within_pi(robot)
    names = robot.joint_names
    for k, q in enumerate(_random_in(limits, names, 3, seed=40)):
        T = robot.fk(q, link=tip)
        exact = robokin.ik(robot, T, tip=tip, solver="analytic", all_solutions=True, limits=limits, seed=q)
        assert exact.success and len(exact.solutions) >= 2
        seeds = _random_in(limits, names, 400, seed=100 + k)
        numeric = robokin.ik(robot, np.repeat(T[None], len(seeds), axis=0), tip=tip, solver="lm", seed=seeds,
                             limits=limits, max_attempts=1, tol_pos=1e-9, tol_rot=1e-9)
        found = _clusters(numeric.q[numeric.success], 1e-4)
        assert len(found) == len(exact.solutions), (len(found), exact.branches)
        for f in found:
            assert np.abs(exact.solutions - f).max(axis=1).min() < 1e-4


@pytest.mark.parametrize(("path", "tip"), [(PUMA, "flange"), (UR5, "flange"), (SRS7, "flange")])
def test_every_solution_reaches_the_target_by_pinocchio_to_1e10_within_the_limits(path: str, tip: str) -> None:
    robot = load(path)
    cr = robot.compiled
    Q = _random_in(_within_pi(robot), robot.joint_names, 4, seed=3)
    for q in Q:
        T = _pin_pose(path, robot, q, tip)
        res = robokin.ik(robot, T, tip=tip, solver="analytic", all_solutions=True, seed=q, free_step=0.3)
        assert res.success and len(res.solutions) == len(res.branches)
        pm = PinocchioMap(ROBOTS / path, robot.joint_names)
        for sol in res.solutions:
            dp, dr = pose_errors(pm.poses(sol, [tip])[tip], T)
            assert dp <= 1e-10 and dr <= 1e-10
            assert np.all(sol >= cr.lower - 1e-12) and np.all(sol <= cr.upper + 1e-12)
        assert wrapped_distance(res.solutions, q).max(axis=1).min() < 1e-9


def test_branch_labels_follow_their_solution_along_a_path() -> None:
    """Each label names one continuous branch: along a short path of targets the solution carrying a label
    moves a little at each step, never jumps to another branch."""
    robot = load(PUMA)
    limits = {n: (-math.pi, math.pi) for n in robot.joint_names}
    q0 = np.array([0.4, -0.8, 0.5, 0.6, 0.9, -0.4])
    dq = np.array([0.3, 0.2, -0.25, 0.4, 0.3, 0.5])
    previous = None
    for t in np.linspace(0.0, 0.3, 31):
        T = robot.fk(q0 + t * dq, link="flange")
        res = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, limits=limits)
        by_label = dict(zip(res.branches, res.solutions))
        assert len(by_label) == len(res.solutions) == 8, "a generic PUMA target has 8 solutions, one per branch"
        if previous is not None:
            for label, sol in by_label.items():
                assert wrapped_distance(sol, previous[label]).max() < 0.1, label
        previous = by_label


def test_a_batch_gives_the_same_solutions_as_single_calls_and_a_validity_mask() -> None:
    robot = load(UR5)
    limits = _within_pi(robot)
    Q = _random_in(limits, robot.joint_names, 24, seed=5)
    T = robot.fk(Q, link="flange")
    batch = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, limits=limits)
    assert batch.solutions.shape[:2] == batch.valid.shape and batch.solutions.shape[2] == robot.dof
    assert batch.success.all()
    for i in range(len(T)):
        single = robokin.ik(robot, T[i], tip="flange", solver="analytic", all_solutions=True, limits=limits)
        np.testing.assert_array_equal(batch.solutions[i][batch.valid[i]], single.solutions)
        assert tuple(batch.branches[i][batch.valid[i]]) == single.branches
        assert np.isnan(batch.solutions[i][~batch.valid[i]]).all()


def test_solutions_two_pi_apart_are_distinct_where_the_limits_allow_both() -> None:
    robot = load(UR5)   # +-2 pi on every joint; here joints 1 and 6 keep it, the others get one turn
    names = robot.joint_names
    limits = {n: (-math.pi, math.pi) for n in names}
    wide = {names[0]: (-2 * math.pi, 2 * math.pi), names[5]: (-2 * math.pi, 2 * math.pi)}
    q = np.array([0.5, -1.1, 1.3, -0.7, 1.0, 0.4])
    T = robot.fk(q, link="flange")
    one_turn = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, limits=limits)
    both = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, limits={**limits, **wide})
    assert len(one_turn.solutions) == 8 and len(both.solutions) == 4 * 8
    for sol in one_turn.solutions:
        for k1 in (-1, 1):
            for k6 in (-1, 1):
                copy = sol.copy()
                copy[0] += k1 * 2 * math.pi if abs(sol[0] + k1 * 2 * math.pi) <= 2 * math.pi else 0.0
                copy[5] += k6 * 2 * math.pi if abs(sol[5] + k6 * 2 * math.pi) <= 2 * math.pi else 0.0
                assert np.abs(both.solutions - copy).max(axis=1).min() < 1e-9
    for sol in both.solutions:
        np.testing.assert_allclose(robot.fk(sol, link="flange"), T, atol=1e-12)
    # the robot's own +-2 pi limits: 2 copies of every joint
    full = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True)
    assert len(full.solutions) == 8 * 2 ** 6


_CONTINUOUS_2R = """<robot name="c2r"><link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
</joint><joint name="t" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.3 0 0"/></joint></robot>"""


def test_continuous_joints_give_one_copy_near_the_seed() -> None:
    robot = robot_from_urdf_string(_CONTINUOUS_2R)
    q = np.array([3.0, -2.9])
    T = robot.fk(q, link="tip")
    seed = np.array([-3.2, 3.2])
    res = robokin.ik(robot, T, tip="tip", solver="analytic", all_solutions=True, seed=seed)
    # a pose: only one elbow of a 2R arm has the target's angle; its copy is the one within pi of the seed
    assert res.success and len(res.solutions) == 1
    np.testing.assert_allclose(res.solutions[0], q + 2 * math.pi * np.array([-1, 1]), atol=1e-9)
    pos = robokin.ik(robot, T[:3, 3], tip="tip", solver="analytic", all_solutions=True, seed=seed)
    assert pos.success and pos.position_only and len(pos.solutions) == 2
    assert set(pos.branches) == {"elbow up", "elbow down"}
    assert np.all(np.abs(pos.solutions - seed) <= math.pi + 1e-12)
    for sol in pos.solutions:
        np.testing.assert_allclose(robot.fk(sol, link="tip")[:3, 3], T[:3, 3], atol=1e-12)


def test_the_wrist_singularity_keeps_the_seeds_wrist_angle() -> None:
    robot = load(PUMA)
    q = np.array([0.3, -0.6, 0.4, 0.5, 0.0, 0.7])        # joint 5 = 0: axes 4 and 6 aligned
    T = robot.fk(q, link="flange")
    seed = np.array([0.1, -0.5, 0.3, 1.1, 0.2, 0.1])
    res = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, seed=seed)
    assert res.success and not np.isnan(res.solutions).any()
    singular = res.solutions[np.abs(res.solutions[:, 4]) < 1e-12]
    assert len(singular) >= 1
    np.testing.assert_allclose(singular[:, 3], seed[3], atol=1e-12)   # the documented choice: the seed's joint 4
    np.testing.assert_allclose(singular[:, 3] + singular[:, 5], q[3] + q[5], atol=1e-9)
    for sol in res.solutions:
        dp, dr = pose_errors(robot.fk(sol, link="flange"), T)
        assert dp <= 1e-10 and dr <= 1e-10


def test_the_workspace_boundary_merges_the_elbows_into_one_exact_solution() -> None:
    """The PUMA's elbow straightened to the furthest wrist centre: elbow up and down coincide for every
    shoulder and wrist branch (4 solutions, not 8), each exact."""
    from scipy.optimize import minimize_scalar

    robot = load(PUMA)
    limits = {n: (-math.pi, math.pi) for n in robot.joint_names}
    q = np.array([0.4, -1.0, 0.0, -0.9, 1.1, 0.3])

    def shoulder_to_wrist(q3: float) -> float:
        x = q.copy()
        x[2] = q3
        return -float(np.linalg.norm(robot.fk(x, link="link5")[:3, 3] - robot.fk(x, link="link2")[:3, 3]))

    q[2] = minimize_scalar(shoulder_to_wrist, bounds=(-math.pi, math.pi), method="bounded",
                           options={"xatol": 1e-12}).x
    T = robot.fk(q, link="flange")
    res = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, limits=limits)
    assert res.success and not np.isnan(res.solutions).any()
    assert len(res.solutions) == 4, res.branches
    assert np.abs(res.solutions - q).max(axis=1).min() < 1e-6
    for sol in res.solutions:
        dp, dr = pose_errors(robot.fk(sol, link="flange"), T)
        assert dp <= 1e-10 and dr <= 1e-10
    # the UR5 straightened: its other branches need a longer arm, one exact solution remains
    ur5 = load(UR5)
    q = np.array([0.4, -1.0, 0.0, -0.9, 1.1, 0.3])
    T = ur5.fk(q, link="flange")
    res = robokin.ik(ur5, T, tip="flange", solver="analytic", all_solutions=True,
                     limits={n: (-math.pi, math.pi) for n in ur5.joint_names})
    assert res.success and np.abs(res.solutions - q).max(axis=1).min() < 1e-9


def test_the_shoulder_singularity_keeps_the_seeds_first_angle() -> None:
    """A PUMA without shoulder offset, wrist centre on axis 1: joint 1 is free and takes the seed's value."""
    rows = [(0.0, math.pi / 2, 0.3, 0.0), (0.4, 0.0, 0.0, math.pi / 2), (0.0, math.pi / 2, 0.0, math.pi / 2),
            (0.0, -math.pi / 2, 0.4, 0.0), (0.0, math.pi / 2, 0.0, 0.0), (0.0, 0.0, 0.1, 0.0)]
    table = DHTable(convention=DHConvention.STANDARD, name="upright",
                    rows=tuple(DHRow(type=DHJointType.REVOLUTE, a=a, alpha=al, d=d, theta=th, name=f"j{i + 1}",
                                     lower=-math.pi, upper=math.pi) for i, (a, al, d, th) in enumerate(rows)))
    robot = robot_from_dh(table)
    tip = robot.compiled.links[-1].name
    q = np.array([0.4, 0.0, 0.0, 0.2, 0.5, 0.3])
    wrist = robot.fk(q, link=robot.compiled.links[5].name)[:3, 3]
    assert np.hypot(wrist[0], wrist[1]) < 1e-12, "precondition: the wrist centre is on axis 1"
    T = robot.fk(q, link=tip)
    seed = np.array([1.1, 0.1, 0.1, 0.1, 0.1, 0.1])
    res = robokin.ik(robot, T, tip=tip, solver="analytic", all_solutions=True, seed=seed)
    assert res.success and not np.isnan(res.solutions).any()
    assert np.any(np.abs(res.solutions[:, 0] - seed[0]) < 1e-12)
    for sol in res.solutions:
        dp, dr = pose_errors(robot.fk(sol, link=tip), T)
        assert dp <= 1e-10 and dr <= 1e-10


def test_an_unreachable_target_fails_with_a_reason_and_no_nan() -> None:
    robot = load(PUMA)
    T = np.eye(4)
    T[:3, 3] = [2.5, 0.2, 0.8]
    res = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True)
    assert not res.success and len(res.solutions) == 0
    assert "beyond the chain's reach" in res.reason
    assert np.isfinite(res.q).all() and res.position_error > 0.3


def test_the_free_joint_takes_the_seeds_value_then_the_sweep() -> None:
    robot = load(SRS7)
    cr = robot.compiled
    q = np.array([0.4, 0.7, -0.5, 1.2, 0.3, -0.6, 0.9])
    T = robot.fk(q, link="flange")
    res = robokin.ik(robot, T, tip="flange", seed=q, solver="analytic")      # joint 3 at the seed's value
    assert res.solver == "analytic" and np.abs(res.q - q).max() < 1e-9
    assert robokin.ik(robot, T, tip="flange", seed=q).solver == "lm", "auto: one answer on a redundant arm"
    assert robokin.ik(robot, T, tip="flange", seed=q, all_solutions=True).solver == "analytic"
    assert robokin.ik(robot, T, tip="flange", seed=q, free_joint="joint1").solver == "analytic"
    family = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, seed=q, free_step=0.5)
    values = np.unique(np.round(family.solutions[:, 2], 9))
    grid = cr.lower[2] + 0.5 * np.arange(int((cr.upper[2] - cr.lower[2]) / 0.5) + 1)
    assert set(values) <= set(np.round(np.append(grid, q[2]), 9)) and len(values) >= 3
    assert np.abs(family.solutions - q).max(axis=1).min() < 1e-9
    for sol in family.solutions:
        np.testing.assert_allclose(robot.fk(sol, link="flange"), T, atol=1e-10)
    other = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, seed=q, free_joint="joint1",
                       free_step=0.5)
    assert other.success and len(np.unique(np.round(other.solutions[:, 0], 9))) > 3
    with pytest.raises(UnknownNameError, match="joint9"):
        robokin.ik(robot, T, tip="flange", solver="analytic", free_joint="joint9")
    with pytest.raises(ModelError, match="free_step"):
        robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, free_step=-1)
    with pytest.raises(ModelError, match="freezing joint 4 (does not leave|leaves a 6R chain, but no formulation)"):   # S-R-S elbow
        robokin.ik(robot, T, tip="flange", solver="analytic", free_joint="joint4")
    puma = load(PUMA)
    with pytest.raises(ModelError, match="a free joint needs one joint more"):
        robokin.ik(puma, puma.fk(np.zeros(6), link="flange"), tip="flange", solver="analytic", free_joint="joint1")


def test_what_analytic_does_not_take_is_said() -> None:
    robot = load(PUMA)
    T = robot.fk(np.full(6, 0.3), link="flange")
    with pytest.raises(ModelError, match="position-only targets have a closed form here for planar 2R"):
        robokin.ik(robot, T[:3, 3], tip="flange", solver="analytic")
    with pytest.raises(ModelError, match="weights"):
        robokin.ik(robot, T, tip="flange", solver="analytic", weights=[1, 1, 1, 1, 1, 0])
    assert robokin.ik(robot, T, tip="flange").solver == "analytic"
    assert robokin.ik(robot, T[:3, 3], tip="flange").solver == "lm"


def test_cli_lists_every_solution_with_its_branch(run) -> None:  # type: ignore[no-untyped-def]
    robot = load(PUMA)
    T = robot.fk(np.array([0.3, -0.6, 0.4, 0.5, 0.6, 0.7]), link="flange")
    matrix = " ".join(repr(float(v)) for v in T.ravel())
    result = run("ik", ROBOTS / PUMA, "--tip", "flange", "--solver", "analytic", "--all", "--matrix", matrix,
                 "--format", "json")
    assert result.exit_code == 0, result.stderr
    out = result.json()
    assert out["solver"] == "analytic" and out["success"] and len(out["solutions"]) >= 2
    branches = [s["branch"] for s in out["solutions"]]
    assert all(b.startswith("shoulder ") and ", elbow " in b and ", wrist " in b for b in branches)
    for s in out["solutions"]:
        assert s["position_error"] <= 1e-10 and s["rotation_error"] <= 1e-10
    text = run("ik", ROBOTS / PUMA, "--tip", "flange", "--solver", "analytic", "--all", "--matrix", matrix)
    assert text.exit_code == 0 and "branch" in text.stdout and "shoulder" in text.stdout
    one = run("ik", ROBOTS / PUMA, "--tip", "flange", "--solver", "analytic", "--matrix", matrix, "--format", "json")
    assert len(one.json()["solutions"]) == 1
    far = T.copy()
    far[:3, 3] = [2.0, 0.0, 0.5]
    miss = run("ik", ROBOTS / PUMA, "--tip", "flange", "--solver", "analytic", "--matrix",
               " ".join(repr(float(v)) for v in far.ravel()))
    assert miss.exit_code == 1 and "no solution" in miss.stderr


def test_cli_free_joint_and_step(run) -> None:  # type: ignore[no-untyped-def]
    robot = load(SRS7)
    q = np.array([0.4, 0.7, -0.5, 1.2, 0.3, -0.6, 0.9])
    T = robot.fk(q, link="flange")
    matrix = " ".join(repr(float(v)) for v in T.ravel())
    result = run("ik", ROBOTS / SRS7, "--tip", "flange", "--solver", "analytic", "--all", "--matrix", matrix,
                 "--free-joint", "joint1", "--free-step", "30", "--deg", "--format", "json")
    assert result.exit_code == 0, result.stderr
    values = {round(s["joints"]["joint1"], 9) for s in result.json()["solutions"]}
    lower = math.radians(-170)
    assert all(abs((v - lower) / math.radians(30) - round((v - lower) / math.radians(30))) < 1e-6 or
               abs(v) < 1e-9 for v in values), values
    bad = run("ik", ROBOTS / SRS7, "--tip", "flange", "--solver", "analytic", "--matrix", matrix,
              "--free-joint", "elbow")
    assert bad.exit_code == 2 and "elbow" in bad.stderr and "Traceback" not in bad.stderr


def test_info_names_the_family_and_the_tolerance(run) -> None:  # type: ignore[no-untyped-def]
    out = run("info", ROBOTS / UR5)
    assert out.exit_code == 0
    assert "closed-form IK (analytic; geometric tolerance 1e-06)" in out.stdout
    assert "three parallel axes: axes 2, 3, 4 parallel, axes 5, 6 meet" in out.stdout
    data = run("info", ROBOTS / "stanford_dh.urdf", "--format", "json").json()
    (chain,) = data["chains"]
    assert chain["analytic"]["family"] is None and "not a rotation" in chain["analytic"]["detail"]
    srs = run("info", ROBOTS / SRS7, "--format", "json").json()["chains"][0]["analytic"]
    assert srs["free_joint"] == "joint3" and srs["tolerance"] == 1e-6
