"""Which findings the suppressions cover, in time linear in what the file holds.

:meth:`Suppression.covers <robokin.checks.suppressions.Suppression.covers>` says what a single
suppression covers. Asked for every pair, that is findings x suppressions (x selectors): a file
with 10,000 suppressions and 10,000 findings, or one comment with 60,000 selectors, took minutes.
Here the question is turned around: the findings are indexed once (by rule, by every prefix of
their element path, by line), and each suppression looks up only the findings it can cover:

- a selector names rules through :class:`SelectorIndex` (a code, a code prefix, a rule name or
  ``ALL``, looked up in sets, never compared with every rule);
- a ``disable-file`` (or a comment before the root) covers every finding of its rules;
- an element suppression covers the findings whose element path is its path or below it (by a
  dictionary keyed on the path prefixes), and those without a path within its lines;
- a suppression without an element covers the findings on its lines (a range in a sorted list).

Each finding is marked covered once: a bucket already marked is not walked again, and marked runs
of a sorted list are skipped through "next unmarked" links, so many suppressions of one element
cost a lookup each. The result equals asking :meth:`covers` for every pair (a property test
checks it).
"""

from __future__ import annotations

import bisect
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .diagnostic import Diagnostic
    from .suppressions import Suppression

__all__ = ["SelectorIndex", "apply_suppressions"]

Rule_ = tuple[str, str]  # (code, name) of a rule


class SelectorIndex:
    """The rules a selector names, among a fixed set of ``(code, name)`` pairs.

    Equivalent to :func:`robokin.checks.suppressions.covers_code` asked for every pair: ``ALL``
    (any case) names all; a code (any case) itself; a rule name (any case) its rule; an
    alphanumeric selector every code it begins.
    """

    def __init__(self, rules: Iterable[Rule_]) -> None:
        self.rules: frozenset[Rule_] = frozenset(rules)
        self._by_code: dict[str, set[Rule_]] = {}
        self._by_name: dict[str, set[Rule_]] = {}
        self._by_prefix: dict[str, set[Rule_]] = {}
        for code, name in self.rules:
            self._by_code.setdefault(code, set()).add((code, name))
            self._by_name.setdefault(name, set()).add((code, name))
            for k in range(1, len(code) + 1):
                self._by_prefix.setdefault(code[:k], set()).add((code, name))

    def named(self, selector: str) -> frozenset[Rule_] | set[Rule_]:
        """The pairs ``selector`` names (empty when it names none)."""
        s = selector.strip()
        up = s.upper()
        if up == "ALL":
            return self.rules
        out = set(self._by_code.get(up, ()))
        out |= self._by_name.get(s.lower(), set())
        if s.isalnum():
            out |= self._by_prefix.get(up, set())
        return out

    def named_by_any(self, selectors: Sequence[str]) -> frozenset[Rule_] | set[Rule_]:
        """The pairs any of ``selectors`` names; every pair when there are none (a bare disable)."""
        if not selectors:
            return self.rules
        out: set[Rule_] = set()
        for s in selectors:
            found = self.named(s)
            if found is self.rules:
                return self.rules
            out |= found
        return out


class _Lines:
    """Finding indices sorted by line, with "next unmarked" links to skip marked runs."""

    def __init__(self) -> None:
        self.lines: list[int] = []
        self.items: list[int] = []
        self._next: list[int] = []

    def add(self, line: int, item: int) -> None:
        self.lines.append(line)
        self.items.append(item)

    def freeze(self) -> None:
        order = sorted(range(len(self.lines)), key=self.lines.__getitem__)
        self.lines = [self.lines[i] for i in order]
        self.items = [self.items[i] for i in order]
        self._next = list(range(len(self.lines) + 1))

    def _find(self, i: int) -> int:
        root = i
        while self._next[root] != root:
            root = self._next[root]
        while self._next[i] != root:  # path compression
            self._next[i], i = root, self._next[i]
        return root

    def cover(self, start: int, end: int, covered: list[bool]) -> bool:
        """Mark the findings on lines ``start``..``end``; whether there is any (marked before or not)."""
        lo = bisect.bisect_left(self.lines, start)
        hi = bisect.bisect_right(self.lines, end)
        j = self._find(lo)
        while j < hi:
            covered[self.items[j]] = True
            self._next[j] = j + 1
            j = self._find(j + 1)
        return lo < hi


class _Findings:
    """The findings of one file, indexed for :func:`apply_suppressions`."""

    def __init__(self, diagnostics: Sequence[Diagnostic]) -> None:
        self.covered = [False] * len(diagnostics)
        self.by_rule: dict[Rule_, list[int]] = {}
        self.by_path: dict[tuple[str, Rule_], list[int]] = {}
        self.lines: dict[Rule_, _Lines] = {}       # every finding with a line
        self.bare_lines: dict[Rule_, _Lines] = {}  # those without an element path
        self._done: set[tuple] = set()
        for i, d in enumerate(diagnostics):
            rule = (d.code, d.name)
            self.by_rule.setdefault(rule, []).append(i)
            if d.element:
                parts = d.element.split("/")
                for k in range(1, len(parts) + 1):
                    self.by_path.setdefault(("/".join(parts[:k]), rule), []).append(i)
            if d.line > 0:
                self.lines.setdefault(rule, _Lines()).add(d.line, i)
                if not d.element:
                    self.bare_lines.setdefault(rule, _Lines()).add(d.line, i)
        for lines in (*self.lines.values(), *self.bare_lines.values()):
            lines.freeze()

    def _bucket(self, key: tuple, items: list[int] | None) -> bool:
        if not items:
            return False
        if key not in self._done:  # marked once; later suppressions only learn it is not empty
            self._done.add(key)
            for i in items:
                self.covered[i] = True
        return True

    def cover(self, sup: Suppression, rule: Rule_) -> bool:
        """Mark what ``sup`` covers of ``rule``'s findings; whether it covers any."""
        if sup.file_level or sup.whole_document:
            return self._bucket(("*", rule), self.by_rule.get(rule))
        hit = False
        if sup.element:
            hit = self._bucket(("p", sup.element, rule), self.by_path.get((sup.element, rule)))
            lines = self.bare_lines.get(rule)  # findings without a path: by line
        else:
            lines = self.lines.get(rule)
        if lines is not None and sup.start_line <= sup.end_line:
            hit = lines.cover(max(sup.start_line, 1), sup.end_line, self.covered) or hit
        return hit


def apply_suppressions(diagnostics: Iterable[Diagnostic], suppressions: Sequence[Suppression]
                       ) -> list[Diagnostic]:
    """The diagnostics no suppression covers; marks the suppressions that covered something
    (``used``). The same answer as asking :meth:`Suppression.covers` for every pair."""
    diags = list(diagnostics)
    if not suppressions or not diags:
        return diags
    findings = _Findings(diags)
    selectors = SelectorIndex(findings.by_rule)
    for sup in suppressions:
        for rule in selectors.named_by_any(sup.codes):
            if findings.cover(sup, rule):
                sup.used = True
    return [d for d, gone in zip(diags, findings.covered) if not gone]
