"""``robokin diff A B [--base L] [--tip L] [--by-order] [--allow-base-offset]``: do two descriptions
move the same way? Exit 0 when they do, 1 when not, with what differs."""

from __future__ import annotations

import math
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from ._common import PackagePathOpt, XacroArgOpt, console, load_robot, print_json

if TYPE_CHECKING:
    from ..analysis.diff import DiffReport


class DiffFormat(str, Enum):
    text = "text"
    json = "json"


def diff(
    a: Annotated[Path, typer.Argument(help="The first description (URDF, xacro or DH table).", show_default=False)],
    b: Annotated[Path, typer.Argument(help="The second description.", show_default=False)],
    base: Annotated[str | None, typer.Option("--base", help="First link of the compared chain (default: the root).")
                    ] = None,
    tip: Annotated[str | None, typer.Option(
        "--tip", help="Last link of the compared chain (default: the common link whose chain shares the most joints, "
                      "else each file's leaf with the most joints).")] = None,
    base_b: Annotated[str | None, typer.Option("--base-b", help="B's first link where its name differs.")] = None,
    tip_b: Annotated[str | None, typer.Option("--tip-b", help="B's last link where its name differs.")] = None,
    by_order: Annotated[bool, typer.Option("--by-order", help="Match joints by their order along the chain, not by "
                                                              "name.")] = False,
    allow_base_offset: Annotated[bool, typer.Option(
        "--allow-base-offset", help="Constant base and tool transforms do not count as a difference.")] = False,
    samples: Annotated[int, typer.Option("--samples", min=1, max=100_000, help="Random configurations compared.")
                       ] = 64,
    random_state: Annotated[int, typer.Option("--random-state", min=0, help="Seeds the configurations.")] = 0,
    notes: Annotated[bool, typer.Option("--notes/--no-notes", help="Also list links and fixed joints present in one "
                                                                   "file only.")] = False,
    parameters: Annotated[bool | None, typer.Option(
        "--parameters/--no-parameters", help="Print the DH-like parameters of both chains (default: when they "
                                             "explain why FK differs).", show_default=False)] = None,
    format: Annotated[DiffFormat, typer.Option("--format", "-f")] = DiffFormat.text,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
) -> None:
    """Whether A and B move the same way: FK compared over random configurations, and what differs
    (constant base and tool transforms, per joint axis sign, zero offset, limits, type; joints and
    links present in one only)."""
    from ..analysis.diff import diff as compare

    robot_a = load_robot(a, package_path, arg)
    robot_b = load_robot(b, package_path, arg)
    report = compare(robot_a, robot_b, base=base, tip=tip, base_b=base_b, tip_b=tip_b, by_order=by_order,
                     allow_base_offset=allow_base_offset, samples=samples, random_state=random_state)
    if format is DiffFormat.json:
        print_json(report_json(report, str(a), str(b)))
    else:
        _print_text(report, str(a), str(b), notes, parameters)
    if not report.same:
        raise typer.Exit(1)


def report_json(report: DiffReport, path_a: str, path_b: str) -> dict[str, Any]:
    """The findings with their numbers (radians and metres)."""
    def limits(lo: float, hi: float) -> list[float | None]:
        return [lo if math.isfinite(lo) else None, hi if math.isfinite(hi) else None]

    from ..analysis.diff import clean_matrix

    def matrix(T: Any) -> Any:
        return None if T is None else clean_matrix(T)

    return {
        "a": path_a, "b": path_b, "robot_a": report.robot_a, "robot_b": report.robot_b,
        "chain_a": {"base": report.base_a, "tip": report.tip_a},
        "chain_b": {"base": report.base_b, "tip": report.tip_b},
        "same": report.same, "allow_base_offset": report.allow_base_offset, "tolerance": report.tolerance,
        "fk_error": {"raw": {"position": report.raw_position_error, "rotation": report.raw_rotation_error},
                     "after": {"position": report.position_error, "rotation": report.rotation_error}},
        "base_transform": matrix(report.X), "tool_transform": matrix(report.Y),
        "joints": [{"a": m.a, "b": m.b, "type_a": m.type_a, "type_b": m.type_b, "sign": m.sign, "offset": m.offset,
                    "limits_a": limits(m.lower_a, m.upper_a), "limits_b": limits(m.lower_b, m.upper_b)}
                   for m in report.joints],
        "findings": [{"kind": f.kind, "counts": f.counts, "message": f.message, **f.data} for f in report.findings],
        "parameters": [{"row": r.index, "label": r.label, "joint_a": r.joint_a, "joint_b": r.joint_b, "a": r.a,
                        "b": r.b, "differs": list(r.differs)} for r in report.parameters],
    }


def _parameter_table(report: DiffReport) -> list[str]:
    """The rows of the DH-like parameter table as text: A | B per parameter, * where they differ."""
    def cell(row: Any, name: str) -> str:
        if name not in row.a:
            return ""
        angle = name in ("theta", "alpha")
        va, vb = ((math.degrees(v) if angle else v) if abs(v) > 1e-9 else 0.0 for v in (row.a[name], row.b[name]))
        return f"{va:.6g} | {vb:.6g}" + (" *" if name in row.differs else "")

    names = ("d", "theta", "a", "alpha")
    cells = [[row.label] + [cell(row, n) for n in names] for row in report.parameters]
    head = ["", "d [m]", "theta [deg]", "a [m]", "alpha [deg]"]
    widths = [max(len(r[i]) for r in [head, *cells]) for i in range(len(head))]
    return ["  " + "  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in [head, *cells]]


def _print_text(report: DiffReport, path_a: str, path_b: str, notes: bool, parameters: bool | None = None) -> None:
    from ._common import shown as escape  # rich markup and control characters

    out = console()
    out.print(escape(f"A: {path_a} ({report.robot_a}), chain {report.base_a} -> {report.tip_a}"))
    out.print(escape(f"B: {path_b} ({report.robot_b}), chain {report.base_b} -> {report.tip_b}"))
    if report.joints:
        pairs = ", ".join(m.a if m.a == m.b else f"{m.a}={m.b}" for m in report.joints)
        out.print(escape(f"{len(report.joints)} joints matched: {pairs}"))
    counted = [f for f in report.findings if f.counts]
    hidden = [f for f in report.findings if not f.counts and f.kind in ("link_only_in", "joint_only_in")]
    other = [f for f in report.findings if not f.counts and f not in hidden]
    for f in counted:
        allowed = report.allow_base_offset and f.kind in ("base_transform", "tool_transform")
        out.print(("  [yellow]allowed[/] " if allowed else "  [red]differs[/] ") + escape(f.message))
    for f in other + (hidden if notes else []):
        out.print("  [dim]note[/]    " + escape(f.message))
    if hidden and not notes:
        out.print(escape(f"  ({len(hidden)} links or fixed joints are in one file only; --notes lists them)"))
    # by default where they explain why FK differs, or show (by position) chains whose names do not match
    unexplained = any(f.kind == "parameter" for f in report.findings) or not report.joints
    if report.parameters and (parameters or (parameters is None and unexplained)):
        out.print(escape("DH-like parameters at zero, A | B (signs follow each file's axis directions; * differs "
                         "whatever the directions):"))
        for line in _parameter_table(report):
            out.print(escape(line))
    raw = f"{report.raw_position_error:.3g} m, {report.raw_rotation_error:.3g} rad"
    if report.same:
        after = ("" if report.raw_position_error <= report.tolerance and report.raw_rotation_error <= report.tolerance
                 else f" after the base and tool transforms (FK directly: {raw})")
        out.print(f"[bold green]the same[/]: FK agrees to {report.tolerance:g}{escape(after)}")
    elif math.isfinite(report.raw_position_error):
        related = (report.position_error, report.rotation_error) != (report.raw_position_error,
                                                                      report.raw_rotation_error)
        after = (f"; after the relation above: {report.position_error:.3g} m, {report.rotation_error:.3g} rad"
                 if related else "")
        out.print(f"[bold red]different[/]: FK directly differs by up to {escape(raw)}{after}")
    else:
        out.print("[bold red]different[/]: the chains cannot be compared")


def register(app: typer.Typer) -> None:
    app.command("diff")(diff)
