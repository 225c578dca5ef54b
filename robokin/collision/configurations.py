"""The configurations self-collision is checked at: the default one, and random ones.

The default configuration is MoveIt's (``RobotState::setToDefaultValues``): every joint variable
at 0, or at the middle of its limits where 0 lies outside them. Random configurations are uniform
within the limits; an angle without limits (a continuous joint) is drawn in [-pi, pi], and a
length without limits (a floating or planar base, a prismatic joint without ``<limit>``) stays at
its default value: moving the whole robot changes no distance between its links.

Sample ``k`` of a run comes from ``numpy.random.default_rng([random_state, chunk])`` for its chunk
of :data:`CHUNK` samples, so the samples do not depend on how many processes draw them.
"""

from __future__ import annotations

import math

import numpy as np

from ..kinematics.compiled import CompiledRobot

__all__ = ["default_configuration", "sampling_bounds", "random_configurations", "CHUNK"]

#: samples per chunk (the unit of work a process takes)
CHUNK = 1000


def default_configuration(cr: CompiledRobot) -> np.ndarray:
    """Zero, or the middle of the limits where zero is outside them, shape (dof,) [rad, m]."""
    lo, hi = cr.lower, cr.upper
    q = np.zeros(cr.dof)
    outside = (lo > 0.0) | (hi < 0.0)
    both = np.isfinite(lo) & np.isfinite(hi)
    mid = np.where(np.isfinite(lo), lo, hi)   # one finite bound: that bound
    mid[both] = 0.5 * (lo[both] + hi[both])
    q[outside] = mid[outside]
    return q


def sampling_bounds(cr: CompiledRobot) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper), shape (dof,) each: the limits, [-pi, pi] for an angle without limits, the
    default value (an empty range) for a length without limits."""
    lo, hi = cr.lower.copy(), cr.upper.copy()
    angular = cr.angular
    unbounded = ~(np.isfinite(lo) & np.isfinite(hi))
    lo[unbounded & angular], hi[unbounded & angular] = -math.pi, math.pi
    fixed = unbounded & ~angular
    default = default_configuration(cr)
    lo[fixed], hi[fixed] = default[fixed], default[fixed]
    return lo, hi


def random_configurations(cr: CompiledRobot, chunk: int, count: int, random_state: int) -> np.ndarray:
    """``count`` uniform configurations of chunk ``chunk``, shape (count, dof)."""
    lo, hi = sampling_bounds(cr)
    rng = np.random.default_rng([int(random_state), int(chunk)])
    return lo + (hi - lo) * rng.random((count, cr.dof))
