"""SC13 mesh-filename-missing."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Mesh
from ..rule import CheckContext, Finding, Rule
from ._util import iter_shapes, q, span_of

__all__ = ["MeshFilenameMissing"]


class MeshFilenameMissing(Rule):
    """A ``<mesh>`` without a ``filename`` (or an empty one).

    Why: urdfdom refuses the geometry; there is no shape to draw or to collide with.

    Fails:
        <visual><geometry><mesh scale="1 1 1"/></geometry></visual>

    Passes:
        <visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual>

    Fix: none: which file was meant is not in the description.

    Options: none
    """

    code = "SC13"
    name = "mesh-filename-missing"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link, kind, item, shape in iter_shapes(ctx.robot):
            if isinstance(shape, Mesh) and not (shape.filename or "").strip():
                yield Finding(f"link {q(link.name)}: <{kind}> mesh has no filename",
                              span_of(shape, item.geometry, item, link))
