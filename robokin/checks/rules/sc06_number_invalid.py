"""SC06 number-invalid."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span
from ._version import urdf_version

#: ``<limit>`` attributes urdfdom does not read below URDF 1.2
_LIMITS_1_2 = ("acceleration", "deceleration", "jerk")

__all__ = ["NumberInvalid"]


class NumberInvalid(Rule):
    """A number outside URDF's grammar (nan, inf, 1,5, 1_000, non-ASCII digits).

    A number outside URDF's grammar: not finite (nan, inf), non-ASCII digits, a comma
    decimal, digit separators, or not a number at all.

    Why: urdfdom reads numbers with the C locale and rejects what it cannot read; other
    readers accept ``inf`` or ``1,5`` under some locales, so the file means different robots to
    different consumers. robokin reads such a value as absent (keeping its text for ``convert``)
    and reports it here. A bad ``acceleration``, ``deceleration`` or ``jerk`` of ``<limit>`` is
    only a warning below URDF 1.2, where urdfdom does not read them.

    Fails:
        <inertial><mass value="1,5"/></inertial>

    Passes:
        <inertial><mass value="1.5"/></inertial>

    Fix: none: the number that was meant cannot be told from a malformed one.

    Options: none
    """

    code = "SC06"
    name = "number-invalid"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        version = urdf_version(ctx.robot) if ctx.robot is not None else None
        ignored = version is not None and version < (1, 2)
        for p in ctx.problems or ():
            if getattr(p, "kind", None) != "number":
                continue
            message = str(getattr(p, "message", "invalid number"))
            span = getattr(p, "span", None) or file_span(ctx)
            if ignored and getattr(p, "attribute", None) in _LIMITS_1_2 and (span.element or "").endswith("limit"):
                yield Finding(message + " (urdfdom ignores it below URDF 1.2)", span, severity="warning")
            else:
                yield Finding(message, span)
