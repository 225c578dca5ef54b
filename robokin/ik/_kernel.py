"""The compiled IK loop: attempts from the seed and from random in-limit restarts, each a Newton or
Levenberg-Marquardt iteration with joint limits, over one target or a batch in parallel.

One attempt from x_0 iterates

    e = [R_t^T (p(x) - p_t); log(R_t^T R(x))],  E = 1/2 e^T W e,  g = J_e^T W e
    lm:      (J_e^T W J_e + lambda I) dx = -g,  lambda = E + lambda_bias      (Sugihara 2011)
    newton:  dx = -pinv(W^1/2 J_e) W^1/2 e, singular values below 1e-5 dropped (KDL's pinv solver)
    x <- clamp(x + dx, lower, upper)                                          (KDL's NR_JL)

until the weighted position and rotation errors are below half the tolerances (the caller verifies
at the full tolerance with an independent FK), the iteration budget is spent, or the error has not
improved by 1 % for ``stall`` iterations. Attempt 0 starts at the seed; attempt k > 0 at a point
drawn uniformly within the sampling bounds from a counter-based generator keyed on
(random_state, target, k, variable), so results do not depend on thread scheduling or on how
attempts are split between calls.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..kinematics._chain_kernels import chain_fk, chain_jacobian, pose_error
from ..kinematics._cholesky import cholesky_solve

__all__ = ["METHOD_LM", "METHOD_NEWTON", "solve_first", "solve_batch", "solve_all", "uniform01", "row_keys"]

METHOD_LM = 0
METHOD_NEWTON = 1
_OPTS = dict(cache=True, nogil=True, error_model="numpy")
_M64 = np.uint64(0xFFFFFFFFFFFFFFFF)


@njit(**_OPTS)
def _mix(z):
    """splitmix64's finaliser: a bijection of uint64 with good avalanche."""
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@njit(**_OPTS)
def uniform01(state, target, attempt, i):
    """A uniform number in [0, 1) determined by (state, target, attempt, i), all non-negative ints."""
    g = np.uint64(0x9E3779B97F4A7C15)
    z = _mix(np.uint64(state) + g)
    z = _mix(z + np.uint64(target) * g + np.uint64(1))
    z = _mix(z + np.uint64(attempt) * g + np.uint64(2))
    z = _mix(z + np.uint64(i) * g + np.uint64(3))
    return float(z >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit(**_OPTS)
def row_keys(rows):
    """A 63-bit key per row of rows [N, m] (float64), hashing the rows' bit patterns, shape [N] int64."""
    N, m = rows.shape
    out = np.empty(N, dtype=np.int64)
    for i in range(N):
        h = np.uint64(0x243F6A8885A308D3)
        for j in range(m):
            h = _mix(h ^ np.float64(rows[i, j]).view(np.uint64))
        out[i] = np.int64(h >> np.uint64(1))
    return out


@njit(**_OPTS)
def _start(x, seed, attempt, sample_lo, sample_hi, state, target):
    n = x.shape[0]
    if attempt == 0:
        for i in range(n):
            x[i] = seed[i]
        return
    for i in range(n):
        lo, hi = sample_lo[i], sample_hi[i]
        if lo < hi:
            x[i] = lo + (hi - lo) * uniform01(state, target, attempt, i)
        else:
            x[i] = seed[i]


@njit(**_OPTS)
def _errors(err, w):
    """(position error, rotation error) over the axes with a positive weight."""
    ep = 0.0
    er = 0.0
    for r in range(3):
        if w[r] > 0.0:
            ep += err[r] * err[r]
        if w[3 + r] > 0.0:
            er += err[3 + r] * err[3 + r]
    return math.sqrt(ep), math.sqrt(er)


#: chains with more variables than this solve the LM step in its 6 x 6 (task-space) form
DUAL_ABOVE = 8


@njit(**_OPTS)
def _lm_step(Je, err, w, lam, H, g, dx):
    """dx <- -(Je^T W Je + lam I)^-1 Je^T W e, by Cholesky; False if the system is not positive
    definite.

    Up to DUAL_ABOVE variables the n x n normal equations are solved. Above, the same step in its
    task-space form, dx = -A^T (A A^T + lam I)^-1 b with A = W^1/2 Je and b = W^1/2 e (the
    push-through identity (A^T A + lam I)^-1 A^T = A^T (A A^T + lam I)^-1): a 6 x 6 system, so a
    chain of 1,000 joints costs O(n) per iteration, not O(n^2). ``H`` is (n, n) or (6, 6), ``g``
    (n,) or (6,).
    """
    n = Je.shape[1]
    if n > DUAL_ABOVE:
        for a in range(6):
            for b in range(a + 1):
                s = 0.0
                for c in range(n):
                    s += Je[a, c] * Je[b, c]
                H[a, b] = math.sqrt(w[a] * w[b]) * s
            H[a, a] += lam
            g[a] = -math.sqrt(w[a]) * err[a]
        y = np.empty(6)
        if not cholesky_solve(H, 6, g, y):
            return False
        for c in range(n):
            s = 0.0
            for r in range(6):
                s += Je[r, c] * math.sqrt(w[r]) * y[r]
            dx[c] = s
        return True
    for a in range(n):
        s = 0.0
        for r in range(6):
            s += Je[r, a] * w[r] * err[r]
        g[a] = -s
        for b in range(a + 1):
            s = 0.0
            for r in range(6):
                s += Je[r, a] * w[r] * Je[r, b]
            H[a, b] = s
        H[a, a] += lam
    return cholesky_solve(H, n, g, dx)


@njit(**_OPTS)
def _newton_step(Je, err, w, dx):
    """dx <- -pinv(W^1/2 Je) W^1/2 e with singular values below 1e-5 treated as zero."""
    n = Je.shape[1]
    A = np.empty((6, n))
    b = np.empty(6)
    for r in range(6):
        s = math.sqrt(w[r])
        b[r] = s * err[r]
        for c in range(n):
            A[r, c] = s * Je[r, c]
    U, S, Vt = np.linalg.svd(A, full_matrices=False)
    for c in range(n):
        dx[c] = 0.0
    for k in range(S.shape[0]):
        if S[k] < 1e-5:
            continue
        s = 0.0
        for r in range(6):
            s += U[r, k] * b[r]
        s /= S[k]
        for c in range(n):
            dx[c] -= Vt[k, c] * s
    return True


@njit(**_OPTS)
def _attempt(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, lower, upper, method,
             tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, R, p, axes_w, points_w, tmp, J, Je, err, H, g, dx):
    """Iterate from x (in place). Returns (converged, iterations, position error, rotation error)."""
    n = x.shape[0]
    best = np.inf
    best_it = 0
    ep = np.inf
    er = np.inf
    steps = 0
    for it in range(max_iter + 1):
        chain_fk(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, R, p, axes_w, points_w, tmp)
        chain_jacobian(p, kind, var, mult, axes_w, points_w, J)
        pose_error(R, p, Rt, pt, J, err, Je, tmp)
        ep, er = _errors(err, w)
        if ep <= 0.5 * tol_p and er <= 0.5 * tol_r:
            return True, it, ep, er
        if it == max_iter:
            break
        E = 0.0
        for r in range(6):
            E += 0.5 * w[r] * err[r] * err[r]
        if E < 0.99 * best:
            best = E
            best_it = it
        elif it - best_it >= stall:
            break
        if method == 1:
            _newton_step(Je, err, w, dx)
        else:
            if not _lm_step(Je, err, w, lam_scale * E + lam_bias, H, g, dx):
                break
            # variables on a bound that the step pushes outward are held there: solve again without them
            # (an active set), so that clamping does not bend the step of the others
            held = False
            for i in range(n):
                if (x[i] <= lower[i] and dx[i] < 0.0) or (x[i] >= upper[i] and dx[i] > 0.0):
                    held = True
                    for r in range(6):
                        Je[r, i] = 0.0
            if held and not _lm_step(Je, err, w, lam_scale * E + lam_bias, H, g, dx):
                break
        steps += 1
        for i in range(n):
            v = x[i] + dx[i]
            if v < lower[i]:
                v = lower[i]
            elif v > upper[i]:
                v = upper[i]
            x[i] = v
    return False, steps, ep, er


@njit(**_OPTS)
def _work(E, n):
    m = 6 if n > DUAL_ABOVE else n   # the size of the LM system (see _lm_step)
    return (np.empty((3, 3)), np.empty(3), np.empty((E, 3)), np.empty((E, 3)), np.empty((3, 3)),
            np.empty((6, n)), np.empty((6, n)), np.empty(6), np.empty((m, m)), np.empty(max(m, n)), np.empty(n))


@njit(**_OPTS)
def _first(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, seed, lower, upper,
           sample_lo, sample_hi, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, a0, a1, state, target):
    """Attempts a0 .. a1-1 until one converges; x holds its answer, else the end of the attempt
    that came closest. Returns (attempt that converged or -1, total iterations, position error,
    rotation error) of what x holds."""
    n = x.shape[0]
    R, p, axes_w, points_w, tmp, J, Je, err, H, g, dx = _work(kind.shape[0], n)
    best = np.empty(n)
    total = 0
    best_p = np.inf
    best_r = np.inf
    best_score = np.inf
    for attempt in range(a0, a1):
        _start(x, seed, attempt, sample_lo, sample_hi, state, target)
        ok, it, ep, er = _attempt(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, lower,
                                  upper, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, R, p, axes_w,
                                  points_w, tmp, J, Je, err, H, g, dx)
        total += it
        if ok:
            return attempt, total, ep, er
        score = ep / tol_p + er / tol_r
        if score < best_score:
            best_score, best_p, best_r = score, ep, er
            for i in range(n):
                best[i] = x[i]
    for i in range(n):
        x[i] = best[i]
    return -1, total, best_p, best_r


@njit(**_OPTS)
def solve_first(pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, seed, lower, upper,
                sample_lo, sample_hi, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, a0, a1, state, target,
                x_out):
    """One target: x_out [n] <- the first converged attempt in a0 .. a1-1 (see _first)."""
    return _first(x_out, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, seed, lower, upper,
                  sample_lo, sample_hi, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, a0, a1, state,
                  target)


@njit(**_OPTS)
def solve_batch(lo, hi, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, seeds, lower, upper,
                sample_lo, sample_hi, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, a0, a1, state,
                targets, active, x_out, attempt_out, iters_out, err_out):
    """Targets lo .. hi-1 of N: for each i with active[i], attempts a0 .. a1-1 on target i (targets
    are independent: robokin._threads runs ranges of them on several threads).

    Rt [N, 3, 3], pt [N, 3], seeds [N, n]; targets [N] the target numbers that key the random
    restarts. Writes x_out [N, n], attempt_out [N] (-1: none converged), adds to iters_out [N], and
    err_out [N, 2] (position, rotation) of the converged or best attempt.
    """
    n = seeds.shape[1]
    for i in range(lo, hi):
        if not active[i]:
            continue
        x = np.empty(n)
        a, it, ep, er = _first(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt[i], pt[i], w, seeds[i],
                               lower, upper, sample_lo, sample_hi, method, tol_p, tol_r, max_iter, stall, lam_scale,
                               lam_bias, a0, a1, state, targets[i])
        x_out[i, :] = x
        attempt_out[i] = a
        iters_out[i] += it
        err_out[i, 0] = ep
        err_out[i, 1] = er


@njit(**_OPTS)
def solve_all(pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, seed, lower, upper,
              sample_lo, sample_hi, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, a0, a1, state, target,
              xs_out, ok_out):
    """One target, every attempt a0 .. a1-1 run to its end: xs_out [a1 - a0, n], ok_out [a1 - a0].
    Returns the total iterations."""
    n = seed.shape[0]
    R, p, axes_w, points_w, tmp, J, Je, err, H, g, dx = _work(kind.shape[0], n)
    x = np.empty(n)
    total = 0
    for k in range(a1 - a0):
        _start(x, seed, a0 + k, sample_lo, sample_hi, state, target)
        ok, it, ep, er = _attempt(x, pre, pre_kind, kind, axis, axis_code, var, mult, off, Rt, pt, w, lower,
                                  upper, method, tol_p, tol_r, max_iter, stall, lam_scale, lam_bias, R, p, axes_w,
                                  points_w, tmp, J, Je, err, H, g, dx)
        total += it
        xs_out[k, :] = x
        ok_out[k] = ok
    return total
