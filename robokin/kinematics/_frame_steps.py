"""The two steps every compiled FK walk takes, on a rotation held in nine scalars.

Kernels keep the running rotation in scalar locals (no array views in the hot loop: each costs
reference counting), so these helpers take and return the nine entries r00 ... r22, row-major.
``inline="always"`` makes numba paste them into the caller: no call, no tuple at run time.
"""

from __future__ import annotations

from numba import njit

__all__ = ["times_constant", "times_motion"]

_OPTS = dict(cache=True, nogil=True, error_model="numpy", inline="always")


@njit(**_OPTS)
def times_constant(r00, r01, r02, r10, r11, r12, r20, r21, r22, C):
    """R @ C[:3, :3] for a constant C (3, >= 3)."""
    c00, c01, c02 = C[0, 0], C[0, 1], C[0, 2]
    c10, c11, c12 = C[1, 0], C[1, 1], C[1, 2]
    c20, c21, c22 = C[2, 0], C[2, 1], C[2, 2]
    return (r00 * c00 + r01 * c10 + r02 * c20, r00 * c01 + r01 * c11 + r02 * c21, r00 * c02 + r01 * c12 + r02 * c22,
            r10 * c00 + r11 * c10 + r12 * c20, r10 * c01 + r11 * c11 + r12 * c21, r10 * c02 + r11 * c12 + r12 * c22,
            r20 * c00 + r21 * c10 + r22 * c20, r20 * c01 + r21 * c11 + r22 * c21, r20 * c02 + r21 * c12 + r22 * c22)


@njit(**_OPTS)
def times_motion(r00, r01, r02, r10, r11, r12, r20, r21, r22, code, c, s, ax, ay, az):
    """R @ Rot(axis, angle) with c = cos(angle), s = sin(angle). ``code`` 0, 1, 2: about +x, +y, +z;
    3, 4, 5: about -x, -y, -z; otherwise about the unit axis (ax, ay, az) (Rodrigues)."""
    if code >= 3 and code < 6:
        s = -s
        code -= 3
    if code == 0:      # about x: columns 1, 2
        return (r00, c * r01 + s * r02, c * r02 - s * r01,
                r10, c * r11 + s * r12, c * r12 - s * r11,
                r20, c * r21 + s * r22, c * r22 - s * r21)
    if code == 1:      # about y: columns 2, 0
        return (c * r00 - s * r02, r01, c * r02 + s * r00,
                c * r10 - s * r12, r11, c * r12 + s * r10,
                c * r20 - s * r22, r21, c * r22 + s * r20)
    if code == 2:      # about z: columns 0, 1
        return (c * r00 + s * r01, c * r01 - s * r00, r02,
                c * r10 + s * r11, c * r11 - s * r10, r12,
                c * r20 + s * r21, c * r21 - s * r20, r22)
    o = 1.0 - c        # Rodrigues: c I + s [k]x + (1 - c) k k^T
    b00, b01, b02 = c + o * ax * ax, o * ax * ay - s * az, o * ax * az + s * ay
    b10, b11, b12 = o * ax * ay + s * az, c + o * ay * ay, o * ay * az - s * ax
    b20, b21, b22 = o * ax * az - s * ay, o * ay * az + s * ax, c + o * az * az
    return (r00 * b00 + r01 * b10 + r02 * b20, r00 * b01 + r01 * b11 + r02 * b21, r00 * b02 + r01 * b12 + r02 * b22,
            r10 * b00 + r11 * b10 + r12 * b20, r10 * b01 + r11 * b11 + r12 * b21, r10 * b02 + r11 * b12 + r12 * b22,
            r20 * b00 + r21 * b10 + r22 * b20, r20 * b01 + r21 * b11 + r22 * b21, r20 * b02 + r21 * b12 + r22 * b22)
