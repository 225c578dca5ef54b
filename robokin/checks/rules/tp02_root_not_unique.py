"""TP02 root-not-unique."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span, q, span_of, topology

__all__ = ["RootNotUnique"]


class RootNotUnique(Rule):
    """The links do not form one tree: no root link, or more than one.

    The links do not form one tree: there is no root link (every link is some joint's child),
    or more than one (links no joint connects).

    Why: URDF describes one tree with one root. urdfdom refuses several roots ("Two root links
    found"); an unconnected link is usually a forgotten joint, and no root at all means a cycle.

    Fails:
        <robot name="r"><link name="base"/><link name="camera"/></robot>

    Passes:
        <robot name="r"><link name="base"/><link name="camera"/>
          <joint name="mount" type="fixed"><parent link="base"/><child link="camera"/></joint>
        </robot>

    Options: none
    """

    code = "TP02"
    name = "root-not-unique"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        topo = topology(robot)
        if not topo.links_by_name:
            yield Finding("the robot has no (named) links", robot.span_root or robot.span or file_span(ctx, 1, 1))
            return
        roots = [name for name in topo.links_by_name if name not in topo.parent_joints]
        if not roots:
            yield Finding("no root link: every link is the child of a joint (the joints form a cycle)",
                          robot.span_root or robot.span or file_span(ctx, 1, 1))
            return
        if len(roots) > 1:
            # the root with the largest tree is taken as the real one; the others are reported
            sizes = {r: _tree_size(r, topo.child_joints) for r in roots}
            main = max(enumerate(roots), key=lambda ir: (sizes[ir[1]], -ir[0]))[1]  # first of the largest
            for r in roots:
                if r != main:
                    yield Finding(f"link {q(r)} is a second root: no joint connects it to the tree of "
                                  f"{q(main)} ({len(roots)} roots: {', '.join(roots[:8])})",
                                  span_of(topo.links_by_name[r][0]))


def _tree_size(root: str, child_joints: dict) -> int:
    seen, stack = {root}, [root]
    while stack:
        for j in child_joints.get(stack.pop(), ()):
            if j.child is not None and j.child not in seen:
                seen.add(j.child)
                stack.append(j.child)
    return len(seen)
