"""The findings of ``robokin diff`` from a fitted relation: transforms, signs, offsets, limits, geometry.

See :mod:`robokin.analysis.diff` for the kinds of findings.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from .diff_types import MAX_FIT_JOINTS, Finding, JointMatch

if TYPE_CHECKING:
    from ._diff_fit import Fit

__all__ = ["relation_findings", "clean_matrix"]

_LIMIT_TOL = 1e-9

def _fmt_matrix(T: np.ndarray) -> str:
    from ..kinematics.transforms import rpy_from_matrix

    xyz = " ".join(f"{v:.6g}" for v in _clean(T[:3, 3]))
    rpy = " ".join(f"{v:.6g}" for v in _clean(rpy_from_matrix(T[:3, :3])))
    return f"xyz [{xyz}] m, rpy [{rpy}] rad"


def _clean(v: np.ndarray) -> np.ndarray:
    """v with entries within 1e-12 of 0, 1 or -1 put on them (for display and JSON)."""
    v = np.asarray(v, dtype=float)
    near = np.round(v)
    return np.where((np.abs(v - near) < 1e-12) & (np.abs(near) <= 1), near, v) + 0.0


def clean_matrix(T: np.ndarray) -> list[list[float]]:
    """T as lists with entries within 1e-12 of 0, 1 or -1 put on them."""
    return _clean(T).tolist()


def _transform_data(T: np.ndarray) -> dict[str, Any]:
    from ..kinematics.transforms import rpy_from_matrix
    from ._diff_fit import rotation_angles

    return {"matrix": _clean(T).tolist(), "xyz": _clean(T[:3, 3]).tolist(),
            "rpy": _clean(rpy_from_matrix(T[:3, :3])).tolist(),
            "translation": float(np.linalg.norm(T[:3, 3])), "rotation": float(rotation_angles(T[:3, :3]))}


def _is_identity(T: np.ndarray, tol: float) -> bool:
    from ._diff_fit import rotation_angles

    return float(np.linalg.norm(T[:3, 3])) <= tol and float(rotation_angles(T[:3, :3])) <= tol


def _limits_finding(m: JointMatch, angular: bool) -> Finding | None:
    """Compare B's limits with A's mapped through q_B = s q_A + o."""
    lo, hi = sorted((m.sign * m.lower_a + m.offset, m.sign * m.upper_a + m.offset))
    unit = "rad" if angular else "m"
    same = all((math.isinf(x) and math.isinf(y) and (x > 0) == (y > 0)) or abs(x - y) <= _LIMIT_TOL * max(1.0, abs(x))
               for x, y in ((lo, m.lower_b), (hi, m.upper_b)))
    if same:
        return None
    # a continuous joint against a revolute one that turns at least once: the same angles are reachable
    full_turn = angular and (math.isinf(hi - lo) or math.isinf(m.upper_b - m.lower_b)) and (
        hi - lo >= 2 * math.pi - 1e-9) and (m.upper_b - m.lower_b >= 2 * math.pi - 1e-9)
    text = (f"joint {m.b}: limits [{m.lower_a:.6g}, {m.upper_a:.6g}] {unit} in A"
            + (f" (as B's variable: [{lo:.6g}, {hi:.6g}])" if (m.sign, m.offset) != (1, 0.0) else "")
            + f", [{m.lower_b:.6g}, {m.upper_b:.6g}] {unit} in B")
    if full_turn:
        text += " (both allow every angle)"
    return Finding("limits", text, counts=not full_turn,
                   data={"joint_a": m.a, "joint_b": m.b, "a": [m.lower_a, m.upper_a], "b": [m.lower_b, m.upper_b],
                         "a_as_b": [lo, hi]})


def relation_findings(fit: Fit, joints: tuple[JointMatch, ...], ca, tol: float, lines: tuple,  # type: ignore[no-untyped-def]
                      long_chain: bool = False, parameters_differ: bool = True) -> list[Finding]:
    """The findings of a fit: transforms, signs, offsets and limits, or why FK differs.

    ``lines``: (B's first joint's line in B's base frame, A's last joint's line in A's tip frame),
    each (unit direction, point, revolute) or None. ``long_chain``: no relation was sought;
    ``parameters_differ``: the DH-like parameters differ whatever the axis directions.
    """
    out: list[Finding] = []
    if not fit.explained:
        if fit.geometry:
            why = "the joint axes are placed differently (the parameters below)"
        elif long_chain:
            why = (f"the chains have {len(joints)} joint variables, and beyond {MAX_FIT_JOINTS} no base or tool "
                   "transform, axis signs and zero offsets are fitted; "
                   + ("the parameters below differ" if parameters_differ else "their DH-like parameters agree "
                      "whatever the axis directions, so axis directions or zero angles differ"))
        else:
            why = (f"still {fit.position_error:.3g} m, {fit.rotation_error:.3g} rad after the best fit of a base and "
                   "tool transform, axis signs and zero offsets")
        out.append(Finding("fk", f"FK differs: {fit.raw_position_error:.3g} m, {fit.raw_rotation_error:.3g} rad at "
                           f"most: {why}", data={"position": fit.position_error, "rotation": fit.rotation_error}))
        return out
    for kind, T, line, k, label in (("base_transform", fit.X, lines[0], 0, "base transform T_baseB_baseA"),
                                    ("tool_transform", fit.Y, lines[1], -1, "tool transform T_tipA_tipB")):
        if _is_identity(T, tol):
            continue
        text, offset = _equivalent(T, line, joints[k].b, tol, base=kind == "base_transform") if joints else ("", None)
        data = _transform_data(T)
        if offset is not None:
            data["equivalent_zero_offset"] = {"joint_a": joints[k].a, "joint_b": joints[k].b, "offset": offset}
        out.append(Finding(kind, f"constant {label}: {_fmt_matrix(T)}{text}", data=data))
    for k, m in enumerate(joints):
        angular = bool(ca.angular[k]) if k < len(ca.angular) else True
        unit = "rad" if angular else "m"
        if m.sign < 0:
            out.append(Finding("axis_sign", f"joint {m.b}: axis flipped (q_B = -q_A)",
                               data={"joint_a": m.a, "joint_b": m.b, "sign": -1}))
        if m.offset != 0.0:
            deg = f" ({math.degrees(m.offset):.6g} deg)" if angular else ""
            relation = f"q_B = {'-' if m.sign < 0 else ''}q_A {'+' if m.offset > 0 else '-'} {abs(m.offset):.9g}"
            out.append(Finding("zero_offset", f"joint {m.b}: zero offset {m.offset:.9g} {unit}{deg} ({relation})",
                               data={"joint_a": m.a, "joint_b": m.b, "offset": m.offset, "sign": m.sign}))
        limits = _limits_finding(m, angular)
        if limits is not None:
            out.append(limits)
    return out


def _line_angle(T: np.ndarray, line: tuple[np.ndarray, np.ndarray, bool] | None, tol: float) -> float | None:
    """theta when T is the motion of a joint on ``line`` = (unit direction, point, revolute) by theta, else None."""
    from ..ik.verify import rotation_vectors

    if line is None:
        return None
    w, c, revolute = line
    R, t = T[:3, :3], T[:3, 3]
    if revolute:
        r = rotation_vectors(R)
        theta = float(r @ w)
        if np.linalg.norm(r - theta * w) > tol or np.linalg.norm(t - (np.eye(3) - R) @ c) > tol:
            return None
        return theta
    theta = float(t @ w)
    if np.linalg.norm(rotation_vectors(R)) > tol or np.linalg.norm(t - theta * w) > tol:
        return None
    return theta


def _equivalent(T: np.ndarray, line: tuple[np.ndarray, np.ndarray, bool] | None, joint: str, tol: float,
                base: bool) -> tuple[str, float | None]:
    """The text (and offset) saying that a base (tool) transform is a moved zero of the first (last) joint."""
    theta = _line_angle(T, line, max(tol, 1e-9))
    if theta is None or line is None:
        return "", None
    offset = -theta   # T_B(q) = Rot(line, theta) T_A(q) = T_A(q - theta e_1): q_B = q_A - theta
    unit = "rad" if line[2] else "m"
    return (f"; this is the motion of {joint} by {theta:.9g} {unit}: equivalently {joint}'s zero is moved "
            f"(q_B = q_A {'+' if offset >= 0 else '-'} {abs(offset):.9g}), which is reported as a "
            f"{'base' if base else 'tool'} transform by convention"), offset

