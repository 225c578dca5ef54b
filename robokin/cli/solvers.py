"""``robokin solvers``: the IK backends, built-in and from plugins, and whether they can be used."""

from __future__ import annotations

from enum import Enum
from typing import Annotated

import typer

from ._common import console, print_json


class SolversFormat(str, Enum):
    text = "text"
    json = "json"


def solvers(format: Annotated[SolversFormat, typer.Option("--format", "-f")] = SolversFormat.text) -> None:
    """List the inverse-kinematics backends: name, kind, availability, capabilities, install hint."""
    from ..ik import available_solvers

    entries = available_solvers()
    rows = [{"name": e.name, "kind": e.kind, "available": e.available, "description": e.description,
             "install": None if e.available else (e.install or None), "capabilities": sorted(e.capabilities),
             "origin": e.origin, **({"error": e.error} if e.error else {})} for e in entries]
    if format is SolversFormat.json:
        print_json({"solvers": rows})
        return
    from rich.table import Table

    from ._common import shown as escape  # rich markup and control characters

    table = Table(title="IK solvers (robokin ik --solver NAME; "
                        "auto: analytic where a closed form covers the chain, else lm)",
                  title_justify="left")
    for col in ("name", "kind", "available", "capabilities", "description"):
        table.add_column(col)
    for r in rows:
        status = "yes" if r["available"] else f"no: {r.get('error') or r['install'] or 'missing dependency'}"
        origin = "" if r["origin"] == "builtin" else f" ({r['origin']})"
        table.add_row(escape(r["name"]), r["kind"], escape(status), ", ".join(r["capabilities"]),
                      escape(r["description"] + origin))
    console().print(table)


def register(app: typer.Typer) -> None:
    app.command("solvers")(solvers)
