"""RK01 unused-suppression: an inline ``robokin: disable`` comment that suppresses nothing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule

__all__ = ["UnusedSuppression"]


class UnusedSuppression(Rule):
    """An inline suppression comment that matches no finding.

    Why: a stale suppression hides the next real problem of that kind in that element, and it
    tells the reader that something is wrong where nothing is. Remove it (or fix its codes). The
    engine implements this rule after applying the suppressions. A suppression is only reported
    when at least one of its codes belongs to a rule that ran, so ``--select`` does not flood you.

    Failing (the limits are fine, nothing to suppress)::

        <!-- robokin: disable=JL01 -->
        <joint name="j1" type="revolute">
          <limit lower="-1" upper="1" effort="10" velocity="1"/>
          ...
        </joint>

    Passing (the comment silences a real finding, or is gone)::

        <joint name="j1" type="revolute">
          <limit lower="-1" upper="1" effort="10" velocity="1"/>
          ...
        </joint>

    Fix: none: a stale suppression may be meant for a rule that is off; remove it by hand.

    Options: none.
    """

    code = "RK01"
    name = "unused-suppression"
    severity = "warning"
    kinds = ("urdf", "xacro", "dh")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        """Implemented by the engine (robokin.checks.engine); yields nothing here."""
        return iter(())
