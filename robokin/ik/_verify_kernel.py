"""Compiled residuals of candidate poses against their targets (the verification's arithmetic)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..kinematics._chain_kernels import rotation_log

__all__ = ["pose_residuals"]


@njit(cache=True, nogil=True, error_model="numpy")
def pose_residuals(T_tip, T_base, relative, Rt, pt, w, pos, rot):
    """pos [M], rot [M] <- ||R_t^T (p - p_t)|| and ||log(R_t^T R)|| over the axes with w > 0, where
    (R, p) is T_base^-1 T_tip when ``relative`` (else T_tip); T_tip, T_base [M, 4, 4] world poses,
    Rt [M, 3, 3], pt [M, 3] targets in the base frame, w [6] weights in the target frame."""
    E = np.empty((3, 3))
    rv = np.empty(3)
    for m in range(T_tip.shape[0]):
        R = np.empty((3, 3))
        p = np.empty(3)
        if relative:
            for i in range(3):
                p[i] = 0.0
                for k in range(3):
                    p[i] += T_base[m, k, i] * (T_tip[m, k, 3] - T_base[m, k, 3])
                    R[i, k] = (T_base[m, 0, i] * T_tip[m, 0, k] + T_base[m, 1, i] * T_tip[m, 1, k]
                               + T_base[m, 2, i] * T_tip[m, 2, k])
        else:
            for i in range(3):
                p[i] = T_tip[m, i, 3]
                for k in range(3):
                    R[i, k] = T_tip[m, i, k]
        d0, d1, d2 = p[0] - pt[m, 0], p[1] - pt[m, 1], p[2] - pt[m, 2]
        e_pos = 0.0
        for i in range(3):
            di = Rt[m, 0, i] * d0 + Rt[m, 1, i] * d1 + Rt[m, 2, i] * d2
            if w[i] > 0.0:
                e_pos += di * di
            for k in range(3):
                E[i, k] = Rt[m, 0, i] * R[0, k] + Rt[m, 1, i] * R[1, k] + Rt[m, 2, i] * R[2, k]
        rotation_log(E, rv)
        e_rot = 0.0
        for i in range(3):
            if w[3 + i] > 0.0:
                e_rot += rv[i] * rv[i]
        pos[m] = math.sqrt(e_pos)
        rot[m] = math.sqrt(e_rot)


@njit(cache=True, nogil=True)
def keep_distinct(xs, ok, tol, keep):
    """keep [N, K] <- the greedy dedup of each target's sorted candidates xs [N, K, n]: candidate k is
    kept when ``ok[i, k]`` and it is farther than ``tol`` in some variable from every candidate kept
    before it. O(K * kept * n) per target, no pairwise table."""
    N, K, n = xs.shape
    kept = np.empty(K, dtype=np.int64)
    for i in range(N):
        count = 0
        for k in range(K):
            keep[i, k] = False
            if not ok[i, k]:
                continue
            duplicate = False
            for c in range(count):
                j = kept[c]
                far = False
                for v in range(n):
                    if abs(xs[i, k, v] - xs[i, j, v]) > tol:
                        far = True
                        break
                if not far:
                    duplicate = True
                    break
            if not duplicate:
                keep[i, k] = True
                kept[count] = k
                count += 1
