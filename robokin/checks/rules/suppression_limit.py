"""RK04 suppression-limit: suppression comments or selectors past what robokin reads."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule

__all__ = ["SuppressionLimit"]


class SuppressionLimit(Rule):
    """More suppression comments in a file, or more selectors in one comment, than robokin reads.

    Why: a file is untrusted input, and a comment naming 60,000 selectors, or 400,000 comments,
    made the check run for minutes. robokin reads the first 10,000 suppression comments of a
    file and the first 100 distinct selectors of a comment (there are about 60 rules, so a real
    comment never has more); the rest are ignored, so what they meant to suppress is reported.
    The engine implements this rule while reading the comments.

    Failing (a comment listing the same code 200 times and 150 others)::

        <!-- robokin: disable=IN01,IN01,...,X001,X002,...,X150 -->

    Passing::

        <!-- robokin: disable=IN01 -->

    Options: none.
    """

    code = "RK04"
    name = "suppression-limit"
    severity = "warning"
    kinds = ("urdf", "xacro", "dh")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        """Implemented by the engine (robokin.checks.engine); yields nothing here."""
        return iter(())
