"""A picture of a robot's kinematic skeleton at one configuration (matplotlib, headless).

Links are segments from joint to joint (from the origin of the parent link's frame to the origin of
the child's, which is where the joint sits in URDF and in a DH table); joint axes are arrows (a
revolute joint's arrow is its rotation axis, a prismatic joint's its direction of travel); the
frames of the named links are drawn as x (red), y (green), z (blue) triads. For a DH table every
link frame is the table's frame i, so the picture is the table's DH frame diagram.
The axes are scaled equally, in metres, in the frame of ``base``.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError, UnknownNameError
from ._plot import new_figure, save_figure

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["skeleton", "plot_skeleton", "Skeleton"]

_AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")


class Skeleton:
    """What is drawn, as data (positions in the frame of ``base``, [m]).

    Attributes:
        poses: link name -> T_base_link, shape (4, 4).
        segments: (parent link, child link, start (3,), end (3,)) per joint of the tree.
        axes: (joint name, kind "R" or "P", point (3,), unit direction (3,)) per elementary motion,
            at the frame the motion leads to (for a 1-dof joint: the child link's origin).
        frames: the links whose frames are drawn.
        size: the largest distance between two link origins (at least 0.1 m), for arrow lengths.
    """

    def __init__(self, poses: dict[str, np.ndarray], segments: list, axes: list, frames: list[str]) -> None:
        self.poses, self.segments, self.axes, self.frames = poses, segments, axes, frames
        points = np.array([T[:3, 3] for T in poses.values()])
        span = float(np.ptp(points, axis=0).max()) if len(points) > 1 else 0.0
        self.size = max(span, 0.1)


def _motion_matrix(kind: str, axis: np.ndarray, value: float) -> np.ndarray:
    """The 4x4 of a rotation by ``value`` [rad] about the unit ``axis`` (Rodrigues), or a
    translation by ``value`` [m] along it."""
    M = np.eye(4)
    if kind == "P":
        M[:3, 3] = value * axis
        return M
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    M[:3, :3] = np.eye(3) + np.sin(value) * K + (1.0 - np.cos(value)) * (K @ K)
    return M


def _leaves(robot: Robot) -> list[str]:
    parents = {j.parent for j in robot.tree_joints}
    return [name for name in robot.link_names if name not in parents]


def skeleton(robot: Robot, q: Any = None, *, base: str | None = None,
             frames: Sequence[str] | None = None) -> Skeleton:
    """The skeleton at configuration ``q`` (shape (dof,), [rad, m]).

    Args:
        frames: links whose frames to draw; ``["all"]`` for every link; None for the root and the
            leaves (every link for a DH table, whose link frames are the DH frames).
    """
    cr = robot.compiled
    poses = robot.fk(q, base=base)
    assert isinstance(poses, dict)
    if frames is None:
        names = list(cr.link_names) if robot.source_format == "dh" else [cr.link_names[0], *_leaves(robot)]
    elif list(frames) == ["all"]:
        names = list(cr.link_names)
    else:
        names = []
        for name in frames:
            if name not in cr.link_index:
                raise UnknownNameError("link", name, cr.link_names)
            names.append(name)
    from ..kinematics.fk import as_configuration

    qv = as_configuration(cr, q)
    if qv.ndim != 1:
        raise ModelError(f"plot one configuration: q must have shape ({cr.dof},), not {qv.shape}")
    segments = []
    axes = []
    for link in cr.links[1:]:
        parent = cr.links[link.parent].name
        segments.append((parent, link.name, poses[parent][:3, 3], poses[link.name][:3, 3]))
        # walk the joint's motions from its origin: each axis is in the frame its earlier motions made
        T = poses[parent] @ link.T_parent_joint
        for m in link.motions:
            motion = cr.motions[m]
            value = motion.multiplier * qv[motion.variable] + motion.offset
            T = T @ _motion_matrix(motion.kind, np.asarray(motion.axis), value)
            # drawn where the motion leaves the frame (its own motion does not turn its axis)
            direction = T[:3, :3] @ np.asarray(motion.axis)
            axes.append((motion.joint, motion.kind, T[:3, 3].copy(), direction / np.linalg.norm(direction)))
    return Skeleton(poses, segments, axes, list(dict.fromkeys(names)))


def plot_skeleton(robot: Robot, q: Any, path: str | os.PathLike[str], *, base: str | None = None,
                  frames: Sequence[str] | None = None, view: tuple[float, float] = (-60.0, 25.0),
                  labels: bool = True, protect: Iterable[str | os.PathLike[str]] = ()) -> Any:
    """Draw the skeleton (see :func:`skeleton`) to ``path`` (.png or .svg), written atomically.

    Args:
        view: (azimuth, elevation) of the camera [deg].
        labels: write link names beside their frames.

    Returns:
        The matplotlib Figure (its data is :func:`skeleton`'s).
    """
    sk = skeleton(robot, q, base=base, frames=frames)
    fig = new_figure(7.0, 6.5)
    ax = fig.add_subplot(projection="3d")
    if sk.segments:   # one collection: a line per segment costs milliseconds each on a long chain
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        lines = np.array([(a, b) for _, _, a, b in sk.segments])
        ax.add_collection3d(Line3DCollection(lines, colors="0.25", linewidths=3.0, capstyle="round"))
    origins = np.array([T[:3, 3] for T in sk.poses.values()])
    ax.scatter(*origins.T, color="0.1", s=14, depthshade=False)
    arrow = 0.12 * sk.size
    for kind in ("R", "P"):
        items = [(p, d) for _, k, p, d in sk.axes if k == kind]
        if items:
            P = np.array([p for p, _ in items])
            D = np.array([d for _, d in items]) * arrow
            ax.quiver(*P.T, *D.T, color="tab:orange" if kind == "R" else "tab:purple", linewidth=1.8,
                      arrow_length_ratio=0.25, label="revolute axis" if kind == "R" else "prismatic axis")
    triad = 0.08 * sk.size
    for name in sk.frames:
        T = sk.poses[name]
        for i in range(3):
            ax.quiver(*T[:3, 3], *(T[:3, i] * triad), color=_AXIS_COLORS[i], linewidth=1.2, arrow_length_ratio=0.2)
    centre = (origins.max(axis=0) + origins.min(axis=0)) / 2
    half = 0.55 * sk.size + triad
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    azim, elev = view
    ax.view_init(elev=elev, azim=azim)
    if sk.axes:
        ax.legend(loc="upper left", fontsize="small")
    base_name = base or robot.compiled.link_names[0]
    ax.set_title(f"{robot.name}: skeleton in {base_name} (frames: x red, y green, z blue)", fontsize="medium")
    if labels and sk.frames:
        from ._plot_labels import place_labels

        place_labels(fig, ax, [(name, sk.poses[name][:3, 3]) for name in sk.frames])
    save_figure(fig, path, protect=protect)
    return fig
