"""Where things are in a document's text: line starts, start tags and their attribute values.

The model knows where each start tag begins (its ``<``); a fix needs the exact characters of an
attribute's value, the end of the tag, the indentation of its line. These are read here from the
text by a linear scan of the one start tag (quoted values skipped whole), never by a regular
expression over the document.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

__all__ = ["LineIndex", "Attr", "StartTag", "start_tag_at", "newline_of", "escape_attr", "declaration_version_at"]

_SPACE = " \t\r\n"


class LineIndex:
    """Offsets <-> 1-based (line, column) of one text; lines end at ``\\n`` (as the reader counts)."""

    def __init__(self, text: str) -> None:
        self.text = text
        starts = [0]
        find = text.find
        pos = find("\n")
        while pos >= 0:
            starts.append(pos + 1)
            pos = find("\n", pos + 1)
        self.starts = starts

    def offset(self, line: int, column: int) -> int | None:
        """The offset of (line, column), or None when it lies outside the text."""
        if line < 1 or line > len(self.starts) or column < 1:
            return None
        off = self.starts[line - 1] + column - 1
        end = self.starts[line] if line < len(self.starts) else len(self.text) + 1
        return off if off < end else None

    def position(self, offset: int) -> tuple[int, int]:
        i = bisect.bisect_right(self.starts, offset) - 1
        return i + 1, offset - self.starts[i] + 1

    def indent(self, offset: int) -> str:
        """The blanks that begin the line holding ``offset`` (up to its first other character)."""
        i = self.starts[bisect.bisect_right(self.starts, offset) - 1]
        j = i
        while j < len(self.text) and self.text[j] in " \t":
            j += 1
        return self.text[i:j]


@dataclass(frozen=True)
class Attr:
    """One attribute of a start tag: offsets of its name and of its value (inside the quotes)."""

    name: str
    name_start: int
    value_start: int
    value_end: int
    value: str


@dataclass
class StartTag:
    """A start tag: ``<name a="v" ...>`` from ``start`` (the ``<``) to ``end`` (just past ``>``).

    Attributes:
        close: offset of the ``>`` or of the ``/`` of ``/>``.
        after_last: offset just past the last attribute (or the name): where one is appended.
        self_closing: ``<x/>``.
    """

    name: str
    start: int
    end: int
    close: int
    after_last: int
    self_closing: bool
    attrs: dict[str, Attr] = field(default_factory=dict)


def start_tag_at(text: str, offset: int) -> StartTag | None:
    """The start tag whose ``<`` is at ``offset``, or None when there is none there."""
    n = len(text)
    if offset < 0 or offset >= n or text[offset] != "<" or text[offset + 1:offset + 2] in ("", "/", "!", "?"):
        return None
    i = offset + 1
    while i < n and text[i] not in _SPACE and text[i] not in "/>":
        i += 1
    name = text[offset + 1:i]
    tag = StartTag(name=name, start=offset, end=-1, close=-1, after_last=i, self_closing=False)
    while i < n:
        while i < n and text[i] in _SPACE:
            i += 1
        if i >= n:
            return None
        c = text[i]
        if c == ">":
            tag.close, tag.end = i, i + 1
            return tag
        if c == "/":
            if text[i + 1:i + 2] != ">":
                return None
            tag.close, tag.end, tag.self_closing = i, i + 2, True
            return tag
        j = i
        while j < n and text[j] not in _SPACE and text[j] not in "=/>":
            j += 1
        attr = text[i:j]
        while j < n and text[j] in _SPACE:
            j += 1
        if not attr or j >= n or text[j] != "=":
            return None
        j += 1
        while j < n and text[j] in _SPACE:
            j += 1
        if j >= n or text[j] not in "\"'":
            return None
        close = text.find(text[j], j + 1)
        if close < 0:
            return None
        tag.attrs[attr] = Attr(attr, i, j + 1, close, text[j + 1:close])
        i = tag.after_last = close + 1
    return None


def newline_of(text: str) -> str:
    """The file's line ending: ``\\r\\n`` when its first line ends so, else ``\\n``."""
    at = text.find("\n")
    return "\r\n" if at > 0 and text[at - 1] == "\r" else "\n"


def escape_attr(value: str) -> str:
    """``value`` as the text of a double-quoted attribute."""
    return value.replace("&", "&amp;").replace("<", "&lt;").replace('"', "&quot;")


def declaration_version_at(text: str, offset: int) -> tuple[int, int] | None:
    """For the XML declaration ``<?xml ...?>`` at ``offset``: the span of its version's value, or
    an empty span just past ``<?xml`` when it has no version; None when there is no declaration."""
    if not text.startswith("<?xml", offset):
        return None
    end = text.find("?>", offset + 5)
    if end < 0:
        return None
    i = offset + 5
    while i < end:
        while i < end and text[i] in _SPACE:
            i += 1
        j = i
        while j < end and text[j] not in _SPACE and text[j] != "=":
            j += 1
        name = text[i:j]
        while j < end and text[j] in _SPACE:
            j += 1
        if not name or j >= end or text[j] != "=":
            break
        j += 1
        while j < end and text[j] in _SPACE:
            j += 1
        if j >= end or text[j] not in "\"'":
            break
        close = text.find(text[j], j + 1)
        if close < 0 or close > end:
            break
        if name == "version":
            return j + 1, close
        i = close + 1
    return offset + 5, offset + 5
