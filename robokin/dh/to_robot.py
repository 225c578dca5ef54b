"""A DH table as a :class:`robokin.model.Robot` (what ``dh2urdf`` writes).

The chain is built from the table's modified (Craig) form (:func:`convert_convention`), in which
every row ends with the joint's motion: ``A_i = [Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)]
Rz(q_i)`` (or ``Tz(q_i)``), which is exactly a URDF joint: the bracket is its ``<origin>`` (the base
folded into the first one) and z is its axis. So:

* ``link_0`` (or ``base_link`` from the table) is the table's base frame (before ``base``);
* ``link_i`` is the frame on joint axis i with z along it and x along the common normal to axis
  i+1: the modified DH frame i. For a standard table this is DH frame i-1 moved by joint i
  (``F_{i-1} Rz(theta_i) Tz(d_i)``); standard DH frame i is ``link_i @ Tx(a_i) Rx(alpha_i)``;
* ``tool`` hangs off ``link_n`` by a fixed joint carrying the table's ``tool`` transform.

Where a row gives no limits, robokin chooses (and ``dh2urdf`` says so in the file's header):
a revolute joint gets [-pi, pi] rad, which reaches every orientation while keeping the joint
``revolute`` (a ``continuous`` joint has two configuration variables in Pinocchio and no bounds
for IK); a prismatic joint [-1, 1] m. Velocity and effort default to 1 rad/s or 1 m/s and
100 N m or 100 N. Inertials exist only where a row gives a mass (or the caller a ``default_mass``):
a solid cylinder of that mass from the link's frame to the next one (radius a tenth of its length,
at least 0.02 m). robokin invents no mass by default: a moving link without one is reported by
``robokin check`` (MS02), which is the truth about such a table.

Every number is computed by the scalar formulas of :mod:`._scalar` (no BLAS, no SIMD), so that
the written URDF is the same text on every machine.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..model import (
    Cylinder,
    Geometry,
    Inertia,
    Inertial,
    Joint,
    JointLimit,
    Link,
    Material,
    Pose,
    Robot,
    Sphere,
    Visual,
)
from . import _scalar as sc
from .convert import convert_convention
from .table import DHConvention, DHRow, DHTable, default_limits

__all__ = ["robot_from_dh", "DHDefaults", "DEFAULT_VELOCITY", "DEFAULT_EFFORT", "dh_names"]

#: velocity limit where a row gives none: [rad/s] revolute, [m/s] prismatic
DEFAULT_VELOCITY = 1.0
#: effort limit where a row gives none: [N m] revolute, [N] prismatic
DEFAULT_EFFORT = 100.0
_MIN_RADIUS = 0.02  # [m] of an inertial cylinder
_SNAP = 1e-14


@dataclass(frozen=True)
class DHDefaults:
    """Which rows (1-based) got which chosen value, for the header of the written URDF."""

    limits: tuple[int, ...] = ()
    velocity: tuple[int, ...] = ()
    effort: tuple[int, ...] = ()
    mass: tuple[int, ...] = ()
    default_mass: float | None = None


def _unique(name: str, taken: set[str]) -> str:
    out = name
    while out in taken:
        out += "_dh"
    taken.add(out)
    return out


def dh_names(table: DHTable) -> tuple[str, list[str], str, list[str], str]:
    """(root link, [link_1..link_n], tool link, [joint_1..joint_n], tool joint) of the URDF.

    Names given in the table are kept; the generated ones (``link_<i>``, ``joint_<i>``, ``tool``,
    ``tool_joint``) get a ``_dh`` suffix where they would clash with a given name.
    """
    given = {x for x in (table.base_link, table.tool_link) if x}
    given |= {r.link for r in table.rows if r.link} | {r.name for r in table.rows if r.name}
    taken = set(given)

    def pick(explicit: str | None, default: str) -> str:
        return explicit if explicit else _unique(default, taken)

    root = pick(table.base_link, "link_0")
    links = [pick(r.link, f"link_{i}") for i, r in enumerate(table.rows, 1)]
    tool = pick(table.tool_link, "tool")
    joints = [pick(r.name, f"joint_{i}") for i, r in enumerate(table.rows, 1)]
    tool_joint = _unique(f"{tool}_joint" if table.tool_link else "tool_joint", taken)
    return root, links, tool, joints, tool_joint


def _snap(x: float) -> float:
    return 0.0 if abs(x) < _SNAP else float(x)


def pose_from_matrix(T: sc.Mat) -> Pose:
    """A URDF origin (xyz [m], rpy [rad]) of a rigid transform, tiny round-off set to 0."""
    return Pose(xyz=tuple(_snap(v) for v in sc.translation(T)),  # type: ignore[arg-type]
                rpy=tuple(_snap(v) for v in sc.rpy(T)))  # type: ignore[arg-type]


def _row_origin(row: DHRow, before: sc.Mat) -> tuple[sc.Mat, Pose]:
    """``before`` @ Rx(alpha) Tx(a) Rz(theta) Tz(d) of a modified row at q = 0, and its URDF origin.

    Where nothing comes before and theta or alpha is 0, the rotation is Rx(alpha) or Rz(theta)
    and its rpy is the table's own angle (wrapped into (-pi, pi]), not its round trip through
    atan2, so that ``alpha: 0.3`` is written 0.3.
    """
    T = sc.mul(before, sc.rx_tx_rz_tz(row.alpha, row.a, row.theta, row.d))
    if sc.is_identity(before) and (row.theta == 0 or row.alpha == 0):
        xyz = tuple(_snap(v) for v in sc.translation(T))
        angles = (sc.wrap_pi(row.alpha), 0.0, 0.0) if row.theta == 0 else (0.0, 0.0, sc.wrap_pi(row.theta))
        return T, Pose(xyz=xyz, rpy=tuple(_snap(v) for v in angles))  # type: ignore[arg-type]
    return T, pose_from_matrix(T)


def _segment_pose(p: sc.Vec) -> tuple[Pose, float]:
    """Origin of a cylinder from 0 to p (its z along p, x horizontal, centred), and its length [m]."""
    length = sc.norm(p)
    rpy = sc.rpy_of_z_along(p) if length > 1e-12 else (0.0, 0.0, 0.0)
    return Pose(xyz=tuple(_snap(v / 2) for v in p), rpy=tuple(_snap(v) for v in rpy)), length  # type: ignore[arg-type]


def _cylinder_inertial(mass: float, p: sc.Vec) -> Inertial:
    """A solid cylinder of ``mass`` [kg] from the link frame to point p [m]; inertia about its
    centre: Izz = m r^2 / 2 (axial), Ixx = Iyy = m (3 r^2 + L^2) / 12."""
    origin, length = _segment_pose(p)
    r = max(length / 10, _MIN_RADIUS)
    ixx = mass * (3 * r * r + length * length) / 12
    izz = mass * r * r / 2
    return Inertial(origin=origin, mass=mass,
                    inertia=Inertia(ixx=ixx, ixy=0.0, ixz=0.0, iyy=ixx, iyz=0.0, izz=izz))


def _visuals(p_next: sc.Vec, scale: float, joint_axis: bool) -> tuple[Visual, ...]:
    out = []
    if joint_axis:
        out.append(Visual(name="joint_axis", origin=Pose(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)),
                          geometry=Geometry(shapes=(Cylinder(radius=0.05 * scale, length=0.25 * scale),)),
                          material=Material(name="dh_joint")))
    origin, length = _segment_pose(p_next)
    if length > 1e-9:
        out.append(Visual(name="link_body", origin=origin,
                          geometry=Geometry(shapes=(Cylinder(radius=0.02 * scale, length=length),)),
                          material=Material(name="dh_link")))
    return tuple(out)


def robot_from_dh(table: DHTable, *, visual: bool = False, source: str | None = None,
                  default_mass: float | None = None) -> Robot:
    """The URDF model of a DH table: FK root -> tool equals :func:`fk_dh` for every q.

    Args:
        table: the table (either convention).
        visual: add a cylinder along each joint axis and one between consecutive frames.
        source: the file it was read from (``Robot.source``).
        default_mass: [kg] for the links of rows without ``mass`` (None: such links get no
            inertial, which ``robokin check`` reports as MS02 moving-link-massless).

    Returns:
        A Robot with ``source_format == "dh"``, the table on ``metadata["dh_table"]`` and the
        defaulted rows on ``metadata["dh_defaults"]`` (a :class:`DHDefaults`).
    """
    if not table.rows:
        raise ValueError("a DH table needs at least one joint")
    mod = convert_convention(table, DHConvention.MODIFIED)
    root, link_names, tool, joint_names, tool_joint = dh_names(table)
    # joint i's <origin>: the fixed part of modified row i, the base folded into the first
    tool_T = sc.mat(mod.tool)
    placed = [_row_origin(r, sc.mat(mod.base) if i == 0 else sc.IDENTITY) for i, r in enumerate(mod.rows)]
    origins = [T for T, _ in placed]
    # the next frame's origin in each link: link_0 -> joint_1, link_i -> joint_{i+1} or the tool
    next_points = [sc.translation(T) for T in [*origins, tool_T]]
    lengths = [sc.norm(p) for p in next_points]
    scale = max(max(lengths, default=0.0), 0.1)

    d_lim, d_vel, d_eff, d_mass = [], [], [], []
    links = [Link(name=root, visuals=_visuals(next_points[0], scale, False) if visual else ())]
    joints = []
    parent = root
    for i, row in enumerate(table.rows, 1):
        lower, upper = default_limits(row)
        if row.lower is None or row.upper is None:
            d_lim.append(i)
        if row.velocity is None:
            d_vel.append(i)
        if row.effort is None:
            d_eff.append(i)
        limit = JointLimit(lower=_snap(lower), upper=_snap(upper),
                           effort=DEFAULT_EFFORT if row.effort is None else row.effort,
                           velocity=DEFAULT_VELOCITY if row.velocity is None else row.velocity)
        name = link_names[i - 1]
        joints.append(Joint(name=joint_names[i - 1], type=row.type.value, parent=parent, child=name,
                            origin=placed[i - 1][1], axis=(0.0, 0.0, 1.0), limit=limit))
        p_next = next_points[i]
        mass = row.mass if row.mass is not None else default_mass
        if row.mass is None and default_mass is not None:
            d_mass.append(i)
        inertial = _cylinder_inertial(mass, p_next) if mass is not None else None
        links.append(Link(name=name, inertial=inertial,
                          visuals=_visuals(p_next, scale, True) if visual else ()))
        parent = name
    links.append(Link(name=tool, visuals=(Visual(
        name="tool", origin=Pose(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)),
        geometry=Geometry(shapes=(Sphere(radius=0.03 * scale),)), material=Material(name="dh_joint")),)
        if visual else ()))
    joints.append(Joint(name=tool_joint, type="fixed", parent=parent, child=tool,
                        origin=pose_from_matrix(tool_T)))
    materials = (Material(name="dh_joint", color=(0.2, 0.4, 0.8, 1.0)),
                 Material(name="dh_link", color=(0.7, 0.7, 0.7, 1.0))) if visual else ()
    order = [f"material:{m.name}" for m in materials] + [f"link:{root}"]
    for joint, link in zip(joints, links[1:]):
        order += [f"joint:{joint.name}", f"link:{link.name}"]
    return Robot(name=table.name or "dh_robot", links=tuple(links), joints=tuple(joints),
                 materials=materials, source=source, source_format="dh", top_order=tuple(order),
                 metadata={"dh_table": table,
                           "dh_defaults": DHDefaults(tuple(d_lim), tuple(d_vel), tuple(d_eff), tuple(d_mass),
                                                     default_mass)})
