"""Small symmetric positive definite systems, solved in the kernels: Cholesky, in place.

The IK step (6 x 6 or n x n normal equations) and the closed forms' Newton polish solve systems of a
few unknowns per iteration. Written out here, their arithmetic is the same in the compiled and the
interpreted form of a kernel and on every machine (numpy's and numba's LAPACK calls go to different
builds), and numba compiles no LAPACK binding for them (15 s of a cold compile).
"""

from __future__ import annotations

import math

from numba import njit

__all__ = ["cholesky_solve"]


@njit(cache=True, nogil=True, error_model="numpy")
def cholesky_solve(H, m, rhs, out):
    """out <- H^-1 rhs for the symmetric H [m, m] (lower triangle given, overwritten by L); False
    if H is not positive definite."""
    for a in range(m):
        s = H[a, a]
        for k in range(a):
            s -= H[a, k] * H[a, k]
        if s <= 0.0:
            return False
        d = math.sqrt(s)
        H[a, a] = d
        for b in range(a + 1, m):
            s = H[b, a]
            for k in range(a):
                s -= H[b, k] * H[a, k]
            H[b, a] = s / d
    for a in range(m):  # L y = rhs
        s = rhs[a]
        for k in range(a):
            s -= H[a, k] * out[k]
        out[a] = s / H[a, a]
    for a in range(m - 1, -1, -1):  # L^T out = y
        s = out[a]
        for k in range(a + 1, m):
            s -= H[k, a] * out[k]
        out[a] = s / H[a, a]
    return True
