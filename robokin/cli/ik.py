"""``robokin ik FILE --tip LINK (--pose | --matrix | --xyz [--quat])``: inverse kinematics.

One target prints the solution (or every solution with ``--all``) and exits 0, or exits 1 with the
reason when there is no verified solution. ``--input poses --output q`` solves a file of targets.
"""

from __future__ import annotations

import math
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ._common import (
    AllowEvalOpt,
    FileArg,
    PackagePathOpt,
    UsageError,
    XacroArgOpt,
    console,
    fmt_num,
    load_robot,
    print_json,
)

if TYPE_CHECKING:
    from ..ik import IKResult


class IkFormat(str, Enum):
    text = "text"
    json = "json"


def _vector(text: str | None, option: str) -> list[float] | None:
    from ._ik_args import numbers

    return None if text is None else numbers(text, option)


def ik(
    ctx: typer.Context,
    file: FileArg,
    tip: Annotated[str | None, typer.Option("--tip", help="The link to place.")] = None,
    base: Annotated[str | None, typer.Option("--base", help="The frame of the target (default: the root).")] = None,
    pose: Annotated[str | None, typer.Option("--pose", help='Target "X Y Z ROLL PITCH YAW" (URDF rpy).')] = None,
    matrix: Annotated[str | None, typer.Option("--matrix", help='Target T_base_tip, "16 NUMBERS" row-major.')] = None,
    xyz: Annotated[str | None, typer.Option("--xyz", help='Target position "X Y Z"; alone: position only.')] = None,
    quat: Annotated[str | None, typer.Option("--quat", help='Target orientation "QX QY QZ QW" with --xyz.')] = None,
    solver: Annotated[str, typer.Option("--solver", "-s", help="Backend (see robokin solvers), or auto.")] = "auto",
    seed: Annotated[list[str] | None, typer.Option(
        "--seed", help="Start: the chain's joint values in tree order (one quoted string, or repeated).")] = None,
    all_solutions: Annotated[bool, typer.Option("--all", help="Every distinct solution the backend finds.")] = False,
    deg: Annotated[bool, typer.Option("--deg", help="Angles in degrees (--pose rpy, --seed, text output).")] = False,
    tol_pos: Annotated[float, typer.Option("--tol-pos", help="Position tolerance (m).")] = 1e-6,
    tol_rot: Annotated[float, typer.Option("--tol-rot", help="Rotation tolerance (rad).")] = 1e-6,
    timeout: Annotated[float | None, typer.Option("--timeout", help="Time budget per target (s).")] = None,
    max_attempts: Annotated[int | None, typer.Option(
        "--max-attempts", help="Attempts per target: the seed, then random restarts.")] = None,
    random_state: Annotated[int, typer.Option("--random-state", help="Seeds the random restarts.")] = 0,
    objective: Annotated[str | None, typer.Option(
        "--objective", help="trac: speed, distance, manip1 or manip2.")] = None,
    free_joint: Annotated[str | None, typer.Option(
        "--free-joint", help="analytic: the joint left free on an arm with one joint more than a closed form "
                             "(default: chosen from the geometry).")] = None,
    free_step: Annotated[float | None, typer.Option(
        "--free-step", help="analytic: spacing of the free joint's sweep with --all (rad; deg with --deg) "
                            "(default 0.1 rad).")] = None,
    input: Annotated[Path | None, typer.Option(
        "--input", help="Batch: poses.csv, .npy or .jsonl, one target a row (16 matrix entries or x y z roll "
                        "pitch yaw).")] = None,
    output: Annotated[Path | None, typer.Option("--output", "-o", help="Batch output: q.csv or q.jsonl.")] = None,
    dask: Annotated[str | None, typer.Option("--dask", help="Batch: run on the Dask scheduler at this address.")
                    ] = None,
    workers: Annotated[int | None, typer.Option("--workers", help="Batch: run on a local Dask cluster of N workers.")
                       ] = None,
    goals: Annotated[Path | None, typer.Option(
        "--goals", help="A goal file (YAML): several goals at once, any links of the tree (bio backend).")] = None,
    format: Annotated[IkFormat, typer.Option("--format", "-f")] = IkFormat.text,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
) -> None:
    """Inverse kinematics: joint values that put --tip at the target, verified by robokin's FK."""
    from ._ik_args import distribute_extras, seed_vector, target_matrix

    robot = load_robot(file, package_path, arg, allow_eval)
    if goals is not None:
        from ._ik_goals import run_from_cli

        run_from_cli(robot, goals, solver, seed, deg, timeout, random_state, format is IkFormat.json)
        return
    if tip is None:
        raise UsageError("--tip LINK is required: the link to place")
    cr = robot.compiled
    chain = cr.chain(base, tip)
    given = {"--pose": _vector(pose, "--pose"), "--matrix": _vector(matrix, "--matrix"),
             "--xyz": _vector(xyz, "--xyz"), "--quat": _vector(quat, "--quat")}
    seed_values = None if seed is None else [v for item in seed for v in _vector(item, "--seed") or []]
    given, seed_values = distribute_extras(given, seed_values, chain.n, list(ctx.args))
    q_seed = seed_vector(cr, chain.names, seed_values, deg)
    options: dict[str, Any] = dict(tol_pos=tol_pos, tol_rot=tol_rot, random_state=random_state)
    if timeout is not None:
        options["timeout"] = timeout
    if max_attempts is not None:
        options["max_attempts"] = max_attempts
    if objective is not None:
        options["objective"] = objective
    if free_joint is not None:
        options["free_joint"] = free_joint
    if free_step is not None:
        options["free_step"] = math.radians(free_step) if deg else free_step
    import robokin

    if input is not None or output is not None:
        if any(v is not None for v in given.values()):
            raise UsageError("give the target either with --pose/--matrix/--xyz or with --input, not both")
        from ..analysis.distributed import open_client
        from ._ik_batch import run_batch

        with open_client(dask, workers) as client:
            run_batch(robot, input, output, tip=tip, base=base, solver=solver, seed=q_seed, deg=deg,
                      all_solutions=all_solutions, client=client, **options)
        return
    if dask is not None or workers is not None:
        raise UsageError("--dask and --workers run a batch: give the targets with --input")
    T, position_only = target_matrix(given["--pose"], given["--matrix"], given["--xyz"], given["--quat"], deg)
    res = robokin.ik(robot, T, tip=tip, base=base, solver=solver, seed=q_seed, all_solutions=all_solutions,
                     position_only=position_only, **options)
    if format is IkFormat.json:
        print_json(result_json(robot, res))
    else:
        _print_text(res, cr, deg)
    if not res.success:
        typer.echo(f"robokin ik: no solution: {res.reason}", err=True)
        raise typer.Exit(1)


def result_json(robot, res: IKResult) -> dict:  # type: ignore[no-untyped-def]
    """The contract's JSON object for one target (radians and metres whatever --deg says)."""
    index = {n: i for i, n in enumerate(res.joint_names)}
    solutions = []
    for k, q in enumerate(res.solutions):
        item: dict[str, Any] = {"joints": {n: float(q[index[n]]) for n in res.chain_joints},
                                "position_error": float(res.solution_errors[k, 0]),
                                "rotation_error": float(res.solution_errors[k, 1])}
        if res.branches:
            item["branch"] = res.branches[k]
        solutions.append(item)
    out: dict[str, Any] = {"robot": robot.name, "base": res.base, "tip": res.tip, "solver": res.solver,
                           "success": res.success, "solutions": solutions, "iterations": res.iterations,
                           "restarts": res.restarts, "time_s": res.time_s}
    if not res.success:
        out["reason"] = res.reason
        out["closest"] = {"joints": {n: float(res.q[index[n]]) for n in res.chain_joints},
                          "position_error": res.position_error, "rotation_error": res.rotation_error}
    return out


def _print_text(res: IKResult, cr, deg: bool) -> None:  # type: ignore[no-untyped-def]
    from rich.markup import escape
    from rich.table import Table

    out = console()
    index = {n: i for i, n in enumerate(res.joint_names)}
    ms = res.time_s * 1e3
    story = (f"{res.solver}: {res.iterations} iterations, {res.restarts} restarts, {ms:.3g} ms"
             if res.solver not in ("analytic",) else f"{res.solver}: {ms:.3g} ms")
    if not res.success:
        out.print(f"[bold red]no solution[/] for {escape(res.tip)} relative to {escape(res.base)} ({escape(story)})")
        out.print(escape(res.reason or ""))
        return
    rows = res.solutions
    title = (f"{len(rows)} solution{'s' if len(rows) != 1 else ''}" if len(rows) != 1 else "solution")
    table = Table(title=escape(f"{title}: {res.tip} relative to {res.base} ({story})"), title_justify="left")
    if len(rows) > 1:
        table.add_column("#", justify="right")
        if res.branches:
            table.add_column("branch")
        for n in res.chain_joints:
            unit = "deg" if deg and cr.angular[index[n]] else ("rad" if cr.angular[index[n]] else "m")
            table.add_column(escape(f"{n} [{unit}]"), justify="right")
        table.add_column("pos err [m]", justify="right")
        table.add_column("rot err [rad]", justify="right")
        for k, q in enumerate(rows):
            cells = [str(k + 1), *([escape(res.branches[k])] if res.branches else [])]
            cells += [fmt_num(_shown(q[index[n]], cr.angular[index[n]], deg), 9) for n in res.chain_joints]
            cells += [f"{res.solution_errors[k, 0]:.2e}", f"{res.solution_errors[k, 1]:.2e}"]
            table.add_row(*cells)
        out.print(table)
        return
    table.add_column("joint")
    table.add_column("value", justify="right")
    table.add_column("unit")
    table.add_column("lower", justify="right")
    table.add_column("upper", justify="right")
    for n in res.chain_joints:
        i = index[n]
        unit = "deg" if deg and cr.angular[i] else ("rad" if cr.angular[i] else "m")
        lo, hi = cr.lower[i], cr.upper[i]
        table.add_row(escape(n), fmt_num(_shown(res.q[i], cr.angular[i], deg), 9), unit,
                      fmt_num(_shown(lo, cr.angular[i], deg)) if math.isfinite(lo) else "-",
                      fmt_num(_shown(hi, cr.angular[i], deg)) if math.isfinite(hi) else "-")
    out.print(table)
    rot = "" if res.position_only else f", rotation error {res.rotation_error:.2e} rad"
    out.print(f"position error {res.position_error:.2e} m{rot}")


def _shown(value: float, angular: bool, deg: bool) -> float:
    return math.degrees(value) if angular and deg else value


def register(app: typer.Typer) -> None:
    # negative numbers typed unquoted after --pose or --seed are values, not options
    app.command("ik", context_settings={"ignore_unknown_options": True, "allow_extra_args": True})(ik)

