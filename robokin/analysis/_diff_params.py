"""The DH-like parameters of a serial chain, read from its joint axes at the zero configuration.

Each elementary motion of the chain (one per revolute or prismatic joint) is a directed line: its
axis, through a point of the axis (a prismatic joint's line is put through the point where the
previous common normal meets the previous line: only its direction is physical). With line 0 the
base frame's z axis and line E+1 the tip frame's z axis, consecutive lines k, k+1 have a common
normal x_k, and the chain at zero is, as in Craig's modified DH with a base and a tool row,

    T_base_tip = prod_{k=0..E} [Rz(theta_k) Tz(d_k) Tx(a_k) Rx(alpha_k)]  Rz(theta_{E+1}) Tz(d_{E+1})

with, per line k (in the units of the file: m and rad):

    d_k       offset along line k, from where normal k-1 meets it to where normal k leaves it
    theta_k   zero angle about line k, from normal k-1 to normal k (normal -1: the base's x)
    a_k       distance across, from line k to line k+1 along normal k (signed along x_k)
    alpha_k   twist about x_k, from line k to line k+1, in [0, pi]

and a joint's value adds to its theta (revolute) or its d (prismatic). Normal k is x_k = z_k x z_{k+1}
where the lines are not parallel. Where they are parallel, it is the perpendicular from the point
where normal k-1 met line k, so the offset along parallel axes is carried to the next axis that
is not parallel (UR's d4 = shoulder, elbow and wrist offsets together), except to the tip: the
last line's offset goes to the last joint (UR's d6, not the tool), the tool row then being 0.

d, theta, a and alpha are signed by the directions of the axes as each file writes them. A flipped
axis turns d into -d, theta into -theta or theta + pi and alpha into pi - alpha: :func:`folded`
gives the values that no axis direction changes, which is what two descriptions are compared on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..kinematics.chain import Chain

__all__ = ["ChainLines", "DHParameters", "chain_lines", "dh_parameters", "folded", "invariant", "variable_line",
           "PARALLEL"]

#: |z_k x z_{k+1}| below which two lines are taken as parallel
PARALLEL = 1e-9
_WELL_PLACED = 1e-3


@dataclass(frozen=True)
class ChainLines:
    """A chain's motion axes at the zero configuration, in the base frame.

    Attributes:
        axes: unit directions, shape (E, 3). points: a point of each axis [m], shape (E, 3) (a
            prismatic motion's point is that of the frame it acts in: only its direction matters).
        revolute: True for rotations, shape (E,). variables: the chain variable of each, shape (E,).
        multipliers: value = multiplier * variable + offset (1 but for mimic joints), shape (E,).
        joints: the URDF joint of each motion. T_tip: T_base_tip at zero, shape (4, 4).
    """

    axes: np.ndarray
    points: np.ndarray
    revolute: np.ndarray
    variables: np.ndarray
    multipliers: np.ndarray
    joints: tuple[str, ...]
    T_tip: np.ndarray


@dataclass(frozen=True)
class DHParameters:
    """Per line k = 0 (base z), 1..E (the motions), E+1 (tip z): d and theta, shape (E + 2,); per
    normal k = 0..E: a and alpha, shape (E + 1,). Metres and radians, as in the module docstring."""

    d: np.ndarray
    theta: np.ndarray
    a: np.ndarray
    alpha: np.ndarray


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def chain_lines(chain: Chain) -> ChainLines:
    """The motion axes of ``chain`` at q = 0 (each motion at its offset), in O(E) from its arrays."""
    E = len(chain.kind)
    axes, points = np.zeros((E, 3)), np.zeros((E, 3))
    R, p = np.eye(3), np.zeros(3)
    for e in range(E):
        C = chain.pre[e]
        p = p + R @ C[:, 3]
        R = R @ C[:, :3]
        axes[e], points[e] = R @ chain.axis[e], p
        value = float(chain.off[e])
        if chain.kind[e] == 0:
            R = R @ _rotation(chain.axis[e], value)
        else:
            p = p + value * axes[e]
    C = chain.pre[E]
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R @ C[:, :3], p + R @ C[:, 3]
    return ChainLines(axes, points, chain.kind == 0, chain.var.copy(), chain.mult.copy(), tuple(chain.joints), T)


def _cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """u x v of two 3-vectors (np.cross costs ~100x more on single vectors)."""
    return np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]])


def _closest(c1: np.ndarray, w1: np.ndarray, c2: np.ndarray, w2: np.ndarray, cross: np.ndarray,
             s2: float) -> tuple[np.ndarray, np.ndarray]:
    """The feet of the common normal of two non-parallel lines (point, unit direction)."""
    gap = c2 - c1
    t1 = float(_cross(gap, w2) @ cross) / s2
    t2 = float(_cross(gap, w1) @ cross) / s2
    return c1 + t1 * w1, c2 + t2 * w2


def _angle_about(u: np.ndarray, v: np.ndarray, axis: np.ndarray) -> float:
    return math.atan2(float(_cross(u, v) @ axis), float(u @ v))


def dh_parameters(lines: ChainLines) -> DHParameters:
    """The parameters of the module docstring for a chain's lines."""
    E = len(lines.axes)
    R_tip, p_tip = lines.T_tip[:3, :3], lines.T_tip[:3, 3]
    zs = [np.array([0.0, 0.0, 1.0]), *lines.axes, R_tip[:, 2]]
    d, theta = np.zeros(E + 2), np.zeros(E + 2)
    a, alpha = np.zeros(E + 1), np.zeros(E + 1)
    carry, x_prev = np.zeros(3), np.array([1.0, 0.0, 0.0])   # where normal k-1 met line k; normal k-1
    through = np.zeros(3)   # a point of line k
    for k in range(E + 1):
        z1, z2 = zs[k], zs[k + 1]
        c2 = p_tip if k == E else (lines.points[k] if lines.revolute[k] else carry)
        cross = _cross(z1, z2)
        s = float(np.linalg.norm(cross))
        if s > PARALLEL:
            foot1, foot2 = _closest(through, z1, c2, z2, cross, s * s)
            x = cross / s
            a[k] = float((foot2 - foot1) @ x)
        else:
            foot1 = carry
            if k == E:   # the tip's z along the last axis: its offset is the last joint's
                foot1 = carry + float((p_tip - carry) @ z1) * z1
            foot2 = c2 + float((foot1 - c2) @ z2) * z2
            gap = foot2 - foot1
            a[k] = float(np.linalg.norm(gap))
            x = gap / a[k] if a[k] > PARALLEL else x_prev
        alpha[k] = _angle_about(z1, z2, x)
        d[k] = float((foot1 - carry) @ z1)
        theta[k] = _angle_about(x_prev, x, z1)
        carry, x_prev, through = foot2, x, foot2
    d[E + 1] = float((p_tip - carry) @ zs[E + 1])
    theta[E + 1] = _angle_about(x_prev, R_tip[:, 0], zs[E + 1])
    theta, alpha = (np.where(v < -math.pi + 1e-12, math.pi, v) for v in (theta, alpha))   # (-pi, pi]
    return DHParameters(*(np.where(np.abs(v) < 1e-12, 0.0, v) for v in (d, theta, a, alpha)))


def _fold_angle(angle: np.ndarray) -> np.ndarray:
    """An angle up to sign and up to pi, in [0, pi/2]."""
    return np.abs(np.remainder(np.asarray(angle) + math.pi / 2, math.pi) - math.pi / 2)


def folded(params: DHParameters) -> DHParameters:
    """The parameters that no axis direction changes: |d|, theta and alpha up to sign and pi, |a|."""
    return DHParameters(np.abs(params.d), _fold_angle(params.theta), np.abs(params.a), _fold_angle(params.alpha))


def variable_line(lines: ChainLines, variable: int, in_tip: bool = False
                  ) -> tuple[np.ndarray, np.ndarray, bool] | None:
    """(unit direction, a point [m], revolute) of the one motion driven by ``variable``, in the base
    frame (or the tip frame with ``in_tip``); None when no motion or several do."""
    (hits,) = np.nonzero(lines.variables == variable)
    if len(hits) != 1:
        return None
    e = int(hits[0])
    w, c = lines.axes[e], lines.points[e]
    if in_tip:
        R, p = lines.T_tip[:3, :3], lines.T_tip[:3, 3]
        w, c = R.T @ w, R.T @ (c - p)
    return w, c, bool(lines.revolute[e])


def invariant(lines: ChainLines) -> DHParameters:
    """Masks (1.0 or 0.0, shaped like the parameters) of the parameters that a base or tool
    transform, a moved zero or a flipped axis cannot change, once folded: the twist of every pair
    of consecutive motions; the distance between two revolute ones; and the offset along a middle
    revolute joint between revolute neighbours, where it is measured between normals that the base
    does not place (the joints before it are not all parallel) and that are well conditioned (the
    feet of a normal between axes within 1e-3 rad of parallel move far for tiny changes)."""
    E = len(lines.axes)
    d, theta = np.zeros(E + 2), np.zeros(E + 2)
    a, alpha = np.zeros(E + 1), np.zeros(E + 1)
    rev = lines.revolute
    alpha[1:E] = 1.0
    sines = [float(np.linalg.norm(_cross(lines.axes[e], lines.axes[e + 1]))) for e in range(E - 1)]
    placed = False   # the point where normal k-1 meets line k does not depend on the base
    for k in range(1, E + 1):   # line k is motion k-1; normal k joins lines k and k+1 (sines[k-1])
        if k >= 2:
            parallel = sines[k - 2] <= PARALLEL
            placed = bool(rev[k - 2] and rev[k - 1]) and (placed or not parallel)
        if k < E and rev[k - 1] and rev[k]:
            a[k] = 1.0
            clear = all(s <= PARALLEL or s >= _WELL_PLACED for s in sines[k - 2:k])
            if k >= 2 and rev[k - 2] and placed and clear:
                d[k] = 1.0
    return DHParameters(d, theta, a, alpha)
