"""SC10 joint-limit-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["JointLimitMissing"]


class JointLimitMissing(Rule):
    """A revolute or prismatic joint without <limit effort velocity>.

    A revolute or prismatic joint without ``<limit>``, or whose ``<limit>`` lacks ``effort``
    or ``velocity``.

    Why: URDF requires ``<limit effort velocity>`` on revolute and prismatic joints. urdfdom
    refuses the joint ("does not specify limits", "no effort"), so ROS tools do not load the file;
    controllers and MoveIt need the velocity limit.

    Fails:
        <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
          <limit lower="-1" upper="1"/></joint>

    Passes:
        <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
          <limit lower="-1" upper="1" effort="10" velocity="2"/></joint>

    Options: none
    """

    code = "SC10"
    name = "joint-limit-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint in ctx.robot.joints or ():
            if joint.type not in ("revolute", "prismatic"):
                continue
            limit = joint.limit
            if limit is None:
                yield Finding(f"{joint.type} joint {q(joint.name)} has no <limit effort velocity>",
                              span_of(joint))
                continue
            missing = [a for a in ("effort", "velocity") if getattr(limit, a) is None]
            if missing:
                yield Finding(f"{joint.type} joint {q(joint.name)}: <limit> has no "
                              f"{' and no '.join(missing)}", span_of(limit, joint))
