"""Turn a rule's :class:`FixProposal` into a :class:`Fix` of text edits.

For a URDF the changes are placed in the checked file's text, at the elements' spans. For a
xacro file the model is the expansion: each change is placed in the xacro source the element
came from (the expansion records file, line and column of every element), and only where that
is safe: the source file lies within the checked paths, the element there is the same element,
and the attribute there is a literal equal to its expanded value (no ``${...}``, no ``$(...)``).
Anything else makes the whole fix one to make by hand: no edits, and the message says where
(``file:line``) and what to write.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ...model import SourceSpan
from .locate import LineIndex, StartTag, escape_attr, newline_of, start_tag_at
from .model import Edit, Fix, FixProposal, InsertChild, Position, SetAttr, TextEdit

__all__ = ["FixContext", "resolve", "SourceTexts", "read_text"]


def read_text(path: str) -> tuple[bytes, str] | None:
    """(bytes, text) of a UTF-8 file (a BOM kept in the bytes, left out of the text), or None."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
        text = raw.decode("utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    return raw, text[1:] if text[:1] == "\ufeff" else text


@dataclass
class SourceTexts:
    """The texts edits were computed against, one per file (real path -> text), for a whole run:
    a file whose text on disk differs when the fixes are applied is not written."""

    texts: dict[str, str] = field(default_factory=dict)
    _index: dict[str, LineIndex] = field(default_factory=dict)

    def remember(self, path: str, text: str) -> LineIndex:
        real = os.path.realpath(path)
        self.texts.setdefault(real, text)
        if real not in self._index:
            self._index[real] = LineIndex(self.texts[real])
        return self._index[real]

    def load(self, path: str) -> LineIndex | None:
        real = os.path.realpath(path)
        if real not in self._index:
            got = read_text(real)
            if got is None:
                return None
            self.remember(real, got[1])
        return self._index[real]

    def text_of(self, path: str) -> str | None:
        return self.texts.get(os.path.realpath(path))


@dataclass
class FixContext:
    """What resolving needs besides the proposal.

    Attributes:
        roots: real paths of the checked files and folders (xacro sources outside are not edited).
        sources: the texts of the run (shared by every file).
        name: path -> the path as reported (as the findings name it).
    """

    roots: tuple[str, ...] = ()
    sources: SourceTexts = field(default_factory=SourceTexts)
    name: Callable[[str], str] = lambda p: p

    def inside(self, path: str) -> bool:
        real = os.path.realpath(path)
        return any(real == r or real.startswith(r.rstrip(os.sep) + os.sep) for r in self.roots)


class _Manual(Exception):
    """A change that cannot be placed: its message says where and what to write by hand."""


def resolve(proposal: FixProposal | None, ctx: Any, fctx: FixContext) -> Fix | None:
    """The fix of ``proposal`` for the checked file of ``ctx`` (a CheckContext), or None."""
    if proposal is None or not proposal.changes or ctx.text is None:
        return None
    target: _Target
    if ctx.kind == "xacro":
        target = _XacroTarget(ctx, fctx)
    else:
        if ctx.kind != "urdf":
            return None
        target = _FileTarget(ctx.path, fctx.sources.remember(ctx.path, ctx.text))
    edits: list[Edit] = []
    by_hand: list[str] = []
    for change in proposal.changes:
        try:
            edits.extend(target.place(change))
        except _Manual as exc:
            by_hand.append(str(exc))
    if by_hand:
        return Fix(proposal.safe, f"{proposal.message}; fix by hand: {'; '.join(dict.fromkeys(by_hand))}")
    return Fix(proposal.safe, proposal.message, _merge_insertions(edits))


def _merge_insertions(edits: list[Edit]) -> tuple[Edit, ...]:
    """The edits in order, insertions at one place joined into one (in the order proposed)."""
    out: list[Edit] = []
    for e in sorted(edits, key=lambda e: e.offsets):  # stable: proposal order within a place
        last = out[-1] if out else None
        if last is not None and last.path == e.path and last.offsets == e.offsets and e.offsets[0] == e.offsets[1]:
            out[-1] = Edit(e.path, e.start, e.end, last.text + e.text, e.offsets)
        else:
            out.append(e)
    return tuple(out)


# --- one file ----------------------------------------------------------------------------------

class _Target:
    def place(self, change: Any) -> list[Edit]:  # pragma: no cover - abstract
        raise NotImplementedError


class _FileTarget(_Target):
    """Edits in one file whose text is known, at (line, column) spans of that text."""

    def __init__(self, path: str, index: LineIndex) -> None:
        self.path, self.index = path, index

    def tag(self, line: int, column: int) -> StartTag | None:
        off = self.index.offset(line, column)
        return start_tag_at(self.index.text, off) if off is not None else None

    def edit(self, start: int, end: int, text: str) -> Edit:
        return Edit(self.path, Position(*self.index.position(start)), Position(*self.index.position(end)),
                    text, (start, end))

    def place(self, change: Any) -> list[Edit]:
        if isinstance(change, TextEdit):
            return [self.edit(change.start, change.end, change.text)]
        tag = self.tag(change.span.line, change.span.column)
        if tag is None:
            raise _Manual(f"at {self.path}:{change.span.line}: {_describe(change)} (its start tag was not found)")
        return [self.at_tag(tag, change)]

    def at_tag(self, tag: StartTag, change: Any) -> Edit:
        if isinstance(change, SetAttr):
            found = tag.attrs.get(change.attr)
            if found is not None:
                return self.edit(found.value_start, found.value_end, escape_attr(change.value))
            return self.edit(tag.after_last, tag.after_last, f' {change.attr}="{escape_attr(change.value)}"')
        return self._insert_child(tag, change)

    def _insert_child(self, tag: StartTag, change: InsertChild) -> Edit:
        text, index = self.index.text, self.index
        nl = newline_of(text)
        own = index.indent(tag.start)
        if tag.self_closing:
            inner = own + _unit(own)
            body = nl.join(inner + line for line in change.lines)
            start = tag.after_last
            return self.edit(start, tag.end, f">{nl}{body}{nl}{own}</{tag.name}>")
        following = text[tag.end:tag.end + 2]
        if following.startswith(("\n", "\r")):
            child = _child_indent(text, tag.end) or own + _unit(own)
            body = nl.join(child + line for line in change.lines)
            return self.edit(tag.end, tag.end, nl + body)
        return self.edit(tag.end, tag.end, "".join(change.lines))


def _unit(indent: str) -> str:
    return "\t" if indent.startswith("\t") else "  "


def _child_indent(text: str, after: int) -> str | None:
    """The indentation of the first non-blank line after ``after`` when it opens an element."""
    i = after
    n = len(text)
    while i < n and text[i] in "\r\n":
        i += 1
    j = i
    while j < n and text[j] in " \t":
        j += 1
    if j < n and text[j] == "<" and text[j + 1:j + 2] != "/":
        return text[i:j]
    return None


def _describe(change: Any) -> str:
    if isinstance(change, SetAttr):
        return f'write {change.attr}="{change.value}"' + (f" in <{_tag_of(change.span)}>" if change.span else "")
    if isinstance(change, InsertChild):
        return f"add {' '.join(change.lines)}"
    return f"replace with {change.text!r}"


def _tag_of(span: SourceSpan) -> str:
    last = (span.element or "").rsplit("/", 1)[-1]
    return last.split("[", 1)[0] or "element"


# --- xacro -------------------------------------------------------------------------------------

class _XacroTarget(_Target):
    """Edits in the xacro sources that the expansion's elements came from."""

    def __init__(self, ctx: Any, fctx: FixContext) -> None:
        self.ctx, self.fctx = ctx, fctx
        self.expansion = _FileTarget(ctx.path, LineIndex(ctx.text))
        meta = getattr(ctx.robot, "metadata", None) or {}
        self.positions: Mapping[tuple[int, int], tuple[str, int, int]] = meta.get("source_positions") or {}

    def place(self, change: Any) -> list[Edit]:
        if isinstance(change, TextEdit):
            raise _Manual(f"in {self.ctx.path}: replace {change.text!r} (a xacro file is edited only at elements)")
        span = change.span
        origin = self.positions.get((span.line, span.column))
        if origin is None:
            raise _Manual(f"{_describe(change)} (at {span.line}:{span.column} of the xacro expansion; "
                          "its source is not known)")
        file, line, column = origin
        shown = self.fctx.name(file)
        if not self.fctx.inside(file):
            raise _Manual(f"at {shown}:{line}: {_describe(change)} ({shown} is outside the checked paths)")
        index = self.fctx.sources.load(file)
        source = _FileTarget(shown, index) if index is not None else None
        tag = source.tag(line, column) if source is not None else None
        expanded = self.expansion.tag(span.line, span.column)
        if tag is None or expanded is None or tag.name != expanded.name:
            raise _Manual(f"at {shown}:{line}: {_describe(change)}")
        if isinstance(change, SetAttr):
            src, exp = tag.attrs.get(change.attr), expanded.attrs.get(change.attr)
            if (src is None) != (exp is None) or (src is not None and not _literal_equal(src.value, exp.value)):
                written = f" (there it is {src.value!r})" if src is not None else ""
                raise _Manual(f"at {shown}:{line}: {_describe(change)}{written}")
        return [source.at_tag(tag, change)]


def _literal_equal(source: str, expanded: str) -> bool:
    """True when a source attribute is a literal that expands to ``expanded``."""
    if "$" in source:
        return False
    if source.split() == expanded.split():
        return True
    try:
        a, b = [float(x) for x in source.split()], [float(x) for x in expanded.split()]
    except ValueError:
        return False
    return a == b

