"""CO01 collision-at-default."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._collision import collision_facts
from ._util import q, span_of

__all__ = ["CollisionAtDefault"]


class CollisionAtDefault(Rule):
    """Two links in collision at the default configuration, neither adjacent nor SRDF-disabled.

    Why: at the default configuration (every joint at 0, or mid-range where 0 is outside its
    limits; what MoveIt and most simulators start from) the robot should not overlap itself. A
    planner then finds its start state in collision and refuses to plan; a simulator pushes the
    links apart and the robot jumps at the first step. Usually a collision shape is too large or
    misplaced. If the overlap is by design, disable the pair in the SRDF (``robokin srdf`` writes
    it with reason ``Default``); the SRDF is given with ``--srdf`` or found by the ROS layout,
    ``../srdf/NAME.srdf`` beside ``urdf/NAME.urdf``. Needs the collision extra
    (``pip install "robokin[collision]"``); links whose mesh cannot be loaded are left out.

    Fails:
        <link name="base"><collision><geometry><box size="0.4 0.4 0.4"/></geometry></collision></link>
        <link name="arm"/>  <!-- joined to base by a joint, no geometry -->
        <link name="hand"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
        <!-- hand hangs from arm at 0.1 m: inside base's box -->

    Passes:
        <!-- the same with hand at 0.5 m, or the pair disabled in the SRDF -->

    Options: none
    """

    code = "CO01"
    name = "collision-at-default"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        facts = collision_facts(ctx, self.code)
        if facts is None or not facts.geometry.shapes:
            return
        from ...collision import SelfCollision, default_configuration

        checker = SelfCollision.all_pairs(ctx.robot, facts.geometry, disabled=facts.disabled)
        q0 = default_configuration(ctx.robot.compiled)
        labels = {s.link: s.label for s in facts.geometry.shapes}
        for a, b in checker.colliding_pairs(q0):
            where = "by the SRDF " + str(facts.srdf.path) if facts.srdf is not None else "by an SRDF"
            yield Finding(f"links {q(a)} ({labels[a]}) and {q(b)} ({labels[b]}) collide at the default "
                          f"configuration; they are not adjacent and not disabled {where}: shrink or move a "
                          "collision shape, or disable the pair (robokin srdf)", span_of(ctx.robot.link(b)))
