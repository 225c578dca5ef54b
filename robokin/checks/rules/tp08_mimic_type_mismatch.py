"""TP08 mimic-type-mismatch."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["MimicTypeMismatch"]

_KIND = {"revolute": "rotational", "continuous": "rotational", "prismatic": "translational"}


class MimicTypeMismatch(Rule):
    """A mimic joint that follows a joint of another kind.

    A mimic joint that follows a joint of another kind (rotational vs translational, or a joint
    that is not a 1-dof joint at all).

    Why: the multiplier then converts radians into metres (or the reverse), which is rarely
    meant; MuJoCo's and Drake's mimic constraints and MoveIt only handle 1-dof joints, and a
    mimic of a fixed, planar or floating joint has no single value to follow.

    Fails:
        <joint name="slide" type="prismatic">...<mimic joint="elbow"/></joint>
        <joint name="elbow" type="revolute">...</joint>

    Passes:
        <joint name="wrist" type="revolute">...<mimic joint="elbow"/></joint>
        <joint name="elbow" type="revolute">...</joint>

    Fix: none: whether the type or the mimic is wrong is not in the file.

    Options: none
    """

    code = "TP08"
    name = "mimic-type-mismatch"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        by_name = topology(ctx.robot).joints_by_name
        for joint in ctx.robot.joints or ():
            if joint.mimic is None or not joint.mimic.joint or joint.mimic.joint not in by_name:
                continue
            leader = by_name[joint.mimic.joint][0]
            mine, theirs = _KIND.get(joint.type or ""), _KIND.get(leader.type or "")
            if theirs is None and leader.type is not None:
                yield Finding(f"joint {q(joint.name)} mimics {leader.type} joint {q(leader.name)}, "
                              f"which has no single value to follow", span_of(joint.mimic, joint))
            elif mine is not None and theirs is not None and mine != theirs:
                yield Finding(f"{joint.type} joint {q(joint.name)} mimics {leader.type} joint "
                              f"{q(leader.name)} ({mine} follows {theirs})", span_of(joint.mimic, joint))
