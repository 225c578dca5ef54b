"""TP09 mimic-of-mimic."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["MimicOfMimic"]


class MimicOfMimic(Rule):
    """A mimic joint that follows another mimic joint (a chain of mimics).

    Why: many consumers resolve only one level: MoveIt and robot_state_publisher read the
    leader's value directly, MuJoCo's equality constraints chain but solve softly. Point every
    follower at the joint that has its own value, with the multipliers and offsets composed.

    Fails:
        <joint name="b" ...><mimic joint="a"/></joint>
        <joint name="c" ...><mimic joint="b"/></joint>

    Passes:
        <joint name="b" ...><mimic joint="a"/></joint>
        <joint name="c" ...><mimic joint="a" multiplier="..."/></joint>

    Fix: none: whether to follow the leader directly changes the multiplier and offset; a modelling
    decision.

    Options: none
    """

    code = "TP09"
    name = "mimic-of-mimic"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        by_name = topology(ctx.robot).joints_by_name
        for joint in ctx.robot.joints or ():
            if joint.mimic is None or not joint.mimic.joint or joint.mimic.joint not in by_name:
                continue
            if joint.mimic.joint == joint.name:
                continue  # a self mimic is TP07's
            leader = by_name[joint.mimic.joint][0]
            if leader.mimic is not None and leader.mimic.joint and not _in_cycle(joint.name, by_name):
                yield Finding(f"joint {q(joint.name)} mimics joint {q(leader.name)}, which itself mimics "
                              f"{q(leader.mimic.joint)}", span_of(joint.mimic, joint))


def _in_cycle(name: str | None, by_name: dict) -> bool:
    """True when following mimic targets from ``name`` comes back to it (TP07 reports that)."""
    seen, current = set(), name
    while current is not None and current not in seen and current in by_name:
        seen.add(current)
        mimic = by_name[current][0].mimic
        current = mimic.joint if mimic is not None else None
        if current == name:
            return True
    return False
