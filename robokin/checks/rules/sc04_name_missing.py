"""SC04 name-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import span_of

__all__ = ["NameMissing"]


class NameMissing(Rule):
    """A link, joint or top-level material has no ``name``.

    Why: names are how URDF refers to everything; urdfdom refuses a nameless link or joint, and
    a nameless top-level material can never be referred to.

    Fails:
        <robot name="r"><link/></robot>

    Passes:
        <robot name="r"><link name="base"/></robot>

    Fix: none: a name is the author's, and other files (SRDF, controllers) refer to it.

    Options: none
    """

    code = "SC04"
    name = "name-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        for kind, items in (("link", robot.links), ("joint", robot.joints), ("material", robot.materials)):
            for i, item in enumerate(items or ()):
                if not (item.name or "").strip():
                    yield Finding(f"{kind} #{i + 1} has no name", span_of(item))
