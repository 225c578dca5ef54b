"""SC03 urdf-version-lacks-feature."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_origins, span_of

__all__ = ["UrdfVersionLacksFeature"]


def _version_tuple(text: str | None) -> tuple[int, int] | None:
    try:
        major, minor = (text or "1.0").strip().split(".")
        return int(major), int(minor)
    except ValueError:
        return None


class UrdfVersionLacksFeature(Rule):
    """A feature the declared URDF version lacks (quat_xyzw before 1.1).

    A feature is used that the file's declared URDF version does not have (``quat_xyzw``
    before 1.1).

    Why: ``<origin quat_xyzw>`` exists only in URDF 1.1. A 1.0 file (no ``version`` means 1.0)
    that uses it is read by 1.0 parsers, and older urdfdom, Gazebo and many converters, as if
    the attribute were not there: the frame silently loses its rotation.

    Fails:
        <robot name="r">
          <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
            <origin quat_xyzw="0 0 0.7071068 0.7071068"/></joint>
        </robot>

    Passes:
        <robot name="r" version="1.1">
          <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
            <origin quat_xyzw="0 0 0.7071068 0.7071068"/></joint>
        </robot>

    Options: none
    """

    code = "SC03"
    name = "urdf-version-lacks-feature"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        version = _version_tuple(robot.version)
        if version is None or version >= (1, 1):
            return  # an unknown version is SC02's finding
        shown = robot.version if robot.version is not None else "1.0 (no version attribute)"
        for owner, pose in iter_origins(robot):
            if pose.quat_xyzw is not None:
                yield Finding(f"{owner}: origin uses quat_xyzw, which URDF {shown} does not have; "
                              f"declare version=\"1.1\" or use rpy", span_of(pose))
