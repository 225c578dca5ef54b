"""TP06 mimic-joint-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["MimicJointMissing"]


class MimicJointMissing(Rule):
    """A ``<mimic>`` without ``joint``, or naming a joint that is not defined.

    Why: the mimicking joint follows nothing; urdfdom's ``check_urdf`` accepts the file, but
    MoveIt, Pinocchio and robot_state_publisher fail or leave the joint at zero, and
    ``robokin`` cannot count the robot's degrees of freedom.

    Fails:
        <joint name="finger2" type="prismatic">...<mimic joint="finger_1"/></joint>

    Passes:
        <joint name="finger2" type="prismatic">...<mimic joint="finger1"/></joint>

    Fix: none: which joint was meant is not in the file.

    Options: none
    """

    code = "TP06"
    name = "mimic-joint-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        joints = topology(ctx.robot).joints_by_name
        for joint in ctx.robot.joints or ():
            mimic = joint.mimic
            if mimic is None:
                continue
            if not mimic.joint:
                yield Finding(f"joint {q(joint.name)}: <mimic> has no joint", span_of(mimic, joint))
            elif mimic.joint not in joints:
                yield Finding(f"joint {q(joint.name)} mimics joint {q(mimic.joint)}, which is not defined",
                              span_of(mimic, joint))
