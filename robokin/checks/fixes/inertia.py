"""Mass properties from geometry, and the nearest valid inertia tensor.

All tensors are in [kg m^2] about the stated point, lengths in [m], densities in [kg/m^3].
A solid's unit-density properties are (volume V [m^3], centroid c (3,) [m], J (3, 3) [m^5]: the
inertia at density 1 about the centroid); at density rho its mass is rho V and its tensor rho J.

- box, cylinder (along z), sphere and capsule (URDF 1.2: a cylinder of ``length`` along z capped
  by two hemispheres) in closed form;
- meshes through trimesh, in robokin's limited mesh worker (:func:`robokin.io.meshes.mesh_info`):
  the exact volume integral of a watertight mesh, else of its convex hull; ``<mesh scale>``
  applied to the second moments (non-uniform too);
- several solids summed with the parallel-axis theorem about their common centre of mass.
"""

from __future__ import annotations

import itertools
import math
import os
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Solid", "MassProperties", "solid_of", "link_solids", "combine", "nearest_valid_moments",
           "nearest_valid_tensor", "is_valid_tensor"]


@dataclass(frozen=True)
class Solid:
    """One solid in the link frame at density 1: volume [m^3], centroid (3,) [m], J (3, 3) [m^5]
    about the centroid, and how it was computed (for messages)."""

    volume: float
    centroid: np.ndarray
    J: np.ndarray
    how: str


@dataclass(frozen=True)
class MassProperties:
    """mass [kg], com (3,) [m] in the link frame, inertia (3, 3) [kg m^2] about the com in link axes."""

    mass: float
    com: np.ndarray
    inertia: np.ndarray
    how: str


def _box(x: float, y: float, z: float) -> tuple[float, np.ndarray]:
    V = x * y * z
    return V, V / 12.0 * np.diag([y * y + z * z, x * x + z * z, x * x + y * y])


def _cylinder(r: float, length: float) -> tuple[float, np.ndarray]:
    V = math.pi * r * r * length
    side = V * (3.0 * r * r + length * length) / 12.0
    return V, np.diag([side, side, V * r * r / 2.0])


def _sphere(r: float) -> tuple[float, np.ndarray]:
    V = 4.0 / 3.0 * math.pi * r ** 3
    return V, np.eye(3) * (0.4 * V * r * r)


def _capsule(r: float, length: float) -> tuple[float, np.ndarray]:
    """A cylinder of ``length`` and two hemispheres of radius ``r``: each hemisphere's centroid lies
    3r/8 from its flat face, its moment about a diameter through that centroid is 83/320 m r^2."""
    Vc, Jc = _cylinder(r, length)
    Vh = 2.0 / 3.0 * math.pi * r ** 3
    d = length / 2.0 + 3.0 * r / 8.0
    side = 2.0 * Vh * (83.0 / 320.0 * r * r + d * d)
    axial = 2.0 * 0.4 * Vh * r * r
    return Vc + 2.0 * Vh, Jc + np.diag([side, side, axial])


def _positive(*xs: Any) -> bool:
    try:
        return all(x is not None and math.isfinite(float(x)) and float(x) > 0 for x in xs)
    except (TypeError, ValueError):
        return False


def solid_of(shape: Any, mesh_path: str | None = None) -> Solid | str:
    """The unit-density solid of one shape in its own frame, or why there is none.

    Args:
        shape: a Box, Cylinder, Sphere, Capsule or Mesh of the model.
        mesh_path: the local file of a mesh (None: not found).
    """
    from ...model import Box, Capsule, Cylinder, Mesh, Sphere

    zero = np.zeros(3)
    if isinstance(shape, Box):
        if shape.size is None or not _positive(*shape.size):
            return "a box without a positive size"
        V, J = _box(*(float(s) for s in shape.size))
        return Solid(V, zero, J, "box")
    if isinstance(shape, Capsule):
        if not _positive(shape.radius, shape.length):
            return "a capsule without a positive radius and length"
        V, J = _capsule(float(shape.radius), float(shape.length))
        return Solid(V, zero, J, "capsule")
    if isinstance(shape, Cylinder):
        if not _positive(shape.radius, shape.length):
            return "a cylinder without a positive radius and length"
        V, J = _cylinder(float(shape.radius), float(shape.length))
        return Solid(V, zero, J, "cylinder")
    if isinstance(shape, Sphere):
        if not _positive(shape.radius):
            return "a sphere without a positive radius"
        V, J = _sphere(float(shape.radius))
        return Solid(V, zero, J, "sphere")
    if isinstance(shape, Mesh):
        return _mesh_solid(shape, mesh_path)
    return "a shape robokin has no volume for"


def _mesh_solid(shape: Any, mesh_path: str | None) -> Solid | str:
    from ...io.meshes import MeshInfo, mesh_info

    name = os.path.basename(str(shape.filename or "")) or "(unnamed)"
    if mesh_path is None:
        return f"mesh {name} is not found"
    info = mesh_info(mesh_path)
    if not isinstance(info, MeshInfo):
        return f"mesh {name} cannot be read ({info.reason})"
    if info.watertight and info.volume is not None and info.inertia is not None:
        V, c, J, how = info.volume, info.center_mass, info.inertia, f"mesh {name} (watertight: exact volume integral)"
    elif info.hull is not None:
        V, c, J = info.hull
        how = f"mesh {name} (not watertight: its convex hull)"
    else:
        return f"mesh {name} has no volume (not watertight, no convex hull)"
    scale = np.array(shape.scale if shape.scale is not None else (1.0, 1.0, 1.0), dtype=float)
    if not np.all(np.isfinite(scale)) or np.any(scale == 0):
        return f"mesh {name} has a zero scale"
    J = np.asarray(J, dtype=float)
    S = np.trace(J) / 2.0 * np.eye(3) - J          # second moments: integral of x x^T dV
    det = abs(float(np.prod(scale)))
    D = np.diag(scale)
    S = det * D @ S @ D
    return Solid(float(V) * det, scale * np.asarray(c, dtype=float), np.trace(S) * np.eye(3) - S, how)


def link_solids(link: Any, mesh_path_of: Any) -> tuple[list[Solid], str] | str:
    """The link's solids in the link frame: its collision geometry, or its visual geometry when
    it has no collision geometry; (solids, "collision" | "visual"), or why there are none."""
    for kind, items in (("collision", link.collisions), ("visual", link.visuals)):
        items = [i for i in items or () if i.geometry is not None and i.geometry.shapes]
        if not items:
            continue
        solids = []
        for item in items:
            if len(item.geometry.shapes) != 1:
                return f"a {kind} <geometry> holds {len(item.geometry.shapes)} shapes"
            shape = item.geometry.shapes[0]
            from ...model import Mesh

            got = solid_of(shape, mesh_path_of(shape) if isinstance(shape, Mesh) else None)
            if isinstance(got, str):
                return got
            pose = item.origin
            R = pose.rotation if pose is not None else np.eye(3)
            p = pose.translation if pose is not None else np.zeros(3)
            solids.append(Solid(got.volume, R @ got.centroid + p, R @ got.J @ R.T, got.how))
        return solids, kind
    return "the link has no geometry"


def combine(solids: list[Solid], *, mass: float | None = None, density: float | None = None) -> MassProperties:
    """The solids as one body: at ``mass`` (the density follows) or at ``density`` [kg/m^3].

    Parallel-axis theorem: I = sum_i rho J_i + m_i (|d_i|^2 E - d_i d_i^T), d_i = c_i - com.
    """
    V = sum(s.volume for s in solids)
    rho = float(mass) / V if mass is not None else float(density)  # type: ignore[arg-type]
    m = rho * V
    com = sum(s.volume * s.centroid for s in solids) / V
    inertia = np.zeros((3, 3))
    for s in solids:
        d = s.centroid - com
        inertia += rho * s.J + rho * s.volume * (float(d @ d) * np.eye(3) - np.outer(d, d))
    kinds = sorted({s.how for s in solids})
    how = ", ".join(kinds) if len(solids) == 1 else f"{len(solids)} shapes ({', '.join(kinds)}), parallel axes"
    return MassProperties(m, com, 0.5 * (inertia + inertia.T), f"{how}; density {rho:.4g} kg/m^3")


# --- the nearest valid tensor ------------------------------------------------------------------

#: the constraints on principal moments (a, b, c): each >= 0 and each pair's sum >= the third
_A = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]], dtype=float)


def nearest_valid_moments(moments: np.ndarray, margin: float) -> np.ndarray:
    """The principal moments nearest (Euclidean) to ``moments`` with each >= ``margin`` and each
    pair's sum >= the third + ``margin``: the projection onto a polyhedral cone, found exactly by
    projecting onto each face (every set of at most three active constraints) and keeping the
    nearest feasible point. Computed at the scale of the largest moment (the projection scales with
    it): moments of 1e306 kg m^2 would overflow the sums otherwise."""
    lam = np.asarray(moments, dtype=float)
    scale = max(float(np.abs(lam).max()), abs(float(margin)), 1e-300)
    if scale != 1.0:
        return scale * nearest_valid_moments(lam / scale, float(margin) / scale)
    b = np.full(6, float(margin))
    if np.all(_A @ lam >= b):
        return lam.copy()
    best, best_d = None, math.inf
    for k in (1, 2, 3):
        for rows in itertools.combinations(range(6), k):
            A = _A[list(rows)]
            G = A @ A.T
            if abs(np.linalg.det(G)) < 1e-12:
                continue
            x = lam - A.T @ np.linalg.solve(G, A @ lam - b[list(rows)])
            if np.all(_A @ x >= b - 1e-12 * max(1.0, float(np.abs(lam).max()))):
                d = float(np.linalg.norm(x - lam))
                if d < best_d:
                    best, best_d = x, d
    assert best is not None  # the cone is not empty: (1, 1, 1) * margin * 3 is inside
    return best


def nearest_valid_tensor(I: np.ndarray, margin: float) -> tuple[np.ndarray, float]:
    """(the valid tensor nearest to ``I`` in its principal moments, the largest change of a
    moment relative to the largest moment). The principal axes stay."""
    I = 0.5 * (np.asarray(I, dtype=float) + np.asarray(I, dtype=float).T)
    lam, V = np.linalg.eigh(I)
    new = nearest_valid_moments(lam, margin)
    scale = max(float(np.abs(lam).max()), 1e-300)
    return V @ np.diag(new) @ V.T, float(np.abs(new - lam).max()) / scale


def is_valid_tensor(I: np.ndarray) -> bool:
    """Positive definite and the triangle inequality, with Drake's tolerance (as IN01 and IN02)."""
    from .._geometry import drake_tolerance

    I = np.asarray(I, dtype=float)
    if not np.all(np.isfinite(I)):
        return False
    tol = drake_tolerance(I)
    a, b, c = np.linalg.eigvalsh(0.5 * (I + I.T))
    return bool(a > 0 and a + b >= c - tol)
