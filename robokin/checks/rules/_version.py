"""The URDF version of a robot, read the way urdfdom reads ``<robot version>``.

urdfdom (6.0) accepts ``MAJOR.MINOR`` where each part is a decimal integer (C's ``strtol``: leading
blanks and a sign allowed, nothing after the digits), and loads versions 1.0 to 1.2; no attribute
means 1.0. Version-gated rules ask :func:`urdf_version` which rules apply.
"""

from __future__ import annotations

from typing import Any

__all__ = ["urdf_version", "version_text", "SUPPORTED", "LATEST"]

#: the versions urdfdom 6 loads
SUPPORTED = ((1, 0), (1, 1), (1, 2))
LATEST = SUPPORTED[-1]


def _strtol(text: str) -> int | None:
    body = text.lstrip(" \t\n\r\f\v")
    sign = 1
    if body[:1] in "+-" and body:
        sign = -1 if body[0] == "-" else 1
        body = body[1:]
    if not body or not body.isascii() or not body.isdigit():
        return None
    return sign * int(body)


def urdf_version(robot: Any) -> tuple[int, int] | None:
    """(major, minor) of ``robot.version`` as urdfdom parses it, (1, 0) when absent, None when
    urdfdom refuses the text (not ``x.y``, a blank or negative part, junk after a number)."""
    text = getattr(robot, "version", None)
    if text is None:
        return (1, 0)
    parts = text.split(".")
    if len(parts) != 2:
        return None
    major, minor = _strtol(parts[0]), _strtol(parts[1])
    if major is None or minor is None or major < 0 or minor < 0:
        return None
    return major, minor


def version_text(robot: Any) -> str:
    """The version for messages: ``1.2``, or ``1.0 (no version attribute)``."""
    text = getattr(robot, "version", None)
    return "1.0 (no version attribute)" if text is None else text
