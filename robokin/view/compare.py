"""``--compare B``: description B as a translucent ghost over FILE, driven by the same joint values.

B's joint variables take FILE's values by name; B's variables FILE does not have stay at 0 (the
panel says which). What ``robokin diff`` reports about the two is listed beside it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["Ghost", "GHOST_COLOR", "diff_lines"]

GHOST_COLOR = (70, 140, 255)
GHOST_OPACITY = 0.35


def diff_lines(a: Robot, b: Robot) -> list[str]:
    """What ``robokin diff A B`` says: whether they move the same, then each finding."""
    from ..analysis.diff import diff

    try:
        report = diff(a, b)
    except RobokinError as exc:
        return [f"robokin diff cannot compare them: {exc}"]
    head = (f"move the same on {report.base_a} -> {report.tip_a}" if report.same
            else f"**move differently** on {report.base_a} -> {report.tip_a}")
    return [head, *(getattr(f, "message", str(f)) for f in report.findings)]


class Ghost:
    """B's scene (every visual in one translucent colour) and the map from FILE's variables."""

    def __init__(self, server: Any, robot_a: Robot, robot_b: Robot, label: str, size: float,
                 package_paths: Any = ()) -> None:
        from .geometry import robot_geometry
        from .scene import RobotScene

        self.robot_b, self.label = robot_b, label
        geometry = robot_geometry(robot_b, package_paths)
        self.problems = geometry.problems
        self.scene = RobotScene(server, robot_b, geometry, "/ghost", size, ghost=(GHOST_COLOR, GHOST_OPACITY))
        names_a = {n: i for i, n in enumerate(robot_a.compiled.joint_names)}
        names_b = robot_b.compiled.joint_names
        self._from_a = np.array([names_a.get(n, -1) for n in names_b], dtype=int)
        self.unmatched = [n for n, i in zip(names_b, self._from_a) if i < 0]
        self.diff = diff_lines(robot_a, robot_b)

    def configuration(self, q_a: np.ndarray) -> np.ndarray:
        """B's configuration for FILE's ``q_a``: shared names take its values, the others 0."""
        q_b = np.zeros(len(self._from_a))
        matched = self._from_a >= 0
        q_b[matched] = np.asarray(q_a, dtype=float)[self._from_a[matched]]
        return q_b

    def update(self, q_a: np.ndarray) -> None:
        poses = self.robot_b.fk(self.configuration(q_a))
        self.scene.update(np.stack(list(poses.values())))  # type: ignore[union-attr]

    def summary(self) -> str:
        matched = int(np.count_nonzero(self._from_a >= 0))
        text = [f"**{self.label}** as a ghost: {matched} of {len(self._from_a)} of its joints follow by name"]
        if self.unmatched:
            text.append("held at 0: " + ", ".join(f"`{n}`" for n in self.unmatched))
        text.append("robokin diff: " + "; ".join(self.diff))
        return "\n\n".join(text)
