"""RK02 suppression-unknown-code: an inline suppression naming a code, group or name no rule has."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule

__all__ = ["SuppressionUnknownCode"]


class SuppressionUnknownCode(Rule):
    """An inline ``robokin: disable=...`` comment names a rule that does not exist.

    Why: a misspelt code suppresses nothing, so the finding it was meant for is still reported
    (or, worse, the comment was meant for a rule of a plugin that is not installed here). The
    engine implements this rule while reading the comments.

    Failing::

        <!-- robokin: disable=INN02 -->
        <link name="base"> ... </link>

    Passing (a code, a group such as ``IN``, or a rule name)::

        <!-- robokin: disable=IN02 -->
        <link name="base"> ... </link>

    Fix: none: the rule that was meant cannot be told.

    Options: none.
    """

    code = "RK02"
    name = "suppression-unknown-code"
    severity = "warning"
    kinds = ("urdf", "xacro", "dh")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        """Implemented by the engine (robokin.checks.engine); yields nothing here."""
        return iter(())
