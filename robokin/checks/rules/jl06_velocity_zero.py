"""JL06 joint-velocity-zero."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import joint_units, q, span_of

__all__ = ["JointVelocityZero"]


class JointVelocityZero(Rule):
    """A movable joint whose ``<limit velocity>`` is zero.

    Why: a zero velocity limit means the joint may never move: MoveIt's time parameterization
    fails or produces infinite durations, and ros2_control rejects every command. Mimic joints
    are exempt (they follow their leader).

    Fails:
        <joint name="elbow" type="revolute">...<limit lower="-1" upper="1" effort="10" velocity="0"/></joint>

    Passes:
        <joint name="elbow" type="revolute">...<limit lower="-1" upper="1" effort="10" velocity="1.5"/></joint>

    Fix: none: the velocity limit is the actuator's, not in the file.

    Options: none
    """

    code = "JL06"
    name = "joint-velocity-zero"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint in ctx.robot.joints or ():
            limit = joint.limit
            if joint.type not in ("revolute", "prismatic", "continuous") or joint.mimic is not None:
                continue
            if limit is not None and limit.velocity == 0:
                unit = joint_units(joint.type)[1]
                yield Finding(f"{joint.type} joint {q(joint.name)}: velocity limit is 0 {unit}, "
                              "so it may never move", span_of(limit, joint))
