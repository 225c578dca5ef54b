"""AS02 package-not-found."""

from __future__ import annotations

from collections.abc import Iterator

from ...text import excerpt
from ..rule import CheckContext, Finding, Rule
from ._assets import iter_assets
from ._util import resolve_mesh

__all__ = ["PackageNotFound"]


class PackageNotFound(Rule):
    """A package:// package that cannot be found, or a URI scheme robokin cannot resolve.

    A ``package://NAME/...`` reference whose package cannot be found, or a scheme robokin
    cannot resolve (such as Gazebo's ``model://``).

    Why: the asset may well exist on the machine that runs the robot, so this is a warning: pass
    ``--package-path DIR`` (searched like ROS_PACKAGE_PATH) to let robokin check the files. Until
    then, meshes cannot be checked, and the robot fails to load wherever the package is absent.

    Fails:
        <visual><geometry><mesh filename="package://no_such_pkg/meshes/a.stl"/></geometry></visual>

    Passes:
        <visual><geometry><mesh filename="package://my_robot/meshes/a.stl"/></geometry></visual>
        (with my_robot found above the file or through --package-path)

    Fix: none: where the package lies is a fact of the machine, not of the file (--package-path).

    Options: none
    """

    code = "AS02"
    name = "package-not-found"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        reported: set[str] = set()
        for owner, filename, span in iter_assets(ctx.robot):
            try:
                resolved = resolve_mesh(ctx, filename)
            except Exception:  # noqa: BLE001
                continue
            kind = getattr(resolved, "problem_kind", None)
            if kind not in ("not-found", "unsupported"):
                continue
            key = resolved.package or filename
            if key in reported:
                continue  # one finding per missing package
            reported.add(key)
            yield Finding(f"{owner} {excerpt(filename, 200)}: {resolved.problem}", span)
