"""What is suspicious in joint values and angles a user typed or wrote in a file.

robokin computes exactly whatever it is given, so a value the user got wrong gives a silently
wrong answer. Two mistakes are caught here, as notes (one line each) for the caller to print as
warnings or, under ``--strict``, to raise:

- a joint value outside the joint's limits (the limits of the description, in the units typed);
- an angle whose magnitude is above 2 pi while the angles are taken as radians: most likely
  degrees, so the note suggests ``--deg``.

Values are compared in radians and metres; messages show them in the units the user wrote.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..kinematics import CompiledRobot

__all__ = ["configuration_notes", "batch_notes", "angle_notes", "TWO_PI"]

TWO_PI = 2.0 * math.pi
_SLACK = 1e-9  # [rad] or [m]: conversion noise at a limit is not a finding


def _unit(angular: bool, deg: bool) -> str:
    return ("deg" if deg else "rad") if angular else "m"


def _shown(value: float, angular: bool, deg: bool) -> float:
    return math.degrees(value) if angular and deg else value


def _limits_text(lo: float, hi: float, angular: bool, deg: bool) -> str:
    def one(x: float) -> str:
        return f"{_shown(x, angular, deg):.6g}" if math.isfinite(x) else ("-inf" if x < 0 else "inf")

    return f"[{one(lo)}, {one(hi)}] {_unit(angular, deg)}"


def _degrees_hint(hint: str) -> str:
    return f"an angle above 2 pi looks like degrees: {hint}"


def configuration_notes(cr: CompiledRobot, q: Sequence[float] | np.ndarray, *, deg: bool,
                        given: Sequence[bool] | np.ndarray | None = None, check_defaults: bool = True,
                        what: str = "joint", hint: str = "pass --deg") -> list[str]:
    """Notes for one configuration.

    Args:
        cr: the compiled robot (names, limits and which variables are angles).
        q: the configuration, shape (dof,) [rad, m] (already converted from degrees with ``deg``).
        deg: whether the user typed angles in degrees (then no angle is suspicious by size).
        given: per variable, whether the user gave it (a default filled in is never called degrees,
            and is checked against the limits only with ``check_defaults``); None: all given.
        what: how to name a value in messages ("joint", "--seed joint").
        hint: what the degrees note suggests.

    Returns:
        One line per suspicious variable, e.g. ``joint 'elbow' = 30 rad is outside its limits
        [-3.14, 3.14] rad; an angle above 2 pi looks like degrees: pass --deg``.
    """
    q = np.asarray(q, dtype=float).reshape(-1)
    notes = []
    for i, name in enumerate(cr.joint_names):
        angular = bool(cr.angular[i])
        typed = given is None or bool(given[i])
        if not (typed or check_defaults):
            continue
        value, lo, hi = float(q[i]), float(cr.lower[i]), float(cr.upper[i])
        outside = value < lo - _SLACK or value > hi + _SLACK
        big = angular and not deg and abs(value) > TWO_PI + _SLACK and typed
        if not (outside or big):
            continue
        text = f"{what} {name!r} = {_shown(value, angular, deg):.6g} {_unit(angular, deg)}"
        parts = [f"is outside its limits {_limits_text(lo, hi, angular, deg)}"] if outside else []
        if big:
            parts.append(_degrees_hint(hint))
        notes.append(text + " " + "; ".join(parts) if outside else f"{text}: {parts[0]}")
    return notes


def batch_notes(cr: CompiledRobot, Q: np.ndarray, *, deg: bool, row_name: Callable[[int], str] | None = None,
                hint: str = "pass --deg") -> list[str]:
    """Notes for a batch of configurations, one line per joint at most.

    Args:
        Q: shape (N, dof) [rad, m], already converted from degrees with ``deg``.
        row_name: row index (0-based) -> how to name it ("line 5"); default "row i+1".

    Returns:
        e.g. ``joint 'j1': 37 of 1000 values are outside its limits [-2.9, 2.9] rad (first: row 4,
        3.5 rad)``, and for angles above 2 pi without ``deg``: ``... are above 2 pi, which looks like
        degrees; pass --deg (first: ...)``.
    """
    name_of = row_name or (lambda r: f"row {r + 1}")
    Q = np.asarray(Q, dtype=float).reshape(-1, cr.dof)
    N = Q.shape[0]
    notes = []
    if N == 0:
        return notes
    outside = (Q < cr.lower - _SLACK) | (Q > cr.upper + _SLACK)
    big = cr.angular[None, :] & (np.abs(Q) > TWO_PI + _SLACK) if not deg else np.zeros_like(outside)
    for i in np.flatnonzero(outside.any(axis=0) | big.any(axis=0)):
        name, angular = cr.joint_names[i], bool(cr.angular[i])
        for mask, why in ((outside[:, i], f"outside its limits {_limits_text(cr.lower[i], cr.upper[i], angular, deg)}"),
                          (big[:, i], "above 2 pi, which looks like degrees; " + hint)):
            count = int(mask.sum())
            if not count:
                continue
            r = int(np.argmax(mask))
            notes.append(f"joint {name!r}: {count} of {N} values {'is' if count == 1 else 'are'} {why} (first: "
                         f"{name_of(r)}, {_shown(float(Q[r, i]), angular, deg):.6g} {_unit(angular, deg)})")
    return notes


def angle_notes(values: Sequence[float] | np.ndarray, what: str, *, deg: bool, hint: str = "pass --deg") -> list[str]:
    """A note when an angle of ``values`` (as given, radians unless ``deg``) is above 2 pi in
    magnitude: ``--pose roll, pitch, yaw: 180 is above 2 pi; ...``."""
    if deg:
        return []
    big = [float(v) for v in np.asarray(values, dtype=float).reshape(-1) if abs(v) > TWO_PI + _SLACK]
    if not big:
        return []
    return [f"{what}: {big[0]:.6g} is above 2 pi; angles are radians unless said otherwise, and this one "
            f"looks like degrees: {hint}"]
