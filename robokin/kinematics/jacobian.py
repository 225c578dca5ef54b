"""Geometric Jacobians and manipulability, for one or N configurations.

The geometric Jacobian J of link ``tip`` maps joint velocities to the tip's twist,
``[v; w] = J @ qdot``, shape (6, dof): v is the velocity of the tip frame's origin, w the angular
velocity. For an elementary motion m with world axis a_m through point p_m:

    rotation:     J[:, m] = [a_m x (p_tip - p_m); a_m]
    translation:  J[:, m] = [a_m; 0]

and the column of a joint variable sums its motions' columns, each times the motion's multiplier
(a mimic joint adds its multiplier times its motion's column to its source's column).

Relative to a moving ``base`` link b (r = p_tip - p_b):

    v_rel = R_b^T (J_v,tip - J_v,b + [r]x J_w,b),   w_rel = R_b^T (J_w,tip - J_w,b)

``frame="tip"`` expresses the same twist in the tip frame (rotate both rows by R_base_tip^T).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .fk import _index, as_configuration, batch_rows

if TYPE_CHECKING:
    from ..model import Robot
    from .compiled import CompiledRobot

__all__ = ["jacobian", "manipulability"]


def _skew(r: np.ndarray) -> np.ndarray:
    """[r]x for r of shape (..., 3) -> (..., 3, 3)."""
    z = np.zeros(r.shape[:-1])
    x, y, w = r[..., 0], r[..., 1], r[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)


def _world_jacobian(cr: CompiledRobot, index: int, motion_rows: dict, p_tip: np.ndarray) -> np.ndarray:
    """World-frame J of link ``index`` (linear part at p_tip, shape (N, 3)), shape (N, 6, dof)."""
    n = p_tip.shape[0]
    chain = set(cr.ancestors(index))
    J = np.zeros((n, 6, cr.dof))
    for m, (axis, point) in motion_rows.items():
        motion = cr.motions[m]
        if motion.link not in chain:
            continue
        v, mult = motion.variable, motion.multiplier
        if motion.kind == "R":
            J[:, :3, v] += mult * np.cross(axis, p_tip - point)
            J[:, 3:, v] += mult * axis
        else:
            J[:, :3, v] += mult * axis
    return J


def jacobian(robot: Robot | CompiledRobot, q: Any, link: str, base: str | None = None,
             frame: str = "base") -> np.ndarray:
    """Geometric Jacobian of ``link`` relative to ``base``.

    Args:
        q: shape (dof,) or (N, dof) [rad, m].
        link: the tip link.
        base: the reference link (None: the root).
        frame: ``"base"`` (twist expressed in the base frame) or ``"tip"`` (in the tip frame).

    Returns:
        Shape (6, dof) or (N, 6, dof); rows are [vx, vy, vz, wx, wy, wz] with v [m/s] the
        velocity of the tip frame's origin and w [rad/s] the angular velocity.
    """
    cr = robot.compiled if hasattr(robot, "compiled") else robot  # type: ignore[union-attr]
    if frame not in ("base", "tip"):
        raise ValueError(f"frame must be 'base' or 'tip', not {frame!r}")
    q = as_configuration(cr, q)
    single = q.ndim == 1
    Q = q[None, :] if single else q
    tip = _index(cr, link)
    b = _index(cr, base) if base is not None else 0
    out, fn = batch_rows(cr, Q, (tip, b), motions=True)
    M_tip, M_b = (out[k].reshape(4, 4, -1).transpose(2, 0, 1) for k in (0, 1))
    R_tip, p_tip = M_tip[:, :3, :3], M_tip[:, :3, 3]
    R_b, p_b = M_b[:, :3, :3], M_b[:, :3, 3]
    motion_rows = {m: (out[2 + i, 0:3].T, out[2 + i, 3:6].T) for i, m in enumerate(fn.motion_indices)}
    J = _world_jacobian(cr, tip, motion_rows, p_tip)
    if b != 0:
        J_b = _world_jacobian(cr, b, motion_rows, p_b)
        r = p_tip - p_b
        J_v = J[:, :3] - J_b[:, :3] + _skew(r) @ J_b[:, 3:]
        J = np.concatenate([J_v, J[:, 3:] - J_b[:, 3:]], axis=1)
    R = R_tip if frame == "tip" else R_b
    Rt = np.swapaxes(R, -1, -2)
    J = np.concatenate([Rt @ J[:, :3], Rt @ J[:, 3:]], axis=1)
    return J[0] if single else J


def manipulability(robot: Robot | CompiledRobot, q: Any, link: str, base: str | None = None,
                   part: str = "full") -> float | np.ndarray:
    """Yoshikawa's manipulability: the product of the singular values of J.

    Equal to sqrt(det(J J^T)) when dof >= rows and sqrt(det(J^T J)) otherwise, |det J| when J is
    square (computed so, by LU); 0 at a singularity.
    ``part`` selects the rows: ``"full"`` (6), ``"position"`` (3) or ``"rotation"`` (3).

    Returns:
        A float for q (dof,), shape (N,) for q (N, dof).
    """
    J = jacobian(robot, q, link, base=base)
    rows = {"full": slice(0, 6), "position": slice(0, 3), "rotation": slice(3, 6)}[part]
    J = J[..., rows, :]
    if J.shape[-1] == J.shape[-2]:   # square: |det J| by LU, the same product, several times faster
        w = np.abs(np.linalg.det(J))
    else:
        w = np.prod(np.linalg.svd(J, compute_uv=False), axis=-1)
    return float(w) if np.ndim(w) == 0 else w
