"""The files of a batch (``fk --input``, ``ik --input``): CSV, JSON lines and ``.npy``, read with bounds.

Each reader gives the rows with the line they start on, or one ParseError naming the file and the
line: a CSV field over csv's limit, a JSON line nested past the recursion limit, an integer of
more digits than Python converts, an ``.npy`` whose header claims more data than the file holds
(or than the cap), a structured or object ``.npy``, an ``.npz`` archive named ``.npy``. What the
rows mean (joint values, targets) is the caller's business.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from typing import Any

import numpy as np

from ..errors import ParseError
from .bounded import read_bounded, read_bounded_text, size_text

__all__ = ["MAX_TEXT_BYTES", "MAX_NPY_BYTES", "csv_rows", "jsonl_values", "read_npy", "read_batch_text",
           "is_number", "csv_text_cell", "npy_bytes"]

#: cap of a CSV or JSON-lines batch file (about a million rows of seven numbers)
MAX_TEXT_BYTES = 64 << 20
#: cap of an .npy batch file (32 M float64 values)
MAX_NPY_BYTES = 256 << 20


def read_batch_text(path: str | os.PathLike[str], what: str) -> str:
    """The text of a CSV or JSON-lines batch file (a regular file, at most MAX_TEXT_BYTES)."""
    return read_bounded_text(path, MAX_TEXT_BYTES, what=what)


def is_number(text: str) -> bool:
    """Whether ``text`` reads as a float (``float()``'s grammar)."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def csv_text_cell(text: str) -> str:
    """A name as a CSV cell that a spreadsheet shows as text: a leading ``=``, ``+``, ``-``, ``@``,
    tab or carriage return (a formula, such as ``=HYPERLINK(...)``) is prefixed with ``'``, as OWASP
    advises. For names only: numbers are written as numbers."""
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


def npy_bytes(array: np.ndarray) -> bytes:
    """``array`` in the .npy format, for an atomic write."""
    buffer = io.BytesIO()
    np.save(buffer, np.ascontiguousarray(array), allow_pickle=False)
    return buffer.getvalue()


def csv_rows(text: str, path: str | None) -> list[tuple[int, list[str]]]:
    """The non-blank rows of a CSV text as (line, cells stripped of spaces).

    Raises:
        ParseError: at the line where csv gives up (a field over its 131,072-character limit, a NUL).
    """
    reader = csv.reader(io.StringIO(text, newline=""))
    rows: list[tuple[int, list[str]]] = []
    start = 1
    try:
        for record in reader:
            cells = [c.strip() for c in record]
            if any(cells):
                rows.append((start, cells))
            start = reader.line_num + 1
    except csv.Error as exc:
        raise ParseError(f"not a readable CSV row: {exc}", path, reader.line_num or start) from None
    return rows


def jsonl_values(text: str, path: str | None) -> list[tuple[int, Any]]:
    """The JSON value of each non-blank line as (line, value).

    Raises:
        ParseError: at the line that is not JSON, nests too deeply, or holds an integer of too many digits.
    """
    out = []
    for line_no, line in enumerate(text.split("\n"), 1):
        if not line.strip():
            continue
        try:
            out.append((line_no, json.loads(line)))
        except json.JSONDecodeError as exc:
            raise ParseError(f"not JSON: {exc.msg}", path, line_no, exc.colno) from None
        except RecursionError:
            raise ParseError("the JSON value is nested too deeply", path, line_no) from None
        except ValueError as exc:  # int() refuses more than 4,300 digits
            why = "a number has too many digits" if "digits" in str(exc) else f"not JSON: {exc}"
            raise ParseError(why, path, line_no) from None
    return out


def read_npy(path: str | os.PathLike[str], what: str, max_bytes: int = MAX_NPY_BYTES) -> np.ndarray:
    """A numeric ``.npy`` array as float64, checked before anything is allocated.

    Raises:
        ParseError: not an .npy file (an .npz archive is named as such), a header numpy cannot
            read, a dtype that is not plain numbers (structured, object, strings, bool), a header
            that claims more data than the file holds, or a file over ``max_bytes``.
    """
    from numpy.lib import format as npy_format

    name = os.fspath(path)
    data = read_bounded(name, max_bytes, what=what)
    if data.startswith(b"PK\x03\x04") or data.startswith(b"PK\x05\x06"):
        raise ParseError(f"the {what} is a zip archive (an .npz?), not an .npy array", name)
    fh = io.BytesIO(data)
    try:
        version = npy_format.read_magic(fh)
        if version == (1, 0):
            shape, fortran, dtype = npy_format.read_array_header_1_0(fh)
        elif version == (2, 0):
            shape, fortran, dtype = npy_format.read_array_header_2_0(fh)
        else:
            raise ValueError(f"format version {version[0]}.{version[1]} (a structured array?) is not supported")
    except (ValueError, SyntaxError, TypeError, OverflowError) as exc:
        raise ParseError(f"not a readable .npy array: {' '.join(str(exc).split())[:200]}", name) from None
    if dtype.fields is not None or dtype.subdtype is not None or dtype.kind not in "iuf":
        raise ParseError(f"the array's dtype {str(dtype)[:80]} is not plain numbers (integers or floats)", name)
    count = math.prod(shape)
    offset = fh.tell()
    if count * dtype.itemsize != len(data) - offset:
        raise ParseError(f"the header claims shape {shape} ({count * dtype.itemsize:,} bytes of data) but the file "
                         f"holds {len(data) - offset:,} bytes after it (the limit is {size_text(max_bytes)})", name)
    array = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
    return array.reshape(shape, order="F" if fortran else "C").astype(float)
