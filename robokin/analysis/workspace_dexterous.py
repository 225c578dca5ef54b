"""The reachability map: for each reachable voxel, the share of a fixed set of orientations the tip
reaches at the voxel's centre (Zacharias, Borst and Hirzinger, IROS 2007), by batch IK.

The orientation set depends on which orientations the arm can take at all (the largest rank of
the rotation rows of its Jacobian, from the pilot sample):

- rank 3: K orientations spread uniformly over SO(3) by a super-Fibonacci spiral (Alexa, CVPR
  2022): quaternion i of K, with s = i + 1/2, r = sqrt(s/K), R = sqrt(1 - s/K),
  a = 2 pi s / sqrt(2), b = 2 pi s / psi (psi^4 = psi + 4), is (r sin a, r cos a, R sin b, R cos b);
- rank 1 (a planar arm, a SCARA): the orientations are rotations about one fixed axis n, so the
  set is K headings 2 pi k / K about n, applied to the tip's orientation at the pilot sample;
- rank 0: the orientation never changes; the set is that one orientation.
- rank 2: no open set of orientations is reachable; the SO(3) set is used, and no voxel reaches
  all of it, which is the answer (the dexterous workspace is empty).

A voxel is *dexterous* when every orientation of the set is reached there.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError

if TYPE_CHECKING:
    from ..model import Robot
    from .workspace_sampling import Pilot

__all__ = ["super_fibonacci_quaternions", "orientation_set", "ik_successes", "default_ik", "RobokinIK", "IKFunction"]

#: psi with psi**4 = psi + 4 (Alexa 2022)
_PSI = 1.533751168755204288118041

#: ``ik(robot, T_targets (N, 4, 4), tip, base) -> success (N,) bool``
IKFunction = Callable[[Any, np.ndarray, str, "str | None"], np.ndarray]


def super_fibonacci_quaternions(count: int) -> np.ndarray:
    """``count`` unit quaternions (x, y, z, w) spread uniformly over SO(3), shape (count, 4)."""
    s = np.arange(count) + 0.5
    r = np.sqrt(s / count)
    R = np.sqrt(1.0 - s / count)
    a = 2.0 * math.pi * s / math.sqrt(2.0)
    b = 2.0 * math.pi * s / _PSI
    return np.stack([r * np.sin(a), r * np.cos(a), R * np.sin(b), R * np.cos(b)], axis=-1)


def _matrices_from_quaternions(q: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(q).as_matrix()


def _rotations_about(axis: Sequence[float], angles: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    n = np.asarray(axis, dtype=float)
    return Rotation.from_rotvec(angles[:, None] * (n / np.linalg.norm(n))).as_matrix()


def orientation_set(pilot: Pilot, count: int) -> np.ndarray:
    """The orientations each voxel is tested with, R_base_tip, shape (K, 3, 3) (see the module
    docstring; K = ``count``, or 1 when the orientation cannot change)."""
    if count < 1:
        raise RobokinError(f"--orientations must be at least 1, not {count}")
    if pilot.rotation_rank == 0:
        return pilot.R_base_tip[None].copy()
    if pilot.rotation_rank == 1 and pilot.rotation_axis is not None:
        angles = 2.0 * math.pi * np.arange(count) / count
        return _rotations_about(pilot.rotation_axis, angles) @ pilot.R_base_tip
    return _matrices_from_quaternions(super_fibonacci_quaternions(count))


class RobokinIK:
    """Batch IK by ``robokin.ik``: the verified success flags of its result (picklable, so it
    travels to Dask workers).

    Args:
        solver: the backend (``"auto"``).
        max_attempts: attempts per target (the seed, then seeded random restarts). The map asks
            many targets that are out of reach, and each of those spends every attempt, so the
            default is well below ``robokin.ik``'s; a reachable target missed for want of attempts
            lowers its voxel's share (the map is a lower bound).
    """

    def __init__(self, solver: str = "auto", max_attempts: int = 50) -> None:
        self.solver = solver
        self.max_attempts = max_attempts

    def __call__(self, robot: Robot, T_targets: np.ndarray, tip: str, base: str | None) -> np.ndarray:
        import robokin

        result = robokin.ik(robot, T_targets, tip=tip, base=base, solver=self.solver,
                            max_attempts=self.max_attempts)
        return np.asarray(result.success, dtype=bool).reshape(len(T_targets))


def default_ik(solver: str = "auto", max_attempts: int = 50) -> IKFunction:
    """Batch IK by ``robokin.ik`` with this solver and budget."""
    if max_attempts < 1:
        raise RobokinError(f"--ik-attempts must be at least 1, not {max_attempts}")
    return RobokinIK(solver, max_attempts)


def ik_successes(robot: Robot, tip: str, base: str | None, ik: IKFunction,
                 orientations: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """How many of the orientations the tip reaches at each centre: a task of the map.

    Args:
        centres: voxel centres [m], shape (M, 3), in the base frame.
        orientations: shape (K, 3, 3).

    Returns:
        Shape (M,) int64, each in [0, K].
    """
    M, K = len(centres), len(orientations)
    T = np.zeros((M, K, 4, 4))
    T[:, :, :3, :3] = orientations[None]
    T[:, :, :3, 3] = centres[:, None, :]
    T[:, :, 3, 3] = 1.0
    ok = np.asarray(ik(robot, T.reshape(M * K, 4, 4), tip, base), dtype=bool).reshape(M, K)
    return ok.sum(axis=1).astype(np.int64)
