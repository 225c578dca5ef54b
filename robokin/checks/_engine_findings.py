"""The findings the engine itself makes (the RK rules): an engine finding, and what a file's
suppression comments are reported for (RK01 stale, RK02 unknown selector, RK04 past the caps).

Selectors are looked up in sets (:class:`~robokin.checks.suppressions.SelectorIndex`), never
compared with every rule, so that many selectors and many suppressions stay linear.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..text import excerpt, printable
from .diagnostic import Diagnostic
from .rule import Rule
from .suppressions import MAX_SELECTORS, MAX_SUPPRESSIONS, SelectorIndex, Suppression

__all__ = ["INTERNAL_ERROR", "UNUSED_SUPPRESSION", "UNKNOWN_SUPPRESSION_CODE", "FILE_NOT_LOADED",
           "SUPPRESSION_LIMIT", "engine_diag", "suppression_findings"]

INTERNAL_ERROR = "RK00"
UNUSED_SUPPRESSION = "RK01"
UNKNOWN_SUPPRESSION_CODE = "RK02"
FILE_NOT_LOADED = "RK03"
SUPPRESSION_LIMIT = "RK04"


def engine_diag(path: str, code: str, message: str, line: int = 0, column: int = 0,
                severity: str | None = None) -> Diagnostic:
    """A finding of one of the engine's own rules (RK..), with the rule's name and severity."""
    from .registry import get_rule

    rule = get_rule(code)
    return Diagnostic(path, line, column, code, rule.name, severity or rule.severity, message)


def suppression_findings(path: str, sups: Sequence[Suppression], enabled_rules: Sequence[type[Rule]],
                         all_: Sequence[type[Rule]], ignored: int = 0) -> list[Diagnostic]:
    """RK01, RK02 and RK04 for a file's suppressions; selectors are looked up in sets
    (SelectorIndex), so that many selectors and many suppressions stay linear."""
    codes = {r.code for r in enabled_rules}
    rules = SelectorIndex((r.code, r.name) for r in all_)
    enabled = {(r.code, r.name) for r in enabled_rules}
    out = []
    if ignored and SUPPRESSION_LIMIT in codes:
        out.append(engine_diag(path, SUPPRESSION_LIMIT, f"{ignored:,} suppression comments past the first "
                                f"{MAX_SUPPRESSIONS:,} of the file are ignored"))
    for sup in sups:
        named = [rules.named(c) for c in sup.codes]
        if UNKNOWN_SUPPRESSION_CODE in codes:
            for c, found in zip(sup.codes, named):
                if not found:
                    out.append(engine_diag(path, UNKNOWN_SUPPRESSION_CODE,
                                            f"suppression names {excerpt(c)}, which is no rule code, group or name",
                                            sup.line, sup.column))
        if sup.dropped and SUPPRESSION_LIMIT in codes:
            out.append(engine_diag(path, SUPPRESSION_LIMIT, f"suppression names {sup.dropped:,} more distinct "
                                    f"selectors than the {MAX_SELECTORS} it is read for; they are ignored",
                                    sup.line, sup.column))
        meant = not sup.codes or any(not enabled.isdisjoint(found) for found in named)
        if not sup.used and meant and UNUSED_SUPPRESSION in codes:
            what = ", ".join(printable(c[:40]) for c in sup.codes[:10]) or "every rule"
            what += f" and {len(sup.codes) - 10} more" if len(sup.codes) > 10 else ""
            where = ("in this file" if sup.file_level else "in the document" if sup.whole_document
                     else f"in <{sup.element}>" if sup.element
                     else f"on line {sup.start_line}" if sup.start_line > 0
                     else "(no element follows it)")
            out.append(engine_diag(path, UNUSED_SUPPRESSION,
                                    f"suppression of {what} matches no finding {where}; remove it",
                                    sup.line, sup.column))
    return out
