"""MT01 material-undefined."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of

__all__ = ["MaterialUndefined"]


class MaterialUndefined(Rule):
    """A visual refers to a material name that is defined nowhere.

    A visual refers to a material by name only, and no material of that name is defined (at
    the top level, or with a color or texture inside some visual).

    Why: urdfdom refuses the whole file ("material 'x' undefined"), so robot_state_publisher and
    RViz do not load the robot; other readers draw the link without color.

    Fails:
        <robot name="r"><link name="base"><visual><geometry><box size="1 1 1"/></geometry>
          <material name="steel"/></visual></link></robot>

    Passes:
        <robot name="r"><material name="steel"><color rgba="0.6 0.6 0.6 1"/></material>
          <link name="base"><visual><geometry><box size="1 1 1"/></geometry>
          <material name="steel"/></visual></link></robot>

    Fix: none: the colour that was meant is not in the file.

    Options: none
    """

    code = "MT01"
    name = "material-undefined"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        defined = {m.name for m in robot.materials or () if m.name}
        for link in robot.links or ():
            for v in link.visuals or ():
                m = v.material
                if m is not None and m.name and (m.color is not None or m.texture):
                    defined.add(m.name)
        for link in robot.links or ():
            for v in link.visuals or ():
                m = v.material
                if m is None or m.color is not None or m.texture:
                    continue
                if not m.name:
                    yield Finding(f"link {q(link.name)} visual: <material> has neither a name nor a color",
                                  span_of(m, v, link))
                elif m.name not in defined:
                    yield Finding(f"link {q(link.name)} visual: material {q(m.name)} is not defined",
                                  span_of(m, v, link))
