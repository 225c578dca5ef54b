"""TP01 joint-link-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["JointLinkMissing"]


class JointLinkMissing(Rule):
    """A joint without ``<parent link>`` or ``<child link>``, or naming a link that is not defined.

    Why: the joint connects nothing; urdfdom refuses the file ("parent link not found"), and
    lenient readers drop the joint, so everything below it falls off the robot.

    Fails:
        <robot name="r"><link name="base"/>
          <joint name="j" type="fixed"><parent link="base"/><child link="tool"/></joint>
        </robot>

    Passes:
        <robot name="r"><link name="base"/><link name="tool"/>
          <joint name="j" type="fixed"><parent link="base"/><child link="tool"/></joint>
        </robot>

    Fix: none: which link was meant is not in the file.

    Options: none
    """

    code = "TP01"
    name = "joint-link-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        links = topology(ctx.robot).links_by_name
        for joint in ctx.robot.joints or ():
            for role, name, span in (("parent", joint.parent, joint.parent_span),
                                     ("child", joint.child, joint.child_span)):
                if not name:
                    yield Finding(f"joint {q(joint.name)} has no <{role} link>", span_of(span, joint))
                elif name not in links:
                    yield Finding(f"joint {q(joint.name)}: {role} link {q(name)} is not defined",
                                  span_of(span, joint))
