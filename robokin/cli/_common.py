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


def load_robot(path: Path, package_paths: list[Path] | None = None, xacro_args: list[str] | None = None) -> Robot:
    """Load a description for a command; errors become RobokinError (exit 2)."""
    from ..io import load

    return load(str(path), package_paths=tuple(str(p) for p in package_paths or ()),
                xacro_args=parse_xacro_args(xacro_args))


def console() -> Console:
    from rich.console import Console

    return Console(highlight=False, soft_wrap=False)


def _jsonable(value: Any) -> Any:
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if hasattr(value, "tolist"):
        return _jsonable(value.tolist())
    return value


def print_json(obj: Any) -> None:
    """Print one JSON document (non-finite floats become null) on stdout."""
    sys.stdout.write(json.dumps(_jsonable(obj), indent=2) + "\n")


def fmt_num(x: float | None, digits: int = 6) -> str:
    """A compact number for tables: 0.43180, -1.5708, 1e-12 -> 0."""
    if x is None:
        return "-"
    if abs(x) < 10 ** -(digits + 3):
        x = 0.0
    return f"{x:.{digits}g}"
