"""``robokin ik FILE --goals goals.yaml``: several goals at once (the ``bio`` backend).

The file format is :mod:`robokin.ik.goal_file`'s; a mistake is reported as ``FILE:LINE: ...``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ._common import UsageError, fmt_duration, report_notes

if TYPE_CHECKING:
    from ..ik.result import IKGoalsResult
    from ..model import Robot


def goals_json(robot: Robot, res: IKGoalsResult) -> dict[str, Any]:
    """The result as JSON (radians and metres)."""
    index = {n: i for i, n in enumerate(res.joint_names)}
    goals = []
    for g, goal in enumerate(res.goals):
        pos, rot = res.goal_errors[g]
        goals.append({"type": goal.kind, "link": goal.link, "weight": goal.weight,
                      "position_error": None if math.isnan(pos) else float(pos),
                      "rotation_error": None if math.isnan(rot) else float(rot),
                      "met": res.met[g], "cost": float(res.goal_costs[g])})
    out: dict[str, Any] = {"robot": robot.name, "solver": res.solver, "success": res.success,
                           "joints": {n: float(res.q[index[n]]) for n in res.variables}, "goals": goals,
                           "iterations": res.iterations, "generations": res.generations, "time_s": res.time_s}
    if not res.success:
        out["reason"] = res.reason
    return out


def run_goals(robot: Robot, path: Path, *, solver: str, seed: Any, options: dict[str, Any], as_json: bool,
              deg: bool, strict: bool = False) -> bool:
    """Solve the goal file and print the answer; True on success. ``deg``: the file's angles (unless
    it states ``units``) and the printed joint angles in degrees."""
    import robokin

    from ..ik.goal_file import read_goal_file
    from ._common import console, fmt_num, print_json

    goal_file = read_goal_file(path, cr=robot.compiled, deg=deg)
    report_notes(goal_file.notes, strict=strict)
    goals = goal_file.goals
    res = robokin.ik(robot, goals=goals, solver=solver, seed=seed, **options)
    if as_json:
        print_json(goals_json(robot, res))
        return bool(res.success)
    from rich.table import Table

    from ._common import shown as escape  # rich markup and control characters

    out = console()
    head = "[bold green]solved[/]" if res.success else "[bold red]not solved[/]"
    out.print(f"{head} {len(goals)} goals ({escape(res.solver)}: {res.generations} generations, "
              f"{res.iterations} LM steps, {fmt_duration(res.time_s)})")
    table = Table()
    for column in ("#", "goal", "link", "weight", "pos err [m]", "rot err [rad]", "met"):
        table.add_column(column, justify="right" if column in ("#", "weight") or "err" in column else "left")
    for g, goal in enumerate(res.goals):
        pos, rot = res.goal_errors[g]
        met = {True: "yes", False: "[red]no[/]", None: "-"}[res.met[g]]
        table.add_row(str(g + 1), goal.kind, escape(goal.link or "-"), fmt_num(goal.weight, 3),
                      "-" if math.isnan(pos) else f"{pos:.2e}", "-" if math.isnan(rot) else f"{rot:.2e}", met)
    out.print(table)
    cr = robot.compiled
    index = {n: i for i, n in enumerate(res.joint_names)}
    joints = Table(title="joints", title_justify="left")
    joints.add_column("joint")
    joints.add_column("value", justify="right")
    joints.add_column("unit")
    for n in res.variables:
        i = index[n]
        value = math.degrees(res.q[i]) if deg and cr.angular[i] else res.q[i]
        joints.add_row(escape(n), fmt_num(value, 9), "deg" if deg and cr.angular[i] else
                       ("rad" if cr.angular[i] else "m"))
    out.print(joints)
    if not res.success:
        out.print(escape(res.reason or ""))
    return bool(res.success)


def run_from_cli(robot: Robot, path: Path, solver: str, seed: list[str] | None, deg: bool, timeout: float | None,
                 random_state: int, as_json: bool, strict: bool = False) -> None:
    """``robokin ik FILE --goals PATH``: --seed gives every joint variable (tree order); exit 1 when a
    goal with a tolerance is not met."""
    import typer

    from ._ik_args import numbers

    q_seed = None
    if seed is not None:
        values = [v for item in seed for v in numbers(item, "--seed")]
        cr = robot.compiled
        if len(values) != cr.dof:
            raise UsageError(f"--seed with --goals takes {cr.dof} values (every joint variable: "
                             f"{', '.join(cr.joint_names)}), got {len(values)}")
        q_seed = [math.radians(v) if deg and cr.angular[i] else v for i, v in enumerate(values)]
        from ..io.joint_values import configuration_notes

        report_notes(configuration_notes(cr, q_seed, deg=deg, what="--seed joint"), strict=strict)
    options: dict[str, Any] = {"random_state": random_state}
    if timeout is not None:
        options["timeout"] = timeout
    if not run_goals(robot, path, solver=solver, seed=q_seed, options=options, as_json=as_json, deg=deg,
                     strict=strict):
        typer.echo("robokin ik: not every goal is met", err=True)
        raise typer.Exit(1)
