"""Raghavan and Roth's equations of a 6R chain, and their elimination down to Sigma(t_2) (compiled).

The chain ``S_0(t_0) ... S_5(t_5) = M`` (M = T T_zero^-1; S_k the rotation about line k) is written as
``S_2 S_3 S_4 = S_1^-1 S_0^-1 M S_5^-1`` and applied to a point X and the direction L of line 5 (which
S_5 leaves in place): both sides give a point p and a direction l (p relative to a point of line 2).
Raghavan and Roth's 14 scalars ``p, l, p.p, p.l, p x l, (p.p) l - 2 (p.l) p`` are, on the left, linear in
the 27 products of (1, cos t, sin t) of t_2, t_3, t_4 and, on the right, in the 9 products of t_0, t_1.
Their coefficients are read here by sampling each side on the grid t in {0, 2 pi/3, 4 pi/3} (where the
basis (1, cos, sin) is interpolating), so any lines fit: a URDF, a DH table, a base and a tool.

- Gaussian elimination (partial pivoting) of the 8 non-constant products of t_0, t_1 from the 14
  equations leaves 6 equations in t_2, t_3, t_4 (and an upper-triangular 8 x 8 system for t_0, t_1).
- With x_3 = tan(t_3 / 2), x_4 = tan(t_4 / 2) the 6 equations, and the same times x_3, are a 12 x 12
  matrix Sigma(t_2) acting on the monomials x_3^i x_4^k (i <= 3, k <= 2): det Sigma(t_2) = 0 is the
  univariate of degree 16.

Which joint plays t_2 is a formulation (:func:`_working`); :mod:`._general` solves, and
:mod:`._general_select` scores the formulations with these same steps.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._vec import add, cross, dot, mm, mtv, mv, rot, sub, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

_GRID = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)
#: VI[i, a]: coefficient i of the basis (1, cos, sin) from samples a on _GRID
VI = np.linalg.inv(np.array([[1.0, math.cos(t), math.sin(t)] for t in _GRID]))
#: (1, cos t, sin t) (1 + x^2) in x = tan(t / 2): coefficients of x^0, x^1, x^2
HALF = np.array([[1.0, 0.0, 1.0], [1.0, 0.0, -1.0], [0.0, 2.0, 0.0]])


@njit(**_OPTS)
def _screw(h, c, k, t, x):
    """The point x moved by rotation t about line k of (h, c)."""
    hk = (h[k, 0], h[k, 1], h[k, 2])
    ck = (c[k, 0], c[k, 1], c[k, 2])
    return add(ck, mv(rot(hk, t), sub(x, ck)))


@njit(**_OPTS)
def _features(p, l, out, j):
    """Raghavan and Roth's 14 scalars of (p, l) into out[:, j]."""
    pp = dot(p, p)
    pl = dot(p, l)
    x = cross(p, l)
    for r in range(3):
        out[r, j] = p[r]
        out[3 + r, j] = l[r]
        out[8 + r, j] = x[r]
        out[11 + r, j] = pp * l[r] - 2.0 * pl * p[r]
    out[6, j] = pp
    out[7, j] = pl


@njit(**_OPTS)
def _working(form, h, c, Tz, R, p, H, C):
    """The formulation's lines into H, C (6, 3) and its target M (rows, translation) with T_zero = I."""
    rev = form >= 6
    shift = form % 6
    Rz = ((Tz[0, 0], Tz[0, 1], Tz[0, 2]), (Tz[1, 0], Tz[1, 1], Tz[1, 2]), (Tz[2, 0], Tz[2, 1], Tz[2, 2]))
    pz = (Tz[0, 3], Tz[1, 3], Tz[2, 3])
    if rev:   # T^-1 = S'_0(t_5) ... S'_5(t_0) T_zero^-1, lines moved by T_zero^-1 and negated
        for k in range(6):
            j = 5 - k
            hj = mtv(Rz, (h[j, 0], h[j, 1], h[j, 2]))
            cj = mtv(Rz, sub((c[j, 0], c[j, 1], c[j, 2]), pz))
            H[k, 0], H[k, 1], H[k, 2] = -hj[0], -hj[1], -hj[2]
            C[k, 0], C[k, 1], C[k, 2] = cj
        RM = mm(transpose(R), Rz)
        pM = mtv(R, sub(pz, p))
    else:
        for k in range(6):
            for r in range(3):
                H[k, r] = h[k, r]
                C[k, r] = c[k, r]
        RM = mm(R, transpose(Rz))
        pM = sub(p, mv(RM, pz))
    if shift:   # S_s .. S_5 (M^-1 S_0 M) .. (M^-1 S_{s-1} M) = M
        tmp = np.empty((6, 6))
        for k in range(6):
            j = (shift + k) % 6
            hj = (H[j, 0], H[j, 1], H[j, 2])
            cj = (C[j, 0], C[j, 1], C[j, 2])
            if j < shift:
                hj = mtv(RM, hj)
                cj = mtv(RM, sub(cj, pM))
            tmp[k, 0], tmp[k, 1], tmp[k, 2] = hj
            tmp[k, 3], tmp[k, 4], tmp[k, 5] = cj
        for k in range(6):
            for r in range(3):
                H[k, r] = tmp[k, r]
                C[k, r] = tmp[k, 3 + r]
    return RM, pM


@njit(**_OPTS)
def _coefficients(H, C, RM, pM, L, A):
    """The 14 equations as A (14, 35): columns 0..7 the non-constant products of t_0, t_1 (right side),
    8..34 the 27 products of t_2, t_3, t_4 (left side, less the right side's constant); lengths / L."""
    O = (C[2, 0], C[2, 1], C[2, 2])
    X5 = (C[5, 0], C[5, 1], C[5, 2])
    L5 = (H[5, 0], H[5, 1], H[5, 2])
    S = np.empty((14, 27))
    for cc in range(3):
        x4 = _screw(H, C, 4, _GRID[cc], X5)
        l4 = mv(rot((H[4, 0], H[4, 1], H[4, 2]), _GRID[cc]), L5)
        for b in range(3):
            x3 = _screw(H, C, 3, _GRID[b], x4)
            l3 = mv(rot((H[3, 0], H[3, 1], H[3, 2]), _GRID[b]), l4)
            for a in range(3):
                x2 = _screw(H, C, 2, _GRID[a], x3)
                l2 = mv(rot((H[2, 0], H[2, 1], H[2, 2]), _GRID[a]), l3)
                d = sub(x2, O)
                _features((d[0] / L, d[1] / L, d[2] / L), l2, S, a * 9 + b * 3 + cc)
    Q = np.empty((14, 9))
    XT = add(mv(RM, X5), pM)
    LT = mv(RM, L5)
    for d_ in range(3):
        y0 = _screw(H, C, 0, -_GRID[d_], XT)
        m0 = mv(rot((H[0, 0], H[0, 1], H[0, 2]), -_GRID[d_]), LT)
        for e in range(3):
            y1 = _screw(H, C, 1, -_GRID[e], y0)
            m1 = mv(rot((H[1, 0], H[1, 1], H[1, 2]), -_GRID[e]), m0)
            d = sub(y1, O)
            _features((d[0] / L, d[1] / L, d[2] / L), m1, Q, d_ * 3 + e)
    # samples -> coefficients, one variable at a time (VI applied along each grid axis)
    q9 = np.empty(9)
    for j in range(14):
        for i in range(3):
            for k in range(3):
                s = 0.0
                for a in range(3):
                    for b in range(3):
                        s += VI[i, a] * VI[k, b] * Q[j, a * 3 + b]
                q9[i * 3 + k] = s
        for k in range(8):
            A[j, k] = q9[k + 1]
        const = q9[0]
        T1 = np.empty(27)
        for i in range(3):   # along t_2
            for bc in range(9):
                s = 0.0
                for a in range(3):
                    s += VI[i, a] * S[j, a * 9 + bc]
                T1[i * 9 + bc] = s
        T2 = np.empty(27)
        for a in range(3):   # along t_3
            for k in range(3):
                for cc in range(3):
                    s = 0.0
                    for b in range(3):
                        s += VI[k, b] * T1[a * 9 + b * 3 + cc]
                    T2[a * 9 + k * 3 + cc] = s
        for a in range(3):   # along t_4
            for b in range(3):
                for k in range(3):
                    s = 0.0
                    for cc in range(3):
                        s += VI[k, cc] * T2[a * 9 + b * 3 + cc]
                    A[j, 8 + a * 9 + b * 3 + k] = s
        A[j, 8] -= const


@njit(**_OPTS)
def _eliminate(A):
    """Gaussian elimination with row pivoting of A's first 8 columns (in place). Returns the smallest
    pivot relative to the largest entry of A (0: the right side's products are dependent, or absent from
    the equations: pivots of rounding size are relative to the whole system, not to each other)."""
    big, small = 0.0, math.inf
    for r in range(14):
        for k in range(35):
            big = max(big, abs(A[r, k]))
    for col in range(8):
        r = col
        for q in range(col + 1, 14):
            if abs(A[q, col]) > abs(A[r, col]):
                r = q
        if r != col:
            for k in range(35):
                A[r, k], A[col, k] = A[col, k], A[r, k]
        piv = A[col, col]
        small = min(small, abs(piv))
        if piv == 0.0:
            continue
        for q in range(col + 1, 14):
            f = A[q, col] / piv
            if f != 0.0:
                for k in range(col, 35):
                    A[q, k] -= f * A[col, k]
    return small / big if big > 0.0 else 0.0


@njit(**_OPTS)
def _sigma(A, t2, S):
    """Sigma(t_2) (12, 12) from the 6 eliminated rows of A: rows j and j + 6 (times x_3), columns i * 3 + k
    for x_3^i x_4^k. Returns the product of its row norms (a scale for its determinant)."""
    c2, s2 = math.cos(t2), math.sin(t2)
    for r in range(12):
        for k in range(12):
            S[r, k] = 0.0
    scale = 1.0
    for j in range(6):
        row = A[8 + j]
        norm2 = 0.0
        for b in range(3):
            for cc in range(3):
                e = row[8 + b * 3 + cc] + c2 * row[8 + 9 + b * 3 + cc] + s2 * row[8 + 18 + b * 3 + cc]
                for i in range(3):
                    hb = HALF[b, i]
                    if hb == 0.0:
                        continue
                    for k in range(3):
                        hc = HALF[cc, k]
                        if hc != 0.0:
                            S[j, i * 3 + k] += e * hb * hc
                            S[6 + j, (i + 1) * 3 + k] += e * hb * hc
        for k in range(12):
            norm2 += S[j, k] * S[j, k]
        scale *= norm2
    return scale   # rows j and j + 6 have equal norms: the product of the 12 row norms
