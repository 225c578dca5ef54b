"""``robokin srdf FILE [-o OUT.srdf] [--samples N] [--random-state S] [--update SRDF]``: the
self-collision matrix of an SRDF, as MoveIt's Setup Assistant computes it, without MoveIt."""

from __future__ import annotations

import sys
import time
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ._common import AllowEvalOpt, FileArg, PackagePathOpt, UsageError, XacroArgOpt, load_robot, print_json
from .workspace import parse_count, progress_bar

if TYPE_CHECKING:
    from ..collision import CollisionMatrix


class SrdfFormat(str, Enum):
    text = "text"
    json = "json"


def srdf(
    file: FileArg,
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="The SRDF to write (atomically); stdout without it (or --update's file).")] = None,
    samples: Annotated[str, typer.Option("--samples", "-n", help="Random configurations sampled.")] = "10000",
    random_state: Annotated[int, typer.Option("--random-state", help="Seed of the samples.", min=0)] = 0,
    update: Annotated[Path | None, typer.Option(
        "--update", help="Keep this SRDF's groups, states and end effectors; replace its collision matrix "
                         "(written back to it unless -o names another file).")] = None,
    format: Annotated[SrdfFormat, typer.Option(
        "--format", "-f", help="The summary: text (stderr) or json (stdout, with every pair).")] = SrdfFormat.text,
    dask: Annotated[str | None, typer.Option("--dask", help="Run on the Dask scheduler at this address.")] = None,
    workers: Annotated[int | None, typer.Option("--workers", help="Run on a local Dask cluster of N workers.")] = None,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
) -> None:
    """Write the SRDF collision matrix: <disable_collisions> for the link pairs that are adjacent,
    in collision at the default configuration, in collision in 95 % or more of the random samples
    ("Always"), or in none of them ("Never"). Needs the collision extra (coal)."""
    from ..analysis.distributed import open_client
    from ..collision import collision_geometry, collision_matrix
    from ..io.atomic import atomic_write_text
    from ..io.srdf import read_srdf, srdf_text

    n = parse_count(samples, "--samples")
    for path, flag in ((output, "-o"), (update, "--update")):
        if path is not None and path.suffix.lower() != ".srdf":
            raise UsageError(f"{flag} {path}: expected a .srdf file")
    if format is SrdfFormat.json and output is None and update is None:
        raise UsageError("--format json prints the summary on stdout: name the SRDF to write with -o")
    robot = load_robot(file, package_path, arg, allow_eval)
    base = read_srdf(update) if update is not None else None
    if base is not None and base.robot and robot.name and base.robot != robot.name:
        typer.echo(f"robokin: warning: {update}: the SRDF is for robot {base.robot!r}, the description is "
                   f"{robot.name!r}", err=True)
    roots = [str(p) for p in package_path or ()]
    start = time.perf_counter()
    geometry = collision_geometry(robot, package_paths=roots)
    for s in geometry.skipped:
        typer.echo(f"robokin: warning: {file}: link {s.link!r} collision {s.index + 1} left out: {s.reason}",
                   err=True)
    if not geometry.shapes:
        raise UsageError(f"{file}: no link has collision geometry robokin can build: nothing to check")
    with open_client(dask, workers) as client, progress_bar() as progress:
        matrix = collision_matrix(robot, geometry=geometry, samples=n, random_state=random_state, client=client,
                                  progress=None if progress is None else
                                  (lambda done, total: progress("sampling", done, total)))
    seconds = time.perf_counter() - start
    comment = (f"collision matrix by robokin srdf: {n:,} samples, random state {random_state}; "
               f"{len(matrix.enabled)} pairs left to check")
    text = srdf_text(robot.name or "robot", [(e.link1, e.link2, e.reason) for e in matrix.disabled],
                     update=base, comment=comment)
    target = output if output is not None else update
    if target is None:
        sys.stdout.write(text)
    else:
        atomic_write_text(target, text, protect=[file])
    if format is SrdfFormat.json:
        print_json(_summary(matrix, seconds, target))
    else:
        _print_summary(matrix, seconds, target)


def _summary(m: CollisionMatrix, seconds: float, target: Path | None) -> dict[str, Any]:
    return {"robot": m.robot, "samples": m.samples, "random_state": m.random_state, "links": list(m.links),
            "counts": {r: m.count(r) for r in ("Adjacent", "Default", "Always", "Never")},
            "disabled": [{"link1": e.link1, "link2": e.link2, "reason": e.reason, "collisions": e.collisions}
                         for e in m.disabled],
            "enabled": [{"link1": a, "link2": b, "collisions": c, "checked": k} for (a, b), c, k in m.enabled],
            "output": None if target is None else str(target), "time_s": seconds}


def _print_summary(m: CollisionMatrix, seconds: float, target: Path | None) -> None:
    counts = ", ".join(f"{m.count(r)} {r}" for r in ("Adjacent", "Default", "Always", "Never"))
    pairs = len(m.links) * (len(m.links) - 1) // 2
    where = f"; wrote {target}" if target is not None else ""
    typer.echo(f"{m.robot}: {len(m.links)} links with collision geometry, {pairs} pairs: {counts}; "
               f"{len(m.enabled)} to check ({m.samples:,} samples, random state {m.random_state}, "
               f"{seconds:.1f} s){where}", err=True)


def register(app: typer.Typer) -> None:
    app.command("srdf")(srdf)
