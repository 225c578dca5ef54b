"""IK by dragging: a transform handle at a tip link; each pose it is dragged to is solved by
``robokin.ik`` seeded from the configuration shown, and the robot follows.

Solving runs on a thread of its own that always takes the newest target, so a fast drag never
queues stale work. A reached target colours the handle's marker green; an unreachable one red, and
the robot stays at the closest configuration verified by robokin's FK (the solver's closest
attempt, or the configuration shown when that was closer). Where a closed form covers the chain
(``auto`` picks ``analytic``), every solution of the target is computed and a slider steps
through them. The first solves run robokin's interpreted kernels; the compiled ones are loaded
(compiled, on a fresh install) in the background and used from then on.
"""

from __future__ import annotations

import math
import threading
import time
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import RobokinError

if TYPE_CHECKING:
    from .viewer import Viewer

__all__ = ["IKPanel", "matrix_from_handle", "parse_pose"]

NONE = "(none)"
#: the time budget of one solve while the handle is being dragged [s]
DRAG_BUDGET_S = 0.02
_REACHED, _UNREACHED = (40, 190, 80), (230, 30, 30)


def matrix_from_handle(wxyz: Any, position: Any) -> np.ndarray:
    """T (4, 4) of a scene node's orientation (w, x, y, z) and position [m]."""
    from ..model.elements import matrix_from_quat_xyzw

    w, x, y, z = (float(v) for v in wxyz)
    T = np.eye(4)
    T[:3, :3] = matrix_from_quat_xyzw((x, y, z, w))
    T[:3, 3] = np.asarray(position, dtype=float)
    return T


def parse_pose(text: str, deg: bool) -> np.ndarray:
    """T (4, 4) of ``"X Y Z ROLL PITCH YAW"`` ([m], URDF rpy in degrees or radians as ``deg``)."""
    from ..kinematics.transforms import matrix_from_xyz_rpy

    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        values = []
    if len(values) != 6 or not all(math.isfinite(v) for v in values):
        raise RobokinError(f"target {text!r}: expected six numbers, X Y Z ROLL PITCH YAW")
    rpy = np.radians(values[3:]) if deg else values[3:]
    return matrix_from_xyz_rpy(values[:3], rpy)


class IKPanel:
    """The IK folder: tip, solver, the handle, the live status and the solution selector."""

    def __init__(self, gui: Any, viewer: Viewer, solver: str, tip: str | None) -> None:
        import robokin

        self.viewer, self.solver = viewer, solver
        cr = viewer.robot.compiled
        names = ["auto", *(s.name for s in robokin.available_solvers() if s.available and "pose" in s.capabilities)]
        if solver not in names:
            names.append(solver)
        self.tip: str | None = None
        self.handle: Any = None
        self.marker: Any = None
        self.solutions = np.zeros((0, cr.dof))
        self.last: Any = None  # the last IKResult
        self.closed_form = False
        self._compiled = False
        self._warming = False
        self._target: tuple[np.ndarray, bool] | None = None
        self._wake = threading.Condition()
        self._busy = False
        self._stop = False
        self.solves = 0
        with gui.add_folder("IK"):
            self.tip_menu = gui.add_dropdown("Tip", (NONE, *cr.link_names[1:]), initial_value=NONE)
            self.solver_menu = gui.add_dropdown("Solver", tuple(names), initial_value=solver)
            self.position_only = gui.add_checkbox("Position only", False)
            self.target_text = gui.add_text("Target", "", hint="X Y Z ROLL PITCH YAW (m, the angle unit "
                                                               "picked in Joints); Enter moves the handle")
            self.status = gui.add_markdown("Pick a tip link: a handle appears at it; drag it.")
            self.choice = gui.add_slider("Solution", min=1, max=2, step=1, initial_value=1, visible=False)
        self.tip_menu.on_update(lambda e: e.client_id is not None and self.set_tip(self.tip_menu.value))
        self.solver_menu.on_update(self._solver_changed)
        self.position_only.on_update(lambda e: e.client_id is not None and self._resolve_current())
        self.target_text.on_update(self._typed)
        self.choice.on_update(self._chosen)
        self._thread = threading.Thread(target=self._run, name="robokin-view-ik", daemon=True)
        self._thread.start()
        if tip is not None:
            self.tip_menu.value = tip
            self.set_tip(tip)

    # -- the tip and its handle -------------------------------------------------------------------

    def set_tip(self, tip: str | None) -> None:
        """Put the handle at ``tip`` (None or ``(none)``: take it away)."""
        server = self.viewer.server
        tip = None if tip in (None, NONE) else tip
        if tip is not None and tip not in self.viewer.robot.compiled.link_index:
            raise RobokinError(f"--tip: no link {tip!r} in robot {self.viewer.robot.name!r}")
        if self.handle is not None:
            self.handle.remove()
            self.handle = self.marker = None
        self.tip = tip
        self.choice.visible = False
        if tip is None:
            self.status.content = "Pick a tip link: a handle appears at it; drag it."
            return
        size = self.viewer.size
        self.handle = server.scene.add_transform_controls("/ik/handle", scale=0.3 * size, depth_test=False)
        self.marker = server.scene.add_icosphere("/ik/handle/marker", radius=0.03 * size, color=_REACHED,
                                                 cast_shadow=False)
        self.handle.on_update(self._dragged)
        self.closed_form = self._has_closed_form()
        self.follow()
        closed = " (closed form: every solution)" if self.closed_form else ""
        self.status.content = f"Drag the handle at **{tip}**{closed}"
        self._warm_up()

    def _has_closed_form(self) -> bool:
        from ..ik.problem import build_problem
        from ..ik.solve import select_backend

        try:
            problem = build_problem(self.viewer.robot, self.viewer.pose(self.tip), tip=self.tip)
            name, _ = select_backend(self.solver, problem)
        except RobokinError:
            return False
        return name == "analytic"

    def follow(self) -> None:
        """Move the handle to the tip's pose now (after a change that did not come from it)."""
        if self.handle is None or self.tip is None:
            return
        from .scene import wxyz_from_matrices

        T = self.viewer.pose(self.tip)
        self.handle.position = T[:3, 3]
        self.handle.wxyz = wxyz_from_matrices(T)

    # -- requests ---------------------------------------------------------------------------------

    def _dragged(self, event: Any) -> None:
        if event.client_id is None:
            return
        # while dragging, each pose gets a short budget; where the drag ends, the full search
        self.request(matrix_from_handle(self.handle.wxyz, self.handle.position),
                     thorough=getattr(event, "phase", "end") == "end")

    def set_target(self, T: np.ndarray) -> None:
        """Move the handle to T_root_tip (4, 4) and solve for it, as a drag there does."""
        from .scene import wxyz_from_matrices

        if self.handle is None:
            raise RobokinError("no tip picked: choose one in IK > Tip first")
        T = np.asarray(T, dtype=float)
        self.handle.position = T[:3, 3]
        self.handle.wxyz = wxyz_from_matrices(T)
        self.request(T)

    def request(self, T: np.ndarray, thorough: bool = True) -> None:
        """Ask for T to be solved; a newer request replaces one not yet started. Not
        ``thorough``: within :data:`DRAG_BUDGET_S` (an unreachable target would otherwise cost the
        solver's whole search, about a second, on every step of a drag)."""
        with self._wake:
            self._target = (np.array(T, dtype=float), thorough)
            self._wake.notify()

    def wait(self, timeout: float = 10.0) -> bool:
        """Wait until every request has been solved (True) or ``timeout`` [s] passed."""
        deadline = time.monotonic() + timeout
        with self._wake:
            while self._target is not None or self._busy:
                left = deadline - time.monotonic()
                if left <= 0 or not self._wake.wait(left):
                    return False
        return True

    def _typed(self, event: Any) -> None:
        if event.client_id is None or not self.target_text.value.strip():
            return
        try:
            self.set_target(parse_pose(self.target_text.value, self.viewer.deg))
        except RobokinError as exc:
            self.status.content = f"**{exc}**"

    def _solver_changed(self, event: Any) -> None:
        if event.client_id is None:
            return
        self.solver = str(self.solver_menu.value)
        if self.tip is not None:
            self.closed_form = self._has_closed_form()
            self._resolve_current()

    def _resolve_current(self) -> None:
        if self.handle is not None:
            self.request(matrix_from_handle(self.handle.wxyz, self.handle.position))

    def _chosen(self, event: Any) -> None:
        if event.client_id is not None:
            self.choose(int(self.choice.value) - 1)

    def choose(self, k: int) -> None:
        """Show solution ``k`` (0-based) of the last target."""
        if 0 <= k < len(self.solutions):
            self.viewer.set_configuration(self.solutions[k], source="ik")

    # -- solving ----------------------------------------------------------------------------------

    def _run(self) -> None:
        while True:
            with self._wake:
                while self._target is None and not self._stop:
                    self._wake.wait()
                if self._stop:
                    return
                (T, thorough), self._target, self._busy = self._target, None, True
            try:
                self._solve(T, thorough)
            except RobokinError as exc:
                self.status.content = f"**{exc}**"
            except Exception as exc:  # noqa: BLE001 - a solver bug must not kill the viewer
                self.status.content = f"**internal error: {type(exc).__name__}: {exc}**"
            finally:
                with self._wake:
                    self._busy = False
                    self._wake.notify_all()

    def _solve(self, T: np.ndarray, thorough: bool = True) -> None:
        import robokin

        viewer, tip = self.viewer, self.tip
        if tip is None:
            return
        seed = viewer.q
        options: dict[str, Any] = {"compiled": self._compiled}
        if not thorough and not self.closed_form:
            options["timeout"] = DRAG_BUDGET_S
        result = robokin.ik(viewer.robot, T, tip=tip, solver=self.solver, seed=seed,
                            position_only=bool(self.position_only.value), all_solutions=self.closed_form, **options)
        self.solves += 1
        self.last = result
        if result.success:
            q = result.q
            self.solutions = np.asarray(result.solutions)
        else:
            q = result.q if self._error(result.q, T) < self._error(seed, T) else seed
            self.solutions = np.zeros((0, len(seed)))
        viewer.set_configuration(q, source="ik")
        if self.marker is not None:
            self.marker.color = _REACHED if result.success else _UNREACHED
        self._show(result)

    def _error(self, q: np.ndarray, T: np.ndarray) -> float:
        """Distance of the tip at q from T: metres plus radians (orientation ignored when
        position only)."""
        from ..kinematics.transforms import invert_transform

        D = invert_transform(self.viewer.robot.fk(q, link=self.tip)) @ T
        angle = math.acos(max(-1.0, min(1.0, (float(np.trace(D[:3, :3])) - 1) / 2)))
        return float(np.linalg.norm(D[:3, 3])) + (0.0 if self.position_only.value else angle)

    def _show(self, result: Any) -> None:
        deg = self.viewer.deg
        rot = f"{math.degrees(result.rotation_error):.3g} deg" if deg else f"{result.rotation_error:.3g} rad"
        head = "reached" if result.success else "**unreachable**"
        lines = [f"{head}: solver `{result.solver}`, {result.time_s * 1e3:.2f} ms" + ("" if self._compiled else
                 " (interpreted)"), f"position error {result.position_error * 1e3:.3g} mm, rotation error {rot}"]
        if not result.success and result.reason:
            lines.append(f"{result.reason}; showing the closest configuration found")
        k = len(self.solutions)
        if self.closed_form and k > 1:
            lines.append(f"{k} solutions: step through them with Solution")
            self.choice.max = k
            self.choice.value = 1
        self.choice.visible = self.closed_form and k > 1
        self.status.content = "\n\n".join(lines)

    def _warm_up(self) -> None:
        """Load (or compile) the compiled kernels for this tip on a thread; use them after."""
        if self._compiled or self._warming:
            return
        self._warming = True
        robot, tip, closed = self.viewer.robot, self.tip, self.closed_form
        T = self.viewer.pose(tip)  # type: ignore[arg-type]

        def warm() -> None:
            import robokin

            try:
                robokin.ik(robot, T, tip=tip, solver=self.solver, all_solutions=closed, compiled=True)
                self._compiled = True
            except Exception:  # noqa: BLE001 - the interpreted kernels keep working
                pass
            finally:
                self._warming = False

        threading.Thread(target=warm, name="robokin-view-ik-warm-up", daemon=True).start()

    def close(self) -> None:
        with self._wake:
            self._stop = True
            self._wake.notify_all()
