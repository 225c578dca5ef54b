"""``robokin workspace FILE --tip LINK``: reachable (and dexterous) workspace, its figures, map and picture."""

from __future__ import annotations

import math
import sys
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ._common import (
    AllowEvalOpt,
    FileArg,
    FollowSymlinksOpt,
    PackagePathOpt,
    UsageError,
    XacroArgOpt,
    console,
    fmt_num,
    load_robot,
    print_json,
)

if TYPE_CHECKING:
    from ..analysis.workspace import Workspace
    from ..kinematics import CompiledRobot


class WorkspaceFormat(str, Enum):
    text = "text"
    json = "json"


class ColorBy(str, Enum):
    auto = "auto"
    share = "share"
    manipulability = "manipulability"
    count = "count"


def parse_count(text: str, what: str) -> int:
    """'1000000', '1_000_000' or '1e6' -> 1000000; anything else is a usage error."""
    try:
        value = float(text.replace("_", ""))
    except ValueError:
        raise UsageError(f"{what} {text!r} is not a number") from None
    if not math.isfinite(value) or value != int(value) or value < 1:
        raise UsageError(f"{what} {text!r} must be a positive whole number")
    return int(value)


def parse_limits(items: list[str] | None, cr: CompiledRobot, deg: bool) -> dict[str, tuple[float, float]]:
    """['slider=0:0.5', 'j1=-90:90'] -> {'slider': (0.0, 0.5), 'j1': (-pi/2, pi/2) with --deg}."""
    out: dict[str, tuple[float, float]] = {}
    for item in items or []:
        name, sep, rng = item.partition("=")
        lo, sep2, hi = rng.partition(":")
        if not sep or not sep2:
            raise UsageError(f"--limit {item!r}: expected NAME=LOWER:UPPER")
        if name not in cr.joint_names:
            from ..errors import UnknownNameError

            raise UnknownNameError("joint variable", name, cr.joint_names)
        try:
            a, b = float(lo), float(hi)
        except ValueError:
            raise UsageError(f"--limit {item!r}: LOWER and UPPER must be numbers") from None
        if deg and cr.angular[cr.joint_names.index(name)]:
            a, b = math.radians(a), math.radians(b)
        out[name] = (a, b)
    return out


def workspace(
    file: FileArg,
    tip: Annotated[str, typer.Option("--tip", help="The link whose workspace is sampled.", show_default=False)],
    base: Annotated[str | None, typer.Option("--base", help="Express positions in this link's frame.")] = None,
    samples: Annotated[str | None, typer.Option(
        "--samples", "-n", help="Configurations to sample, at most 1e10 (default 1e6; fewer on chains of more than 30 "
                                "joints).", show_default=False)] = None,
    voxel: Annotated[float | None, typer.Option(
        "--voxel", help="Voxel edge (m); default: the reach over 20 (over 50 for a planar arm).")] = None,
    plot: Annotated[Path | None, typer.Option("--plot", help="Write a picture: OUT.png or OUT.svg.")] = None,
    format: Annotated[WorkspaceFormat, typer.Option("--format", "-f")] = WorkspaceFormat.text,
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Write the voxel grid (counts, share, manipulability) as map.npz.")] = None,
    dexterous: Annotated[bool, typer.Option(
        "--dexterous", help="Also the reachability map and dexterous volume (batch IK per voxel).")] = False,
    orientations: Annotated[int, typer.Option(
        "--orientations", "-k", help="Orientations tested per voxel with --dexterous.")] = 50,
    solver: Annotated[str, typer.Option("--solver", help="IK solver for --dexterous.")] = "auto",
    ik_attempts: Annotated[int, typer.Option(
        "--ik-attempts", help="IK attempts per target with --dexterous (more: fewer reachable poses missed).")] = 50,
    random_state: Annotated[int, typer.Option("--random-state", help="Seed of the samples.")] = 0,
    limit: Annotated[list[str] | None, typer.Option(
        "--limit", help="Sampling range NAME=LOWER:UPPER replacing the joint's limits (repeatable).")] = None,
    deg: Annotated[bool, typer.Option("--deg", help="Angles of --limit in degrees.")] = False,
    manipulability_share: Annotated[float, typer.Option(
        "--manipulability-share", help="Share of samples whose manipulability is computed (0: none).")] = 0.125,
    color: Annotated[ColorBy, typer.Option(
        "--color", help="Colour of --plot: share (with --dexterous), manipulability or sample count.")] = ColorBy.auto,
    dask: Annotated[str | None, typer.Option("--dask", help="Run on the Dask scheduler at this address.")] = None,
    workers: Annotated[int | None, typer.Option("--workers", help="Run on a local Dask cluster of N workers.")] = None,
    collision_free: Annotated[bool, typer.Option(
        "--collision-free", help="Drop the samples in which the robot collides with itself (pairs the SRDF "
                                 "disables, and adjacent links, are not checked); needs robokin[collision].")] = False,
    srdf: Annotated[Path | None, typer.Option(
        "--srdf", help="The SRDF for --collision-free (default: ../srdf/NAME.srdf beside a URDF).")] = None,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
    follow_symlinks: FollowSymlinksOpt = False,
) -> None:
    """Reachable workspace of a tip link from random configurations within the limits: bounds, reach,
    volume with its uncertainty; --dexterous adds the reachability map by batch IK."""
    from ..analysis.distributed import open_client
    from ..analysis.workspace import workspace as run

    n = parse_count(samples, "--samples") if samples is not None else None
    for out_path, suffixes, flag in ((plot, (".png", ".svg"), "--plot"), (output, (".npz",), "--output")):
        if out_path is not None and out_path.suffix.lower() not in suffixes:
            raise UsageError(f"{flag} {out_path}: expected a {' or '.join(suffixes)} file")
    robot = load_robot(file, package_path, arg, allow_eval)
    cr = robot.compiled
    for name in [tip, *([base] if base else [])]:
        if name not in cr.link_index:
            from ..errors import UnknownNameError

            raise UnknownNameError("link", name, cr.link_names)
    limits = parse_limits(limit, cr, deg)
    protect = [str(file)]
    step = None
    if collision_free:
        from ..ik.collision_step import collision_step
        from ..io.srdf_groups import srdf_for

        step = collision_step(robot, srdf=srdf_for(file, srdf), package_paths=[str(p) for p in package_path or ()])
    with open_client(dask, workers) as client, progress_bar() as progress:
        ws = run(robot, tip, base=base, samples=n, voxel=voxel, random_state=random_state, limits=limits,
                 manipulability_share=manipulability_share, dexterous=dexterous, orientations=orientations,
                 solver=solver, ik_attempts=ik_attempts, client=client, progress=progress, collision_free=step)
    if output is not None:
        ws.save(str(output), protect=tuple(protect))
    if plot is not None:
        from ..analysis.plot_workspace import plot_workspace

        plot_workspace(ws, plot, color=color.value, protect=protect)
    if format is WorkspaceFormat.json:
        print_json(ws.summary())
        return
    _print_text(ws)


class progress_bar:
    """A transient progress bar on stderr when it is a terminal; the callback ``(phase, done, total)``
    is None otherwise."""

    def __enter__(self) -> Any:
        self._bar = None
        if not sys.stderr.isatty():
            return None
        from rich.console import Console
        from rich.progress import Progress

        self._bar = Progress(console=Console(stderr=True), transient=True)
        self._bar.__enter__()
        self._tasks: dict[str, Any] = {}

        def update(phase: str, done: int, total: int) -> None:
            if phase not in self._tasks:
                self._tasks[phase] = self._bar.add_task(phase, total=total)  # type: ignore[union-attr]
            self._bar.update(self._tasks[phase], completed=done)  # type: ignore[union-attr]

        return update

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.__exit__(*exc)


_progress = progress_bar   # the name it had


def _print_text(ws: Workspace) -> None:
    from ._common import shown as escape  # rich markup and control characters

    out = console()
    d = ws.summary()
    out.print(f"workspace of {escape(ws.robot)}: tip {escape(ws.tip)} relative to {escape(ws.base)}, "
              f"{ws.samples:,} samples (random state {ws.random_state}), voxel {fmt_num(ws.voxel)} m")
    lo, hi = ws.bounds_min, ws.bounds_max
    out.print("  bounds     " + "  ".join(f"{a} [{fmt_num(lo[i], 4)}, {fmt_num(hi[i], 4)}]"
                                          for i, a in enumerate("xyz")) + " m")
    out.print(f"  reach      max {fmt_num(ws.reach_max, 5)} m, min {fmt_num(ws.reach_min, 5)} m from the base origin")
    m = ws.reachable
    unit, power = ("area", "m²") if ws.area is not None else ("volume", "m³")
    value = ws.area if ws.area is not None else ws.volume
    out.print(f"  {unit:<10} {fmt_num(value, 4)} ± {fmt_num(d[f'{unit}_uncertainty'], 2)} {power} "
              f"({m.voxels:,} voxels, {m.boundary:,} of them on the boundary)")
    if m.more_samples_would_change_it:
        factor = 4 if m.unseen < m.voxels else 10
        out.print(f"             more samples would change it: about {m.unseen:,.0f} voxels are not reached yet "
                  f"(try --samples {ws.samples * factor}, or a larger --voxel)")
    elif m.voxels and m.boundary / 2 * m.cell > 0.05 * max(value or 0.0, 1e-300):
        out.print("             a smaller --voxel (with more samples) would narrow the uncertainty")
    if ws.dexterous is not None:
        dv = d.get("dexterous_area", d["dexterous_volume"])
        out.print(f"  dexterous  {fmt_num(dv, 4)} ± {fmt_num(d[f'dexterous_{unit}_uncertainty'], 2)} {power} "
                  f"({ws.dexterous.voxels:,} voxels reach all {d['orientations']} orientations; "
                  f"mean share {fmt_num(d['mean_share'], 3)})")
    for note in ws.notes:
        out.print(f"  note: {escape(note)}")


def register(app: typer.Typer) -> None:
    app.command("workspace")(workspace)
