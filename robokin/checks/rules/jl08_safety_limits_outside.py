"""JL08 safety-limits-outside."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import joint_units, num, q, span_of

__all__ = ["SafetyLimitsOutside"]


class SafetyLimitsOutside(Rule):
    """Safety-controller soft limits outside the joint's hard limits.

    A ``<safety_controller>`` whose soft limits lie outside the joint's hard limits, or whose
    soft lower limit is above its soft upper limit.

    Why: the safety controller (pr2_controller_manager, ros_control's joint_limits_interface)
    starts pushing back at the soft limits; beyond the hard limits they never engage, and the
    joint hits its stop at full speed.

    Fails:
        <limit lower="-1" upper="1" effort="10" velocity="1"/>
        <safety_controller soft_lower_limit="-1.2" soft_upper_limit="0.9" k_position="10" k_velocity="1"/>

    Passes:
        <limit lower="-1" upper="1" effort="10" velocity="1"/>
        <safety_controller soft_lower_limit="-0.9" soft_upper_limit="0.9" k_position="10" k_velocity="1"/>

    Fix: none: which of the soft and hard limits is wrong is not in the file.

    Options: none
    """

    code = "JL08"
    name = "safety-limits-outside"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint in ctx.robot.joints or ():
            sc = joint.safety_controller
            if sc is None:
                continue
            unit = joint_units(joint.type)[0]
            span = span_of(sc, joint)
            soft_lo, soft_hi = sc.soft_lower_limit, sc.soft_upper_limit
            if soft_lo is not None and soft_hi is not None and soft_lo > soft_hi:
                yield Finding(f"joint {q(joint.name)}: soft_lower_limit {num(soft_lo)} {unit} > "
                              f"soft_upper_limit {num(soft_hi)} {unit}", span)
            limit = joint.limit
            if joint.type not in ("revolute", "prismatic") or limit is None:
                continue
            lower, upper = limit.lower, limit.upper
            if soft_lo is not None and lower is not None and soft_lo < lower:
                yield Finding(f"joint {q(joint.name)}: soft_lower_limit {num(soft_lo)} {unit} is below "
                              f"the lower limit {num(lower)} {unit}", span)
            if soft_hi is not None and upper is not None and soft_hi > upper:
                yield Finding(f"joint {q(joint.name)}: soft_upper_limit {num(soft_hi)} {unit} is above "
                              f"the upper limit {num(upper)} {unit}", span)
