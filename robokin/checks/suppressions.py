"""Inline suppressions: ``<!-- robokin: disable=CODE[,CODE...] -->`` and ``<!-- robokin: disable-file -->``.

A ``disable`` comment right before an element covers that element and its children: a finding
is covered when its element path is the element's path or starts with it and ``/``; a finding
without an element path, when its line lies within the element's lines (so a sibling on the same
line, as in a URDF written on one line, is not covered). ``disable-file`` anywhere covers the
whole file. Codes may be codes, groups (code prefixes such as ``IN``) or rule names; without
``=CODES`` every rule is meant. In a DH table (YAML, TOML, CSV) the same words go in a ``#``
comment; ``disable`` then covers the next line.

Suppressions that cover nothing, and codes that name no rule, are reported by the engine
(``RK01 unused-suppression``, ``RK02 suppression-unknown-code``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from .diagnostic import Diagnostic

__all__ = ["Suppression", "parse_suppressions", "apply_suppressions", "covers_code"]

MARKER = "robokin:"
_DIRECTIVE_RE = re.compile(r"^\s*robokin:\s*(disable-file|disable)\b\s*(?:=\s*(.*?))?\s*$", re.S)
_XML_COMMENT_RE = re.compile(r"<!--(.*?)-->", re.S)
_HASH_COMMENT_RE = re.compile(r"#(.*)$", re.M)


@dataclass
class Suppression:
    """One suppression comment.

    Attributes:
        line, column: 1-based position of the comment.
        codes: the selectors it names (empty: every rule).
        file_level: ``disable-file``.
        element: the path of the element it covers ("" for the root or when unknown).
        start_line, end_line: the lines of the covered element (inclusive).
        whole_document: it stands before the root element, so it covers everything.
        used: set when it covered at least one finding.
    """

    line: int
    column: int
    codes: tuple[str, ...]
    file_level: bool
    element: str = ""
    start_line: int = 0
    end_line: int = 0
    whole_document: bool = False
    used: bool = field(default=False, compare=False)

    def covers(self, diag: Diagnostic) -> bool:
        """Whether this suppression silences ``diag`` (codes and place)."""
        if self.codes and not any(covers_code(c, diag.code, diag.name) for c in self.codes):
            return False
        if self.file_level or self.whole_document:
            return True
        if self.element and diag.element:  # both placed in the tree: the path decides, not the line
            return diag.element == self.element or diag.element.startswith(self.element + "/")
        return self.start_line <= diag.line <= self.end_line and diag.line > 0


def covers_code(selector: str, code: str, name: str) -> bool:
    """Whether a selector (code, group prefix, rule name or ``ALL``) names this rule."""
    s = selector.strip()
    return (s.upper() in (code, "ALL") or s.lower() == name
            or (s.isalnum() and code.startswith(s.upper())))


def _parse_directive(comment: str) -> tuple[bool, tuple[str, ...]] | None:
    m = _DIRECTIVE_RE.match(comment)
    if m is None:
        return None
    codes = tuple(c.strip() for c in (m.group(2) or "").split(",") if c.strip())
    return m.group(1) == "disable-file", codes


def _line_col(text: str, offset: int) -> tuple[int, int]:
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


def _scan(text: str, pattern: re.Pattern[str]) -> list[tuple[int, int, int, bool, tuple[str, ...]]]:
    """(offset, line, column, file_level, codes) of every directive comment, by a text scan."""
    out = []
    for m in pattern.finditer(text):
        parsed = _parse_directive(m.group(1))
        if parsed is not None:
            line, col = _line_col(text, m.start())
            out.append((m.end(), line, col, *parsed))
    return out


def parse_suppressions(text: str | None, kind: str = "urdf") -> list[Suppression]:
    """Every suppression comment of a file's text (the expanded document for xacro).

    Args:
        text: the XML (or DH table) text; None gives no suppressions.
        kind: ``"urdf"``, ``"xacro"`` or ``"dh"``.
    """
    if not text or MARKER not in text:
        return []
    if kind == "dh":
        return _dh_suppressions(text)
    found = _scan(text, _XML_COMMENT_RE)
    sups = [Suppression(line, col, codes, True) for _, line, col, file_level, codes in found if file_level]
    if any(not file_level for *_, file_level, _codes in found):
        sups.extend(_element_suppressions(text))
    return sorted(sups, key=lambda s: (s.line, s.column))


def _dh_suppressions(text: str) -> list[Suppression]:
    sups = []
    lines = text.splitlines()
    for _, line, col, file_level, codes in _scan(text, _HASH_COMMENT_RE):
        target = next((i + 1 for i in range(line, len(lines))
                       if lines[i].strip() and not lines[i].lstrip().startswith("#")), 0)
        own = lines[line - 1][: col - 1].strip() if line <= len(lines) else ""
        start = 0 if file_level else line if own else target  # a trailing comment: its own line
        sups.append(Suppression(line, col, codes, file_level, "", start, start))
    return sups


def _element_suppressions(text: str) -> list[Suppression]:
    from lxml import etree

    from ..errors import ParseError
    from ..io.xml import element_path, parse_xml

    try:
        doc = parse_xml(text)
    except ParseError:
        return []  # the reader reports the XML problem; file-level comments were found by the scan
    root = doc.root
    lines = text.splitlines()
    sups = []
    top = [n for n in root.itersiblings(preceding=True) if n.tag is etree.Comment]
    for comment in [*reversed(top), *root.iter(etree.Comment)]:
        parsed = _parse_directive(comment.text or "")
        if parsed is None or parsed[0]:
            continue
        line = comment.sourceline or 0
        col = max((lines[line - 1].find("<!--") + 1) if 0 < line <= len(lines) else 1, 1)
        target = _next_element(comment)
        if target is None:  # nothing follows: it covers nothing and is reported as unused
            sups.append(Suppression(line, col, parsed[1], False, "", 0, -1))
        elif target is root:  # before the root: the whole document
            sups.append(Suppression(line, col, parsed[1], False, whole_document=True))
        else:
            end = max(doc.position(e)[0] for e in target.iter() if isinstance(e.tag, str))
            sups.append(Suppression(line, col, parsed[1], False, element_path(target),
                                    doc.position(target)[0], end))
    return sups


def _next_element(comment: Any) -> Any:
    """The element a comment stands right before (skipping other comments), or None."""
    from lxml import etree

    node = comment.getnext()
    while node is not None and not isinstance(node.tag, str):
        if node.tag is not etree.Comment:  # a processing instruction or entity: stop
            return None
        node = node.getnext()
    return node


def apply_suppressions(diagnostics: Iterable[Diagnostic], suppressions: list[Suppression]
                       ) -> list[Diagnostic]:
    """The diagnostics no suppression covers; marks the suppressions that covered something."""
    kept = []
    for diag in diagnostics:
        hit = False
        for sup in suppressions:
            if sup.covers(diag):
                sup.used = hit = True
        if not hit:
            kept.append(diag)
    return kept
