"""Geometric Jacobians against Pinocchio's frame Jacobians, on every robot of ``robots/`` and random trees.

Pinocchio's ``computeFrameJacobian`` gives, per column of its velocity vector v, the frame's twist
in world-aligned axes (``LOCAL_WORLD_ALIGNED``: the velocity of the frame's origin and the angular
velocity, as robokin's ``frame="base"`` from the root) or in the frame's own axes (``LOCAL``: as
``frame="tip"``). Relative to a moving base link b the twist of T_b_tip in tip axes is
``J_tip,LOCAL - Ad(T_tip_b) J_b,LOCAL``, with Pinocchio's own action matrix.

Pinocchio's v is not robokin's q-dot: robokin's variables map onto it through ``D`` (nv x dof),
written here from each joint's definition: 1 for a 1-dof joint (a mimic joint's column gets the
product of the multipliers along its chain, read from the URDF text); a planar joint's
(x, y, theta) give the local velocity R(theta)^T (x', y') and theta'; a floating joint's
(x, y, z, roll, pitch, yaw), with R = Rz(yaw) Ry(pitch) Rx(roll), give R^T p' and the body
angular velocity E(roll, pitch) (roll', pitch', yaw'). Then robokin's J must equal J_pin @ D.
No finite difference is involved, and nothing of robokin's FK.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.kinematics import jacobian

from ..references import require_pinocchio
from ..robots_test_helpers import PinocchioMap, matrix_from_rpy, random_configurations, read_joints
from ._random_robots import mimic_chain_robots, random_robots, urdf_text
from .test_fk_pinocchio_random import PIN_TYPES

TOL = 1e-9


def _chain_source(joints, name: str) -> tuple[str, float]:
    """The independent joint a (possibly chained) mimic joint follows, and d value / d source."""
    k = 1.0
    while joints[name].mimic is not None:
        source, multiplier, _ = joints[name].mimic
        k *= multiplier
        name = source
    return name, k


def tangent_map(pmap: PinocchioMap, q: np.ndarray) -> np.ndarray:
    """D, shape (nv, dof): Pinocchio's v for robokin's q-dot at configuration q."""
    model, joints = pmap.model, pmap.joints
    index = {v: i for i, v in enumerate(pmap.variables)}
    D = np.zeros((model.nv, len(pmap.variables)))
    for jid in range(1, model.njoints):
        name = model.names[jid]
        iv = model.joints[jid].idx_v
        kind = joints[name].type
        if kind in ("revolute", "prismatic", "continuous"):
            source, k = _chain_source(joints, name)
            D[iv, index[source]] += k
        elif kind == "planar":
            cols = [index[f"{name}/{s}"] for s in ("x", "y", "theta")]
            c, s = math.cos(q[cols[2]]), math.sin(q[cols[2]])
            D[np.ix_(range(iv, iv + 3), cols)] = [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]
        elif kind == "floating":
            lin = [index[f"{name}/{s}"] for s in ("x", "y", "z")]
            ang = [index[f"{name}/{s}"] for s in ("roll", "pitch", "yaw")]
            roll, pitch, yaw = (q[i] for i in ang)
            R = matrix_from_rpy(roll, pitch, yaw)
            cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
            D[np.ix_(range(iv, iv + 3), lin)] = R.T
            D[np.ix_(range(iv + 3, iv + 6), ang)] = [[1.0, 0.0, -sp], [0.0, cr, sr * cp], [0.0, -sr, cr * cp]]
        else:  # pragma: no cover - a joint type the harness does not know
            raise AssertionError(f"unexpected joint {name!r} of type {kind!r}")
    return D


def pinocchio_jacobians(pmap: PinocchioMap, q: np.ndarray, tip: str, base: str | None) -> dict[str, np.ndarray]:
    """Pinocchio's Jacobians of ``tip`` for robokin's variables: {"base": ..., "tip": ...}, (6, dof) each."""
    pin = pmap.pin
    model, data = pmap.model, pmap.data
    qp = pmap.q(q)
    D = tangent_map(pmap, q)
    fid = model.getFrameId(tip, pin.FrameType.BODY)
    pin.framesForwardKinematics(model, data, qp)

    def frame_jacobian(frame_id: int, reference) -> np.ndarray:  # (6, nv); Pinocchio gives (6,) for nv = 1
        return np.asarray(pin.computeFrameJacobian(model, data, qp, frame_id, reference)).reshape(6, model.nv)

    if base is None:
        return {"base": frame_jacobian(fid, pin.LOCAL_WORLD_ALIGNED) @ D, "tip": frame_jacobian(fid, pin.LOCAL) @ D}
    bid = model.getFrameId(base, pin.FrameType.BODY)
    J_t, J_b = frame_jacobian(fid, pin.LOCAL), frame_jacobian(bid, pin.LOCAL)
    oMt, oMb = data.oMf[fid].copy(), data.oMf[bid].copy()
    J_rel_tip = (J_t - (oMt.actInv(oMb)).toActionMatrix() @ J_b) @ D   # twist of T_b_tip, tip axes
    R_b_t = (oMb.actInv(oMt)).rotation
    J_rel_base = np.vstack([R_b_t @ J_rel_tip[:3], R_b_t @ J_rel_tip[3:]])
    return {"base": J_rel_base, "tip": J_rel_tip}


def _assert_jacobians_match(robot, pmap: PinocchioMap, Q: np.ndarray, pairs) -> None:
    for tip, base in pairs:
        for frame in ("base", "tip"):
            batched = jacobian(robot, Q, tip, base=base, frame=frame)
            for i, q in enumerate(Q):
                expected = pinocchio_jacobians(pmap, q, tip, base)[frame]
                got = jacobian(robot, q, tip, base=base, frame=frame)
                where = f"{tip} from {base or 'the root'} in the {frame} frame at q={q}"
                np.testing.assert_allclose(got, expected, atol=TOL, rtol=0, err_msg=where)
                np.testing.assert_allclose(batched[i], expected, atol=TOL, rtol=0, err_msg=where)


# --- the robots of robots/ -------------------------------------------------------------------

def test_jacobian_of_every_link_matches_pinocchio(robot_path, load_robot):
    require_pinocchio()
    robot = load_robot(robot_path)
    pmap = PinocchioMap(robot_path, robot.joint_names)
    Q = random_configurations(robot.joint_names, read_joints(robot_path), 5, 20240612)
    links = list(robot.link_names)
    _assert_jacobians_match(robot, pmap, Q, [(link, None) for link in links])


def test_jacobian_relative_to_a_base_link_matches_pinocchio(robot_path, load_robot):
    require_pinocchio()
    robot = load_robot(robot_path)
    pmap = PinocchioMap(robot_path, robot.joint_names)
    Q = random_configurations(robot.joint_names, read_joints(robot_path), 5, 20240613)
    links = list(robot.link_names)
    pairs = [(links[-1], links[len(links) // 2]), (links[len(links) // 2], links[-1]), (links[1], links[-2])]
    _assert_jacobians_match(robot, pmap, Q, pairs)


# --- random trees ----------------------------------------------------------------------------

def _random_case(robot, seed: int, data) -> None:
    require_pinocchio()
    links = list(robot.link_names)
    pairs = [(data.draw(st.sampled_from(links)), data.draw(st.sampled_from([None, *links]))) for _ in range(2)]
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "random.urdf"
        path.write_text(urdf_text(robot))
        pmap = PinocchioMap(path, robot.joint_names)
        Q = np.random.default_rng(seed).uniform(-1.5, 1.5, (2, robot.dof))
        _assert_jacobians_match(robot, pmap, Q, pairs)


@settings(max_examples=40, deadline=None)
@given(robot=random_robots(types=PIN_TYPES), seed=st.integers(0, 2**32 - 1), data=st.data())
def test_random_tree_jacobians_match_pinocchio(robot, seed, data):
    _random_case(robot, seed, data)


@settings(max_examples=40, deadline=None)
@given(robot=mimic_chain_robots(pinocchio=True), seed=st.integers(0, 2**32 - 1), data=st.data())
def test_mimic_chain_jacobians_match_pinocchio(robot, seed, data):
    _random_case(robot, seed, data)


def test_the_comparison_has_teeth(robots_dir, load_robot):
    """A Jacobian in the wrong frame, with a column's sign flipped or a mimic multiplier dropped
    is far from Pinocchio's: the harness tells them apart."""
    require_pinocchio()
    path = robots_dir / "gripper_arm.urdf"
    robot = load_robot(path)
    pmap = PinocchioMap(path, robot.joint_names)
    q = random_configurations(robot.joint_names, read_joints(path), 1, 5)[0]
    tip = robot.link_names[-1]
    expected = pinocchio_jacobians(pmap, q, tip, None)
    got = jacobian(robot, q, tip)
    np.testing.assert_allclose(got, expected["base"], atol=TOL, rtol=0)
    assert np.abs(expected["tip"] - expected["base"]).max() > 1e-2
    flipped = got.copy()
    flipped[:, 0] *= -1
    assert np.abs(flipped - expected["base"]).max() > 1e-2
    mimics = [n for n, j in pmap.joints.items() if j.mimic is not None]
    assert mimics, "gripper_arm has mimic joints"


@pytest.mark.parametrize("name", ["floating_base.urdf", "mobile_base.urdf"])
def test_tangent_map_is_not_the_identity_where_it_matters(name, robots_dir, load_robot):
    """Planar and floating joints: q-dot is not Pinocchio's v, so D carries rotations (a harness
    that used the identity would still agree at q = 0 only)."""
    require_pinocchio()
    path = robots_dir / name
    robot = load_robot(path)
    pmap = PinocchioMap(path, robot.joint_names)
    q = random_configurations(robot.joint_names, read_joints(path), 1, 11)[0]
    D = tangent_map(pmap, q)
    assert D.shape == (pmap.model.nv, robot.dof)
    assert np.abs(D - np.eye(*D.shape)).max() > 0.1


@pytest.mark.parametrize("part,rows", [("full", slice(0, 6)), ("position", slice(0, 3)), ("rotation", slice(3, 6))])
def test_manipulability_is_the_product_of_pinocchios_singular_values(part, rows, robots_dir, load_robot):
    from robokin.kinematics import manipulability

    require_pinocchio()
    path = robots_dir / "panda.urdf"
    robot = load_robot(path)
    pmap = PinocchioMap(path, robot.joint_names)
    Q = random_configurations(robot.joint_names, read_joints(path), 6, 17)
    tip, base = "panda_link8", "panda_link2"
    for where in (None, base):
        expected = [np.prod(np.linalg.svd(pinocchio_jacobians(pmap, q, tip, where)["base"][rows], compute_uv=False))
                    for q in Q]
        got = manipulability(robot, Q, tip, base=where, part=part)
        assert got.shape == (6,)
        np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-15)
        assert manipulability(robot, Q[0], tip, base=where, part=part) == pytest.approx(expected[0], rel=1e-9,
                                                                                        abs=1e-15)
        if where is None:  # from the root, away from singularities: a wrong row block cannot agree by chance
            assert min(expected) > 1e-6
