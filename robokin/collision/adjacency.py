"""Which link pairs are adjacent: joined by a joint, directly or through links without geometry.

MoveIt's Setup Assistant (``computeConnectionGraph``) joins the parent and child of every joint,
then joins every pair of neighbours of a link that has no collision geometry, so that a frame link
between two bodies (``panda_link8`` between ``panda_link7`` and ``panda_hand``) does not make them
"not adjacent". Here the same relation is computed transitively: two links with geometry are
adjacent when a path of joints joins them with no link with geometry on the way.
"""

from __future__ import annotations

from collections.abc import Iterable

from ..model import Robot

__all__ = ["Pair", "pair", "adjacent_pairs"]

#: a link pair, its names in sorted order
Pair = tuple[str, str]


def pair(a: str, b: str) -> Pair:
    """The pair (a, b) in its canonical (sorted) order."""
    return (a, b) if a <= b else (b, a)


def adjacent_pairs(robot: Robot, links: Iterable[str]) -> frozenset[Pair]:
    """The adjacent pairs among ``links`` (the links with collision geometry).

    Args:
        robot: the description (its tree's joints join the links).
        links: names of the links that have collision geometry.
    """
    solid = set(links)
    neighbours: dict[str, set[str]] = {}
    for joint in robot.tree_joints:
        if joint.parent is None or joint.child is None:
            continue
        neighbours.setdefault(joint.parent, set()).add(joint.child)
        neighbours.setdefault(joint.child, set()).add(joint.parent)
    out: set[Pair] = set()
    for start in solid:
        seen, stack = {start}, list(neighbours.get(start, ()))
        while stack:
            link = stack.pop()
            if link in seen:
                continue
            seen.add(link)
            if link in solid:
                out.add(pair(start, link))
            else:
                stack.extend(neighbours.get(link, ()))
    return frozenset(out)
