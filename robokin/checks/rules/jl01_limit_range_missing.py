"""JL01 joint-limit-range-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, joint_units, num, q, span_of
from ._version import urdf_version

__all__ = ["JointLimitRangeMissing"]


class JointLimitRangeMissing(Rule):
    """A revolute or prismatic ``<limit>`` without ``lower`` or ``upper``.

    Why: URDF's default for an absent bound is 0, so ``<limit effort="5" velocity="1"/>`` on a
    revolute joint means the range [0, 0]: the joint cannot move. That is rarely meant; write
    both bounds (or use a continuous joint for an unbounded rotation). Pinocchio and Drake take
    the [0, 0] literally, so IK and planning on them never move the joint: an error under
    ``--target pinocchio`` or ``drake``.

    From URDF 1.2 this is an error: urdfdom 6 refuses the joint ("revolute and prismatic joints
    must have both lower and upper position limits specified in URDF version 1.2 or later"), and
    an absent bound there would mean unbounded, not 0.

    Fails:
        <joint name="elbow" type="revolute">...<limit effort="5" velocity="1"/></joint>

    Passes:
        <joint name="elbow" type="revolute">...<limit lower="-2" upper="2" effort="5" velocity="1"/></joint>

    Fix: none: the missing bound is not in the file.

    Options: none
    """

    code = "JL01"
    name = "joint-limit-range-missing"
    severity = "warning"
    target_severity = {"pinocchio": "error", "drake": "error"}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        version = urdf_version(ctx.robot)
        for joint, limit in iter_limits(ctx.robot, ("revolute", "prismatic")):
            missing = [a for a in ("lower", "upper") if getattr(limit, a) is None]
            if not missing:
                continue
            unit = joint_units(joint.type)[0]
            if version is not None and version >= (1, 2):
                yield Finding(f"{joint.type} joint {q(joint.name)}: <limit> has no {' and no '.join(missing)}; "
                              f"URDF {ctx.robot.version} requires both bounds (urdfdom refuses the joint)",
                              span_of(limit, joint), severity="error")
                continue
            if len(missing) == 2:
                what = f"has neither lower nor upper: both default to 0 {unit}, so the joint cannot move"
            else:
                other = "upper" if missing[0] == "lower" else "lower"
                what = (f"has no {missing[0]} (defaults to 0 {unit}; {other} is "
                        f"{num(getattr(limit, other))} {unit})")
            yield Finding(f"{joint.type} joint {q(joint.name)}: <limit> {what}", span_of(limit, joint))
