"""Inline suppressions: ``<!-- robokin: disable=CODE[,CODE...] -->`` and ``<!-- robokin: disable-file -->``.

A ``disable`` comment right before an element, or at the end of the element's own line (after
its start tag, or after the element, with nothing else after it on the line), covers that element
and its children: a finding is covered when its element path is the element's path or starts
with it and ``/``; a finding without an element path, when its line lies within the element's
lines (so a sibling on the same line, as in a URDF written on one line, is not covered).
``disable-file`` anywhere covers the whole file. Codes may be codes, groups (code prefixes such
as ``IN``) or rule names; without ``=CODES`` every rule is meant. In a DH table (YAML, TOML, CSV)
the same words go in a ``#`` comment; ``disable`` then covers the next line (a trailing comment:
its own line).

The comments are untrusted text: selectors are deduplicated and at most :data:`MAX_SELECTORS`
of a comment are read, at most :data:`MAX_SUPPRESSIONS` comments of a file; the rest are
ignored and reported (``RK04 suppression-limit``). Matching is linear
(:mod:`._suppression_match`).

Suppressions that cover nothing, and codes that name no rule, are reported by the engine
(``RK01 unused-suppression``, ``RK02 suppression-unknown-code``).
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from ._suppression_match import SelectorIndex, apply_suppressions
from .diagnostic import Diagnostic

__all__ = ["Suppression", "SuppressionScan", "parse_suppressions", "scan_suppressions", "apply_suppressions",
           "covers_code", "SelectorIndex", "MAX_SELECTORS", "MAX_SUPPRESSIONS"]

MARKER = "robokin:"
#: distinct selectors read from one comment (there are about 60 rules)
MAX_SELECTORS = 100
#: suppression comments read from one file
MAX_SUPPRESSIONS = 10_000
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
        dropped: distinct selectors past :data:`MAX_SELECTORS` that were not read.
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
    dropped: int = field(default=0, compare=False)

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


def _parse_directive(comment: str) -> tuple[bool, tuple[str, ...], int] | None:
    """(disable-file, the distinct selectors read, how many more there were), or None."""
    m = _DIRECTIVE_RE.match(comment.strip())
    if m is None:
        return None
    codes = tuple(dict.fromkeys(c.strip() for c in (m.group(2) or "").split(",") if c.strip()))
    return m.group(1) == "disable-file", codes[:MAX_SELECTORS], max(len(codes) - MAX_SELECTORS, 0)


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
          ) -> list[tuple[int, int, int, bool, tuple[str, ...], int]]:
    """(offset, line, column, file_level, codes, dropped) of every directive comment, by a text
    scan.

    Lines are counted incrementally, so many directives in a large file stay linear."""
    out: list[tuple[int, int, int, bool, tuple[str, ...], int]] = []
    line, counted = 1, 0
    for start, end, body in comments:
        if MARKER not in body:
            continue
        if len(out) > MAX_SUPPRESSIONS:  # past the cap: only counted (as a directive without codes)
            if _DIRECTIVE_RE.match(body.strip()):
                out.append((end, 0, 0, False, (), 0))
            continue
        parsed = _parse_directive(body)
        if parsed is not None:
            line += text.count("\n", counted, start)
            counted = start
            col = start - (text.rfind("\n", 0, start) + 1) + 1
            out.append((end, line, col, *parsed))
    return out


@dataclass
class SuppressionScan:
    """The suppressions of a file, and how many comments past :data:`MAX_SUPPRESSIONS` were
    ignored."""

    suppressions: list[Suppression]
    ignored: int = 0


def parse_suppressions(text: str | None, kind: str = "urdf") -> list[Suppression]:
    """Every suppression comment of a file's text (the expanded document for xacro), the first
    :data:`MAX_SUPPRESSIONS` of them; see :func:`scan_suppressions`."""
    return scan_suppressions(text, kind).suppressions


def scan_suppressions(text: str | None, kind: str = "urdf") -> SuppressionScan:
    """The suppression comments of a file's text, in the order they are written.

    Args:
        text: the XML (or DH table) text; None gives no suppressions.
        kind: ``"urdf"``, ``"xacro"`` or ``"dh"``.
    """
    if not text or MARKER not in text:
        return SuppressionScan([])
    if kind == "dh":
        found = _scan(text, _hash_comments(text))
        return SuppressionScan(_dh_suppressions(text, found[:MAX_SUPPRESSIONS]),
                               max(len(found) - MAX_SUPPRESSIONS, 0))
    found = _scan(text, _xml_comments(text))
    sups = [Suppression(line, col, codes, True, dropped=dropped)
            for _, line, col, file_level, codes, dropped in found if file_level]
    if any(not f[3] for f in found):
        sups.extend(_element_suppressions(text, MAX_SUPPRESSIONS))
    sups.sort(key=lambda s: (s.line, s.column))
    return SuppressionScan(sups[:MAX_SUPPRESSIONS], max(len(found) - MAX_SUPPRESSIONS, 0))


def _dh_suppressions(text: str, found: list[tuple[int, int, int, bool, tuple[str, ...], int]]
                     ) -> list[Suppression]:
    lines = text.splitlines()
    # the next line that is neither blank nor a comment, for every line (0: none), from the end
    following = [0] * (len(lines) + 1)
    for i in range(len(lines) - 1, -1, -1):
        code = lines[i].strip() and not lines[i].lstrip().startswith("#")
        following[i] = i + 1 if code else following[i + 1]
    sups = []
    for _, line, col, file_level, codes, dropped in found:
        target = following[line] if line < len(lines) else 0
        own = lines[line - 1][: col - 1].strip() if line <= len(lines) else ""
        start = 0 if file_level else line if own else target  # a trailing comment: its own line
        sups.append(Suppression(line, col, codes, file_level, "", start, start, dropped=dropped))
    return sups


def _element_suppressions(text: str, limit: int) -> list[Suppression]:
    """The ``disable`` comments of the tree (at most ``limit``), each with the element it covers."""
    from lxml import etree

    from ..errors import ParseError
    from ..io.xml import element_path, parse_xml

    try:
        doc = parse_xml(text)
    except ParseError:
        return []  # the reader reports the XML problem; file-level comments were found by the scan
    root = doc.root
    lines = text.splitlines()
    sups: list[Suppression] = []
    top = [n for n in root.itersiblings(preceding=True) if n.tag is etree.Comment]
    # keyed by id(); the values hold the lxml proxies too, so that no id is reused meanwhile
    following: dict[int, tuple[Any, Any]] = {}  # comment -> the element it stands before
    trailing: dict[int, tuple[Any, Any]] = {}  # comment -> the element whose line it ends
    ends: dict[int, tuple[Any, str, int, int]] = {}  # element -> (path, first line, last line)
    for comment in [*reversed(top), *root.iter(etree.Comment)]:
        if len(sups) >= limit:
            break
        if MARKER not in (comment.text or ""):
            continue
        parsed = _parse_directive(comment.text or "")
        if parsed is None or parsed[0]:
            continue
        _, codes, dropped = parsed
        line = comment.sourceline or 0
        col = max((lines[line - 1].find("<!--") + 1) if 0 < line <= len(lines) else 1, 1)
        target = _trailing_element(comment, trailing)
        if target is None:
            target = _next_element(comment, following)
        if target is None:  # nothing follows: it covers nothing and is reported as unused
            sups.append(Suppression(line, col, codes, False, "", 0, -1, dropped=dropped))
        elif target is root:  # before the root (or on its line): the whole document
            sups.append(Suppression(line, col, codes, False, whole_document=True, dropped=dropped))
        else:
            if id(target) not in ends:
                end = max(doc.position(e)[0] for e in target.iter() if isinstance(e.tag, str))
                ends[id(target)] = (target, element_path(target), doc.position(target)[0], end)
            _, path, first, end = ends[id(target)]
            sups.append(Suppression(line, col, codes, False, path, first, end, dropped=dropped))
    return sups


def _trailing_element(comment: Any, memo: dict[int, tuple[Any, Any]]) -> Any:
    """The element whose line ``comment`` ends, or None.

    That is the element right before it on its line (``<joint .../> <!-- ... -->``, or after
    ``</link>``), else its parent when it follows the parent's start tag on that line (``<link
    name="a"> <!-- ... -->``), provided nothing but comments and the end of a parent follows it
    on the line (``<a/><!-- ... --><b/>`` stands before ``b``). A comment on a line of its own,
    or outside the root, trails nothing. ``memo`` keeps the answers of the comments before it,
    so that a run of comments on one line is walked once.
    """
    if comment.getparent() is None or _followed_on_its_line(comment):
        return None
    prev = comment.getprevious()
    if prev is None:
        parent = comment.getparent()
        found = None if "\n" in (parent.text or "") else parent
    elif "\n" in (prev.tail or ""):
        found = None
    elif isinstance(prev.tag, str):
        found = prev
    elif id(prev) in memo:  # another comment (or PI) before it on the same line
        found = memo[id(prev)][1]
    else:
        found = _trailing_element_of_run(prev, memo)
    memo[id(comment)] = (comment, found)
    return found


def _trailing_element_of_run(node: Any, memo: dict[int, tuple[Any, Any]]) -> Any:
    """Walk back over comments and processing instructions on one line (see _trailing_element),
    stopping at one whose answer is known."""
    while True:
        prev = node.getprevious()
        if prev is None:
            parent = node.getparent()
            return None if parent is None or "\n" in (parent.text or "") else parent
        if "\n" in (prev.tail or ""):
            return None
        if isinstance(prev.tag, str):
            return prev
        if id(prev) in memo:
            return memo[id(prev)][1]
        node = prev


def _followed_on_its_line(comment: Any) -> bool:
    """Whether an element follows ``comment`` on its line (past other comments there)."""
    node = comment
    for _ in range(64):  # a longer run of comments on one line: taken as followed (before-element rule)
        if "\n" in (node.tail or ""):
            return False
        node = node.getnext()
        if node is None:
            return False
        if isinstance(node.tag, str):
            return True
    return True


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
