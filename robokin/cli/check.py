"""``robokin check PATH...``: lint URDF, xacro files and DH tables, for people and for CI."""

from __future__ import annotations

import os
import sys
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from ..text import printable
from ._common import PackagePathOpt, XacroArgOpt, parse_xacro_args


class CheckFormat(str, Enum):
    text = "text"
    concise = "concise"
    json = "json"
    github = "github"
    sarif = "sarif"


class Target(str, Enum):
    mujoco = "mujoco"
    gazebo = "gazebo"
    drake = "drake"
    pinocchio = "pinocchio"


def _codes(values: list[str] | None) -> list[str] | None:
    """['IN,JL02', 'SC'] -> ['IN', 'JL02', 'SC']; None stays None (not given)."""
    if values is None:
        return None
    return [c.strip() for v in values for c in v.split(",") if c.strip()]


def _auto_format(fmt: CheckFormat | None) -> CheckFormat:
    if fmt is not None:
        return fmt
    return CheckFormat.github if os.environ.get("GITHUB_ACTIONS") == "true" else CheckFormat.text


def check(
    paths: Annotated[list[Path], typer.Argument(help="Files and folders (searched for *.urdf, *.xacro, *.dh.*).",
                                                show_default=False)],
    format: Annotated[CheckFormat | None, typer.Option(
        "--format", "-f", help="Output format (default: text; github when GITHUB_ACTIONS=true).")] = None,
    strict: Annotated[bool | None, typer.Option(
        "--strict/--no-strict", help="Warnings fail the check too (exit 1).", show_default=False)] = None,
    select: Annotated[list[str] | None, typer.Option(
        "--select", help="Rules to run: codes, groups (IN) or names, comma-separated, repeatable.")] = None,
    ignore: Annotated[list[str] | None, typer.Option(
        "--ignore", help="Rules to skip: codes, groups or names, comma-separated, repeatable.")] = None,
    target: Annotated[Target | None, typer.Option(
        "--target", help="Consumer whose severities apply.")] = None,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    config: Annotated[Path | None, typer.Option(
        "--config", help="Use this robokin.toml / pyproject.toml for every path instead of the search upward.")] = None,
    force_exclude: Annotated[bool | None, typer.Option(
        "--force-exclude/--no-force-exclude",
        help="Apply the configuration's exclude to files named on the command line too (pre-commit).",
        show_default=False)] = None,
) -> None:
    """Check robot descriptions: every problem of every file in one pass.

    Exit 0: no errors; 1: errors (or warnings with --strict); 2: usage or configuration error,
    or a path with nothing to check. `robokin rules --config` documents the configuration keys.
    """
    from ..checks.engine import check_paths
    from ..checks.formats import format_report

    report = check_paths(
        [str(p) for p in paths], select=_codes(select), ignore=_codes(ignore), strict=strict,
        target=target.value if target else None,
        package_paths=tuple(str(p) for p in package_path or ()),
        xacro_args=parse_xacro_args(arg), config=config, force_exclude=force_exclude)
    for note in report.notes:
        typer.echo(f"robokin: warning: {printable(note)}", err=True)
    fmt = _auto_format(format)
    if fmt is CheckFormat.text:
        from ._check_text import render_text
        from ._common import console

        render_text(report, console())
    else:
        sys.stdout.write(format_report(report, fmt.value))
        sys.stdout.flush()
    raise typer.Exit(report.exit_code)


def register(app: typer.Typer) -> None:
    app.command("check")(check)
