"""AS03 uri-malformed."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._assets import iter_assets
from ._util import resolve_mesh

__all__ = ["UriMalformed"]


class UriMalformed(Rule):
    """A malformed package:// or file:// URI.

    A ``package://`` or ``file://`` reference that breaks the URI grammar: ``package:/x``,
    ``package:///x`` (no package name), a path that leaves the package (``..``), a
    ``file://`` with a remote host.

    Why: no consumer can resolve it: resource_retriever, Gazebo and MuJoCo importers fail, some
    after guessing a different file. Write ``package://NAME/path/in/package``.

    Fails:
        <visual><geometry><mesh filename="package:/my_robot/meshes/a.stl"/></geometry></visual>

    Passes:
        <visual><geometry><mesh filename="package://my_robot/meshes/a.stl"/></geometry></visual>

    Fix: none: the URI that was meant cannot be told from a malformed one.

    Options: none
    """

    code = "AS03"
    name = "uri-malformed"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for owner, filename, span in iter_assets(ctx.robot):
            try:
                resolved = resolve_mesh(ctx, filename)
            except Exception:  # noqa: BLE001
                continue
            if getattr(resolved, "problem_kind", None) == "malformed":
                yield Finding(f"{owner}: {resolved.problem}", span)
