"""``robokin info FILE``: a summary of the description."""

from __future__ import annotations

from enum import Enum
from typing import Annotated

import typer

from ._common import (
    AllowEvalOpt,
    FileArg,
    PackagePathOpt,
    XacroArgOpt,
    console,
    fmt_num,
    load_robot,
    print_json,
    shown,
)


class InfoFormat(str, Enum):
    text = "text"
    json = "json"


def info(
    file: FileArg,
    format: Annotated[InfoFormat, typer.Option("--format", "-f")] = InfoFormat.text,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
) -> None:
    """Name, root, links and joints by type, dof, total mass, leaves, serial chains, mimic joints."""
    from ..analysis.tree import info_dict

    robot = load_robot(file, package_path, arg, allow_eval)
    data = info_dict(robot)
    _add_closed_forms(robot, data)
    if format is InfoFormat.json:
        print_json(data)
        return
    from rich.table import Table

    out = console()
    types = ", ".join(f"{n} {shown(k)}" for k, n in data["joints_by_type"].items()) or "none"
    out.print(f"[bold]{shown(str(data['robot']))}[/]  ({data['format']}: {shown(str(data['source']))})")
    out.print(f"  root        {shown(data['root'])}")
    out.print(f"  links       {data['links']}")
    out.print(f"  joints      {data['joints']} ({types})")
    out.print(f"  dof         {data['dof']}")
    out.print(f"  total mass  {fmt_num(data['total_mass'])} kg")
    if data["mimic_joints"]:
        for m in data["mimic_joints"]:
            out.print(f"  mimic       {shown(m['joint'])} = {m['multiplier']:g} * {shown(str(m['follows']))} "
                      f"{m['offset']:+g}")
    table = Table(title="serial chains (root to leaf)", title_justify="left")
    table.add_column("leaf link")
    table.add_column("joints", justify="right")
    table.add_column("dof", justify="right")
    for chain in data["chains"]:
        table.add_row(shown(chain["tip"]), str(chain["joints"]), str(chain["dof"]))
    out.print(table)
    closed = [c for c in data["chains"] if c.get("analytic")]
    if closed:
        out.print(f"closed-form IK (analytic; geometric tolerance {closed[0]['analytic']['tolerance']:g}):")
        for chain in closed:
            a = chain["analytic"]
            text = a["detail"] if a["family"] else f"none: {a['detail']}"
            out.print(f"  {shown(chain['tip'])}  {shown(text)}")


def _add_closed_forms(robot, data: dict) -> None:  # type: ignore[no-untyped-def]
    """Each chain's ``analytic`` entry: the closed-form family its geometry admits (or why none)."""
    from ..errors import RobokinError
    from ..ik.backends.analytic import describe

    for chain in data["chains"]:
        if not chain["dof"]:
            continue
        try:
            chain["analytic"] = describe(robot.compiled.chain(None, chain["tip"]))
        except RobokinError:
            continue


def register(app: typer.Typer) -> None:
    app.command("info")(info)
