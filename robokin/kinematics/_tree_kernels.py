"""Compiled (numba) FK of every link of the tree, for N configurations in blocks.

The same machine code serves every robot: it walks the arrays of :class:`TreeArrays` (parents,
constant origins, elementary motions), so ``cache=True`` compiles it once per install. Per
configuration each link's frame is composed from its parent's, kept in a small per-thread scratch
array that stays in cache, and written to the output; there is no Python loop and no allocation
per configuration.

    T_world_link = T_world_parent @ C_link @ M_1(v_1) ... M_k(v_k),   v = mult * q[var] + off
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._frame_steps import times_constant, times_motion
from ._sincos import SINCOS_LIMIT, sincos_block

__all__ = ["tree_fk_blocks", "block_count", "tree_fk_one"]

_BLOCK = 64   # configurations per block: a block's frames (L x 12 x 64 doubles) stay in cache


@njit(cache=True, nogil=True, error_model="numpy")
def _frames(q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off, needed,
            F):
    """F [L, 12] <- T_world_link (top 3 rows, row-major) of the links ``needed`` (ascending, the root
    left out; their parents come first) for one configuration q [dof]."""
    for e in range(12):
        F[0, e] = 0.0
    F[0, 0] = F[0, 5] = F[0, 10] = 1.0
    for link in needed:
        P = parent[link]
        r00, r01, r02, p0 = F[P, 0], F[P, 1], F[P, 2], F[P, 3]
        r10, r11, r12, p1 = F[P, 4], F[P, 5], F[P, 6], F[P, 7]
        r20, r21, r22, p2 = F[P, 8], F[P, 9], F[P, 10], F[P, 11]
        k = origin_kind[link]
        if k != 0:
            t0, t1, t2 = origin[link, 0, 3], origin[link, 1, 3], origin[link, 2, 3]
            p0 += r00 * t0 + r01 * t1 + r02 * t2
            p1 += r10 * t0 + r11 * t1 + r12 * t2
            p2 += r20 * t0 + r21 * t1 + r22 * t2
            if k == 2:  # a signed permutation: new column j = sign_j * old column perm_j
                a0, a1, a2 = (r00, r10, r20), (r01, r11, r21), (r02, r12, r22)
                cols = (a0, a1, a2)
                b0, b1, b2 = cols[perm[link, 0]], cols[perm[link, 1]], cols[perm[link, 2]]
                s0, s1, s2 = sign[link, 0], sign[link, 1], sign[link, 2]
                r00, r10, r20 = s0 * b0[0], s0 * b0[1], s0 * b0[2]
                r01, r11, r21 = s1 * b1[0], s1 * b1[1], s1 * b1[2]
                r02, r12, r22 = s2 * b2[0], s2 * b2[1], s2 * b2[2]
            elif k == 3:
                r00, r01, r02, r10, r11, r12, r20, r21, r22 = times_constant(
                    r00, r01, r02, r10, r11, r12, r20, r21, r22, origin[link])
        for m in range(m_start[link], m_end[link]):
            value = mult[m] * q[var[m]] + off[m]
            code = axis_code[m]
            if kind[m] == 0:
                r00, r01, r02, r10, r11, r12, r20, r21, r22 = times_motion(
                    r00, r01, r02, r10, r11, r12, r20, r21, r22, code, math.cos(value), math.sin(value),
                    axis[m, 0], axis[m, 1], axis[m, 2])
            else:
                x, y, z = axis[m, 0], axis[m, 1], axis[m, 2]
                p0 += value * (r00 * x + r01 * y + r02 * z)
                p1 += value * (r10 * x + r11 * y + r12 * z)
                p2 += value * (r20 * x + r21 * y + r22 * z)
        F[link, 0], F[link, 1], F[link, 2], F[link, 3] = r00, r01, r02, p0
        F[link, 4], F[link, 5], F[link, 6], F[link, 7] = r10, r11, r12, p1
        F[link, 8], F[link, 9], F[link, 10], F[link, 11] = r20, r21, r22, p2


@njit(cache=True, nogil=True, error_model="numpy")
def _block(blk, Q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off,
           targets, needed, out):
    """Block ``blk`` of tree_fk_blocks: configurations blk * _BLOCK onwards (see tree_fk_blocks)."""
    N = Q.shape[0]
    L = parent.shape[0]
    K = targets.shape[0]
    n0 = blk * _BLOCK
    nb = min(_BLOCK, N - n0)
    F = np.empty((L, 12, _BLOCK))
    v = np.empty(_BLOCK)
    c = np.empty(_BLOCK)
    s = np.empty(_BLOCK)
    for e in range(12):
        val = 1.0 if e == 0 or e == 5 or e == 10 else 0.0
        for b in range(nb):
            F[0, e, b] = val
    for link in needed:
        P = parent[link]
        G = F[link]
        H = F[P]
        for e in range(12):
            for b in range(nb):
                G[e, b] = H[e, b]
        k = origin_kind[link]
        if k != 0:
            o0, o1, o2 = origin[link, 0, 3], origin[link, 1, 3], origin[link, 2, 3]
            for r in range(3):
                for b in range(nb):
                    G[4 * r + 3, b] += G[4 * r, b] * o0 + G[4 * r + 1, b] * o1 + G[4 * r + 2, b] * o2
            if k == 2:
                p0, p1, p2 = perm[link, 0], perm[link, 1], perm[link, 2]
                s0, s1, s2 = sign[link, 0], sign[link, 1], sign[link, 2]
                for r in range(3):
                    for b in range(nb):
                        a0 = G[4 * r + p0, b]
                        a1 = G[4 * r + p1, b]
                        a2 = G[4 * r + p2, b]
                        G[4 * r, b] = s0 * a0
                        G[4 * r + 1, b] = s1 * a1
                        G[4 * r + 2, b] = s2 * a2
            elif k == 3:
                c00, c01, c02 = origin[link, 0, 0], origin[link, 0, 1], origin[link, 0, 2]
                c10, c11, c12 = origin[link, 1, 0], origin[link, 1, 1], origin[link, 1, 2]
                c20, c21, c22 = origin[link, 2, 0], origin[link, 2, 1], origin[link, 2, 2]
                for r in range(3):
                    for b in range(nb):
                        a0 = G[4 * r, b]
                        a1 = G[4 * r + 1, b]
                        a2 = G[4 * r + 2, b]
                        G[4 * r, b] = a0 * c00 + a1 * c10 + a2 * c20
                        G[4 * r + 1, b] = a0 * c01 + a1 * c11 + a2 * c21
                        G[4 * r + 2, b] = a0 * c02 + a1 * c12 + a2 * c22
        for m in range(m_start[link], m_end[link]):
            mu, of, vi = mult[m], off[m], var[m]
            big = 0.0
            for b in range(nb):
                v[b] = mu * Q[n0 + b, vi] + of
                big = max(big, abs(v[b]))
            code = axis_code[m]
            if kind[m] == 0:
                if big < SINCOS_LIMIT:
                    sincos_block(v, c, s, nb)
                else:
                    for b in range(nb):
                        c[b], s[b] = math.cos(v[b]), math.sin(v[b])
                if code >= 3 and code < 6:
                    for b in range(nb):
                        s[b] = -s[b]
                    code -= 3
                if code < 3:
                    i = (code + 1) % 3
                    j = (code + 2) % 3
                    for r in range(3):
                        for b in range(nb):
                            a = G[4 * r + i, b]
                            bb = G[4 * r + j, b]
                            G[4 * r + i, b] = c[b] * a + s[b] * bb
                            G[4 * r + j, b] = c[b] * bb - s[b] * a
                else:  # Rodrigues: R <- R (c I + s [k]x + (1 - c) k k^T)
                    x, y, z = axis[m, 0], axis[m, 1], axis[m, 2]
                    for r in range(3):
                        for b in range(nb):
                            cb, sb = c[b], s[b]
                            o = 1.0 - cb
                            a0 = G[4 * r, b]
                            a1 = G[4 * r + 1, b]
                            a2 = G[4 * r + 2, b]
                            G[4 * r, b] = (a0 * (cb + o * x * x) + a1 * (o * x * y + sb * z)
                                           + a2 * (o * x * z - sb * y))
                            G[4 * r + 1, b] = (a0 * (o * x * y - sb * z) + a1 * (cb + o * y * y)
                                               + a2 * (o * y * z + sb * x))
                            G[4 * r + 2, b] = (a0 * (o * x * z + sb * y) + a1 * (o * y * z - sb * x)
                                               + a2 * (cb + o * z * z))
            else:
                x, y, z = axis[m, 0], axis[m, 1], axis[m, 2]
                for r in range(3):
                    for b in range(nb):
                        G[4 * r + 3, b] += v[b] * (G[4 * r, b] * x + G[4 * r + 1, b] * y + G[4 * r + 2, b] * z)
    for kk in range(K):
        t = targets[kk]
        for b in range(nb):
            n = n0 + b
            for e in range(12):
                out[kk, n, e // 4, e % 4] = F[t, e, b]
            out[kk, n, 3, 0] = 0.0
            out[kk, n, 3, 1] = 0.0
            out[kk, n, 3, 2] = 0.0
            out[kk, n, 3, 3] = 1.0


@njit(cache=True, nogil=True, error_model="numpy")
def tree_fk_blocks(lo, hi, Q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var,
                   mult, off, targets, needed, out):
    """out [K, N, 4, 4] <- T_world_link of the target links (``targets`` [K] link indices) for the
    configurations of Q [N, dof] in blocks lo .. hi-1 of _BLOCK (see :func:`block_count`);
    ``needed`` lists the targets' ancestries (see _frames).

    Structure of arrays: within a block every frame entry is a row of _BLOCK values, and each step
    of the tree walk is a loop over the block with no branch inside, which the compiler vectorises
    (sin and cos included, see _sincos). Blocks are independent: robokin._threads runs ranges of
    them on several threads.
    """
    for blk in range(lo, hi):
        _block(blk, Q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off,
               targets, needed, out)


def block_count(configurations: int) -> int:
    """The blocks of tree_fk_blocks that cover ``configurations`` configurations."""
    return (configurations + _BLOCK - 1) // _BLOCK


@njit(cache=True, nogil=True, error_model="numpy")
def tree_fk_one(q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off,
                targets, needed, out):
    """out [K, 4, 4] <- T_world_link of the target links for one configuration q [dof]."""
    L = parent.shape[0]
    F = np.empty((L, 12))
    _frames(q, parent, origin, origin_kind, perm, sign, m_start, m_end, kind, axis, axis_code, var, mult, off, needed,
            F)
    for k in range(targets.shape[0]):
        t = targets[k]
        for r in range(3):
            for col in range(4):
                out[k, r, col] = F[t, 4 * r + col]
        out[k, 3, 0] = 0.0
        out[k, 3, 1] = 0.0
        out[k, 3, 2] = 0.0
        out[k, 3, 3] = 1.0
