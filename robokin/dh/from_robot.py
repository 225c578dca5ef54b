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
from . import _scalar as sc
from ._chain import Chain, chain_between, chain_fk
from .table import DHConvention, DHJointType, DHRow, DHTable, fk_dh

__all__ = ["dh_from_robot", "dh_from_chain", "verify_written"]

_PARALLEL = 1e-9   # |z_a x z_b| below this: parallel axes
_MEETS = 1e-9      # [m] distance below this: intersecting / collinear axes
_SNAP = 1e-13


def _perpendicular(u: sc.Vec) -> sc.Vec:
    helper = (1.0, 0.0, 0.0) if abs(u[0]) < 0.9 else (0.0, 1.0, 0.0)
    x = sc.cross(u, sc.cross(helper, u))
    return sc.scale(1.0 / sc.norm(x), x)


def _orient(x: sc.Vec, prefer: sc.Vec) -> sc.Vec:
    """x or -x, whichever points along ``prefer`` (x itself when they are perpendicular)."""
    return sc.scale(-1.0, x) if sc.dot(x, prefer) < -1e-9 else x


def _common_normal(pa: sc.Vec, ua: sc.Vec, pb: sc.Vec, ub: sc.Vec, ref_point: sc.Vec, ref_x: sc.Vec,
                   ref_on_b: bool) -> tuple[sc.Vec, sc.Vec, sc.Vec]:
    """(P on line a, Q on line b, unit x perpendicular to both axes) of the chosen common normal.

    ``ref_point`` lies on line a (or on line b with ``ref_on_b``) and fixes the normal's position
    where it is free; ``ref_x`` is the preferred direction of x.
    """
    w = sc.cross(ua, ub)
    r = sc.sub(pb, pa)
    w_norm = sc.norm(w)
    if w_norm > _PARALLEL:
        b = sc.dot(ua, ub)
        denom = sc.dot(w, w)  # = 1 - b^2 for unit axes, without the cancellation
        ra, rb = sc.dot(r, ua), sc.dot(r, ub)
        s, t = (ra - b * rb) / denom, (b * ra - rb) / denom
        P, Q = sc.add(pa, sc.scale(s, ua)), sc.add(pb, sc.scale(t, ub))
        # the normal's direction is w (exactly perpendicular to both axes); the feet only give
        # its sign, which would be noise for nearly intersecting axes
        normal = sc.scale(1.0 / w_norm, w)
        gap = sc.dot(sc.sub(Q, P), normal)
        if abs(gap) > _MEETS:
            x = _orient(normal if gap > 0 else sc.scale(-1.0, normal), ref_x)
            return P, sc.add(P, sc.scale(gap * sc.dot(normal, x), x)), x
        X = sc.scale(0.5, sc.add(P, Q))
        return X, X, _orient(normal, ref_x)
    r_perp = sc.sub(r, sc.scale(sc.dot(r, ua), ua))
    dist = sc.norm(r_perp)
    if ref_on_b:
        Q = ref_point
        P = sc.sub(Q, r_perp)
    else:
        P = ref_point
        Q = sc.add(P, r_perp)
    if dist > _MEETS:
        return P, Q, _orient(sc.scale(1.0 / dist, r_perp), ref_x)
    x = sc.sub(ref_x, sc.scale(sc.dot(ref_x, ua), ua))
    n = sc.norm(x)
    x = sc.scale(1.0 / n, x) if n > 1e-6 else _perpendicular(ua)
    return P, P, x


def _project(point: sc.Vec, p: sc.Vec, u: sc.Vec) -> sc.Vec:
    return sc.add(p, sc.scale(sc.dot(sc.sub(point, p), u), u))


def _snap(v: float) -> float:
    return 0.0 if abs(v) < _SNAP else float(v)


def _row_parameters(M: sc.Mat, convention: DHConvention) -> tuple[float, float, float, float]:
    """(a, alpha, d, theta) of a transform of DH shape between consecutive frames."""
    t = sc.translation(M)
    if convention is DHConvention.STANDARD:   # Rz(theta) Tz(d) Tx(a) Rx(alpha)
        theta = math.atan2(M[1][0], M[0][0])
        alpha = math.atan2(M[2][1], M[2][2])
        return t[0] * math.cos(theta) + t[1] * math.sin(theta), alpha, t[2], theta
    alpha = math.atan2(-M[1][2], M[2][2])       # Rx(alpha) Tx(a) Rz(theta) Tz(d)
    theta = math.atan2(-M[0][1], M[0][0])
    return t[0], alpha, -math.sin(alpha) * t[1] + math.cos(alpha) * t[2], theta


def _rotate(T: sc.Mat, u: sc.Vec) -> sc.Vec:
    return tuple(T[i][0] * u[0] + T[i][1] * u[1] + T[i][2] * u[2] for i in range(3))  # type: ignore[return-value]


def dh_from_chain(chain: Chain, convention: DHConvention | str, *, robot: Robot | None = None) -> DHTable:
    """The DH table of a chain (see the module docstring); ``robot`` supplies names and masses.

    The geometry is computed in scalars (:mod:`._scalar`), so the table is the same to the bit on
    every machine.
    """
    convention = DHConvention.parse(convention)
    movable = chain.movable
    n = len(movable)
    # lines at q = 0, in the base frame: L_0 (base z), L_1..L_n (joint axes), L_{n+1} (tip z)
    points: list[sc.Vec] = [(0.0, 0.0, 0.0)]
    dirs: list[sc.Vec] = [(0.0, 0.0, 1.0)]
    T = sc.IDENTITY
    movable_ids = {id(j) for j in movable}
    for j in chain.joints:
        if j.origin is not None:
            T = sc.mul(T, sc.mat(j.origin.matrix))
        if id(j) in movable_ids:
            u = tuple(float(v) for v in j.effective_axis)
            points.append(sc.translation(T))
            dirs.append(_rotate(T, sc.scale(1.0 / sc.norm(u), u)))  # type: ignore[arg-type]
    T_tip = T
    points.append(sc.translation(T_tip))
    dirs.append(sc.column(T_tip, 2))

    feet_p, feet_q, xs = [], [], []
    ref_point, ref_x = (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)
    for k in range(n + 1):
        last = k == n
        if last:
            ref_point, ref_x = sc.translation(T_tip), sc.column(T_tip, 0)
        else:
            ref_point = _project(ref_point, points[k], dirs[k])
        P, Q, x = _common_normal(points[k], dirs[k], points[k + 1], dirs[k + 1], ref_point, ref_x,
                                 ref_on_b=last)
        feet_p.append(P)
        feet_q.append(Q)
        xs.append(x)
        ref_point, ref_x = Q, x

    if convention is DHConvention.MODIFIED:
        frames = [sc.frame(feet_p[k], dirs[k], xs[k]) for k in range(n + 1)]
    else:
        frames = [sc.frame(feet_q[k], dirs[k + 1], xs[k]) for k in range(n + 1)]

    rows = []
    for i, j in enumerate(movable, 1):
        M = sc.inverse_times(frames[i - 1], frames[i])
        a, alpha, d, theta = (_snap(v) for v in _row_parameters(M, convention))
        rows.append(_row(j, a, alpha, d, theta, robot))
    table = DHTable(convention=convention, rows=tuple(rows), base=_clean(frames[0]),
                    tool=_clean(sc.inverse_times(frames[n], T_tip)),
                    name=robot.name if robot is not None else None,
                    base_link=chain.base, tool_link=chain.tip)
    _verify(chain, table)
    return table


def _clean(T: sc.Mat) -> np.ndarray:
    out = np.array([[_snap(v) for v in row] for row in T])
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


def verify_written(robot: Robot, base: str, tip: str, text: str) -> None:
    """Check that the YAML text of a table (angles rounded as written) has the chain's FK.

    Raises:
        ConversionError: the written table differs from the chain by more than 1e-9 (relative to
            the reach); this would be a bug of the writer.
    """
    from ..io.dh import read_dh_text

    _verify(chain_between(robot, base, tip), read_dh_text(text, "yaml"))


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
