"""``robokin fk FILE [VALUE...]``: poses of links for one configuration, or a file of them."""

from __future__ import annotations

import math
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ._common import (
    AllowEvalOpt,
    FileArg,
    FollowSymlinksOpt,
    PackagePathOpt,
    StrictOpt,
    UsageError,
    XacroArgOpt,
    console,
    fmt_num,
    load_robot,
    print_json,
    shown,
)
from ._configuration import DefaultOpt, SrdfOpt, StateOpt, configuration, srdf_state

if TYPE_CHECKING:
    import numpy as np


#: above this many links the text output is plain columns instead of a rich table
PLAIN_ROWS = 500


class FkFormat(str, Enum):
    text = "text"
    json = "json"


def poses_of(robot, q, links: list[str], base: str | None) -> dict:  # type: ignore[no-untyped-def]
    """T_base_link for the links, from one FK pass over the tree (one link: only its chain)."""
    if len(links) == 1:
        return {links[0]: robot.fk(q, link=links[0], base=base)}
    every = robot.fk(q, base=base)
    return {name: every[name] for name in links}


def pose_dict(T: np.ndarray, deg: bool) -> dict:
    from ..kinematics.transforms import quat_xyzw_from_matrix, rpy_from_matrix

    rpy = rpy_from_matrix(T)
    return {"matrix": T.tolist(), "xyz": T[:3, 3].tolist(),
            "rpy": (rpy * (180 / math.pi) if deg else rpy).tolist(), "quat_xyzw": quat_xyzw_from_matrix(T).tolist()}


def fk(
    file: FileArg,
    values: Annotated[list[str] | None, typer.Argument(
        help="Joint values in tree order: all of them (or --default for the rest); none: the zero configuration.",
        show_default=False)] = None,
    joint: Annotated[list[str] | None, typer.Option("--joint", "-j", help="NAME=VALUE (repeatable).")] = None,
    default: DefaultOpt = None,
    state: StateOpt = None,
    srdf: SrdfOpt = None,
    deg: Annotated[bool, typer.Option("--deg", help=(
        "Angles in degrees: input joint angles (also in --input) and the text table's rpy (JSON and files stay "
        "radians)."))] = False,
    strict: StrictOpt = False,
    link: Annotated[list[str] | None, typer.Option(
        "--link", "-l", help="Link to report (repeatable); default all.")] = None,
    base: Annotated[str | None, typer.Option("--base", help="Express poses in this link's frame.")] = None,
    format: Annotated[FkFormat, typer.Option("--format", "-f")] = FkFormat.text,
    input: Annotated[Path | None, typer.Option(
        "--input", help="Batch: q.csv or q.npy, one configuration a row.")] = None,
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Batch output: poses.jsonl, poses.csv or poses.npy (N, links, 4, 4).")] = None,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
    follow_symlinks: FollowSymlinksOpt = False,
) -> None:
    """Forward kinematics: the pose of every link (or --link) relative to the root (or --base)."""
    robot = load_robot(file, package_path, arg, allow_eval)
    cr = robot.compiled
    links = list(link or cr.link_names)
    for name in [*links, *([base] if base else [])]:
        if name not in cr.link_index:
            from ..errors import UnknownNameError

            raise UnknownNameError("link", name, cr.link_names)
    if input is not None or output is not None:
        from ._fk_batch import run_batch

        if values or joint:
            raise UsageError("give joint values either on the command line or with --input, not both")
        run_batch(robot, input, output, links, base, deg, default=default, strict=strict)
        return
    q = configuration(cr, list(values or []), list(joint or []), deg, default, strict,
                      state=srdf_state(file, srdf, state, robot))
    poses = poses_of(robot, q, links, base)
    if format is FkFormat.json:  # JSON is radians and metres whatever --deg says (CONTRACT.md, Units)
        print_json({"robot": robot.name, "base": base or cr.link_names[0],
                    "joints": {n: float(v) for n, v in zip(cr.joint_names, q)},
                    "poses": {name: pose_dict(T, False) for name, T in poses.items()}})
        return
    _print_text(poses, deg, base or cr.link_names[0], len(links) == 1)


def _print_text(poses: dict, deg: bool, base: str, single: bool) -> None:
    from rich.markup import escape
    from rich.table import Table

    from ..text import printable

    out = console()
    unit = "deg" if deg else "rad"
    if single:
        (name, T), = poses.items()
        d = pose_dict(T, deg)
        out.print(f"T_{shown(base)}_{shown(name)} =")
        for row in T:
            out.print("  [" + "  ".join(f"{fmt_num(v, 9):>12}" for v in row) + " ]")
        out.print(f"xyz \\[m]  {'  '.join(fmt_num(v, 9) for v in d['xyz'])}")
        out.print(f"rpy \\[{unit}]  {'  '.join(fmt_num(v, 9) for v in d['rpy'])}")
        out.print(f"quat_xyzw  {'  '.join(fmt_num(v, 9) for v in d['quat_xyzw'])}")
        return
    title = f"poses relative to {printable(base)}: xyz [m], rpy [{unit}], quaternion xyzw"
    columns = ("link", "x", "y", "z", "roll", "pitch", "yaw", "qx", "qy", "qz", "qw")
    if len(poses) > PLAIN_ROWS:  # rich's table layout costs ~1 ms a row: plain columns for big trees
        import sys

        names = {name: printable(name) for name in poses}
        width = max(len(n) for n in names.values())
        lines = [title, "  ".join([f"{columns[0]:<{width}}", *(f"{c:>12}" for c in columns[1:])])]
        for name, T in poses.items():
            d = pose_dict(T, deg)
            lines.append("  ".join([f"{names[name]:<{width}}", *(f"{fmt_num(v):>12}" for v in
                                                          [*d["xyz"], *d["rpy"], *d["quat_xyzw"]])]))
        sys.stdout.write("\n".join(lines) + "\n")
        return
    table = Table(title=escape(title), title_justify="left")
    for col in columns:
        table.add_column(col, justify="left" if col == "link" else "right")
    for name, T in poses.items():
        d = pose_dict(T, deg)
        table.add_row(shown(name), *(fmt_num(v) for v in [*d["xyz"], *d["rpy"], *d["quat_xyzw"]]))
    out.print(table)


def register(app: typer.Typer) -> None:
    # negative joint values are values, not options
    app.command("fk", context_settings={"ignore_unknown_options": True})(fk)
