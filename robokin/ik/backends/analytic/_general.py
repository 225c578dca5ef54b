"""Any 6R chain: Raghavan and Roth's elimination, Manocha and Canny's matrix polynomial (compiled).

The chain is ``S_0(t_0) ... S_5(t_5) = M`` (M = T T_zero^-1; S_k the rotation about line k).
:mod:`._general_equations` writes Raghavan and Roth's 14 equations, eliminates t_0 and t_1, and gives
the 12 x 12 matrix Sigma(t_2) whose determinant is the univariate of degree 16 (never formed here).

- In x_2 = tan((t_2 - phi) / 2), with phi chosen so that x_2 = infinity is the one of 18 samples of
  Sigma with the largest |det| (no root at the pole, the leading matrix regular), (1 + x_2^2) Sigma is
  Manocha and Canny's matrix polynomial S0 + x_2 S1 + x_2^2 S2; its eigenvalues (a 24 x 24 linearization,
  LAPACK dgeev) are the roots, 8 of them +-i (the (1 + x^2)^4 factor). Two solutions sharing t_2 are a
  double eigenvalue with two eigenvectors, found to rounding, where the determinant's double root is
  found to sqrt(rounding) only (it came out complex by 0.007 on a CRX-10iA target).
- For each real root, the null vector of Sigma (LU with complete pivoting) gives x_3, x_4 from ratios of
  its entries, read so that a pole x = infinity is t = pi exactly; where two solutions share t_2 (a
  2-dimensional null space) the 2 x 2 pencil of the shift structure separates them. t_0, t_1 follow
  from the triangular system, t_5 from the rotation (sp1); Newton steps polish each on the full pose.

Which joint plays t_2 is a *formulation*: the chain reversed or not, and cyclically shifted (joints
k+1..5 then 0..k, the latter on lines moved by M^-1), 12 in all; special geometries (parallel or
meeting axes) make some degenerate. :mod:`._general_select` picks one or two per chain, passed as
``case``; their solutions are merged. A target where every formulation's determinant vanishes
identically (a singular target with a continuum of solutions) is solved a hair away and polished back.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._eig import eigvals
from ._general_equations import _coefficients, _eliminate, _sigma, _working
from ._general_linalg import _det, _null, _pencil, _ratios, solve_into
from ._polish import NEAR, polish
from ._subproblems import sp1
from ._vec import any_perpendicular, mm, mv, rot, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

#: formulations: shift + 6 * reversed; ``case`` = 1 + first + 13 * (second + 1) (second = -1: none)
N_FORMS = 12
#: samples of det Sigma(t_2) over a turn (the trigonometric degree is 8: 17 would do)
K = 18
#: a root x with |Im x| 2 / (1 + |x|^2) below this [rad] is real (the polish decides)
REAL_TOL = 3e-3
#: a polished candidate further off than this [m, rad] is no solution
KEEP = 1e-8
#: rounds of Newton steps (see _polish) at most, until the errors are below FINE [m, rad]
POLISH_ROUNDS = 8
FINE = 1e-12
#: two solutions whose angles agree to this [rad] (modulo 2 pi) are one
SAME = 1e-7
MAX_SOL = 16
#: a pivot of the elimination, or the eliminated equations, below this (relative to the largest coefficient):
#: the formulation is degenerate for the target
DEGENERATE = 1e-12


@njit(**_OPTS)
def _finish(A, H, C, RM, t2, t3, t4, w):
    """t_0, t_1 (triangular system) and t_5 (the rotation) for (t_2, t_3, t_4) into w (6,). False where the
    triangular system is singular."""
    B2 = (1.0, math.cos(t2), math.sin(t2))
    B3 = (1.0, math.cos(t3), math.sin(t3))
    B4 = (1.0, math.cos(t4), math.sin(t4))
    n = np.empty(8)
    for r in range(7, -1, -1):
        s = 0.0
        for a in range(3):
            for b in range(3):
                for cc in range(3):
                    s += A[r, 8 + a * 9 + b * 3 + cc] * B2[a] * B3[b] * B4[cc]
        for k in range(r + 1, 8):
            s -= A[r, k] * n[k]
        if A[r, r] == 0.0:
            return False
        n[r] = s / A[r, r]
    w[0] = math.atan2(n[5], n[2])
    w[1] = math.atan2(n[1], n[0])
    w[2], w[3], w[4] = t2, t3, t4
    G = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    for k in range(5):
        G = mm(G, rot((H[k, 0], H[k, 1], H[k, 2]), w[k]))
    R5 = mm(transpose(G), RM)
    h5 = (H[5, 0], H[5, 1], H[5, 2])
    u = any_perpendicular(h5)
    w[5] = sp1(h5, u, mv(R5, u), 0.0)
    return True


@njit(**_OPTS)
def _add(sol, n, v):
    """Append v (6,) to sol[:n] unless a solution there equals it modulo 2 pi. Returns the new count."""
    for q in range(n):
        same = True
        for k in range(6):
            d = (v[k] - sol[q, k]) / (2.0 * math.pi)
            if abs(d - round(d)) * 2.0 * math.pi > SAME:
                same = False
                break
        if same:
            return n
    if n >= sol.shape[0]:
        return n
    for k in range(6):
        sol[n, k] = v[k]
    return n + 1


@njit(**_OPTS)
def _one_form(form, h, c, Tz, R, p, Ro, po, sol, n):
    """The solutions of formulation ``form`` for the target (R, p), polished on the target (Ro, po), appended
    to sol[:n] (deduplicated). Returns (the new count, False where the formulation is degenerate here)."""
    H, C = np.empty((6, 3)), np.empty((6, 3))
    RM, pM = _working(form, h, c, Tz, R, p, H, C)
    L = 0.0
    for k in range(6):
        L = max(L, math.sqrt((C[k, 0] - C[2, 0]) ** 2 + (C[k, 1] - C[2, 1]) ** 2 + (C[k, 2] - C[2, 2]) ** 2))
    L = max(L, 1e-3)
    A = np.empty((14, 35))
    _coefficients(H, C, RM, pM, L, A)
    size = 0.0
    for r in range(14):
        for k in range(35):
            size = max(size, abs(A[r, k]))
    if _eliminate(A) < DEGENERATE:
        return n, False
    rest = 0.0   # the 6 eliminated equations: rounding where the right side took all the content
    for r in range(8, 14):
        for k in range(8, 35):
            rest = max(rest, abs(A[r, k]))
    if rest < DEGENERATE * size:
        return n, False
    S, W = np.empty((12, 12)), np.empty((12, 12))
    D = np.empty(K)
    best, kbest = 0.0, 0
    for s in range(K):
        _sigma(A, 2.0 * math.pi * s / K, S)
        D[s] = _det(S, W)
        if abs(D[s]) > best:
            best, kbest = abs(D[s]), s
    if best == 0.0:   # (a determinant at rounding level gives roots the polish rejects: the same outcome)
        return n, False
    phi = 2.0 * math.pi * kbest / K - math.pi   # x_2 = infinity at the sample of largest |det|
    # (1 + x^2) Sigma(phi + 2 atan x) = S0 + x S1 + x^2 S2 (Manocha and Canny's matrix polynomial), linearized
    # as the 24 x 24 matrix [[0, I], [-S2^-1 S0, -S2^-1 S1]] with eigenvectors (v, x v): two solutions sharing
    # t_2 are a double eigenvalue with two eigenvectors, found to rounding (a double root of det is not)
    S2, B = np.empty((12, 12)), np.empty((12, 24))
    _sigma(A, phi, S)
    for r in range(12):
        for k in range(12):
            B[r, k] = -S[r, k]
    _sigma(A, phi + 0.5 * math.pi, S)
    _sigma(A, phi - 0.5 * math.pi, S2)
    for r in range(12):
        for k in range(12):
            B[r, 12 + k] = S2[r, k] - S[r, k]
    _sigma(A, phi + math.pi, S2)
    if not solve_into(S2, B, W):
        return n, False
    comp = np.zeros((24, 24))
    for r in range(12):
        comp[r, 12 + r] = 1.0
        for k in range(24):
            comp[12 + r, k] = B[r, k]
    wr, wi = np.empty(24), np.empty(24)
    if eigvals(comp, wr, wi) != 0:
        return n, True
    V, perm = np.empty((12, 2)), np.empty(12, dtype=np.int64)
    cand = np.empty((2, 12))
    w, v, vf = np.empty(6), np.empty(6), np.empty(12)
    Hs, Cs, Aj, bj = np.empty((6, 3)), np.empty((6, 3)), np.empty((6, 6)), np.empty(6)
    Rt = ((Ro[0][0], Ro[0][1], Ro[0][2]), (Ro[1][0], Ro[1][1], Ro[1][2]), (Ro[2][0], Ro[2][1], Ro[2][2]))
    rev = form >= 6
    shift = form % 6
    for r in range(24):
        x = wr[r]
        if abs(wi[r]) * 2.0 / (1.0 + x * x + wi[r] * wi[r]) > REAL_TOL:
            continue
        t2 = phi + 2.0 * math.atan(x)
        _sigma(A, t2, S)
        kn = _null(S, W, perm, V, True)
        nc = 0
        if kn == 2:   # two solutions may share t_2 (or a second singular value is merely small): the pencil's
            nc = _pencil(V, cand)   # two vectors, and the one null vector of the full LU (its rank 11)
            _null(S, W, perm, V, False)
        for q in range(nc + 1):
            for k in range(12):
                vf[k] = cand[q, k] if q < nc else V[k, 0]
            t3, t4 = _ratios(vf)
            if not _finish(A, H, C, RM, t2, t3, t4, w):
                continue
            for k in range(6):   # working joint k is chain joint (shift + k) mod 6, reversed: 5 - that
                j = (shift + k) % 6
                v[5 - j if rev else j] = w[k]
            ep, er = polish(h, c, Tz, v, -1, Rt, po, Hs, Cs, Aj, bj)
            for _ in range(POLISH_ROUNDS - 1):   # near a singular target Newton converges linearly: more rounds
                if (ep <= FINE and er <= FINE) or ep > NEAR or er > NEAR:
                    break
                ep, er = polish(h, c, Tz, v, -1, Rt, po, Hs, Cs, Aj, bj)
            if ep <= KEEP and er <= KEEP:
                n = _add(sol, n, v)
    return n, True


@njit(**_OPTS)
def solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin):
    """Every solution (t_0..t_5) of the 6R chain h, c (6, 3), T_zero Tz (4, 4) for the target R (rows), p, by
    the formulation(s) of ``case`` (see N_FORMS), into sol [MAX_SOL, 6], code (0) and margin (0: the caller
    checks each); fb and arm are unused (the signature of the other closed forms). Returns how many."""
    first = (case - 1) % 13
    second = (case - 1) // 13 - 1
    n = 0 * sol.shape[0]   # an int64, not the literal 0: one compiled signature of _one_form
    for f in range(2):
        form = first if f == 0 else second
        if form >= 0:
            n, _ = _one_form(form, h, c, Tz, R, p, R, p, sol, n)
    if n == 0:   # a singular target (the determinant vanishes): solve a hair away (1e-7 rad), polish back
        d = 1e-7
        Rp = mm(R, rot((0.48, 0.6, 0.64), d))
        for f in range(2):
            form = first if f == 0 else second
            if form >= 0:
                n, _ = _one_form(form, h, c, Tz, Rp, p, R, p, sol, n)
    for q in range(n):
        code[q] = 0
        margin[q] = 0.0
    return n
