"""One robot's nodes in a viser scene: a frame per link moved by FK, its meshes, axes and skeleton.

Every link of the kinematic tree is a frame node ``ROOT/l<i>`` placed at T_root_link; its visual
and collision parts, its joint's axis (an arrow along the axis of the joint that carries it, in the
child frame, where URDF expresses it) and its inertia overlay hang below it, so a configuration
change moves only frames. The skeleton (segments from each link's origin to its parent's) is one
node in world coordinates.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from .geometry import COLLISION_COLOR, RobotGeometry

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["RobotScene", "wxyz_from_matrices", "GROUPS", "HIGHLIGHT"]

#: what the toggles show and hide
GROUPS = ("visual", "collision", "frames", "axes", "skeleton")
#: the colour of the selected link [RGB]
HIGHLIGHT = (255, 196, 0)
_AXIS_COLORS = {"revolute": (40, 110, 255), "continuous": (40, 110, 255), "prismatic": (0, 170, 90)}


def wxyz_from_matrices(T: np.ndarray) -> np.ndarray:
    """Unit quaternions (w, x, y, z) of the rotations of T, shape (..., 4, 4) or (..., 3, 3) -> (..., 4)."""
    from ..kinematics.transforms import quat_xyzw_from_matrix

    q = quat_xyzw_from_matrix(T)
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)


class RobotScene:
    """The scene nodes of one robot.

    Args:
        server: the viser server.
        robot: the description (its compiled tree gives the links, in order).
        geometry: the parts of each link (:func:`robokin.view.geometry.robot_geometry`).
        root: the scene path under which everything is added (``/robot``).
        size: the robot's size [m]; axes and arrows scale with it.
        ghost: (RGB, opacity) to draw every visual part in, for a translucent copy; None for the
            parts' own colours.
        on_click: called with a link name when one of its visual parts is clicked.
    """

    def __init__(self, server: Any, robot: Robot, geometry: RobotGeometry, root: str, size: float,
                 ghost: tuple[tuple[int, int, int], float] | None = None,
                 on_click: Callable[[str], None] | None = None) -> None:
        self.server, self.robot, self.root, self.size = server, robot, root, max(float(size), 1e-3)
        self.ghost = ghost
        cr = robot.compiled
        self.link_names: tuple[str, ...] = cr.link_names
        self.frames: list[Any] = []
        self.visuals: dict[str, list[tuple[Any, tuple[int, int, int]]]] = {}
        self.collisions: dict[str, list[Any]] = {}
        self.axes: dict[str, Any] = {}
        self._tint: dict[str, tuple[int, int, int]] = {}
        self._selected: str | None = None
        self._last: np.ndarray | None = None
        left_out = any(p.group == "visual" and p.drawn_as is None for p in geometry.problems)
        self._visible = {"visual": True, "collision": False, "frames": False, "axes": False,
                         "skeleton": ghost is None and (left_out or not any(g.visual for g in geometry.links.values()))}
        axes_length = 0.12 * self.size
        self.root_frame = server.scene.add_frame(root, show_axes=False)
        for i, link in enumerate(cr.links):
            frame = server.scene.add_frame(f"{root}/l{i}", show_axes=False, axes_length=axes_length,
                                           axes_radius=axes_length / 25)
            self.frames.append(frame)
            parts = geometry.links.get(link.name)
            self.visuals[link.name] = []
            self.collisions[link.name] = []
            if parts is not None:
                self._add_parts(i, link.name, parts, ghost, on_click)
            if ghost is None and link.joint is not None and link.joint.type in _AXIS_COLORS:
                self._add_axis(i, link.name, link.joint.type, link.joint.effective_axis)
        self.skeleton = self.marker = None
        if ghost is None:
            self.skeleton = server.scene.add_line_segments(
                f"{root}/skeleton", np.zeros((max(len(cr.links) - 1, 1), 2, 3)), (90, 90, 90),
                thickness=3.0, thickness_units="screen", visible=self._visible["skeleton"])

    # -- building ---------------------------------------------------------------------------------

    def _add_parts(self, i: int, name: str, parts: Any, ghost: tuple[tuple[int, int, int], float] | None,
                   on_click: Callable[[str], None] | None) -> None:
        scene = self.server.scene
        for k, part in enumerate(parts.visual):
            color, opacity = (ghost[0], ghost[1]) if ghost is not None else (part.color, part.opacity)
            handle = scene.add_mesh_simple(f"{self.root}/l{i}/v{k}", part.vertices, part.faces, color=color,
                                           opacity=opacity, flat_shading=True, side="double",
                                           cast_shadow=False, receive_shadow=False)  # no light casts shadows
            if on_click is not None:
                handle.on_click(lambda _event, link=name: on_click(link))
            self.visuals[name].append((handle, color))
        if ghost is not None:
            return
        for k, part in enumerate(parts.collision):
            self.collisions[name].append(scene.add_mesh_simple(
                f"{self.root}/l{i}/c{k}", part.vertices, part.faces, color=COLLISION_COLOR, opacity=0.55,
                flat_shading=True, side="double", cast_shadow=False, receive_shadow=False, visible=False))

    def _add_axis(self, i: int, name: str, kind: str, axis: tuple[float, float, float]) -> None:
        a = np.asarray(axis, dtype=float)
        norm = float(np.linalg.norm(a))
        if not np.isfinite(norm) or norm < 1e-12:
            return
        length = 0.25 * self.size
        points = np.array([[[0.0, 0.0, 0.0], (a / norm * length).tolist()]])
        self.axes[name] = self.server.scene.add_arrows(
            f"{self.root}/l{i}/axis", points, _AXIS_COLORS[kind], shaft_radius=length / 40,
            head_radius=length / 14, head_length=length / 5, visible=False)

    # -- updating ---------------------------------------------------------------------------------

    def update(self, poses: np.ndarray) -> None:
        """Move every link frame to its pose: ``poses`` (n_links, 4, 4), T_root_link in tree order.
        Frames whose pose did not change are not sent."""
        poses = np.asarray(poses, dtype=float)
        changed = np.ones(len(poses), dtype=bool) if self._last is None or self._last.shape != poses.shape \
            else np.any(np.abs(poses - self._last) > 1e-12, axis=(1, 2))
        self._last = poses.copy()
        if not changed.any():
            return
        wxyz = wxyz_from_matrices(poses)
        with self.server.atomic():
            for i in np.flatnonzero(changed):
                self.frames[i].position = poses[i, :3, 3]
                self.frames[i].wxyz = wxyz[i]
            if self.skeleton is not None and len(poses) > 1:
                parents = [link.parent for link in self.robot.compiled.links[1:]]
                self.skeleton.points = np.stack([poses[parents, :3, 3], poses[1:, :3, 3]], axis=1).astype(np.float32)

    def set_visible(self, group: str, visible: bool) -> None:
        """Show or hide one of :data:`GROUPS`."""
        self._visible[group] = bool(visible)
        with self.server.atomic():
            if group == "visual":
                for handles in self.visuals.values():
                    for handle, _ in handles:
                        handle.visible = visible
            elif group == "collision":
                for handles in self.collisions.values():
                    for handle in handles:
                        handle.visible = visible
            elif group == "frames":
                for frame in self.frames:
                    frame.show_axes = visible
            elif group == "axes":
                for arrow in self.axes.values():
                    arrow.visible = visible
            elif group == "skeleton" and self.skeleton is not None:
                self.skeleton.visible = visible

    def visible(self, group: str) -> bool:
        return self._visible.get(group, False)

    def set_tint(self, tints: dict[str, tuple[int, int, int]]) -> None:
        """Colour these links (link -> RGB) instead of their materials; {} restores them."""
        old = set(self._tint)
        self._tint = dict(tints)
        for name in old | set(self._tint):
            self._apply_color(name)

    def select(self, link: str | None) -> None:
        """Highlight ``link`` (None: no link): its visual parts, and a sphere at its origin (seen
        also where the link has no geometry)."""
        old, self._selected = self._selected, link
        for name in {old, link} - {None}:
            self._apply_color(name)  # type: ignore[arg-type]
        if self.marker is not None:
            self.marker.remove()
            self.marker = None
        if link is not None and self.ghost is None:
            self.marker = self.server.scene.add_icosphere(
                f"{self.frame_node(link)}/selected", radius=0.025 * self.size, color=HIGHLIGHT, cast_shadow=False)

    def color_of(self, link: str) -> tuple[int, int, int] | None:
        """The colour the link's first visual part is drawn in now."""
        handles = self.visuals.get(link) or []
        return tuple(handles[0][0].color) if handles else None  # type: ignore[return-value]

    def _apply_color(self, name: str) -> None:
        color = HIGHLIGHT if name == self._selected else self._tint.get(name)
        with self.server.atomic():
            for handle, own in self.visuals.get(name, ()):
                handle.color = color if color is not None else own

    def color_axis(self, link: str, color: tuple[int, int, int] | None) -> None:
        """Colour the axis arrow of the joint that carries ``link`` (None: its own colour), and
        show it when coloured."""
        arrow = self.axes.get(link)
        if arrow is None:
            return
        joint = self.robot.compiled.links[self.robot.compiled.link_index[link]].joint
        own = _AXIS_COLORS.get(joint.type if joint is not None else "", (40, 110, 255))
        arrow.colors = np.array([color or own], dtype=np.uint8)
        if color is not None:
            arrow.visible = True

    def frame_node(self, link: str) -> str:
        """The scene path of a link's frame (overlays hang below it)."""
        return f"{self.root}/l{self.robot.compiled.link_index[link]}"

    def remove(self) -> None:
        """Take every node of this robot out of the scene."""
        self.root_frame.remove()
