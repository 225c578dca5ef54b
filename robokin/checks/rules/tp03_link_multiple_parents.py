"""TP03 link-multiple-parents."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["LinkMultipleParents"]


class LinkMultipleParents(Rule):
    """A link is the child of more than one joint.

    Why: URDF is a tree: each link has one parent. A second parent is a closed kinematic loop,
    which URDF cannot express; urdfdom refuses it, and lenient readers keep one of the joints,
    each a different one.

    Fails:
        <joint name="a" type="fixed"><parent link="base"/><child link="tool"/></joint>
        <joint name="b" type="fixed"><parent link="arm"/><child link="tool"/></joint>

    Passes:
        <joint name="a" type="fixed"><parent link="base"/><child link="tool"/></joint>
        <joint name="b" type="fixed"><parent link="arm"/><child link="tool2"/></joint>

    Fix: none: which joint is the link's parent is not in the file.

    Options: none
    """

    code = "TP03"
    name = "link-multiple-parents"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for child, joints in topology(ctx.robot).parent_joints.items():
            if len(joints) < 2:
                continue
            first = joints[0]
            for joint in joints[1:]:
                yield Finding(f"link {q(child)} has a second parent: joint {q(joint.name)} "
                              f"(from {q(joint.parent)}) besides joint {q(first.name)} (from {q(first.parent)})",
                              span_of(joint.child_span, joint))
