"""A robot's visual and collision geometry as triangles in each link's frame, and what is missing.

Primitives (box, cylinder, sphere, capsule) are tessellated by trimesh; mesh files are resolved as
robokin resolves every ``package://`` and relative reference (:func:`robokin.io.packages.resolve_uri`)
and read by trimesh in robokin's limited mesh worker (:func:`robokin.io.mesh_parts.mesh_parts`). A mesh
that cannot be had is never a crash: it is a :class:`MeshProblem`, and the link is drawn with its
bounding primitive where one is known (the mesh's bounding box when the file is readable but too
large; else the link's collision geometry, for a visual), or left out.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..model import Geometry, Link, Material, Robot

__all__ = ["Part", "LinkGeometry", "MeshProblem", "RobotGeometry", "robot_geometry", "DEFAULT_COLOR"]

#: the colour of a visual without a material [RGB 0-255]
DEFAULT_COLOR = (178, 178, 178)
#: the colour of collision geometry [RGB 0-255]
COLLISION_COLOR = (230, 120, 40)
_SECTIONS = 32


@dataclass(frozen=True, eq=False)
class Part:
    """Triangles in one colour, in the link frame (the element's origin and scale applied).

    Attributes:
        vertices: shape (V, 3) float32 [m]; faces: shape (F, 3) uint32.
        color: RGB 0-255; opacity: 0-1, or None for opaque.
        source: what it was made from (``box``, a mesh's file name, ...), for the panel.
        stand_in: True when it stands in for a mesh that could not be read.
    """

    vertices: np.ndarray
    faces: np.ndarray
    color: tuple[int, int, int]
    opacity: float | None = None
    source: str = ""
    stand_in: bool = False


@dataclass
class LinkGeometry:
    """The parts of one link: ``visual`` and ``collision``."""

    visual: list[Part] = field(default_factory=list)
    collision: list[Part] = field(default_factory=list)

    def bounds(self) -> np.ndarray | None:
        """Axis-aligned bounds of the visual parts (else collision), shape (2, 3), link frame."""
        parts = self.visual or self.collision
        if not parts:
            return None
        points = np.concatenate([p.vertices for p in parts if len(p.vertices)] or [np.zeros((1, 3))])
        return np.stack([points.min(axis=0), points.max(axis=0)]).astype(float)


@dataclass(frozen=True)
class MeshProblem:
    """A mesh that is not drawn as itself.

    Attributes:
        link: the link; group: ``"visual"`` or ``"collision"``; filename: as written.
        reason: why, in one line; drawn_as: what stands in (``"bounding box"``: the readable
            mesh's own, ``"collision geometry"``: the link's) or None when it is left out.
    """

    link: str
    group: str
    filename: str
    reason: str
    drawn_as: str | None = None


@dataclass
class RobotGeometry:
    """Every link's geometry (link name -> :class:`LinkGeometry`) and the meshes not drawn."""

    links: dict[str, LinkGeometry]
    problems: list[MeshProblem]


class _MeshReader:
    """Resolves and reads mesh files once per path (a file often serves several links)."""

    def __init__(self, base_dir: str, package_paths: Sequence[str], max_faces: int) -> None:
        self.base_dir, self.package_paths, self.max_faces = base_dir, tuple(package_paths), max_faces
        self._parts: dict[str, object] = {}
        self._lock = threading.Lock()

    def resolve(self, filename: str) -> tuple[str | None, str | None]:
        """(local path, None) or (None, why not)."""
        from ..io.packages import resolve_uri

        if not filename.strip():
            return None, "empty file name"
        resolved = resolve_uri(filename, self.base_dir, self.package_paths)
        if resolved.path is None:
            return None, resolved.problem or "not resolved"
        return str(resolved.path), None

    def parts(self, path: str) -> object:
        """:func:`robokin.io.mesh_parts.mesh_parts` of ``path``, remembered."""
        from ..io.mesh_parts import mesh_parts

        with self._lock:
            if path not in self._parts:
                self._parts[path] = mesh_parts(path, max_faces=self.max_faces)
            return self._parts[path]


def _primitive(shape: object) -> object | None:
    """A trimesh of a primitive shape in its own frame, or None (a mesh, or a size missing)."""
    import trimesh

    from ..model import Box, Capsule, Cylinder, Sphere

    if isinstance(shape, Box) and shape.size is not None and min(shape.size) > 0:
        return trimesh.creation.box(extents=[float(v) for v in shape.size])
    if isinstance(shape, Cylinder) and shape.radius and shape.length and shape.radius > 0 and shape.length > 0:
        return trimesh.creation.cylinder(radius=float(shape.radius), height=float(shape.length), sections=_SECTIONS)
    if isinstance(shape, Sphere) and shape.radius and shape.radius > 0:
        return trimesh.creation.icosphere(subdivisions=2, radius=float(shape.radius))
    if isinstance(shape, Capsule) and shape.radius and shape.length is not None and shape.radius > 0:
        return trimesh.creation.capsule(height=max(float(shape.length), 0.0), radius=float(shape.radius),
                                        count=[_SECTIONS, _SECTIONS])
    return None


def _shape_name(shape: object) -> str:
    return type(shape).__name__.lower()


def _transformed(vertices: np.ndarray, T: np.ndarray, scale: np.ndarray | None = None) -> np.ndarray:
    v = np.asarray(vertices, dtype=float)
    if scale is not None:
        v = v * scale
    return (v @ T[:3, :3].T + T[:3, 3]).astype(np.float32)


def material_color(material: Material | None, named: dict[str, Material]) -> tuple[tuple[int, int, int], float | None]:
    """(RGB 0-255, opacity or None) of a visual's material: its own colour, else the colour of the
    robot-level material of that name, else :data:`DEFAULT_COLOR`."""
    rgba = None
    if material is not None:
        rgba = material.color
        if rgba is None and material.name is not None and material.name in named:
            rgba = named[material.name].color
    if rgba is None or len(rgba) < 3 or not all(np.isfinite(rgba)):
        return DEFAULT_COLOR, None
    rgb = tuple(int(round(255 * min(max(float(c), 0.0), 1.0))) for c in rgba[:3])
    alpha = float(rgba[3]) if len(rgba) > 3 else 1.0
    return rgb, (min(max(alpha, 0.05), 1.0) if alpha < 0.999 else None)  # type: ignore[return-value]


def _element_parts(geometry: Geometry | None, origin: object, color: tuple[int, int, int], opacity: float | None,
                   reader: _MeshReader, failures: list[tuple[str, str, np.ndarray | None]]) -> list[Part]:
    """The parts of one <visual> or <collision>: its shape placed at its origin. A mesh that
    cannot be read adds (filename, why, its bounds in the element frame or None) to ``failures``."""
    from ..io.meshes import MeshFailure, mesh_info
    from ..model import Mesh

    shape = geometry.shape if geometry is not None else None
    if shape is None:
        return []
    T = origin.matrix if origin is not None else np.eye(4)  # type: ignore[attr-defined]
    if not isinstance(shape, Mesh):
        mesh = _primitive(shape)
        if mesh is None:
            return []
        return [Part(_transformed(mesh.vertices, T), np.asarray(mesh.faces, dtype=np.uint32), color, opacity,
                     _shape_name(shape))]
    filename = shape.filename or ""
    scale = np.asarray(shape.scale if shape.scale is not None else (1.0, 1.0, 1.0), dtype=float)
    path, why = reader.resolve(filename)
    if path is None:
        failures.append((filename, why or "not found", None))
        return []
    found = reader.parts(path)
    if isinstance(found, MeshFailure):
        info = mesh_info(path) if found.kind == "too-large" else None
        box = None
        if info is not None and not isinstance(info, MeshFailure):
            lo, hi = (np.asarray(b, dtype=float) * scale for b in info.bounds)
            box = np.stack([np.minimum(lo, hi), np.maximum(lo, hi)])
        failures.append((filename, found.reason if found.kind != "missing" else f"{path}: {found.reason}", box))
        if box is None:
            return []
        import trimesh

        stand = trimesh.creation.box(extents=box[1] - box[0])
        stand.apply_translation(box.mean(axis=0))
        return [Part(_transformed(stand.vertices, T), np.asarray(stand.faces, dtype=np.uint32), color, 0.5,
                     os.path.basename(filename), stand_in=True)]
    base = os.path.basename(filename)
    return [Part(_transformed(p.vertices, T, scale), p.faces, tuple(p.color[:3]) if p.color else color,  # type: ignore[union-attr]
                 opacity if p.color is None or p.color[3] >= 255 else max(p.color[3] / 255.0, 0.05), base)  # type: ignore[union-attr]
            for p in found]  # type: ignore[union-attr]


def _link_geometry(link: Link, named: dict[str, Material], reader: _MeshReader,
                   problems: list[MeshProblem]) -> LinkGeometry:
    name = link.name or ""
    out = LinkGeometry()
    missing_visual: list[tuple[str, str]] = []
    for group, elements in (("visual", link.visuals), ("collision", link.collisions)):
        for element in elements:
            if group == "visual":
                color, opacity = material_color(element.material, named)  # type: ignore[union-attr]
            else:
                color, opacity = COLLISION_COLOR, None
            failures: list[tuple[str, str, np.ndarray | None]] = []
            parts = _element_parts(element.geometry, element.origin, color, opacity, reader, failures)
            getattr(out, group).extend(parts)
            for filename, why, box in failures:
                if box is not None:
                    problems.append(MeshProblem(name, group, filename, why, "bounding box"))
                elif group == "visual":
                    missing_visual.append((filename, why))
                else:
                    problems.append(MeshProblem(name, group, filename, why))
    stand_ins = [p for p in out.collision if not p.stand_in] if missing_visual else []
    for filename, why in missing_visual:
        problems.append(MeshProblem(name, "visual", filename, why, "collision geometry" if stand_ins else None))
    if stand_ins and not out.visual:
        out.visual = [Part(p.vertices, p.faces, DEFAULT_COLOR, 0.6, p.source, stand_in=True) for p in stand_ins]
    return out


def robot_geometry(robot: Robot, package_paths: Sequence[str | os.PathLike[str]] = (),
                   max_faces: int | None = None) -> RobotGeometry:
    """Every link's visual and collision geometry, in its link frame; meshes read in robokin's
    limited worker (``max_faces``: the most triangles one file may have, default
    :data:`robokin.io.meshes.MAX_FACES`)."""
    from ..io.meshes import MAX_FACES, new_run

    new_run()  # the meshes of one robot share robokin's budget of a run (count, bytes, seconds)
    base_dir = os.path.dirname(os.path.abspath(robot.source)) if robot.source else os.getcwd()
    reader = _MeshReader(base_dir, [os.fspath(p) for p in package_paths], max_faces or MAX_FACES)
    named = {m.name: m for m in robot.materials if m.name is not None}
    problems: list[MeshProblem] = []
    links = {}
    for link in robot.links:
        if link.name is not None and link.name not in links:
            links[link.name] = _link_geometry(link, named, reader, problems)
    return RobotGeometry(links, problems)
