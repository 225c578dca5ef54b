"""3R chains placing a point (legs: hip abduction, hip flexion, knee), compiled.

The tip's position does not depend on its orientation, so the tip point plays the wrist centre of
:mod:`._pieper`: its positioning arm (``_arm``) solves the four cases where two of the three axes meet or
are parallel (up to 4 solutions). A solution with a non-negative margin is exact as computed; a negative
margin (the target out of reach: the least-squares angles) is left for the caller's check, which drops it.
"""

from __future__ import annotations

from numba import njit

from ._pieper import _arm

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin):
    """Every (t1, t2, t3) of the chain h, c (3, 3) whose tip (T_zero Tz's origin at zero) reaches p, into sol,
    code and margin; R is unused (a position). Returns the number of solutions."""
    W0 = (Tz[0, 3], Tz[1, 3], Tz[2, 3])
    n = _arm(case, h, c, W0, p, fb, arm)
    for a in range(n):
        sol[a, 0], sol[a, 1], sol[a, 2] = arm[a, 0], arm[a, 1], arm[a, 2]
        code[a] = int(arm[a, 3])
        margin[a] = 1.0 if arm[a, 4] >= 0.0 else -1.0
    return n
