"""The data ``robokin diff`` returns: findings, matched joints, the report."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["Finding", "JointMatch", "ParameterRow", "DiffReport", "TOLERANCE", "MAX_FIT_JOINTS"]

#: FK agreement [m] and [rad] for "the same"
TOLERANCE = 1e-9
#: chains with more joint variables are compared by FK and their parameters, without fitting a relation
MAX_FIT_JOINTS = 24


@dataclass(frozen=True)
class Finding:
    """One difference.

    Attributes:
        kind: see the module docstring.
        message: one line for people.
        counts: True when it makes the descriptions differ (exit 1); False for a note.
        data: the numbers (radians and metres; matrices as lists of lists).
    """

    kind: str
    message: str
    counts: bool = True
    data: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class JointMatch:
    """A joint variable of A matched with one of B: ``q_B = sign * q_A + offset``.

    Attributes:
        a, b: names; type_a, type_b: URDF joint types.
        sign: +1 or -1; offset: [rad] or [m].
        lower_a, upper_a, lower_b, upper_b: limits [rad] or [m] (+-inf where unbounded).
    """

    a: str
    b: str
    type_a: str
    type_b: str
    sign: int
    offset: float
    lower_a: float
    upper_a: float
    lower_b: float
    upper_b: float


@dataclass(frozen=True)
class ParameterRow:
    """One line of the DH-like parameter table (:mod:`robokin.analysis._diff_params`) in A and B.

    Attributes:
        index: 0 for the base's z axis, 1..E for the chain's motions, E + 1 for the tip's z axis.
        label: "base", the joint's name (``A=B`` where they differ) or "tool".
        joint_a, joint_b: the URDF joints (None for base and tool).
        a, b: parameter -> value: d [m], theta [rad], and (not for the tool) a [m], alpha [rad].
        differs: the parameters that differ whatever the axis directions, in the order d, theta, a, alpha.
    """

    index: int
    label: str
    joint_a: str | None
    joint_b: str | None
    a: dict[str, float]
    b: dict[str, float]
    differs: tuple[str, ...] = ()


@dataclass(frozen=True)
class DiffReport:
    """The comparison of A and B on the chains base_a -> tip_a and base_b -> tip_b.

    Attributes:
        same: the two move the same (see the module docstring).
        findings: every difference and note.
        joints: the matched joint variables in chain order.
        X: T_baseB_baseA (4, 4); Y: T_tipA_tipB (4, 4); None when the chains could not be compared.
        position_error, rotation_error: largest FK mismatch after the reported relation [m], [rad].
        raw_position_error, raw_rotation_error: the mismatch comparing FK directly (p = q).
        parameters: the DH-like parameters of both chains at zero, row by row (empty when the
            chains do not have as many motions).
    """

    robot_a: str
    robot_b: str
    base_a: str
    tip_a: str
    base_b: str
    tip_b: str
    same: bool
    findings: tuple[Finding, ...]
    joints: tuple[JointMatch, ...]
    X: np.ndarray | None
    Y: np.ndarray | None
    position_error: float
    rotation_error: float
    raw_position_error: float
    raw_rotation_error: float
    allow_base_offset: bool = False
    tolerance: float = TOLERANCE
    parameters: tuple[ParameterRow, ...] = ()
