"""The asset references of a robot (mesh and texture file names) with where they are."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ...model import Mesh, Robot, SourceSpan
from ._util import iter_geometries, q, span_of

__all__ = ["iter_assets"]


def iter_assets(robot: Robot) -> Iterator[tuple[str, str, SourceSpan | None]]:
    """(owner text, filename, span) for every mesh filename and texture filename."""
    for link, kind, item in iter_geometries(robot):
        for shape in (item.geometry.shapes if item.geometry is not None else ()) or ():
            if isinstance(shape, Mesh) and shape.filename and shape.filename.strip():
                yield f"link {q(link.name)} {kind} mesh", shape.filename, span_of(shape, item, link)
        material: Any = getattr(item, "material", None)
        if material is not None and material.texture:
            yield f"link {q(link.name)} {kind} texture", material.texture, span_of(material, item, link)
    for material in robot.materials or ():
        if material.texture:
            yield f"material {q(material.name)} texture", material.texture, span_of(material)
