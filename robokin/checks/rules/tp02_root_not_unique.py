"""TP02 root-not-unique."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span, q, span_of, topology
from .tp05_kinematic_cycle import find_cycles

__all__ = ["RootNotUnique"]


class RootNotUnique(Rule):
    """The links do not form one tree: no root link, or more than one.

    The links do not form one tree: there is no root link (every link is some joint's child),
    or more than one (links no joint connects).

    Why: URDF describes one tree with one root. urdfdom refuses several roots ("Two root links
    found"); an unconnected link is usually a forgotten joint. No root at all means either a
    cycle (TP05) or joints whose parent link is defined nowhere in the file (TP01): a part
    written to be included into another file, or a missing ``<link>``; the message says which.

    Fails:
        <robot name="r"><link name="base"/><link name="camera"/></robot>

    Passes:
        <robot name="r"><link name="base"/><link name="camera"/>
          <joint name="mount" type="fixed"><parent link="base"/><child link="camera"/></joint>
        </robot>

    Fix: none: how the trees join is not in the file.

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
            yield Finding(_no_root_message(topo), robot.span_root or robot.span or file_span(ctx, 1, 1))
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


def _no_root_message(topo) -> str:  # type: ignore[no-untyped-def]
    """Why no defined link is a root: parents defined nowhere (the tree hangs from them), a
    cycle, or both."""
    undefined = list(dict.fromkeys(p for p in topo.child_joints if p not in topo.links_by_name))
    cycle = bool(find_cycles(topo.child_joints))
    if not undefined:
        return "no root link: every link is the child of a joint (the joints form a cycle)"
    shown = ", ".join(q(p) for p in undefined[:5]) + (f" and {len(undefined) - 5} more" if len(undefined) > 5 else "")
    which = "link" if len(undefined) == 1 else "links"
    return (f"no root link among the links defined here: every one is the child of a joint, and the tree "
            f"hangs from parent {which} {shown}, which no <link> in this file defines (see TP01; "
            f"is this file a part that another file includes?)"
            + ("; the joints also form a cycle (see TP05)" if cycle else ""))


def _tree_size(root: str, child_joints: dict) -> int:
    seen, stack = {root}, [root]
    while stack:
        for j in child_joints.get(stack.pop(), ()):
            if j.child is not None and j.child not in seen:
                seen.add(j.child)
                stack.append(j.child)
    return len(seen)
