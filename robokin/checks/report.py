"""What ``robokin check`` found: the findings per file (:class:`FileResult`), the run's report
(:class:`CheckReport`) and its exit code."""

from __future__ import annotations

from dataclasses import dataclass, field

from ._engine_findings import INTERNAL_ERROR
from .diagnostic import Diagnostic, Severity
from .fixes.resolve import SourceTexts

__all__ = ["FileResult", "CheckReport", "exit_code_of"]


@dataclass
class FileResult:
    """The findings of one file.

    Attributes:
        path: the file as given (joined to its folder when found by a folder search).
        robot_name: ``<robot name>``, or None when the file could not be read.
        diagnostics: sorted findings.
        kind: ``"urdf"``, ``"xacro"`` or ``"dh"``.
        strict: warnings count as failures for this file (``--strict`` or its configuration).
        included_by: for a xacro fragment, the checked files that include it (empty for one that
            only defines macros and properties); None for a file checked on its own.
        expanded: a xacro file that was expanded (its positions are in the expansion); False
            when the expansion failed (the error's position is in the file itself).
    """

    path: str
    robot_name: str | None
    diagnostics: list[Diagnostic] = field(default_factory=list)
    kind: str = "urdf"
    strict: bool = False
    included_by: list[str] | None = None
    expanded: bool = False

    @property
    def fragment(self) -> bool:
        """True for a file checked only through the files that include it."""
        return self.included_by is not None

    def count(self, severity: str) -> int:
        return sum(d.severity == severity for d in self.diagnostics)


@dataclass
class CheckReport:
    """The result of one run: per-file findings, the notes met while loading plugins, and the
    texts the findings' fixes were computed against (see :mod:`robokin.checks.fixes`); ``fixed``
    counts the findings ``--fix`` repaired (None when it did not run)."""

    files: list[FileResult] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    sources: SourceTexts = field(default_factory=SourceTexts)
    fixed: int | None = None

    @property
    def diagnostics(self) -> list[Diagnostic]:
        return [d for f in self.files for d in f.diagnostics]

    def summary(self) -> dict[str, int]:
        """``{"files", "errors", "warnings", "infos"}`` counts."""
        return {"files": len(self.files),
                "errors": sum(f.count("error") for f in self.files),
                "warnings": sum(f.count("warning") for f in self.files),
                "infos": sum(f.count("info") for f in self.files)}

    @property
    def fragments(self) -> list[FileResult]:
        """The xacro fragments among ``files``, checked through the files that include them."""
        return [f for f in self.files if f.fragment]

    def rule_counts(self) -> list[tuple[str, str, str, int]]:
        """(code, name, severity, count) per rule and severity that found something, most severe
        first, then the most frequent."""
        counts: dict[tuple[str, str, str], int] = {}
        for d in self.diagnostics:
            counts[(d.code, d.name, d.severity)] = counts.get((d.code, d.name, d.severity), 0) + 1
        return sorted(((c, n, s, k) for (c, n, s), k in counts.items()),
                      key=lambda t: (-Severity(t[2]).rank, -t[3], t[0]))

    @property
    def exit_code(self) -> int:
        return exit_code_of(self)


def exit_code_of(report: CheckReport) -> int:
    """0 no errors; 1 errors (or warnings in a strict file); 2 an internal error occurred."""
    if any(d.code == INTERNAL_ERROR for d in report.diagnostics):
        return 2
    for f in report.files:
        if f.count("error") or (f.strict and f.count("warning")):
            return 1
    return 0
