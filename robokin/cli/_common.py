"""Options and helpers shared by the commands: loading, --arg parsing, JSON and console output."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ..errors import RobokinError
from ..text import printable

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
StrictOpt = Annotated[bool, typer.Option(
    "--strict", help="Joint values outside their limits, and angles above 2 pi without --deg, are errors "
                     "instead of warnings.")]
#: Every command that writes a file takes it; app.py applies it (robokin.io.atomic.following_symlinks)
FollowSymlinksOpt = Annotated[bool, typer.Option(
    "--follow-symlinks", help="Write through an output path that is a symbolic link or passes through one "
                              "below the current folder (refused without it).")]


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


#: what a command computes -> the problem scopes that make it refuse the file
_REFUSED_SCOPES = {
    "kinematics": ("hostile", "kinematics"),   # fk, ik, info, workspace, urdf2dh, tree text/json
    "structure": ("hostile",),                 # names and references only: tree's urdfdom/dot/mermaid, convert
}


def load_robot(path: Path, package_paths: list[Path] | None = None, xacro_args: list[str] | None = None,
               allow_eval: bool = False, computes: str = "kinematics") -> Robot:
    """Load a description for a command: every file urdfdom reads loads.

    The file is read leniently. A problem that touches what the command computes (``computes``:
    ``"kinematics"``, a joint's origin, axis, parent, child, limits or mimic; ``"structure"``,
    names and references, which no value problem touches) refuses the file: a RobokinError at
    file:line:column (exit 2), as does hostile input. Every other problem is one warning line on
    stderr, ``file:line:col: warning: ...``, once per distinct message; the value it concerns reads
    as absent and is kept as written (``convert`` writes it back).
    """
    from ..errors import ParseError
    from ..io import load

    problems: list[Any] = []
    robot = load(str(path), package_paths=tuple(str(p) for p in package_paths or ()),
                 xacro_args=parse_xacro_args(xacro_args), allow_eval=allow_eval, problems=problems)
    refused = _REFUSED_SCOPES[computes]
    for p in problems:
        if getattr(p, "scope", "description") in refused:
            sp = p.span
            raise ParseError(p.message, str(path), (sp.line or None) if sp else None,
                             (sp.column or None) if sp else None, kind=p.kind)
    warn_problems(str(path), problems)
    return robot


def warn_problems(path: str, problems: list[Any]) -> None:
    """One ``file:line:col: warning: message`` line on stderr per distinct problem message (the
    first place it occurs; ``(N times)`` when it recurs)."""
    counts: dict[str, int] = {}
    first: dict[str, Any] = {}
    for p in problems:
        counts[p.message] = counts.get(p.message, 0) + 1
        first.setdefault(p.message, p)
    for message, p in first.items():
        sp = p.span
        where = path
        if sp is not None and sp.line:
            where += f":{sp.line}" + (f":{sp.column}" if sp.column else "")
        times = f" ({counts[message]} times)" if counts[message] > 1 else ""
        typer.echo(printable(f"{where}: warning: {message}{times}"), err=True)


def shown(text: object) -> str:
    """A name or path from the input for rich markup: control characters escaped
    (:func:`robokin.text.printable`), then rich's markup characters."""
    from rich.markup import escape

    return escape(printable(text))


def report_notes(notes: list[str], *, strict: bool, source: str | None = None) -> None:
    """Print each note as ``robokin: warning: [SOURCE: ]NOTE`` on stderr; with ``strict`` the first
    one is the error instead (exit 2), with the number of the others."""
    prefix = f"{source}: " if source else ""
    if strict and notes:
        more = f" (and {len(notes) - 1} more)" if len(notes) > 1 else ""
        raise UsageError(f"{prefix}{notes[0]}{more}; an error because of --strict")
    for note in notes:
        typer.echo(printable(f"robokin: warning: {prefix}{note}"), err=True)


def fmt_duration(seconds: float) -> str:
    """A wall time for people: ``0.42 ms``, ``15.7 ms``, ``157 ms``, ``1.57 s``, ``157 s``, never an exponent."""
    if not math.isfinite(seconds) or seconds < 0:
        return "-"
    ms = seconds * 1e3
    for limit, digits in ((9.995, 2), (99.95, 1), (999.5, 0)):  # the rounded value stays below the next unit
        if ms < limit:
            return f"{ms:.{digits}f} ms"
    for limit, digits in ((9.995, 2), (99.95, 1)):
        if seconds < limit:
            return f"{seconds:.{digits}f} s"
    return f"{seconds:.0f} s"


def console() -> Console:
    """stdout console. When stdout is not a terminal (a pipe, a file, grep) lines are never
    wrapped, so that each finding or row stays one line, and tables are laid out for 200
    columns unless COLUMNS says otherwise."""
    import os

    from rich.console import Console

    tty = sys.stdout.isatty()
    width = None if tty or os.environ.get("COLUMNS") else 200
    return Console(highlight=False, soft_wrap=not tty, width=width)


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
    """Print one JSON document (non-finite floats become null) on stdout, valid UTF-8 whatever
    the file names hold (:func:`robokin.text.utf8_safe_data`)."""
    from ..text import utf8_safe_data

    sys.stdout.write(dumps(utf8_safe_data(_jsonable(obj))) + "\n")


def fmt_num(x: float | None, digits: int = 6) -> str:
    """A compact number for tables: 0.43180, -1.5708, 1e-12 -> 0."""
    if x is None:
        return "-"
    if abs(x) < 10 ** -(digits + 3):
        x = 0.0
    return f"{x:.{digits}g}"
