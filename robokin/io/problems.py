"""Value-level problems the lenient URDF reader records instead of raising.

With ``problems=[]`` passed to the reader, a value outside URDF's grammar becomes ``None`` in the
model and a :class:`ParseProblem` in the list; the ``check`` rules turn them into findings. Without
a list, the first such problem raises :class:`robokin.errors.ParseError` with file:line:column.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..model import SourceSpan

__all__ = ["ParseProblem", "PROBLEM_KINDS"]

#: kind -> meaning
PROBLEM_KINDS = {
    "number": "a number outside URDF's grammar (not finite, not ASCII, digit separators, comma decimal)",
    "count": "a vector with the wrong number of components",
    "doctype": "a DOCTYPE or entity declaration (never resolved)",
    "xacro-markup": "xacro markup in a plain .urdf file (not expanded)",
}


@dataclass(frozen=True)
class ParseProblem:
    """One problem found while reading.

    Attributes:
        kind: one of :data:`PROBLEM_KINDS`.
        message: what is wrong, naming the attribute and the text found.
        span: where (line and column of the element holding the value).
        attribute: the attribute name, when the problem is in an attribute.
    """

    kind: str
    message: str
    span: SourceSpan | None = None
    attribute: str | None = None
