"""JL05 joint-velocity-negative."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, joint_units, num, q, span_of

__all__ = ["JointVelocityNegative"]


class JointVelocityNegative(Rule):
    """A joint ``<limit velocity>`` below zero.

    Why: velocity is a magnitude (the largest |speed|). Time parameterization in MoveIt, Gazebo
    and ros2_control use [-velocity, velocity], which is empty for a negative value. From URDF
    1.2 urdfdom refuses the joint too ("velocity value is negative"); an error in every version.

    Fails:
        <limit lower="-1" upper="1" effort="10" velocity="-2"/>

    Passes:
        <limit lower="-1" upper="1" effort="10" velocity="2"/>

    Fix: none: a negative velocity is not surely a lost sign; the limit is the actuator's.

    Options: none
    """

    code = "JL05"
    name = "joint-velocity-negative"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint, limit in iter_limits(ctx.robot):
            if limit.velocity is not None and limit.velocity < 0:
                unit = joint_units(joint.type)[1]
                yield Finding(f"joint {q(joint.name)}: velocity {num(limit.velocity)} {unit} is negative",
                              span_of(limit, joint))
