"""Goals for multi-goal IK (the ``bio`` backend): several weighted goals over the whole tree at once.

``robokin.ik(robot, goals=[...], solver="bio")`` minimises the weighted sum of the goals' squared
residuals, ``sum_g weight_g * ||r_g(q)||^2``, within the joint limits, and then reports each goal's
error recomputed by robokin's FK. A goal with a tolerance must meet it for ``success``; a goal
without one (``tolerance=None``, the default of the joint-space goals) only shapes the answer.

Spatial goals (every pose is in the frame of ``base``, the root link when None):

    Pose(link, T)                      position [m] and orientation [rad] of ``link``;
    Position(link, xyz)                position only;
    Orientation(link, R)               orientation only;
    Direction(link, axis, direction)   ``axis`` of the link (in its own frame) points along ``direction``;
    LookAt(link, axis, target)         ``axis`` of the link points at the point ``target``.

Joint-space goals (over the problem's variables):

    MinimalDisplacement(reference)     stay near a reference configuration (default: the seed);
    JointCentre()                      stay away from the limits: (q - centre) / half range;
    Manipulability(link)               stay away from singular configurations of ``link``'s chain.

Whole-robot goals:

    AvoidSelfCollision(margin)         no two links (bar the adjacent ones and those the SRDF
                                       disables) closer than ``margin`` [m]; needs robokin[collision].
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import ModelError

__all__ = ["Goal", "Pose", "Position", "Orientation", "Direction", "LookAt", "MinimalDisplacement", "JointCentre",
           "Manipulability", "AvoidSelfCollision", "SPATIAL", "DEFAULT_TOL_POS", "DEFAULT_TOL_ROT"]

#: default tolerances of the spatial goals [m], [rad]
DEFAULT_TOL_POS = 1e-6
DEFAULT_TOL_ROT = 1e-6


def _vector(value: Any, size: int, what: str) -> np.ndarray:
    try:
        v = np.array(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ModelError(f"{what} must be {size} numbers, not {value!r}") from None
    if v.shape != (size,) or not np.all(np.isfinite(v)):
        raise ModelError(f"{what} must be {size} finite numbers, not {value!r}")
    return v


def _unit(value: Any, what: str) -> np.ndarray:
    v = _vector(value, 3, what)
    norm = float(np.linalg.norm(v))
    if norm < 1e-12:
        raise ModelError(f"{what} must not be the zero vector")
    return v / norm


def _rotation(value: Any, what: str) -> np.ndarray:
    R = np.array(value, dtype=float)
    if R.shape == (4, 4):
        R = R[:3, :3]
    if R.shape != (3, 3) or not np.all(np.isfinite(R)):
        raise ModelError(f"{what} must be a 3x3 rotation matrix")
    if np.abs(R @ R.T - np.eye(3)).max() > 1e-6 or np.linalg.det(R) < 0:
        raise ModelError(f"{what} is not a rotation matrix (R R^T deviates from I or det < 0)")
    return R


def _check_weight(weight: float) -> float:
    w = float(weight)
    if not (np.isfinite(w) and w >= 0):
        raise ModelError(f"a goal's weight must be a finite number >= 0, not {weight!r}")
    return w


def _check_tol(tol: float | None, what: str) -> float | None:
    if tol is None:
        return None
    t = float(tol)
    if not (np.isfinite(t) and t > 0):
        raise ModelError(f"{what} must be a positive number or None, not {tol!r}")
    return t


@dataclass(frozen=True, eq=False)
class Goal:
    """Base class: a weight, and the link the goal is about (None for joint-space goals)."""

    weight: float = 1.0

    #: the type name in goal files
    kind = "goal"
    link: str | None = None

    @property
    def has_tolerance(self) -> bool:
        """Whether ``success`` asks something of this goal (a ``tol_pos`` or ``tol_rot`` that is set)."""
        return getattr(self, "tol_pos", None) is not None or getattr(self, "tol_rot", None) is not None

    def tolerances(self) -> tuple[float | None, float | None]:
        """(position [m], rotation [rad]) tolerances, None where the goal has none."""
        return getattr(self, "tol_pos", None), getattr(self, "tol_rot", None)


@dataclass(frozen=True, eq=False, init=False)
class Pose(Goal):
    """Position and orientation of ``link``: T_base_link = T.

    Args:
        link: the link; T: the target pose (4, 4) in the frame of ``base``.
        weight: the goal's weight; tol_pos [m], tol_rot [rad]: what ``success`` asks (None: none).
        axis_weights: per-axis weights [x, y, z, rx, ry, rz] in the target frame (0 frees an axis).
    """

    kind = "pose"
    T: np.ndarray = field(default_factory=lambda: np.eye(4))
    base: str | None = None
    tol_pos: float | None = DEFAULT_TOL_POS
    tol_rot: float | None = DEFAULT_TOL_ROT
    axis_weights: np.ndarray = field(default_factory=lambda: np.ones(6))

    def __init__(self, link: str, T: Any, *, weight: float = 1.0, base: str | None = None,
                 tol_pos: float | None = DEFAULT_TOL_POS, tol_rot: float | None = DEFAULT_TOL_ROT,
                 axis_weights: Any = None) -> None:
        M = np.array(T, dtype=float)
        if M.shape != (4, 4) or not np.all(np.isfinite(M)) or np.abs(M[3] - [0, 0, 0, 1]).max() > 1e-12:
            raise ModelError(f"Pose({link!r}): T must be a rigid transform (4, 4)")
        _rotation(M, f"Pose({link!r}): T's upper-left 3x3")
        w = np.ones(6) if axis_weights is None else _vector(axis_weights, 6, "axis_weights")
        if np.any(w < 0) or not np.any(w > 0):
            raise ModelError("axis_weights must be >= 0, not all 0")
        for name, value in (("link", link), ("T", M), ("weight", _check_weight(weight)), ("base", base),
                            ("tol_pos", _check_tol(tol_pos, "tol_pos")), ("tol_rot", _check_tol(tol_rot, "tol_rot")),
                            ("axis_weights", w)):
            object.__setattr__(self, name, value)

    def tolerances(self) -> tuple[float | None, float | None]:
        rot = self.tol_rot if np.any(self.axis_weights[3:] > 0) else None
        pos = self.tol_pos if np.any(self.axis_weights[:3] > 0) else None
        return pos, rot


@dataclass(frozen=True, eq=False, init=False)
class Position(Goal):
    """Position of ``link``'s origin: ``xyz`` [m] in the frame of ``base``."""

    kind = "position"
    xyz: np.ndarray = field(default_factory=lambda: np.zeros(3))
    base: str | None = None
    tol_pos: float | None = DEFAULT_TOL_POS

    def __init__(self, link: str, xyz: Any, *, weight: float = 1.0, base: str | None = None,
                 tol_pos: float | None = DEFAULT_TOL_POS) -> None:
        for name, value in (("link", link), ("xyz", _vector(xyz, 3, f"Position({link!r}): xyz")),
                            ("weight", _check_weight(weight)), ("base", base),
                            ("tol_pos", _check_tol(tol_pos, "tol_pos"))):
            object.__setattr__(self, name, value)


@dataclass(frozen=True, eq=False, init=False)
class Orientation(Goal):
    """Orientation of ``link``: R_base_link = R (3, 3)."""

    kind = "orientation"
    R: np.ndarray = field(default_factory=lambda: np.eye(3))
    base: str | None = None
    tol_rot: float | None = DEFAULT_TOL_ROT

    def __init__(self, link: str, R: Any, *, weight: float = 1.0, base: str | None = None,
                 tol_rot: float | None = DEFAULT_TOL_ROT) -> None:
        for name, value in (("link", link), ("R", _rotation(R, f"Orientation({link!r}): R")),
                            ("weight", _check_weight(weight)), ("base", base),
                            ("tol_rot", _check_tol(tol_rot, "tol_rot"))):
            object.__setattr__(self, name, value)


@dataclass(frozen=True, eq=False, init=False)
class Direction(Goal):
    """``axis`` (a unit vector in ``link``'s frame) points along ``direction`` (in the frame of
    ``base``); the error is the angle between them [rad]."""

    kind = "direction"
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    direction: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    base: str | None = None
    tol_rot: float | None = DEFAULT_TOL_ROT

    def __init__(self, link: str, axis: Any, direction: Any, *, weight: float = 1.0, base: str | None = None,
                 tol_rot: float | None = DEFAULT_TOL_ROT) -> None:
        for name, value in (("link", link), ("axis", _unit(axis, "axis")), ("direction", _unit(direction, "direction")),
                            ("weight", _check_weight(weight)), ("base", base),
                            ("tol_rot", _check_tol(tol_rot, "tol_rot"))):
            object.__setattr__(self, name, value)


@dataclass(frozen=True, eq=False, init=False)
class LookAt(Goal):
    """``axis`` (in ``link``'s frame) points from the link's origin at the point ``target`` [m] (in
    the frame of ``base``); the error is the angle between the axis and the line of sight [rad]."""

    kind = "look_at"
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    target: np.ndarray = field(default_factory=lambda: np.zeros(3))
    base: str | None = None
    tol_rot: float | None = DEFAULT_TOL_ROT

    def __init__(self, link: str, axis: Any, target: Any, *, weight: float = 1.0, base: str | None = None,
                 tol_rot: float | None = DEFAULT_TOL_ROT) -> None:
        for name, value in (("link", link), ("axis", _unit(axis, "axis")),
                            ("target", _vector(target, 3, "target")), ("weight", _check_weight(weight)),
                            ("base", base), ("tol_rot", _check_tol(tol_rot, "tol_rot"))):
            object.__setattr__(self, name, value)


@dataclass(frozen=True, eq=False, init=False)
class MinimalDisplacement(Goal):
    """Stay near ``reference`` (a full robot vector (dof,) or a mapping name -> value; None: the
    seed): residual q - q_ref over the problem's variables [rad, m]."""

    kind = "minimal_displacement"
    reference: Any = None

    def __init__(self, reference: Any = None, *, weight: float = 0.1) -> None:
        if reference is not None and not isinstance(reference, Mapping):
            reference = np.array(reference, dtype=float)
        object.__setattr__(self, "reference", reference)
        object.__setattr__(self, "weight", _check_weight(weight))


@dataclass(frozen=True, eq=False, init=False)
class JointCentre(Goal):
    """Stay away from the joint limits: residual (q - centre) / half range over the bounded variables."""

    kind = "joint_centre"

    def __init__(self, *, weight: float = 0.1) -> None:
        object.__setattr__(self, "weight", _check_weight(weight))


@dataclass(frozen=True, eq=False, init=False)
class Manipulability(Goal):
    """Stay away from singular configurations of ``link``: residual 1 / (1 + m / m_0), with m
    Yoshikawa's manipulability sqrt(det(J J^T)) of the link's geometric Jacobian and m_0 = 0.01."""

    kind = "manipulability"
    base: str | None = None

    def __init__(self, link: str, *, weight: float = 0.1, base: str | None = None) -> None:
        object.__setattr__(self, "link", link)
        object.__setattr__(self, "weight", _check_weight(weight))
        object.__setattr__(self, "base", base)


@dataclass(frozen=True, eq=False, init=False)
class AvoidSelfCollision(Goal):
    """No self-collision: every checked link pair at least ``margin`` [m] apart (0: not touching).

    A hard goal: ``success`` needs it, and its error (the position entry of ``goal_errors``) is by
    how much the closest checked pair falls short of the margin [m] (0 when it is met). The search
    runs on the other goals; an answer that collides is searched again from new random starts (up
    to :data:`robokin.ik.collision_step.ROUNDS` times). The pairs checked leave out the adjacent
    ones and those ``srdf`` (an Srdf, a path, or None: the SRDF beside the robot's file) disables.
    """

    kind = "avoid_self_collision"
    margin: float = 0.0
    srdf: Any = None
    package_paths: tuple[str, ...] = ()

    def __init__(self, margin: float = 0.0, *, srdf: Any = None, package_paths: Any = ()) -> None:
        m = float(margin)
        if not (np.isfinite(m) and m >= 0):
            raise ModelError(f"AvoidSelfCollision: margin must be a finite number >= 0 [m], not {margin!r}")
        object.__setattr__(self, "margin", m)
        object.__setattr__(self, "srdf", srdf)
        object.__setattr__(self, "package_paths", tuple(str(p) for p in package_paths))
        object.__setattr__(self, "weight", 1.0)

    @property
    def has_tolerance(self) -> bool:
        return True

    def tolerances(self) -> tuple[float | None, float | None]:
        return 0.0, None


#: goals about a link's pose
SPATIAL = (Pose, Position, Orientation, Direction, LookAt)
