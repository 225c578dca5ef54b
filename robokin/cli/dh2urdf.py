"""``robokin dh2urdf TABLE [-o OUT]``: a DH table as URDF (stdout without -o)."""

from __future__ import annotations

import sys
from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from ._common import FollowSymlinksOpt, UsageError


class ConventionOpt(str, Enum):
    standard = "standard"
    modified = "modified"


TableArg = Annotated[Path, typer.Argument(help="DH table (.dh.yaml, .dh.yml, .dh.toml, .dh.csv).",
                                          show_default=False)]
ConventionOption = Annotated[ConventionOpt | None, typer.Option(
    "--convention", help="DH convention; required for CSV, must agree with the table otherwise.")]
UnitsOption = Annotated[str | None, typer.Option(
    "--units", help="Units of the table, e.g. 'mm,deg' (default m, rad); for CSV tables.")]


def dh2urdf(
    table: TableArg,
    output: Annotated[Path | None, typer.Option("--output", "-o", help="The URDF to write (atomically); "
                                                "stdout without it.")] = None,
    visual: Annotated[bool, typer.Option("--visual", help="Add simple geometry: a cylinder along each "
                                         "joint axis and one between consecutive frames.")] = False,
    default_mass: Annotated[float | None, typer.Option(
        "--default-mass", help="Placeholder mass (kg) for links whose row gives none, so that simulators "
        "load the URDF (default 1 kg); 0 for no inertial (kinematics only).", show_default=False)] = None,
    convention: ConventionOption = None,
    units: UnitsOption = None,
    follow_symlinks: FollowSymlinksOpt = False,
) -> None:
    """Write the URDF of a DH table: its FK from the base link to the tool link equals the table's
    (base @ A_1 ... A_n @ tool) for every configuration."""
    from ..dh.urdf_text import urdf_text_from_dh
    from ..io.dh import read_dh_table

    if output is not None and output.suffix not in (".urdf", ".xml"):
        raise UsageError(f"-o {output}: expected a .urdf file")
    if default_mass is not None and not default_mass >= 0:
        raise UsageError(f"--default-mass {default_mass:g}: must be >= 0")
    dh = read_dh_table(table, convention=convention.value if convention else None, units=units)
    if dh.name is None:
        from dataclasses import replace

        from ..io.dh import _stem

        dh = replace(dh, name=_stem(str(table)))
    from ..dh.urdf_text import PLACEHOLDER_MASS

    mass = PLACEHOLDER_MASS if default_mass is None else (default_mass or None)
    text = urdf_text_from_dh(dh, visual=visual, source_path=str(table), default_mass=mass)
    if output is None:
        sys.stdout.write(text)
        return
    from ..io.atomic import atomic_write_text

    atomic_write_text(output, text, protect=[table])
    typer.echo(f"wrote {output}", err=True)


def register(app: typer.Typer) -> None:
    app.command("dh2urdf")(dh2urdf)
