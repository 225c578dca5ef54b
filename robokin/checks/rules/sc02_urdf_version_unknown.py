"""SC02 urdf-version-unknown."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["UrdfVersionUnknown", "KNOWN_VERSIONS"]

#: The URDF versions consumers know (urdfdom accepts 1.0 and 1.1).
KNOWN_VERSIONS = ("1.0", "1.1")


class UrdfVersionUnknown(Rule):
    """``<robot version>`` is not a URDF version that exists (1.0 or 1.1).

    Why: urdfdom parses the version and refuses anything but 1.0 and 1.1 ("Invalid 'version'
    specified"), so the file does not load in ROS tools; a typo such as ``1,0`` or ``v1`` is
    usually meant as 1.0.

    Fails:
        <robot name="r" version="2.0"><link name="base"/></robot>

    Passes:
        <robot name="r" version="1.1"><link name="base"/></robot>

    Options: none
    """

    code = "SC02"
    name = "urdf-version-unknown"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None or robot.version is None:
            return
        if robot.version.strip() not in KNOWN_VERSIONS:
            yield Finding(f"robot version {robot.version!r} is not a known URDF version "
                          f"({', '.join(KNOWN_VERSIONS)})",
                          robot.span_root or robot.span or file_span(ctx, 1, 1))
