"""TP04 joint-parent-is-child."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["JointParentIsChild"]


class JointParentIsChild(Rule):
    """A joint whose parent link is its child link.

    Why: a link cannot move relative to itself; this is a loop of length one. urdfdom-based
    tools recurse on it forever, and FK is undefined.

    Fails:
        <joint name="j" type="revolute"><parent link="arm"/><child link="arm"/>...</joint>

    Passes:
        <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>...</joint>

    Fix: none: which link was meant is not in the file.

    Options: none
    """

    code = "TP04"
    name = "joint-parent-is-child"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint in ctx.robot.joints or ():
            if joint.parent is not None and joint.parent == joint.child:
                yield Finding(f"joint {q(joint.name)} connects link {q(joint.parent)} to itself",
                              span_of(joint.child_span, joint))
