"""JL03 joint-limits-equal."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, joint_units, num, q, span_of

__all__ = ["JointLimitsEqual"]


class JointLimitsEqual(Rule):
    """A revolute or prismatic joint whose lower and upper limits are equal.

    Why: the joint cannot move, yet every consumer counts it as a degree of freedom: IK solvers
    and planners carry a dead variable, and Jacobian-based controllers see a singular column.
    If the joint is meant to be rigid, make it ``fixed``.

    Fails:
        <joint name="wrist" type="revolute">...<limit lower="0.3" upper="0.3" effort="1" velocity="1"/></joint>

    Passes:
        <joint name="wrist" type="fixed">...</joint>

    Fix: none: which bound is wrong is not in the file; a fixed joint may have been meant.

    Options: none
    """

    code = "JL03"
    name = "joint-limits-equal"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint, limit in iter_limits(ctx.robot, ("revolute", "prismatic")):
            if joint.mimic is not None:
                continue
            if limit.lower is not None and limit.upper is not None and limit.lower == limit.upper:
                unit = joint_units(joint.type)[0]
                yield Finding(f"{joint.type} joint {q(joint.name)}: lower = upper = {num(limit.lower)} {unit}, "
                              "so it cannot move; make it fixed", span_of(limit, joint))
