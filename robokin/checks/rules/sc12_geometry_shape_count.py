"""SC12 geometry-shape-count."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_geometries, q, span_of

__all__ = ["GeometryShapeCount"]


class GeometryShapeCount(Rule):
    """A <geometry> that does not hold exactly one shape.

    A ``<visual>`` or ``<collision>`` whose ``<geometry>`` is missing or does not hold exactly
    one shape (box, cylinder, sphere or mesh).

    Why: urdfdom refuses an empty geometry and uses only the first of several shapes; other
    readers take the last one, so consumers see different collision shapes.

    Fails:
        <collision><geometry><box size="1 1 1"/><sphere radius="0.5"/></geometry></collision>

    Passes:
        <collision><geometry><box size="1 1 1"/></geometry></collision>

    Fix: none: which shape is meant is not in the file.

    Options: none
    """

    code = "SC12"
    name = "geometry-shape-count"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link, kind, item in iter_geometries(ctx.robot):
            geometry = item.geometry
            if geometry is None:
                yield Finding(f"link {q(link.name)}: <{kind}> has no <geometry>", span_of(item, link))
                continue
            n = len(geometry.shapes or ())
            if n != 1:
                yield Finding(f"link {q(link.name)}: <{kind}> geometry has {n} shapes, URDF wants exactly one",
                              span_of(geometry, item, link))
