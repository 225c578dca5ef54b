"""SC02 urdf-version-unknown."""

from __future__ import annotations

from collections.abc import Iterator

from ...text import excerpt
from ..rule import CheckContext, Finding, Rule
from ._util import file_span
from ._version import SUPPORTED, urdf_version

__all__ = ["UrdfVersionUnknown", "KNOWN_VERSIONS"]

#: The URDF versions consumers know (urdfdom 6 loads 1.0 to 1.2).
KNOWN_VERSIONS = tuple(f"{major}.{minor}" for major, minor in SUPPORTED)


class UrdfVersionUnknown(Rule):
    """``<robot version>`` is not a URDF version that exists (1.0, 1.1 or 1.2).

    Why: urdfdom reads the version as ``MAJOR.MINOR`` (two integers) and refuses anything
    outside 1.0 to 1.2 ("Invalid 'version' specified; versions from 1.0 upto 1.2 are currently
    supported"), or text that is not two integers, so the file does not load in ROS tools; a
    typo such as ``1,0`` or ``v1`` is usually meant as 1.0. URDF 1.1 added ``quat_xyzw`` and
    capsules, 1.2 the acceleration, deceleration and jerk limits and stricter checks (see the
    rules that name a version). urdfdom before 6.0 knows only 1.0 and 1.1.

    Fails:
        <robot name="r" version="2.0"><link name="base"/></robot>

    Passes:
        <robot name="r" version="1.2"><link name="base"/></robot>

    Fix: none: the version that was meant is not in the file.

    Options: none
    """

    code = "SC02"
    name = "urdf-version-unknown"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None or robot.version is None:
            return
        if urdf_version(robot) not in SUPPORTED:
            yield Finding(f"robot version {excerpt(robot.version)} is not a known URDF version "
                          f"({', '.join(KNOWN_VERSIONS)})",
                          robot.span_root or robot.span or file_span(ctx, 1, 1))
