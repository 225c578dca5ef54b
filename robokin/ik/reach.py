"""The reach bound a failed IK target's reason quotes: how far from the base origin the tip can get.

Rotating about an axis moves no point of that axis, so the distance between a point c_e on the axis
of rotation e and a point c_f on the next one's axis never changes (both are fixed in the link
between them). For any choice of such points, by the triangle inequality,

    |p_tip - O| <= |c_1 - O| + sum |c_{k+1} - c_k| + |p_tip - c_last|,

each term constant over the configurations. Sliding the points along their axes makes the bound
tight (the sum of the chain's common normals, where a sum of joint origins would also count offsets
along the axes): a convex minimisation, and any point of it is a bound, so the answer is one even if
the minimiser stops early. Prismatic joints: see :func:`_bound`; inf for an unbounded one.
"""

from __future__ import annotations

import itertools
import math
import weakref
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..kinematics.chain import Chain

__all__ = ["reach_bound"]


def reach_bound(ch: Chain, lower: np.ndarray, upper: np.ndarray) -> float:
    """The bound [m] for chain ``ch`` with variable limits lower, upper (n,): one minimisation per
    chain and limits, however many failed targets quote it."""
    key = (lower.tobytes(), upper.tobytes())
    known = _REACH.setdefault(ch, {})
    if key not in known:
        known[key] = _bound(ch, lower, upper)
    return known[key]


#: reach bounds by chain, then by limits
_REACH: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


#: prismatic motions up to this many are bounded at every corner of their ranges; beyond, by their spans
_REACH_CORNERS = 4


def _bound(ch: Chain, lower: np.ndarray, upper: np.ndarray) -> float:
    """The bound is convex in the prismatic values (a minimum over the
    sliding points of a sum of norms of affine functions), so its largest value over their ranges
    is at a corner: every corner is tried for up to _REACH_CORNERS prismatic motions; with more,
    each range is added whole (also a bound, looser)."""
    prismatic = [e for e in range(len(ch.kind)) if ch.kind[e] == 1]
    ranges = []
    for e in prismatic:
        v = ch.var[e]
        ends = (ch.mult[e] * lower[v] + ch.off[e], ch.mult[e] * upper[v] + ch.off[e])
        if not all(math.isfinite(x) for x in ends):
            return math.inf
        ranges.append(ends)
    if len(prismatic) > _REACH_CORNERS:
        spans = sum(max(abs(lo), abs(hi)) for lo, hi in ranges)
        return _revolute_bound(ch, {e: 0.0 for e in prismatic}) + spans
    corners = itertools.product(*ranges) if prismatic else [()]
    return max(_revolute_bound(ch, dict(zip(prismatic, corner))) for corner in corners)


def _revolute_bound(ch: Chain, shift: dict[int, float]) -> float:
    """The bound for the prismatic motions held at ``shift`` (motion -> value)."""
    T = np.eye(4)
    points, dirs = [], []
    for e in range(len(ch.kind)):
        C = np.eye(4)
        C[:3, :] = ch.pre[e]
        T = T @ C
        if ch.kind[e] == 1:
            M = np.eye(4)
            M[:3, 3] = shift[e] * ch.axis[e]
            T = T @ M
        else:
            points.append(T[:3, 3].copy())
            dirs.append(T[:3, :3] @ ch.axis[e])
    C = np.eye(4)
    C[:3, :] = ch.pre[len(ch.kind)]
    tip = (T @ C)[:3, 3]
    if not points:
        return float(np.linalg.norm(tip))
    P, U = np.array(points), np.array(dirs)

    def length(t: np.ndarray, eps: float = 0.0) -> tuple[float, np.ndarray]:
        """The bound at sliding points t, with each leg's norm smoothed by eps (a leg of length
        0, an axis through the tip, is where a sum of norms has a kink the minimiser stalls on)."""
        c = P + t[:, None] * U
        legs = np.concatenate([c[:1], np.diff(c, axis=0), (tip - c[-1])[None]])   # O -> c_1 -> ... -> tip
        norms = np.sqrt(np.einsum("ki,ki->k", legs, legs) + eps * eps)
        unit = legs / np.where(norms > 0, norms, 1.0)[:, None]
        grad = np.einsum("ki,ki->k", unit[:-1] - unit[1:], U)   # d/dt_k of |c_k - c_{k-1}| + |c_{k+1} - c_k|
        return float(norms.sum()), grad

    best = length(np.zeros(len(P)))[0]
    try:
        from scipy.optimize import minimize

        found = minimize(length, np.zeros(len(P)), args=(1e-6 * (1.0 + best),), jac=True, method="L-BFGS-B",
                         options={"maxiter": max(20, min(500, 20_000 // len(P)))})   # a long chain: fewer
        best = min(best, length(np.asarray(found.x, dtype=float))[0])   # the exact norms: a bound
    except (ImportError, ValueError, FloatingPointError):
        pass
    return best
