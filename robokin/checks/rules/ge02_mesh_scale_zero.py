"""GE02 mesh-scale-zero."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Mesh
from ..rule import CheckContext, Finding, Rule
from ._util import iter_shapes, num, q, span_of

__all__ = ["MeshScaleZero"]


class MeshScaleZero(Rule):
    """A ``<mesh scale>`` with a zero component.

    Why: the mesh collapses to a plane, a line or a point: it vanishes from the view and
    collision checkers get degenerate triangles (NaN normals). A negative component mirrors
    the mesh, which is legal, so only zero is reported.

    Fails:
        <visual><geometry><mesh filename="meshes/arm.stl" scale="0.001 0 0.001"/></geometry></visual>

    Passes:
        <visual><geometry><mesh filename="meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry></visual>

    Fix: none: the scale that was meant is not in the file.

    Options: none
    """

    code = "GE02"
    name = "mesh-scale-zero"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link, kind, item, shape in iter_shapes(ctx.robot):
            if isinstance(shape, Mesh) and shape.scale is not None and any(s == 0 for s in shape.scale):
                scale = " ".join(num(s) for s in shape.scale)
                yield Finding(f"link {q(link.name)} {kind}: mesh scale ({scale}) has a zero component",
                              span_of(shape, item))
