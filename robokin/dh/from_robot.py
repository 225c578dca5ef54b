"""DH parameters of a serial chain of a Robot (what ``urdf2dh`` writes).

At the zero configuration every joint axis is a line L_1 ... L_n in the base frame. Two more
lines close the sequence: L_0, the base link's z axis, and L_{n+1}, the tip link's z axis. For
each consecutive pair (L_k, L_{k+1}) the common normal N_k is found, with feet P_k on L_k and
Q_k on L_{k+1} and direction x_k, covering the cases of the literature:

* skew axes: the unique common normal;
* intersecting axes: a = 0, x_k = +-(z_k x z_{k+1}) through the intersection;
* parallel axes: the normal's position along the axes is free;
* collinear axes: position and direction are free.

Free choices keep the table simple: the normal starts where the previous one ended (d = 0), its
direction follows the previous x (theta = 0, and the sign of x is chosen so that |theta| <= pi/2,
which may make a negative); for the last pair the tip frame is followed instead, so that a tip on
the last axis gives ``tool`` = identity. The first reference is the base frame itself, so that a
first axis along the base's z axis gives ``base`` = identity.

Frames then follow the convention: modified frame k = (P_k, z along L_k, x_k); standard frame k =
(Q_k, z along L_{k+1}, x_k). Each frame is fixed in link k, so the table (offsets = the zero
configuration's theta or d, joint signs = the URDF axes' directions) reproduces the chain's FK
for every q; this is verified before returning.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConversionError
from ..model import Robot
from ._chain import Chain, chain_between, chain_fk
from .table import DHConvention, DHJointType, DHRow, DHTable, fk_dh

__all__ = ["dh_from_robot", "dh_from_chain"]

_PARALLEL = 1e-9   # |z_a x z_b| below this: parallel axes
_MEETS = 1e-9      # [m] distance below this: intersecting / collinear axes
_SNAP = 1e-13


def _perpendicular(u: np.ndarray) -> np.ndarray:
    helper = np.array([1.0, 0, 0]) if abs(u[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(u, np.cross(helper, u))
    return x / np.linalg.norm(x)


def _orient(x: np.ndarray, prefer: np.ndarray) -> np.ndarray:
    """x or -x, whichever points along ``prefer`` (x itself when they are perpendicular)."""
    return -x if float(x @ prefer) < -1e-9 else x


def _common_normal(pa: np.ndarray, ua: np.ndarray, pb: np.ndarray, ub: np.ndarray,
                   ref_point: np.ndarray, ref_x: np.ndarray, ref_on_b: bool
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(P on line a, Q on line b, unit x perpendicular to both axes) of the chosen common normal.

    ``ref_point`` lies on line a (or on line b with ``ref_on_b``) and fixes the normal's position
    where it is free; ``ref_x`` is the preferred direction of x.
    """
    w = np.cross(ua, ub)
    r = pb - pa
    if np.linalg.norm(w) > _PARALLEL:
        b = float(ua @ ub)
        denom = float(w @ w)  # = 1 - b^2 for unit axes, without the cancellation
        s = (float(r @ ua) - b * float(r @ ub)) / denom
        t = (b * float(r @ ua) - float(r @ ub)) / denom
        P, Q = pa + s * ua, pb + t * ub
        # the normal's direction is w (exactly perpendicular to both axes); the feet only give
        # its sign, which would be noise for nearly intersecting axes
        normal = w / np.linalg.norm(w)
        gap = float((Q - P) @ normal)
        if abs(gap) > _MEETS:
            x = _orient(normal if gap > 0 else -normal, ref_x)
            return P, P + float(gap * (normal @ x)) * x, x
        X = (P + Q) / 2
        return X, X, _orient(normal, ref_x)
    r_perp = r - float(r @ ua) * ua
    dist = float(np.linalg.norm(r_perp))
    if ref_on_b:
        Q = ref_point
        P = Q - r_perp
    else:
        P = ref_point
        Q = P + r_perp
    if dist > _MEETS:
        return P, Q, _orient(r_perp / dist, ref_x)
    x = ref_x - float(ref_x @ ua) * ua
    n = float(np.linalg.norm(x))
    x = x / n if n > 1e-6 else _perpendicular(ua)
    return P, P, x


def _project(point: np.ndarray, p: np.ndarray, u: np.ndarray) -> np.ndarray:
    return p + float((point - p) @ u) * u


def _frame(origin: np.ndarray, z: np.ndarray, x: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = origin
    return T


def _snap(v: float) -> float:
    return 0.0 if abs(v) < _SNAP else float(v)


def _row_parameters(M: np.ndarray, convention: DHConvention) -> tuple[float, float, float, float]:
    """(a, alpha, d, theta) of a transform of DH shape between consecutive frames."""
    R, t = M[:3, :3], M[:3, 3]
    if convention is DHConvention.STANDARD:   # Rz(theta) Tz(d) Tx(a) Rx(alpha)
        theta = math.atan2(R[1, 0], R[0, 0])
        alpha = math.atan2(R[2, 1], R[2, 2])
        return t[0] * math.cos(theta) + t[1] * math.sin(theta), alpha, t[2], theta
    alpha = math.atan2(-R[1, 2], R[2, 2])       # Rx(alpha) Tx(a) Rz(theta) Tz(d)
    theta = math.atan2(-R[0, 1], R[0, 0])
    return t[0], alpha, -math.sin(alpha) * t[1] + math.cos(alpha) * t[2], theta


def dh_from_chain(chain: Chain, convention: DHConvention | str, *, robot: Robot | None = None) -> DHTable:
    """The DH table of a chain (see the module docstring); ``robot`` supplies names and masses."""
    convention = DHConvention.parse(convention)
    movable = chain.movable
    n = len(movable)
    # lines at q = 0, in the base frame: L_0 (base z), L_1..L_n (joint axes), L_{n+1} (tip z)
    points, dirs = [np.zeros(3)], [np.array([0.0, 0, 1])]
    T = np.eye(4)
    movable_ids = {id(j) for j in movable}
    for j in chain.joints:
        if j.origin is not None:
            T = T @ j.origin.matrix
        if id(j) in movable_ids:
            u = np.asarray(j.effective_axis, dtype=float)
            points.append(T[:3, 3].copy())
            dirs.append(T[:3, :3] @ (u / np.linalg.norm(u)))
    T_tip = T
    points.append(T_tip[:3, 3].copy())
    dirs.append(T_tip[:3, 2].copy())

    feet_p, feet_q, xs = [], [], []
    ref_point, ref_x = np.zeros(3), np.array([1.0, 0, 0])
    for k in range(n + 1):
        last = k == n
        if last:
            ref_point, ref_x = T_tip[:3, 3], T_tip[:3, 0]
        else:
            ref_point = _project(ref_point, points[k], dirs[k])
        P, Q, x = _common_normal(points[k], dirs[k], points[k + 1], dirs[k + 1], ref_point, ref_x,
                                 ref_on_b=last)
        feet_p.append(P)
        feet_q.append(Q)
        xs.append(x)
        ref_point, ref_x = Q, x

    if convention is DHConvention.MODIFIED:
        frames = [_frame(feet_p[k], dirs[k], xs[k]) for k in range(n + 1)]
    else:
        frames = [_frame(feet_q[k], dirs[k + 1], xs[k]) for k in range(n + 1)]

    rows = []
    for i, j in enumerate(movable, 1):
        M = np.linalg.solve(frames[i - 1], frames[i])
        a, alpha, d, theta = (_snap(v) for v in _row_parameters(M, convention))
        rows.append(_row(j, a, alpha, d, theta, robot))
    table = DHTable(convention=convention, rows=tuple(rows), base=_clean(frames[0]),
                    tool=_clean(np.linalg.solve(frames[n], T_tip)),
                    name=robot.name if robot is not None else None,
                    base_link=chain.base, tool_link=chain.tip)
    _verify(chain, table)
    return table


def _clean(T: np.ndarray) -> np.ndarray:
    out = np.where(np.abs(T) < _SNAP, 0.0, T)
    out[3] = (0.0, 0.0, 0.0, 1.0)
    return out


def _row(joint, a: float, alpha: float, d: float, theta: float, robot: Robot | None) -> DHRow:  # type: ignore[no-untyped-def]
    lim = joint.limit
    bounded = joint.type != "continuous" and lim is not None
    mass = None
    if robot is not None and joint.child is not None and robot.has_link(joint.child):
        inertial = robot.link(joint.child).inertial
        if inertial is not None and inertial.mass is not None and inertial.mass > 0:
            mass = inertial.mass
    return DHRow(
        type=DHJointType.PRISMATIC if joint.type == "prismatic" else DHJointType.REVOLUTE,
        a=a, alpha=alpha, d=d, theta=theta, name=joint.name,
        lower=lim.lower if bounded and lim.lower is not None and lim.upper is not None else None,
        upper=lim.upper if bounded and lim.lower is not None and lim.upper is not None else None,
        velocity=lim.velocity if lim is not None and lim.velocity is not None and lim.velocity > 0 else None,
        effort=lim.effort if lim is not None and lim.effort is not None and lim.effort > 0 else None,
        mass=mass)


def _verify(chain: Chain, table: DHTable) -> None:
    rng = np.random.default_rng(0)
    q = rng.uniform(-math.pi, math.pi, size=(16, table.dof))
    q[0] = 0.0
    err = np.abs(chain_fk(chain, q) - fk_dh(table, q)).max()
    scale = 1.0 + float(np.abs(fk_dh(table, q)[:, :3, 3]).max())
    if not err <= 1e-9 * scale:
        raise ConversionError(f"internal error: the extracted DH table differs from the chain's FK by "
                              f"{err:.3g}; please report this with the URDF")


def dh_from_robot(robot: Robot, base: str, tip: str,
                  convention: DHConvention | str = DHConvention.STANDARD) -> DHTable:
    """The DH table of the serial chain ``base`` -> ``tip`` of ``robot``.

    The table's FK (with its ``base`` and ``tool`` transforms) equals the chain's T_base_tip for
    every q; joint names, signs, zero positions, limits, velocities, efforts and link masses are
    kept. Fixed joints are folded in.

    Raises:
        UnknownNameError: an unknown link.
        ConversionError: no serial chain base -> tip, or a joint DH cannot express (planar,
            floating, mimic).
    """
    return dh_from_chain(chain_between(robot, base, tip), convention, robot=robot)
