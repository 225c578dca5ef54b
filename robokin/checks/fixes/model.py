"""What a fix is: what a rule proposes (changes anchored at elements) and what it becomes (text edits).

A rule proposes a :class:`FixProposal`: whether it is safe, a message, and changes anchored at
the elements the model read (:class:`SetAttr`, :class:`InsertChild`, :class:`TextEdit`). The
engine resolves it, against the checked file or, for xacro, against the xacro sources the
elements came from, into a :class:`Fix` of :class:`Edit` objects: minimal text replacements at
1-based line and column (end exclusive, columns in code points), every other byte untouched.
A change that cannot be placed (a xacro value computed from properties, a file outside the
checked paths) turns the whole fix into one to make by hand: no edits, and the message says
where and what to write.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ...model import SourceSpan

__all__ = ["SetAttr", "InsertChild", "TextEdit", "Change", "FixProposal", "Position", "Edit", "Fix", "number",
           "vector"]


@dataclass(frozen=True)
class SetAttr:
    """Set attribute ``attr`` of the element whose start tag is at ``span`` to ``value`` (inserted
    after the last attribute when absent). ``value`` is plain text; it is escaped for XML."""

    span: SourceSpan
    attr: str
    value: str


@dataclass(frozen=True)
class InsertChild:
    """Insert ``lines`` (one element, already formatted, without indentation) as the first child of
    the element at ``span``, indented like its children (a self-closing tag is opened)."""

    span: SourceSpan
    lines: tuple[str, ...]


@dataclass(frozen=True)
class TextEdit:
    """Replace ``[start, end)`` (offsets in the checked file's own text) by ``text``: for what is no
    element, such as the XML declaration. Only for a file checked as itself (not a xacro expansion)."""

    start: int
    end: int
    text: str


Change = SetAttr | InsertChild | TextEdit


@dataclass(frozen=True)
class FixProposal:
    """What a rule yields with a finding: a fix to resolve.

    Attributes:
        safe: True when a user would accept it without reading it; False when it should be reviewed.
        message: what the fix does, e.g. ``normalise the axis to (0 0 1)``.
        changes: the changes, all applied or none.
    """

    safe: bool
    message: str
    changes: tuple[Change, ...]


@dataclass(frozen=True, order=True)
class Position:
    """1-based line and column (code points) in a file."""

    line: int
    column: int

    def to_dict(self) -> dict[str, int]:
        return {"line": self.line, "column": self.column}


@dataclass(frozen=True)
class Edit:
    """Replace the text from ``start`` up to (not including) ``end`` in ``path`` by ``text``.

    ``offsets`` are the same span as character offsets into the file's decoded text (for applying)."""

    path: str
    start: Position
    end: Position
    text: str
    offsets: tuple[int, int] = (0, 0)

    def to_dict(self) -> dict[str, Any]:
        return {"path": self.path, "start": self.start.to_dict(), "end": self.end.to_dict(), "text": self.text}


@dataclass(frozen=True)
class Fix:
    """A resolved fix: the contract's ``{"safe", "message", "edits"}``. No edits: a fix by hand
    (the message says where and what to write)."""

    safe: bool
    message: str
    edits: tuple[Edit, ...] = ()

    @property
    def applicable(self) -> bool:
        return bool(self.edits)

    def to_dict(self) -> dict[str, Any]:
        return {"safe": self.safe, "message": self.message, "edits": [e.to_dict() for e in self.edits]}


def number(x: float) -> str:
    """A number as a fix writes it: the shortest text that reads back as the same float
    (``1``, ``0.5``, ``1e-06``); ``-0`` as ``0``."""
    x = float(x)
    if x == 0:
        return "0"
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def vector(xs: tuple[float, ...] | list[float]) -> str:
    """Numbers as a URDF vector attribute: ``0 0 1``."""
    return " ".join(number(x) for x in xs)
