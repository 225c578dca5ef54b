"""DH04 dh-unknown-key."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._dh import issue_findings

__all__ = ["DHUnknownKey"]


class DHUnknownKey(Rule):
    """A key a DH table does not have: at the top level, in a row, or in units.

    Why: a misspelt key is ignored by hand-written loaders and refused by robokin's reader:
    ``lenght`` for a limit, ``offset`` for theta, ``joint`` for joints all mean the value the author
    wrote is not used.

    Fails:
        - {type: revolute, a: 0.3, alpha: 0, d: 0, theta: 0, offset: 0.1}

    Passes:
        - {type: revolute, a: 0.3, alpha: 0, d: 0, theta: 0.1}

    Fix: none: an unknown key may be a typo of several keys; renaming it is a guess.

    Options: none
    """

    code = "DH04"
    name = "dh-unknown-key"
    severity = "error"
    kinds = ("dh",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        yield from issue_findings(ctx, self.code)
