"""YAML from files others wrote: one pass, no aliases, no duplicate keys, bounded depth and size.

``yaml.safe_load`` runs no code, but it expands aliases (a 400-byte "billion laughs" file becomes
gigabytes), keeps the last of two equal keys without a word (a second ``goals:`` drops the first
list), and parses with the pure-Python loader unless told otherwise. :func:`load_yaml` builds the
document straight from the parser's events (libyaml's ``CParser`` where it is installed), so the
file is parsed once, and refuses, with the line:

- an alias (``*name``; an anchor alone is harmless) and a merge key (``<<``), which needs one;
- a duplicate key in a mapping, and a key that is not a plain value (a list or a mapping);
- a tag other than the plain ones (``!!str``, ``!!int``, ``!!float``, ``!!bool``, ``!!null``,
  ``!!seq``, ``!!map``): no ``!!python/...``, ``!!binary``, ``!!set``, ``!!omap``;
- nesting deeper than ``max_depth`` and more than ``max_nodes`` values;
- a number that cannot be made (``int`` refuses more than 4,300 digits) and a second document.

Scalars are resolved and constructed by PyYAML's own resolver and SafeConstructor (YAML 1.1, as
``safe_load``), so a document that passes reads exactly as ``yaml.safe_load`` reads it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..errors import ParseError

__all__ = ["YamlDocument", "load_yaml", "MAX_DEPTH", "MAX_NODES"]

#: nesting cap (a goal file needs 5 levels, a DH table 4)
MAX_DEPTH = 32
#: values (scalars, lists and mappings) in one document
MAX_NODES = 500_000
#: paths up to this length get their line recorded in YamlDocument.lines
_LINE_DEPTH = 3

_PLAIN_SCALAR_TAGS = frozenset(f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool", "null",
                                                                 "timestamp"))
_SEQ, _MAP = "tag:yaml.org,2002:seq", "tag:yaml.org,2002:map"
_MERGE = "tag:yaml.org,2002:merge"


@dataclass(frozen=True)
class YamlDocument:
    """A parsed document and where its values start.

    Attributes:
        data: the value (dicts, lists, str, int, float, bool, None; dates for date-like plain text).
        lines: path -> 1-based line for every value up to three levels down: ``()`` is the document,
            ``("joints",)`` the key ``joints`` of the top mapping, ``("joints", 2)`` the third item
            of its list, ``("joints", 2, "alpha")`` that item's key ``alpha``.
    """

    data: Any
    lines: dict[tuple, int] = field(default_factory=dict)

    def line(self, *path: Any) -> int | None:
        """The line of ``path`` (see ``lines``), or None where it was not recorded."""
        return self.lines.get(tuple(path))


class _Level:
    """One open list or mapping: the container, its path, and for a mapping the pending key."""

    __slots__ = ("value", "is_map", "path", "key", "has_key", "key_lines", "index")

    def __init__(self, value: Any, is_map: bool, path: tuple | None) -> None:
        self.value, self.is_map, self.path = value, is_map, path
        self.key: Any = None
        self.has_key = False
        self.key_lines: dict[Any, int] = {}
        self.index = 0


def _loader_class() -> Any:
    import yaml

    return getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(text: str, path: str | None = None, *, what: str = "file", max_depth: int = MAX_DEPTH,
              max_nodes: int = MAX_NODES) -> YamlDocument:
    """Parse one YAML document from ``text`` (see the module docstring for what is refused).

    Args:
        text: the document.
        path: the file, for messages.
        what: what the file is, for messages ("goal file", "DH table").
        max_depth: nesting cap (lists and mappings).
        max_nodes: cap on the number of values.

    Raises:
        ParseError: naming the file and line; ``kind`` is ``"malformed"`` (not YAML), ``"depth"``,
            ``"elements"`` (the value cap) or None (a refused construct).
    """
    import yaml
    from yaml import events as E

    loader = _loader_class()(text)
    resolve, constructors = loader.resolve, loader.yaml_constructors
    stack: list[_Level] = []
    lines: dict[tuple, int] = {}
    root: Any = None
    documents = nodes = 0
    seen: dict[tuple, Any] = {}

    def fail(reason: str, mark: Any, kind: str | None = None) -> ParseError:
        return ParseError(reason, path, mark.line + 1 if mark is not None else None,
                          mark.column + 1 if mark is not None else None, kind=kind)

    try:
        while True:
            try:
                ev = loader.get_event()
            except yaml.YAMLError as exc:
                mark = getattr(exc, "problem_mark", None)
                reason = " ".join(str(getattr(exc, "problem", None) or exc).split())
                raise fail(f"not valid YAML: {reason}", mark, "malformed") from None
            kind = type(ev)
            if kind is E.ScalarEvent:
                memo = (ev.tag, ev.value, ev.implicit)
                value = seen.get(memo, seen)  # scalars repeat: resolve and construct each text once
                if value is seen:
                    value = _scalar(ev, resolve, constructors, loader, fail, what)
                    if len(seen) < 4096:
                        seen[memo] = value
            elif kind is E.SequenceStartEvent or kind is E.MappingStartEvent:
                is_map = kind is E.MappingStartEvent
                if ev.tag not in (None, "!", _MAP if is_map else _SEQ):
                    raise fail(f"the YAML tag {ev.tag!r} is not allowed in a {what}", ev.start_mark)
                if len(stack) >= max_depth:
                    raise fail(f"the {what} is nested deeper than {max_depth} levels", ev.start_mark, "depth")
                value = {} if is_map else []
            elif kind is E.SequenceEndEvent or kind is E.MappingEndEvent:
                value = stack.pop().value
            elif kind is E.AliasEvent:
                raise fail(f"YAML aliases (*{ev.anchor}) are not allowed in a {what}; write the value out",
                           ev.start_mark)
            elif kind is E.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise fail(f"the {what} holds more than one YAML document", ev.start_mark)
                continue
            elif kind is E.StreamEndEvent:
                break
            else:  # StreamStart, DocumentEnd
                continue
            if kind is not E.SequenceEndEvent and kind is not E.MappingEndEvent:
                nodes += 1
                if nodes > max_nodes:
                    raise fail(f"the {what} holds more than {max_nodes:,} values", ev.start_mark, "elements")
                where = _place(stack, value, ev.start_mark, fail, lines)
                if kind is not E.ScalarEvent:
                    stack.append(_Level(value, kind is E.MappingStartEvent, where))
                    continue
            if not stack:
                root = value
                continue
            _store(stack[-1], value)
    finally:
        loader.dispose()
    return YamlDocument(root, lines)


def _scalar(ev: Any, resolve: Any, constructors: Any, loader: Any, fail: Any, what: str) -> Any:
    """The value of a scalar event, by PyYAML's resolver and SafeConstructor; plain tags only."""
    import yaml
    from yaml.nodes import ScalarNode

    tag = ev.tag
    if tag is None or tag == "!":
        tag = resolve(ScalarNode, ev.value, ev.implicit)
    elif tag not in _PLAIN_SCALAR_TAGS:
        raise fail(f"the YAML tag {tag!r} is not allowed in a {what}", ev.start_mark)
    if tag == _MERGE:
        raise fail(f"merge keys (<<) are not allowed in a {what}; write the keys out", ev.start_mark)
    try:
        return constructors[tag](loader, ScalarNode(tag, ev.value, ev.start_mark, ev.end_mark, ev.style))
    except (ValueError, TypeError, OverflowError, yaml.YAMLError) as exc:
        shown = ev.value if len(ev.value) <= 40 else ev.value[:40] + "..."
        why = "too many digits" if "digits" in str(exc) else "it cannot be read as its type"
        raise fail(f"the value {shown!r} cannot be used: {why}", ev.start_mark) from None


def _place(stack: list[_Level], value: Any, mark: Any, fail: Any, lines: dict[tuple, int]) -> tuple | None:
    """Check a new value against its parent (a key: plain, not a duplicate) and record its line;
    the value's path (None below the recorded depth)."""
    if not stack:
        lines[()] = mark.line + 1
        return ()
    top = stack[-1]
    if top.is_map and not top.has_key:  # the value is a key
        if isinstance(value, (dict, list)):
            raise fail("a mapping key must be a plain value, not a list or a mapping", mark)
        try:
            first = top.key_lines.get(value)
        except TypeError:  # an unhashable date-like value cannot happen; be safe
            raise fail("a mapping key must be a plain value", mark) from None
        if first is not None:
            raise fail(f"duplicate key {_shown(value)} (first at line {first})", mark)
        top.key_lines[value] = mark.line + 1
        if top.path is not None and len(top.path) < _LINE_DEPTH:
            lines[(*top.path, value)] = mark.line + 1
        return None
    if top.path is None:
        return None
    if top.is_map:
        where = (*top.path, top.key)
    else:
        where = (*top.path, top.index)
        if len(where) <= _LINE_DEPTH:
            lines[where] = mark.line + 1
    return where if len(where) <= _LINE_DEPTH else None


def _store(top: _Level, value: Any) -> None:
    if not top.is_map:
        top.value.append(value)
        top.index += 1
    elif top.has_key:
        top.value[top.key] = value
        top.has_key = False
    else:
        top.key = value
        top.has_key = True


def _shown(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:40] + "..."
