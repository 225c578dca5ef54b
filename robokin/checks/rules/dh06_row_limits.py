"""DH06 dh-row-limits."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._dh import issue_findings

__all__ = ["DHRowLimits"]


class DHRowLimits(Rule):
    """A DH row with lower > upper, only one of lower/upper, or a velocity, effort or mass that is not positive.

    Why: the joint range is empty or half-defined, so IK and planning have nothing to search and
    the URDF written from the table (dh2urdf) would fail JL02; a zero or negative velocity,
    effort or mass is never meant (leave the key out where it is unknown).

    Fails:
        - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: 1.5, upper: -1.5}

    Passes:
        - {type: revolute, a: 0, alpha: 0, d: 0, theta: 0, lower: -1.5, upper: 1.5}

    Fix: none: a DH table is YAML, TOML or CSV, and robokin places edits only in XML; swap the
    limits by hand.

    Options: none
    """

    code = "DH06"
    name = "dh-row-limits"
    severity = "error"
    kinds = ("dh",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        yield from issue_findings(ctx, self.code)
