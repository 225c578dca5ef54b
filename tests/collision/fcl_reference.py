"""The second implementation every collision verdict is checked against: trimesh's
CollisionManager (python-fcl, the FCL library itself rather than coal), fed by its own loading of
the URDF's collision elements (trimesh primitives and trimesh's mesh loader), placed by robokin's
FK (which test_fk checks against Pinocchio)."""

from __future__ import annotations

import numpy as np
import trimesh

from robokin.model import Box, Capsule, Cylinder, Mesh, Sphere


def trimesh_shapes(robot, mesh_path):
    """link -> [(trimesh.Trimesh in the link frame)] for every collision element."""
    out = {}
    for link in robot.links:
        for c in link.collisions:
            s = c.geometry.shape
            if isinstance(s, Box):
                m = trimesh.creation.box(extents=s.size)
            elif isinstance(s, Sphere):
                m = trimesh.creation.icosphere(subdivisions=4, radius=s.radius)
            elif isinstance(s, Cylinder):
                m = trimesh.creation.cylinder(radius=s.radius, height=s.length, sections=128)
            elif isinstance(s, Capsule):
                m = trimesh.creation.capsule(radius=s.radius, height=s.length, count=[64, 64])
            elif isinstance(s, Mesh):
                m = trimesh.load(mesh_path(s.filename), force="mesh")
                if s.scale is not None:
                    m.apply_scale(s.scale)
            else:
                continue
            T = c.origin.matrix if c.origin is not None else np.eye(4)
            out.setdefault(link.name, []).append(m.apply_transform(T))
    return out


#: one CollisionManager per shape set (its BVHs built once; each query only moves the objects)
_scenes: dict[int, tuple[dict, trimesh.collision.CollisionManager]] = {}


def fcl_colliding_pairs(robot, shapes, q, pairs):
    """The pairs (of ``pairs``) that FCL finds in collision at configuration q."""
    scene = _scenes.get(id(shapes))
    if scene is None or scene[0] is not shapes:
        manager = trimesh.collision.CollisionManager()
        for link, meshes in shapes.items():
            for k, m in enumerate(meshes):
                manager.add_object(f"{link}#{k}", m)
        scene = _scenes[id(shapes)] = (shapes, manager)
    manager = scene[1]
    poses = robot.fk(q)
    for link, meshes in shapes.items():
        for k in range(len(meshes)):
            manager.set_transform(f"{link}#{k}", poses[link])
    _, names = manager.in_collision_internal(return_names=True)
    hit = {tuple(sorted((a.split("#")[0], b.split("#")[0]))) for a, b in names}
    return {p for p in pairs if p in hit}
