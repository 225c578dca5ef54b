"""JL09 joint-acceleration-negative."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, joint_units, num, q, span_of
from ._version import urdf_version

__all__ = ["JointAccelerationNegative"]

_ATTRIBUTES = ("acceleration", "deceleration", "jerk")


class JointAccelerationNegative(Rule):
    """A ``<limit acceleration>``, ``deceleration`` or ``jerk`` below zero (URDF 1.2 and later).

    Why: like effort and velocity, these are magnitudes: trajectory generators (ros2_control's
    joint limiters, Ruckig, MoveIt's time parameterization) use [-value, value], empty for a
    negative value. urdfdom 6 refuses the joint ("acceleration value is negative"). Applies from
    URDF 1.2, where these attributes exist; below 1.2 urdfdom ignores them (SC03 reports that).

    Fails:
        <robot name="r" version="1.2">...
          <limit lower="-1" upper="1" effort="10" velocity="2" acceleration="-5"/>...</robot>

    Passes:
        <robot name="r" version="1.2">...
          <limit lower="-1" upper="1" effort="10" velocity="2" acceleration="5" jerk="100"/>...</robot>

    Fix: none: the limit is the actuator's, not in the file.

    Options: none
    """

    code = "JL09"
    name = "joint-acceleration-negative"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        version = urdf_version(ctx.robot)
        if version is None or version < (1, 2):
            return
        for joint, limit in iter_limits(ctx.robot):
            base = joint_units(joint.type)[1].removesuffix("/s")
            units = {"acceleration": f"{base}/s^2", "deceleration": f"{base}/s^2", "jerk": f"{base}/s^3"}
            for attr in _ATTRIBUTES:
                value = getattr(limit, attr)
                if value is not None and value < 0:
                    yield Finding(f"joint {q(joint.name)}: {attr} {num(value)} {units[attr]} is negative",
                                  span_of(limit, joint))
