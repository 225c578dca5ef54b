"""XML04 xacro-markup-in-urdf."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import file_span

__all__ = ["XacroMarkupInUrdf"]


class XacroMarkupInUrdf(Rule):
    """xacro markup (``xacro:`` elements, ``${...}`` or ``$(...)``) in a plain ``.urdf`` file.

    Why: a ``.urdf`` is read as is. urdfdom, Gazebo and MuJoCo do not expand xacro, so a
    ``${width/2}`` is a number they cannot read and an ``<xacro:macro>`` is silently ignored:
    the robot they load is not the one written. Rename the file ``.urdf.xacro`` or expand it.

    Fails:
        <robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
          <xacro:property name="w" value="0.1"/>
          <link name="base"><visual><geometry><box size="${w} ${w} ${w}"/></geometry></visual></link>
        </robot>

    Passes:
        <robot name="r">
          <link name="base"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
        </robot>

    Fix: none: expanding xacro markup is xacro's job: rename the file .urdf.xacro, or expand it.

    Options: none
    """

    code = "XML04"
    name = "xacro-markup-in-urdf"
    severity = "error"
    kinds = ("urdf",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for p in ctx.problems or ():
            if getattr(p, "kind", None) == "xacro-markup":
                yield Finding(str(getattr(p, "message", "xacro markup in a .urdf file")),
                              getattr(p, "span", None) or file_span(ctx))
