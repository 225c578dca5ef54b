"""Goal files (YAML) for ``robokin ik FILE --goals goals.yaml``: several goals at once.

Lengths in metres; every pose in the frame of ``base`` (the root link when absent)::

    units: deg          # optional: the file's angles (rpy, tol_rot, reference values of angular
                        # joints) in degrees; without it radians, or degrees with --deg
    goals:
      - {type: pose, link: left_tool, xyz: [0.5, 0.2, 0.9], rpy: [0, 1.57, 0], weight: 1.0}
      - {type: position, link: right_tool, xyz: [0.4, -0.2, 0.9]}
      - {type: orientation, link: tool, quat_wxyz: [1, 0, 0, 0]}
      - {type: direction, link: tool, axis: [0, 0, 1], direction: [0, 0, -1]}
      - {type: look_at, link: head_camera, axis: [0, 0, 1], target: [1.0, 0, 0.8]}
      - {type: minimal_displacement, weight: 0.1, reference: {joint1: 0.0}}
      - {type: joint_centre, weight: 0.1}
      - {type: manipulability, link: tool, weight: 0.05}

Orientations: ``rpy`` (URDF roll, pitch, yaw), ``quat_xyzw`` or ``quat`` (x, y, z, w),
``quat_wxyz`` (w, x, y, z), or ``matrix`` (4x4 for a pose, 3x3 for an orientation). Optional per
goal: ``weight`` (default 1; 0.1 for the joint-space goals), ``base``, ``tol_pos`` [m] and
``tol_rot`` (default 1e-6 rad; ``null`` makes the goal soft: it shapes the answer but ``success``
does not ask it).

The file is read as untrusted input: a regular file of at most 1 MiB, YAML without aliases,
merge keys or duplicate keys (:mod:`robokin.io.safe_yaml`), at most :data:`MAX_GOALS` goals, and
every value's type checked before it is converted. A mistake is a :class:`GoalFileError` naming
the file and line; suspicious angles (above 2 pi while read as radians) and reference values
outside their joint's limits are returned as notes.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError, ParseError, UnknownNameError

if TYPE_CHECKING:
    from ..kinematics import CompiledRobot
    from .goals import Goal

__all__ = ["GoalFileError", "GoalFile", "read_goal_file", "MAX_GOALS", "MAX_BYTES", "GOAL_KEYS"]

#: goals in one file (the bio backend's cost grows with each)
MAX_GOALS = 1000
#: size of a goal file
MAX_BYTES = 1 << 20
_ROTATIONS = ("rpy", "quat", "quat_xyzw", "quat_wxyz", "matrix")
_COMMON = {"link", "base", "weight"}
#: the keys each goal type takes (besides ``type``)
GOAL_KEYS = {
    "pose": {*_COMMON, "xyz", *_ROTATIONS, "tol_pos", "tol_rot"},
    "position": {*_COMMON, "xyz", "tol_pos"},
    "orientation": {*_COMMON, *_ROTATIONS, "tol_rot"},
    "direction": {*_COMMON, "axis", "direction", "tol_rot"},
    "look_at": {*_COMMON, "axis", "target", "tol_rot"},
    "minimal_displacement": {"weight", "reference"},
    "joint_centre": {"weight"},
    "avoid_self_collision": {"margin"},
    "manipulability": {*_COMMON},
}
_NEEDS = {"pose": ("link", "xyz"), "position": ("link", "xyz"), "orientation": ("link",),
          "direction": ("link", "axis", "direction"), "look_at": ("link", "axis", "target"),
          "manipulability": ("link",)}


class GoalFileError(ParseError):
    """A goal file that cannot be used; the message names the file and line."""


@dataclass(frozen=True)
class GoalFile:
    """The goals of a file, and notes about values that look wrong (one line each)."""

    goals: list[Goal]
    notes: list[str] = field(default_factory=list)


class _Reader:
    """Checks and converts one goal's values; ``fail`` names the file, line and goal."""

    def __init__(self, path: str, line: int | None, label: str, degrees: bool, notes: list[str]) -> None:
        self.path, self.line, self.label, self.degrees, self.notes = path, line, label, degrees, notes

    def fail(self, reason: str) -> GoalFileError:
        return GoalFileError(f"{self.label}: {reason}", self.path, self.line)

    def number(self, value: Any, what: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(f"{what} must be a number, not {_type(value)}")
        try:
            x = float(value)
        except OverflowError:
            raise self.fail(f"{what} is too large for a double") from None
        if not math.isfinite(x):
            raise self.fail(f"{what} must be finite")
        return x

    def vector(self, value: Any, size: int, what: str) -> list[float]:
        if not isinstance(value, list) or len(value) != size:
            raise self.fail(f"{what} takes {size} numbers, not {_type(value)}")
        return [self.number(v, what) for v in value]

    def matrix(self, value: Any, sizes: tuple[int, ...]) -> np.ndarray:
        shown = " or ".join(f"{n}x{n}" for n in sizes)
        if not isinstance(value, list) or len(value) not in sizes:
            raise self.fail(f"matrix must be {shown} (a list of rows), not {_type(value)}")
        return np.array([self.vector(r, len(value), "matrix") for r in value])

    def name(self, value: Any, what: str) -> str:
        if not isinstance(value, str) or not value:
            raise self.fail(f"{what} must be a link name, not {_type(value)}")
        return value

    def angle(self, value: float) -> float:
        return math.radians(value) if self.degrees else value

    def rotation(self, item: dict, sizes: tuple[int, ...]) -> np.ndarray | None:
        """R (3, 3), or T (4, 4) for a 4x4 matrix, from the one rotation key the goal gives."""
        from ..kinematics.transforms import matrix_from_quat_xyzw, matrix_from_rpy

        given = [k for k in _ROTATIONS if k in item]
        if len(given) > 1:
            raise self.fail(f"give one of rpy, quat_xyzw, quat_wxyz, matrix (got {', '.join(given)})")
        if not given:
            return None
        key = given[0]
        if key == "matrix":
            return self.matrix(item[key], sizes)
        if key == "rpy":
            rpy = self.vector(item[key], 3, "rpy")
            big = [v for v in rpy if abs(v) > 2 * math.pi + 1e-9]
            if big and not self.degrees:
                self.notes.append(f"{self.path}:{self.line}: {self.label}: rpy {big[0]:g} is above 2 pi; the file's "
                                  "angles are read as radians and this looks like degrees: add `units: deg` to "
                                  "the file or pass --deg")
            return matrix_from_rpy(tuple(self.angle(v) for v in rpy))  # type: ignore[arg-type]
        q = self.vector(item[key], 4, key)
        xyzw = [*q[1:], q[0]] if key == "quat_wxyz" else q
        scale = max(abs(c) for c in xyzw)  # in two steps: components of 1e300 do not overflow
        if scale == 0.0:
            raise self.fail(f"{key} must not be all 0")
        norm = math.sqrt(sum((c / scale) ** 2 for c in xyzw))
        return matrix_from_quat_xyzw(tuple(c / scale / norm for c in xyzw))  # type: ignore[arg-type]


def _type(value: Any) -> str:
    if isinstance(value, (dict, list)):
        return "a mapping" if isinstance(value, dict) else f"a list of {len(value)}"
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:40] + '...'}"


def _goal(item: Any, r: _Reader, cr: CompiledRobot | None) -> Goal:
    from . import goals as G

    if not isinstance(item, dict):
        raise r.fail("a goal is a mapping with a type, e.g. {type: position, link: tool, xyz: [0.4, 0, 0.5]}")
    kind = item.get("type")
    if not isinstance(kind, str) or kind not in GOAL_KEYS:
        raise r.fail(f"unknown goal type {_type(kind) if not isinstance(kind, str) else repr(kind)}; known: "
                     f"{', '.join(GOAL_KEYS)}")
    unknown = sorted(str(k)[:40] for k in set(item) - GOAL_KEYS[kind] - {"type"})
    if unknown:
        raise r.fail(f"{kind} goal: unknown key(s) {', '.join(unknown)}; known: {', '.join(sorted(GOAL_KEYS[kind]))}")
    missing = [k for k in _NEEDS.get(kind, ()) if k not in item]
    if missing:
        raise r.fail(f"{kind} goal needs {', '.join(missing)}")
    r.label = f"{r.label}: {kind} goal"
    common: dict[str, Any] = {}
    if "weight" in item:
        common["weight"] = r.number(item["weight"], "weight")
    if "base" in item:
        common["base"] = r.name(item["base"], "base")
    for tol in ("tol_pos", "tol_rot"):
        if tol in item:
            value = None if item[tol] is None else r.number(item[tol], tol)
            common[tol] = r.angle(value) if tol == "tol_rot" and value is not None else value
    link = r.name(item["link"], "link") if "link" in item else None
    try:
        if kind == "pose":
            R = r.rotation(item, (3, 4))
            T = np.eye(4) if R is None or R.shape == (3, 3) else R.copy()
            if R is not None and R.shape == (3, 3):
                T[:3, :3] = R
            T[:3, 3] = r.vector(item["xyz"], 3, "xyz")
            return G.Pose(link, T, **common)  # type: ignore[arg-type]
        if kind == "position":
            return G.Position(link, r.vector(item["xyz"], 3, "xyz"), **common)  # type: ignore[arg-type]
        if kind == "orientation":
            R = r.rotation(item, (3,))
            if R is None:
                raise r.fail("needs rpy, quat_xyzw, quat_wxyz or matrix")
            return G.Orientation(link, R, **common)  # type: ignore[arg-type]
        if kind in ("direction", "look_at"):
            axis = r.vector(item["axis"], 3, "axis")
            other = r.vector(item["direction" if kind == "direction" else "target"], 3,
                             "direction" if kind == "direction" else "target")
            cls = G.Direction if kind == "direction" else G.LookAt
            return cls(link, axis, other, **common)  # type: ignore[arg-type]
        if kind == "minimal_displacement":
            return G.MinimalDisplacement(_reference(item.get("reference"), r, cr), **common)
        if kind == "joint_centre":
            return G.JointCentre(**common)
        if kind == "avoid_self_collision":
            return G.AvoidSelfCollision(r.number(item["margin"], "margin") if "margin" in item else 0.0)
        return G.Manipulability(link, **common)  # type: ignore[arg-type]
    except ModelError as exc:
        raise r.fail(str(exc)) from None


def _reference(ref: Any, r: _Reader, cr: CompiledRobot | None) -> dict[str, float] | None:
    """A reference mapping joint -> value [rad, m], in the file's units; checked against the robot."""
    from ..io.joint_values import configuration_notes

    if ref is None:
        return None
    if not isinstance(ref, dict):
        raise r.fail(f"reference is a mapping joint -> value, not {_type(ref)}")
    out: dict[str, float] = {}
    for name, value in ref.items():
        if not isinstance(name, str):
            raise r.fail(f"reference: a joint name must be text, not {_type(name)}")
        out[name] = r.number(value, f"reference {name[:40]!r}")
    if cr is None:
        return out
    index = {n: i for i, n in enumerate(cr.joint_names)}
    q, given = np.zeros(cr.dof), np.zeros(cr.dof, dtype=bool)
    for name, value in out.items():
        if name not in index:
            raise r.fail(str(UnknownNameError("joint variable", name, cr.joint_names)))
        i = index[name]
        out[name] = r.angle(value) if cr.angular[i] else value
        q[i], given[i] = out[name], True
    for note in configuration_notes(cr, q, deg=r.degrees, given=given, check_defaults=False,
                                    what="reference joint", hint="add `units: deg` to the file or pass --deg"):
        r.notes.append(f"{r.path}:{r.line}: {r.label}: {note}")
    return out


def _units(value: Any, path: str, line: int | None) -> bool | None:
    """True for degrees, False for radians, None when the file does not say."""
    if value is None:
        return None
    if value not in ("deg", "rad"):
        raise GoalFileError(f"units must be deg or rad, not {_type(value)}", path, line)
    return value == "deg"


def read_goal_file(path: str | os.PathLike[str], *, cr: CompiledRobot | None = None,
                   deg: bool = False) -> GoalFile:
    """The goals of a goal file (see the module docstring).

    Args:
        path: the YAML file.
        cr: the robot the goals are for (checks and converts ``reference`` joints), or None.
        deg: angles in degrees unless the file's ``units`` says otherwise (``--deg``).

    Raises:
        GoalFileError: an unreadable or malformed file, naming the file and line.
    """
    from ..io.bounded import read_bounded_text
    from ..io.safe_yaml import load_yaml

    name = os.fspath(path)
    try:
        doc = load_yaml(read_bounded_text(name, MAX_BYTES, what="goal file"), name, what="goal file")
    except GoalFileError:
        raise
    except ParseError as exc:
        raise GoalFileError(exc.reason, exc.path, exc.line, exc.column, kind=exc.kind) from None
    data = doc.data
    if not isinstance(data, dict) or not isinstance(data.get("goals"), list) or not data["goals"]:
        raise GoalFileError("expected a mapping with a non-empty list 'goals:'", name, 1)
    extra = sorted(str(k)[:40] for k in set(data) - {"goals", "units"})
    if extra:
        raise GoalFileError(f"unknown top-level key(s) {', '.join(extra)}; known: goals, units", name,
                            doc.line(extra[0]) or 1)
    items = data["goals"]
    if len(items) > MAX_GOALS:
        raise GoalFileError(f"{len(items):,} goals; robokin solves at most {MAX_GOALS:,} goals at once", name,
                            doc.line("goals"))
    stated = _units(data.get("units"), name, doc.line("units"))
    degrees = deg if stated is None else stated
    notes: list[str] = []
    goals = [_goal(item, _Reader(name, doc.line("goals", i), f"goal {i + 1}", degrees, notes), cr)
             for i, item in enumerate(items)]
    return GoalFile(goals, notes)
