"""KN02 joint-axis-not-unit."""

from __future__ import annotations

import math
from collections.abc import Iterator

from ..fixes.model import FixProposal, SetAttr, vector
from ..rule import CheckContext, Finding, Rule
from ._util import is_finite, num, opt, q, span_of
from .kn01_axis_zero import MOVING_AXIS_TYPES, ZERO_LENGTH, axis_length

__all__ = ["JointAxisNotUnit"]


class JointAxisNotUnit(Rule):
    """A movable joint whose ``<axis xyz>`` is not a unit vector.

    Why: consumers disagree on what a non-unit axis means. Drake, Gazebo and MuJoCo normalize
    it; KDL and code that uses the URDF axis directly scale the motion by its length (a
    prismatic joint with axis "0 0 2" moves twice as far as its variable says).

    Fails:
        <joint name="slide" type="prismatic">...<axis xyz="0 0 2"/></joint>

    Passes:
        <joint name="slide" type="prismatic">...<axis xyz="0 0 1"/></joint>

    Fix (safe): the axis is divided by its length (the direction every consumer uses stays; only
    the length changes), written as the shortest decimals that read back as the same floats.

    Options: tolerance (float, 1e-3): allowed deviation of the axis length from 1
    """

    code = "KN02"
    name = "joint-axis-not-unit"
    severity = "warning"
    options = {"tolerance": 1e-3}
    fix_kinds = ("safe",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        tol = float(opt(self, ctx, "tolerance"))
        for joint in ctx.robot.joints or ():
            axis = joint.axis
            if joint.type not in MOVING_AXIS_TYPES or axis is None or not is_finite(*axis):
                continue
            norm, unit = axis_length(axis)
            if unit is not None and norm >= ZERO_LENGTH and abs(norm - 1.0) > tol:
                shown = " ".join(num(c) for c in axis)
                length = num(norm) if math.isfinite(norm) else "beyond the largest float"
                fix = None
                if joint.axis_span is not None:
                    fix = FixProposal(True, f"normalise the axis to ({vector(unit)})",
                                      (SetAttr(joint.axis_span, "xyz", vector(unit)),))
                yield Finding(f"{joint.type} joint {q(joint.name)}: axis ({shown}) has length {length}, "
                              f"not 1; write ({' '.join(num(c) for c in unit)})", span_of(joint.axis_span, joint),
                              fix=fix)
