"""Rigid transforms in plain Python floats, for the numbers robokin writes into files.

What ``dh2urdf``, ``urdf2dh`` and ``dh convert`` write must be the same text on every machine, so
that a regenerated file gives no diff in git. numpy's matrix products go through BLAS, and its
``arctan2``, ``cos`` and ``sin`` through SIMD kernels chosen at run time for the CPU: both change
the last bit of a result from one machine to the next (AVX-512 against AVX2, FMA or not). Python's
own float arithmetic is IEEE 754 double precision, one rounding per operation, in the order the
code is written, and ``math`` calls the C library once per value; so everything here is written
out as scalar formulas over tuples of floats, in a fixed order of summation. What is left is the C
library's own ``sin``, ``cos`` and ``atan2``: glibc promises them to within an ulp, not correctly
rounded, and picks an FMA variant on CPUs that have it, so another machine may differ in the last bit
of a value that went through them (tests/dh/test_robots_up_to_date.py allows 4 ulps, no more).

A transform is ``Mat``: four rows of four floats, the last row (0, 0, 0, 1). A vector is a tuple
of three floats. Angles are [rad], lengths [m].
"""

from __future__ import annotations

import math
from collections.abc import Sequence

__all__ = ["Mat", "Vec", "IDENTITY", "mat", "mul", "inverse_times", "is_identity", "rx_tx_rz_tz",
           "tx_rx", "rpy", "rpy_of_z_along", "wrap_pi", "add", "sub", "scale", "dot", "cross", "norm",
           "column", "translation", "frame"]

Vec = tuple[float, float, float]
Mat = tuple[tuple[float, float, float, float], ...]

IDENTITY: Mat = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0))


def mat(T: Sequence[Sequence[float]]) -> Mat:
    """A 4x4 array-like (a numpy array, nested lists) as a Mat of Python floats."""
    return tuple(tuple(float(T[i][j]) for j in range(4)) for i in range(4))  # type: ignore[return-value]


def mul(A: Mat, B: Mat) -> Mat:
    """A @ B of two rigid transforms; each entry summed left to right."""
    rows = []
    for i in range(3):
        a0, a1, a2, a3 = A[i]
        rows.append((a0 * B[0][0] + a1 * B[1][0] + a2 * B[2][0],
                     a0 * B[0][1] + a1 * B[1][1] + a2 * B[2][1],
                     a0 * B[0][2] + a1 * B[1][2] + a2 * B[2][2],
                     a0 * B[0][3] + a1 * B[1][3] + a2 * B[2][3] + a3))
    rows.append((0.0, 0.0, 0.0, 1.0))
    return tuple(rows)  # type: ignore[return-value]


def inverse_times(A: Mat, B: Mat) -> Mat:
    """A^-1 @ B for a rigid A: [R^T, -R^T p] @ B, without a linear solve."""
    Rt = tuple(tuple(A[j][i] for j in range(3)) for i in range(3))
    p = (A[0][3], A[1][3], A[2][3])
    t = tuple(-(Rt[i][0] * p[0] + Rt[i][1] * p[1] + Rt[i][2] * p[2]) for i in range(3))
    inv = tuple((*Rt[i], t[i]) for i in range(3)) + ((0.0, 0.0, 0.0, 1.0),)
    return mul(inv, B)  # type: ignore[arg-type]


def is_identity(T: Mat) -> bool:
    return all(T[i][j] == (1.0 if i == j else 0.0) for i in range(4) for j in range(4))


def rx_tx_rz_tz(alpha: float, a: float, theta: float, d: float) -> Mat:
    """Rx(alpha) Tx(a) Rz(theta) Tz(d): a modified (Craig) DH row at q = 0."""
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return ((ct, -st, 0.0, a),
            (st * ca, ct * ca, -sa, -sa * d),
            (st * sa, ct * sa, ca, ca * d),
            (0.0, 0.0, 0.0, 1.0))


def tx_rx(a: float, alpha: float) -> Mat:
    """Tx(a) Rx(alpha) (= Rx(alpha) Tx(a))."""
    c, s = math.cos(alpha), math.sin(alpha)
    return ((1.0, 0.0, 0.0, a), (0.0, c, -s, 0.0), (0.0, s, c, 0.0), (0.0, 0.0, 0.0, 1.0))


def wrap_pi(angle: float) -> float:
    """The angle in (-pi, pi], unchanged (to the bit) when it already lies there."""
    if -math.pi < angle <= math.pi:
        return angle
    out = math.remainder(angle, 2 * math.pi)
    return math.pi if out <= -math.pi else out


def rpy(T: Mat) -> Vec:
    """URDF roll, pitch, yaw of T's rotation: R = Rz(yaw) Ry(pitch) Rx(roll), [rad].

    The algorithm of :func:`robokin.kinematics.transforms.rpy_from_matrix` (yaw from the first
    column, roll and pitch from Rz(yaw)^T R; at the gimbal lock roll is 0), in scalars.
    """
    (r00, r01, r02, _), (r10, r11, r12, _), (r20, _, _, _) = T[0], T[1], T[2]
    if math.hypot(r00, r10) < 1e-12:
        yaw = math.atan2(-r01, r11)
        cy, sy = math.cos(yaw), math.sin(yaw)
        return 0.0, math.atan2(-r20, cy * r00 + sy * r10), yaw
    yaw = math.atan2(r10, r00)
    cy, sy = math.cos(yaw), math.sin(yaw)
    pitch = math.atan2(-r20, cy * r00 + sy * r10)
    roll = math.atan2(sy * r02 - cy * r12, cy * r11 - sy * r01)
    return roll, pitch, yaw


def rpy_of_z_along(p: Vec) -> Vec:
    """rpy of the rotation whose z axis points along p and whose x axis is horizontal.

    With u = p / |p| and h = |(u_x, u_y)|, x = (-u_y, u_x, 0) / h and y = u x x, so pitch is 0
    (away from the gimbal lock), roll = atan2(h, u_z) and yaw = atan2(u_x, -u_y); both atan2 are
    scale-free, so p need not be normalised. A vertical p (h below 1e-9 |p|) keeps x = (1, 0, 0).
    """
    h = math.hypot(p[0], p[1])
    if h <= 1e-9 * norm(p):
        return (0.0, 0.0, 0.0) if p[2] >= 0 else (math.pi, 0.0, 0.0)
    return math.atan2(h, p[2]), 0.0, math.atan2(p[0], -p[1])


def add(u: Vec, v: Vec) -> Vec:
    return u[0] + v[0], u[1] + v[1], u[2] + v[2]


def sub(u: Vec, v: Vec) -> Vec:
    return u[0] - v[0], u[1] - v[1], u[2] - v[2]


def scale(s: float, u: Vec) -> Vec:
    return s * u[0], s * u[1], s * u[2]


def dot(u: Vec, v: Vec) -> float:
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def cross(u: Vec, v: Vec) -> Vec:
    return u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]


def norm(u: Vec) -> float:
    """|u|, by ``math.hypot`` (exactly rounded in CPython, no overflow)."""
    return math.hypot(u[0], u[1], u[2])


def column(T: Mat, j: int) -> Vec:
    return T[0][j], T[1][j], T[2][j]


def translation(T: Mat) -> Vec:
    return column(T, 3)


def frame(origin: Vec, z: Vec, x: Vec) -> Mat:
    """The transform with columns x, z x x, z and the given origin."""
    y = cross(z, x)
    return ((x[0], y[0], z[0], origin[0]), (x[1], y[1], z[1], origin[1]), (x[2], y[2], z[2], origin[2]),
            (0.0, 0.0, 0.0, 1.0))
