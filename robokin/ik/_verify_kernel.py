"""The verification's arithmetic, compiled: candidates wrapped, checked against the limits, put through
the tree FK and measured against their targets; and the greedy deduplication of solutions."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..kinematics._chain_kernels import rotation_log
from ..kinematics._tree_kernels import _frames

__all__ = ["check_range", "choose_one", "choose_batch"]


@njit(cache=True, nogil=True, error_model="numpy")
def _pose_error(F, tip, base, Rt, pt, w, R, p, E, rv):
    """(position, rotation) error of link ``tip`` relative to link ``base`` (0: the root) in the
    frames F [L, 12] against the target (Rt [3, 3], pt [3]) in the base frame, over the axes of
    the target frame whose weight w [6] is positive: ||R_t^T (p - p_t)||, ||log(R_t^T R)||.
    R [3, 3], p [3], E [3, 3], rv [3] are scratch."""
    if base != 0:
        for i in range(3):
            p[i] = 0.0
            for k in range(3):
                p[i] += F[base, 4 * k + i] * (F[tip, 4 * k + 3] - F[base, 4 * k + 3])
                R[i, k] = (F[base, i] * F[tip, k] + F[base, 4 + i] * F[tip, 4 + k]
                           + F[base, 8 + i] * F[tip, 8 + k])
    else:
        for i in range(3):
            p[i] = F[tip, 4 * i + 3]
            for k in range(3):
                R[i, k] = F[tip, 4 * i + k]
    d0, d1, d2 = p[0] - pt[0], p[1] - pt[1], p[2] - pt[2]
    e_pos = 0.0
    for i in range(3):
        di = Rt[0, i] * d0 + Rt[1, i] * d1 + Rt[2, i] * d2
        if w[i] > 0.0:
            e_pos += di * di
        for k in range(3):
            E[i, k] = Rt[0, i] * R[0, k] + Rt[1, i] * R[1, k] + Rt[2, i] * R[2, k]
    rotation_log(E, rv)
    e_rot = 0.0
    for i in range(3):
        if w[3 + i] > 0.0:
            e_rot += rv[i] * rv[i]
    return math.sqrt(e_pos), math.sqrt(e_rot)


@njit(cache=True, nogil=True, error_model="numpy")
def check_range(lo_m, hi_m, X, target, seed_chain, q_seed, variables, continuous, lower, upper, slack,
                parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off,
                tip, base, needed, R_target, p_target, w, tol_pos, tol_rot, x_out, in_limits, pos, rot, ok):
    """Check candidates lo_m .. hi_m-1 of X [M, n], of targets ``target`` [M]: continuous joints
    wrapped to within pi of the seed, the limits checked (with ``slack``) and then clamped onto, the
    full configuration (the target's seed row of q_seed with the chain's ``variables`` set) through
    the tree FK of the links ``needed``, and the errors of ``tip`` relative to ``base`` against the
    target. Writes rows lo_m .. hi_m-1 of x_out [M, n], in_limits, pos, rot and ok (within limits and
    both tolerances) [M]. Candidates are independent: ranges of them run on several threads."""
    F = np.empty((parent.shape[0], 12))
    q = np.empty(q_seed.shape[1])
    R = np.empty((3, 3))
    p = np.empty(3)
    E = np.empty((3, 3))
    rv = np.empty(3)
    n = X.shape[1]
    two_pi = 2.0 * math.pi
    for m in range(lo_m, hi_m):
        t = target[m]
        inside = True
        for j in range(q.shape[0]):
            q[j] = q_seed[t, j]
        for j in range(n):
            x = X[m, j]
            if continuous[j]:   # to within pi of the seed
                ref = seed_chain[t, j]
                x = ref + (x - ref + math.pi) % two_pi - math.pi
            if x < lower[j] - slack or x > upper[j] + slack:
                inside = False
            x = min(max(x, lower[j]), upper[j])
            x_out[m, j] = x
            q[variables[j]] = x
        _frames(q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off,
                needed, F)
        e_pos, e_rot = _pose_error(F, tip, base, R_target[t], p_target[t], w, R, p, E, rv)
        in_limits[m] = inside
        pos[m] = e_pos
        rot[m] = e_rot
        ok[m] = inside and e_pos <= tol_pos and e_rot <= tol_rot


@njit(cache=True, nogil=True)
def choose_one(x, ok, in_limits, pos, rot, seed, tol_pos, tol_rot, all_solutions, tol, idx):
    """One target's checked candidates x [K, n] -> (count, pick): idx[:count] <- the solutions (``ok``)
    nearest the seed first (a stable order), without duplicates when ``all_solutions`` (a solution is
    kept when it is farther than ``tol`` in some variable from every solution kept before it), else
    only the nearest; ``pick`` the chosen candidate: the nearest solution, or
    without one the candidate within the limits with the least pos / tol_pos + rot / tol_rot (-1:
    none is within the limits)."""
    K, n = x.shape
    dist = np.empty(K)
    count = 0
    for k in range(K):
        if ok[k]:
            d = 0.0
            for v in range(n):
                e = x[k, v] - seed[v]
                d += e * e
            # insertion into the sorted prefix, after equal distances (stable)
            j = count
            while j > 0 and dist[j - 1] > d:
                dist[j] = dist[j - 1]
                idx[j] = idx[j - 1]
                j -= 1
            dist[j] = d
            idx[j] = k
            count += 1
    if count > 0:
        if not all_solutions:
            return 1, idx[0]
        kept = 0
        for a in range(count):
            k = idx[a]
            duplicate = False
            for b in range(kept):
                j = idx[b]
                far = False
                for v in range(n):
                    if abs(x[k, v] - x[j, v]) > tol:
                        far = True
                        break
                if not far:
                    duplicate = True
                    break
            if not duplicate:
                idx[kept] = k
                kept += 1
        return kept, idx[0]
    pick = -1
    best = np.inf
    for k in range(K):
        if in_limits[k]:
            score = pos[k] / tol_pos + rot[k] / tol_rot
            if score < best:
                best = score
                pick = k
    return 0, pick


@njit(cache=True, nogil=True)
def choose_batch(x, ok, in_limits, pos, rot, seeds, tol_pos, tol_rot, all_solutions, tol, idx, count, pick):
    """choose_one for every target: x [N, K, n] and its checks [N, K], seeds [N, n] -> idx [N, K] (the
    kept candidates first, the rest 0), count [N], pick [N]."""
    for i in range(x.shape[0]):
        c, p = choose_one(x[i], ok[i], in_limits[i], pos[i], rot[i], seeds[i], tol_pos, tol_rot, all_solutions,
                          tol, idx[i])
        for k in range(c, idx.shape[1]):
            idx[i, k] = 0
        count[i] = c
        pick[i] = p
