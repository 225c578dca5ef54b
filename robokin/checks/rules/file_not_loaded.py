"""RK03 file-not-loaded: the file could not be read and no more specific rule said why."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule

__all__ = ["FileNotLoaded"]


class FileNotLoaded(Rule):
    """The file could not be read into a robot model, for a reason no other rule reports.

    Why: a description that cannot be read cannot be checked; robokin reports it as a finding
    instead of stopping, and goes on with the other files. More specific rules (XML not well
    formed, a bad DH table, ...) report most load failures; this engine rule is the fallback for
    the rest, with the reader's message and the position it gives.

    Failing (not a description at all)::

        \\x89PNG\\r\\n\\x1a\\n...

    Passing::

        <robot name="r"><link name="base"/></robot>

    Fix: none: the file could not be read, so nothing in it can be placed.

    Options: none.
    """

    code = "RK03"
    name = "file-not-loaded"
    severity = "error"
    kinds = ("urdf", "xacro", "dh")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        """Implemented by the engine (robokin.checks.engine); yields nothing here."""
        return iter(())
