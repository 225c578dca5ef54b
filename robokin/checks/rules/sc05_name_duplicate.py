"""SC05 name-duplicate."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["NameDuplicate"]


class NameDuplicate(Rule):
    """Two links, two joints or two top-level materials share a name.

    Why: urdfdom refuses duplicate link and joint names; other readers keep the first or the
    last one, so consumers disagree on which element the name means.

    Fails:
        <robot name="r"><link name="base"/><link name="base"/></robot>

    Passes:
        <robot name="r"><link name="base"/><link name="tool"/></robot>

    Fix: none: a name is the author's, and other files (SRDF, controllers) refer to it.

    Options: none
    """

    code = "SC05"
    name = "name-duplicate"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        for kind, items in (("link", robot.links), ("joint", robot.joints), ("material", robot.materials)):
            first: dict[str, object] = {}
            for item in items or ():
                if not item.name:
                    continue
                if item.name in first:
                    where = span_of(first[item.name])
                    at = f" (first defined at line {where.line})" if where is not None and where.line else ""
                    yield Finding(f"{kind} {q(item.name)} is defined again{at}", span_of(item))
                else:
                    first[item.name] = item
