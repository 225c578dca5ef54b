"""SC07 vector-wrong-length."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["VectorWrongLength"]


class VectorWrongLength(Rule):
    """A vector attribute with the wrong number of components.

    A vector attribute with the wrong number of components (``xyz``, ``rpy``, ``size``,
    ``rgba``, ``scale``, ``quat_xyzw``).

    Why: urdfdom rejects ``xyz="0 0"``; lenient readers pad with zeros or drop the extra value,
    so the pose or size each consumer uses is a guess.

    Fails:
        <origin xyz="0 0.1" rpy="0 0 0"/>

    Passes:
        <origin xyz="0 0.1 0" rpy="0 0 0"/>

    Fix: none: the missing or extra component cannot be told.

    Options: none
    """

    code = "SC07"
    name = "vector-wrong-length"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "count":
                yield Finding(str(getattr(p, "message", "vector with the wrong number of values")),
                              getattr(p, "span", None) or file_span(ctx))
