"""Text from untrusted input made safe to show: control characters escaped, quotes bounded.

Names, file names and table cells come from files other people wrote. Printed as they are, a
newline followed by ``::error ...`` or ``::add-mask::`` starts a GitHub workflow command, and an
ESC (or a C1 control such as U+009B, CSI) drives the terminal. :func:`printable` turns every such
character into a visible escape (``\\n``, ``\\x1b``, ``\\u202e``), so that one name is one run of
visible characters on one line; :func:`excerpt` also bounds how much of a value is quoted.

Escaped: C0 controls (tab and newline included), DEL, C1 controls, the Unicode line and paragraph
separators, the bidirectional embedding, override and isolate controls (which reorder what a
reader sees), and lone surrogates. A lone surrogate U+DC80..U+DCFF is how Python decodes a byte of
a file name that is not UTF-8 (``os.fsdecode``): it is shown as that byte, ``\\xff``.
"""

from __future__ import annotations

import re
import reprlib
from typing import Any

__all__ = ["printable", "excerpt", "utf8_safe", "utf8_safe_data", "has_control"]

_UNSAFE = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069\ud800-\udfff]")
#: C0 and C1 controls and DEL: what a name must not hold
_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f]")
_SURROGATE = re.compile("[\ud800-\udfff]")
_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}
_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict, _REPR.maxset = 2, 4, 4, 4, 4
_REPR.maxstring = _REPR.maxother = _REPR.maxlong = 40


def _escape(match: re.Match[str]) -> str:
    c = match.group()
    o = ord(c)
    if c in _NAMED:
        return _NAMED[c]
    if 0xDC80 <= o <= 0xDCFF:  # a byte that was not UTF-8 (surrogateescape)
        return f"\\x{o - 0xDC00:02x}"
    return f"\\x{o:02x}" if o <= 0xFF else f"\\u{o:04x}"


def printable(text: Any) -> str:
    """``text`` (``str()`` of it) with every control, separator, bidi control and lone surrogate
    written as a visible escape; plain text is returned unchanged."""
    s = text if isinstance(text, str) else str(text)
    return _UNSAFE.sub(_escape, s) if _UNSAFE.search(s) else s


def has_control(text: str) -> bool:
    """Whether ``text`` holds a C0 or C1 control character (or DEL)."""
    return _CONTROL.search(text) is not None


def excerpt(value: Any, limit: int = 40) -> str:
    """A quoted, escaped and bounded rendering of a value read from a file, for messages.

    A string is quoted as ``'...'``: its first ``limit`` characters, escaped by
    :func:`printable`, then ``... (N characters)`` when it is longer. Anything else is shown by
    :mod:`reprlib` (bounded in depth and length, so a huge or deeply nested value costs little)
    and escaped the same way.
    """
    if isinstance(value, str):
        head = printable(value[:limit])
        more = f"... ({len(value):,} characters)" if len(value) > limit else ""
        return f"'{head}'{more}"
    try:
        shown = printable(_REPR.repr(value))
    except (ValueError, RecursionError):  # an int past Python's digit limit, a self-nested list
        shown = f"<{type(value).__name__}>"
    return shown if len(shown) <= 2 * limit else shown[: 2 * limit] + "..."


def utf8_safe(text: str) -> str:
    """``text`` with its lone surrogates written as escapes (``\\xff`` for an undecodable byte of
    a file name), so that it encodes as valid UTF-8; everything else unchanged."""
    return _SURROGATE.sub(_escape, text) if _SURROGATE.search(text) else text


def utf8_safe_data(data: Any) -> Any:
    """:func:`utf8_safe` applied to every string (keys too) of JSON-like data (dicts, lists)."""
    if isinstance(data, str):
        return utf8_safe(data)
    if isinstance(data, dict):
        return {utf8_safe_data(k): utf8_safe_data(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [utf8_safe_data(v) for v in data]
    return data
