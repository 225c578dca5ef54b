"""The candidates the guarantee tests propose, and what robokin must make of each (issue 23).

Each case is one candidate configuration of a chain and a target that it misses by a chosen amount
(``d_pos`` [m] and ``d_rot`` [rad], in the target frame): the verification must keep it (``KEPT``) or
reject it with the reason for a candidate outside the joint limits (``LIMITS``) or for one within the
limits that misses the target (``REACH``). Tolerances are robokin's defaults, 1e-6 m and 1e-6 rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

import robokin
from robokin.io.urdf_reader import robot_from_urdf_string

from ._proposing import LIMITS, REACH, offset_target

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
KEPT = "kept"
TOL = 1e-6
PI = math.pi

#: a two-joint arm with a mimic joint on the chain (j3 = -0.5 j2 + 0.2 within [-0.3, 0.6], so j2 within
#: [-0.8, 1.0] although its own limits are +-2) and one off the chain that follows a chain joint (js =
#: 2 j1 + 0.1 within [-0.9, 1.1], so j1 within [-0.5, 0.5]): moving the tip moves both
MIMIC_URDF = """<robot name="mimic_arm">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/><link name="side"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0.1" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="tip"/><origin xyz="0.25 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.3" upper="0.6" effort="1" velocity="1"/>
    <mimic joint="j2" multiplier="-0.5" offset="0.2"/></joint>
  <joint name="js" type="revolute"><parent link="l1"/><child link="side"/><origin xyz="0 0.1 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.9" upper="1.1" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="2" offset="0.1"/></joint>
</robot>"""


@lru_cache(maxsize=None)
def robot(key: str) -> robokin.Robot:
    if key == "mimic":
        return robot_from_urdf_string(MIMIC_URDF)
    return robokin.load(ROBOTS / {"puma": "puma560.urdf", "gripper": "gripper_arm.urdf"}[key])


TIPS = {"puma": "flange", "gripper": "tcp", "mimic": "tip"}


@dataclass(frozen=True)
class Case:
    """One candidate x (the chain's variables) for a target FK(x) moved by d_pos, d_rot; the seed's chain
    values (zeros when None). ``reported``: the chain values robokin must report when it keeps x (x itself
    when None); ``closest``: the (position, rotation) errors it must report when it rejects x for REACH."""

    id: str
    robot: str
    x: tuple[float, ...]
    expect: str
    d_pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    d_rot: tuple[float, float, float] = (0.0, 0.0, 0.0)
    seed: tuple[float, ...] | None = None
    reported: tuple[float, ...] | None = None
    base: str | None = None   # the target is relative to this link (None: the root)

    @property
    def tip(self) -> str:
        return TIPS[self.robot]

    def chain(self):  # type: ignore[no-untyped-def]
        return robot(self.robot).compiled.chain(self.base, self.tip)

    def full(self, x) -> np.ndarray:  # type: ignore[no-untyped-def]
        """The robot vector with the chain variables at x (the seed's values elsewhere)."""
        q = self.seed_vector()
        q[self.chain().variables] = x
        return q

    def seed_vector(self) -> np.ndarray:
        r = robot(self.robot)
        q = np.zeros(r.dof)
        if self.base is not None:   # the joints below the base turn it away from the root's frame
            q[:] = np.linspace(0.7, -0.4, r.dof)
        if self.seed is not None:
            q[self.chain().variables] = self.seed
        return q

    def target(self) -> np.ndarray:
        T = np.asarray(robot(self.robot).fk(self.full(self.x), link=self.tip, base=self.base))
        return offset_target(T, self.d_pos, self.d_rot)

    @property
    def closest(self) -> tuple[float, float]:
        return float(np.linalg.norm(self.d_pos)), float(np.linalg.norm(self.d_rot))


def _puma() -> list[Case]:
    r = robot("puma")
    lo, hi = r.compiled.lower, r.compiled.upper
    q0 = (0.3, -0.5, 1.0, 0.2, 0.6, 2.0)

    def at(**values: float) -> tuple[float, ...]:
        x = list(q0)
        for name, v in values.items():
            x[int(name[1:]) - 1] = v
        return tuple(x)

    u = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
    return [
        Case("exact", "puma", q0, KEPT),
        Case("1e-6 above an upper limit", "puma", at(j2=hi[1] + 1e-6), LIMITS),
        Case("1e-6 below a lower limit", "puma", at(j3=lo[2] - 1e-6), LIMITS),
        Case("1e-6 above the upper limit of the last joint", "puma", at(j6=hi[5] + 1e-6), LIMITS),
        Case("5e-10 beyond a limit is beyond (the slack is for rounding)", "puma", at(j2=hi[1] + 5e-10), LIMITS),
        Case("exactly on an upper limit", "puma", at(j2=hi[1]), KEPT),
        Case("exactly on a lower limit", "puma", at(j3=lo[2]), KEPT),
        Case("on bounds of three joints", "puma", at(j1=lo[0], j5=hi[4], j6=lo[5]), KEPT),
        Case("5e-11 above a limit is put on it", "puma", at(j2=hi[1] + 5e-11), KEPT, reported=at(j2=hi[1])),
        Case("5e-11 below a lower limit is put on it", "puma", at(j4=lo[3] - 5e-11), KEPT, reported=at(j4=lo[3])),
        Case("position 2x the tolerance off", "puma", q0, REACH, d_pos=(2 * TOL, 0.0, 0.0)),
        Case("position 2x off in a general direction", "puma", q0, REACH, d_pos=tuple(2 * TOL * u)),
        Case("position 1.01x off", "puma", q0, REACH, d_pos=(0.0, 0.0, 1.01 * TOL)),
        Case("position 0.99x off", "puma", q0, KEPT, d_pos=(0.0, 0.0, 0.99 * TOL)),
        Case("position 0.5x off", "puma", q0, KEPT, d_pos=(0.0, 0.5 * TOL, 0.0)),
        Case("rotation 2x the tolerance off", "puma", q0, REACH, d_rot=(0.0, 2 * TOL, 0.0)),
        Case("rotation 2x off about a general axis", "puma", q0, REACH, d_rot=tuple(2 * TOL * u)),
        Case("rotation 1.01x off", "puma", q0, REACH, d_rot=(1.01 * TOL, 0.0, 0.0)),
        Case("rotation 0.99x off", "puma", q0, KEPT, d_rot=(0.0, 0.0, 0.99 * TOL)),
        Case("rotation 0.5x off", "puma", q0, KEPT, d_rot=(0.5 * TOL, 0.0, 0.0)),
        Case("both 0.9x off", "puma", q0, KEPT, d_pos=(0.9 * TOL, 0.0, 0.0), d_rot=(0.0, 0.0, 0.9 * TOL)),
        Case("position 0.5x, rotation 2x", "puma", q0, REACH, d_pos=(0.5 * TOL, 0.0, 0.0),
             d_rot=(0.0, 2 * TOL, 0.0)),
        Case("position 2x, rotation 0.5x", "puma", q0, REACH, d_pos=(0.0, 2 * TOL, 0.0),
             d_rot=(0.5 * TOL, 0.0, 0.0)),
        Case("outside a limit and off the target", "puma", at(j5=hi[4] + 1e-6), LIMITS, d_pos=(2 * TOL, 0.0, 0.0)),
    ]


def _gripper() -> list[Case]:
    """gripper_arm's chain to tcp: turntable (continuous), shoulder, telescope (prismatic [0, 0.15]), wrist."""
    x = (0.4, 0.3, 0.05, 0.5)
    return [
        Case("continuous at 3 pi + 0.25, seed 0", "gripper", (3 * PI + 0.25, *x[1:]), KEPT,
             reported=(0.25 - PI, *x[1:])),
        Case("continuous at -3 pi + 0.25, seed 0", "gripper", (-3 * PI + 0.25, *x[1:]), KEPT,
             reported=(0.25 - PI, *x[1:])),
        Case("continuous at 3 pi + 0.25, seed 5", "gripper", (3 * PI + 0.25, *x[1:]), KEPT,
             seed=(5.0, 0.0, 0.0, 0.0), reported=(0.25 + PI, *x[1:])),
        Case("continuous at -3 pi, seed 2", "gripper", (-3 * PI, *x[1:]), KEPT, seed=(2.0, 0.0, 0.0, 0.0),
             reported=(PI, *x[1:])),
        Case("continuous at -3 pi - 0.5, seed -2", "gripper", (-3 * PI - 0.5, *x[1:]), KEPT,
             seed=(-2.0, 0.0, 0.0, 0.0), reported=(-PI - 0.5, *x[1:])),
        Case("continuous at 3 pi, position 2x off", "gripper", (3 * PI, *x[1:]), REACH, d_pos=(0.0, 0.0, 2 * TOL)),
        Case("continuous at 3 pi, rotation 2x off", "gripper", (3 * PI, *x[1:]), REACH, d_rot=(0.0, 0.0, 2 * TOL)),
        Case("prismatic 1e-6 above its limit", "gripper", (x[0], x[1], 0.15 + 1e-6, x[3]), LIMITS),
        Case("prismatic exactly on its lower limit", "gripper", (x[0], x[1], 0.0, x[3]), KEPT),
        Case("prismatic 1e-6 below its lower limit", "gripper", (x[0], x[1], -1e-6, x[3]), LIMITS),
        Case("revolute 1e-6 below its limit beside a continuous joint", "gripper", (3 * PI, x[1], x[2], -3.0 - 1e-6),
             LIMITS),
    ]


def _mimic() -> list[Case]:
    return [
        Case("both mimic joints inside", "mimic", (0.2, 0.4), KEPT),
        Case("mimic on the chain 1e-6 beyond (source inside its own)", "mimic", (0.2, 1.0 + 2e-6), LIMITS),
        Case("mimic on the chain exactly on its bound", "mimic", (0.2, 1.0), KEPT),
        Case("mimic on the chain beyond its other bound", "mimic", (0.2, -0.8 - 2e-6), LIMITS),
        Case("mimic off the chain 1e-6 beyond", "mimic", (0.5 + 1e-6, 0.4), LIMITS),
        Case("mimic off the chain exactly on its bound", "mimic", (0.5, 0.4), KEPT),
        Case("mimic off the chain beyond its other bound", "mimic", (-0.5 - 1e-6, 0.4), LIMITS),
        Case("mimic inside, position 2x off", "mimic", (0.2, 0.4), REACH, d_pos=(2 * TOL, 0.0, 0.0)),
    ]


def _puma_from_link2() -> list[Case]:
    """The PUMA's chain link2 -> flange (joints 3 to 6), the target relative to link2, which joints 1 and 2
    (from the seed: 0.7 and 0.48) have turned and moved away from the root."""
    r = robot("puma")
    lo, hi = r.compiled.lower, r.compiled.upper
    x = (1.0, 0.2, 0.6, 2.0)
    u = np.array([3.0, -1.0, 2.0]) / math.sqrt(14.0)
    return [Case(i, "puma", xs, expect, d_pos=dp, d_rot=dr, base="link2") for i, xs, expect, dp, dr in [
        ("from link2: exact", x, KEPT, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
        ("from link2: 1e-6 above an upper limit", (hi[2] + 1e-6, *x[1:]), LIMITS, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
        ("from link2: 1e-6 below a lower limit", (*x[:3], lo[5] - 1e-6), LIMITS, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
        ("from link2: position 2x off", x, REACH, tuple(2 * TOL * u), (0.0, 0.0, 0.0)),
        ("from link2: position 0.9x off", x, KEPT, tuple(0.9 * TOL * u), (0.0, 0.0, 0.0)),
        ("from link2: rotation 2x off", x, REACH, (0.0, 0.0, 0.0), tuple(2 * TOL * u)),
        ("from link2: rotation 0.9x off", x, KEPT, (0.0, 0.0, 0.0), tuple(0.9 * TOL * u)),
    ]]


CASES = {"puma": _puma(), "gripper": _gripper(), "mimic": _mimic()}
ALL = [c for cases in CASES.values() for c in cases]
#: targets relative to a link that is not the root (kept apart: the other files' cases are from the root)
BASED = _puma_from_link2()
__all__ = ["Case", "CASES", "ALL", "BASED", "KEPT", "LIMITS", "REACH", "TOL", "robot", "TIPS", "MIMIC_URDF"]
