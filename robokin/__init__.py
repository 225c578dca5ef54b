"""robokin: read, check and convert robot descriptions; forward and inverse kinematics."""

from __future__ import annotations

from .errors import RobokinError
from .model import Robot

__version__ = "0.1.0"

__all__ = ["Robot", "RobokinError", "load", "__version__"]


def load(path, *, package_paths=(), xacro_args=None):  # type: ignore[no-untyped-def]
    """Read a URDF, xacro file or DH table into a :class:`Robot`; see :func:`robokin.io.load`."""
    from .io import load as _load

    return _load(path, package_paths=package_paths, xacro_args=xacro_args)
