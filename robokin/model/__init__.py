"""The description as data: Robot, Link, Joint, Inertial, Geometry, SourceSpan."""

from .elements import (
    JOINT_TYPE_DOF,
    Box,
    Calibration,
    Capsule,
    Collision,
    Cylinder,
    Dynamics,
    Geometry,
    Inertia,
    Inertial,
    Joint,
    JointLimit,
    JointType,
    Link,
    Material,
    Mesh,
    Mimic,
    Pose,
    RawElement,
    SafetyController,
    Shape,
    SourceSpan,
    Sphere,
    Visual,
    matrix_from_quat_xyzw,
    matrix_from_rpy,
)
from .robot import Robot, variable_names_of

__all__ = [
    "JOINT_TYPE_DOF", "Box", "Calibration", "Capsule", "Collision", "Cylinder", "Dynamics", "Geometry",
    "Inertia", "Inertial", "Joint", "JointLimit", "JointType", "Link", "Material", "Mesh", "Mimic",
    "Pose", "RawElement", "Robot", "SafetyController", "Shape", "SourceSpan", "Sphere", "Visual",
    "matrix_from_quat_xyzw", "matrix_from_rpy", "variable_names_of",
]
