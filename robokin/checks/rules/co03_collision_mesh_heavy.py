"""CO03 collision-mesh-heavy."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Mesh
from ..rule import CheckContext, Finding, Rule
from ._util import local_mesh_path, opt, q, span_of

__all__ = ["CollisionMeshHeavy"]


class CollisionMeshHeavy(Rule):
    """A collision mesh with more triangles than collision checking needs.

    Why: a ``<collision>`` should be simpler than its ``<visual>``: every planner and simulator
    checks it thousands of times a second, and the cost of a mesh-mesh test grows with the
    triangles in contact (a self-collision matrix of a 7-joint arm with 300-triangle meshes takes
    seconds; with 50,000-triangle meshes, minutes). Use the mesh's convex hull (``trimesh``:
    ``mesh.convex_hull``), a convex decomposition (CoACD, V-HACD) for concave parts, or primitives.

    Fails:
        <collision><geometry><mesh filename="meshes/visual/forearm.stl"/></geometry></collision>
        <!-- 120,000 triangles -->

    Passes:
        <collision><geometry><mesh filename="meshes/collision/forearm_hull.stl"/></geometry></collision>

    Options: max_triangles (int, 10000): the most triangles a collision mesh may have
    """

    code = "CO03"
    name = "collision-mesh-heavy"
    severity = "warning"
    options = {"max_triangles": 10_000}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        from ...io.meshes import MeshInfo, mesh_info

        limit = int(opt(self, ctx, "max_triangles"))
        for link in ctx.robot.links or ():
            for item in link.collisions:
                shape = item.geometry.shape if item.geometry is not None else None
                if not isinstance(shape, Mesh):
                    continue
                path = local_mesh_path(ctx, shape.filename)
                info = mesh_info(path) if path is not None else None
                if isinstance(info, MeshInfo) and info.faces > limit:
                    yield Finding(f"link {q(link.name)} collision mesh {shape.filename!r} has {info.faces:,} triangles "
                                  f"(more than {limit:,}): use its convex hull, a convex decomposition (CoACD, "
                                  "V-HACD) or primitives", span_of(shape, item, link))
