"""The general 6R solver's 12 x 12 linear algebra, compiled: determinants, null spaces (one or two
vectors), the half-angle ratios read from a null vector, the 2 x 2 pencil that separates two solutions
sharing the eigenvalue joint's angle, and a solve with partial pivoting (no LAPACK: every matrix is 12 x 12).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

#: a second pivot below this (relative to the first) of Sigma's LU: a 2-dimensional null space
NULL2 = 1e-3


@njit(**_OPTS)
def _det(S, W):
    """det S (12, 12) by LU with partial pivoting on the copy W."""
    n = S.shape[0]
    for r in range(n):
        for k in range(n):
            W[r, k] = S[r, k]
    d = 1.0
    for col in range(n):
        r = col
        for q in range(col + 1, n):
            if abs(W[q, col]) > abs(W[r, col]):
                r = q
        if W[r, col] == 0.0:
            return 0.0
        if r != col:
            d = -d
            for k in range(n):
                W[r, k], W[col, k] = W[col, k], W[r, k]
        piv = W[col, col]
        d *= piv
        for q in range(col + 1, n):
            f = W[q, col] / piv
            for k in range(col + 1, n):
                W[q, k] -= f * W[col, k]
    return d


@njit(**_OPTS)
def _null(S, W, perm, V, two):
    """The null space of S (12, 12) by LU with complete pivoting on the copy W: its basis into V[:, :k]
    (12, 2), k = 1 or, with ``two``, 2 where the second-smallest pivot is below NULL2 of the largest.
    Returns k."""
    n = 12
    for r in range(n):
        perm[r] = r
        for k in range(n):
            W[r, k] = S[r, k]
    first = 0.0
    rank = n
    for col in range(n):
        br, bc, bv = col, col, -1.0
        for r in range(col, n):
            for k in range(col, n):
                if abs(W[r, k]) > bv:
                    br, bc, bv = r, k, abs(W[r, k])
        if col == 0:
            first = bv
        if two and col >= n - 2 and bv <= NULL2 * first:
            rank = col
            break
        if col == n - 1:
            rank = n - 1   # the last pivot is the determinant's rounding: null
            break
        if br != col:
            for k in range(n):
                W[br, k], W[col, k] = W[col, k], W[br, k]
        if bc != col:
            for r in range(n):
                W[r, bc], W[r, col] = W[r, col], W[r, bc]
            perm[bc], perm[col] = perm[col], perm[bc]
        piv = W[col, col]
        for q in range(col + 1, n):
            f = W[q, col] / piv
            W[q, col] = 0.0
            for k in range(col + 1, n):
                W[q, k] -= f * W[col, k]
    k_null = n - rank
    y = np.empty(n)
    for f in range(k_null):
        for r in range(n):
            y[r] = 0.0
        y[rank + f] = 1.0
        for r in range(rank - 1, -1, -1):
            s = 0.0
            for k in range(r + 1, n):
                s += W[r, k] * y[k]
            y[r] = -s / W[r, r]
        for r in range(n):
            V[perm[r], f] = y[r]
    return k_null


@njit(**_OPTS)
def _half_angle(num, den):
    """t with tan(t / 2) = num / den, for (num, den) not both 0 (den = 0: t = pi)."""
    if den < 0.0:
        num, den = -num, -den
    # tan(t / 2) = num / den with |num| > den >= 0: t / 2 = pi / 2 - atan2(den, num), t in (-pi, pi]
    return 2.0 * math.atan2(num, den) if abs(num) <= den else math.pi - 2.0 * math.atan2(den, num)


@njit(**_OPTS)
def _ratios(v):
    """(t_3, t_4) from the monomial vector v (12,) ~ x_3^i x_4^k (index i * 3 + k), by least squares over the
    ratios of consecutive powers, inverted where |x| > 1 (so a pole is read as well as a zero)."""
    a = b = 0.0   # x_3 = a / b: sum v[i+1] v[i] / sum v[i]^2
    d = 0.0   # sum v[i+1]^2
    for i in range(3):
        for k in range(3):
            lo, hi = v[i * 3 + k], v[(i + 1) * 3 + k]
            a += hi * lo
            b += lo * lo
            d += hi * hi
    t3 = _half_angle(a, b) if b >= d else _half_angle(d, a)
    a = b = d = 0.0
    for i in range(4):
        for k in range(2):
            lo, hi = v[i * 3 + k], v[i * 3 + k + 1]
            a += hi * lo
            b += lo * lo
            d += hi * hi
    t4 = _half_angle(a, b) if b >= d else _half_angle(d, a)
    return t3, t4


@njit(**_OPTS)
def _pencil(V, out):
    """Where the null space is 2-dimensional (two solutions share t_2): the two monomial vectors v = V a with
    v[i+1, k] = x_3 v[i, k], from the 2 x 2 least-squares pencil (V_lo^T V_lo)^-1 V_lo^T V_hi; into out
    (2, 12). Returns how many are real."""
    g00 = g01 = g11 = 0.0
    h00 = h01 = h10 = h11 = 0.0
    for i in range(3):
        for k in range(3):
            lo0, lo1 = V[i * 3 + k, 0], V[i * 3 + k, 1]
            hi0, hi1 = V[(i + 1) * 3 + k, 0], V[(i + 1) * 3 + k, 1]
            g00 += lo0 * lo0
            g01 += lo0 * lo1
            g11 += lo1 * lo1
            h00 += lo0 * hi0
            h01 += lo0 * hi1
            h10 += lo1 * hi0
            h11 += lo1 * hi1
    det = g00 * g11 - g01 * g01
    if det == 0.0:
        return 0
    m00 = (g11 * h00 - g01 * h10) / det
    m01 = (g11 * h01 - g01 * h11) / det
    m10 = (g00 * h10 - g01 * h00) / det
    m11 = (g00 * h11 - g01 * h01) / det
    tr, dt = m00 + m11, m00 * m11 - m01 * m10
    disc = 0.25 * tr * tr - dt
    if disc < 0.0:
        return 0
    n = 0
    for sgn in (1.0, -1.0):
        lam = 0.5 * tr + sgn * math.sqrt(disc)
        # eigenvector of [[m00, m01], [m10, m11]]: (m01, lam - m00) or (lam - m11, m10)
        a0, a1 = m01, lam - m00
        if abs(lam - m11) + abs(m10) > abs(a0) + abs(a1):
            a0, a1 = lam - m11, m10
        if a0 == 0.0 and a1 == 0.0:
            continue
        for r in range(12):
            out[n, r] = V[r, 0] * a0 + V[r, 1] * a1
        n += 1
    return n


@njit(**_OPTS)
def solve_into(S, B, W):
    """B <- S^-1 B for S (n, n) and B (n, m), by Gaussian elimination with partial pivoting on the copy W.
    Returns False where a pivot is exactly 0 (S singular)."""
    n, m = S.shape[0], B.shape[1]
    for r in range(n):
        for k in range(n):
            W[r, k] = S[r, k]
    for col in range(n):
        r = col
        for q in range(col + 1, n):
            if abs(W[q, col]) > abs(W[r, col]):
                r = q
        if W[r, col] == 0.0:
            return False
        if r != col:
            for k in range(n):
                W[r, k], W[col, k] = W[col, k], W[r, k]
            for k in range(m):
                B[r, k], B[col, k] = B[col, k], B[r, k]
        piv = W[col, col]
        for q in range(col + 1, n):
            f = W[q, col] / piv
            if f != 0.0:
                for k in range(col + 1, n):
                    W[q, k] -= f * W[col, k]
                for k in range(m):
                    B[q, k] -= f * B[col, k]
    for r in range(n - 1, -1, -1):
        for k in range(m):
            acc = B[r, k]
            for j in range(r + 1, n):
                acc -= W[r, j] * B[j, k]
            B[r, k] = acc / W[r, r]
    return True
