"""JL02 joint-limits-inverted."""

from __future__ import annotations

from collections.abc import Iterator

from ..fixes.model import FixProposal, SetAttr, number
from ..rule import CheckContext, Finding, Rule
from ._util import is_finite, iter_limits, joint_units, num, q, span_of
from ._version import urdf_version

__all__ = ["JointLimitsInverted"]


class JointLimitsInverted(Rule):
    """A joint whose lower limit is above its upper limit.

    Why: the range is empty, so no position is valid: IK and planners (MoveIt, TRAC-IK) find no
    solution, Gazebo clamps to an arbitrary bound, Drake and Pinocchio reject the model. Usually
    the two values were swapped, or a sign was lost. An absent bound counts as 0, as in URDF
    1.0 and 1.1 (from 1.2 an absent bound is JL01's error). urdfdom refuses it from URDF 1.2.

    Fails:
        <joint name="elbow" type="revolute">...<limit lower="1.2" upper="0.5" effort="10" velocity="1"/></joint>

    Passes:
        <joint name="elbow" type="revolute">...<limit lower="0.5" upper="1.2" effort="10" velocity="1"/></joint>

    Fix (unsafe): lower and upper are swapped. Review it: the values may have been right and
    the sign lost, or the joint axis flipped.

    Options: none
    """

    code = "JL02"
    name = "joint-limits-inverted"
    severity = "error"
    fix_kinds = ("unsafe",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        version = urdf_version(ctx.robot)
        for joint, limit in iter_limits(ctx.robot, ("revolute", "prismatic")):
            if limit.lower is None and limit.upper is None:
                continue
            if (limit.lower is None or limit.upper is None) and version is not None and version >= (1, 2):
                continue  # absent means unbounded in 1.2: JL01 reports it
            lower = 0.0 if limit.lower is None else limit.lower
            upper = 0.0 if limit.upper is None else limit.upper
            if not is_finite(lower, upper) or lower <= upper:
                continue
            unit = joint_units(joint.type)[0]
            lo = num(lower) + ("" if limit.lower is not None else " (absent, default)")
            hi = num(upper) + ("" if limit.upper is not None else " (absent, default)")
            fix = None
            if limit.span is not None:
                fix = FixProposal(False, f"swap the limits: lower {number(upper)}, upper {number(lower)}",
                                  (SetAttr(limit.span, "lower", number(upper)),
                                   SetAttr(limit.span, "upper", number(lower))))
            yield Finding(f"joint {q(joint.name)}: lower {lo} {unit} > upper {hi} {unit}",
                          span_of(limit, joint), fix=fix)
