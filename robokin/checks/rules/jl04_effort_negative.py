"""JL04 joint-effort-negative."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, joint_units, num, q, span_of

__all__ = ["JointEffortNegative"]


class JointEffortNegative(Rule):
    """A joint ``<limit effort>`` below zero.

    Why: effort is a magnitude (the largest |force| or |torque|). Gazebo and ros2_control clamp
    commands to [-effort, effort], which is empty for a negative value; Drake rejects it. From
    URDF 1.2 urdfdom refuses the joint too ("effort value is negative"); an error in every
    version, since the range is empty in every version.

    Fails:
        <limit lower="-1" upper="1" effort="-10" velocity="1"/>

    Passes:
        <limit lower="-1" upper="1" effort="10" velocity="1"/>

    Fix: none: a negative effort is not surely a lost sign; the effort limit is the actuator's.

    Options: none
    """

    code = "JL04"
    name = "joint-effort-negative"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint, limit in iter_limits(ctx.robot):
            if limit.effort is not None and limit.effort < 0:
                unit = joint_units(joint.type)[2]
                yield Finding(f"joint {q(joint.name)}: effort {num(limit.effort)} {unit} is negative",
                              span_of(limit, joint))
