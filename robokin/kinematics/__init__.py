"""Kinematics: the compiled tree, batched FK, Jacobians, manipulability and frame conversions."""

from .compiled import CompiledRobot, Motion, compile_robot
from .fk import fk
from .jacobian import jacobian, manipulability
from .transforms import invert_transform, quat_xyzw_from_matrix, rpy_from_matrix

__all__ = ["CompiledRobot", "Motion", "compile_robot", "fk", "jacobian", "manipulability",
           "invert_transform", "quat_xyzw_from_matrix", "rpy_from_matrix"]
