"""Conversions between rotation matrices, URDF rpy and quaternions; batched where it matters."""

from __future__ import annotations

import numpy as np

from ..model.elements import matrix_from_quat_xyzw, matrix_from_rpy

__all__ = ["rpy_from_matrix", "quat_xyzw_from_matrix", "matrix_from_rpy", "matrix_from_quat_xyzw",
           "matrix_from_xyz_rpy", "invert_transform"]


def rpy_from_matrix(R: np.ndarray) -> np.ndarray:
    """URDF fixed-axis roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll), [rad].

    R shape (..., 3, 3) (a 4x4 is accepted); returns (..., 3). Pitch in [-pi/2, pi/2]; at the
    gimbal lock (|pitch| = pi/2) roll is set to 0 and yaw carries the rotation.

    Yaw comes from the first column; roll and pitch from Rz(yaw)^T R = Ry(pitch) Rx(roll), whose
    second row is (0, cos roll, -sin roll): entries of size ~1 even near the lock, where
    atan2(R21, R22) would divide two numbers of size cos(pitch) and lose their digits.
    """
    R = np.asarray(R, dtype=float)[..., :3, :3]
    lock = np.hypot(R[..., 0, 0], R[..., 1, 0]) < 1e-12
    yaw = np.where(lock, np.arctan2(-R[..., 0, 1], R[..., 1, 1]), np.arctan2(R[..., 1, 0], R[..., 0, 0]))
    cy, sy = np.cos(yaw), np.sin(yaw)
    pitch = np.arctan2(-R[..., 2, 0], cy * R[..., 0, 0] + sy * R[..., 1, 0])
    roll = np.where(lock, 0.0, np.arctan2(sy * R[..., 0, 2] - cy * R[..., 1, 2], cy * R[..., 1, 1] - sy * R[..., 0, 1]))
    return np.stack([roll, pitch, yaw], axis=-1)


def quat_xyzw_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (x, y, z, w) with w >= 0 of rotation R, shape (..., 3, 3) -> (..., 4).

    Shepperd's method: pick the largest of the four squared components to divide by.
    """
    R = np.asarray(R, dtype=float)[..., :3, :3]
    m00, m11, m22 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    sq = np.stack([1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22, 1 + m00 + m11 + m22], -1)
    k = np.argmax(sq, axis=-1)
    r = np.sqrt(np.maximum(np.take_along_axis(sq, k[..., None], -1)[..., 0], 0.0))
    s = 0.5 / np.where(r == 0, 1.0, r)
    d21, d02, d10 = R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]
    a01, a02, a12 = R[..., 0, 1] + R[..., 1, 0], R[..., 0, 2] + R[..., 2, 0], R[..., 1, 2] + R[..., 2, 1]
    cand = np.stack([
        np.stack([0.5 * r, a01 * s, a02 * s, d21 * s], -1),
        np.stack([a01 * s, 0.5 * r, a12 * s, d02 * s], -1),
        np.stack([a02 * s, a12 * s, 0.5 * r, d10 * s], -1),
        np.stack([d21 * s, d02 * s, d10 * s, 0.5 * r], -1),
    ], -2)
    q = np.take_along_axis(cand, k[..., None, None], -2)[..., 0, :]
    q = q * np.where(q[..., 3:4] < 0, -1.0, 1.0)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def matrix_from_xyz_rpy(xyz, rpy) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Homogeneous transform from a translation [m] and URDF rpy [rad], shape (4, 4)."""
    T = np.eye(4)
    T[:3, :3] = matrix_from_rpy(tuple(float(v) for v in rpy))  # type: ignore[arg-type]
    T[:3, 3] = np.asarray(xyz, dtype=float)
    return T


def invert_transform(T: np.ndarray) -> np.ndarray:
    """Inverse of rigid transform(s) T, shape (..., 4, 4): [R^T, -R^T p]."""
    T = np.asarray(T, dtype=float)
    out = np.zeros_like(T)
    Rt = np.swapaxes(T[..., :3, :3], -1, -2)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, T[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out
