"""SC01 robot-name-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span
from .xml01_not_well_formed import is_root_error

__all__ = ["RobotNameMissing"]


class RobotNameMissing(Rule):
    """The root element is not ``<robot>``, or ``<robot>`` has no ``name`` (or an empty one).

    Why: urdfdom refuses a robot without a name ("No name given for the robot"), so
    ``check_urdf``, robot_state_publisher and everything built on urdfdom fail to load it;
    MoveIt's SRDF is matched to the URDF by this name.

    Fails:
        <robot><link name="base"/></robot>

    Passes:
        <robot name="arm"><link name="base"/></robot>

    Fix: none: the robot's name is the author's.

    Options: none
    """

    code = "SC01"
    name = "robot-name-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            if ctx.kind in ("urdf", "xacro") and is_root_error(ctx.error):
                error = ctx.error
                yield Finding(str(getattr(error, "reason", error)),
                              file_span(ctx, getattr(error, "line", None), getattr(error, "column", None)))
            return
        if not (robot.name or "").strip():
            yield Finding("<robot> has no name", robot.span_root or robot.span or file_span(ctx, 1, 1))
