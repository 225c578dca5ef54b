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

from ..text import printable
from ._common import (
    AllowEvalOpt,
    FileArg,
    FollowSymlinksOpt,
    PackagePathOpt,
    StrictOpt,
    UsageError,
    XacroArgOpt,
    console,
    fmt_duration,
    fmt_num,
    load_robot,
    print_json,
    report_notes,
)
from ._configuration import SrdfOpt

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
    copies: Annotated[bool, typer.Option("--copies/--no-copies", help=(
        "With --all: list the 2 pi copies of a solution within the limits too, or (the default) one row per "
        "posture with its number of copies."))] = False,
    max_solutions: Annotated[int | None, typer.Option(
        "--max-solutions", min=1, help="With --all: at most K solutions a target, the nearest the seed.")] = None,
    deg: Annotated[bool, typer.Option("--deg", help=(
        "Angles in degrees (--pose rpy, --seed, --input rpy columns, goal files, text output).")) ] = False,
    strict: StrictOpt = False,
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
        "--input", help="Batch: poses.csv, .npy or .jsonl, one target a row (16 matrix entries, x y z roll pitch "
                        "yaw, x y z qx qy qz qw or x y z; a CSV header names its columns).")] = None,
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Batch output: q.csv, q.jsonl or q.npy (failed targets: empty cells, NaN).")] = None,
    allow_failures: Annotated[bool, typer.Option(
        "--allow-failures", help="Batch: exit 0 even when some targets have no solution (default: exit 1).")
                              ] = False,
    dask: Annotated[str | None, typer.Option("--dask", help="Batch: run on the Dask scheduler at this address.")
                    ] = None,
    workers: Annotated[int | None, typer.Option("--workers", help="Batch: run on a local Dask cluster of N workers.")
                       ] = None,
    goals: Annotated[Path | None, typer.Option(
        "--goals", help="A goal file (YAML): several goals at once, any links of the tree (bio backend).")] = None,
    collision_free: Annotated[bool, typer.Option(
        "--collision-free", help="Keep only solutions without self-collision (pairs the SRDF disables, and "
                                 "adjacent links, are not checked); needs robokin[collision].")] = False,
    group: Annotated[str | None, typer.Option(
        "--group", help="Take --base and --tip from this SRDF group (its chain, or the chain of its joints).")] = None,
    state: Annotated[str | None, typer.Option(
        "--state", help="Seed from this SRDF group state (the joints it does not name at 0).")] = None,
    srdf: SrdfOpt = None,
    format: Annotated[IkFormat, typer.Option("--format", "-f")] = IkFormat.text,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
    follow_symlinks: FollowSymlinksOpt = False,
) -> None:
    """Inverse kinematics: joint values that put --tip at the target, verified by robokin's FK."""
    from ..ik.solution_set import choose_solutions
    from ..io.joint_values import angle_notes
    from ._ik_args import distribute_extras, seed_vector, target_matrix
    from ._ik_batch import Shown

    robot = load_robot(file, package_path, arg, allow_eval)
    if goals is not None:
        if collision_free or group is not None:
            raise UsageError("--collision-free and --group go with --tip; in a goal file, add the goal "
                             "{type: avoid_self_collision, margin: 0.01}")
        from ._ik_goals import run_from_cli

        run_from_cli(robot, goals, solver, seed, deg, timeout, random_state, format is IkFormat.json, strict)
        return
    if group is not None:
        base, tip = _group_chain(file, srdf, group, robot, base, tip)
    if tip is None:
        raise UsageError("--tip LINK is required: the link to place (or --group NAME from an SRDF)")
    cr = robot.compiled
    chain = cr.chain(base, tip)
    given = {"--pose": _vector(pose, "--pose"), "--matrix": _vector(matrix, "--matrix"),
             "--xyz": _vector(xyz, "--xyz"), "--quat": _vector(quat, "--quat")}
    seed_values = None if seed is None else [v for item in seed for v in _vector(item, "--seed") or []]
    given, seed_values = distribute_extras(given, seed_values, chain.n, list(ctx.args))
    q_seed = seed_vector(cr, chain.names, seed_values, deg, strict)
    if state is not None:
        if q_seed is not None:
            raise UsageError("give the seed either with --seed or with --state, not both")
        from ..io.srdf_groups import srdf_for, state_configuration

        found = srdf_for(file, srdf, needed_for=f"--state {state}")
        assert found is not None
        q_seed = state_configuration(robot, found, state)
    if given["--pose"] is not None:
        report_notes(angle_notes(given["--pose"][3:], "--pose roll, pitch, yaw", deg=deg), strict=strict)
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
    if collision_free:
        from ..ik.collision_step import collision_step
        from ..io.srdf_groups import srdf_for

        options["collision_free"] = collision_step(robot, srdf=srdf_for(file, srdf),
                                                   package_paths=[str(p) for p in package_path or ()])
    import robokin

    if input is not None or output is not None:
        if any(v is not None for v in given.values()):
            raise UsageError("give the target either with --pose/--matrix/--xyz or with --input, not both")
        from ..analysis.distributed import open_client
        from ._ik_batch import run_batch

        shown = Shown(copies, max_solutions) if all_solutions else None
        with open_client(dask, workers) as client:
            failed = run_batch(robot, input, output, tip=tip, base=base, solver=solver, seed=q_seed, deg=deg,
                               shown=shown, strict=strict, client=client, **options)
        if failed and not allow_failures:
            raise typer.Exit(1)
        return
    if dask is not None or workers is not None:
        raise UsageError("--dask and --workers run a batch: give the targets with --input")
    T, position_only = target_matrix(given["--pose"], given["--matrix"], given["--xyz"], given["--quat"], deg)
    res = robokin.ik(robot, T, tip=tip, base=base, solver=solver, seed=q_seed, all_solutions=all_solutions,
                     position_only=position_only, **options)
    picked = choose_solutions(res.solutions, cr.angular, copies=copies, max_solutions=max_solutions) \
        if all_solutions else None
    if format is IkFormat.json:
        print_json(result_json(robot, res, picked))
    else:
        _print_text(res, cr, deg, picked, copies)
    if not res.success:
        typer.echo(printable(f"robokin ik: no solution: {res.reason}"), err=True)
        raise typer.Exit(1)


def _group_chain(file: Path, srdf: Path | None, group: str, robot: Any, base: str | None,
                 tip: str | None) -> tuple[str, str]:
    """(base, tip) of ``--group``; a --base or --tip given too must agree with it."""
    from ..io.srdf_groups import group_chain, srdf_for

    found = srdf_for(file, srdf, needed_for=f"--group {group}")
    assert found is not None
    group_base, group_tip = group_chain(found, robot, group)
    for flag, given, implied in (("--base", base, group_base), ("--tip", tip, group_tip)):
        if given is not None and given != implied:
            raise UsageError(f"{flag} {given} disagrees with --group {group} ({flag} {implied}); give one or the other")
    return group_base, group_tip


def result_json(robot, res: IKResult, picked: tuple | None = None) -> dict:  # type: ignore[no-untyped-def]
    """The contract's JSON object for one target (radians and metres whatever --deg says).

    ``picked`` (from :func:`robokin.ik.solution_set.choose_solutions`, with --all) says which
    solutions to list and how many 2 pi copies each has; the count before folding and the cap is
    ``solutions_found``."""
    index = {n: i for i, n in enumerate(res.joint_names)}
    keep, counts = (picked[0], picked[1]) if picked is not None else (range(len(res.solutions)), None)
    solutions = []
    for j, k in enumerate(keep):
        q = res.solutions[k]
        item: dict[str, Any] = {"joints": {n: float(q[index[n]]) for n in res.chain_joints},
                                "position_error": float(res.solution_errors[k, 0]),
                                "rotation_error": float(res.solution_errors[k, 1])}
        if res.branches:
            item["branch"] = res.branches[k]
        if counts is not None:
            item["copies"] = int(counts[j])
        solutions.append(item)
    out: dict[str, Any] = {"robot": robot.name, "base": res.base, "tip": res.tip, "solver": res.solver,
                           "success": res.success, "solutions": solutions, "iterations": res.iterations,
                           "restarts": res.restarts, "time_s": res.time_s}
    if picked is not None:
        out["solutions_found"] = len(res.solutions)
    if not res.success:
        out["reason"] = res.reason
        out["closest"] = {"joints": {n: float(res.q[index[n]]) for n in res.chain_joints},
                          "position_error": res.position_error, "rotation_error": res.rotation_error}
    return out


def _print_text(res: IKResult, cr, deg: bool, picked: tuple | None = None,  # type: ignore[no-untyped-def]
                copies: bool = False) -> None:
    from rich.table import Table

    from ._common import shown as escape  # rich markup and control characters

    out = console()
    index = {n: i for i, n in enumerate(res.joint_names)}
    took = fmt_duration(res.time_s)
    story = (f"{res.solver}: {res.iterations} iterations, {res.restarts} restarts, {took}"
             if res.solver not in ("analytic",) else f"{res.solver}: {took}")
    if not res.success:
        out.print(f"[bold red]no solution[/] for {escape(res.tip)} relative to {escape(res.base)} ({escape(story)})")
        out.print(escape(res.reason or ""))
        return
    keep, counts, total = picked if picked is not None else (range(len(res.solutions)), None, len(res.solutions))
    rows = [res.solutions[k] for k in keep]
    title = _title(len(rows), total)
    table = Table(title=escape(f"{title}: {res.tip} relative to {res.base} ({story})"), title_justify="left")
    if len(rows) > 1 or (counts is not None and len(counts) and counts.max() > 0):
        show_copies = counts is not None and not copies and counts.max() > 0
        table.add_column("#", justify="right")
        if res.branches:
            table.add_column("branch")
        for n in res.chain_joints:
            unit = "deg" if deg and cr.angular[index[n]] else ("rad" if cr.angular[index[n]] else "m")
            table.add_column(escape(f"{n} [{unit}]"), justify="right")
        table.add_column("pos err [m]", justify="right")
        table.add_column("rot err [rad]", justify="right")
        if show_copies:
            table.add_column("2 pi copies", justify="right")
        for j, (k, q) in enumerate(zip(keep, rows)):
            cells = [str(j + 1), *([escape(res.branches[k])] if res.branches else [])]
            cells += [fmt_num(_shown(q[index[n]], cr.angular[index[n]], deg), 9) for n in res.chain_joints]
            cells += [f"{res.solution_errors[k, 0]:.2e}", f"{res.solution_errors[k, 1]:.2e}"]
            if show_copies:
                cells.append(f"+{counts[j]}" if counts[j] else "-")
            table.add_row(*cells)
        out.print(table)
        if show_copies:
            out.print(f"{len(res.solutions)} solutions in all with their 2 pi copies within the limits; --copies "
                      "lists them")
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


def _title(shown: int, total: int) -> str:
    """``solution``, ``8 solutions``, ``8 of 12 solutions`` (a --max-solutions cap)."""
    if shown == 1 and total == 1:
        return "solution"
    return f"{shown} of {total} solutions" if shown < total else f"{shown} solutions"


def _shown(value: float, angular: bool, deg: bool) -> float:
    return math.degrees(value) if angular and deg else value


def register(app: typer.Typer) -> None:
    # negative numbers typed unquoted after --pose or --seed are values, not options
    app.command("ik", context_settings={"ignore_unknown_options": True, "allow_extra_args": True})(ik)

