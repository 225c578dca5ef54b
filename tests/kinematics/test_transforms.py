"""Frame conversions against scipy's rotations, the plane basis of planar joints in closed form.

rpy is URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll), which is scipy's
extrinsic "xyz". Quaternions are (x, y, z, w) with w >= 0.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from robokin.kinematics import invert_transform, quat_xyzw_from_matrix, rpy_from_matrix
from robokin.kinematics.compiled import plane_basis
from robokin.kinematics.transforms import matrix_from_xyz_rpy
from robokin.model import Joint, JointLimit, Link, Robot

seeds = st.integers(0, 2**32 - 1)


def _rotations(seed: int, n: int) -> np.ndarray:
    return Rotation.random(n, random_state=seed).as_matrix()


@settings(max_examples=50, deadline=None)
@given(seed=seeds)
def test_rpy_from_matrix_is_scipys_extrinsic_xyz(seed):
    R = _rotations(seed, 20)
    rpy = rpy_from_matrix(R)
    assert rpy.shape == (20, 3)
    assert np.all(np.abs(rpy[:, 1]) <= math.pi / 2)
    np.testing.assert_allclose(Rotation.from_euler("xyz", rpy).as_matrix(), R, atol=1e-12, rtol=0)
    np.testing.assert_allclose(rpy, Rotation.from_matrix(R).as_euler("xyz"), atol=1e-9, rtol=0)
    T = np.tile(np.eye(4), (20, 1, 1))
    T[:, :3, :3] = R
    np.testing.assert_array_equal(rpy_from_matrix(T), rpy)  # a 4x4 is read as its rotation


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2])
@pytest.mark.parametrize("roll,yaw", [(0.3, -1.1), (-2.0, 2.5), (0.0, 0.7)])
def test_rpy_at_gimbal_lock_puts_the_rotation_in_yaw(roll, pitch, yaw):
    R = Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix()
    r, p, y = rpy_from_matrix(R)
    assert r == 0.0 and p == pytest.approx(pitch, abs=1e-12)
    np.testing.assert_allclose(Rotation.from_euler("xyz", [r, p, y]).as_matrix(), R, atol=1e-12, rtol=0)


@pytest.mark.parametrize("offset", [1e-7, 1e-9, 1e-11])
def test_rpy_near_gimbal_lock_reproduces_the_rotation(offset):
    for sign in (1.0, -1.0):
        R = Rotation.from_euler("xyz", [0.4, sign * (math.pi / 2 - offset), -0.9]).as_matrix()
        rpy = rpy_from_matrix(R)
        np.testing.assert_allclose(Rotation.from_euler("xyz", rpy).as_matrix(), R, atol=1e-14, rtol=0)


@settings(max_examples=50, deadline=None)
@given(seed=seeds)
def test_quaternion_is_scipys_with_w_not_negative(seed):
    R = _rotations(seed, 20)
    q = quat_xyzw_from_matrix(R)
    expected = Rotation.from_matrix(R).as_quat()
    expected *= np.where(expected[:, 3:4] < 0, -1.0, 1.0)
    np.testing.assert_allclose(q, expected, atol=1e-12, rtol=0)
    assert np.all(q[:, 3] >= 0)


@pytest.mark.parametrize("axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, -1, 1)])
@pytest.mark.parametrize("angle", [math.pi, math.pi - 1e-3, 2.5, 0.1, 0.0])
def test_quaternion_in_every_branch(axis, angle):
    """Half turns and near half turns pick the branch of Shepperd's method by the largest diagonal."""
    rotvec = np.asarray(axis, dtype=float) / np.linalg.norm(axis) * angle
    R = Rotation.from_rotvec(rotvec).as_matrix()
    q = quat_xyzw_from_matrix(R)
    np.testing.assert_allclose(Rotation.from_quat(q).as_matrix(), R, atol=1e-12, rtol=0)
    assert q[3] >= 0 and np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15)


@settings(max_examples=30, deadline=None)
@given(seed=seeds)
def test_invert_transform_and_xyz_rpy(seed):
    rng = np.random.default_rng(seed)
    xyz, rpy = rng.uniform(-2, 2, 3), rng.uniform(-3, 3, 3)
    T = matrix_from_xyz_rpy(xyz, rpy)
    np.testing.assert_allclose(T[:3, :3], Rotation.from_euler("xyz", rpy).as_matrix(), atol=1e-14, rtol=0)
    np.testing.assert_array_equal(T[:3, 3], xyz)
    np.testing.assert_allclose(invert_transform(T) @ T, np.eye(4), atol=1e-14, rtol=0)
    stack = np.stack([T, np.linalg.inv(T)])
    np.testing.assert_allclose(invert_transform(stack), np.linalg.inv(stack), atol=1e-13, rtol=0)


# --- the plane of a planar joint -------------------------------------------------------------

@pytest.mark.parametrize("normal,e1,e2", [
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)),          # the usual floor: x and y
    ((0, 0, -1), (1, 0, 0), (0, -1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    ((1, 0, 0), (0, 1, 0), (0, 0, 1)),          # x along the normal: y projected instead
    ((0.8, 0.6, 0), (0.6, -0.8, 0), (0, 0, -1)),  # x is 37 deg from the normal: x projected
    ((0.95, 0, math.sqrt(1 - 0.95**2)), (0, 1, 0), (-math.sqrt(1 - 0.95**2), 0, 0.95)),  # 18 deg: y
])
def test_plane_basis_is_x_projected_unless_x_is_near_the_normal(normal, e1, e2):
    n = np.asarray(normal, dtype=float)
    b1, b2 = plane_basis(n)
    np.testing.assert_allclose(b1, e1, atol=1e-15)
    np.testing.assert_allclose(b2, e2, atol=1e-15)
    np.testing.assert_allclose(np.cross(b1, b2), n, atol=1e-15)


def test_planar_joint_moves_along_the_basis_then_turns_about_the_normal():
    """T = Trans(x e1 + y e2) Rot(n, theta), with (e1, e2) as above, for a slanted plane."""
    normal = np.array([0.8, 0.6, 0.0])
    robot = Robot(name="p", links=(Link(name="a"), Link(name="b")), joints=(
        Joint(name="floor", type="planar", parent="a", child="b", axis=tuple(normal),
              limit=JointLimit(effort=1.0, velocity=1.0)),))
    assert robot.joint_names == ("floor/x", "floor/y", "floor/theta")
    x, y, theta = 0.3, -0.7, 1.1
    T = robot.fk([x, y, theta], link="b")
    e1, e2 = np.array([0.6, -0.8, 0.0]), np.array([0.0, 0.0, -1.0])
    np.testing.assert_allclose(T[:3, 3], x * e1 + y * e2, atol=1e-15)
    np.testing.assert_allclose(T[:3, :3], Rotation.from_rotvec(normal * theta).as_matrix(), atol=1e-15)
