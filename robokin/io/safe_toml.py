"""TOML from files others wrote (DH tables, robokin.toml, pyproject.toml) with bounded nesting.

``tomllib`` is correct but not made for hostile input: its nesting is recursive (a deep ``[[[[``
raises RecursionError, not TOMLDecodeError), and a dotted key of n parts costs it n^2 time and
memory (``a.b.c...`` of 100,000 parts exhausts gigabytes). A TOML key never spans lines, so
:func:`load_toml` first counts, line by line, the dots outside strings and comments (a key's
parts, a float's point, a date's fraction) and refuses a line with more than ``max_dots``; then
it parses with tomllib, turns RecursionError into a clear error, and bounds the depth of the
result.
"""

from __future__ import annotations

import re
from typing import Any

from ..errors import ParseError

__all__ = ["load_toml", "MAX_DEPTH", "MAX_DOTS"]

#: nesting cap of the parsed document (tables and arrays)
MAX_DEPTH = 32
#: dots outside strings and comments on one line (a dotted key's parts, floats)
MAX_DOTS = 64
_SPECIAL = re.compile(r"[\"'#.\n\\]")


def _dotted_line(text: str, max_dots: int) -> int | None:
    """The 1-based line of the first line with more than ``max_dots`` dots outside strings and
    comments, or None. Strings: "basic", 'literal', and their triple-quoted multi-line forms."""
    line, dots, i = 1, 0, 0
    quote = ""  # the open string's delimiter
    while True:
        m = _SPECIAL.search(text, i)
        if m is None:
            return None
        i, c = m.start(), m.group()
        if quote:
            if c == "\\" and quote[0] == '"':
                i += 2
                continue
            if text.startswith(quote, i):
                i += len(quote)
                quote = ""
                continue
            if c == "\n":
                if len(quote) == 1:  # a one-line string ends at the line: tomllib will say so
                    quote = ""
                line, dots = line + 1, 0
        elif c == "\n":
            line, dots = line + 1, 0
        elif c == "#":
            end = text.find("\n", i)
            if end < 0:
                return None
            i = end
            continue
        elif c in "\"'":
            quote = c * 3 if text.startswith(c * 3, i) else c
            i += len(quote)
            continue
        elif c == ".":
            dots += 1
            if dots > max_dots:
                return line
        i += 1


def _depth_over(data: Any, max_depth: int) -> bool:
    """Whether tables and arrays nest deeper than ``max_depth`` (iterative, no recursion)."""
    stack = [(data, 1)]
    while stack:
        value, depth = stack.pop()
        if isinstance(value, dict):
            children = value.values()
        elif isinstance(value, list):
            children = value
        else:
            continue
        if depth > max_depth:
            return True
        stack.extend((v, depth + 1) for v in children if isinstance(v, (dict, list)))
    return False


def load_toml(text: str, path: str | None = None, *, what: str = "file", max_depth: int = MAX_DEPTH,
              max_dots: int = MAX_DOTS) -> dict[str, Any]:
    """Parse TOML text into a dict.

    Args:
        text: the document.
        path: the file, for messages.
        what: what the file is ("DH table", "configuration file").
        max_depth: nesting cap of tables and arrays.
        max_dots: cap on dots outside strings and comments per line.

    Raises:
        ParseError: not TOML (with tomllib's reason and line), a line with too many dotted parts,
            or nesting over the cap (``kind = "depth"``).
    """
    import tomllib

    line = _dotted_line(text, max_dots)
    if line is not None:
        raise ParseError(f"a line of the {what} has more than {max_dots} dotted parts (key parts and decimal "
                         "points); robokin refuses such keys", path, line, kind="depth")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParseError(f"not valid TOML: {exc}", path, kind="malformed") from None
    except RecursionError:
        raise ParseError(f"the {what} is nested too deeply to read", path, kind="depth") from None
    if _depth_over(data, max_depth):
        raise ParseError(f"the {what} is nested deeper than {max_depth} levels", path, kind="depth")
    return data
