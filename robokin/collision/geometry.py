"""A robot's collision geometry as coal objects: one :class:`CollisionShape` per ``<collision>``.

Primitives stay primitives (coal's ``Box``, ``Cylinder``, ``Sphere``, ``Capsule``: exact and
fast); a mesh becomes a bounding-volume hierarchy of its triangles (``BVHModelOBBRSS``, what FCL
and MoveIt check), loaded once through robokin's mesh worker (:mod:`robokin.io.mesh_geometry`:
regular files, size, memory and time limits) and scaled by its ``scale``. URDF's cylinder and
capsule lie along the local z axis with ``length`` the cylinder part, as coal's do.

A shape robokin cannot build (a size missing or not positive, a mesh not found or unreadable) is
left out and named in :attr:`CollisionGeometry.skipped`, with the reason; the rules that check
sizes and assets report the file's problem itself.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..model import Box, Capsule, Cylinder, Mesh, Robot, Sphere
from ._coal import coal

__all__ = ["CollisionShape", "SkippedShape", "CollisionGeometry", "collision_geometry"]

_CORNERS = np.array([[sx, sy, sz] for sx in (-1.0, 1.0) for sy in (-1.0, 1.0) for sz in (-1.0, 1.0)])


@dataclass(frozen=True, eq=False)
class CollisionShape:
    """One ``<collision>`` element of a link, ready for coal.

    Attributes:
        link: the link's name.
        index: the element's index among the link's ``<collision>`` elements.
        kind: ``"box"``, ``"cylinder"``, ``"sphere"``, ``"capsule"`` or ``"mesh"``.
        T_link_shape: the element's origin, shape (4, 4).
        geometry: the coal geometry (in the shape frame).
        corners: the 8 corners of an axis-aligned box around the geometry, in the shape frame,
            shape (8, 3) [m] (the broad phase transforms them).
        triangles: the mesh's triangle count (0 for a primitive).
        label: for messages, e.g. ``"mesh link3.stl"`` or ``"box 0.1x0.1x0.3 m"``.
        hull: a mesh's convex hull (coal's ``ConvexBase``, qhull), or None: the mesh lies inside
            it, so two shapes whose hulls do not touch do not touch (the checker's cheap first test).
    """

    link: str
    index: int
    kind: str
    T_link_shape: np.ndarray
    geometry: Any
    corners: np.ndarray
    triangles: int
    label: str
    hull: Any = None


@dataclass(frozen=True)
class SkippedShape:
    """A ``<collision>`` left out: the link, the element's index, and why (one line)."""

    link: str
    index: int
    reason: str


@dataclass(frozen=True, eq=False)
class CollisionGeometry:
    """Every collision shape robokin could build, and the ones it could not."""

    shapes: tuple[CollisionShape, ...]
    skipped: tuple[SkippedShape, ...]

    @property
    def links(self) -> tuple[str, ...]:
        """The links that have at least one shape, in the order of :attr:`shapes`."""
        return tuple(dict.fromkeys(s.link for s in self.shapes))


def _positive(*values: Any) -> bool:
    return all(v is not None and math.isfinite(float(v)) and float(v) > 0.0 for v in values)


def _primitive(shape: Any, lib: Any) -> tuple[str, Any, np.ndarray, str] | str:
    """(kind, coal geometry, half extents (3,), label) of a primitive, or why not (text)."""
    if isinstance(shape, Box):
        if shape.size is None or not _positive(*shape.size):
            return "a box without a positive size"
        x, y, z = (float(v) for v in shape.size)
        return "box", lib.Box(x, y, z), np.array([x, y, z]) / 2.0, f"box {x:g}x{y:g}x{z:g} m"
    if isinstance(shape, Sphere):
        if not _positive(shape.radius):
            return "a sphere without a positive radius"
        r = float(shape.radius)  # type: ignore[arg-type]
        return "sphere", lib.Sphere(r), np.full(3, r), f"sphere r={r:g} m"
    if isinstance(shape, (Cylinder, Capsule)):
        kind = "capsule" if isinstance(shape, Capsule) else "cylinder"
        if not _positive(shape.radius, shape.length):
            return f"a {kind} without a positive radius and length"
        r, length = float(shape.radius), float(shape.length)  # type: ignore[arg-type]
        half = np.array([r, r, length / 2.0 + (r if kind == "capsule" else 0.0)])
        geometry = lib.Capsule(r, length) if kind == "capsule" else lib.Cylinder(r, length)
        return kind, geometry, half, f"{kind} r={r:g} m l={length:g} m"
    return f"an unknown shape {type(shape).__name__}"


def _mesh(shape: Mesh, base_dir: str, package_paths: Sequence[str], lib: Any
          ) -> tuple[Any, np.ndarray, int, str] | str:
    """(BVH, corners (8, 3), triangles, label) of a mesh, or why not (text)."""
    from ..io.mesh_geometry import MeshGeometry, mesh_geometry
    from ..io.packages import resolve_uri

    name = os.path.basename(str(shape.filename or ""))
    if not shape.filename or not shape.filename.strip():
        return "a mesh without a file name"
    try:
        resolved = resolve_uri(shape.filename, base_dir, tuple(package_paths))
    except (OSError, ValueError) as exc:
        return f"mesh {shape.filename!r} cannot be resolved: {exc}"
    if resolved.path is None:
        return f"mesh {shape.filename!r}: {resolved.problem}"
    loaded = mesh_geometry(resolved.path)
    if not isinstance(loaded, MeshGeometry):
        return f"mesh {shape.filename!r}: {loaded.reason}"
    scale = np.array(shape.scale if shape.scale is not None else (1.0, 1.0, 1.0), dtype=float)
    if not np.all(np.isfinite(scale)) or np.any(scale == 0.0):
        return f"mesh {shape.filename!r} has a zero or non-finite scale"
    vertices = np.ascontiguousarray(loaded.vertices * scale)
    bvh = lib.BVHModelOBBRSS()
    bvh.beginModel(len(loaded.faces), len(vertices))
    bvh.addVertices(vertices)
    bvh.addTriangles(np.ascontiguousarray(loaded.faces))
    bvh.endModel()
    try:
        bvh.buildConvexHull(False, "Qt")
    except Exception:  # noqa: BLE001 - a flat or degenerate mesh has no hull: the mesh test alone
        pass
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    corners = (lo + hi) / 2.0 + _CORNERS * (hi - lo) / 2.0
    return bvh, corners, len(loaded.faces), f"mesh {name}"


def collision_geometry(robot: Robot, *, package_paths: Sequence[str | os.PathLike[str]] = (),
                       base_dir: str | os.PathLike[str] | None = None,
                       links: Sequence[str] | None = None) -> CollisionGeometry:
    """The collision shapes of ``robot``'s links (or of ``links``), as coal objects.

    Args:
        robot: the description.
        package_paths: roots searched for ``package://`` meshes (as ``--package-path``).
        base_dir: the folder relative mesh names start from (default: the robot file's folder).
        links: only these links (default: every link of the tree).

    Raises:
        MissingDependencyError: coal is not installed (the message is the pip line).
    """
    lib = coal()
    if base_dir is None:
        base_dir = os.path.dirname(os.path.abspath(robot.source)) if robot.source else os.getcwd()
    roots = [os.fspath(p) for p in package_paths]
    wanted = set(robot.link_names if links is None else links)
    shapes: list[CollisionShape] = []
    skipped: list[SkippedShape] = []
    for link in robot.links:
        if link.name is None or link.name not in wanted:
            continue
        for index, element in enumerate(link.collisions):
            shape = element.geometry.shape if element.geometry is not None else None
            T = element.origin.matrix if element.origin is not None else np.eye(4)
            if shape is None:
                skipped.append(SkippedShape(link.name, index, "a collision without a shape"))
                continue
            if isinstance(shape, Mesh):
                built = _mesh(shape, os.fspath(base_dir), roots, lib)
                if isinstance(built, str):
                    skipped.append(SkippedShape(link.name, index, built))
                    continue
                bvh, corners, triangles, label = built
                shapes.append(CollisionShape(link.name, index, "mesh", T, bvh, corners, triangles, label,
                                             getattr(bvh, "convex", None)))
                continue
            made = _primitive(shape, lib)
            if isinstance(made, str):
                skipped.append(SkippedShape(link.name, index, made))
                continue
            kind, geometry, half, label = made
            shapes.append(CollisionShape(link.name, index, kind, T, geometry, _CORNERS * half, 0, label))
    return CollisionGeometry(tuple(shapes), tuple(skipped))
