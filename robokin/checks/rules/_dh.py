"""The DH table as written (the raw mapping with line numbers), and what the DH rules find in it.

robokin's DH reader stops at the first problem; the rules want all of them, so the file is
parsed once more here into its raw mapping (cached per file and modification time, shared by
every DH rule) and inspected without converting anything. Keys, types and units are those of
:mod:`robokin.dh.parse`.
"""

from __future__ import annotations

import csv
import functools
import io
import math
import os
import re
import stat
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ...text import excerpt

__all__ = ["RawTable", "raw_table", "DHIssue", "dh_issues", "issue_findings"]

try:  # the reader's own key lists, so that the rules cannot drift from it
    from ...dh.parse import ROW_KEYS as _ROW_KEYS
    from ...dh.parse import TOP_KEYS as _TOP_KEYS
except ImportError:  # pragma: no cover - the reader is part of robokin
    _TOP_KEYS = ("name", "source", "convention", "units", "base", "tool", "base_link", "tool_link", "joints")
    _ROW_KEYS = ("name", "link", "type", "a", "alpha", "d", "theta", "lower", "upper", "velocity", "effort", "mass")
_NUMERIC = ("a", "alpha", "d", "theta", "lower", "upper", "velocity", "effort", "mass")
_REQUIRED = ("a", "alpha", "d", "theta")  # and a type, revolute when absent
_TYPES = {"revolute": "revolute", "r": "revolute", "prismatic": "prismatic", "p": "prismatic"}
_CONVENTIONS = ("standard", "distal", "classic", "classical", "dh", "modified", "proximal", "craig", "mdh")
_LENGTHS, _ANGLES = ("m", "cm", "mm"), ("rad", "deg")
_PI_EXPR = re.compile(r"^[\s0-9.eE+\-*/()pi]+$")


@dataclass
class RawTable:
    """A DH table as written.

    Attributes:
        data: the parsed mapping (CSV: ``{"joints": [row, ...]}``), or None when unreadable.
        form: ``"yaml"``, ``"toml"`` or ``"csv"``.
        row_lines: 1-based line of each row, where known (None otherwise).
        key_lines: top-level key -> 1-based line, where known.
    """

    data: Any
    form: str
    row_lines: list[int | None] = field(default_factory=list)
    key_lines: dict[str, int] = field(default_factory=dict)

    def row_line(self, i: int) -> int | None:
        """Line of row ``i`` (0-based), or None."""
        return self.row_lines[i] if 0 <= i < len(self.row_lines) else None


def _form(path: str) -> str | None:
    low = path.lower()
    for suffix, form in ((".dh.yaml", "yaml"), (".dh.yml", "yaml"), (".dh.toml", "toml"), (".dh.csv", "csv")):
        if low.endswith(suffix):
            return form
    return None


def _parse_csv(text: str) -> RawTable:
    numbered = [(i, line) for i, line in enumerate(text.splitlines(), 1)
                if line.strip() and not line.lstrip().startswith("#")]
    if not numbered:
        return RawTable(None, "csv")
    try:
        records = list(csv.reader(io.StringIO("\n".join(line for _, line in numbered)), skipinitialspace=True))
    except csv.Error:  # a field over csv's limit: the reader's error (DH05)
        return RawTable(None, "csv")
    header = [h.strip() for h in records[0]]
    rows = [{k: v.strip() for k, v in zip(header, rec)} for rec in records[1:]]
    return RawTable({"joints": rows}, "csv", [line for line, _ in numbered[1:]])


@functools.lru_cache(maxsize=64)
def _raw_cached(path: str, _mtime_ns: int, _size: int) -> RawTable | None:
    from ...errors import ParseError
    from ...io.bounded import read_bounded_text
    from ...io.dh import MAX_BYTES, read_dh_document

    form = _form(path)
    if form is None:
        return None
    try:
        if form == "csv":
            return _parse_csv(read_bounded_text(path, MAX_BYTES, what="DH table"))
        doc = read_dh_document(path)  # parsed once, shared with the reader
    except ParseError:  # unreadable: the reader's error (DH05)
        return RawTable(None, form)
    return RawTable(doc.data, form, list(doc.row_lines), dict(doc.key_lines))


def raw_table(ctx: Any) -> RawTable | None:
    """The raw table of the checked DH file, or None when it cannot be read at all."""
    path = getattr(ctx, "path", None)
    try:
        st = os.stat(path)
    except (OSError, TypeError, ValueError):
        return None
    if not stat.S_ISREG(st.st_mode):
        return None  # a FIFO or a device would block or never end
    return _raw_cached(os.fspath(path), st.st_mtime_ns, st.st_size)


@dataclass(frozen=True)
class DHIssue:
    """One problem of a raw table: which rule reports it, what, where, and an override severity."""

    code: str
    message: str
    line: int | None = None
    severity: str | None = None


def _number(value: Any) -> float | None:
    """The number a cell spells (numbers, or expressions of pi as the reader allows), else None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        try:
            return float(value) if math.isfinite(value) else None
        except OverflowError:  # an integer of hundreds of digits
            return None
    if isinstance(value, str) and value.strip() and _PI_EXPR.match(value):
        try:
            from ...dh.parse import _number as reader_number  # the reader's own grammar

            return reader_number(value)
        except Exception:  # noqa: BLE001
            return None
    return None


def _is_variable(value: Any) -> bool:
    """A cell that names a joint variable (``q1``, ``theta2``, ``d*``) rather than a number."""
    return isinstance(value, str) and bool(value.strip()) and _number(value) is None


def _cache_key(ctx: Any) -> tuple:
    path = getattr(ctx, "path", None)
    try:
        st = os.stat(path)
        return (os.fspath(path), st.st_mtime_ns, st.st_size)
    except (OSError, TypeError, ValueError):
        return (path, 0, 0)


_ISSUES: dict[tuple, list[DHIssue]] = {}


def dh_issues(ctx: Any) -> list[DHIssue]:
    """Every problem the DH rules report for the checked file (computed once per file)."""
    key = _cache_key(ctx)
    if key not in _ISSUES:
        if len(_ISSUES) > 64:
            _ISSUES.clear()
        table = raw_table(ctx)
        _ISSUES[key] = [] if table is None or table.data is None else _find(table, getattr(ctx, "path", "") or "")
    return _ISSUES[key]


def _find(t: RawTable, path: str) -> list[DHIssue]:
    out: list[DHIssue] = []
    data = t.data
    if not isinstance(data, Mapping):
        return out  # not a table at all: the reader's error (DH05)
    csv_form = t.form == "csv"
    # DH04: unknown keys
    for k in data:
        if k not in _TOP_KEYS:
            out.append(DHIssue("DH04", f"unknown top-level key {excerpt(k)}; a DH table may have "
                               f"{', '.join(_TOP_KEYS)}",
                               t.key_lines.get(str(k))))
    # DH01: convention
    conv = data.get("convention")
    if conv is None:
        if csv_form:
            out.append(DHIssue("DH01", "a CSV table states no DH convention; it is read only with "
                               "--convention standard|modified", 1, "warning"))
        else:
            out.append(DHIssue("DH01", "no DH convention: add `convention: standard` (distal; Paul, Corke) or "
                               "`convention: modified` (proximal; Craig); the same numbers describe different "
                               "robots in the two", 1))
    elif str(conv).strip().lower() not in _CONVENTIONS:
        out.append(DHIssue("DH01", f"unknown DH convention {excerpt(conv)}; use 'standard' or 'modified'",
                           t.key_lines.get("convention")))
    # DH02: units
    units = data.get("units")
    angle_given, unit_line = False, t.key_lines.get("units")
    if isinstance(units, Mapping):
        for k, v in units.items():
            if k not in ("length", "angle"):
                out.append(DHIssue("DH04", f"units: unknown key {excerpt(k)}; expected 'length' and/or 'angle'",
                                   unit_line))
            elif str(v).lower() not in (_LENGTHS if k == "length" else _ANGLES):
                known = ", ".join(_LENGTHS if k == "length" else _ANGLES)
                out.append(DHIssue("DH02", f"units: {k} unit {excerpt(v)} is not one of {known}", unit_line, "error"))
        angle_given = "angle" in units
    elif isinstance(units, str):
        angle_given = any(tok.strip().lower() in _ANGLES for tok in re.split(r"[,; ]", units))
    rows = data.get("joints")
    rows = rows if isinstance(rows, list) else []
    looks_deg = []
    for i, row in enumerate(rows):
        if not isinstance(row, Mapping):
            continue
        revolute = _TYPES.get(str(row.get("type", "revolute")).strip().lower()) == "revolute"
        bounds = (("alpha", 2 * math.pi), ("theta", 2 * math.pi), ("lower", 4 * math.pi), ("upper", 4 * math.pi))
        for k, limit in bounds:
            x = _number(row.get(k))
            if x is not None and abs(x) > limit + 1e-9 and (k in ("alpha", "theta") or revolute):
                looks_deg.append((i, k, x))
    if not angle_given and not csv_form:
        if looks_deg:
            i, k, x = looks_deg[0]
            out.append(DHIssue("DH02", f"row {i + 1}: {k} = {x:g} looks like degrees, but the table states no "
                               "angle unit (radians are assumed); add `units: {angle: deg}`",
                               t.row_line(i) or unit_line, "error"))
        elif units is None:
            out.append(DHIssue("DH02", "the table states no units; it is read as metres and radians "
                               "(add `units: {length: m, angle: rad}` to say so)", t.key_lines.get("joints") or 1))
    # DH03 / DH04 / DH06: rows
    if not rows and not isinstance(data.get("joints"), list):
        pass  # no joints list: the reader's error (DH05)
    for i, row in enumerate(rows):
        out.extend(_row_issues(i, row, t.row_line(i)))
    return out


def _row_issues(i: int, row: Any, line: int | None) -> list[DHIssue]:
    n = i + 1
    if not isinstance(row, Mapping):
        return [DHIssue("DH03", f"row {n}: expected a mapping of {', '.join(_REQUIRED)}, got {excerpt(row)}", line)]
    out: list[DHIssue] = []
    row = {k: v for k, v in row.items() if v is not None and v != ""}
    for k in row:
        if k not in _ROW_KEYS:
            out.append(DHIssue("DH04", f"row {n}: unknown key {excerpt(k)}; a row may have "
                               f"{', '.join(_ROW_KEYS)}", line))
    raw_type = row.get("type", "revolute")  # the reader's default
    kind = _TYPES.get(raw_type.strip().lower()) if isinstance(raw_type, str) else None
    if kind is None:
        out.append(DHIssue("DH03", f"row {n}: type {excerpt(raw_type)} is not revolute or prismatic; a DH row has "
                           "exactly "
                           "one revolute or prismatic variable", line))
    variables = [k for k in ("theta", "d") if _is_variable(row.get(k))]
    if kind == "prismatic" and "theta" in variables:
        out.append(DHIssue("DH03", f"row {n}: prismatic row with a variable theta {excerpt(row['theta'])}; a prismatic "
                           "joint moves along z, so theta is a constant (a variable theta makes it revolute)", line))
    elif kind == "revolute" and variables == ["theta", "d"]:
        out.append(DHIssue("DH03", f"row {n}: revolute row with both theta {excerpt(row['theta'])} and "
                           f"d {excerpt(row['d'])} "
                           "variable; a DH row has one joint variable (split it into two rows)", line))
    elif kind == "revolute" and variables == ["d"]:
        out.append(DHIssue("DH03", f"row {n}: revolute row with a variable d {excerpt(row['d'])}; for a revolute "
                           "joint d is "
                           "a constant offset (a variable d makes it prismatic)", line))
    elif variables:
        k = variables[0]
        out.append(DHIssue("DH03", f"row {n}: {k} = {excerpt(row[k])} is not a number; write the constant offset "
                           f"(the joint variable is added to {'theta' if kind == 'revolute' else 'd'})", line))
    for k in _REQUIRED:
        if k not in row:
            out.append(DHIssue("DH03", f"row {n}: missing {excerpt(k)}; every row needs {', '.join(_REQUIRED)}", line))
    for k in _NUMERIC:
        if k in row and k not in variables and _number(row[k]) is None:
            out.append(DHIssue("DH03", f"row {n}: {k} = {excerpt(row[k])} is not a number", line))
    lo, hi = _number(row.get("lower")), _number(row.get("upper"))
    if ("lower" in row) != ("upper" in row):
        given = "lower" if "lower" in row else "upper"
        out.append(DHIssue("DH06", f"row {n}: {given} given without {'upper' if given == 'lower' else 'lower'}; "
                           "give both limits or neither", line))
    elif lo is not None and hi is not None and lo > hi:
        out.append(DHIssue("DH06", f"row {n}: lower {lo:g} > upper {hi:g}", line))
    for k in ("velocity", "effort", "mass"):
        x = _number(row.get(k))
        if x is not None and not x > 0:
            out.append(DHIssue("DH06", f"row {n}: {k} = {x:g} must be > 0 (leave it out where unknown)", line))
    return out


def issue_findings(ctx: Any, code: str) -> Any:
    """The :class:`Finding` objects of rule ``code`` for the checked DH file."""
    from ...model import SourceSpan
    from ..rule import Finding

    for issue in dh_issues(ctx):
        if issue.code == code:
            span = SourceSpan(getattr(ctx, "path", None), issue.line or 0, 1 if issue.line else 0)
            yield Finding(issue.message, span, issue.severity)
