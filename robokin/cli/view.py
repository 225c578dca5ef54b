"""``robokin view FILE [--port 8080] [--host 127.0.0.1] [--check] [--compare B] [--workspace MAP.npz]
[--watch]``: the robot in a browser, served until Ctrl-C."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Annotated

import typer

from ._common import AllowEvalOpt, FileArg, PackagePathOpt, UsageError, XacroArgOpt, load_robot, parse_xacro_args


def view(
    file: FileArg,
    port: Annotated[int, typer.Option(
        "--port", help="Port to serve on; the next free one when it is busy.")] = 8080,
    host: Annotated[str, typer.Option(
        "--host", help="Address to bind (0.0.0.0: every interface).")] = "127.0.0.1",
    check: Annotated[bool, typer.Option(
        "--check", help="Run robokin check and colour the links with findings.")] = False,
    compare: Annotated[Path | None, typer.Option(
        "--compare", help="A second description B, drawn as a ghost driven by the same joint values.",
        show_default=False)] = None,
    workspace: Annotated[Path | None, typer.Option(
        "--workspace", help="A map from robokin workspace --output, drawn as voxels.", show_default=False)] = None,
    watch: Annotated[bool, typer.Option(
        "--watch", help="Reload when the file (or an included xacro) changes.")] = False,
    tip: Annotated[str | None, typer.Option("--tip", help="Start with the IK handle at this link.")] = None,
    solver: Annotated[str, typer.Option(
        "--solver", "-s", help="IK backend for the handle (see robokin solvers).")] = "auto",
    deg: Annotated[bool, typer.Option("--deg", help="Show angles in degrees.")] = False,
    package_path: PackagePathOpt = None,
    arg: XacroArgOpt = None,
    allow_eval: AllowEvalOpt = False,
) -> None:
    """Serve the robot as a web page: meshes, joint sliders, an IK drag handle, the findings of
    robokin check on the links, inertia boxes, workspace voxels, a ghost of a second description.
    Prints the URL and serves until Ctrl-C."""
    from ..view import require_viewer

    require_viewer()
    if not 1 <= port <= 65535:
        raise UsageError(f"--port {port}: expected a port number from 1 to 65535")
    from ..ik.registry import get_entry

    if solver != "auto":
        get_entry(solver).backend()  # an unknown or uninstalled solver is an error now, not in the page
    from ..view import Viewer, ViewOptions

    options = ViewOptions(package_paths=tuple(str(p) for p in package_path or ()), solver=solver, check=check,
                          compare=str(compare) if compare else None, workspace=str(workspace) if workspace else None,
                          watch=watch, tip=tip, deg=deg, xacro_args=parse_xacro_args(arg))
    viewer = Viewer(str(file), lambda p: load_robot(Path(p), package_path, arg, allow_eval), options)
    url = viewer.start(host, port)
    try:   # from here on: a Ctrl-C right after the URL appears must stop the server's threads too
        if viewer.port != port:
            typer.echo(f"robokin view: port {port} is busy; serving on {viewer.port}", err=True)
        typer.echo(url)
        sys.stdout.flush()
        typer.echo("robokin view: serving until Ctrl-C", err=True)
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        pass
    finally:
        viewer.stop()


def register(app: typer.Typer) -> None:
    app.command("view")(view)
