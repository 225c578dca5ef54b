"""Options and helpers shared by the commands: loading, --arg parsing, JSON and console output."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ..errors import RobokinError

if TYPE_CHECKING:
    from rich.console import Console

    from ..model import Robot

PackagePathOpt = Annotated[list[Path] | None, typer.Option(
    "--package-path", help="Folder searched for package://NAME (repeatable), like ROS_PACKAGE_PATH.")]
XacroArgOpt = Annotated[list[str] | None, typer.Option(
    "--arg", help="xacro argument name:=value (repeatable).")]
AllowEvalOpt = Annotated[bool, typer.Option(
    "--allow-eval", help="Let xacro's $(eval ...) run (whitelisted, sandboxed; trusted files only).")]
FileArg = Annotated[Path, typer.Argument(help="URDF, xacro file or DH table.", show_default=False)]


class UsageError(RobokinError):
    """A bad combination of command-line arguments."""


def parse_xacro_args(items: list[str] | None) -> dict[str, str]:
    """['a:=1', 'b:=x'] -> {'a': '1', 'b': 'x'}."""
    out: dict[str, str] = {}
    for item in items or []:
        name, sep, value = item.partition(":=")
        if not sep or not name:
            raise UsageError(f"--arg {item!r}: expected name:=value")
        out[name] = value
    return out


def load_robot(path: Path, package_paths: list[Path] | None = None, xacro_args: list[str] | None = None,
               allow_eval: bool = False) -> Robot:
    """Load a description for a command; errors become RobokinError (exit 2)."""
    from ..io import load

    return load(str(path), package_paths=tuple(str(p) for p in package_paths or ()),
                xacro_args=parse_xacro_args(xacro_args), allow_eval=allow_eval)


def console() -> Console:
    """stdout console; when stdout is not a terminal (and COLUMNS is unset) wide enough that
    tables are never truncated in a pipe or a file."""
    import os

    from rich.console import Console

    width = None if sys.stdout.isatty() or os.environ.get("COLUMNS") else 200
    return Console(highlight=False, soft_wrap=False, width=width)


def _jsonable(value: Any) -> Any:
    if isinstance(value, float):
        return value + 0.0 if math.isfinite(value) else None  # + 0.0: no "-0.0" in output
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if hasattr(value, "tolist"):
        return _jsonable(value.tolist())
    return value


def dumps(obj: Any, indent: int = 0) -> str:
    """JSON with objects indented and lists of scalars (vectors, matrix rows) on one line."""
    pad, inner = "  " * indent, "  " * (indent + 1)
    if isinstance(obj, dict):
        if not obj:
            return "{}"
        items = [f"{inner}{json.dumps(str(k))}: {dumps(v, indent + 1)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(obj, list):
        if all(not isinstance(v, (dict, list)) for v in obj) or all(
                isinstance(v, list) and all(not isinstance(x, (dict, list)) for x in v) for v in obj):
            return json.dumps(obj)
        return "[\n" + ",\n".join(inner + dumps(v, indent + 1) for v in obj) + "\n" + pad + "]"
    return json.dumps(obj)


def print_json(obj: Any) -> None:
    """Print one JSON document (non-finite floats become null) on stdout."""
    sys.stdout.write(dumps(_jsonable(obj)) + "\n")


def fmt_num(x: float | None, digits: int = 6) -> str:
    """A compact number for tables: 0.43180, -1.5708, 1e-12 -> 0."""
    if x is None:
        return "-"
    if abs(x) < 10 ** -(digits + 3):
        x = 0.0
    return f"{x:.{digits}g}"
