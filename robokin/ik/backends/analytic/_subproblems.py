"""The geometric subproblems the closed forms are assembled from (compiled).

Each solves for joint angles of rotations about unit axes through the origin (a caller subtracts
a point on the axis first). Every one returns an answer, never NaN: where the equations have no
exact solution the least-squares one is returned, and where the angle is free (a vector on the
axis: a singularity) the caller's ``free`` value is taken, the documented choice being the seed's
value of that joint. The two-root subproblems also return a *margin*: how far the equation is from
having a double root (negative: no exact root). A caller checks the pose of a solution whose
margins are small, where acos near +-1 loses precision, and drops one whose margin is negative.

- ``sp1(k, p1, p2, free)``: t with R(k, t) p1 = p2 (the components across k are matched).
- ``sp4(h, k, p, d, free)``: both t with h^T R(k, t) p = d: ``a cos t + b sin t = c`` solved as
  ``t = atan2(b, a) +- acos(c / sqrt(a^2 + b^2))`` (the lecture's algebraic form 5); the ``+`` root
  comes first.
- ``sp3(k, p1, p2, d, free)``: both t with |R(k, t) p1 - p2| = d, the law of cosines, reduced to
  sp4.
- ``sp2(k1, p1, k2, p2, free1, free2)``: both (t1, t2) with R(k1, t1) p1 = R(k2, t2) p2: the two
  cones meet at x = a k1 + b k2 +- g (k1 x k2).
"""

from __future__ import annotations

import math

from numba import njit

from ._vec import cross, dot, norm, perp, scale

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

#: below this length [m or 1] a vector across an axis is zero: the angle is free
DEGENERATE = 1e-12


@njit(**_OPTS)
def sp1(k, p1, p2, free):
    """t [rad] with R(k, t) p1 = p2, or ``free`` when p1 or p2 lies on the axis k."""
    a = perp(k, p1)
    b = perp(k, p2)
    if norm(a) <= DEGENERATE or norm(b) <= DEGENERATE:
        return free
    return math.atan2(dot(k, cross(a, b)), dot(a, b))


@njit(**_OPTS)
def sp4(h, k, p, d, free):
    """(t_plus, t_minus, margin): the angles with h^T R(k, t) p = d. margin = 1 - |c| / sqrt(a^2 + b^2): 0 at a
    double root, negative where the equation has no exact solution (the least-squares angle is returned),
    -1 where h^T R(k, t) p does not depend on t (both angles are then ``free``)."""
    kp = dot(k, p)
    pp = perp(k, p)
    a = dot(h, pp)
    b = dot(h, cross(k, p))
    c = d - dot(h, k) * kp
    r = math.sqrt(a * a + b * b)
    if r <= DEGENERATE:
        return free, free, -1.0
    phi = math.atan2(b, a)
    ratio = c / r
    margin = 1.0 - abs(ratio)
    psi = math.acos(min(1.0, max(-1.0, ratio)))
    return phi + psi, phi - psi, margin


@njit(**_OPTS)
def sp3(k, p1, p2, d, free):
    """(t_plus, t_minus, margin): the angles with |R(k, t) p1 - p2| = d [m]; margin as in sp4."""
    delta = 0.5 * (dot(p1, p1) + dot(p2, p2) - d * d)
    return sp4(p2, k, p1, delta, free)


@njit(**_OPTS)
def sp2(k1, p1, k2, p2, free1, free2):
    """(t1_plus, t2_plus, t1_minus, t2_minus, margin) with R(k1, t1) p1 = R(k2, t2) p2, for unit axes k1, k2
    that are not parallel. margin = g^2 |k1 x k2|^2 / |p|^2: 0 where the two solutions meet, negative where the
    cones do not meet (the least-squares solution is returned)."""
    a1 = dot(k1, p1)
    a2 = dot(k2, p2)
    c = dot(k1, k2)
    s2 = 1.0 - c * c
    alpha = (a1 - c * a2) / s2
    beta = (a2 - c * a1) / s2
    rho2 = 0.5 * (dot(p1, p1) + dot(p2, p2))
    g2 = (rho2 - (alpha * alpha + beta * beta + 2.0 * alpha * beta * c)) / s2
    margin = g2 * s2 / rho2 if rho2 > DEGENERATE * DEGENERATE else 0.0
    g = math.sqrt(max(g2, 0.0))
    n = cross(k1, k2)
    base = (alpha * k1[0] + beta * k2[0], alpha * k1[1] + beta * k2[1], alpha * k1[2] + beta * k2[2])
    xp = (base[0] + g * n[0], base[1] + g * n[1], base[2] + g * n[2])
    xm = (base[0] - g * n[0], base[1] - g * n[1], base[2] - g * n[2])
    return (sp1(k1, p1, xp, free1), sp1(k2, p2, xp, free2), sp1(k1, p1, xm, free1), sp1(k2, p2, xm, free2),
            margin)


@njit(**_OPTS)
def unit(v):
    return scale(1.0 / norm(v), v)
