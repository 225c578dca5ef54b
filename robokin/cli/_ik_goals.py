"""``robokin ik FILE --goals goals.yaml``: several goals at once (the ``bio`` backend).

The goal file (YAML; lengths in metres, angles in radians, every pose in the frame of ``base``, the
root link when absent)::

    goals:
      - {type: pose, link: left_tool, xyz: [0.5, 0.2, 0.9], rpy: [0, 1.57, 0], weight: 1.0}
      - {type: position, link: right_tool, xyz: [0.4, -0.2, 0.9]}
      - {type: orientation, link: tool, quat: [0, 0, 0, 1]}
      - {type: direction, link: tool, axis: [0, 0, 1], direction: [0, 0, -1]}
      - {type: look_at, link: head_camera, axis: [0, 0, 1], target: [1.0, 0, 0.8]}
      - {type: minimal_displacement, weight: 0.1, reference: {joint1: 0.0}}
      - {type: joint_centre, weight: 0.1}
      - {type: manipulability, link: tool, weight: 0.05}

Orientations: ``rpy`` (URDF roll, pitch, yaw), ``quat`` (x, y, z, w) or ``matrix`` (4x4 for a pose,
3x3 for an orientation). Optional per goal: ``weight`` (default 1; 0.1 for the joint-space goals),
``base``, ``tol_pos`` [m] and ``tol_rot`` [rad] (default 1e-6; ``null`` makes the goal soft: it
shapes the answer but ``success`` does not ask it). A mistake is reported as ``FILE:LINE: ...``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ._common import UsageError

if TYPE_CHECKING:
    from ..ik.goals import Goal
    from ..ik.result import IKGoalsResult
    from ..model import Robot

_MAX_BYTES = 1 << 20
_KEYS = {
    "pose": {"link", "xyz", "rpy", "quat", "matrix", "base", "weight", "tol_pos", "tol_rot"},
    "position": {"link", "xyz", "base", "weight", "tol_pos"},
    "orientation": {"link", "rpy", "quat", "matrix", "base", "weight", "tol_rot"},
    "direction": {"link", "axis", "direction", "base", "weight", "tol_rot"},
    "look_at": {"link", "axis", "target", "base", "weight", "tol_rot"},
    "minimal_displacement": {"weight", "reference"},
    "joint_centre": {"weight"},
    "manipulability": {"link", "base", "weight"},
}


class GoalFileError(UsageError):
    """A goal file that cannot be used; the message names the file and line."""


def _rotation(item: dict[str, Any], where: str, size: int) -> Any:
    import numpy as np

    from ..kinematics.transforms import matrix_from_quat_xyzw, matrix_from_rpy

    given = [k for k in ("rpy", "quat", "matrix") if k in item]
    if len(given) > 1:
        raise GoalFileError(f"{where}: give one of rpy, quat, matrix (got {', '.join(given)})")
    if not given:
        return None
    key = given[0]
    value = np.array(item[key], dtype=float)
    if key == "rpy":
        if value.shape != (3,):
            raise GoalFileError(f"{where}: rpy takes 3 numbers")
        return matrix_from_rpy(tuple(value))
    if key == "quat":
        norm = float(np.linalg.norm(value)) if value.shape == (4,) else 0.0
        if value.shape != (4,) or norm == 0.0:
            raise GoalFileError(f"{where}: quat takes 4 numbers (x, y, z, w), not all 0")
        return matrix_from_quat_xyzw(tuple(value / norm))
    if value.shape not in ((3, 3), (4, 4)) or (size == 3 and value.shape != (3, 3)):
        raise GoalFileError(f"{where}: matrix must be {'3x3' if size == 3 else '4x4 (or 3x3 with xyz)'}")
    return value


def _goal(item: Any, where: str) -> Goal:
    import numpy as np

    from ..errors import ModelError
    from ..ik import goals as G

    if not isinstance(item, dict):
        raise GoalFileError(f"{where}: a goal is a mapping with a type, e.g. {{type: position, link: tool, "
                            "xyz: [0.4, 0, 0.5]}")
    kind = item.get("type")
    if kind not in _KEYS:
        raise GoalFileError(f"{where}: unknown goal type {kind!r}; known: {', '.join(_KEYS)}")
    unknown = set(item) - _KEYS[kind] - {"type"}
    if unknown:
        raise GoalFileError(f"{where}: {kind} goal: unknown key(s) {', '.join(sorted(map(str, unknown)))}; known: "
                            f"{', '.join(sorted(_KEYS[kind]))}")
    needs = {"pose": ("link", "xyz"), "position": ("link", "xyz"), "orientation": ("link",),
             "direction": ("link", "axis", "direction"), "look_at": ("link", "axis", "target"),
             "manipulability": ("link",)}.get(kind, ())
    missing = [k for k in needs if k not in item]
    if missing:
        raise GoalFileError(f"{where}: {kind} goal needs {', '.join(missing)}")
    common: dict[str, Any] = {}
    if "weight" in item:
        common["weight"] = item["weight"]
    if "base" in item and kind != "minimal_displacement":
        common["base"] = item["base"]
    for tol in ("tol_pos", "tol_rot"):
        if tol in item:
            common[tol] = item[tol]
    try:
        if kind == "pose":
            R = _rotation(item, where, 4)
            T = np.eye(4)
            if R is not None and np.shape(R) == (4, 4):
                T = np.array(R, dtype=float)
                T[:3, 3] = item["xyz"]
            else:
                T[:3, :3] = np.eye(3) if R is None else R
                T[:3, 3] = item["xyz"]
            return G.Pose(item["link"], T, **common)
        if kind == "position":
            return G.Position(item["link"], item["xyz"], **common)
        if kind == "orientation":
            R = _rotation(item, where, 3)
            if R is None:
                raise GoalFileError(f"{where}: orientation goal needs rpy, quat or matrix")
            return G.Orientation(item["link"], R, **common)
        if kind == "direction":
            return G.Direction(item["link"], item["axis"], item["direction"], **common)
        if kind == "look_at":
            return G.LookAt(item["link"], item["axis"], item["target"], **common)
        if kind == "minimal_displacement":
            ref = item.get("reference")
            if ref is not None and not isinstance(ref, dict):
                raise GoalFileError(f"{where}: reference is a mapping joint -> value")
            return G.MinimalDisplacement(ref, **common)
        if kind == "joint_centre":
            return G.JointCentre(**common)
        return G.Manipulability(item["link"], **common)
    except (ModelError, TypeError, ValueError) as exc:
        raise GoalFileError(f"{where}: {kind} goal: {exc}") from None


def load_goals(path: Path) -> list[Goal]:
    """The goals of a goal file (see the module docstring); GoalFileError names the file and line."""
    import yaml

    try:
        data = path.read_bytes()
    except OSError as exc:
        raise GoalFileError(f"{path}: cannot read the goal file: {exc.strerror or exc}") from None
    if len(data) > _MAX_BYTES:
        raise GoalFileError(f"{path}: the goal file is larger than {_MAX_BYTES} bytes")
    try:
        text = data.decode("utf-8")
        root = yaml.compose(text, Loader=yaml.SafeLoader)
        doc = yaml.safe_load(text)
    except UnicodeDecodeError:
        raise GoalFileError(f"{path}: the goal file is not UTF-8 text") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f":{mark.line + 1}" if mark is not None else ""
        raise GoalFileError(f"{path}{line}: not valid YAML: {getattr(exc, 'problem', None) or exc}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("goals"), list) or not doc["goals"]:
        raise GoalFileError(f"{path}:1: expected a mapping with a non-empty list 'goals:'")
    if set(doc) - {"goals"}:
        raise GoalFileError(f"{path}:1: unknown top-level key(s) {', '.join(sorted(map(str, set(doc) - {'goals'})))}")
    seq = next(v for k, v in root.value if k.value == "goals")
    lines = [node.start_mark.line + 1 for node in seq.value]
    return [_goal(item, f"{path}:{line}: goal {i + 1}") for i, (item, line) in enumerate(zip(doc["goals"], lines))]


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
              deg: bool) -> bool:
    """Solve the goal file and print the answer; True on success."""
    import robokin

    from ._common import console, fmt_num, print_json

    goals = load_goals(path)
    res = robokin.ik(robot, goals=goals, solver=solver, seed=seed, **options)
    if as_json:
        print_json(goals_json(robot, res))
        return bool(res.success)
    from rich.markup import escape
    from rich.table import Table

    out = console()
    head = "[bold green]solved[/]" if res.success else "[bold red]not solved[/]"
    out.print(f"{head} {len(goals)} goals ({escape(res.solver)}: {res.generations} generations, "
              f"{res.iterations} LM steps, {res.time_s * 1e3:.3g} ms)")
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
                 random_state: int, as_json: bool) -> None:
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
    options: dict[str, Any] = {"random_state": random_state}
    if timeout is not None:
        options["timeout"] = timeout
    if not run_goals(robot, path, solver=solver, seed=q_seed, options=options, as_json=as_json, deg=deg):
        typer.echo("robokin ik: not every goal is met", err=True)
        raise typer.Exit(1)
