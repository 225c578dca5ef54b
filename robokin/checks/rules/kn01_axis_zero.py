"""KN01 joint-axis-zero."""

from __future__ import annotations

import math
from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import is_finite, num, q, span_of

__all__ = ["JointAxisZero", "MOVING_AXIS_TYPES"]

#: Joint types whose motion is defined by ``<axis>`` (planar: the plane's normal).
MOVING_AXIS_TYPES = ("revolute", "continuous", "prismatic", "planar")


class JointAxisZero(Rule):
    """A movable joint whose ``<axis xyz>`` is the zero vector.

    Why: the axis is the direction the joint moves along or about; a zero axis has none, so FK
    and the Jacobian are meaningless (the joint does nothing, or a normalizing consumer divides
    by zero). urdfdom accepts it; Drake and Gazebo reject it.

    Fails:
        <joint name="elbow" type="revolute">...<axis xyz="0 0 0"/></joint>

    Passes:
        <joint name="elbow" type="revolute">...<axis xyz="0 0 1"/></joint>

    Options: none
    """

    code = "KN01"
    name = "joint-axis-zero"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint in ctx.robot.joints or ():
            axis = joint.axis
            if joint.type not in MOVING_AXIS_TYPES or axis is None or not is_finite(*axis):
                continue
            if math.hypot(*(float(c) for c in axis)) < 1e-12:
                shown = " ".join(num(c) for c in axis)
                yield Finding(f"{joint.type} joint {q(joint.name)}: axis ({shown}) is zero, so the joint "
                              "moves along nothing", span_of(joint.axis_span, joint))
