"""SC10 joint-limit-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of
from ._version import urdf_version

__all__ = ["JointLimitMissing"]


class JointLimitMissing(Rule):
    """A revolute or prismatic joint without <limit effort velocity>.

    A revolute or prismatic joint without ``<limit>``, or whose ``<limit>`` lacks ``effort``
    or ``velocity``.

    Why: URDF requires ``<limit effort velocity>`` on revolute and prismatic joints. urdfdom
    refuses the joint ("does not specify limits", "no effort"), so ROS tools do not load the file;
    controllers and MoveIt need the velocity limit.

    From URDF 1.2 an absent effort or velocity means unlimited and urdfdom 6 loads it: a warning
    then (consumers built on older urdfdom still refuse it). A revolute or prismatic joint with
    no ``<limit>`` at all is an error in every version.

    Fails:
        <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
          <limit lower="-1" upper="1"/></joint>

    Passes:
        <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
          <limit lower="-1" upper="1" effort="10" velocity="2"/></joint>

    Fix: none: the effort and velocity limits are the actuator's, not in the file.

    Options: none
    """

    code = "SC10"
    name = "joint-limit-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        version = urdf_version(ctx.robot)
        for joint in ctx.robot.joints or ():
            if joint.type not in ("revolute", "prismatic"):
                continue
            limit = joint.limit
            if limit is None:
                yield Finding(f"{joint.type} joint {q(joint.name)} has no <limit effort velocity>",
                              span_of(joint))
                continue
            missing = [a for a in ("effort", "velocity") if getattr(limit, a) is None]
            if not missing:
                continue
            if version is not None and version >= (1, 2):
                yield Finding(f"{joint.type} joint {q(joint.name)}: <limit> has no {' and no '.join(missing)} "
                              f"(unlimited in URDF {ctx.robot.version}; urdfdom before 6.0 refuses it)",
                              span_of(limit, joint), severity="warning")
            else:
                yield Finding(f"{joint.type} joint {q(joint.name)}: <limit> has no "
                              f"{' and no '.join(missing)}", span_of(limit, joint))
