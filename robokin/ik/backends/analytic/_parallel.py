"""6R with three parallel axes (UR-type): axes 2, 3, 4 parallel (direction h), axes 5, 6 meet in P.

The standard closed form, written over lines so that any base, tool, offsets and signs fit:

- P's target is ``P_t = p_t + R_t R_zero^T (P_0 - p_zero)`` (rotations 5, 6 keep P in place); rotations
  2, 3, 4 keep h . x, so ``h . S_1^-1 P_t = h . P_0`` (sp4: t1, two shoulder solutions);
- with M = R_1^T R_t R_zero^T = R_234 R_5 R_6 and R_234 a rotation about h:
  ``h^T R_5 h_6 = h^T M h_6`` (sp4: t5, two wrist solutions), ``R_6 (M^T h) = R_5^T h`` (sp1: t6; free at
  the wrist singularity M^T h along h_6, where it takes the seed's value), and the sum
  phi = t2 + s3 t3 + s4 t4 from R_234 = M R_6^T R_5^T (s_k = +-1: axis k along +-h);
- point c_4 of axis 4 then has the target ``Q_4 = S_1^-1 P_t - R(h, phi)(P_0 - c_4)``, a planar 2R:
  ``|S_3(t3) c_4 - c_2| = |Q_4 - c_2|`` (sp3: t3, two elbow solutions) and sp1 for t2; t4 closes phi.

Up to 8 solutions. Branch code: bit 0 the shoulder's root, bit 1 the elbow's, bit 2 the wrist's.
"""

from __future__ import annotations

from numba import njit

from ._lines import meeting_point, screw_point
from ._subproblems import sp1, sp3, sp4
from ._vec import add, any_perpendicular, dot, mat3, mm, mtv, mv, norm, rot, row3, sub, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def solve(case, h, c, Tz, R, p, fb, scratch, sol, code, margin):
    """Every solution (t1..t6) of the chain h, c (6, 3), T_zero Tz (4, 4) for the target R (rows), p,
    into sol [8, 6], code [8] and margin [8] (see sp4); fb (6,) are the values free angles take. Returns the
    count."""
    Rz = mat3(Tz)
    pz = (Tz[0, 3], Tz[1, 3], Tz[2, 3])
    Rrel = mm(R, transpose(Rz))
    h1, h2, h3, h4, h5, h6 = row3(h, 0), row3(h, 1), row3(h, 2), row3(h, 3), row3(h, 4), row3(h, 5)
    c1, c2, c3, c4 = row3(c, 0), row3(c, 1), row3(c, 2), row3(c, 3)
    hp = h2
    s3 = 1.0 if dot(h3, hp) > 0 else -1.0
    s4 = 1.0 if dot(h4, hp) > 0 else -1.0
    P0 = meeting_point(h, c, 4, 5, -1)
    Pt = add(p, mv(Rrel, sub(P0, pz)))
    ma, mb, g1 = sp4(hp, h1, sub(Pt, c1), dot(hp, sub(P0, c1)), -fb[0])
    u = any_perpendicular(hp)
    n = 0
    for s in range(2):
        t1 = -(ma if s == 0 else mb)
        M = mm(transpose(rot(h1, t1)), Rrel)
        Q = screw_point(h, c, 0, -t1, Pt)
        ta, tb, g5 = sp4(hp, h5, h6, dot(hp, mv(M, h6)), fb[4])
        for w in range(2):
            t5 = ta if w == 0 else tb
            R5 = rot(h5, t5)
            t6 = sp1(h6, mtv(M, hp), mtv(R5, hp), fb[5])
            R56 = mm(R5, rot(h6, t6))
            phi = sp1(hp, u, mv(mm(M, transpose(R56)), u), fb[1] + s3 * fb[2] + s4 * fb[3])
            Q4 = sub(Q, mv(rot(hp, phi), sub(P0, c4)))
            ea, eb, g3 = sp3(h3, sub(c4, c3), sub(c2, c3), norm(sub(Q4, c2)), fb[2])
            for e in range(2):
                t3 = ea if e == 0 else eb
                v = screw_point(h, c, 2, t3, c4)
                t2 = sp1(h2, sub(v, c2), sub(Q4, c2), fb[1])
                t4 = s4 * (phi - t2 - s3 * t3)
                sol[n, 0], sol[n, 1], sol[n, 2], sol[n, 3], sol[n, 4], sol[n, 5] = t1, t2, t3, t4, t5, t6
                code[n] = s + 2 * e + 4 * w
                margin[n] = min(g1, g5, g3)
                n += 1
    return n
