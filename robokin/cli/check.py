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
    fix: Annotated[bool, typer.Option(
        "--fix",
        help="Apply the safe fixes in place (atomic; a file changed since it was read is not written).")] = False,
    unsafe_fixes: Annotated[bool, typer.Option(
        "--unsafe-fixes", help="With --fix or --diff: apply the unsafe fixes too (review them).")] = False,
    diff: Annotated[bool, typer.Option(
        "--diff", help="Print what --fix would change as a unified diff; write nothing (exit 1 on a change).")] = False,
    density: Annotated[float | None, typer.Option(
        "--density", help="[kg/m^3] for fixes that give a massless link a mass from its geometry (no default).",
        show_default=False)] = None,
    srdf: Annotated[Path | None, typer.Option(
        "--srdf", help="The SRDF of the self-collision rules CO01 and CO04 (default: ../srdf/NAME.srdf beside "
                       "each URDF).")] = None,
) -> None:
    """Check robot descriptions: every problem of every file in one pass.

    Exit 0: no errors; 1: errors (or warnings with --strict); 2: usage or configuration error,
    or a path with nothing to check. With --fix the exit code follows the findings that remain;
    with --diff it is 1 when there is a change. `robokin rules --config` documents the
    configuration keys, `robokin rules CODE` whether a rule can fix.
    """
    from ..checks.engine import check_paths
    from ..checks.formats import format_report
    from ..checks.rules._collision import missing_extra_note

    if density is not None and not (density > 0 and density < float("inf")):
        typer.echo(f"robokin: error: --density must be a positive number of kg/m^3, got {density:g}", err=True)
        raise typer.Exit(2)

    missing_extra_note()   # forget what an earlier run in this process skipped

    def run():  # type: ignore[no-untyped-def]
        return check_paths(
            [str(p) for p in paths], select=_codes(select), ignore=_codes(ignore), strict=strict,
            target=target.value if target else None,
            package_paths=tuple(str(p) for p in package_path or ()),
            xacro_args=parse_xacro_args(arg), config=config, force_exclude=force_exclude, density=density,
            srdf=None if srdf is None else str(srdf))

    if diff:
        from ..checks.fixes.run import diff_run

        outcome = diff_run(run, unsafe=unsafe_fixes)
        for note in outcome.report.notes:
            typer.echo(f"robokin: warning: {printable(note)}", err=True)
        sys.stdout.write(outcome.diff)
        sys.stdout.flush()
        n = outcome.report.fixed or 0
        typer.echo(f"robokin: would fix {n} finding{'s' * (n != 1)}", err=True)
        raise typer.Exit(1 if outcome.diff else outcome.report.exit_code)
    if fix:
        from ..checks.fixes.run import fix_run

        outcome = fix_run(run, unsafe=unsafe_fixes)
        report = outcome.report
        for line in outcome.refused:
            typer.echo(f"robokin: warning: {printable(line)}", err=True)
    else:
        report = run()
    for note in report.notes:
        typer.echo(f"robokin: warning: {printable(note)}", err=True)
    _collision_note(_codes(select))
    fmt = _auto_format(format)
    if fmt is CheckFormat.text:
        from ._check_text import render_text
        from ._common import console

        render_text(report, console())
    else:
        sys.stdout.write(format_report(report, fmt.value))
        sys.stdout.flush()
    raise typer.Exit(report.exit_code)


def _collision_note(select: list[str] | None) -> None:
    """A self-collision rule skipped for want of coal: an error when --select named it, else a note."""
    from ..checks.rules._collision import missing_extra_note

    note = missing_extra_note()
    if note is None:
        return
    if any(c.upper() in ("CO", "CO01", "CO04", "COLLISION-AT-DEFAULT", "SRDF-DISABLED-PAIR-COLLIDES")
           for c in select or ()):
        from ..errors import MissingDependencyError

        raise MissingDependencyError("coal", "collision", "--select " + ",".join(select or ()))
    typer.echo(f"robokin: note: {note}", err=True)


def register(app: typer.Typer) -> None:
    app.command("check")(check)
