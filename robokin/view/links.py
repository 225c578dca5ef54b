"""The link/joint tree panel (a click selects a link and highlights it) and the selected link's pose,
as xyz, rpy and quaternion and as a ``robokin ik --pose`` argument."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .viewer import Viewer

__all__ = ["TreePanel", "PosePanel", "tree_rows", "pose_argument"]

_SELECTED = "yellow"


def tree_rows(robot: Any) -> list[tuple[str, int, str | None]]:
    """(link, depth, the joint that carries it) for every link of the tree, depth first."""
    cr = robot.compiled
    depth = [0] * len(cr.links)
    rows = []
    for i, link in enumerate(cr.links):
        if link.parent >= 0:
            depth[i] = depth[link.parent] + 1
        rows.append((link.name, depth[i], link.joint.name if link.joint is not None else None))
    return rows


def pose_argument(T: np.ndarray, deg: bool = False) -> str:
    """``--pose "X Y Z ROLL PITCH YAW"`` of T (4, 4) as ``robokin ik`` reads it: metres and URDF rpy
    in radians, or in degrees followed by ``--deg``."""
    from ..kinematics.transforms import rpy_from_matrix

    rpy = rpy_from_matrix(T)
    if deg:
        rpy = np.degrees(rpy)
    numbers = " ".join(f"{float(v):.6g}" for v in (*T[:3, 3], *rpy))
    return f'--pose "{numbers}"' + (" --deg" if deg else "")


class TreePanel:
    """A button per link, indented by depth; the selected one is yellow."""

    def __init__(self, gui: Any, viewer: Viewer) -> None:
        self.viewer = viewer
        self.buttons: dict[str, Any] = {}
        with gui.add_folder("Links", expand_by_default=len(viewer.robot.compiled.links) <= 40):
            for name, depth, joint in tree_rows(viewer.robot):
                label = "\u2003" * depth + ("\u2514 " if depth else "") + name
                hint = f"joint {joint!r} ({viewer.robot.joint(joint).type})" if joint else "the root link"
                button = gui.add_button(label, hint=hint, color="gray")
                button.on_click(lambda _event, link=name: viewer.select(link))
                self.buttons[name] = button

    def select(self, old: str | None, new: str | None) -> None:
        if old in self.buttons:
            self.buttons[old].color = "gray"  # type: ignore[index]
        if new in self.buttons:
            self.buttons[new].color = _SELECTED  # type: ignore[index]


class PosePanel:
    """The selected link's pose relative to the root: the numbers, and the ``--pose`` argument."""

    def __init__(self, gui: Any, viewer: Viewer) -> None:
        self.viewer = viewer
        with gui.add_folder("Selected link"):
            self.text = gui.add_markdown("Click a link in the scene or in Links.")
            self.pose = gui.add_text("As ik command", "", hint="robokin ik with this pose as --pose")

    def refresh(self, link: str | None, T: np.ndarray | None, deg: bool) -> None:
        if link is None or T is None:
            self.text.content = "Click a link in the scene or in Links."
            self.pose.value = ""
            return
        from ..kinematics.transforms import quat_xyzw_from_matrix, rpy_from_matrix

        rpy = rpy_from_matrix(T)
        unit = "deg" if deg else "rad"
        shown = np.degrees(rpy) if deg else rpy
        quat = quat_xyzw_from_matrix(T)
        root = self.viewer.robot.compiled.link_names[0]
        self.text.content = (
            f"**{link}** in `{root}`\n\n"
            f"xyz (m): {_numbers(T[:3, 3])}\n\n"
            f"rpy ({unit}): {_numbers(shown)}\n\n"
            f"quat xyzw: {_numbers(quat)}")
        self.pose.value = f"robokin ik {self.viewer.file_label} --tip {link} " + pose_argument(T, deg)


def _numbers(values: Any) -> str:
    return " ".join(f"{0.0 if abs(float(v)) < 5e-10 else float(v):.6g}" for v in values)
