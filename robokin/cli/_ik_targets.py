"""The targets of ``robokin ik --input poses.csv|.npy|.jsonl``: one pose a row, read by name or position.

A CSV header names its columns, in any order:

    x y z roll pitch yaw          position [m] and URDF rpy [rad; deg with --deg]
    x y z qx qy qz qw             position and quaternion (a header written qw qx qy qz reads the same)
    m00 m01 ... m33               the 16 entries of T_base_tip, row-major
    x y z                         position only

A header with another name is an error that lists these. A file without a header is read by
position: 16 values (matrix), 6 (x y z roll pitch yaw), 7 (x y z qx qy qz qw) or 3 (x y z). A JSON
line is such a list, or an object with ``matrix`` (4x4), or ``xyz`` with ``rpy``, ``quat_xyzw``
or ``quat_wxyz``. Every mistake names the file and the line.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParseError
from ._common import UsageError

__all__ = ["Targets", "read_targets", "LAYOUTS"]

_MATRIX = tuple(f"m{r}{c}" for r in range(4) for c in range(4))
#: the named layouts: the columns in the order the rows are kept
LAYOUTS = {
    "x y z roll pitch yaw": ("x", "y", "z", "roll", "pitch", "yaw"),
    "x y z qx qy qz qw": ("x", "y", "z", "qx", "qy", "qz", "qw"),
    "m00 .. m33": _MATRIX,
    "x y z": ("x", "y", "z"),
}
_BY_WIDTH = {16: "matrix", 6: "x y z roll pitch yaw", 7: "x y z qx qy qz qw", 3: "x y z"}
_KNOWN_NAMES = "x y z roll pitch yaw, x y z qx qy qz qw (any order, so qw qx qy qz too), m00 .. m33, or x y z"
_JSON_KEYS = ("matrix", "xyz", "rpy", "quat_xyzw", "quat_wxyz")


@dataclass(frozen=True)
class Targets:
    """What a targets file holds.

    Attributes:
        T: shape (N, 4, 4), T_base_tip per target.
        position_only: the rows give positions only.
        lines: the line of each target in the file; empty for .npy (then "row i").
        rpy: shape (N, 3) the roll, pitch and yaw as written (before --deg), or None.
    """

    T: np.ndarray
    position_only: bool
    lines: list[int]
    rpy: np.ndarray | None

    def row_name(self, r: int) -> str:
        """How messages name target ``r`` (0-based)."""
        return f"line {self.lines[r]}" if self.lines else f"row {r + 1}"


def _layout_of_header(header: list[str], path: str, line: int) -> list[int]:
    """Column indices of a named layout, in the layout's order."""
    names = [h.lower() for h in header]
    unknown = [h for h, n in zip(header, names) if n not in {c for cols in LAYOUTS.values() for c in cols}]
    if unknown:
        raise ParseError(f"unknown header column {unknown[0]!r}; a header names {_KNOWN_NAMES}", path, line)
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ParseError(f"header column {twice[0]!r} appears twice", path, line)
    for columns in LAYOUTS.values():
        if set(names) == set(columns):
            return [names.index(c) for c in columns]
    raise ParseError(f"the header's columns {', '.join(header)} do not make a target; a header names "
                     f"{_KNOWN_NAMES}", path, line)


def _csv_rows(path: Path) -> tuple[list[list[float]], list[int]]:
    from ..io.batch_files import csv_rows, is_number, read_batch_text

    rows = csv_rows(read_batch_text(path, "targets file"), str(path))
    order: list[int] | None = None
    if rows and any(c and not is_number(c) for c in rows[0][1]):
        header_line, header = rows.pop(0)
        order = _layout_of_header(header, str(path), header_line)
        if not rows:
            raise ParseError("the file has a header and no targets", str(path), header_line)
    width = len(order) if order is not None else len(rows[0][1]) if rows else 0
    values, lines = [], []
    for line, cells in rows:
        if order is not None and len(cells) != len(order):
            raise ParseError(f"{len(cells)} values; the header has {len(order)} columns", str(path), line)
        if order is None and len(cells) != width:
            raise ParseError(f"{len(cells)} values; the first target has {width}", str(path), line)
        picked = [cells[i] for i in order] if order is not None else cells
        try:
            values.append([float(c) for c in picked])
        except ValueError:
            bad = next(c for c in picked if not is_number(c))
            shown = bad if len(bad) <= 40 else bad[:40] + "..."
            raise ParseError(f"{shown!r} is not a number" if bad else "an empty cell", str(path), line) from None
        lines.append(line)
    return values, lines


def _numbers(value: Any, count: int, what: str, path: str, line: int) -> list[float]:
    """``count`` numbers from a JSON list (not bools, not strings), as floats."""
    if not isinstance(value, list) or len(value) != count:
        raise ParseError(f'"{what}" must be a list of {count} numbers', path, line)
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ParseError(f'"{what}" holds {type(v).__name__} {str(v)[:40]!r}, not a number', path, line)
        try:
            out.append(float(v))
        except OverflowError:
            raise ParseError(f'"{what}" holds a number too large for a double', path, line) from None
    return out


def _json_row(obj: Any, path: str, line: int) -> list[float]:
    if isinstance(obj, list):
        return _numbers(obj, len(obj), "the row", path, line)
    if not isinstance(obj, dict):
        raise ParseError('expected a list of numbers or an object with "matrix", or "xyz" and "rpy", '
                         '"quat_xyzw" or "quat_wxyz"', path, line)
    unknown = [k for k in obj if k not in _JSON_KEYS]
    if unknown:
        raise ParseError(f"unknown key {str(unknown[0])[:40]!r}; known: {', '.join(_JSON_KEYS)}", path, line)
    if "matrix" in obj:
        if set(obj) != {"matrix"}:
            raise ParseError('"matrix" goes alone', path, line)
        rows = obj["matrix"]
        if not isinstance(rows, list) or len(rows) != 4:
            raise ParseError('"matrix" must be 4 rows of 4 numbers', path, line)
        return [v for r in rows for v in _numbers(r, 4, "matrix", path, line)]
    if "xyz" not in obj:
        raise ParseError('an object needs "matrix" or "xyz"', path, line)
    rotation = [k for k in ("rpy", "quat_xyzw", "quat_wxyz") if k in obj]
    if len(rotation) > 1:
        raise ParseError(f"give one of rpy, quat_xyzw, quat_wxyz (got {', '.join(rotation)})", path, line)
    row = _numbers(obj["xyz"], 3, "xyz", path, line)
    if not rotation:
        return row
    key = rotation[0]
    values = _numbers(obj[key], 3 if key == "rpy" else 4, key, path, line)
    return row + (values if key != "quat_wxyz" else [*values[1:], values[0]])


def _jsonl_rows(path: Path) -> tuple[list[list[float]], list[int]]:
    from ..io.batch_files import jsonl_values, read_batch_text

    values, lines = [], []
    for line, obj in jsonl_values(read_batch_text(path, "targets file"), str(path)):
        row = _json_row(obj, str(path), line)
        if values and len(row) != len(values[0]):
            raise ParseError(f"{len(row)} values; the first target has {len(values[0])}", str(path), line)
        values.append(row)
        lines.append(line)
    return values, lines


def read_targets(path: Path, deg: bool) -> Targets:
    """The targets of a file (see the module docstring); ``deg``: roll, pitch and yaw in degrees."""
    from ..io.batch_files import read_npy
    from ..kinematics.transforms import matrix_from_quat_xyzw, matrix_from_xyz_rpy

    lines: list[int] = []
    if path.suffix == ".npy":
        A = read_npy(path, "targets file")
        if A.ndim == 0 or A.shape[0] == 0:
            raise ParseError("no targets in the file", str(path))
        A = A.reshape(len(A), -1) if A.ndim == 3 else np.atleast_2d(A)
    elif path.suffix in (".csv", ".jsonl", ".json"):
        rows, lines = _csv_rows(path) if path.suffix == ".csv" else _jsonl_rows(path)
        if not rows:
            raise ParseError("no targets in the file", str(path))
        A = np.array(rows, dtype=float).reshape(len(rows), -1)
    else:
        raise UsageError(f"--input {path}: expected a .csv, .npy or .jsonl file")
    if A.shape[0] == 0:
        raise ParseError("no targets in the file", str(path))
    width = A.shape[1] if A.ndim == 2 else 0
    if A.ndim != 2 or width not in _BY_WIDTH:
        raise ParseError(f"{width} values a row; expected 16 (matrix), 6 (x y z roll pitch yaw), 7 (x y z qx qy "
                         "qz qw) or 3 (x y z)", str(path), lines[0] if lines else None)
    bad = np.argwhere(~np.isfinite(A))
    if len(bad):
        r = int(bad[0][0])
        raise ParseError(f"target {r + 1}: a value is not finite", str(path), lines[r] if lines else None)
    if width == 16:
        return Targets(A.reshape(-1, 4, 4), False, lines, None)
    T = np.broadcast_to(np.eye(4), (len(A), 4, 4)).copy()
    T[:, :3, 3] = A[:, :3]
    rpy = None
    if width == 6:
        rpy = A[:, 3:].copy()
        radians = np.radians(rpy) if deg else rpy
        T[:, :3, :3] = [matrix_from_xyz_rpy((0, 0, 0), r)[:3, :3] for r in radians]
    elif width == 7:
        scale = np.abs(A[:, 3:]).max(axis=1)  # normalised in two steps: 1e300 components do not overflow
        if np.any(scale == 0):
            r = int(np.argmax(scale == 0))
            raise ParseError(f"target {r + 1}: a zero quaternion", str(path), lines[r] if lines else None)
        Q = A[:, 3:] / scale[:, None]
        Q /= np.linalg.norm(Q, axis=1)[:, None]
        T[:, :3, :3] = [matrix_from_quat_xyzw(tuple(qq)) for qq in Q]
    return Targets(T, width == 3, lines, rpy)


def rpy_notes(targets: Targets, deg: bool) -> list[str]:
    """A note when roll, pitch or yaw of some target is above 2 pi and angles are radians."""
    from ..io.joint_values import TWO_PI

    if deg or targets.rpy is None:
        return []
    big = np.any(np.abs(targets.rpy) > TWO_PI + 1e-9, axis=1)
    if not big.any():
        return []
    r = int(np.argmax(big))
    value = targets.rpy[r][np.argmax(np.abs(targets.rpy[r]))]
    return [f"{int(big.sum())} of {len(big)} targets have a roll, pitch or yaw above 2 pi (first: "
            f"{targets.row_name(r)}, {value:.6g}); the angles are read as radians and look like degrees: pass --deg"]
