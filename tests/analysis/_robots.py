"""Small robots with closed-form workspaces, written as URDF strings, and an independent planar IK.

Every arm lies in the xy plane of its base (all joint axes along z) unless said otherwise:

- ``two_r(l1, l2)``: joint q1 at the base, q2 at distance l1 along link 1, the tip ``tool`` at l2
  along link 2; continuous joints, or revolute with the limits given.
- ``three_r(l1, l2, l3)``: the same with a third joint, the tool l3 beyond it.
- ``shell(a, b)``: yaw (z, continuous), pitch (y, [-pi/2, pi/2]), then a prismatic joint along x
  in [a, b]: the tip sweeps the spherical shell a <= r <= b.
- ``shell_wrist(a, b, lt)``: the shell arm carrying a spherical wrist (continuous z, y, z joints
  whose axes meet at the slider's end) and a tool lt along the last z axis: 6 dof, every
  orientation at every wrist centre in the shell.
"""

from __future__ import annotations

import math

import numpy as np

from robokin.io import robot_from_urdf_string
from robokin.model import Robot


def _joint(name: str, parent: str, child: str, xyz: str, lower: float | None, upper: float | None,
           axis: str = "0 0 1", kind: str | None = None) -> str:
    if kind is None:
        kind = "continuous" if lower is None else "revolute"
    limit = "" if lower is None else f'<limit lower="{lower!r}" upper="{upper!r}" effort="1" velocity="1"/>'
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}"/><axis xyz="{axis}"/>{limit}</joint>')


def two_r(l1: float, l2: float, lower: float | None = None, upper: float | None = None) -> Robot:
    text = ('<robot name="two_r"><link name="base"/><link name="link1"/><link name="link2"/><link name="tool"/>'
            + _joint("q1", "base", "link1", "0 0 0", lower, upper)
            + _joint("q2", "link1", "link2", f"{l1!r} 0 0", lower, upper)
            + f'<joint name="tool_fix" type="fixed"><parent link="link2"/><child link="tool"/>'
              f'<origin xyz="{l2!r} 0 0"/></joint></robot>')
    return robot_from_urdf_string(text, "two_r.urdf")


def three_r(l1: float, l2: float, l3: float) -> Robot:
    text = ('<robot name="three_r"><link name="base"/><link name="link1"/><link name="link2"/>'
            '<link name="link3"/><link name="tool"/>'
            + _joint("q1", "base", "link1", "0 0 0", None, None)
            + _joint("q2", "link1", "link2", f"{l1!r} 0 0", None, None)
            + _joint("q3", "link2", "link3", f"{l2!r} 0 0", None, None)
            + f'<joint name="tool_fix" type="fixed"><parent link="link3"/><child link="tool"/>'
              f'<origin xyz="{l3!r} 0 0"/></joint></robot>')
    return robot_from_urdf_string(text, "three_r.urdf")


def shell(a: float, b: float) -> Robot:
    text = ('<robot name="shell"><link name="base"/><link name="yaw"/><link name="pitch"/><link name="tip"/>'
            + _joint("q1", "base", "yaw", "0 0 0", None, None)
            + _joint("q2", "yaw", "pitch", "0 0 0", -math.pi / 2, math.pi / 2, axis="0 1 0")
            + _joint("r", "pitch", "tip", "0 0 0", a, b, axis="1 0 0", kind="prismatic")
            + "</robot>")
    return robot_from_urdf_string(text, "shell.urdf")


def shell_wrist(a: float, b: float, lt: float) -> Robot:
    text = ('<robot name="shell_wrist"><link name="base"/><link name="yaw"/><link name="pitch"/><link name="slide"/>'
            '<link name="w1"/><link name="w2"/><link name="w3"/><link name="tool"/>'
            + _joint("q1", "base", "yaw", "0 0 0", None, None)
            + _joint("q2", "yaw", "pitch", "0 0 0", -math.pi / 2, math.pi / 2, axis="0 1 0")
            + _joint("r", "pitch", "slide", "0 0 0", a, b, axis="1 0 0", kind="prismatic")
            + _joint("q4", "slide", "w1", "0 0 0", None, None, axis="0 0 1")
            + _joint("q5", "w1", "w2", "0 0 0", None, None, axis="0 1 0")
            + _joint("q6", "w2", "w3", "0 0 0", None, None, axis="0 0 1")
            + f'<joint name="tool_fix" type="fixed"><parent link="w3"/><child link="tool"/>'
              f'<origin xyz="0 0 {lt!r}"/></joint></robot>')
    return robot_from_urdf_string(text, "shell_wrist.urdf")


class PlanarThreeRIK:
    """Closed-form IK of ``three_r`` (no joint limits), verified by robokin's FK: the independent
    stand-in for batch IK. A target is reachable when it lies in the plane z = 0 with its z axis
    along the base's, and the wrist point w = p - l3 (cos phi, sin phi) satisfies
    |l1 - l2| <= |w| <= l1 + l2 (the 2R ring)."""

    def __init__(self, l1: float, l2: float, l3: float) -> None:
        self.l1, self.l2, self.l3 = l1, l2, l3
        self.calls = 0
        self.targets = 0

    def __call__(self, robot: Robot, T: np.ndarray, tip: str, base: str | None) -> np.ndarray:
        self.calls += 1
        self.targets += len(T)
        l1, l2, l3 = self.l1, self.l2, self.l3
        phi = np.arctan2(T[:, 1, 0], T[:, 0, 0])
        in_plane = (np.abs(T[:, 2, 3]) < 1e-12) & (np.abs(T[:, 2, 2] - 1.0) < 1e-12)
        wx = T[:, 0, 3] - l3 * np.cos(phi)
        wy = T[:, 1, 3] - l3 * np.sin(phi)
        c2 = (wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2 * l1 * l2)
        ok = in_plane & (np.abs(c2) <= 1.0)
        q2 = np.arccos(np.clip(c2, -1.0, 1.0))
        q1 = np.arctan2(wy, wx) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))
        q = np.stack([q1, q2, phi - q1 - q2], axis=-1)
        T_reached = robot.fk(q, link=tip, base=base)
        err = np.abs(T_reached - T).max(axis=(1, 2))
        return ok & (err < 1e-9)
