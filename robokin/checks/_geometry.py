"""Inertia of simple solids, and the bounding solid of a link's collision geometry.

Used by the physics rules to judge whether a link's ``<inertia>`` is plausible for its shape.
All tensors are about the solid's centroid in [kg m^2]; lengths in [m], masses in [kg].

Principal moments ``(a, b, c)`` of any rigid body satisfy the triangle inequality
``a + b >= c`` (and permutations); :func:`drake_tolerance` is the slack Drake allows
(``RotationalInertia::CouldBePhysicallyValid``: ``10 * eps * max(1, trace / 2)``).
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass

import numpy as np

__all__ = [
    "box_inertia", "cylinder_inertia", "sphere_inertia", "principal_moments", "drake_tolerance",
    "BoundingSolid", "bounding_solid", "mesh_extents",
]


def box_inertia(mass: float, size: tuple[float, float, float]) -> np.ndarray:
    """Solid box of side lengths ``size`` = (x, y, z) [m]: diagonal (3, 3) tensor [kg m^2]."""
    x, y, z = (float(s) for s in size)
    return mass / 12.0 * np.diag([y * y + z * z, x * x + z * z, x * x + y * y])


def cylinder_inertia(mass: float, radius: float, length: float) -> np.ndarray:
    """Solid cylinder along z: ``m(3r^2 + l^2)/12`` about x and y, ``m r^2 / 2`` about z."""
    side = mass * (3.0 * radius * radius + length * length) / 12.0
    return np.diag([side, side, mass * radius * radius / 2.0])


def sphere_inertia(mass: float, radius: float) -> np.ndarray:
    """Solid sphere: ``2/5 m r^2`` about every axis."""
    return np.eye(3) * (0.4 * mass * radius * radius)


def principal_moments(I: np.ndarray) -> np.ndarray:
    """Eigenvalues of a symmetric (3, 3) tensor, ascending, shape (3,).

    Symmetrized as (I + I^T) / 2 with the halving first, so that entries near the largest float
    do not overflow. Remembered for the last tensors seen (several IN rules ask about each link's
    tensor; a big robot asks tens of thousands of times)."""
    I = np.asarray(I, dtype=float)
    return _moments_of(I.tobytes()).copy() if I.shape == (3, 3) else np.linalg.eigvalsh(0.5 * I + 0.5 * I.T)


@functools.lru_cache(maxsize=65536)
def _moments_of(data: bytes) -> np.ndarray:
    I = np.frombuffer(data, dtype=float).reshape(3, 3)
    return np.linalg.eigvalsh(0.5 * I + 0.5 * I.T)


def drake_tolerance(I: np.ndarray) -> float:
    """Drake's slack for the validity tests of a (3, 3) inertia tensor [kg m^2]."""
    return 10.0 * float(np.finfo(float).eps) * max(1.0, float(np.trace(I)) / 2.0)


@dataclass(frozen=True)
class BoundingSolid:
    """A solid standing in for a link's collision geometry.

    Attributes:
        description: for messages, e.g. ``"solid box 0.1x0.1x0.3 m"``.
        R_link_solid: rotation of the solid's frame in the link frame, shape (3, 3).
        kind: ``"box"``, ``"cylinder"`` or ``"sphere"``.
        dims: box (x, y, z); cylinder (radius, length); sphere (radius,) [m].
    """

    description: str
    R_link_solid: np.ndarray
    kind: str
    dims: tuple[float, ...]

    def inertia(self, mass: float) -> np.ndarray:
        """The solid's tensor at ``mass`` [kg], about its centroid, in the link frame."""
        if self.kind == "box":
            I = box_inertia(mass, self.dims)  # type: ignore[arg-type]
        elif self.kind == "cylinder":
            I = cylinder_inertia(mass, *self.dims)
        else:
            I = sphere_inertia(mass, self.dims[0])
        R = self.R_link_solid
        return R @ I @ R.T


def _fmt(x: float) -> str:
    return f"{x:.3g}"


def mesh_extents(path: str | os.PathLike[str]) -> tuple[float, float, float] | None:
    """Axis-aligned extents (x, y, z) of the mesh file in its own units, or None when it gives
    none (see :func:`robokin.io.meshes.mesh_info`: loaded in a limited worker, cached across
    runs; a failure is AS04's finding, not this function's)."""
    from ..io.meshes import MeshInfo, mesh_info

    info = mesh_info(path)
    if not isinstance(info, MeshInfo):
        return None
    ext = info.extents
    if not all(np.isfinite(e) for e in ext):
        return None
    return ext


def bounding_solid(shapes: list[tuple[object, np.ndarray, np.ndarray]],
                   mesh_path_of=None) -> BoundingSolid | None:
    """The solid standing in for a link's collision shapes.

    Args:
        shapes: (shape, R_link_shape (3, 3), p_link_shape (3,)) for each collision shape.
        mesh_path_of: callable mesh -> local file path or None (mesh shapes are skipped without).

    Returns:
        One shape: its own solid (a mesh becomes the box of its scaled bounds). Several: the
        axis-aligned box, in the link frame, bounding all of them. None when a size is unknown,
        not positive, or a mesh cannot be read.
    """
    from ..model import Box, Cylinder, Mesh, Sphere

    solids: list[tuple[BoundingSolid, np.ndarray]] = []
    for shape, R, p in shapes:
        if isinstance(shape, Box) and shape.size is not None:
            dims = tuple(float(v) for v in shape.size)
            solid = BoundingSolid(f"solid box {'x'.join(_fmt(d) for d in dims)} m", R, "box", dims)
        elif isinstance(shape, Cylinder) and shape.radius is not None and shape.length is not None:
            dims = (float(shape.radius), float(shape.length))
            solid = BoundingSolid(f"solid cylinder r={_fmt(dims[0])} m l={_fmt(dims[1])} m", R, "cylinder", dims)
        elif isinstance(shape, Sphere) and shape.radius is not None:
            dims = (float(shape.radius),)
            solid = BoundingSolid(f"solid sphere r={_fmt(dims[0])} m", R, "sphere", dims)
        elif isinstance(shape, Mesh) and mesh_path_of is not None:
            path = mesh_path_of(shape)
            ext = mesh_extents(path) if path is not None else None
            if ext is None:
                return None
            scale = shape.scale if shape.scale is not None else (1.0, 1.0, 1.0)
            dims = tuple(abs(float(e) * float(s)) for e, s in zip(ext, scale))
            solid = BoundingSolid(f"solid box {'x'.join(_fmt(d) for d in dims)} m bounding mesh "
                                  f"{os.path.basename(str(shape.filename))}", R, "box", dims)
        else:
            return None
        if not all(np.isfinite(d) and d > 0 for d in solid.dims):
            return None
        solids.append((solid, np.asarray(p, dtype=float)))
    if not solids:
        return None
    if len(solids) == 1:
        return solids[0][0]
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for solid, p in solids:
        half = _half_extents(solid)
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
        pts = corners @ solid.R_link_solid.T + p
        lo, hi = np.minimum(lo, pts.min(axis=0)), np.maximum(hi, pts.max(axis=0))
    dims = tuple(float(d) for d in hi - lo)
    return BoundingSolid(f"solid box {'x'.join(_fmt(d) for d in dims)} m bounding {len(solids)} "
                         "collision shapes", np.eye(3), "box", dims)


def _half_extents(solid: BoundingSolid) -> np.ndarray:
    if solid.kind == "box":
        return np.asarray(solid.dims) / 2.0
    if solid.kind == "cylinder":
        r, length = solid.dims
        return np.array([r, r, length / 2.0])
    return np.full(3, solid.dims[0])
