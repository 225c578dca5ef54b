"""The batch kernels: every closed-form solution of N targets, checked by FK, in two compiled passes.

Pass 1 (:func:`solve_base`), per target (ranges of the batch on the kernel threads, robokin._threads):
for each value of the free joint (none, or the seed's value and/or a sweep), freeze it into the lines,
reverse the chain where the family is stated tip to base, solve the family's closed form and map the
angles back to chain variables ``x = (v - off) / mult``. A solution is exact as computed when the lines
are exactly those of the family and each of its subproblems is far from a double root; any other is
checked by the product of exponentials (the same lines, unidealised), polished by Newton steps where it
is a near miss, dropped where it misses, and compared with the earlier ones (a double root gives the
same configuration twice). It also counts, per solution, the copies 2 pi / |mult| apart that the
limits admit (one for a continuous joint).

Pass 2 (:func:`write_solutions`) writes, per target, every copy of every solution that reaches the
pose within the tolerances and has an in-limit copy of each joint (``all_solutions``), or the copy
nearest the seed of each (otherwise); a target with no such solution gets its raw candidates (the
closest attempts, which the shared verification then reports), never NaN except as padding.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import _general, _leg, _parallel, _pieper, _planar
from ._polish import polish
from ._vec import add, dot, mm, mtv, mv, rot, row3, sub, transpose

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

PLANAR2, PLANAR3, PIEPER, PARALLEL, GENERAL6R, LEG3 = 1, 2, 3, 4, 5, 6
#: base solutions sharing every joint value to this [rad] (modulo 2 pi / |mult|) are one
SAME = 1e-9
#: a solution whose subproblems all have a margin above this (see _subproblems.sp4) is exact as computed
CHECK_MARGIN = 1e-6
#: slack on the limits, as in the shared verification [rad]
LIMIT_SLACK = 1e-10
MAX_BASE = 16   # the general 6R's bound (the other families have 8)
#: the 2 pi copies listed per solution at most (limits of +-1000 rad would give 10^12): the ones
#: nearest the seed, joint by joint (see _window); a UR5 with +-2 pi limits has 32
MAX_COPIES = 256


@njit(**_OPTS)
def _pose_errors(h, c, Tz, v, Rt, pt):
    """(position error [m], rotation error [rad]) of the chain at motion values v against (Rt, pt)."""
    R = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    p = (0.0, 0.0, 0.0)
    for e in range(h.shape[0]):
        Re = rot(row3(h, e), v[e])
        ce = row3(c, e)
        p = add(p, mv(R, sub(ce, mv(Re, ce))))
        R = mm(R, Re)
    Rz = ((Tz[0, 0], Tz[0, 1], Tz[0, 2]), (Tz[1, 0], Tz[1, 1], Tz[1, 2]), (Tz[2, 0], Tz[2, 1], Tz[2, 2]))
    p = add(p, mv(R, (Tz[0, 3], Tz[1, 3], Tz[2, 3])))
    R = mm(R, Rz)
    d = sub(p, pt)
    D = mm(transpose(Rt), R)
    sx = 0.5 * (D[2][1] - D[1][2])
    sy = 0.5 * (D[0][2] - D[2][0])
    sz = 0.5 * (D[1][0] - D[0][1])
    angle = math.atan2(math.sqrt(sx * sx + sy * sy + sz * sz), 0.5 * (D[0][0] + D[1][1] + D[2][2] - 1.0))
    return math.sqrt(dot(d, d)), angle


@njit(**_OPTS)
def _family(arms, general, case, h, c, Tz, R, p, fb, arm, sol, code, margin):
    """The closed form of the family: ``general`` (GENERAL6R) or ``arms`` (the other codes) is the family, the
    other one None (see the backend's ``_groups``). numba prunes the branch of an argument that is None before it
    types the function, so a chain compiles only its group's closed forms."""
    if general is not None:
        return _general.solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin)
    if arms is None:
        return 0
    if arms == PIEPER:
        return _pieper.solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin)
    if arms == PARALLEL:
        return _parallel.solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin)
    if arms == LEG3:
        return _leg.solve(case, h, c, Tz, R, p, fb, arm, sol, code, margin)
    return _planar.solve(arms == PLANAR3, h, c, Tz, R, p, fb, arm, sol, code, margin)


@njit(**_OPTS)
def _copies(x, lo, hi, period, seed):
    """(count, k_near): the copies x + k period within [lo, hi] (1 where unbounded), and the k of the one
    nearest the seed (clamped into the admissible k; the nearest overall where there is none)."""
    k_near = round((seed - x) / period)
    if not (math.isfinite(lo) or math.isfinite(hi)):
        return 1, 0.0
    # np.ceil and np.floor stay floats: limits of 1e300 rad make k too large for an integer
    k_lo = np.ceil((lo - LIMIT_SLACK - x) / period) if math.isfinite(lo) else -1e300
    k_hi = np.floor((hi + LIMIT_SLACK - x) / period) if math.isfinite(hi) else 1e300
    if k_lo > k_hi:
        return 0, (k_lo if abs(k_lo - k_near) < abs(k_hi - k_near) else k_hi)
    k = min(max(k_near, k_lo), k_hi)
    count = 1 if not (math.isfinite(lo) and math.isfinite(hi)) else int(min(k_hi - k_lo, MAX_COPIES)) + 1
    return count, k


@njit(**_OPTS)
def _window(x, lo, hi, period, budget):
    """(first, count): the copies x + k period within [lo, hi] that are listed, at most ``budget``
    of them: all of them from the lowest, or, where there are more, the ``budget`` nearest x (the
    copy nearest the seed). x is an admissible copy; 1 where a limit is infinite."""
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return x, 1
    k_lo = np.ceil((lo - LIMIT_SLACK - x) / period)
    k_hi = np.floor((hi + LIMIT_SLACK - x) / period)
    total = k_hi - k_lo + 1.0
    if total <= budget:
        return x + k_lo * period, int(total)
    start = max(k_lo, min(-(budget // 2), k_hi - budget + 1))
    return x + start * period, int(budget)


@njit(**_OPTS)
def _one_target(i, arms, general, case, rev, free, exact, h, c, Tz, var, mult, off, lower, upper, period, Rt, pt,
                seed_x, free_x, seed_first, tol_pos, tol_rot, all_solutions, base_x, base_code, base_count):
    """Pass 1 for target i: base solutions into base_x[i] (B, n), their codes into base_code[i] (-1: none) and
    the number of output rows each stands for into base_count[i] (0: not a solution; -1: a duplicate)."""
    E = h.shape[0]
    n = var.shape[0]
    m = E - 1 if free >= 0 else E
    hh, cc, TT = np.empty((m, 3)), np.empty((m, 3)), np.empty((4, 4))
    fb, vfull, vseed = np.empty(m), np.empty(E), np.empty(E)
    arm, sol, code = np.empty((4, 5)), np.empty((MAX_BASE, m)), np.empty(MAX_BASE, dtype=np.int64)
    margin = np.empty(MAX_BASE)
    x = np.empty(n)
    H, C, A, bb = np.empty((E, 3)), np.empty((E, 3)), np.empty((E, E)), np.empty(E)
    for e in range(E):
        vseed[e] = mult[e] * seed_x[i, var[e]] + off[e]
    R = row3(Rt[i], 0), row3(Rt[i], 1), row3(Rt[i], 2)
    p = row3(pt, i)
    Rc, pc = R, p
    if rev:  # the target of the reversed chain is T^-1
        Rc = transpose(R)
        pc = mv(Rc, (-p[0], -p[1], -p[2]))
    F = 1 if free < 0 else free_x.shape[0] + (1 if seed_first else 0)
    B = base_x.shape[1]
    nb = 0
    for f in range(F):
        vf = 0.0
        # the lines with the free joint frozen: later lines move by its rotation
        Rg = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
        cf = (0.0, 0.0, 0.0)
        if free >= 0:
            if seed_first and f == 0:
                vf = vseed[free]
            else:
                vf = mult[free] * free_x[f - (1 if seed_first else 0)] + off[free]
            Rg = rot(row3(h, free), vf)
            cf = row3(c, free)
        k = 0
        for e in range(E):
            if e == free:
                continue
            he, ce = row3(h, e), row3(c, e)
            if free >= 0 and e > free:
                he = mv(Rg, he)
                ce = add(cf, mv(Rg, sub(ce, cf)))
            j = m - 1 - k if rev else k
            if rev:  # mapped by T_zero^-1, direction negated
                he = (-he[0], -he[1], -he[2])
            hh[j, 0], hh[j, 1], hh[j, 2] = he
            cc[j, 0], cc[j, 1], cc[j, 2] = ce
            fb[j] = vseed[e]
            k += 1
        # T_zero of the reduced chain: G T_zero
        for r in range(3):
            for col in range(4):
                s = 0.0
                for q in range(3):
                    s += Rg[r][q] * Tz[q, col]
                TT[r, col] = s + (cf[r] - dot(Rg[r], cf) if col == 3 else 0.0)
        TT[3, 0], TT[3, 1], TT[3, 2], TT[3, 3] = 0.0, 0.0, 0.0, 1.0
        if rev:
            Rz = ((TT[0, 0], TT[0, 1], TT[0, 2]), (TT[1, 0], TT[1, 1], TT[1, 2]), (TT[2, 0], TT[2, 1], TT[2, 2]))
            pz = (TT[0, 3], TT[1, 3], TT[2, 3])
            for j in range(m):
                hj = mtv(Rz, row3(hh, j))
                cj = mtv(Rz, sub(row3(cc, j), pz))
                hh[j, 0], hh[j, 1], hh[j, 2] = hj
                cc[j, 0], cc[j, 1], cc[j, 2] = cj
            pi_ = mtv(Rz, (-pz[0], -pz[1], -pz[2]))
            for r in range(3):
                for col in range(3):
                    TT[r, col] = Rz[col][r]
                TT[r, 3] = pi_[r]
        cnt = _family(arms, general, case, hh, cc, TT, Rc, pc, fb, arm, sol, code, margin)
        for s_ in range(cnt):
            if nb >= B:
                break
            k = 0
            for e in range(E):
                if e == free:
                    vfull[e] = vf
                    continue
                j = m - 1 - k if rev else k
                vfull[e] = sol[s_, j]
                k += 1
            # exact lines and every subproblem far from a double root: the closed form is exact to rounding;
            # else check the pose, polish a near-miss, and look for a repeated root
            checked = not exact or margin[s_] < CHECK_MARGIN
            count = 1
            if checked:
                ep, er = _pose_errors(h, c, Tz, vfull, Rt[i], p)
                if ep > 1e-13 or er > 1e-13:
                    ep, er = polish(h, c, Tz, vfull, free, R, p, H, C, A, bb)
                count = 1 if (ep <= tol_pos and er <= tol_rot) else 0
            for e in range(E):
                x[var[e]] = (vfull[e] - off[e]) / mult[e]
            budget = MAX_COPIES
            for v in range(n):
                cv, kv = _copies(x[v], lower[v], upper[v], period[v], seed_x[i, v])
                x[v] += kv * period[v]  # the copy nearest the seed (for the raw candidates and the dedup)
                if not all_solutions:
                    cv = min(cv, 1)
                elif cv > 0:   # the copies pass 2 writes (the same _window, the same budget)
                    cv = _window(x[v], lower[v], upper[v], period[v], budget)[1]
                    budget = max(1, budget // cv)
                count *= cv
            if checked:
                for q in range(nb):  # a repeated root: the same configuration twice
                    same = True
                    for v in range(n):
                        d = (x[v] - base_x[i, q, v]) / period[v]
                        if abs(d - round(d)) * period[v] > SAME:
                            same = False
                            break
                    if same:
                        count = -1
                        break
            base_x[i, nb, :] = x
            base_code[i, nb] = code[s_] + 8 * f
            base_count[i, nb] = count
            nb += 1
    for q in range(nb, B):
        base_code[i, q] = -1
        base_count[i, q] = -1


@njit(**_OPTS)
def solve_base(lo, hi, arms, general, case, rev, free, exact, h, c, Tz, var, mult, off, lower, upper, period, Rt, pt,
               seed_x, free_x, seed_first, tol_pos, tol_rot, all_solutions, base_x, base_code, base_count):
    """Pass 1 for targets lo .. hi-1 of the batch (see :func:`_one_target`; targets are independent,
    robokin._threads runs ranges of them on several threads)."""
    for i in range(lo, hi):
        _one_target(i, arms, general, case, rev, free, exact, h, c, Tz, var, mult, off, lower, upper, period, Rt, pt,
                    seed_x, free_x, seed_first, tol_pos, tol_rot, all_solutions, base_x, base_code, base_count)


@njit(**_OPTS)
def rows_of(base_count):
    """Output rows per target, shape (N,): the copies of its solutions, or its raw candidates if none."""
    N, B = base_count.shape
    rows = np.zeros(N, dtype=np.int64)
    for i in range(N):
        good, raw = 0, 0
        for q in range(B):
            if base_count[i, q] > 0:
                good += base_count[i, q]
            if base_count[i, q] >= 0:
                raw += 1
        rows[i] = good if good > 0 else raw
    return rows


@njit(**_OPTS)
def _write_target(i, lower, upper, period, base_x, base_code, base_count, out_x, out_code):
    B, n = base_x.shape[1], base_x.shape[2]
    any_good = False
    for q in range(B):
        if base_count[i, q] > 0:
            any_good = True
    r = 0
    first = np.empty(n)
    counts = np.empty(n, dtype=np.int64)
    digit = np.empty(n, dtype=np.int64)
    for q in range(B):
        cnt = base_count[i, q]
        if cnt < 0 or (any_good and cnt == 0):
            continue
        if not any_good or cnt == 1:
            out_x[i, r, :] = base_x[i, q, :]
            out_code[i, r] = base_code[i, q] & 7
            r += 1
            continue
        budget = MAX_COPIES
        for v in range(n):  # the first listed copy and the number of listed copies of each joint
            first[v], counts[v] = _window(base_x[i, q, v], lower[v], upper[v], period[v], budget)
            budget = max(1, budget // counts[v])
            digit[v] = 0
        for _ in range(cnt):
            for v in range(n):
                out_x[i, r, v] = first[v] + digit[v] * period[v]
            out_code[i, r] = base_code[i, q] & 7
            r += 1
            for v in range(n):  # next combination (odometer)
                digit[v] += 1
                if digit[v] < counts[v]:
                    break
                digit[v] = 0


@njit(**_OPTS)
def write_solutions(lo, hi, lower, upper, period, base_x, base_code, base_count, out_x, out_code):
    """Pass 2 for targets lo .. hi-1: out_x (N, K, n) and out_code (N, K) (the branch bits), pre-filled
    with NaN and 8."""
    for i in range(lo, hi):
        _write_target(i, lower, upper, period, base_x, base_code, base_count, out_x, out_code)
