"""A DH table from parsed data (a YAML/TOML mapping or CSV rows), validated with row numbers.

Every problem is a :class:`robokin.errors.ParseError` naming the row (1-based, as in the table)
and, where the reader knows it, the line: unknown keys, missing values, a convention that is not
given (there is no default: where a and alpha sit changes the robot), values that look like
degrees in a table without an angle unit, inverted limits, duplicate names.

Numbers may be written as expressions of ``pi`` (``-pi/2``, ``2*pi/3``) of at most 100 characters.
A row without ``type`` is revolute.
"""

from __future__ import annotations

import ast
import math
import operator
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParseError
from ..model import matrix_from_rpy
from .table import DHConvention, DHJointType, DHRow, DHTable

__all__ = ["DHUnits", "parse_units", "table_from_mapping", "TOP_KEYS", "ROW_KEYS", "REQUIRED_KEYS", "MAX_ROWS"]

TOP_KEYS = ("name", "source", "convention", "units", "base", "tool", "base_link", "tool_link", "joints")
ROW_KEYS = ("name", "link", "type", "a", "alpha", "d", "theta", "lower", "upper", "velocity", "effort", "mass")
_REQUIRED = ("a", "alpha", "d", "theta")
REQUIRED_KEYS = _REQUIRED
#: rows in one table (a DH table describes one serial chain)
MAX_ROWS = 1000
#: the longest expression of pi read (``-2*pi/3`` needs 7)
_MAX_EXPRESSION = 100
_LENGTHS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
_ANGLES = {"rad": 1.0, "deg": math.pi / 180}
_TYPES = {"revolute": DHJointType.REVOLUTE, "r": DHJointType.REVOLUTE,
          "prismatic": DHJointType.PRISMATIC, "p": DHJointType.PRISMATIC}


@dataclass(frozen=True)
class DHUnits:
    """Units of a table: ``length`` in {m, cm, mm}, ``angle`` in {rad, deg}; ``angle_given``
    says whether the angle unit was stated (if not, degree-looking values are an error)."""

    length: str = "m"
    angle: str = "rad"
    angle_given: bool = False

    @property
    def to_m(self) -> float:
        return _LENGTHS[self.length]

    @property
    def to_rad(self) -> float:
        return _ANGLES[self.angle]


def parse_units(value: Any, where: str = "units", path: str | None = None,
                line: int | None = None) -> DHUnits:
    """Units from ``{length: mm, angle: deg}`` or a string such as ``"mm,deg"`` or ``"deg"``."""
    if value is None:
        return DHUnits()
    items: dict[str, str] = {}
    if isinstance(value, DHUnits):
        return value
    if isinstance(value, str):
        for token in value.replace(";", ",").replace(" ", ",").split(","):
            token = token.strip().lower()
            if not token:
                continue
            kind = "length" if token in _LENGTHS else "angle" if token in _ANGLES else None
            if kind is None:
                raise ParseError(f"{where}: unknown unit {_shown(token)}; lengths: m, cm, mm; angles: rad, deg",
                                 path, line)
            items[kind] = token
    elif isinstance(value, Mapping):
        for key, unit in value.items():
            if key not in ("length", "angle"):
                raise ParseError(f"{where}: unknown key {_shown(key)}; expected 'length' and/or 'angle'", path, line)
            table = _LENGTHS if key == "length" else _ANGLES
            if not isinstance(unit, str) or unit.lower() not in table:
                raise ParseError(f"{where}: {key} unit {_shown(unit)} is not one of {', '.join(table)}", path, line)
            items[key] = unit.lower()
    else:
        raise ParseError(f"{where}: expected a mapping like {{length: m, angle: deg}}", path, line)
    return DHUnits(items.get("length", "m"), items.get("angle", "rad"), "angle" in items)


_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.USub: operator.neg, ast.UAdd: operator.pos}


def _eval(node: ast.AST) -> float:
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id == "pi":
        return math.pi
    if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_eval(node.left), _eval(node.right))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_eval(node.operand))
    raise ValueError


def _number(value: Any) -> float:
    """A finite float from a number or an expression of pi; ValueError otherwise."""
    if isinstance(value, bool):
        raise ValueError
    if isinstance(value, (int, float)):
        try:
            x = float(value)
        except OverflowError:  # an integer of hundreds of digits
            raise ValueError from None
    elif isinstance(value, str) and value.strip() and len(value.strip()) <= _MAX_EXPRESSION:
        try:
            x = _eval(ast.parse(value.strip(), mode="eval").body)
        except (SyntaxError, ValueError, ZeroDivisionError, RecursionError, OverflowError, MemoryError):
            raise ValueError from None
    else:
        raise ValueError
    if not math.isfinite(x):
        raise ValueError
    return x


def _shown(value: Any) -> str:
    """A value for a message: its repr, at most 40 characters (a table may hold anything)."""
    if isinstance(value, (dict, list)):
        return "a mapping" if isinstance(value, dict) else f"a list of {len(value)}"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


class _Context:
    def __init__(self, path: str | None, units: DHUnits, row_lines: Sequence[int | None]) -> None:
        self.path, self.units, self.row_lines = path, units, row_lines

    def fail(self, reason: str, row: int | None = None, line: int | None = None) -> ParseError:
        if row is not None and line is None and row - 1 < len(self.row_lines):
            line = self.row_lines[row - 1]
        return ParseError(f"row {row}: {reason}" if row is not None else reason, self.path, line)

    def number(self, value: Any, key: str, row: int | None = None) -> float:
        try:
            return _number(value)
        except ValueError:
            raise self.fail(f"{key} = {_shown(value)} is not a number (a finite number, or an expression "
                            f"of pi such as -pi/2 of at most {_MAX_EXPRESSION} characters)", row) from None

    def angle(self, value: float, key: str, row: int | None = None, limit: float = 2 * math.pi) -> float:
        if not self.units.angle_given and abs(value) > limit + 1e-9:
            fix = ("add `units: {angle: deg}` to the table (--units deg for a CSV table)"
                   if self.path is None or not self.path.endswith(".csv") else "pass --units deg")
            raise self.fail(f"{key} = {value:g} looks like degrees, but the table states no angle "
                            f"unit (radians are assumed); {fix}, or write it in radians", row)
        return value * self.units.to_rad


def _pose(ctx: _Context, value: Any, key: str) -> np.ndarray:
    if value is None:
        return np.eye(4)
    if not isinstance(value, Mapping):
        raise ctx.fail(f"{key}: expected a mapping like {{xyz: [0, 0, 0], rpy: [0, 0, 0]}}")
    unknown = sorted(set(value) - {"xyz", "rpy"})
    if unknown:
        raise ctx.fail(f"{key}: unknown key {_shown(unknown[0])}; expected xyz and/or rpy")
    out = np.eye(4)
    for part in ("xyz", "rpy"):
        vec = value.get(part, [0, 0, 0])
        if isinstance(vec, str):
            vec = vec.split()
        if not isinstance(vec, Sequence) or len(vec) != 3:
            raise ctx.fail(f"{key}.{part}: expected three numbers, got {_shown(vec)}")
        nums = [ctx.number(v, f"{key}.{part}") for v in vec]
        if part == "xyz":
            out[:3, 3] = np.array(nums) * ctx.units.to_m
        else:
            out[:3, :3] = matrix_from_rpy(tuple(ctx.angle(v, f"{key}.rpy") for v in nums))  # type: ignore[arg-type]
    return out


def _name(ctx: _Context, value: Any, key: str, row: int | None = None) -> str | None:
    if value is None:
        return None
    from ..text import has_control

    if isinstance(value, bool) or not isinstance(value, (str, int)) or not str(value).strip():
        raise ctx.fail(f"{key} must be a non-empty text, got {_shown(value)}", row)
    if has_control(str(value)):  # a newline or ESC in a name reaches terminals and CI logs
        raise ctx.fail(f"{key} {_shown(value)} holds a control character", row)
    return str(value).strip()


def _row(ctx: _Context, i: int, data: Any) -> DHRow:
    if not isinstance(data, Mapping):
        raise ctx.fail(f"expected a mapping of {', '.join(_REQUIRED)}, ...; got {_shown(data)}", i)
    data = {k: v for k, v in data.items() if v is not None and v != ""}
    unknown = [k for k in data if k not in ROW_KEYS]
    if unknown:
        raise ctx.fail(f"unknown key {_shown(unknown[0])}; a row may have {', '.join(ROW_KEYS)}", i)
    missing = [k for k in _REQUIRED if k not in data]
    if missing:
        raise ctx.fail(f"missing {missing[0]!r}; every row needs {', '.join(_REQUIRED)} (and a type, revolute "
                       "when absent)", i)
    given_type = data.get("type", "revolute")
    kind = _TYPES.get(given_type.strip().lower()) if isinstance(given_type, str) else None
    if kind is None:
        raise ctx.fail(f"type {_shown(given_type)} is not revolute or prismatic (DH rows have one "
                       f"revolute or prismatic variable)", i)
    revolute = kind is DHJointType.REVOLUTE
    num = {k: ctx.number(data[k], k, i) for k in ROW_KEYS[3:] if k in data}
    L, units = ctx.units.to_m, ctx.units
    a, d = num["a"] * L, num["d"] * L
    alpha = ctx.angle(num["alpha"], "alpha", i)
    theta = ctx.angle(num["theta"], "theta", i)
    if ("lower" in num) != ("upper" in num):
        given = "lower" if "lower" in num else "upper"
        raise ctx.fail(f"{given!r} given without {'upper' if given == 'lower' else 'lower'!r}; give both "
                       "limits or neither", i)
    lower = upper = velocity = None
    if "lower" in num:
        if revolute:
            lower = ctx.angle(num["lower"], "lower", i, 4 * math.pi)
            upper = ctx.angle(num["upper"], "upper", i, 4 * math.pi)
        else:
            lower, upper = num["lower"] * L, num["upper"] * L
        if lower > upper:
            raise ctx.fail(f"lower {num['lower']:g} > upper {num['upper']:g}", i)
    if "velocity" in num:
        velocity = num["velocity"] * (units.to_rad if revolute else L)
    for key in ("velocity", "effort", "mass"):
        if key in num and not num[key] > 0:
            raise ctx.fail(f"{key} = {num[key]:g} must be > 0 (leave it out where unknown)", i)
    return DHRow(type=kind, a=a, alpha=alpha, d=d, theta=theta,
                 name=_name(ctx, data.get("name"), "name", i), link=_name(ctx, data.get("link"), "link", i),
                 lower=lower, upper=upper, velocity=velocity, effort=num.get("effort"), mass=num.get("mass"))


def _convention(ctx: _Context, in_file: Any, given: DHConvention | str | None) -> DHConvention:
    parsed = []
    for value, where in ((in_file, "the table"), (given, "the argument")):
        if value is None:
            continue
        try:
            if not isinstance(value, (str, DHConvention)):
                raise ValueError
            parsed.append(DHConvention.parse(value))
        except ValueError:
            raise ctx.fail(f"{where}: unknown DH convention {_shown(value)}; use 'standard' (distal) or "
                           "'modified' (Craig)") from None
    if not parsed:
        raise ctx.fail("no DH convention given: add `convention: standard` (distal: a_i, alpha_i; "
                       "Paul, Corke) or `convention: modified` (proximal: a_{i-1}, alpha_{i-1}; "
                       "Craig) to the table, or pass --convention; robokin does not guess, because "
                       "the same numbers describe different robots in the two conventions")
    if len(parsed) == 2 and parsed[0] is not parsed[1]:
        raise ctx.fail(f"the table says convention {parsed[0].value!r} but {parsed[1].value!r} was "
                       "asked for; drop one of them")
    return parsed[0]


def table_from_mapping(data: Any, *, path: str | None = None, convention: DHConvention | str | None = None,
                       units: Any = None, row_lines: Sequence[int | None] = ()) -> DHTable:
    """Validate a parsed table and convert it to SI.

    Args:
        data: ``{convention, units, base, tool, joints: [...], ...}`` as in CONTRACT.md.
        path: the file, for messages.
        convention: the convention from the caller (CSV tables, --convention); must agree with
            the table's own where both are given.
        units: units from the caller (DHUnits, a mapping or a string like "mm,deg"); the
            table's own ``units`` win where they agree; a conflict is an error.
        row_lines: the 1-based line of each row, where the reader knows it.
    """
    ctx = _Context(path, DHUnits(), row_lines)
    if not isinstance(data, Mapping):
        raise ctx.fail("a DH table must be a mapping with 'convention' and 'joints'")
    unknown = [k for k in data if k not in TOP_KEYS]
    if unknown:
        raise ctx.fail(f"unknown key {_shown(unknown[0])}; a DH table may have {', '.join(TOP_KEYS)}")
    file_units = parse_units(data.get("units"), "units", path) if data.get("units") is not None else None
    arg_units = parse_units(units, "--units", path) if units is not None else None
    if file_units and arg_units and (file_units.length, file_units.angle) != (arg_units.length, arg_units.angle):
        raise ctx.fail(f"the table's units ({file_units.length}, {file_units.angle}) differ from the "
                       f"ones asked for ({arg_units.length}, {arg_units.angle})")
    ctx.units = file_units or arg_units or DHUnits()
    conv = _convention(ctx, data.get("convention"), convention)
    rows_data = data.get("joints")
    if not isinstance(rows_data, Sequence) or isinstance(rows_data, str) or not rows_data:
        raise ctx.fail("'joints' must be a non-empty list of rows")
    if len(rows_data) > MAX_ROWS:
        raise ctx.fail(f"{len(rows_data):,} rows; a DH table has at most {MAX_ROWS:,}")
    rows = tuple(_row(ctx, i, r) for i, r in enumerate(rows_data, 1))
    table = DHTable(convention=conv, rows=rows, base=_pose(ctx, data.get("base"), "base"),
                    tool=_pose(ctx, data.get("tool"), "tool"), name=_name(ctx, data.get("name"), "name"),
                    base_link=_name(ctx, data.get("base_link"), "base_link"),
                    tool_link=_name(ctx, data.get("tool_link"), "tool_link"),
                    source=_name(ctx, data.get("source"), "source"))
    _check_names(ctx, table)
    return table


def _check_names(ctx: _Context, table: DHTable) -> None:
    seen: dict[str, str] = {}
    for key, value in (("base_link", table.base_link), ("tool_link", table.tool_link)):
        if value is not None:
            if value in seen:
                raise ctx.fail(f"link name {value!r} is used twice ({seen[value]} and {key})")
            seen[value] = key
    for i, row in enumerate(table.rows, 1):
        if row.link is not None:
            if row.link in seen:
                raise ctx.fail(f"link name {row.link!r} is already used by {seen[row.link]}", i)
            seen[row.link] = f"row {i}"
    joints: dict[str, int] = {}
    for i, row in enumerate(table.rows, 1):
        if row.name is not None:
            if row.name in joints:
                raise ctx.fail(f"joint name {row.name!r} is already used by row {joints[row.name]}", i)
            joints[row.name] = i
