"""Findings as data: a Diagnostic is what a rule says about one place in one file."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from enum import Enum
from typing import Any

__all__ = ["Severity", "Diagnostic"]


class Severity(str, Enum):
    ERROR = "error"
    WARNING = "warning"
    INFO = "info"

    @property
    def rank(self) -> int:
        """2 for error, 1 for warning, 0 for info."""
        return {"error": 2, "warning": 1, "info": 0}[self.value]


@dataclass(frozen=True, order=True)
class Diagnostic:
    """One finding. Sorts by file, then position, then code.

    Attributes:
        path: the file the finding is in (for xacro: the xacro file, and line and column point
            into its expanded document; for an element that came from an included file, that
            file, and line and column point into it).
        line, column: 1-based; 0 when the finding concerns the whole file.
        code: the rule's stable code, such as ``IN02``.
        name: the rule's kebab name, such as ``inertia-not-positive-definite``.
        severity: ``"error"``, ``"warning"`` or ``"info"``.
        message: what is wrong, naming the link or joint and the values with units.
        element: the element path, such as ``link[@name='base']/inertial/inertia``.
        fix: the :class:`~robokin.checks.fixes.model.Fix` that repairs it, or None (not compared).
    """

    path: str
    line: int
    column: int
    code: str
    name: str
    severity: str
    message: str
    element: str = ""
    fix: Any = field(default=None, compare=False)

    def to_dict(self) -> dict[str, object]:
        out = asdict(self)
        out["fix"] = self.fix.to_dict() if self.fix is not None else None
        return out
