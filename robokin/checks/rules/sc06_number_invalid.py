"""SC06 number-invalid."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["NumberInvalid"]


class NumberInvalid(Rule):
    """A number outside URDF's grammar (nan, inf, 1,5, 1_000, non-ASCII digits).

    A number outside URDF's grammar: not finite (nan, inf), non-ASCII digits, a comma
    decimal, digit separators, or not a number at all.

    Why: urdfdom reads numbers with the C locale and rejects what it cannot read; other
    readers accept ``inf`` or ``1,5`` under some locales, so the file means different robots to
    different consumers. robokin reads such a value as absent and reports it here.

    Fails:
        <inertial><mass value="1,5"/></inertial>

    Passes:
        <inertial><mass value="1.5"/></inertial>

    Options: none
    """

    code = "SC06"
    name = "number-invalid"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "number":
                yield Finding(str(getattr(p, "message", "invalid number")),
                              getattr(p, "span", None) or file_span(ctx))
