"""The elements of a robot description as plain, immutable data.

Every class mirrors one URDF element. A field that is ``None`` means the element or attribute was
absent in the source, so that writing the model back reproduces what was read: robokin never
invents a default on read. The effective value (URDF's default where absent) is a property.

Each element carries ``span`` (where it was read; ignored by ``==``), ``extra_attrs`` (attributes
robokin does not model, kept verbatim), ``extra`` (unknown child elements, kept verbatim) and
``text`` (text written inside the element, which URDF gives no meaning: whitespace-normalized,
None when there is none).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "SourceSpan", "RawElement", "Pose", "Box", "Cylinder", "Sphere", "Mesh", "Capsule", "Shape", "Geometry",
    "Material", "Visual", "Collision", "Inertia", "Inertial", "Link", "JointType", "JointLimit",
    "Dynamics", "Calibration", "Mimic", "SafetyController", "Joint",
]

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class SourceSpan:
    """Where an element was read.

    Attributes:
        path: the file (for xacro input: the xacro file; positions are in its expansion).
        line: 1-based line of the element's start tag.
        column: 1-based column of the ``<`` of the start tag.
        element: a readable path such as ``link[@name='base']/inertial/inertia``.
    """

    path: str | None
    line: int
    column: int
    element: str = ""


@dataclass(frozen=True, kw_only=True)
class _Element:
    span: SourceSpan | None = field(default=None, compare=False, repr=False)
    extra_attrs: tuple[tuple[str, str], ...] = ()
    extra: tuple[RawElement, ...] = ()
    text: str | None = None


@dataclass(frozen=True)
class RawElement:
    """An element robokin does not model (transmission, gazebo, sensor, ...), kept as XML text."""

    tag: str
    xml: str
    span: SourceSpan | None = field(default=None, compare=False, repr=False)


def matrix_from_rpy(rpy: Vec3) -> np.ndarray:
    """Rotation matrix of URDF's fixed-axis roll, pitch, yaw: ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``."""
    import numpy as np

    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def matrix_from_quat_xyzw(q: tuple[float, float, float, float]) -> np.ndarray:
    """Rotation matrix of a quaternion given as (x, y, z, w); normalized first."""
    import numpy as np

    x, y, z, w = np.asarray(q, dtype=float) / math.sqrt(sum(c * c for c in q))
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


@dataclass(frozen=True, kw_only=True)
class Pose(_Element):
    """An ``<origin>``: translation [m] and rotation (rpy [rad], or quat_xyzw in URDF 1.1+).

    ``None`` fields were absent; when both rpy and quat_xyzw are given the quaternion wins,
    as in urdfdom.
    """

    xyz: Vec3 | None = None
    rpy: Vec3 | None = None
    quat_xyzw: tuple[float, float, float, float] | None = None

    @property
    def translation(self) -> np.ndarray:
        """Shape (3,), [m]."""
        import numpy as np

        return np.array(self.xyz if self.xyz is not None else (0.0, 0.0, 0.0), dtype=float)

    @property
    def rotation(self) -> np.ndarray:
        """Shape (3, 3)."""
        if self.quat_xyzw is not None:
            return matrix_from_quat_xyzw(self.quat_xyzw)
        return matrix_from_rpy(self.rpy if self.rpy is not None else (0.0, 0.0, 0.0))

    @property
    def matrix(self) -> np.ndarray:
        """Homogeneous transform parent -> this frame, shape (4, 4)."""
        import numpy as np

        T = np.eye(4)
        T[:3, :3] = self.rotation
        T[:3, 3] = self.translation
        return T


IDENTITY_POSE = Pose()


# --- geometry -------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class Box(_Element):
    """``<box size="x y z">``, [m]."""

    size: Vec3 | None = None


@dataclass(frozen=True, kw_only=True)
class Cylinder(_Element):
    """``<cylinder radius length>`` along the local z axis, [m]."""

    radius: float | None = None
    length: float | None = None


@dataclass(frozen=True, kw_only=True)
class Sphere(_Element):
    """``<sphere radius>``, [m]."""

    radius: float | None = None


@dataclass(frozen=True, kw_only=True)
class Mesh(_Element):
    """``<mesh filename scale>``; filename as written (``package://``, ``file://`` or relative)."""

    filename: str | None = None
    scale: Vec3 | None = None


@dataclass(frozen=True, kw_only=True)
class Capsule(_Element):
    """``<capsule radius length>`` (URDF 1.1+): a cylinder of ``length`` along the local z axis
    capped by two hemispheres of ``radius``, [m]."""

    radius: float | None = None
    length: float | None = None


Shape = Box | Cylinder | Sphere | Mesh | Capsule


@dataclass(frozen=True, kw_only=True)
class Geometry(_Element):
    """``<geometry>``: URDF wants exactly one shape; all that were written are kept."""

    shapes: tuple[Shape, ...] = ()

    @property
    def shape(self) -> Shape | None:
        return self.shapes[0] if self.shapes else None


@dataclass(frozen=True, kw_only=True)
class Material(_Element):
    """``<material name>`` with ``<color rgba>`` and/or ``<texture filename>``."""

    name: str | None = None
    color: tuple[float, float, float, float] | None = None
    texture: str | None = None
    color_span: SourceSpan | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True, kw_only=True)
class Visual(_Element):
    name: str | None = None
    origin: Pose | None = None
    geometry: Geometry | None = None
    material: Material | None = None


@dataclass(frozen=True, kw_only=True)
class Collision(_Element):
    name: str | None = None
    origin: Pose | None = None
    geometry: Geometry | None = None


# --- inertia ------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class Inertia(_Element):
    """``<inertia>``: the tensor about the centre of mass, in the inertial frame, [kg m^2].

    Sign convention as URDF: the off-diagonal attributes are the tensor's entries, so the
    matrix is ``[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]``.
    """

    ixx: float | None = None
    ixy: float | None = None
    ixz: float | None = None
    iyy: float | None = None
    iyz: float | None = None
    izz: float | None = None

    @property
    def matrix(self) -> np.ndarray:
        """Shape (3, 3); absent entries count as 0."""
        import numpy as np

        g = lambda v: 0.0 if v is None else v  # noqa: E731
        xx, xy, xz, yy, yz, zz = (g(v) for v in (self.ixx, self.ixy, self.ixz, self.iyy, self.iyz, self.izz))
        return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


@dataclass(frozen=True, kw_only=True)
class Inertial(_Element):
    origin: Pose | None = None
    mass: float | None = None
    inertia: Inertia | None = None
    mass_span: SourceSpan | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True, kw_only=True)
class Link(_Element):
    name: str | None = None
    inertial: Inertial | None = None
    visuals: tuple[Visual, ...] = ()
    collisions: tuple[Collision, ...] = ()


# --- joints -------------------------------------------------------------------------------


class JointType(str, Enum):
    REVOLUTE = "revolute"
    CONTINUOUS = "continuous"
    PRISMATIC = "prismatic"
    FIXED = "fixed"
    FLOATING = "floating"
    PLANAR = "planar"


#: Number of joint variables each joint type contributes (mimic joints contribute none).
JOINT_TYPE_DOF = {"revolute": 1, "continuous": 1, "prismatic": 1, "fixed": 0, "floating": 6, "planar": 3}


@dataclass(frozen=True, kw_only=True)
class JointLimit(_Element):
    """``<limit>``: lower/upper in [rad] (revolute) or [m] (prismatic); effort [N m] or [N];
    velocity [rad/s] or [m/s].

    URDF 1.2 adds acceleration and deceleration [rad/s^2] or [m/s^2] and jerk [rad/s^3] or
    [m/s^3]; urdfdom ignores them below 1.2 (robokin keeps them as written either way). In 1.2
    an absent deceleration means the acceleration limit, absent others mean unlimited.
    """

    lower: float | None = None
    upper: float | None = None
    effort: float | None = None
    velocity: float | None = None
    acceleration: float | None = None
    deceleration: float | None = None
    jerk: float | None = None


@dataclass(frozen=True, kw_only=True)
class Dynamics(_Element):
    damping: float | None = None
    friction: float | None = None


@dataclass(frozen=True, kw_only=True)
class Calibration(_Element):
    rising: float | None = None
    falling: float | None = None
    reference_position: float | None = None


@dataclass(frozen=True, kw_only=True)
class Mimic(_Element):
    """``<mimic joint multiplier offset>``: value = multiplier * value(joint) + offset."""

    joint: str | None = None
    multiplier: float | None = None
    offset: float | None = None

    @property
    def effective_multiplier(self) -> float:
        return 1.0 if self.multiplier is None else self.multiplier

    @property
    def effective_offset(self) -> float:
        return 0.0 if self.offset is None else self.offset


@dataclass(frozen=True, kw_only=True)
class SafetyController(_Element):
    soft_lower_limit: float | None = None
    soft_upper_limit: float | None = None
    k_position: float | None = None
    k_velocity: float | None = None


@dataclass(frozen=True, kw_only=True)
class Joint(_Element):
    """``<joint>``. ``type`` is kept as written so that an unknown type is a finding, not a crash."""

    name: str | None = None
    type: str | None = None
    parent: str | None = None
    child: str | None = None
    origin: Pose | None = None
    axis: Vec3 | None = None
    limit: JointLimit | None = None
    dynamics: Dynamics | None = None
    calibration: Calibration | None = None
    mimic: Mimic | None = None
    safety_controller: SafetyController | None = None
    parent_span: SourceSpan | None = field(default=None, compare=False, repr=False)
    child_span: SourceSpan | None = field(default=None, compare=False, repr=False)
    axis_span: SourceSpan | None = field(default=None, compare=False, repr=False)

    @property
    def effective_axis(self) -> Vec3:
        """The axis, URDF's default (1, 0, 0) where absent."""
        return self.axis if self.axis is not None else (1.0, 0.0, 0.0)

    @property
    def is_movable(self) -> bool:
        return self.type in ("revolute", "continuous", "prismatic", "floating", "planar")
