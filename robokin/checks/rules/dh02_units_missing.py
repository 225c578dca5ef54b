"""DH02 dh-units-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._dh import issue_findings

__all__ = ["DHUnitsMissing"]


class DHUnitsMissing(Rule):
    """A DH table that states no units (info), an unknown unit, or unmarked degrees (error).

    A table that states no units (info), names an unknown unit, or has angles that look like
    degrees without saying so (error).

    Why: units are optional and default to metres and radians, so a table copied from a paper in
    degrees or millimetres is read 57x or 1000x off without a word; robokin's reader refuses a
    value above 2 pi (4 pi for limits) in a table with no angle unit. Stating the units makes the
    table self-describing.

    Fails:
        convention: standard
        joints:
          - {type: revolute, a: 0, alpha: 90, d: 0.2, theta: 0}

    Passes:
        convention: standard
        units: {length: m, angle: deg}
        joints:
          - {type: revolute, a: 0, alpha: 90, d: 0.2, theta: 0}

    Fix: none: the units are the author's; guessing them scales the robot.

    Options: none
    """

    code = "DH02"
    name = "dh-units-missing"
    severity = "info"
    kinds = ("dh",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        yield from issue_findings(ctx, self.code)
