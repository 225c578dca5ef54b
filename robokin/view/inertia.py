"""Inertia made visible: each link's equivalent box of uniform density and its centre of mass.

The equivalent box has the link's mass and principal moments: with principal moments
``I1, I2, I3`` about the principal axes (the eigenvectors of the tensor) and mass ``m``, a uniform
box of sides ``a, b, c`` along those axes has ``I1 = m (b^2 + c^2) / 12`` and so on, so

    a^2 = 6 (I2 + I3 - I1) / m,   b^2 = 6 (I1 + I3 - I2) / m,   c^2 = 6 (I1 + I2 - I3) / m.

A side whose square is negative is a tensor no body has (the triangle inequality fails): that box
is drawn flat in that direction and red. A wrong tensor shows at a glance as a box far larger or
smaller than the link.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["EquivalentBox", "equivalent_box", "inertia_boxes", "InertiaOverlay"]

_BOX_COLOR = (120, 80, 220)
_BAD_COLOR = (230, 30, 30)
_COM_COLOR = (20, 20, 20)


@dataclass(frozen=True)
class EquivalentBox:
    """The box of uniform density with a link's mass and inertia.

    Attributes:
        link: the link; mass [kg].
        size: side lengths (a, b, c) along the box's axes [m] (0 where the square was negative).
        T_link_box: the box's pose in the link frame (centre at the centre of mass, axes the
            principal axes, a proper rotation), shape (4, 4).
        valid: whether every squared side was >= 0 (the moments satisfy the triangle inequality).
    """

    link: str
    mass: float
    size: tuple[float, float, float]
    T_link_box: np.ndarray
    valid: bool


def equivalent_box(mass: float, I: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """(sides (3,) [m], principal axes R (3, 3) with det +1, valid) of the uniform box with mass
    ``mass`` [kg] > 0 and inertia tensor ``I`` (3, 3) [kg m^2] about its centre."""
    I = np.asarray(I, dtype=float)
    moments, R = np.linalg.eigh(0.5 * (I + I.T))
    if np.linalg.det(R) < 0:
        R[:, 2] = -R[:, 2]
    i1, i2, i3 = moments
    squares = 6.0 / mass * np.array([i2 + i3 - i1, i1 + i3 - i2, i1 + i2 - i3])
    tol = 1e-9 * max(float(np.max(np.abs(squares))), 1e-30)
    valid = bool(np.all(squares >= -tol) and np.all(moments >= -tol))
    return np.sqrt(np.clip(squares, 0.0, None)), R, valid


def inertia_boxes(robot: Robot) -> list[EquivalentBox]:
    """The equivalent box of every link of the tree with a positive, finite mass and a tensor."""
    out = []
    for name in robot.compiled.link_names:
        inertial = robot.link(name).inertial
        if inertial is None or inertial.mass is None or inertial.inertia is None:
            continue
        mass = float(inertial.mass)
        I = inertial.inertia.matrix
        if not (np.isfinite(mass) and mass > 0 and np.all(np.isfinite(I))):
            continue
        size, R, valid = equivalent_box(mass, I)
        T_link_inertial = inertial.origin.matrix if inertial.origin is not None else np.eye(4)
        T = np.eye(4)
        T[:3, :3] = T_link_inertial[:3, :3] @ R
        T[:3, 3] = T_link_inertial[:3, 3]
        out.append(EquivalentBox(name, mass, (float(size[0]), float(size[1]), float(size[2])), T, valid))
    return out


class InertiaOverlay:
    """Equivalent boxes and centre-of-mass spheres below the link frames of a :class:`RobotScene`,
    hidden until shown."""

    def __init__(self, server: Any, scene: Any, robot: Robot) -> None:
        from .scene import wxyz_from_matrices

        self.boxes = inertia_boxes(robot)
        self.box_nodes: list[Any] = []
        self.com_nodes: list[Any] = []
        radius = 0.015 * scene.size
        for k, box in enumerate(self.boxes):
            node = scene.frame_node(box.link)
            self.box_nodes.append(server.scene.add_box(
                f"{node}/inertia{k}", dimensions=tuple(max(s, 1e-4) for s in box.size),
                color=_BOX_COLOR if box.valid else _BAD_COLOR, opacity=0.35, wxyz=wxyz_from_matrices(box.T_link_box),
                position=box.T_link_box[:3, 3], cast_shadow=False, receive_shadow=False, visible=False))
            self.com_nodes.append(server.scene.add_icosphere(
                f"{node}/com{k}", radius=radius, color=_COM_COLOR, position=box.T_link_box[:3, 3],
                cast_shadow=False, visible=False))

    def show_boxes(self, visible: bool) -> None:
        for node in self.box_nodes:
            node.visible = visible

    def show_com(self, visible: bool) -> None:
        for node in self.com_nodes:
            node.visible = visible

    def summary(self) -> str:
        """One line for the panel: how many boxes, and which tensors no body has."""
        bad = [b.link for b in self.boxes if not b.valid]
        text = f"{len(self.boxes)} links with mass and inertia"
        if bad:
            text += f"; no body has the tensor of: {', '.join(bad)} (red)"
        return text
