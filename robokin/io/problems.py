"""Value-level problems the lenient URDF reader records instead of raising.

With ``problems=[]`` passed to the reader, a value outside URDF's grammar becomes ``None`` in the
model (its text is kept in ``extra_attrs``, so that writing the model back loses nothing) and a
:class:`ParseProblem` in the list; the ``check`` rules turn them into findings and the other
commands into warning lines, refusing the file only when the problem's ``scope`` is something
they compute. Without a list, the first value problem raises :class:`robokin.errors.ParseError`
with file:line:column; what the XML layer tolerates (a non-1.0 declaration, undeclared namespace
prefixes) never raises.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..model import SourceSpan

__all__ = ["ParseProblem", "PROBLEM_KINDS", "PROBLEM_SCOPES"]

#: kind -> meaning
PROBLEM_KINDS = {
    "number": "a number outside URDF's grammar (not finite, not ASCII, digit separators, comma decimal)",
    "count": "a vector with the wrong number of components",
    "doctype": "a DOCTYPE or entity declaration (never resolved)",
    "xacro-markup": "xacro markup in a plain .urdf file (not expanded)",
    "xml-version": "an XML declaration whose version is not 1.0 (or that has none)",
    "xml-declaration-position": "an XML declaration after blank text or a comment",
    "namespace": "an undeclared namespace prefix or another namespace error (kept verbatim)",
}

#: scope -> what a problem of that scope touches; a command refuses a file only for the scopes
#: it computes (see :func:`robokin.cli._common.load_robot`).
PROBLEM_SCOPES = {
    "hostile": "input robokin refuses everywhere (a DOCTYPE with an internal subset)",
    "kinematics": "a joint's origin, axis, parent, child, limit (lower, upper, effort, velocity) or mimic",
    "document": "the XML around the description (declaration, namespaces, xacro markup); nothing is lost",
    "description": "anything else (geometry, inertia, materials, dynamics, ...): the value is kept as "
                   "written for convert, and reads as absent",
}


@dataclass(frozen=True)
class ParseProblem:
    """One problem found while reading.

    Attributes:
        kind: one of :data:`PROBLEM_KINDS`.
        message: what is wrong, naming the attribute and the text found.
        span: where (line and column of the element holding the value).
        attribute: the attribute name, when the problem is in an attribute.
        scope: what it touches, one of :data:`PROBLEM_SCOPES`.
    """

    kind: str
    message: str
    span: SourceSpan | None = None
    attribute: str | None = None
    scope: str = "description"
