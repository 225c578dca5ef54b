"""What the joint axes alone tell about two chains (see :mod:`._diff_fit` for the model).

The Killing form w_i . w_j and the Klein form w_i . v_j + w_j . v_i of two joint twists are unchanged
by rigid motions; for consecutive joints they do not depend on the joint values either. They give
the relative signs of consecutive joints and the configurations of one chain whose axes are arranged
as the other's at its zero. (The geometry two related chains must share is compared on their
DH-like parameters, :mod:`._diff_params`.)
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterator
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ._diff_fit import ChainFK

__all__ = ["sample_bounds", "sign_choices", "zero_correspondences"]

_INFORMATIVE = 1e-7
_MAX_SIGN_CHOICES = 64
_ALL_PAIRS = 10
_PAIR_WINDOW = 3


def sample_bounds(chain: ChainFK) -> tuple[np.ndarray, np.ndarray]:
    """Where configurations are drawn, (n,) each: angles in [-pi, pi], lengths within the limits
    or [-0.5, 0.5] m."""
    lo = np.where(chain.angular, -math.pi, np.where(np.isfinite(chain.lower), chain.lower, -0.5))
    hi = np.where(chain.angular, math.pi, np.where(np.isfinite(chain.upper), chain.upper, 0.5))
    return lo, hi


def _pair_invariant(J: np.ndarray, i: int, j: int, length: float) -> np.ndarray:
    v_i, w_i, v_j, w_j = J[:3, i], J[3:, i], J[:3, j], J[3:, j]
    both_prismatic = float(np.linalg.norm(w_i)) < 1e-12 and float(np.linalg.norm(w_j)) < 1e-12
    return np.array([w_i @ w_j, (w_i @ v_j + w_j @ v_i) / length, (v_i @ v_j) if both_prismatic else 0.0])


def _relative_signs(A: ChainFK, B: ChainFK, length: float) -> list[int | None]:
    """s_i s_{i+1} for each consecutive pair where the invariants tell it, else None."""
    n = len(A.angular)
    JA, JB = A.jacobian(np.zeros(n)), B.jacobian(np.zeros(n))
    relative: list[int | None] = []
    for i in range(n - 1):
        gA, gB = _pair_invariant(JA, i, i + 1, length), _pair_invariant(JB, i, i + 1, length)
        if np.linalg.norm(gA) > _INFORMATIVE and np.linalg.norm(gB) > _INFORMATIVE and abs(gA @ gB) > _INFORMATIVE:
            relative.append(1 if gA @ gB > 0 else -1)
        else:
            relative.append(None)
    return relative


def sign_choices(A: ChainFK, B: ChainFK, length: float, fixed: dict[int, int] | None = None,
                 limit: int = _MAX_SIGN_CHOICES) -> Iterator[np.ndarray]:
    """Sign vectors consistent with the consecutive-joint invariants and with the signs ``fixed``
    (joint index -> +-1), fewest flips first, at most ``limit`` of them, made one at a time.

    Where the invariants leave a pair's relative sign free the chain splits into segments, each
    free to take either orientation: a choice is the set of segments turned away from their cheaper
    orientation, and the sets are taken in order of the flips they add (a heap over the sorted
    costs), so that the 2^k choices of k free pairs are never built.
    """
    n = len(A.angular)
    if n == 0:
        return
    fixed = fixed or {}
    segments: list[list[int]] = [[0]]
    pattern = [1]
    for i, r in enumerate(_relative_signs(A, B, length)):
        if r is None:
            segments.append([i + 1])
            pattern.append(1)
        else:
            segments[-1].append(i + 1)
            pattern.append(pattern[-1] * r)
    base = np.array(pattern, dtype=float)     # each segment with its first joint at +1
    cheap, extra, free = np.ones(n), [], []
    for seg in segments:
        neg = int(np.sum(base[seg] < 0))
        wanted = {fixed[i] * int(base[i]) for i in seg if i in fixed}
        if len(wanted) > 1:
            return   # the fixed signs contradict the invariants: no relation exists
        orient = wanted.pop() if wanted else (1 if neg <= len(seg) - neg else -1)
        cheap[seg] = orient * base[seg]
        if not any(i in fixed for i in seg):
            extra.append(abs(len(seg) - 2 * neg))
            free.append(seg)
    order = sorted(range(len(free)), key=lambda j: extra[j])
    costs = [extra[j] for j in order]
    heap: list[tuple[int, tuple[int, ...]]] = [(0, ())]
    for _ in range(limit):
        if not heap:
            return
        cost, chosen = heapq.heappop(heap)
        s = cheap.copy()
        for j in chosen:
            s[free[order[j]]] *= -1
        yield s
        last = chosen[-1] if chosen else -1
        if last + 1 < len(costs):   # every subset once: extend by the next, or move the last on
            heapq.heappush(heap, (cost + costs[last + 1], (*chosen, last + 1)))
            if chosen:
                heapq.heappush(heap, (cost - costs[last] + costs[last + 1], (*chosen[:-1], last + 1)))


def _pair_invariants(J: np.ndarray, pairs: np.ndarray, parallel: np.ndarray, length: float) -> np.ndarray:
    """Invariants of joint-twist pairs, J (M, 6, n) -> (M, P, 3): Killing form (or v . v for two
    prismatic joints), Klein form / length, and for pairs parallel in the reference the squared
    distance between the axes / length^2 (0 elsewhere)."""
    v, w = J[:, :3, :], J[:, 3:, :]
    i, j = pairs[:, 0], pairs[:, 1]
    vi, vj, wi, wj = v[:, :, i], v[:, :, j], w[:, :, i], w[:, :, j]
    nwi, nwj = np.linalg.norm(wi, axis=1), np.linalg.norm(wj, axis=1)
    prismatic = (nwi < 1e-12) & (nwj < 1e-12)
    killing = np.where(prismatic, np.sum(vi * vj, axis=1), np.sum(wi * wj, axis=1))
    klein = (np.sum(wi * vj, axis=1) + np.sum(wj * vi, axis=1)) / length
    # points on the axes (relative to the tip origin): (w x v) / |w|^2
    ci = np.cross(wi, vi, axis=1) / np.maximum(nwi, 1e-300)[:, None, :] ** 2
    cj = np.cross(wj, vj, axis=1) / np.maximum(nwj, 1e-300)[:, None, :] ** 2
    ui = wi / np.maximum(nwi, 1e-300)[:, None, :]
    d2 = np.sum(np.cross(cj - ci, ui, axis=1) ** 2, axis=1) / length ** 2
    return np.stack([killing, klein, np.where(parallel[None, :], d2, 0.0)], axis=-1)


def zero_correspondences(A: ChainFK, J_B0: np.ndarray, signs: np.ndarray, length: float,
                          rng: np.random.Generator, starts: int = 24, iterations: int = 40) -> list[np.ndarray]:
    """Configurations q* of A whose joint axes are arranged as B's at p = 0 (given the signs), i.e.
    the candidates for p = 0 <-> q = q*, best first. Damped Gauss-Newton on the pair invariants from
    many starts at once (one batched Jacobian call per iteration); q*_1 and q*_n do not move any
    axis relative to the others, so they stay 0. Every pair of joints is matched on chains of up to
    ``_ALL_PAIRS`` joints, pairs at most ``_PAIR_WINDOW`` apart on longer ones (the pairs grow as n,
    not n^2: a necessary condition still, and each candidate is verified by the fit)."""
    n = len(A.angular)
    window = n if n <= _ALL_PAIRS else _PAIR_WINDOW
    pairs = np.array([(i, j) for i in range(n) for j in range(i + 1, min(n, i + window + 1))],
                     dtype=np.int64).reshape(-1, 2)
    if n < 3:
        return [np.zeros(n)]
    w = J_B0[3:]
    unit = w / np.maximum(np.linalg.norm(w, axis=0), 1e-300)
    rotary = np.linalg.norm(w, axis=0) > 1e-12
    parallel = np.array([rotary[i] and rotary[j] and abs(abs(float(unit[:, i] @ unit[:, j])) - 1.0) < 1e-9
                         for i, j in pairs], dtype=bool)
    sign_pairs = (signs[pairs[:, 0]] * signs[pairs[:, 1]])[:, None] * np.array([1.0, 1.0, 0.0])[None, :]
    sign_pairs[:, 2] = 1.0
    target = (_pair_invariants(J_B0[None], pairs, parallel, length)[0] * sign_pairs).ravel()
    mid = np.arange(1, n - 1)
    k = len(mid)
    X = np.zeros((starts, n))
    lo, hi = sample_bounds(A)
    X[1:, mid] = rng.uniform(lo[mid], hi[mid], (starts - 1, k))
    h = 1e-7
    lam = np.full(starts, 1e-3)
    cost = None
    for _ in range(iterations):
        probe = np.repeat(X[:, None, :], k + 1, axis=1)
        probe[:, 1:, mid] += h * np.eye(k)[None]
        inv = _pair_invariants(A.jacobian(probe.reshape(-1, n)), pairs, parallel, length).reshape(starts, k + 1, -1)
        r = inv[:, 0] - target
        Jr = np.swapaxes((inv[:, 1:] - inv[:, :1]) / h, 1, 2)          # (starts, P, k)
        cost = np.sum(r * r, axis=1)
        H = np.swapaxes(Jr, 1, 2) @ Jr
        g = np.einsum("spk,sp->sk", Jr, r)
        step = -np.linalg.solve(H + lam[:, None, None] * np.eye(k)[None], g[..., None])[..., 0]
        trial = X.copy()
        trial[:, mid] += step
        t_inv = _pair_invariants(A.jacobian(trial), pairs, parallel, length).reshape(starts, -1)
        t_cost = np.sum((t_inv - target) ** 2, axis=1)
        better = t_cost < cost
        X[better] = trial[better]
        lam = np.where(better, lam * 0.3, lam * 10.0)
        if np.any(np.minimum(t_cost, cost) < 1e-22):
            break   # one start has converged: the candidates are taken one at a time anyway
    final = np.sum((_pair_invariants(A.jacobian(X), pairs, parallel, length).reshape(starts, -1) - target) ** 2, 1)
    order = np.argsort(final, kind="stable")
    kept: list[np.ndarray] = []
    for s in order:
        if final[s] > 1e-16:
            break
        if all(np.abs(np.remainder(X[s] - other + math.pi, 2 * math.pi) - math.pi).max() > 1e-6 for other in kept):
            kept.append(X[s])
    return kept
