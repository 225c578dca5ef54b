"""Read DH tables: ``.dh.yaml`` / ``.dh.yml``, ``.dh.toml`` and ``.dh.csv``.

YAML and TOML hold the table of CONTRACT.md (``convention``, ``units``, ``base``, ``tool``,
``joints``); the CSV form has a header row with the row keys (``type,a,alpha,d,theta,...``), one
joint a line (``#`` lines are comments), and takes convention and units from the arguments.
See :mod:`robokin.dh.parse` for what is checked.
"""

from __future__ import annotations

import csv
import functools
import io
import os
import re
import stat
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ..dh.parse import TOP_KEYS, table_from_mapping
from ..dh.table import DHConvention, DHTable
from ..errors import ParseError
from ..model import Robot
from .bounded import read_bounded_text

__all__ = ["load_dh", "read_dh_table", "read_dh_text", "read_dh_document", "parse_dh_text", "DHDocument",
           "DH_SUFFIXES", "MAX_BYTES"]

DH_SUFFIXES = (".dh.yaml", ".dh.yml", ".dh.toml", ".dh.csv")
#: size of a DH table file (a table has at most robokin.dh.parse.MAX_ROWS rows)
MAX_BYTES = 1 << 20


def _kind(path: str) -> str:
    lower = path.lower()
    for suffix in DH_SUFFIXES:
        if lower.endswith(suffix):
            return suffix.rsplit(".", 1)[1].replace("yml", "yaml")
    raise ParseError(f"not a DH table (expected one of {', '.join(DH_SUFFIXES)})", path)


@dataclass(frozen=True)
class DHDocument:
    """A DH table file as parsed, before validation.

    Attributes:
        data: the mapping as written (CSV: ``{"joints": [row, ...]}``); never modified by readers.
        form: ``"yaml"``, ``"toml"`` or ``"csv"``.
        row_lines: the 1-based line of each row of ``joints``, where known (else empty).
        key_lines: top-level key -> 1-based line.
    """

    data: Any
    form: str
    row_lines: tuple[int | None, ...] = ()
    key_lines: Mapping[str, int] = field(default_factory=dict)


def _yaml(text: str, path: str | None) -> DHDocument:
    from .safe_yaml import load_yaml

    doc = load_yaml(text, path, what="DH table")
    rows = doc.data.get("joints") if isinstance(doc.data, dict) else None
    lines = tuple(doc.line("joints", i) for i in range(len(rows))) if isinstance(rows, list) else ()
    keys = {k: doc.line(k) for k in doc.data if isinstance(k, str)} if isinstance(doc.data, dict) else {}
    return DHDocument(doc.data, "yaml", lines, keys)  # type: ignore[arg-type]


def _toml(text: str, path: str | None) -> DHDocument:
    from .safe_toml import load_toml

    data = load_toml(text, path, what="DH table")
    lines = text.splitlines()
    heads = [i for i, line in enumerate(lines, 1) if re.match(r"\s*\[\[\s*joints\s*\]\]", line)]
    rows = data.get("joints")
    keys: dict[str, int] = {}
    for i, line in enumerate(lines, 1):
        m = re.match(r"\s*([A-Za-z_]+)\s*=", line)
        if m and m.group(1) in TOP_KEYS and m.group(1) not in keys:
            keys[m.group(1)] = i
    return DHDocument(data, "toml", tuple(heads) if isinstance(rows, list) and len(heads) == len(rows) else (), keys)


def _csv(text: str, path: str | None) -> DHDocument:
    numbered = [(i, line) for i, line in enumerate(text.splitlines(), 1)
                if line.strip() and not line.lstrip().startswith("#")]
    if not numbered:
        raise ParseError("empty CSV table: expected a header row such as type,a,alpha,d,theta", path)
    reader = csv.reader(io.StringIO("\n".join(line for _, line in numbered)), skipinitialspace=True)
    try:
        records = list(reader)
    except csv.Error as exc:
        raise ParseError(f"not a readable CSV row: {exc}", path, numbered[min(reader.line_num, len(numbered)) - 1][0]
                         ) from None
    header = [h.strip() for h in records[0]]
    rows: list[dict[str, str]] = []
    for (line, _), record in zip(numbered[1:], records[1:]):
        if len(record) > len(header):
            raise ParseError(f"row {len(rows) + 1}: {len(record)} values for {len(header)} columns",
                             path, line)
        rows.append({k: v.strip() for k, v in zip(header, record)})
    return DHDocument({"joints": rows}, "csv", tuple(line for line, _ in numbered[1:]), {})


def parse_dh_text(text: str, kind: str, path: str | None = None) -> DHDocument:
    """The document of a table's text; ``kind`` is "yaml", "toml" or "csv" (hardened parsers:
    :mod:`.safe_yaml`, :mod:`.safe_toml`)."""
    return {"yaml": _yaml, "toml": _toml, "csv": _csv}[kind](text, path)


def read_dh_text(text: str, kind: str, *, path: str | None = None,
                 convention: DHConvention | str | None = None, units: Any = None) -> DHTable:
    """A table from text; ``kind`` is "yaml", "toml" or "csv"."""
    doc = parse_dh_text(text, kind, path)
    return table_from_mapping(doc.data, path=path, convention=convention, units=units, row_lines=doc.row_lines)


@functools.lru_cache(maxsize=64)
def _document_cached(name: str, _fingerprint: tuple) -> DHDocument | ParseError:
    """The document, or the error it gives (remembered too, so a refused file is parsed once)."""
    try:
        return parse_dh_text(read_bounded_text(name, MAX_BYTES, what="DH table"), _kind(name), name)
    except ParseError as exc:
        return exc


def read_dh_document(path: str | os.PathLike[str]) -> DHDocument:
    """The parsed document of a DH table file, parsed once per version of the file (the reader and
    ``check``'s DH rules share it): a regular file of at most MAX_BYTES.

    Raises:
        ParseError: unreadable, over the cap, or not YAML / TOML / CSV (with the line).
    """
    name = os.fspath(path)
    kind = _kind(name)
    try:
        st = os.stat(name)
    except OSError:
        st = None
    if st is None or not stat.S_ISREG(st.st_mode):
        return parse_dh_text(read_bounded_text(name, MAX_BYTES, what="DH table"), kind, name)  # raises
    found = _document_cached(name, (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns))
    if isinstance(found, ParseError):
        raise ParseError(found.reason, found.path, found.line, found.column, kind=found.kind)
    return found


def read_dh_table(path: str | os.PathLike[str], *, convention: DHConvention | str | None = None,
                  units: Any = None) -> DHTable:
    """Read a DH table file into SI units.

    Args:
        path: a ``.dh.yaml``, ``.dh.yml``, ``.dh.toml`` or ``.dh.csv`` file (at most 1 MiB).
        convention: "standard" or "modified"; required for CSV, optional (must agree) otherwise.
        units: e.g. "mm,deg" or {"length": "mm", "angle": "deg"}; default m and rad.

    Raises:
        ParseError: unreadable file or a bad table (with row number and line where known).
    """
    name = os.fspath(path)
    doc = read_dh_document(name)
    return table_from_mapping(doc.data, path=name, convention=convention, units=units, row_lines=doc.row_lines)


def _stem(path: str) -> str:
    base = os.path.basename(path)
    for suffix in DH_SUFFIXES:
        if base.lower().endswith(suffix):
            return base[: -len(suffix)]
    return base


def load_dh(path: str | os.PathLike[str], *, convention: DHConvention | str | None = None,
            units: Any = None, visual: bool = False) -> Robot:
    """Read a DH table as a Robot (see :func:`robokin.dh.robot_from_dh`), the table on
    ``robot.metadata["dh_table"]``."""
    from dataclasses import replace

    from ..dh.to_robot import robot_from_dh

    table = read_dh_table(path, convention=convention, units=units)
    if table.name is None:
        table = replace(table, name=_stem(os.fspath(path)))
    return robot_from_dh(table, visual=visual, source=os.fspath(path))
