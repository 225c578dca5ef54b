"""6R with a spherical wrist (Pieper): axes 4, 5, 6 meet in the wrist centre W.

The wrist's rotations leave W in place, so W's target follows from the target pose alone:
``W_t = p_t + R_t R_zero^T (W_0 - p_zero)``. The first three joints place W (up to 4 arm solutions,
depending on which pair of positioning axes meets or is parallel), then the wrist turns the tool
(2 solutions): up to 8.

Arm cases (axes numbered 1..6 here, the canonical chain; ``c_k`` is a point on axis k):

1. axes 1, 2 meet in O (PUMA 560): rotations 1, 2 keep |W - O|, so ``|S_3(t3) W_0 - O| = |W_t - O|``
   (sp3, the elbow's law of cosines), then ``R_1 R_2 (S_3 W_0 - O) = W_t - O`` (sp2, the shoulder).
2. axes 2, 3 meet in O: ``|S_1^-1 W_t - O| = |W_0 - O|`` (sp3 for t1), then sp2 for t2, t3.
3. axes 2, 3 parallel (direction h): rotations 2, 3 keep h . W, so ``h . (S_1^-1 W_t) = h . W_0`` (sp4
   for t1), then a planar 2R: sp3 for t3 and sp1 for t2.
4. axes 1, 2 parallel: ``h . (S_3 W_0) = h . W_t`` (sp4 for t3), then the planar 2R: sp3, sp1.

The wrist: with R_w = (R_1 R_2 R_3)^T R_t R_zero^T = R_4 R_5 R_6, ``h_4^T R_5 h_6 = h_4^T R_w h_6`` (sp4 for
t5, the flip), ``R_4 (R_5 h_6) = R_w h_6`` (sp1 for t4) and t6 from the whole rotation (sp1 on a vector
across axis 6). At the wrist singularity (R_5 h_6 along h_4) t4 is free and takes the seed's value; t6
absorbs the rest. Branch code: bit 0 the first arm subproblem's root (0: its ``+`` root), bit 1 the
second's, bit 2 the wrist's.
"""

from __future__ import annotations

import math

from numba import njit

from ._lines import meeting_point, screw_point
from ._subproblems import sp1, sp2, sp3, sp4
from ._vec import add, any_perpendicular, dot, mat3, mm, mtv, mv, norm, rot, rotate, row3, sub, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")


@njit(**_OPTS)
def _arm(case, h, c, W0, Wt, fb, arm):
    """The (up to 4) arm solutions (t1, t2, t3, code, margin) into arm [4, 5]; returns how many."""
    n = 0
    h0, h1, h2 = row3(h, 0), row3(h, 1), row3(h, 2)
    c0, c1, c2 = row3(c, 0), row3(c, 1), row3(c, 2)
    if case == 1:
        O = meeting_point(h, c, 0, 1, -1)
        ta, tb, g1 = sp3(h2, sub(W0, c2), sub(O, c2), norm(sub(Wt, O)), fb[2])
        for e in range(2):
            t3 = ta if e == 0 else tb
            v = sub(screw_point(h, c, 2, t3, W0), O)
            m1a, t2a, m1b, t2b, g2 = sp2(h0, sub(Wt, O), h1, v, -fb[0], fb[1])
            g = min(g1, g2)
            arm[n, 0], arm[n, 1], arm[n, 2], arm[n, 3], arm[n, 4] = -m1a, t2a, t3, 2 * e, g
            arm[n + 1, 0], arm[n + 1, 1], arm[n + 1, 2], arm[n + 1, 3], arm[n + 1, 4] = -m1b, t2b, t3, 2 * e + 1, g
            n += 2
    elif case == 2:
        O = meeting_point(h, c, 1, 2, -1)
        ma, mb, g1 = sp3(h0, sub(Wt, c0), sub(O, c0), norm(sub(W0, O)), -fb[0])
        for s in range(2):
            t1 = -(ma if s == 0 else mb)
            u = screw_point(h, c, 0, -t1, Wt)
            m2a, t3a, m2b, t3b, g2 = sp2(h1, sub(u, O), h2, sub(W0, O), -fb[1], fb[2])
            g = min(g1, g2)
            arm[n, 0], arm[n, 1], arm[n, 2], arm[n, 3], arm[n, 4] = t1, -m2a, t3a, s, g
            arm[n + 1, 0], arm[n + 1, 1], arm[n + 1, 2], arm[n + 1, 3], arm[n + 1, 4] = t1, -m2b, t3b, s + 2, g
            n += 2
    elif case == 3:
        ma, mb, g1 = sp4(h1, h0, sub(Wt, c0), dot(h1, sub(W0, c0)), -fb[0])
        for s in range(2):
            t1 = -(ma if s == 0 else mb)
            u = screw_point(h, c, 0, -t1, Wt)
            ta, tb, g2 = sp3(h2, sub(W0, c2), sub(c1, c2), norm(sub(u, c1)), fb[2])
            for e in range(2):
                t3 = ta if e == 0 else tb
                v = screw_point(h, c, 2, t3, W0)
                t2 = sp1(h1, sub(v, c1), sub(u, c1), fb[1])
                arm[n, 0], arm[n, 1], arm[n, 2], arm[n, 3], arm[n, 4] = t1, t2, t3, s + 2 * e, min(g1, g2)
                n += 1
    else:
        ta, tb, g1 = sp4(h0, h2, sub(W0, c2), dot(h0, sub(Wt, c2)), fb[2])
        for s in range(2):
            t3 = ta if s == 0 else tb
            v = screw_point(h, c, 2, t3, W0)
            t2a, t2b, g2 = sp3(h1, sub(v, c1), sub(c0, c1), norm(sub(Wt, c0)), fb[1])
            for e in range(2):
                t2 = t2a if e == 0 else t2b
                w = screw_point(h, c, 1, t2, v)
                t1 = sp1(h0, sub(w, c0), sub(Wt, c0), fb[0])
                arm[n, 0], arm[n, 1], arm[n, 2], arm[n, 3], arm[n, 4] = t1, t2, t3, s + 2 * e, min(g1, g2)
                n += 1
    return n


@njit(**_OPTS)
def solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin):
    """Every solution (t1..t6) of the spherical-wrist chain h, c (6, 3), T_zero Tz (4, 4) for the target
    R (rows), p, into sol [8, 6], code [8] and margin [8] (the smallest of its subproblems'); fb (6,) are the
    values free angles take; arm is a [4, 5] scratch array. Returns the number of solutions."""
    Rz = mat3(Tz)
    pz = (Tz[0, 3], Tz[1, 3], Tz[2, 3])
    Rrel = mm(R, transpose(Rz))
    W0 = meeting_point(h, c, 3, 4, 5)
    Wt = add(p, mv(Rrel, sub(W0, pz)))
    na = _arm(case, h, c, W0, Wt, fb, arm)
    h0, h1, h2, h3, h4, h5 = row3(h, 0), row3(h, 1), row3(h, 2), row3(h, 3), row3(h, 4), row3(h, 5)
    u6 = any_perpendicular(h5)
    n = 0
    for a in range(na):
        t1, t2, t3 = arm[a, 0], arm[a, 1], arm[a, 2]
        R03 = mm(mm(rot(h0, t1), rot(h1, t2)), rot(h2, t3))
        Rw = mm(transpose(R03), Rrel)
        Rw_h6 = mv(Rw, h5)
        ta, tb, gw = sp4(h3, h4, h5, dot(h3, Rw_h6), fb[4])
        for w in range(2):
            t5 = ta if w == 0 else tb
            t4 = sp1(h3, rotate(h4, math.cos(t5), math.sin(t5), h5), Rw_h6, fb[3])
            R45 = mm(rot(h3, t4), rot(h4, t5))
            t6 = sp1(h5, u6, mtv(R45, mv(Rw, u6)), fb[5])
            sol[n, 0], sol[n, 1], sol[n, 2], sol[n, 3], sol[n, 4], sol[n, 5] = t1, t2, t3, t4, t5, t6
            code[n] = int(arm[a, 3]) + 4 * w
            margin[n] = min(arm[a, 4], gw)
            n += 1
    return n
