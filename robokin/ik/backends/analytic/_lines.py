"""Compiled helpers over lines: the least-squares meeting point, screw motions of points."""

from __future__ import annotations

import math

from numba import njit

from ._vec import add, rotate, sub

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def meeting_point(h, c, a, b, d):
    """The point nearest (least squares) to the lines a, b (and d, unless d < 0) of h, c (m, 3)."""
    A00 = A01 = A02 = A11 = A12 = A22 = 0.0
    y0 = y1 = y2 = 0.0
    for k in (a, b, d):
        if k < 0:
            continue
        x, y, z = h[k, 0], h[k, 1], h[k, 2]
        P00, P01, P02, P11, P12, P22 = 1.0 - x * x, -x * y, -x * z, 1.0 - y * y, -y * z, 1.0 - z * z
        A00 += P00
        A01 += P01
        A02 += P02
        A11 += P11
        A12 += P12
        A22 += P22
        c0, c1, c2 = c[k, 0], c[k, 1], c[k, 2]
        y0 += P00 * c0 + P01 * c1 + P02 * c2
        y1 += P01 * c0 + P11 * c1 + P12 * c2
        y2 += P02 * c0 + P12 * c1 + P22 * c2
    # symmetric 3x3 solve by cofactors
    m00 = A11 * A22 - A12 * A12
    m01 = A02 * A12 - A01 * A22
    m02 = A01 * A12 - A02 * A11
    m11 = A00 * A22 - A02 * A02
    m12 = A01 * A02 - A00 * A12
    m22 = A00 * A11 - A01 * A01
    det = A00 * m00 + A01 * m01 + A02 * m02
    return ((m00 * y0 + m01 * y1 + m02 * y2) / det, (m01 * y0 + m11 * y1 + m12 * y2) / det,
            (m02 * y0 + m12 * y1 + m22 * y2) / det)


@njit(**_OPTS)
def screw_point(h, c, k, t, x):
    """The point x moved by the rotation t [rad] about line k: c_k + R(h_k, t)(x - c_k)."""
    hk = (h[k, 0], h[k, 1], h[k, 2])
    ck = (c[k, 0], c[k, 1], c[k, 2])
    return add(ck, rotate(hk, math.cos(t), math.sin(t), sub(x, ck)))


@njit(**_OPTS)
def along(h, k, x):
    """h_k . x."""
    return h[k, 0] * x[0] + h[k, 1] * x[1] + h[k, 2] * x[2]

