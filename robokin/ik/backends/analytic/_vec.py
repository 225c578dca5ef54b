"""Small-vector algebra for the compiled closed forms: 3-vectors and 3x3 matrices as tuples.

Tuples live in registers, so the closed forms allocate nothing per target. A vector is
``(x, y, z)``; a matrix is a tuple of its three rows. ``rot(k, t)`` is the rotation by angle t
[rad] about the unit axis k (Rodrigues: ``cos t I + sin t [k]x + (1 - cos t) k k^T``).
"""

from __future__ import annotations

import math

from numba import njit

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(**_OPTS)
def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@njit(**_OPTS)
def scale(s, a):
    return (s * a[0], s * a[1], s * a[2])


@njit(**_OPTS)
def neg(a):
    return (-a[0], -a[1], -a[2])


@njit(**_OPTS)
def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(**_OPTS)
def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(**_OPTS)
def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


@njit(**_OPTS)
def perp(k, a):
    """The part of a perpendicular to the unit vector k."""
    return sub(a, scale(dot(k, a), k))


@njit(**_OPTS)
def rotate(k, c, s, v):
    """R(k, t) v with c = cos t, s = sin t (Rodrigues)."""
    kv = dot(k, v)
    kx = cross(k, v)
    f = (1.0 - c) * kv
    return (c * v[0] + s * kx[0] + f * k[0], c * v[1] + s * kx[1] + f * k[1], c * v[2] + s * kx[2] + f * k[2])


@njit(**_OPTS)
def rot(k, t):
    """The rotation matrix R(k, t) as a tuple of rows."""
    c, s = math.cos(t), math.sin(t)
    x, y, z = k[0], k[1], k[2]
    o = 1.0 - c
    return ((c + o * x * x, o * x * y - s * z, o * x * z + s * y),
            (o * x * y + s * z, c + o * y * y, o * y * z - s * x),
            (o * x * z - s * y, o * y * z + s * x, c + o * z * z))


@njit(**_OPTS)
def mv(M, v):
    """M v."""
    return (dot(M[0], v), dot(M[1], v), dot(M[2], v))


@njit(**_OPTS)
def mtv(M, v):
    """M^T v."""
    return (M[0][0] * v[0] + M[1][0] * v[1] + M[2][0] * v[2],
            M[0][1] * v[0] + M[1][1] * v[1] + M[2][1] * v[2],
            M[0][2] * v[0] + M[1][2] * v[1] + M[2][2] * v[2])


@njit(**_OPTS)
def transpose(M):
    return ((M[0][0], M[1][0], M[2][0]), (M[0][1], M[1][1], M[2][1]), (M[0][2], M[1][2], M[2][2]))


@njit(**_OPTS)
def mm(A, B):
    """A B."""
    Bt = transpose(B)
    return ((dot(A[0], Bt[0]), dot(A[0], Bt[1]), dot(A[0], Bt[2])),
            (dot(A[1], Bt[0]), dot(A[1], Bt[1]), dot(A[1], Bt[2])),
            (dot(A[2], Bt[0]), dot(A[2], Bt[1]), dot(A[2], Bt[2])))


@njit(**_OPTS)
def any_perpendicular(k):
    """A unit vector perpendicular to the unit vector k."""
    if abs(k[0]) < 0.9:
        u = cross(k, (1.0, 0.0, 0.0))
    else:
        u = cross(k, (0.0, 1.0, 0.0))
    return scale(1.0 / norm(u), u)


@njit(**_OPTS)
def row3(a, i):
    """Row i of a 2-D float array as a tuple."""
    return (a[i, 0], a[i, 1], a[i, 2])


@njit(**_OPTS)
def mat3(a):
    """The upper-left 3x3 of a 2-D float array as a tuple of rows."""
    return ((a[0, 0], a[0, 1], a[0, 2]), (a[1, 0], a[1, 1], a[1, 2]), (a[2, 0], a[2, 1], a[2, 2]))
