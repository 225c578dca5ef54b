"""The joint panel: one slider per joint variable within its limits, degrees or radians, mimic
joints following their leader, and zero / mid-range / random configurations.

Sliders hold what a person reads: degrees or radians for angles as picked, metres for lengths.
A variable without limits (a continuous joint, a floating base's angles) spans +-pi; a length
without limits spans +-2 robot sizes. The configuration itself is always radians and metres.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .viewer import Viewer

__all__ = ["JointPanel", "slider_ranges", "preset", "fk_command"]

UNITS = ("degrees", "radians")


def slider_ranges(cr: Any, size: float) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) of each variable's slider in radians and metres, shape (dof,) each."""
    lower, upper = np.asarray(cr.lower, dtype=float).copy(), np.asarray(cr.upper, dtype=float).copy()
    angular = np.asarray(cr.angular, dtype=bool)
    span = np.where(angular, math.pi, 2.0 * max(size, 0.1))
    lower = np.where(np.isfinite(lower), lower, -span)
    upper = np.where(np.isfinite(upper), upper, span)
    return lower, np.maximum(upper, lower)


def preset(kind: str, lower: np.ndarray, upper: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """``"zero"`` (0, moved into the limits), ``"mid"`` (the middle of each range) or ``"random"``
    (uniform within the slider ranges) configuration, shape (dof,)."""
    if kind == "zero":
        return np.clip(np.zeros_like(lower), lower, upper)
    if kind == "mid":
        return 0.5 * (lower + upper)
    return rng.uniform(lower, upper)


def fk_command(file: str, q: np.ndarray) -> str:
    """``robokin fk FILE v1 v2 ...`` of a configuration [rad, m], to paste into a shell."""
    from shlex import quote

    return " ".join(["robokin", "fk", quote(file), *(f"{float(v):.9g}" for v in q)])


class JointPanel:
    """The sliders of a viewer's robot, in a GUI folder of their own."""

    def __init__(self, gui: Any, viewer: Viewer, deg: bool) -> None:
        self.viewer = viewer
        cr = viewer.robot.compiled
        self.angular = np.asarray(cr.angular, dtype=bool)
        self.lower, self.upper = slider_ranges(cr, viewer.size)
        self.deg = deg
        self._rng = np.random.default_rng()
        with gui.add_folder("Joints"):
            self.units = gui.add_dropdown("Angles", UNITS, initial_value=UNITS[0] if deg else UNITS[1])
            self.presets = gui.add_button_group("Set", ("zero", "mid", "random"))
            self.sliders = []
            for i, name in enumerate(cr.joint_names):
                lo, hi, step = self._display(i)
                slider = gui.add_slider(name, min=lo, max=hi, step=step,
                                        initial_value=self._clip(i, self._shown(i, viewer.q[i])),
                                        hint=self._hint(i))
                slider.on_update(lambda event, i=i: self._moved(event, i))
                self.sliders.append(slider)
            mimics = [j for j in viewer.robot.tree_joints if j.mimic is not None]
            self.mimic_text = gui.add_markdown(self._mimic_text(viewer.q), visible=bool(mimics))
            self.command = gui.add_text("As a command", fk_command(viewer.file_label, viewer.q),
                                        hint="robokin fk with these joint values (radians, metres)")
        self.units.on_update(self._units_changed)
        self.presets.on_click(self._preset)

    # -- units ------------------------------------------------------------------------------------

    def _shown(self, i: int, value: float) -> float:
        return math.degrees(value) if self.deg and self.angular[i] else float(value)

    def _si(self, i: int, value: float) -> float:
        return math.radians(value) if self.deg and self.angular[i] else float(value)

    def _display(self, i: int) -> tuple[float, float, float]:
        lo, hi = self._shown(i, self.lower[i]), self._shown(i, self.upper[i])
        if self.angular[i]:
            step = 0.1 if self.deg else 0.001
        else:
            step = 10 ** math.floor(math.log10(max(hi - lo, 1e-3) / 1000))
        return lo, hi, step

    def _clip(self, i: int, shown: float) -> float:
        lo, hi, _ = self._display(i)
        return min(max(shown, lo), hi)

    def _hint(self, i: int) -> str:
        unit = ("deg" if self.deg else "rad") if self.angular[i] else "m"
        lo, hi, _ = self._display(i)
        return f"{lo:.4g} .. {hi:.4g} {unit}"

    def _units_changed(self, _event: Any) -> None:
        deg = self.units.value == UNITS[0]
        if deg == self.deg:
            return
        self.deg = deg
        with self.viewer.lock:
            q = self.viewer.q
            for i, slider in enumerate(self.sliders):
                if not self.angular[i]:
                    continue
                lo, hi, step = self._display(i)
                # widen first so that no intermediate state has the value outside the range
                slider.min, slider.max = min(lo, slider.min), max(hi, slider.max)
                slider.step = step
                slider.value = self._clip(i, self._shown(i, q[i]))
                slider.min, slider.max = lo, hi
                slider.hint = self._hint(i)
        self.viewer.units_changed(deg)

    # -- events -----------------------------------------------------------------------------------

    def _moved(self, event: Any, i: int) -> None:
        if event.client_id is None:  # set by the server (refresh): nothing to do
            return
        with self.viewer.lock:
            q = self.viewer.q
            q[i] = self._si(i, float(self.sliders[i].value))
            self.viewer.set_configuration(q, source=("slider", i))

    def _preset(self, event: Any) -> None:
        q = preset(str(event.target.value), self.lower, self.upper, self._rng)
        self.viewer.set_configuration(q, source="preset")

    # -- refresh ----------------------------------------------------------------------------------

    def refresh(self, q: np.ndarray, source: object = None) -> None:
        """Show configuration ``q`` [rad, m] (the slider that set it is left alone)."""
        for i, slider in enumerate(self.sliders):
            if source == ("slider", i):
                continue
            slider.value = self._clip(i, self._shown(i, q[i]))
        if self.mimic_text.visible:
            self.mimic_text.content = self._mimic_text(q)
        self.command.value = fk_command(self.viewer.file_label, q)

    def _mimic_text(self, q: np.ndarray) -> str:
        """The mimic joints and their values now (they follow their leader; no slider)."""
        values = self.viewer.joint_values(q)
        rows = []
        for j in self.viewer.robot.tree_joints:
            if j.mimic is None:
                continue
            m = j.mimic
            value = values.get(j.name or "")
            unit = "deg" if self.deg and j.type != "prismatic" else ("m" if j.type == "prismatic" else "rad")
            shown = math.degrees(value) if value is not None and unit == "deg" else value
            rows.append(f"- `{j.name}` = {m.effective_multiplier:g} x `{m.joint}` + {m.effective_offset:g}"
                        + (f": {shown:.4g} {unit}" if shown is not None else ""))
        return "**Mimic joints** (follow their leader)\n\n" + "\n".join(rows)
