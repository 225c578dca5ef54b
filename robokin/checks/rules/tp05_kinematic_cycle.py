"""TP05 kinematic-cycle."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Joint
from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["KinematicCycle", "find_cycles"]


def find_cycles(child_joints: dict[str, list[Joint]]) -> list[list[Joint]]:
    """The cycles of the parent -> child graph, each as the joints around it (at most one
    cycle per back edge, found by an iterative depth-first search; self loops excluded)."""
    WHITE, GREY, BLACK = 0, 1, 2
    color: dict[str, int] = {}
    cycles: list[list[Joint]] = []
    for start in list(child_joints):
        if color.get(start, WHITE) != WHITE:
            continue
        # stack of (link, index of next child joint); path_joints[i] entered stack[i + 1]
        stack: list[list] = [[start, 0]]
        path_joints: list[Joint] = []
        color[start] = GREY
        while stack:
            frame = stack[-1]
            link, i = frame
            kids = child_joints.get(link, [])
            if i >= len(kids):
                color[link] = BLACK
                stack.pop()
                if path_joints:
                    path_joints.pop()
                continue
            frame[1] += 1
            j = kids[i]
            c = j.child
            if c is None or c == link:
                continue
            state = color.get(c, WHITE)
            if state == WHITE:
                color[c] = GREY
                stack.append([c, 0])
                path_joints.append(j)
            elif state == GREY:
                k = next(n for n, f in enumerate(stack) if f[0] == c)
                cycles.append(path_joints[k:] + [j])
    return cycles


class KinematicCycle(Rule):
    """The joints form a closed loop (A -> B -> ... -> A).

    Why: URDF is a tree; a loop has no root to start FK from. urdfdom's ``check_urdf`` recurses
    around it until it crashes, other tools hang or drop joints. robokin detects loops without
    following them. Model a closed chain as a tree plus a constraint (an SDF or MJCF equality).

    Fails:
        <joint name="a" type="fixed"><parent link="l1"/><child link="l2"/></joint>
        <joint name="b" type="fixed"><parent link="l2"/><child link="l1"/></joint>

    Passes:
        <joint name="a" type="fixed"><parent link="l1"/><child link="l2"/></joint>

    Fix: none: which joint closes the loop is not in the file.

    Options: none
    """

    code = "TP05"
    name = "kinematic-cycle"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for cycle in find_cycles(topology(ctx.robot).child_joints):
            loop = " -> ".join([q(j.parent) for j in cycle] + [q(cycle[0].parent)])
            closing = cycle[-1]
            yield Finding(f"joints form a cycle: {loop} (closed by joint {q(closing.name)})",
                          span_of(closing.child_span, closing))
