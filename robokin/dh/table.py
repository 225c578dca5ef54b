"""Denavit-Hartenberg tables as data, and their forward kinematics.

Two conventions, always named explicitly (:class:`DHConvention`):

* ``STANDARD`` (distal; Paul, Spong, Corke): row i holds a_i, alpha_i, d_i, theta_i and joint i
  moves about z_{i-1}::

      A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)

* ``MODIFIED`` (proximal; Craig): row i holds a_{i-1}, alpha_{i-1}, d_i, theta_i and joint i
  moves about z_i::

      A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)

In both, a revolute row adds the joint variable q_i to theta_i (theta_i is the offset) and a
prismatic row adds q_i to d_i (d_i is the offset). The table's pose of the tool is::

    T_base_tool(q) = base @ A_1(q_1) @ ... @ A_n(q_n) @ tool

All values are SI: lengths [m], angles [rad], masses [kg]; readers convert from the file's units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

import numpy as np

__all__ = ["DHConvention", "DHJointType", "DHRow", "DHTable", "fk_dh", "dh_link_transforms"]


class DHConvention(str, Enum):
    """Which DH convention a table uses; there is no default."""

    STANDARD = "standard"
    MODIFIED = "modified"

    @classmethod
    def parse(cls, text: str | DHConvention) -> DHConvention:
        """``standard``/``distal`` or ``modified``/``proximal``/``craig`` (any case)."""
        if isinstance(text, DHConvention):
            return text
        key = str(text).strip().lower()
        if key in ("standard", "distal", "classic", "classical", "dh"):
            return cls.STANDARD
        if key in ("modified", "proximal", "craig", "mdh"):
            return cls.MODIFIED
        raise ValueError(f"unknown DH convention {text!r}; use 'standard' (distal) or 'modified' (Craig)")


class DHJointType(str, Enum):
    REVOLUTE = "revolute"
    PRISMATIC = "prismatic"


@dataclass(frozen=True)
class DHRow:
    """One joint of a DH table, in SI units.

    Attributes:
        type: revolute (q adds to theta) or prismatic (q adds to d).
        a: link length [m] (a_i standard, a_{i-1} modified).
        alpha: link twist [rad] (alpha_i standard, alpha_{i-1} modified).
        d: link offset [m]; for a prismatic row the offset added to q.
        theta: joint angle [rad]; for a revolute row the offset added to q.
        name: the joint's name, or None for ``joint_<i>``.
        link: the name of the link the joint moves, or None for ``link_<i>``.
        lower, upper: joint limits of q [rad] or [m]; None where not given.
        velocity: velocity limit [rad/s] or [m/s]; effort: [N m] or [N]; mass: [kg].
    """

    type: DHJointType
    a: float
    alpha: float
    d: float
    theta: float
    name: str | None = None
    link: str | None = None
    lower: float | None = None
    upper: float | None = None
    velocity: float | None = None
    effort: float | None = None
    mass: float | None = None

    @property
    def is_revolute(self) -> bool:
        return self.type is DHJointType.REVOLUTE


def _as_transform(T: Any) -> np.ndarray:
    M = np.array(np.eye(4) if T is None else T, dtype=float)
    if M.shape != (4, 4):
        raise ValueError(f"a transform must have shape (4, 4), got {M.shape}")
    M.setflags(write=False)
    return M


@dataclass(frozen=True, eq=False)
class DHTable:
    """A serial chain as a DH table.

    Attributes:
        convention: how a, alpha are placed (see the module docstring).
        rows: the joints, base to tool.
        base: T_root_frame0, the fixed transform before the first row, shape (4, 4) [m].
        tool: T_framen_tool, the fixed transform after the last row, shape (4, 4) [m].
        name: the robot's name.
        base_link, tool_link: link names for the root and the tool frame (None: defaults).
        source: free text naming where the table comes from.
    """

    convention: DHConvention
    rows: tuple[DHRow, ...]
    base: np.ndarray = field(default_factory=lambda: _as_transform(None))
    tool: np.ndarray = field(default_factory=lambda: _as_transform(None))
    name: str | None = None
    base_link: str | None = None
    tool_link: str | None = None
    source: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "convention", DHConvention.parse(self.convention))
        object.__setattr__(self, "rows", tuple(self.rows))
        object.__setattr__(self, "base", _as_transform(self.base))
        object.__setattr__(self, "tool", _as_transform(self.tool))

    @property
    def dof(self) -> int:
        return len(self.rows)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, DHTable):
            return NotImplemented
        return (self.convention == other.convention and self.rows == other.rows
                and np.array_equal(self.base, other.base) and np.array_equal(self.tool, other.tool)
                and (self.name, self.base_link, self.tool_link, self.source)
                == (other.name, other.base_link, other.tool_link, other.source))

    __hash__ = None  # type: ignore[assignment]


def _rot_z(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    out = np.zeros(c.shape + (4, 4))
    out[..., 0, 0], out[..., 0, 1], out[..., 1, 0], out[..., 1, 1] = c, -s, s, c
    out[..., 2, 2] = out[..., 3, 3] = 1.0
    return out


def dh_link_transforms(table: DHTable, q: Any) -> np.ndarray:
    """The row transforms A_i(q_i).

    Args:
        q: joint variables, shape (n,) or (N, n) [rad, m].

    Returns:
        Shape (n, 4, 4) or (N, n, 4, 4).
    """
    q = np.asarray(q, dtype=float)
    n = table.dof
    if q.shape[-1:] != (n,) or q.ndim > 2:
        raise ValueError(f"q must have shape ({n},) or (N, {n}), got {q.shape}")
    revolute = np.array([r.is_revolute for r in table.rows], dtype=bool)
    a = np.array([r.a for r in table.rows])
    alpha = np.array([r.alpha for r in table.rows])
    theta = np.array([r.theta for r in table.rows]) + np.where(revolute, q, 0.0)
    d = np.array([r.d for r in table.rows]) + np.where(revolute, 0.0, q)
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.broadcast_to(np.cos(alpha), ct.shape), np.broadcast_to(np.sin(alpha), ct.shape)
    A = np.zeros(q.shape + (4, 4))
    A[..., 3, 3] = 1.0
    if table.convention is DHConvention.STANDARD:
        # Rz(theta) Tz(d) Tx(a) Rx(alpha)
        A[..., 0, 0], A[..., 0, 1], A[..., 0, 2], A[..., 0, 3] = ct, -st * ca, st * sa, a * ct
        A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = st, ct * ca, -ct * sa, a * st
        A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = sa, ca, d
    else:
        # Rx(alpha) Tx(a) Rz(theta) Tz(d)
        A[..., 0, 0], A[..., 0, 1], A[..., 0, 3] = ct, -st, np.broadcast_to(a, ct.shape)
        A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = st * ca, ct * ca, -sa, -sa * d
        A[..., 2, 0], A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = st * sa, ct * sa, ca, ca * d
    return A


def fk_dh(table: DHTable, q: Any, *, frames: bool = False) -> np.ndarray:
    """Forward kinematics of a DH table: T_base_tool = base @ A_1 ... A_n @ tool.

    Args:
        table: the table.
        q: joint variables, shape (n,) or (N, n) [rad for revolute rows, m for prismatic].
        frames: return every frame instead of the tool only.

    Returns:
        T_root_tool, shape (4, 4) or (N, 4, 4). With ``frames``: shape (n + 2, 4, 4) or
        (N, n + 2, 4, 4) holding T_root_frame0 (= base), T_root_frame1 ... T_root_framen, T_root_tool.
    """
    A = dh_link_transforms(table, q)
    batch = A.shape[:-3]
    T = np.broadcast_to(table.base, batch + (4, 4)).copy()
    out = [T]
    for i in range(table.dof):
        T = T @ A[..., i, :, :]
        out.append(T)
    out.append(T @ table.tool)
    if frames:
        return np.stack(out, axis=-3)
    return out[-1]


def default_limits(row: DHRow) -> tuple[float, float]:
    """The limits robokin uses where a row gives none: [-pi, pi] rad (every orientation of a
    revolute joint is reachable) or [-1, 1] m for a prismatic joint."""
    if row.lower is not None and row.upper is not None:
        return row.lower, row.upper
    span = (-math.pi, math.pi) if row.is_revolute else (-1.0, 1.0)
    return (span[0] if row.lower is None else row.lower, span[1] if row.upper is None else row.upper)
