"""SC09 joint-type-unknown."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import JOINT_TYPE_DOF
from ...text import excerpt
from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["JointTypeUnknown"]


class JointTypeUnknown(Rule):
    """A joint without a ``type``, or with one URDF does not know.

    Why: URDF has six joint types (revolute, continuous, prismatic, fixed, floating, planar);
    urdfdom refuses anything else, and the joint's motion is undefined. ``Revolute`` (capital)
    and ``rotational`` are common mistakes.

    Fails:
        <joint name="j" type="hinge"><parent link="a"/><child link="b"/></joint>

    Passes:
        <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>

    Fix: none: the joint type is the author's.

    Options: none
    """

    code = "SC09"
    name = "joint-type-unknown"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        known = ", ".join(JOINT_TYPE_DOF)
        for joint in ctx.robot.joints or ():
            if joint.type is None or joint.type == "":
                yield Finding(f"joint {q(joint.name)} has no type (one of {known})", span_of(joint))
            elif joint.type not in JOINT_TYPE_DOF:
                hint = f"; did you mean {joint.type.lower()!r}?" if joint.type.lower() in JOINT_TYPE_DOF else ""
                yield Finding(f"joint {q(joint.name)} has unknown type {excerpt(joint.type)} "
                              f"(one of {known}){hint}", span_of(joint))
