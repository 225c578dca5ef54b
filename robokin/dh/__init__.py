"""Denavit-Hartenberg tables: data, FK, conversion to and from a Robot, both conventions."""

from .convert import convert_convention
from .from_robot import dh_from_robot
from .table import DHConvention, DHJointType, DHRow, DHTable, fk_dh
from .to_robot import robot_from_dh
from .yaml_writer import dh_table_to_yaml

__all__ = ["DHConvention", "DHJointType", "DHRow", "DHTable", "convert_convention", "dh_from_robot",
           "dh_table_to_yaml", "fk_dh", "robot_from_dh"]
