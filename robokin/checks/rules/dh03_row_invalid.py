"""DH03 dh-row-invalid."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._dh import issue_findings

__all__ = ["DHRowInvalid"]


class DHRowInvalid(Rule):
    """A DH row that DH cannot mean.

    A DH row that DH cannot mean: no type or not revolute/prismatic, a missing a/alpha/d/theta,
    a value that is not a number, or a variable in the wrong place (a prismatic row with a
    variable theta, a revolute row with a variable d, or both).

    Why: a DH row is one joint with one variable: q adds to theta (revolute) or to d (prismatic),
    and the other three values are constants. A row written with theta = q2 on a prismatic joint
    (or d and theta both variable) describes a joint DH cannot express; robokin's reader refuses it,
    and other tools silently drop one of the variables.

    Fails:
        - {type: prismatic, a: 0, alpha: 0, d: 0, theta: q2}

    Passes:
        - {type: prismatic, a: 0, alpha: 0, d: 0, theta: 0}

    Fix: none: what the row should hold is not in the table.

    Options: none
    """

    code = "DH03"
    name = "dh-row-invalid"
    severity = "error"
    kinds = ("dh",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        yield from issue_findings(ctx, self.code)
