"""SC11 inertial-incomplete."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["InertialIncomplete"]

_MOMENTS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")


class InertialIncomplete(Rule):
    """An incomplete <inertial>: no mass, no inertia, or missing inertia entries.

    An ``<inertial>`` without ``<mass value>``, without ``<inertia>``, or with an
    ``<inertia>`` missing some of ixx, ixy, ixz, iyy, iyz, izz.

    Why: urdfdom refuses an inertial without mass or an inertia without all six entries;
    lenient readers fill in zeros, which gives a singular tensor that physics engines reject or
    that makes the body spin without bound.

    Fails:
        <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial>

    Passes:
        <inertial><mass value="1"/>
          <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>

    Options: none
    """

    code = "SC11"
    name = "inertial-incomplete"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link in ctx.robot.links or ():
            inertial = link.inertial
            if inertial is None:
                continue
            if inertial.mass is None:
                yield Finding(f"link {q(link.name)}: <inertial> has no <mass value>",
                              span_of(inertial.mass_span, inertial, link))
            if inertial.inertia is None:
                yield Finding(f"link {q(link.name)}: <inertial> has no <inertia>", span_of(inertial, link))
                continue
            missing = [a for a in _MOMENTS if getattr(inertial.inertia, a) is None]
            if missing:
                yield Finding(f"link {q(link.name)}: <inertia> lacks {', '.join(missing)}",
                              span_of(inertial.inertia, inertial, link))
