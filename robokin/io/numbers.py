"""URDF's number grammar: what C's ``strtod`` accepts in the "C" locale, minus the junk.

A number is an optional sign, decimal digits with an optional fraction, and an optional exponent:
``1``, ``-0.5``, ``.5``, ``3.``, ``1e-3``, ``+2.5E+02``. Surrounding XML whitespace is allowed.
Everything else is refused with a reason: digit separators (``1_000``), a comma decimal
(``0,5``), ``nan`` and ``inf``, a value that overflows a double (``1e999``), hexadecimal,
non-ASCII digits. A vector is such numbers separated by ASCII whitespace, with an exact count.

:func:`parse_number` and :func:`parse_vector` raise :class:`NumberError`; :func:`read_number` and
:func:`read_vector` are what the reader uses: they record a :class:`ParseProblem` when given a
list (and return None), or raise :class:`robokin.errors.ParseError` with file:line:column.
"""

from __future__ import annotations

import math
import re

from ..errors import ParseError
from ..model import SourceSpan
from .problems import ParseProblem

__all__ = ["NumberError", "parse_number", "parse_vector", "read_number", "read_vector"]

_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")
_XML_SPACE = " \t\n\r"
_SPLIT = re.compile(r"[ \t\n\r]+")
_NON_FINITE = {"nan", "inf", "infinity"}


class NumberError(ValueError):
    """Text outside the grammar. ``kind`` is ``"number"`` or ``"count"``; ``reason`` says why."""

    def __init__(self, kind: str, reason: str) -> None:
        self.kind = kind
        self.reason = reason
        super().__init__(reason)


def parse_number(text: str) -> float:
    """The float that ``text`` spells; NumberError (kind ``"number"``) outside the grammar."""
    token = text.strip(_XML_SPACE)
    if not _NUMBER.match(token):
        raise NumberError("number", f"{text!r} is not a number: {_why_not(token)}")
    value = float(token)
    if math.isinf(value):
        raise NumberError("number", f"{text!r} overflows a double (largest is about 1.8e308)")
    return value


def parse_vector(text: str, count: int) -> tuple[float, ...]:
    """``count`` numbers separated by ASCII whitespace.

    Raises:
        NumberError: kind ``"count"`` for the wrong number of components, ``"number"`` for a
            component outside the grammar.
    """
    stripped = text.strip(_XML_SPACE)
    tokens = _SPLIT.split(stripped) if stripped else []
    if len(tokens) != count:
        hint = "; separate components with spaces, not commas" if "," in text and len(tokens) < count else ""
        raise NumberError("count", f"{text!r} has {len(tokens)} component{'s' * (len(tokens) != 1)}, "
                                   f"expected {count}{hint}")
    return tuple(parse_number(tok) for tok in tokens)


def read_number(text: str | None, *, element: str, attribute: str, span: SourceSpan | None,
                problems: list[ParseProblem] | None) -> float | None:
    """``parse_number(text)`` for attribute ``attribute`` of ``<element>``; None for absent text.

    A bad value is appended to ``problems`` (returning None) or, without a list, raised as a
    ParseError at ``span``.
    """
    if text is None:
        return None
    try:
        return parse_number(text)
    except NumberError as exc:
        return _report(exc, element, attribute, span, problems)


def read_vector(text: str | None, count: int, *, element: str, attribute: str,
                span: SourceSpan | None, problems: list[ParseProblem] | None) -> tuple[float, ...] | None:
    """``parse_vector(text, count)`` for ``attribute`` of ``<element>``, reported like read_number."""
    if text is None:
        return None
    try:
        return parse_vector(text, count)
    except NumberError as exc:
        return _report(exc, element, attribute, span, problems)


def _report(exc: NumberError, element: str, attribute: str, span: SourceSpan | None,
            problems: list[ParseProblem] | None) -> None:
    message = f"<{element}> attribute {attribute!r}: {exc.reason}"
    if problems is None:
        if span is None:
            raise ParseError(message, kind=exc.kind) from None
        raise ParseError(message, span.path, span.line, span.column, kind=exc.kind) from None
    problems.append(ParseProblem(exc.kind, message, span, attribute))
    return None


def _why_not(token: str) -> str:
    """A human reason why ``token`` (stripped) is not in the grammar."""
    lower = token.lower().lstrip("+-")
    if not token:
        return "the value is empty"
    if any(ord(c) > 127 for c in token):
        return "only ASCII digits, sign, '.' and exponent are allowed"
    if lower in _NON_FINITE:
        return "not finite (nan and inf are not allowed)"
    if "_" in token and _NUMBER.match(token.replace("_", "")):
        return "digit separators ('_') are not allowed"
    if "," in token:
        return "the decimal separator is '.', not ','"
    if lower.startswith("0x"):
        return "hexadecimal numbers are not allowed"
    if any(c in _XML_SPACE for c in token):
        return "one number expected, found several"
    return "expected digits with an optional sign, fraction and exponent"
