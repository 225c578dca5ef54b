"""AS01 mesh-file-not-found."""

from __future__ import annotations

import os
from collections.abc import Iterator

from ...text import excerpt, printable
from ..rule import CheckContext, Finding, Rule
from ._assets import iter_assets
from ._util import resolve_mesh

__all__ = ["MeshFileNotFound"]


class MeshFileNotFound(Rule):
    """A mesh or texture file that resolves to a local path where no file exists.

    Why: the visual or collision shape is missing in every consumer: RViz shows nothing,
    Gazebo and MuJoCo refuse to load the model, MoveIt has no collision geometry. Paths are
    resolved as robokin resolves them (package:// through --package-path, the folders above the
    file and ROS_PACKAGE_PATH; relative paths against the file's folder). Kinematics never
    needs meshes, so ``robokin fk`` still works.

    Fails:
        <visual><geometry><mesh filename="meshes/does_not_exist.stl"/></geometry></visual>

    Passes:
        <visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual>   (the file exists)

    Fix: none: which file was meant is not in the description.

    Options: none
    """

    code = "AS01"
    name = "mesh-file-not-found"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for owner, filename, span in iter_assets(ctx.robot):
            try:
                resolved = resolve_mesh(ctx, filename)
            except Exception:  # noqa: BLE001 - never let a resolver quirk crash the check
                continue
            if resolved is None or resolved.path is None:
                continue  # unresolvable URIs are AS02 / AS03
            if not os.path.isfile(resolved.path):
                what = "is a folder, not a file" if os.path.isdir(resolved.path) else "not found"
                looked = printable(os.fspath(resolved.path))
                yield Finding(f"{owner} {excerpt(filename, 200)} {what} (looked at {looked})", span)
