"""CO02 moving-link-without-collision."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._collision import moving_links
from ._util import q, span_of

__all__ = ["MovingLinkWithoutCollision"]


class MovingLinkWithoutCollision(Rule):
    """A link that moves, has a ``<visual>`` but no ``<collision>``.

    Why: GE03 notes any link seen but not touchable; this is the case that matters for planning.
    A link behind a moving joint sweeps through space as the robot moves, and with no collision
    geometry MoveIt's self-collision check, ``robokin ik --collision-free`` and every planner let it
    pass through the rest of the robot and the world. Give it a collision shape (a primitive or the
    convex hull of its visual mesh).

    Fails:
        <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>...</joint>
        <link name="arm"><visual><geometry><box size="0.1 0.1 0.5"/></geometry></visual></link>

    Passes:
        <link name="arm"><visual><geometry><box size="0.1 0.1 0.5"/></geometry></visual>
          <collision><geometry><box size="0.1 0.1 0.5"/></geometry></collision></link>

    Options: none
    """

    code = "CO02"
    name = "moving-link-without-collision"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        moving = moving_links(ctx.robot)
        for link in ctx.robot.links or ():
            if link.name in moving and link.visuals and not link.collisions:
                yield Finding(f"link {q(link.name)} moves and has a visual but no collision geometry: planners and "
                              "collision checks let it pass through the robot and the world", span_of(link))
