"""A DH table as a readable YAML document (the format of CONTRACT.md, read back by load_dh)."""

from __future__ import annotations

import json
import math
import re

import numpy as np

from . import _scalar as sc
from .table import DHTable

__all__ = ["dh_table_to_yaml", "format_value", "snap_angle"]

#: [rad] an angle this close to a multiple of 15 degrees is written as that multiple: URDFs write
#: pi/2 as 1.570796325 or 1.5707963, and their products leave angles like 4.9e-12 rad in a table.
#: urdf2dh verifies the FK of the table as written, so the snap never goes unchecked.
ANGLE_SNAP = 1e-9
_STEP = math.pi / 12

_PLAIN = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-/]*$")
_YAML_WORDS = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "~"}


def format_value(x: float) -> str:
    """A short decimal for x: 12 or 15 significant digits where that reads back within 1e-13
    (relative) of x, so that round-off such as 90.00000000000001 reads 90; ``repr`` otherwise.
    |x| < 1e-12 is written 0."""
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    for digits in (12, 15):
        short = f"{x:.{digits}g}"
        if abs(float(short) - x) <= 1e-13 * max(1.0, abs(x)):
            return short
    return repr(x)


def snap_angle(x: float) -> float:
    """x [rad], or the multiple of 15 degrees within :data:`ANGLE_SNAP` of it."""
    k = round(x / _STEP)
    return k * math.pi / 12 if abs(x - k * _STEP) <= ANGLE_SNAP else x


def _angle(x: float, angle: float) -> str:
    """An angle [rad] in the written unit (``angle`` rad per unit), snapped."""
    return format_value(snap_angle(x) / angle)


def _text(s: str) -> str:
    return s if _PLAIN.match(s) and s.lower() not in _YAML_WORDS else json.dumps(s)


def _pose(T: np.ndarray, angle: float) -> str | None:
    M = sc.mat(T)
    if all(abs(M[i][j] - (i == j)) <= 1e-15 for i in range(4) for j in range(4)):
        return None
    xyz = ", ".join(format_value(v) for v in sc.translation(M))
    rpy = ", ".join(_angle(v, angle) for v in sc.rpy(M))
    return f"{{xyz: [{xyz}], rpy: [{rpy}]}}"


def dh_table_to_yaml(table: DHTable, *, angle_unit: str = "deg", header: str | None = None) -> str:
    """The table as YAML text, lengths in m and angles in ``angle_unit`` ("deg" or "rad").

    Args:
        table: the table.
        angle_unit: unit of alpha, theta, revolute limits and velocities, and rpy.
        header: text for a leading comment (one ``#`` line per line).
    """
    if angle_unit not in ("deg", "rad"):
        raise ValueError(f"angle_unit must be 'deg' or 'rad', got {angle_unit!r}")
    angle = math.pi / 180 if angle_unit == "deg" else 1.0
    out = [f"# {line}".rstrip() for line in (header or "").splitlines()]
    if table.source:
        out.append(f"source: {json.dumps(table.source)}")
    if table.name:
        out.append(f"name: {_text(table.name)}")
    out.append(f"convention: {table.convention.value}")
    out.append(f"units: {{length: m, angle: {angle_unit}}}")
    if table.base_link:
        out.append(f"base_link: {_text(table.base_link)}")
    if table.tool_link:
        out.append(f"tool_link: {_text(table.tool_link)}")
    for key, T in (("base", table.base), ("tool", table.tool)):
        text = _pose(T, angle)
        if text:
            out.append(f"{key}: {text}")
    out.append("joints:")
    for row in table.rows:
        unit = angle if row.is_revolute else 1.0
        items = []
        if row.name:
            items.append(f"name: {_text(row.name)}")
        if row.link:
            items.append(f"link: {_text(row.link)}")
        items.append(f"type: {row.type.value}")
        items += [f"a: {format_value(row.a)}", f"alpha: {_angle(row.alpha, angle)}",
                  f"d: {format_value(row.d)}",
                  f"theta: {_angle(row.theta, angle)}"]
        for key in ("lower", "upper", "velocity"):
            value = getattr(row, key)
            if value is not None:
                items.append(f"{key}: {format_value(value / unit)}")
        for key in ("effort", "mass"):
            value = getattr(row, key)
            if value is not None:
                items.append(f"{key}: {format_value(value)}")
        out.append(f"  - {{{', '.join(items)}}}")
    return "\n".join(out) + "\n"
