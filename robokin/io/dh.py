"""Read DH tables: ``.dh.yaml`` / ``.dh.yml``, ``.dh.toml`` and ``.dh.csv``.

YAML and TOML hold the table of CONTRACT.md (``convention``, ``units``, ``base``, ``tool``,
``joints``); the CSV form has a header row with the row keys (``type,a,alpha,d,theta,...``), one
joint a line (``#`` lines are comments), and takes convention and units from the arguments.
See :mod:`robokin.dh.parse` for what is checked.
"""

from __future__ import annotations

import csv
import io
import os
import re
from typing import Any

from ..dh.parse import table_from_mapping
from ..dh.table import DHConvention, DHTable
from ..errors import ParseError
from ..model import Robot

__all__ = ["load_dh", "read_dh_table", "read_dh_text", "DH_SUFFIXES"]

DH_SUFFIXES = (".dh.yaml", ".dh.yml", ".dh.toml", ".dh.csv")


def _kind(path: str) -> str:
    lower = path.lower()
    for suffix in DH_SUFFIXES:
        if lower.endswith(suffix):
            return suffix.rsplit(".", 1)[1].replace("yml", "yaml")
    raise ParseError(f"not a DH table (expected one of {', '.join(DH_SUFFIXES)})", path)


def _yaml(text: str, path: str | None) -> tuple[Any, list[int | None]]:
    import yaml

    try:
        loader = yaml.SafeLoader(text)
        try:
            node = loader.get_single_node()
            data = loader.construct_document(node) if node is not None else None
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        reason = " ".join(str(getattr(exc, "problem", None) or exc).split())
        raise ParseError(f"invalid YAML: {reason}", path, mark.line + 1 if mark else None,
                         mark.column + 1 if mark else None) from None
    lines: list[int | None] = []
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            if getattr(key, "value", None) == "joints" and isinstance(value, yaml.SequenceNode):
                lines = [item.start_mark.line + 1 for item in value.value]
    return data, lines


def _toml(text: str, path: str | None) -> tuple[Any, list[int | None]]:
    import tomllib

    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParseError(f"invalid TOML: {exc}", path) from None
    headers = [i for i, line in enumerate(text.splitlines(), 1) if re.match(r"\s*\[\[\s*joints\s*\]\]", line)]
    rows = data.get("joints") if isinstance(data, dict) else None
    lines: list[int | None] = headers if isinstance(rows, list) and len(headers) == len(rows) else []
    return data, lines


def _csv(text: str, path: str | None) -> tuple[Any, list[int | None]]:
    numbered = [(i, line) for i, line in enumerate(text.splitlines(), 1)
                if line.strip() and not line.lstrip().startswith("#")]
    if not numbered:
        raise ParseError("empty CSV table: expected a header row such as type,a,alpha,d,theta", path)
    reader = csv.reader(io.StringIO("\n".join(line for _, line in numbered)), skipinitialspace=True)
    records = list(reader)
    header = [h.strip() for h in records[0]]
    rows: list[dict[str, str]] = []
    for (line, _), record in zip(numbered[1:], records[1:]):
        if len(record) > len(header):
            raise ParseError(f"row {len(rows) + 1}: {len(record)} values for {len(header)} columns",
                             path, line)
        rows.append({k: v.strip() for k, v in zip(header, record)})
    return {"joints": rows}, [line for line, _ in numbered[1:]]


def read_dh_text(text: str, kind: str, *, path: str | None = None,
                 convention: DHConvention | str | None = None, units: Any = None) -> DHTable:
    """A table from text; ``kind`` is "yaml", "toml" or "csv"."""
    reader = {"yaml": _yaml, "toml": _toml, "csv": _csv}[kind]
    data, lines = reader(text, path)
    return table_from_mapping(data, path=path, convention=convention, units=units, row_lines=lines)


def read_dh_table(path: str | os.PathLike[str], *, convention: DHConvention | str | None = None,
                  units: Any = None) -> DHTable:
    """Read a DH table file into SI units.

    Args:
        path: a ``.dh.yaml``, ``.dh.yml``, ``.dh.toml`` or ``.dh.csv`` file.
        convention: "standard" or "modified"; required for CSV, optional (must agree) otherwise.
        units: e.g. "mm,deg" or {"length": "mm", "angle": "deg"}; default m and rad.

    Raises:
        ParseError: unreadable file or a bad table (with row number and line where known).
    """
    name = os.fspath(path)
    kind = _kind(name)
    try:
        with open(name, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as exc:
        raise ParseError(f"cannot read: {exc.strerror}", name) from None
    except UnicodeDecodeError:
        raise ParseError("not UTF-8 text", name) from None
    return read_dh_text(text, kind, path=name, convention=convention, units=units)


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
