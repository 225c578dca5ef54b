"""Planar 2R and 3R arms: parallel axes (direction h), the lecture's geometric solution.

- 3R: the angle in the plane phi = t1 + s2 t2 + s3 t3 (s_k = +-1: axis k along +-h) comes from the
  target's rotation (sp1 on a vector across h); point c_3 of axis 3 then has the target
  ``P_3 = p_t + R_t R_zero^T (c_3 - p_zero)``; the law of cosines
  ``|S_2(t2) c_3 - c_1| = |P_3 - c_1|`` (sp3) gives both elbows, sp1 gives t1, and t3 closes phi.
- 2R: the tip's position alone, ``|S_2(t2) p_zero - c_1| = |p_t - c_1|`` (sp3) and sp1: both elbows. A
  pose target's angle is then checked by the caller's FK (2 joints cannot match any angle).

Branch code: bit 1 the elbow's root (0: the ``+`` root of the law of cosines).
"""

from __future__ import annotations

from numba import njit

from ._lines import screw_point
from ._subproblems import sp1, sp3
from ._vec import add, any_perpendicular, dot, mat3, mm, mv, norm, row3, sub, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def solve(three, h, c, Tz, R, p, fb, scratch, sol, code, margin):
    """Both solutions of the planar chain h, c (2 or 3, 3), T_zero Tz (4, 4), for the target R (rows), p,
    into sol [2, m], code [2] and margin [2] (see sp4); fb are the values free angles take. Returns the
    count (2)."""
    Rz = mat3(Tz)
    pz = (Tz[0, 3], Tz[1, 3], Tz[2, 3])
    h1, h2 = row3(h, 0), row3(h, 1)
    c1, c2 = row3(c, 0), row3(c, 1)
    phi = 0.0
    s2 = 1.0 if dot(h2, h1) > 0 else -1.0
    s3 = 1.0
    if three:
        Rrel = mm(R, transpose(Rz))
        u = any_perpendicular(h1)
        h3 = row3(h, 2)
        s3 = 1.0 if dot(h3, h1) > 0 else -1.0
        phi = sp1(h1, u, mv(Rrel, u), fb[0] + s2 * fb[1] + s3 * fb[2])
        point0 = row3(c, 2)
        target = add(p, mv(Rrel, sub(point0, pz)))
    else:
        point0 = pz
        target = p
    ta, tb, g = sp3(h2, sub(point0, c2), sub(c1, c2), norm(sub(target, c1)), fb[1])
    for e in range(2):
        t2 = ta if e == 0 else tb
        v = screw_point(h, c, 1, t2, point0)
        t1 = sp1(h1, sub(v, c1), sub(target, c1), fb[0])
        sol[e, 0], sol[e, 1] = t1, t2
        if three:
            sol[e, 2] = s3 * (phi - t1 - s2 * t2)
        code[e] = 2 * e
        margin[e] = g
    return 2
