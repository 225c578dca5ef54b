"""MT02 material-redefined."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import num, q, span_of

__all__ = ["MaterialRedefined"]


def _rgba(c: tuple[float, ...]) -> str:
    return " ".join(num(x) for x in c)


class MaterialRedefined(Rule):
    """A material name redefined inside a visual with another color.

    A material name defined again, inside a visual, with another color than its first
    definition.

    Why: consumers disagree on which definition wins: urdfdom uses the first one for every
    reference, others the local one, so the link's color depends on the viewer. Give the
    variant its own name.

    Fails:
        <material name="blue"><color rgba="0 0 1 1"/></material>
        <link name="a"><visual>...<material name="blue"><color rgba="1 0 0 1"/></material></visual></link>

    Passes:
        <material name="blue"><color rgba="0 0 1 1"/></material>
        <link name="a"><visual>...<material name="red"><color rgba="1 0 0 1"/></material></visual></link>

    Fix: none: which colour is meant is not in the file.

    Options: none
    """

    code = "MT02"
    name = "material-redefined"
    severity = "warning"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        first: dict[str, tuple[tuple[float, ...], str]] = {}
        for m in robot.materials or ():
            if m.name and m.color is not None:
                first.setdefault(m.name, (m.color, "the top-level definition"))
        for link in robot.links or ():
            for v in link.visuals or ():
                m = v.material
                if m is None or not m.name or m.color is None:
                    continue
                if m.name not in first:
                    first[m.name] = (m.color, f"link {q(link.name)}")
                    continue
                color, where = first[m.name]
                if len(color) != len(m.color) or any(abs(a - b) > 1e-6 for a, b in zip(color, m.color)):
                    yield Finding(f"link {q(link.name)} visual: material {q(m.name)} redefined with rgba "
                                  f"({_rgba(m.color)}), but {where} has ({_rgba(color)})",
                                  span_of(m.color_span, m, v, link))
