"""Checking candidates: robokin's own FK, the joint limits, continuous joints near the seed.

Nothing a backend claims is believed. Each candidate configuration is put into the full robot
vector, its continuous joints are wrapped to within pi of the seed, it is dropped if any chain
variable (or a mimic joint that follows one) leaves its limits, and its errors are recomputed with
the tree FK of :mod:`robokin.kinematics` (``_frames`` of the tree kernels: its own code, not the
chain kernels the numeric backends iterate with), all in one pass of :mod:`._verify_kernel`
(compiled, or interpreted for one target: ``problem.kernels``). ``residuals`` and
``rotation_vectors`` are the same arithmetic in numpy, for callers outside the solve.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .problem import IKProblem

__all__ = ["rotation_vectors", "residuals", "wrap_near", "verify"]

#: slack on the limits for values a backend put exactly on a bound (then clamped onto it)
LIMIT_SLACK = 1e-10
#: candidates up to this many are checked on the calling thread (and interpreted, for one target);
#: a larger set in chunks of at least this many on the kernel threads
_SERIAL_UP_TO = 512


def rotation_vectors(R: np.ndarray) -> np.ndarray:
    """Rotation vectors (axis * angle, angle in [0, pi]) of rotation matrices, (..., 3, 3) -> (..., 3)."""
    R = np.asarray(R, dtype=float)
    v = 0.5 * np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    s = np.linalg.norm(v, axis=-1)
    c = np.clip(0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0), -1.0, 1.0)
    theta = np.arctan2(s, c)
    f = np.where(s < 1e-8, 1.0 + theta ** 2 / 6.0, theta / np.where(s < 1e-8, 1.0, s))
    out = f[..., None] * v
    near_pi = c <= -0.9
    if np.any(near_pi):
        Rn, cn, tn, vn = R[near_pi], c[near_pi], theta[near_pi], v[near_pi]
        B = 0.5 * (Rn + np.swapaxes(Rn, -1, -2)) - cn[:, None, None] * np.eye(3)
        k = np.argmax(np.diagonal(B, axis1=-2, axis2=-1), axis=-1)
        a = np.take_along_axis(B, k[:, None, None], axis=-1)[..., 0]
        a /= np.linalg.norm(a, axis=-1, keepdims=True)
        a *= np.where(np.sum(a * vn, axis=-1) < 0, -1.0, 1.0)[:, None]
        out[near_pi] = tn[:, None] * a
    return out


def residuals(T: np.ndarray, R_target: np.ndarray, p_target: np.ndarray, weights: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """Position and rotation error of T (M, 4, 4) against targets (M, 3, 3), (M, 3), over the axes of
    the target frame whose weight is positive: ||R_t^T (p - p_t)|| [m] and ||log(R_t^T R)|| [rad]."""
    Rt_T = np.swapaxes(R_target, -1, -2)
    dp = np.einsum("mij,mj->mi", Rt_T, T[:, :3, 3] - p_target)
    rv = rotation_vectors(Rt_T @ T[:, :3, :3])
    pos = np.sqrt(np.sum(np.where(weights[:3] > 0, dp * dp, 0.0), axis=-1))
    rot = np.sqrt(np.sum(np.where(weights[3:] > 0, rv * rv, 0.0), axis=-1))
    return pos, rot


def wrap_near(x: np.ndarray, reference: np.ndarray, continuous: np.ndarray) -> np.ndarray:
    """x with its continuous entries moved by multiples of 2 pi to within pi of ``reference``."""
    d = x - reference
    wrapped = reference + (d + np.pi) % (2 * np.pi) - np.pi
    return np.where(continuous, wrapped, x)


def verify(problem: IKProblem, x: np.ndarray, target_index: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Check candidates x (M, n) of targets ``target_index`` (M,).

    Returns (x wrapped and clamped (M, n), within limits (M,), position error (M,), rotation
    error (M,), within tolerances (M,)). Errors are computed for every candidate, in limits or not.
    One compiled pass (:mod:`._verify_kernel`): wrap, limits, the tree FK, the residuals.
    """
    from ..kinematics.fk import kernel_plan

    ch = problem.chain
    cr = problem.compiled
    tip, base = cr.link_index[problem.tip], cr.link_index[problem.base]
    _, needed = kernel_plan(cr, (tip, base) if base != 0 else (tip,))
    M = len(x)
    x_out = np.empty((M, ch.n))
    in_limits = np.empty(M, dtype=np.bool_)
    ok = np.empty(M, dtype=np.bool_)
    pos, rot = np.empty(M), np.empty(M)
    c = np.ascontiguousarray
    if M > _SERIAL_UP_TO:   # many candidates (every copy of every solution): worth the compiled code
        problem.kernels.escalate()
    problem.kernels.call_ranges(
        "robokin.ik._verify_kernel", "check_range", M, c(x, dtype=float), c(target_index, dtype=np.int64),
        c(problem.seed_chain), c(problem.seed),
        c(ch.variables, dtype=np.int64), c(ch.continuous, dtype=np.bool_), c(problem.lower), c(problem.upper),
        LIMIT_SLACK, *cr.arrays().kernel_args(), tip, base, needed, c(problem.R_target), c(problem.p_target),
        c(problem.weights), float(problem.tol_pos), float(problem.tol_rot), x_out, in_limits, pos, rot, ok,
        grain=_SERIAL_UP_TO)
    return x_out, in_limits, pos, rot, ok
