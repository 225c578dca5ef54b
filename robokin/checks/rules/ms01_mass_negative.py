"""MS01 mass-negative."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import num, q, span_of

__all__ = ["MassNegative"]


class MassNegative(Rule):
    """A link whose ``<mass value>`` is negative.

    Why: negative mass has no physical meaning; urdfdom's ``check_urdf`` accepts it, but Gazebo,
    MuJoCo and Drake refuse the model or integrate it into an explosion, and inverse dynamics
    (Pinocchio, KDL) return torques of the wrong sign.

    Fails:
        <inertial><mass value="-1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>

    Passes:
        <inertial><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>

    Fix: none: a negative mass is not surely a lost sign; the mass is the part's.

    Options: none
    """

    code = "MS01"
    name = "mass-negative"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link in ctx.robot.links or ():
            inertial = link.inertial
            if inertial is not None and inertial.mass is not None and inertial.mass < 0:
                yield Finding(f"link {q(link.name)}: mass {num(inertial.mass)} kg is negative",
                              span_of(inertial.mass_span, inertial, link))
