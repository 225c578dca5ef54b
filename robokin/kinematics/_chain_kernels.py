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

__all__ = ["chain_fk", "chain_jacobian", "pose_error", "rotation_log"]

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def _rotate_columns(R, code, ax, c, s, tmp):
    """R <- R @ Rot(axis, angle) in place, with c = cos(angle), s = sin(angle)."""
    if code < 6:
        if code >= 3:
            s = -s
            code -= 3
        i = (code + 1) % 3
        j = (code + 2) % 3
        # Rot about e_code: column i -> c e_i + s e_j, column j -> -s e_i + c e_j
        for r in range(3):
            a = R[r, i]
            b = R[r, j]
            R[r, i] = c * a + s * b
            R[r, j] = c * b - s * a
        return
    x, y, z = ax[0], ax[1], ax[2]
    omc = 1.0 - c
    # Rodrigues: c I + s [k]x + (1 - c) k k^T
    tmp[0, 0] = c + omc * x * x
    tmp[0, 1] = omc * x * y - s * z
    tmp[0, 2] = omc * x * z + s * y
    tmp[1, 0] = omc * x * y + s * z
    tmp[1, 1] = c + omc * y * y
    tmp[1, 2] = omc * y * z - s * x
    tmp[2, 0] = omc * x * z - s * y
    tmp[2, 1] = omc * y * z + s * x
    tmp[2, 2] = c + omc * z * z
    for r in range(3):
        a0, a1, a2 = R[r, 0], R[r, 1], R[r, 2]
        for k in range(3):
            R[r, k] = a0 * tmp[0, k] + a1 * tmp[1, k] + a2 * tmp[2, k]


@njit(**_OPTS)
def _apply_constant(R, p, C, kind):
    """(R, p) <- (R, p) @ C for a constant 3x4 C of kind 0 (identity), 1 (translation), 2 (general)."""
    if kind == 0:
        return
    t0, t1, t2 = C[0, 3], C[1, 3], C[2, 3]
    for r in range(3):
        p[r] += R[r, 0] * t0 + R[r, 1] * t1 + R[r, 2] * t2
    if kind == 2:
        for r in range(3):
            a0, a1, a2 = R[r, 0], R[r, 1], R[r, 2]
            for k in range(3):
                R[r, k] = a0 * C[0, k] + a1 * C[1, k] + a2 * C[2, k]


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
                c00, c01, c02 = pre[e, 0, 0], pre[e, 0, 1], pre[e, 0, 2]
                c10, c11, c12 = pre[e, 1, 0], pre[e, 1, 1], pre[e, 1, 2]
                c20, c21, c22 = pre[e, 2, 0], pre[e, 2, 1], pre[e, 2, 2]
                r00, r01, r02 = (r00 * c00 + r01 * c10 + r02 * c20, r00 * c01 + r01 * c11 + r02 * c21,
                                 r00 * c02 + r01 * c12 + r02 * c22)
                r10, r11, r12 = (r10 * c00 + r11 * c10 + r12 * c20, r10 * c01 + r11 * c11 + r12 * c21,
                                 r10 * c02 + r11 * c12 + r12 * c22)
                r20, r21, r22 = (r20 * c00 + r21 * c10 + r22 * c20, r20 * c01 + r21 * c11 + r22 * c21,
                                 r20 * c02 + r21 * c12 + r22 * c22)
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
        c = math.cos(value)
        s = math.sin(value)
        if code >= 3 and code < 6:
            s = -s
            code -= 3
        if code == 0:      # about x: columns 1, 2
            r01, r02 = c * r01 + s * r02, c * r02 - s * r01
            r11, r12 = c * r11 + s * r12, c * r12 - s * r11
            r21, r22 = c * r21 + s * r22, c * r22 - s * r21
        elif code == 1:    # about y: columns 2, 0
            r02, r00 = c * r02 + s * r00, c * r00 - s * r02
            r12, r10 = c * r12 + s * r10, c * r10 - s * r12
            r22, r20 = c * r22 + s * r20, c * r20 - s * r22
        elif code == 2:    # about z: columns 0, 1
            r00, r01 = c * r00 + s * r01, c * r01 - s * r00
            r10, r11 = c * r10 + s * r11, c * r11 - s * r10
            r20, r21 = c * r20 + s * r21, c * r21 - s * r20
        else:              # Rodrigues: c I + s [k]x + (1 - c) k k^T
            o = 1.0 - c
            b00, b01, b02 = c + o * ax * ax, o * ax * ay - s * az, o * ax * az + s * ay
            b10, b11, b12 = o * ax * ay + s * az, c + o * ay * ay, o * ay * az - s * ax
            b20, b21, b22 = o * ax * az - s * ay, o * ay * az + s * ax, c + o * az * az
            r00, r01, r02 = (r00 * b00 + r01 * b10 + r02 * b20, r00 * b01 + r01 * b11 + r02 * b21,
                             r00 * b02 + r01 * b12 + r02 * b22)
            r10, r11, r12 = (r10 * b00 + r11 * b10 + r12 * b20, r10 * b01 + r11 * b11 + r12 * b21,
                             r10 * b02 + r11 * b12 + r12 * b22)
            r20, r21, r22 = (r20 * b00 + r21 * b10 + r22 * b20, r20 * b01 + r21 * b11 + r22 * b21,
                             r20 * b02 + r21 * b12 + r22 * b22)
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
