"""Newton steps on the exact lines, for candidates the closed form left slightly off the target.

At a double root (the workspace boundary, a wrist or shoulder singularity) an angle from
``acos(ratio)`` with ratio within rounding of +-1 is off by up to sqrt(eps) ~ 1e-8 rad; where the
geometry was idealised within the detection tolerance (axes parallel to 1e-6, say) the closed form is
off by about as much. A few damped Gauss-Newton steps on the unidealised chain (the lines
themselves, not the family's assumptions) bring such a candidate to rounding level; the family's
branch is kept. Compiled, allocation-free except for a (6, E) scratch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ....kinematics._cholesky import cholesky_solve
from ._vec import add, cross, mm, mv, rot, row3, sub, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

#: a candidate further off than this [m or rad] is not a near-miss of the closed form: left alone
NEAR = 1e-3
#: errors below this [m, rad] are rounding: no step
EXACT = 1e-13
STEPS = 4


@njit(**_OPTS)
def _pose(h, c, Tz, v, H, C):
    """The tip's (R, p) at motion values v; each line's current direction and point into H, C (E, 3)."""
    R = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    p = (0.0, 0.0, 0.0)
    for e in range(h.shape[0]):
        he, ce = mv(R, row3(h, e)), add(mv(R, row3(c, e)), p)
        H[e, 0], H[e, 1], H[e, 2] = he
        C[e, 0], C[e, 1], C[e, 2] = ce
        Re = rot(row3(h, e), v[e])
        p = add(p, mv(R, sub(row3(c, e), mv(Re, row3(c, e)))))
        R = mm(R, Re)
    Rz = ((Tz[0, 0], Tz[0, 1], Tz[0, 2]), (Tz[1, 0], Tz[1, 1], Tz[1, 2]), (Tz[2, 0], Tz[2, 1], Tz[2, 2]))
    return mm(R, Rz), add(p, mv(R, (Tz[0, 3], Tz[1, 3], Tz[2, 3])))


@njit(**_OPTS)
def _log(D):
    """Rotation vector of D (tuple rows), angle < pi (a near-miss is never near pi)."""
    sx, sy, sz = 0.5 * (D[2][1] - D[1][2]), 0.5 * (D[0][2] - D[2][0]), 0.5 * (D[1][0] - D[0][1])
    s = math.sqrt(sx * sx + sy * sy + sz * sz)
    t = math.atan2(s, 0.5 * (D[0][0] + D[1][1] + D[2][2] - 1.0))
    f = 1.0 + t * t / 6.0 if s < 1e-8 else t / s
    return (f * sx, f * sy, f * sz)


@njit(**_OPTS)
def polish(h, c, Tz, v, fixed, Rt, pt, H, C, A, b):
    """Move v (E,) [rad] (all but motion ``fixed``, -1: none) to the target (Rt rows, pt) by damped Newton
    steps; H, C (E, 3), A (E, E), b (E,) are scratch. Returns (position error [m], rotation error [rad])."""
    E = h.shape[0]
    ep, er = 1.0, 1.0
    dv = np.empty(E)
    for it in range(STEPS + 1):
        R, p = _pose(h, c, Tz, v, H, C)
        dp = sub(p, pt)
        w = _log(mm(R, transpose(Rt)))
        ep = math.sqrt(dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2])
        er = math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
        if it == STEPS or (ep <= EXACT and er <= EXACT) or ep > NEAR or er > NEAR:
            break
        # normal equations of J dv = -[dp; w], J's column e = [h_e x (p - c_e); h_e]
        for i in range(E):
            for j in range(E):
                A[i, j] = 0.0
            b[i] = 0.0
        for i in range(E):
            if i == fixed:
                A[i, i] = 1.0
                continue
            hi = row3(H, i)
            ji = cross(hi, sub(p, row3(C, i)))
            b[i] = -(ji[0] * dp[0] + ji[1] * dp[1] + ji[2] * dp[2] + hi[0] * w[0] + hi[1] * w[1] + hi[2] * w[2])
            for j in range(i, E):
                if j == fixed:
                    continue
                hj = row3(H, j)
                jj = cross(hj, sub(p, row3(C, j)))
                a = ji[0] * jj[0] + ji[1] * jj[1] + ji[2] * jj[2] + hi[0] * hj[0] + hi[1] * hj[1] + hi[2] * hj[2]
                A[i, j] = a
                A[j, i] = a
        trace = 0.0
        for i in range(E):
            trace += A[i, i]
        for i in range(E):
            A[i, i] += 1e-12 * trace + 1e-300
        if not cholesky_solve(A, E, b, dv):   # A is J^T J damped: positive definite
            break
        for i in range(E):
            if i != fixed:
                v[i] += dv[i]
    return ep, er
