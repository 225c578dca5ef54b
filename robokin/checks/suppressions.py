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
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

from .diagnostic import Diagnostic

__all__ = ["Suppression", "parse_suppressions", "apply_suppressions", "covers_code"]

MARKER = "robokin:"
# Applied to a stripped comment: no lazy group before a trailing ``\s*$`` (that backtracks
# quadratically over a long run of spaces in untrusted text).
_DIRECTIVE_RE = re.compile(r"robokin:\s*(disable-file|disable)\b\s*(?:=(.*))?\Z", re.S)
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
    m = _DIRECTIVE_RE.match(comment.strip())
    if m is None:
        return None
    codes = tuple(c.strip() for c in (m.group(2) or "").split(",") if c.strip())
    return m.group(1) == "disable-file", codes


def _line_col(text: str, offset: int) -> tuple[int, int]:
    line = text.count("\n", 0, offset) + 1
    return line, offset - (text.rfind("\n", 0, offset) + 1) + 1


def _xml_comments(text: str) -> Iterator[tuple[int, int, str]]:
    """(start, end, body) of every ``<!-- ... -->``, by a linear scan (a lazy regex over an
    unterminated comment is quadratic in the text)."""
    pos = 0
    while (start := text.find("<!--", pos)) >= 0:
        end = text.find("-->", start + 4)
        if end < 0:
            return  # every later "<!--" is inside this unterminated one
        yield start, end + 3, text[start + 4:end]
        pos = end + 3


def _hash_comments(text: str) -> Iterator[tuple[int, int, str]]:
    for m in _HASH_COMMENT_RE.finditer(text):
        yield m.start(), m.end(), m.group(1)


def _scan(text: str, comments: Iterator[tuple[int, int, str]]
          ) -> list[tuple[int, int, int, bool, tuple[str, ...]]]:
    """(offset, line, column, file_level, codes) of every directive comment, by a text scan.

    Lines are counted incrementally, so many directives in a large file stay linear."""
    out = []
    line, counted = 1, 0
    for start, end, body in comments:
        if MARKER not in body:
            continue
        parsed = _parse_directive(body)
        if parsed is not None:
            line += text.count("\n", counted, start)
            counted = start
            col = start - (text.rfind("\n", 0, start) + 1) + 1
            out.append((end, line, col, *parsed))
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
    found = _scan(text, _xml_comments(text))
    sups = [Suppression(line, col, codes, True) for _, line, col, file_level, codes in found if file_level]
    if any(not file_level for *_, file_level, _codes in found):
        sups.extend(_element_suppressions(text))
    return sorted(sups, key=lambda s: (s.line, s.column))


def _dh_suppressions(text: str) -> list[Suppression]:
    sups = []
    lines = text.splitlines()
    for _, line, col, file_level, codes in _scan(text, _hash_comments(text)):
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
    # keyed by id(); the values hold the lxml proxies too, so that no id is reused meanwhile
    following: dict[int, tuple[Any, Any]] = {}  # comment -> the element it stands before
    ends: dict[int, tuple[Any, str, int, int]] = {}  # element -> (path, first line, last line)
    for comment in [*reversed(top), *root.iter(etree.Comment)]:
        if MARKER not in (comment.text or ""):
            continue
        parsed = _parse_directive(comment.text or "")
        if parsed is None or parsed[0]:
            continue
        line = comment.sourceline or 0
        col = max((lines[line - 1].find("<!--") + 1) if 0 < line <= len(lines) else 1, 1)
        target = _next_element(comment, following)
        if target is None:  # nothing follows: it covers nothing and is reported as unused
            sups.append(Suppression(line, col, parsed[1], False, "", 0, -1))
        elif target is root:  # before the root: the whole document
            sups.append(Suppression(line, col, parsed[1], False, whole_document=True))
        else:
            if id(target) not in ends:
                end = max(doc.position(e)[0] for e in target.iter() if isinstance(e.tag, str))
                ends[id(target)] = (target, element_path(target), doc.position(target)[0], end)
            _, path, first, end = ends[id(target)]
            sups.append(Suppression(line, col, parsed[1], False, path, first, end))
    return sups


def _next_element(comment: Any, following: dict[int, tuple[Any, Any]] | None = None) -> Any:
    """The element a comment stands right before (skipping other comments), or None.

    ``following`` remembers the answer for every comment of the run walked through, so that a
    run of many comments is walked once, not once per comment."""
    from lxml import etree

    if following is not None and id(comment) in following:
        return following[id(comment)][1]
    walked = [comment]
    node = comment.getnext()
    while node is not None and not isinstance(node.tag, str):
        if node.tag is not etree.Comment:  # a processing instruction or entity: stop
            node = None
            break
        walked.append(node)
        node = node.getnext()
    if following is not None:
        for c in walked:
            following[id(c)] = (c, node)
    return node


def apply_suppressions(diagnostics: Iterable[Diagnostic], suppressions: list[Suppression]
                       ) -> list[Diagnostic]:
    """The diagnostics no suppression covers; marks the suppressions that covered something.

    :meth:`Suppression.covers` decides; an index by place (file, element path, line) and by
    selector only narrows which suppressions are asked, so that a file with many suppressions
    and many findings stays linear rather than their product.
    """
    index = _Index(suppressions)
    kept = []
    for diag in diagnostics:
        hit = False
        for sup in index.candidates(diag):
            if sup.covers(diag):
                sup.used = hit = True
        if not hit:
            kept.append(diag)
    return kept


#: A line range up to this long is indexed line by line; longer ones are asked every time.
_NARROW = 64


class _Index:
    """Suppressions by (place, selector key); see :func:`apply_suppressions`."""

    def __init__(self, suppressions: list[Suppression]) -> None:
        self._by: dict[tuple[str, str], list[Suppression]] = {}
        for sup in suppressions:
            keys = _selector_keys(sup.codes)
            for place in self._places(sup):
                for key in keys:
                    self._by.setdefault((place, key), []).append(sup)

    @staticmethod
    def _places(sup: Suppression) -> list[str]:
        if sup.file_level or sup.whole_document:
            return ["*"]
        # an element suppression is judged by path for findings with a path, by line otherwise
        places, prefix = (["p:" + sup.element], "e") if sup.element else ([], "l")
        if sup.end_line - sup.start_line <= _NARROW:
            places += [f"{prefix}:{n}" for n in range(max(sup.start_line, 1), sup.end_line + 1)]
        else:
            places.append(f"{prefix}:wide")
        return places

    def candidates(self, diag: Diagnostic) -> list[Suppression]:
        places = ["*", f"l:{diag.line}", "l:wide"]
        if diag.element:
            parts = diag.element.split("/")
            places += ["p:" + "/".join(parts[:i]) for i in range(1, len(parts) + 1)]
        else:
            places += [f"e:{diag.line}", "e:wide"]
        code = diag.code.upper()
        keys = ["*", "U:ALL", "N:" + diag.name.lower(), *("U:" + code[:k] for k in range(1, len(code) + 1))]
        seen: dict[int, Suppression] = {}
        for place in places:
            for key in keys:
                for sup in self._by.get((place, key), ()):
                    seen.setdefault(id(sup), sup)
        return list(seen.values())


def _selector_keys(codes: tuple[str, ...]) -> list[str]:
    """The index keys of a suppression's selectors ("*" for every rule); see covers_code."""
    if not codes:
        return ["*"]
    keys = []
    for c in codes:
        s = c.strip()
        keys += ["U:" + s.upper(), "N:" + s.lower()]
    return keys
