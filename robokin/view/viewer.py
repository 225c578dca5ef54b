"""The viewer: a viser server showing one robot, its panels, and the configuration they share.

:class:`Viewer` owns the configuration ``q`` (radians and metres, ``robot.joint_names`` order).
Every change goes through :meth:`Viewer.set_configuration`, which runs FK once for every link and
moves the scene, the ghost, the sliders, the pose readout and the IK handle. viser runs callbacks
on a thread pool; one lock orders them.
"""

from __future__ import annotations

import contextlib
import io
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["Viewer", "ViewOptions"]


@dataclass
class ViewOptions:
    """What ``robokin view`` was asked for (see the command's options)."""

    package_paths: tuple[str, ...] = ()
    solver: str = "auto"
    check: bool = False
    compare: str | None = None
    workspace: str | None = None
    watch: bool = False
    tip: str | None = None
    deg: bool = False
    xacro_args: dict[str, str] = field(default_factory=dict)


def _quiet(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """Call ``fn`` with its prints to stdout swallowed (viser prints a banner of its own)."""
    with contextlib.redirect_stdout(io.StringIO()):
        return fn(*args, **kwargs)


class Viewer:
    """One robot in a browser.

    Args:
        path: the description file (shown in the panel and in the commands it offers).
        load: path -> Robot (the command passes its loader, which warns on stderr); also used by
            ``--watch`` and for ``--compare``.
        options: :class:`ViewOptions`.
    """

    def __init__(self, path: str, load: Callable[[str], Robot], options: ViewOptions | None = None) -> None:
        self.path, self.load_robot, self.options = path, load, options or ViewOptions()
        self.file_label = os.path.relpath(path) if not os.path.isabs(path) else path
        self.lock = threading.RLock()
        self.server: Any = None
        self.robot = load(path)
        if self.options.tip is not None and self.options.tip not in self.robot.compiled.link_index:
            from ..errors import UnknownNameError

            raise UnknownNameError("link", self.options.tip, self.robot.compiled.link_names)
        self.compare_robot = load(self.options.compare) if self.options.compare else None
        self.deg = self.options.deg
        self.selected: str | None = None
        self.findings: list[Any] = []
        self.inertia = self.voxels = self.ghost = self.ik = None
        self._watcher: threading.Thread | None = None
        self._stop = threading.Event()
        self._voxel_map = None
        if self.options.workspace:
            from .voxels import load_voxels

            self._voxel_map = load_voxels(self.options.workspace, self.robot)
        self.geometry = self._geometry(self.robot)

    # -- life -------------------------------------------------------------------------------------

    def start(self, host: str = "127.0.0.1", port: int = 8080) -> str:
        """Serve on ``host``: ``port``, or the next free port; returns the URL."""
        import viser

        self.server = _quiet(viser.ViserServer, host=host, port=port, label=f"robokin view: {self.robot.name}",
                             verbose=False)
        self.server.scene.configure_environment_map(hdri=None)  # software WebGL stalls for seconds on it
        self.server.scene.configure_default_lights(enabled=True, cast_shadow=False)
        self.server.on_client_connect(lambda client: self.frame(client))
        self._build(self.robot, {})
        if self.options.watch:
            self._watcher = threading.Thread(target=self._watch, name="robokin-view-watch", daemon=True)
            self._watcher.start()
        shown = "localhost" if host in ("0.0.0.0", "::") else host
        return f"http://{shown}:{self.port}"

    @property
    def port(self) -> int:
        return int(self.server.get_port())

    def stop(self) -> None:
        self._stop.set()
        if self.ik is not None:
            self.ik.close()
        if self.server is not None:
            _quiet(self.server.stop)

    # -- building ---------------------------------------------------------------------------------

    def _geometry(self, robot: Robot) -> Any:
        from .geometry import robot_geometry

        return robot_geometry(robot, self.options.package_paths)

    def _build(self, robot: Robot, state: dict[str, Any]) -> None:
        from .camera import framing, robot_points
        from .ik_handle import IKPanel
        from .inertia import InertiaOverlay
        from .joints import JointPanel
        from .links import PosePanel, TreePanel
        from .panels import FindingsPanel, ScenePanel
        from .scene import RobotScene

        server, cr = self.server, robot.compiled
        self.robot = robot
        self.deg = state.get("deg", self.deg)
        self._q = self._restore(state.get("q"))
        self._poses = self._fk(self._q)
        points = robot_points(cr.link_names, self._poses, self.geometry)
        self.size = float(np.max(np.ptp(points, axis=0))) if len(points) > 1 else 1.0
        self.size = max(self.size, 0.05)
        server.scene.add_light_hemisphere("/light", sky_color=(255, 255, 255), ground_color=(110, 110, 120),
                                          intensity=1.6)
        server.scene.add_grid("/grid", width=4 * self.size, height=4 * self.size, cell_size=self.size / 10,
                              plane="xy", position=(0.0, 0.0, float(min(points[:, 2].min(), 0.0))))
        self.scene = RobotScene(server, robot, self.geometry, "/robot", self.size, on_click=self.select)
        self.mesh_problems = list(self.geometry.problems)
        self.inertia = InertiaOverlay(server, self.scene, robot)
        self.voxels = None
        if self._voxel_map is not None:
            from .voxels import VoxelOverlay

            self.voxels = VoxelOverlay(server, self.scene, self._voxel_map)
        self.ghost = None
        if self.compare_robot is not None:
            from .compare import Ghost

            self.ghost = Ghost(server, robot, self.compare_robot, os.path.basename(self.options.compare or ""),
                               self.size, self.options.package_paths)
            self.mesh_problems += self.ghost.problems
        if self.options.check:
            from .findings import place_findings, run_check

            self.findings = place_findings(robot, run_check(self.path, self.options.package_paths,
                                                            self.options.xacro_args))
        shown = state.get("shown", {})
        self.scene_panel = ScenePanel(server.gui, self, shown)
        self.joints = JointPanel(server.gui, self, self.deg)
        self.pose_panel = PosePanel(server.gui, self)
        self.ik = IKPanel(server.gui, self, state.get("solver", self.options.solver),
                          state.get("tip", self.options.tip))
        self.tree = TreePanel(server.gui, self)
        self.findings_panel = FindingsPanel(server.gui, self, self.findings) if self.options.check else None
        for group, visible in shown.items():
            self.show(group, visible)
        if self.findings:
            self.tint_findings(True)
        self.scene.update(self._poses)
        if self.ghost is not None:
            self.ghost.update(self._q)
        self.select(state.get("selected") if state.get("selected") in cr.link_index else None)
        position, look_at, _ = framing(points, 1.1)
        server.initial_camera.position, server.initial_camera.look_at = position, look_at

    def _restore(self, by_name: dict[str, float] | None) -> np.ndarray:
        """The configuration to start from: the old values by name (a reload), else zero within
        the limits."""
        cr = self.robot.compiled
        from .joints import preset, slider_ranges

        lower, upper = slider_ranges(cr, 1.0)
        q = preset("zero", lower, upper, np.random.default_rng(0))
        for i, name in enumerate(cr.joint_names):
            if by_name and name in by_name:
                q[i] = by_name[name]
        return q

    def describe(self) -> str:
        """The robot in one paragraph for the panel."""
        cr = self.robot.compiled
        mimic = sum(1 for j in self.robot.tree_joints if j.mimic is not None)
        text = (f"**{self.robot.name}** from `{self.file_label}`: {len(cr.links)} links, {cr.dof} joint "
                f"variables" + (f", {mimic} mimic joints" if mimic else ""))
        return text + (" (watching for changes)" if self.options.watch else "")

    # -- the configuration ------------------------------------------------------------------------

    @property
    def q(self) -> np.ndarray:
        """The configuration shown, a copy, shape (dof,) [rad, m]."""
        with self.lock:
            return self._q.copy()

    def _fk(self, q: np.ndarray) -> np.ndarray:
        poses = self.robot.fk(q)
        return np.stack(list(poses.values()))  # type: ignore[union-attr]

    def pose(self, link: str) -> np.ndarray:
        """T_root_link (4, 4) at the configuration shown."""
        with self.lock:
            return self._poses[self.robot.compiled.link_index[link]].copy()

    def joint_values(self, q: np.ndarray) -> dict[str, float]:
        """The value of every 1-dof joint of the tree at q, mimic joints included [rad, m]."""
        out: dict[str, float] = {}
        for m in self.robot.compiled.motions:
            out.setdefault(m.joint, m.multiplier * float(q[m.variable]) + m.offset)
        return out

    def set_configuration(self, q: Any, source: object = None) -> None:
        """Show configuration ``q`` (dof,) [rad, m] everywhere. ``source`` names what set it
        (``("slider", i)``, ``"ik"``, ...) so that it is not set back."""
        q = np.array(q, dtype=float).reshape(-1)
        if q.shape != self._q.shape or not np.all(np.isfinite(q)):
            raise RobokinError(f"a configuration of {self._q.shape[0]} finite values is needed, got {q.shape}")
        with self.lock:
            self._q = q
            self._poses = self._fk(q)
            self.scene.update(self._poses)
            if self.ghost is not None:
                self.ghost.update(q)
            self.joints.refresh(q, source)
            self._refresh_pose()
            if source != "ik" and self.ik is not None:
                self.ik.follow()

    # -- selection and display --------------------------------------------------------------------

    def select(self, link: str | None) -> None:
        """Select ``link`` (None: nothing): highlight it and show its pose."""
        with self.lock:
            old, self.selected = self.selected, link
            self.scene.select(link)
            self.tree.select(old, link)
            self._refresh_pose()

    def _refresh_pose(self) -> None:
        link = self.selected
        self.pose_panel.refresh(link, self.pose(link) if link is not None else None, self.deg)

    def units_changed(self, deg: bool) -> None:
        with self.lock:
            self.deg = deg
            self._refresh_pose()
            self.joints.refresh(self._q)

    def show(self, group: str, visible: bool) -> None:
        """Show or hide a group of the scene (``visual``, ``collision``, ``frames``, ``axes``,
        ``skeleton``, ``inertia``, ``com``, ``workspace``, ``ghost``)."""
        if group == "inertia" and self.inertia is not None:
            self.inertia.show_boxes(visible)
        elif group == "com" and self.inertia is not None:
            self.inertia.show_com(visible)
        elif group == "workspace" and self.voxels is not None:
            self.voxels.show(visible)
        elif group == "ghost" and self.ghost is not None:
            self.ghost.scene.root_frame.visible = visible
        elif group in ("visual", "collision", "frames", "axes", "skeleton"):
            self.scene.set_visible(group, visible)

    def tint_findings(self, on: bool) -> None:
        """Colour the links and joint axes that have findings (or restore their colours)."""
        from .findings import joint_tints, link_tints

        self.scene.set_tint(link_tints(self.findings) if on else {})
        axes = joint_tints(self.findings)
        for link in axes:
            self.scene.color_axis(link, axes[link] if on else None)

    def frame(self, client: Any) -> None:
        """Point ``client``'s camera at the whole robot as it stands."""
        from .camera import frame_client, robot_points

        if client is None:
            return
        with self.lock:
            points = robot_points(self.robot.compiled.link_names, self._poses, self.geometry)
        frame_client(client, points)

    # -- watch ------------------------------------------------------------------------------------

    def watched_files(self) -> list[str]:
        """The description, the files a xacro included, and B."""
        files = [self.path, *self.robot.metadata.get("xacro_includes", ())]
        if self.options.compare:
            files.append(self.options.compare)
        return [os.fspath(f) for f in files]

    def _stamps(self) -> dict[str, tuple[int, int] | None]:
        out: dict[str, tuple[int, int] | None] = {}
        for f in self.watched_files():
            try:
                st = os.stat(f)
                out[f] = (st.st_mtime_ns, st.st_size)
            except OSError:
                out[f] = None
        return out

    def _watch(self, interval: float = 0.3) -> None:
        stamps = self._stamps()
        while not self._stop.wait(interval):
            now = self._stamps()
            if now != stamps:
                time.sleep(interval)  # let an editor finish writing
                stamps = self._stamps()
                self.reload()

    def reload(self) -> bool:
        """Read the files again and rebuild the scene and panels, keeping the joint values (by
        name), the units, the selection, the tip and what is shown. On failure the robot shown
        stays and the panel says why; returns whether it reloaded."""
        import sys

        try:
            robot = self.load_robot(self.path)
            compare = self.load_robot(self.options.compare) if self.options.compare else None
            geometry = self._geometry(robot)
        except RobokinError as exc:
            print(f"robokin view: reload failed: {exc}", file=sys.stderr)
            self.scene_panel.say(f"**reload failed** ({time.strftime('%H:%M:%S')}): {exc}")
            return False
        with self.lock:
            state = {"q": dict(zip(self.robot.compiled.joint_names, self._q.tolist())), "deg": self.joints.deg,
                     "selected": self.selected, "tip": self.ik.tip if self.ik else None,
                     "solver": self.ik.solver if self.ik else self.options.solver, "shown": self.scene_panel.shown()}
            if self.ik is not None:
                self.ik.close()
            self.compare_robot, self.geometry, self.selected = compare, geometry, None
            self.server.scene.reset()
            self.server.gui.reset()
            self._build(robot, state)
            self.scene_panel.say(f"reloaded at {time.strftime('%H:%M:%S')}")
        print(f"robokin view: reloaded {self.file_label}", file=sys.stderr)
        return True
