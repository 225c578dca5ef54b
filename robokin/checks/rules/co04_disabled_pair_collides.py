"""CO04 srdf-disabled-pair-collides."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._collision import collision_facts
from ._util import opt, q, span_of

__all__ = ["DisabledPairCollides"]


class DisabledPairCollides(Rule):
    """An SRDF that disables the collision check of a link pair that does collide.

    Why: ``<disable_collisions>`` tells MoveIt never to check a pair, which is right for pairs that
    touch by design (adjacent links, pairs in contact at the default configuration or in almost
    every configuration) and for pairs that can never meet. A pair that collides in some of the
    sampled configurations, and is none of those, is a real collision the planner will not see:
    usually a matrix computed for other collision geometry, or with too few samples. Recompute it
    with ``robokin srdf FILE --update robot.srdf``. The SRDF comes from ``--srdf`` or the ROS layout
    (``../srdf/NAME.srdf``); needs the collision extra (``pip install "robokin[collision]"``).

    Fails:
        <disable_collisions link1="upper_arm" link2="wrist" reason="Never"/>
        <!-- the wrist reaches the upper arm when the elbow folds -->

    Passes:
        <disable_collisions link1="upper_arm" link2="forearm" reason="Adjacent"/>

    Options: samples (int, 1000): random configurations sampled; random_state (int, 0): their seed
    """

    code = "CO04"
    name = "srdf-disabled-pair-collides"
    severity = "warning"
    options = {"samples": 1000, "random_state": 0}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        facts = collision_facts(ctx, self.code)
        if facts is None or facts.srdf is None or not facts.disabled:
            return
        from ...collision import ALWAYS, SelfCollision, adjacent_pairs, default_configuration, random_configurations
        from ...collision.configurations import CHUNK

        robot = ctx.robot
        links = set(facts.geometry.links)
        adjacent = adjacent_pairs(robot, links)
        suspects = [p for p in facts.disabled if p not in adjacent and p[0] in links and p[1] in links]
        if not suspects:
            return
        checker = SelfCollision(robot, facts.geometry, suspects)
        at_default = set(checker.colliding_pairs(default_configuration(robot.compiled)))
        samples, state = int(opt(self, ctx, "samples")), int(opt(self, ctx, "random_state"))
        counts = dict.fromkeys(checker.pairs, 0)
        for chunk in range(-(-samples // CHUNK)):
            Q = random_configurations(robot.compiled, chunk, min(CHUNK, samples - chunk * CHUNK), state)
            for p, n in zip(checker.pairs, checker.collisions(Q).sum(axis=0).tolist()):
                counts[p] += n
        for p in checker.pairs:
            n = counts[p]
            if n == 0 or p in at_default or n >= ALWAYS * samples:
                continue
            d = facts.disabled[p]
            yield Finding(f"{facts.srdf.path}:{d.line}: the SRDF disables the pair {q(p[0])}, {q(p[1])} "
                          f"(reason {d.reason or 'none'!r}), which collides in {n:,} of {samples:,} sampled "
                          "configurations: planners will not see those collisions (recompute the matrix with "
                          "robokin srdf --update)", span_of(robot.link(p[0])))
