"""Compiled (numba) kernels over a :class:`robokin.kinematics.chain.Chain`: FK, Jacobian, pose error.

Scalar, allocation-free code over the chain's arrays: the same compiled machine code serves every
robot (``cache=True`` compiles it once per install, not per robot). Importing this module imports
numba, so only the commands that need compiled kernels import it.

Conventions (shapes in brackets):

- ``chain_fk(x, ...) -> R [3, 3], p [3]``: T_base_tip(x), recording each motion's world axis and
  the point it passes through (``axes_w``, ``points_w`` [E, 3]) for the Jacobian.
- ``chain_jacobian``: the geometric Jacobian [6, n] in the base frame, rows [v; w]:
  rotation ``[a x (p_tip - p_m); a]``, translation ``[a; 0]``, times the motion's multiplier,
  summed into its variable's column (mimic joints add to their source's column).
- ``pose_error``: e [6] = [R_t^T (p - p_t); log(R_t^T R)], the tip's deviation from the target
  expressed in the target frame, and the Jacobian rotated into the target frame (exact for the
  position rows, first order for the rotation rows).
"""

from __future__ import annotations

import math

from numba import njit

from ._frame_steps import times_constant, times_motion

__all__ = ["chain_fk", "chain_jacobian", "pose_error", "rotation_log"]

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def chain_fk(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, R, p, axes_w, points_w, tmp):
    """T_base_tip(x) into R [3, 3] and p [3]; each motion's world axis and point into axes_w,
    points_w [E, 3]. x [n] are the chain variables [rad, m]; tmp is unused scratch [3, 3].

    Scalar locals throughout: no array views in the loop (each would cost reference counting)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    p0, p1, p2 = 0.0, 0.0, 0.0
    E = kind.shape[0]
    for e in range(E + 1):
        k = pre_kind[e]
        if k != 0:
            t0, t1, t2 = pre[e, 0, 3], pre[e, 1, 3], pre[e, 2, 3]
            p0 += r00 * t0 + r01 * t1 + r02 * t2
            p1 += r10 * t0 + r11 * t1 + r12 * t2
            p2 += r20 * t0 + r21 * t1 + r22 * t2
            if k == 2:
                r00, r01, r02, r10, r11, r12, r20, r21, r22 = times_constant(
                    r00, r01, r02, r10, r11, r12, r20, r21, r22, pre[e])
        if e == E:
            break
        value = mult[e] * x[var[e]] + off[e]
        code = axis_code[e]
        ax, ay, az = axis[e, 0], axis[e, 1], axis[e, 2]
        a0 = r00 * ax + r01 * ay + r02 * az
        a1 = r10 * ax + r11 * ay + r12 * az
        a2 = r20 * ax + r21 * ay + r22 * az
        axes_w[e, 0], axes_w[e, 1], axes_w[e, 2] = a0, a1, a2
        points_w[e, 0], points_w[e, 1], points_w[e, 2] = p0, p1, p2
        if kind[e] != 0:
            p0 += a0 * value
            p1 += a1 * value
            p2 += a2 * value
            continue
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = times_motion(
            r00, r01, r02, r10, r11, r12, r20, r21, r22, code, math.cos(value), math.sin(value), ax, ay, az)
    R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2] = r00, r01, r02, r10, r11, r12
    R[2, 0], R[2, 1], R[2, 2] = r20, r21, r22
    p[0], p[1], p[2] = p0, p1, p2


@njit(**_OPTS)
def chain_jacobian(p, kind, var, mult, axes_w, points_w, J):
    """Geometric Jacobian [6, n] of the tip (origin p [3]) in the base frame, from chain_fk's
    axes_w and points_w."""
    J[:, :] = 0.0
    for e in range(kind.shape[0]):
        c = var[e]
        m = mult[e]
        a0, a1, a2 = axes_w[e, 0], axes_w[e, 1], axes_w[e, 2]
        if kind[e] == 0:
            d0 = p[0] - points_w[e, 0]
            d1 = p[1] - points_w[e, 1]
            d2 = p[2] - points_w[e, 2]
            J[0, c] += m * (a1 * d2 - a2 * d1)
            J[1, c] += m * (a2 * d0 - a0 * d2)
            J[2, c] += m * (a0 * d1 - a1 * d0)
            J[3, c] += m * a0
            J[4, c] += m * a1
            J[5, c] += m * a2
        else:
            J[0, c] += m * a0
            J[1, c] += m * a1
            J[2, c] += m * a2


@njit(**_OPTS)
def rotation_log(M, out):
    """out [3] <- the rotation vector (axis * angle, angle in [0, pi]) of rotation matrix M [3, 3]."""
    v0 = 0.5 * (M[2, 1] - M[1, 2])
    v1 = 0.5 * (M[0, 2] - M[2, 0])
    v2 = 0.5 * (M[1, 0] - M[0, 1])
    sin_t = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    cos_t = 0.5 * (M[0, 0] + M[1, 1] + M[2, 2] - 1.0)
    if cos_t > -0.9:
        theta = math.atan2(sin_t, cos_t)
        # theta / sin(theta), with its series near 0
        f = 1.0 + theta * theta / 6.0 if sin_t < 1e-8 else theta / sin_t
        out[0], out[1], out[2] = f * v0, f * v1, f * v2
        return
    # near pi the antisymmetric part is small: take the axis from the symmetric part,
    # (M + M^T) / 2 - cos(theta) I = (1 - cos(theta)) a a^T
    theta = math.atan2(sin_t, cos_t)
    omc = 1.0 - cos_t
    d0 = (M[0, 0] - cos_t) / omc
    d1 = (M[1, 1] - cos_t) / omc
    d2 = (M[2, 2] - cos_t) / omc
    if d0 >= d1 and d0 >= d2:
        a0 = math.sqrt(max(d0, 0.0))
        a1 = 0.5 * (M[0, 1] + M[1, 0]) / (omc * a0)
        a2 = 0.5 * (M[0, 2] + M[2, 0]) / (omc * a0)
    elif d1 >= d2:
        a1 = math.sqrt(max(d1, 0.0))
        a0 = 0.5 * (M[0, 1] + M[1, 0]) / (omc * a1)
        a2 = 0.5 * (M[1, 2] + M[2, 1]) / (omc * a1)
    else:
        a2 = math.sqrt(max(d2, 0.0))
        a0 = 0.5 * (M[0, 2] + M[2, 0]) / (omc * a2)
        a1 = 0.5 * (M[1, 2] + M[2, 1]) / (omc * a2)
    norm = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
    a0, a1, a2 = a0 / norm, a1 / norm, a2 / norm
    if a0 * v0 + a1 * v1 + a2 * v2 < 0.0:
        a0, a1, a2 = -a0, -a1, -a2
    out[0], out[1], out[2] = theta * a0, theta * a1, theta * a2


@njit(**_OPTS)
def pose_error(R, p, Rt, pt, J, err, Je, tmp):
    """err [6] <- [Rt^T (p - pt); log(Rt^T R)] and Je [6, n] <- blockdiag(Rt^T, Rt^T) J.

    R [3, 3], p [3]: the tip; Rt, pt: the target; J [6, n]: the base-frame Jacobian; tmp [3, 3].
    """
    d0, d1, d2 = p[0] - pt[0], p[1] - pt[1], p[2] - pt[2]
    for r in range(3):
        err[r] = Rt[0, r] * d0 + Rt[1, r] * d1 + Rt[2, r] * d2
        for k in range(3):
            tmp[r, k] = Rt[0, r] * R[0, k] + Rt[1, r] * R[1, k] + Rt[2, r] * R[2, k]
    w = err[3:]
    rotation_log(tmp, w)
    n = J.shape[1]
    for c in range(n):
        j0, j1, j2, j3, j4, j5 = J[0, c], J[1, c], J[2, c], J[3, c], J[4, c], J[5, c]
        for r in range(3):
            Je[r, c] = Rt[0, r] * j0 + Rt[1, r] * j1 + Rt[2, r] * j2
            Je[3 + r, c] = Rt[0, r] * j3 + Rt[1, r] * j4 + Rt[2, r] * j5
