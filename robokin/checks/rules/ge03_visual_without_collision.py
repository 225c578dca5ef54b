"""GE03 visual-without-collision."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["VisualWithoutCollision"]


class VisualWithoutCollision(Rule):
    """A link that has a ``<visual>`` but no ``<collision>``.

    Why: the link is seen but cannot be touched: MoveIt plans through it, simulators let it pass
    through the world and the robot itself (a warning under ``--target gazebo`` or ``mujoco``).
    Sometimes intended (a decorative cover, a marker); then suppress this with
    ``<!-- robokin: disable=GE03 -->`` before the link.

    Fails:
        <link name="arm"><visual><geometry><box size="0.1 0.1 0.5"/></geometry></visual></link>

    Passes:
        <link name="arm"><visual><geometry><box size="0.1 0.1 0.5"/></geometry></visual>
          <collision><geometry><box size="0.1 0.1 0.5"/></geometry></collision></link>

    Fix: none: a collision shape is a modelling decision (the visual mesh is often far too
    detailed).

    Options: none
    """

    code = "GE03"
    name = "visual-without-collision"
    severity = "info"
    target_severity = {"gazebo": "warning", "mujoco": "warning"}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link in ctx.robot.links or ():
            if link.visuals and not link.collisions:
                yield Finding(f"link {q(link.name)} has a visual but no collision geometry", span_of(link))
