"""``robokin convert FILE -o OUT.urdf``: write the model as URDF."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ._common import AllowEvalOpt, FileArg, FollowSymlinksOpt, PackagePathOpt, UsageError, XacroArgOpt, load_robot


def convert(
    file: FileArg,
    output: Annotated[Path, typer.Option("--output", "-o", help="The URDF to write (atomically).")],
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
    follow_symlinks: FollowSymlinksOpt = False,
) -> None:
    """Write FILE as URDF: a lossless round trip of a URDF, the safe expansion of a xacro file, or
    the URDF of a DH table. On failure OUT is left untouched."""
    from ..io import urdf_from_robot
    from ..io.atomic import atomic_write_text

    if output.suffix not in (".urdf", ".xml"):
        raise UsageError(f"-o {output}: expected a .urdf file")
    robot = load_robot(file, package_path, arg, allow_eval, computes="structure")  # bad values are kept as written
    if robot.source_format == "dh":  # the same document as dh2urdf: header, placeholder masses
        from ..dh.urdf_text import urdf_text_from_dh

        text = urdf_text_from_dh(robot.metadata["dh_table"], source_path=str(file))
    else:
        text = urdf_from_robot(robot)
    atomic_write_text(output, text, protect=[file])
    typer.echo(f"wrote {output}", err=True)


def register(app: typer.Typer) -> None:
    app.command("convert")(convert)
