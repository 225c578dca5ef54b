"""FK of every link of every robot in ``robots/`` against Pinocchio, an independent implementation.

For each ``robots/*.urdf`` (hand-written and DH-generated alike) robokin's pose of every link, on
50 seeded random in-limit configurations, must equal Pinocchio's to 1e-10 in position [m] and in
every rotation-matrix entry, through robokin's batched path, its single-configuration path, and
with ``link=`` and ``base=``. Pinocchio's q is built from the URDF text read independently of
robokin (see ``tests/robots_test_helpers.py``), so a robokin parsing error cannot hide.

The second half shows that the comparison has teeth: the same harness, fed a URDF with one axis
sign flipped, one origin in the wrong rpy convention, or one mimic offset changed (or fed swapped
planar/floating coordinates), reports errors far above the tolerance. The last tests check that
the robots encode the kinematics their header comments cite (lecture, DH literature, Franka).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from ..references import require_pinocchio
from ..robots_test_helpers import (
    PinocchioMap,
    matrix_from_rpy,
    random_configurations,
    read_joints,
    read_link_names,
)

N_CONFIGS = 50
TOL = 1e-10
SEED = 20240611


@pytest.fixture(scope="module")
def pin():
    return require_pinocchio()


def _expected_variables(path: Path) -> set[str]:
    """The joint variables robokin must expose, from the URDF text alone."""
    out: set[str] = set()
    for j in read_joints(path).values():
        if j.mimic is not None or j.type == "fixed":
            continue
        if j.type == "planar":
            out |= {f"{j.name}/{s}" for s in ("x", "y", "theta")}
        elif j.type == "floating":
            out |= {f"{j.name}/{s}" for s in ("x", "y", "z", "roll", "pitch", "yaw")}
        else:
            out.add(j.name)
    return out


def _max_errors(T_a: np.ndarray, T_b: np.ndarray) -> tuple[float, float]:
    """(max position error [m], max rotation-entry error) between (..., 4, 4) stacks."""
    return (float(np.max(np.abs(T_a[..., :3, 3] - T_b[..., :3, 3]))),
            float(np.max(np.abs(T_a[..., :3, :3] - T_b[..., :3, :3]))))


def _pinocchio_stack(pmap: PinocchioMap, Q: np.ndarray, links: list[str]) -> dict[str, np.ndarray]:
    """Pinocchio's T_root_link for each link and each row of Q, shape (N, 4, 4) per link."""
    per_config = [pmap.poses(q, links) for q in Q]
    return {link: np.stack([p[link] for p in per_config]) for link in links}


def _worst(robokin_poses: dict[str, np.ndarray], pin_poses: dict[str, np.ndarray]
           ) -> tuple[float, float, str]:
    """The largest position and rotation errors over all links, and the worst link."""
    worst = (0.0, 0.0, "")
    for link, T in pin_poses.items():
        dp, dr = _max_errors(robokin_poses[link], T)
        if max(dp, dr) > max(worst[0], worst[1]):
            worst = (dp, dr, link)
    return worst


# --- robokin equals Pinocchio ------------------------------------------------------------------


def test_joint_variables_are_the_movable_non_mimic_joints(robot_path, load_robot):
    robot = load_robot(robot_path)
    assert len(robot.joint_names) == len(set(robot.joint_names)) == robot.dof
    assert set(robot.joint_names) == _expected_variables(robot_path)
    assert set(robot.link_names) == set(read_link_names(robot_path))


def test_fk_of_every_link_matches_pinocchio_batched(robot_path, load_robot, pin):
    robot = load_robot(robot_path)
    Q = random_configurations(robot.joint_names, read_joints(robot_path), N_CONFIGS, SEED)
    pmap = PinocchioMap(robot_path, robot.joint_names)
    expected = _pinocchio_stack(pmap, Q, list(robot.link_names))

    poses = robot.fk(Q)

    assert set(poses) == set(robot.link_names)
    for T in poses.values():
        assert T.shape == (N_CONFIGS, 4, 4)
        np.testing.assert_array_equal(T[:, 3, :], np.tile([0.0, 0.0, 0.0, 1.0], (N_CONFIGS, 1)))
    dp, dr, link = _worst(poses, expected)
    assert dp < TOL and dr < TOL, f"{robot_path.name}: link {link!r} off by {dp:.3g} m, {dr:.3g}"


def test_fk_of_every_link_matches_pinocchio_one_configuration(robot_path, load_robot, pin):
    robot = load_robot(robot_path)
    Q = random_configurations(robot.joint_names, read_joints(robot_path), N_CONFIGS, SEED + 1)
    pmap = PinocchioMap(robot_path, robot.joint_names)
    links = list(robot.link_names)
    for q in Q:
        poses = robot.fk(q)
        expected = pmap.poses(q, links)
        assert all(poses[link].shape == (4, 4) for link in links)
        dp, dr, link = _worst(poses, expected)
        assert dp < TOL and dr < TOL, f"{robot_path.name} at q={q}: {link!r} off by {dp:.3g}, {dr:.3g}"


def test_fk_of_one_link_relative_to_a_base_matches_pinocchio(robot_path, load_robot, pin):
    robot = load_robot(robot_path)
    links = list(robot.link_names)
    tip, base = links[-1], links[len(links) // 2]
    Q = random_configurations(robot.joint_names, read_joints(robot_path), 10, SEED + 2)
    pmap = PinocchioMap(robot_path, robot.joint_names)
    expected = _pinocchio_stack(pmap, Q, [tip, base])
    T_base_tip = np.linalg.inv(expected[base]) @ expected[tip]

    batched = robot.fk(Q, link=tip, base=base)
    single = np.stack([robot.fk(q, link=tip, base=base) for q in Q])
    from_root = robot.fk(Q, link=tip)

    assert batched.shape == (10, 4, 4) and single.shape == (10, 4, 4)
    for got in (batched, single):
        dp, dr = _max_errors(got, T_base_tip)
        assert dp < TOL and dr < TOL
    dp, dr = _max_errors(from_root, expected[tip])
    assert dp < TOL and dr < TOL


# --- the comparison catches the mistakes it is meant to catch ------------------------------------


def _gripper_arm_variant(robots_dir: Path, tmp_path: Path, old: str, new: str) -> Path:
    """A copy of gripper_arm.urdf with one exact piece of text replaced."""
    text = (robots_dir / "gripper_arm.urdf").read_text()
    assert text.count(old) == 1, f"{old!r} must occur once in gripper_arm.urdf"
    out = tmp_path / "gripper_arm_variant.urdf"
    out.write_text(text.replace(old, new))
    return out


def _error_against_variant(robot, variant: Path, Q: np.ndarray, Q_pin: np.ndarray | None = None
                           ) -> float:
    """Largest pose error between robokin on ``robot`` and Pinocchio on ``variant``."""
    pmap = PinocchioMap(variant, robot.joint_names)
    expected = _pinocchio_stack(pmap, Q if Q_pin is None else Q_pin, list(robot.link_names))
    dp, dr, _ = _worst(robot.fk(Q), expected)
    return max(dp, dr)


def _rpy_from_matrix(R: np.ndarray) -> tuple[float, float, float]:
    """URDF (roll, pitch, yaw) of R = Rz(yaw) Ry(pitch) Rx(roll), away from pitch = +-pi/2."""
    return (math.atan2(R[2, 1], R[2, 2]), -math.asin(R[2, 0]), math.atan2(R[1, 0], R[0, 0]))


@pytest.mark.parametrize("old,new", [
    pytest.param('<axis xyz="0 0.6 0.8"/>', '<axis xyz="0 -0.6 -0.8"/>', id="shoulder-axis-sign"),
    pytest.param('<axis xyz="-1 0 0"/>', '<axis xyz="1 0 0"/>', id="wrist-axis-sign"),
    pytest.param('multiplier="-0.5" offset="0.2"', 'multiplier="-0.5" offset="0.0"',
                 id="mimic-offset"),
    pytest.param('multiplier="-0.5" offset="0.2"', 'multiplier="0.5" offset="0.2"',
                 id="mimic-multiplier-sign"),
])
def test_comparison_catches_a_changed_joint(old, new, robots_dir, tmp_path, load_robot, pin):
    robot = load_robot(robots_dir / "gripper_arm.urdf")
    Q = random_configurations(robot.joint_names, read_joints(robots_dir / "gripper_arm.urdf"),
                              N_CONFIGS, SEED)
    variant = _gripper_arm_variant(robots_dir, tmp_path, old, new)
    assert _error_against_variant(robot, variant, Q) > 1e-3


def test_comparison_catches_a_wrong_rpy_convention(robots_dir, tmp_path, load_robot, pin):
    # The shoulder's origin rotation composed the other way round, Rx(r) Ry(p) Rz(y), written back
    # as URDF rpy: what a reader using the wrong convention would compute.
    r, p, y = 0.1, -0.25, 0.4
    Rx, Ry, Rz = matrix_from_rpy(r, 0, 0), matrix_from_rpy(0, p, 0), matrix_from_rpy(0, 0, y)
    wrong = _rpy_from_matrix(Rx @ Ry @ Rz)
    assert not np.allclose(Rx @ Ry @ Rz, Rz @ Ry @ Rx, atol=1e-3)
    robot = load_robot(robots_dir / "gripper_arm.urdf")
    Q = random_configurations(robot.joint_names, read_joints(robots_dir / "gripper_arm.urdf"),
                              N_CONFIGS, SEED)
    variant = _gripper_arm_variant(robots_dir, tmp_path, 'rpy="0.1 -0.25 0.4"',
                                   'rpy="{:.17g} {:.17g} {:.17g}"'.format(*wrong))
    assert _error_against_variant(robot, variant, Q) > 1e-3


@pytest.mark.parametrize("robot_file,swap", [
    pytest.param("floating_base.urdf", ("body_float/roll", "body_float/yaw"), id="floating-roll-yaw"),
    pytest.param("floating_base.urdf", ("body_float/x", "body_float/z"), id="floating-x-z"),
    pytest.param("mobile_base.urdf", ("base_planar/x", "base_planar/y"), id="planar-x-y"),
])
def test_comparison_catches_swapped_coordinates(robot_file, swap, robots_dir, load_robot, pin):
    path = robots_dir / robot_file
    robot = load_robot(path)
    Q = random_configurations(robot.joint_names, read_joints(path), N_CONFIGS, SEED)
    i, j = (robot.joint_names.index(name) for name in swap)
    Q_swapped = Q.copy()
    Q_swapped[:, [i, j]] = Q[:, [j, i]]
    assert _error_against_variant(robot, path, Q, Q_swapped) > 1e-3
    assert _error_against_variant(robot, path, Q) < TOL


# --- the robots encode what their comments cite ------------------------------------------------


def _dh_standard(theta: np.ndarray, d: float, a: float, alpha: float) -> np.ndarray:
    """Rz(theta) Tz(d) Tx(a) Rx(alpha) for theta of shape (N,), shape (N, 4, 4)."""
    c, s, ca, sa = np.cos(theta), np.sin(theta), math.cos(alpha), math.sin(alpha)
    T = np.zeros((len(theta), 4, 4))
    T[:, 0] = np.stack([c, -s * ca, s * sa, a * c], axis=-1)
    T[:, 1] = np.stack([s, c * ca, -c * sa, a * s], axis=-1)
    T[:, 2, 1:] = sa, ca, d
    T[:, 3, 3] = 1.0
    return T


def _dh_modified(theta: np.ndarray, a: float, alpha: float, d: float) -> np.ndarray:
    """Rx(alpha) Tx(a) Rz(theta) Tz(d) (Craig) for theta of shape (N,), shape (N, 4, 4)."""
    c, s, ca, sa = np.cos(theta), np.sin(theta), math.cos(alpha), math.sin(alpha)
    T = np.zeros((len(theta), 4, 4))
    T[:, 0] = np.stack([c, -s, np.zeros_like(c), np.full_like(c, a)], axis=-1)
    T[:, 1] = np.stack([s * ca, c * ca, np.full_like(c, -sa), np.full_like(c, -sa * d)], axis=-1)
    T[:, 2] = np.stack([s * sa, c * sa, np.full_like(c, ca), np.full_like(c, ca * d)], axis=-1)
    T[:, 3, 3] = 1.0
    return T


def _assert_poses_close(got: np.ndarray, expected: np.ndarray) -> None:
    dp, dr = _max_errors(got, expected)
    assert dp < 1e-12 and dr < 1e-12, (dp, dr)


def test_planar3r_is_the_lecture_arm(robots_dir, load_robot):
    path = robots_dir / "planar3r.urdf"
    robot = load_robot(path)
    Q = random_configurations(robot.joint_names, read_joints(path), N_CONFIGS, SEED)
    t1, t12, t123 = Q[:, 0], Q[:, 0] + Q[:, 1], Q.sum(axis=1)
    l1, l2, tool = 0.5, 0.4, 0.1
    expected = np.zeros((N_CONFIGS, 4, 4))
    expected[:, 0, :2] = np.stack([np.cos(t123), -np.sin(t123)], axis=-1)
    expected[:, 1, :2] = np.stack([np.sin(t123), np.cos(t123)], axis=-1)
    expected[:, 0, 3] = l1 * np.cos(t1) + l2 * np.cos(t12) + tool * np.cos(t123)
    expected[:, 1, 3] = l1 * np.sin(t1) + l2 * np.sin(t12) + tool * np.sin(t123)
    expected[:, 2, 2] = expected[:, 3, 3] = 1.0
    _assert_poses_close(robot.fk(Q, link="tool"), expected)


def test_puma560_is_the_standard_dh_table(robots_dir, load_robot):
    path = robots_dir / "puma560.urdf"
    robot = load_robot(path)
    Q = random_configurations(robot.joint_names, read_joints(path), N_CONFIGS, SEED)
    h = math.pi / 2
    table = [(0.672, 0.0, -h), (0.0, 0.4318, 0.0), (0.15005, 0.0203, h),
             (0.4318, 0.0, -h), (0.0, 0.0, h), (0.05625, 0.0, 0.0)]   # (d, a, alpha)
    T = np.tile(np.eye(4), (N_CONFIGS, 1, 1))
    for i, (d, a, alpha) in enumerate(table):
        T = T @ _dh_standard(Q[:, i], d, a, alpha)
    _assert_poses_close(robot.fk(Q, link="flange"), T)


def test_panda_is_the_franka_modified_dh_table(robots_dir, load_robot):
    path = robots_dir / "panda.urdf"
    robot = load_robot(path)
    Q = random_configurations(robot.joint_names, read_joints(path), N_CONFIGS, SEED)
    h = math.pi / 2
    table = [(0.0, 0.0, 0.333), (0.0, -h, 0.0), (0.0, h, 0.316), (0.0825, h, 0.0),
             (-0.0825, -h, 0.384), (0.0, h, 0.0), (0.088, h, 0.0)]     # (a, alpha, d)
    T = np.tile(np.eye(4), (N_CONFIGS, 1, 1))
    for i, (a, alpha, d) in enumerate(table):
        T = T @ _dh_modified(Q[:, i], a, alpha, d)
    T = T @ _dh_modified(np.zeros(N_CONFIGS), 0.0, 0.0, 0.107)
    _assert_poses_close(robot.fk(Q, link="panda_link8"), T)


def test_robot_files_cite_their_sources(robot_path):
    """Every robot file opens with a comment naming where its numbers come from."""
    text = robot_path.read_text()
    head = re.search(r"<!--(.*?)-->", text, flags=re.S)
    assert head is not None and head.start() < text.index("<robot")
    assert len(head.group(1).split()) > 20
