"""KN03 rpy-gimbal-lock."""

from __future__ import annotations

import math
from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import is_finite, iter_origins, num, opt, span_of

__all__ = ["RpyGimbalLock"]

#: roll and yaw within this of 0 [rad] make a pitch of +-pi/2 unambiguous
_ZERO = 1e-9


class RpyGimbalLock(Rule):
    """An ``<origin rpy>`` whose pitch is near +-pi/2 (gimbal lock) and whose roll or yaw is not 0.

    Why: at pitch +-pi/2 roll and yaw turn about the same axis, so only their sum (or
    difference) matters: tools that convert to and from rpy (xacro macros, exporters, robokin's
    own writer) may return other values, and a small edit of the numbers can swing the frame far.
    The frame itself is fine; a quaternion (URDF 1.1 ``quat_xyzw``) states it without ambiguity.
    ``rpy="0 1.5708 0"`` (roll and yaw both 0, within 1e-9 rad) is the form every converter
    writes for that frame, so it is not reported.

    Fails:
        <origin xyz="0 0 0" rpy="0.3 1.5707963 0.2"/>

    Passes:
        <origin xyz="0 0 0" rpy="0.3 1.2 0.2"/>
        <origin xyz="0 0 0" rpy="0 1.5707963 0"/>

    Fix: none: the same rotation in another form changes nothing for consumers; rewriting it is a
    matter of taste.

    Options: tolerance (float, 1e-3): distance from +-pi/2 [rad] that counts as near
    """

    code = "KN03"
    name = "rpy-gimbal-lock"
    severity = "info"
    options = {"tolerance": 1e-3}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        tol = float(opt(self, ctx, "tolerance"))
        for owner, pose in iter_origins(ctx.robot):
            rpy = pose.rpy
            if rpy is None or pose.quat_xyzw is not None or len(rpy) != 3 or not is_finite(*rpy):
                continue
            pitch = math.remainder(float(rpy[1]), 2 * math.pi)
            if abs(float(rpy[0])) <= _ZERO and abs(float(rpy[2])) <= _ZERO:
                continue  # the canonical form of the frame: nothing to be ambiguous about
            if abs(abs(pitch) - math.pi / 2) <= tol:
                yield Finding(f"{owner}: origin pitch {num(rpy[1])} rad is at +-pi/2 (gimbal lock): roll "
                              f"{num(rpy[0])} and yaw {num(rpy[2])} rad are not unique", span_of(pose))
