"""``robokin plot FILE [VALUE...] -o OUT.png|OUT.svg``: the kinematic skeleton at a configuration."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ._common import (
    AllowEvalOpt,
    FileArg,
    FollowSymlinksOpt,
    PackagePathOpt,
    StrictOpt,
    UsageError,
    XacroArgOpt,
    load_robot,
)
from ._configuration import DefaultOpt, SrdfOpt, StateOpt, srdf_state


def parse_view(text: str) -> tuple[float, float]:
    """'30,20' or '30 20' (azimuth, elevation in degrees) -> (30.0, 20.0)."""
    parts = text.replace(",", " ").split()
    try:
        azim, elev = (float(p) for p in parts)
    except ValueError:
        raise UsageError(f"--view {text!r}: expected AZIMUTH,ELEVATION in degrees, e.g. --view -60,25") from None
    return azim, elev


def plot(
    file: FileArg,
    values: Annotated[list[str] | None, typer.Argument(
        help="Joint values in tree order: all of them (or --default for the rest); none: the zero configuration.",
        show_default=False)] = None,
    output: Annotated[Path, typer.Option("--output", "-o", help="The picture: OUT.png or OUT.svg.",
                                         show_default=False)] = ...,  # type: ignore[assignment]
    joint: Annotated[list[str] | None, typer.Option("--joint", "-j", help="NAME=VALUE (repeatable).")] = None,
    default: DefaultOpt = None,
    state: StateOpt = None,
    srdf: SrdfOpt = None,
    deg: Annotated[bool, typer.Option("--deg", help="Joint angles in degrees.")] = False,
    strict: StrictOpt = False,
    base: Annotated[str | None, typer.Option("--base", help="Draw in this link's frame.")] = None,
    frames: Annotated[list[str] | None, typer.Option(
        "--frames", help="Link whose frame to draw (repeatable; 'all' for every link). "
                         "Default: root and leaves; every link for a DH table.")] = None,
    view: Annotated[str, typer.Option("--view", help="Camera AZIMUTH,ELEVATION (deg).")] = "-60,25",
    labels: Annotated[bool, typer.Option("--labels/--no-labels", help="Name the drawn frames.")] = True,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
    follow_symlinks: FollowSymlinksOpt = False,
) -> None:
    """Draw the kinematic skeleton: links as segments from joint to joint, joint axes as arrows,
    frames of the named links; equal axis scaling, a choosable 3-D view."""
    from ..analysis.plot_skeleton import plot_skeleton
    from ._configuration import configuration

    if output.suffix.lower() not in (".png", ".svg"):
        raise UsageError(f"--output {output}: expected a .png or .svg file")
    azim_elev = parse_view(view)
    robot = load_robot(file, package_path, arg, allow_eval)
    cr = robot.compiled
    if base is not None and base not in cr.link_index:
        from ..errors import UnknownNameError

        raise UnknownNameError("link", base, cr.link_names)
    q = configuration(cr, list(values or []), list(joint or []), deg, default, strict,
                      state=srdf_state(file, srdf, state, robot))
    plot_skeleton(robot, q, output, base=base, frames=frames, view=azim_elev, labels=labels, protect=[str(file)])


def register(app: typer.Typer) -> None:
    # negative joint values are values, not options
    app.command("plot", context_settings={"ignore_unknown_options": True})(plot)
