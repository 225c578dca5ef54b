"""``robokin tree FILE``: the link/joint tree."""

from __future__ import annotations

import sys
from enum import Enum
from typing import Annotated

import typer

from ._common import AllowEvalOpt, FileArg, PackagePathOpt, XacroArgOpt, console, load_robot, print_json, shown

#: Deeper trees are printed as plain text (analysis.tree.text_tree): rich's tree rendering is
#: quadratic in the depth, and its guides fill a terminal at about this depth anyway.
RICH_MAX_DEPTH = 24


class TreeFormat(str, Enum):
    text = "text"
    json = "json"
    dot = "dot"
    mermaid = "mermaid"
    urdfdom = "urdfdom"


def tree(
    file: FileArg,
    format: Annotated[TreeFormat, typer.Option(
        "--format", "-f", help="Output format; urdfdom = check_urdf's tree.")] = TreeFormat.text,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
) -> None:
    """Print the link/joint tree: joint names, types, axes and limits."""
    from ..analysis import tree as t

    # urdfdom, dot and mermaid print names and references only; text and json also print the
    # joints' axes, origins and limits, so an unreadable one of those refuses the file there
    names_only = format in (TreeFormat.dot, TreeFormat.mermaid, TreeFormat.urdfdom)
    robot = load_robot(file, package_path, arg, allow_eval, computes="structure" if names_only else "kinematics")
    if format is TreeFormat.json:
        print_json(t.tree_dict(robot))
        return
    if format in (TreeFormat.dot, TreeFormat.mermaid, TreeFormat.urdfdom):
        render = {TreeFormat.dot: t.dot_tree, TreeFormat.mermaid: t.mermaid_tree, TreeFormat.urdfdom: t.urdfdom_tree}
        sys.stdout.write(render[format](robot))
        return
    root = t.require_root(robot)
    if t.tree_depth(robot) > RICH_MAX_DEPTH:
        sys.stdout.write(t.text_tree(robot))
        return
    from rich.markup import escape
    from rich.tree import Tree

    top = Tree(f"[bold]{shown(robot.name or '?')}[/]  {robot.dof} dof   [bold cyan]{shown(root)}[/]")
    nodes = {root: top}
    for j in robot.tree_joints:  # joint_summary escapes the names it holds
        label = (f"[green]{shown(j.name or '?')}[/] [dim]{escape(t.joint_summary(j))}[/]"
                 f" -> [bold cyan]{shown(j.child or '?')}[/]")
        nodes[j.child or ""] = nodes[j.parent or ""].add(label)
    console().print(top)


def register(app: typer.Typer) -> None:
    app.command("tree")(tree)
