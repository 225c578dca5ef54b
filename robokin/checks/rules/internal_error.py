"""RK00 internal-error: a rule or the loader failed unexpectedly (a robokin bug, reported as data)."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule

__all__ = ["InternalError"]


class InternalError(Rule):
    """A rule, or the reader, raised an unexpected exception on this file.

    Why: a checker that crashes on one file checks nothing after it. robokin turns the exception
    into this finding, naming the rule and the exception, checks every other rule and file, and
    exits with 2 (an internal error) so that CI does not mistake the run for a clean one. Please
    report it with the file that caused it.

    Failing: any input that makes a rule raise, for example a third-party rule with a bug::

        robokin check robot.urdf
        robot.urdf:0:0: RK00 [error] rule XY01 (my-rule) failed: ZeroDivisionError: division by zero

    Passing: every rule runs to the end.

    Fix: none: an internal error is robokin's to fix.

    Options: none. The engine reports it; it cannot be turned off.
    """

    code = "RK00"
    name = "internal-error"
    severity = "error"
    kinds = ("urdf", "xacro", "dh")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        """Implemented by the engine (robokin.checks.engine); yields nothing here."""
        return iter(())
