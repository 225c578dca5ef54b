"""Where the camera goes so that the whole robot is in view."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .geometry import RobotGeometry

__all__ = ["robot_points", "framing", "frame_client", "VIEW_DIRECTION"]

#: from the robot's centre towards the camera: in front (+x), to the left (+y), above (+z)
VIEW_DIRECTION = np.array([1.0, 0.8, 0.6]) / np.linalg.norm([1.0, 0.8, 0.6])
_UNIT_BOX = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=float)


def robot_points(link_names: tuple[str, ...], poses: np.ndarray, geometry: RobotGeometry) -> np.ndarray:
    """Points spanning the robot at a configuration: every link origin and the corners of each
    link's geometry bounds, in the root frame, shape (M, 3) [m]. ``poses``: (n_links, 4, 4)."""
    points = [poses[:, :3, 3]]
    for i, name in enumerate(link_names):
        parts = geometry.links.get(name)
        bounds = parts.bounds() if parts is not None else None
        if bounds is None:
            continue
        corners = bounds[0] + _UNIT_BOX * (bounds[1] - bounds[0])
        points.append(corners @ poses[i, :3, :3].T + poses[i, :3, 3])
    return np.concatenate(points)


def framing(points: np.ndarray, fov: float, aspect: float = 1.0) -> tuple[np.ndarray, np.ndarray, float]:
    """(camera position, look-at point, radius) that shows the sphere around ``points`` whole.

    Args:
        points: (M, 3) [m]; fov: the vertical field of view [rad]; aspect: width / height.
    """
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    points = points[np.all(np.isfinite(points), axis=1)]
    if len(points) == 0:
        points = np.zeros((1, 3))
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    radius = max(float(np.max(np.linalg.norm(points - centre, axis=1))), 0.05)
    half = 0.5 * min(fov, 2.0 * math.atan(math.tan(0.5 * fov) * max(aspect, 1e-3)))
    distance = 1.1 * radius / math.sin(max(half, 0.05))
    return centre + VIEW_DIRECTION * distance, centre, radius


def frame_client(client: Any, points: np.ndarray) -> None:
    """Point one browser's camera at the robot: look at its centre from :data:`VIEW_DIRECTION`,
    far enough that it fills the view."""
    camera = client.camera
    aspect = camera.aspect if getattr(camera, "aspect", 0) else 1.0
    position, look_at, radius = framing(points, float(camera.fov), float(aspect))
    with client.atomic():
        camera.up_direction = (0.0, 0.0, 1.0)
        camera.position = position  # first: setting the position moves look_at along with it
        camera.look_at = look_at
        camera.near = max(radius * 0.005, 1e-3)
        camera.far = max(radius * 200, 100.0)
