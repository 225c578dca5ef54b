"""JL07 continuous-joint-limits."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, num, q, span_of

__all__ = ["ContinuousJointLimits"]


class ContinuousJointLimits(Rule):
    """A continuous joint with ``lower`` or ``upper`` in its ``<limit>``.

    Why: a continuous joint has no position limits by definition; urdfdom and every consumer
    ignore the bounds, so the range the author meant is not enforced anywhere. Make it a
    revolute joint if the range matters, or drop the bounds (keep effort and velocity).

    Fails:
        <joint name="wheel" type="continuous">...<limit lower="-3.14" upper="3.14" effort="5" velocity="10"/></joint>

    Passes:
        <joint name="wheel" type="continuous">...<limit effort="5" velocity="10"/></joint>

    Fix: none: whether the joint is continuous or the limits are right is not in the file.

    Options: none
    """

    code = "JL07"
    name = "continuous-joint-limits"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint, limit in iter_limits(ctx.robot, ("continuous",)):
            given = [f"{a} {num(getattr(limit, a))} rad" for a in ("lower", "upper") if getattr(limit, a) is not None]
            if given:
                yield Finding(f"continuous joint {q(joint.name)} has {' and '.join(given)}, which every "
                              "consumer ignores; use a revolute joint to bound it", span_of(limit, joint))
