"""DH01 dh-convention-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._dh import issue_findings

__all__ = ["DHConventionMissing"]


class DHConventionMissing(Rule):
    """A DH table (YAML or TOML) that does not say which DH convention it uses, or names an unknown one.

    Why: standard (distal: a_i, alpha_i) and modified (proximal, Craig: a_{i-1}, alpha_{i-1})
    DH put the same four numbers in different places: read in the wrong convention, the table is
    another robot with no error anywhere. robokin never guesses. A CSV table cannot hold the
    convention; it is reported as a warning there (give --convention where it is read).

    Fails:
        name: arm
        joints:
          - {type: revolute, a: 0.3, alpha: 0, d: 0, theta: 0}

    Passes:
        name: arm
        convention: standard
        joints:
          - {type: revolute, a: 0.3, alpha: 0, d: 0, theta: 0}

    Fix: none: the convention is what the table's author used; guessing it changes the kinematics.

    Options: none
    """

    code = "DH01"
    name = "dh-convention-missing"
    severity = "error"
    kinds = ("dh",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        yield from issue_findings(ctx, self.code)
