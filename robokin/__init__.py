"""robokin: read, check and convert robot descriptions; forward and inverse kinematics."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from .errors import RobokinError

if TYPE_CHECKING:
    from .model import Robot

__version__ = "0.1.0"

__all__ = ["Robot", "RobokinError", "load", "check", "ik", "available_solvers", "__version__"]


def load(path: str | os.PathLike[str], *, package_paths: Sequence[str | os.PathLike[str]] = (),
         xacro_args: Mapping[str, str] | None = None, problems: list | None = None,
         allow_eval: bool = False) -> Robot:
    """Read a URDF, xacro file or DH table into a :class:`Robot`; see :func:`robokin.io.load`."""
    from .io import load as _load

    return _load(path, package_paths=package_paths, xacro_args=xacro_args, problems=problems,
                 allow_eval=allow_eval)


def check(paths: str | os.PathLike[str] | Sequence[str | os.PathLike[str]], **options: Any) -> list:
    """Check descriptions and return the findings (``Diagnostic`` objects with the JSON fields as
    attributes); see :func:`robokin.checks.check` for the options (select, ignore, target, ...)."""
    from .checks import check as _check

    return _check(paths, **options)


def __getattr__(name: str) -> Any:
    # ``robokin.ik`` is the subpackage, and it is callable: robokin.ik(robot, T, tip=...) is
    # robokin.ik.ik(...); ``robokin.Robot`` is the model class. Both are imported on first use so
    # that ``import robokin`` (and ``robokin --help``) stays light.
    import importlib

    if name == "ik":
        return importlib.import_module(".ik", __name__)
    if name == "Robot":
        return importlib.import_module(".model", __name__).Robot
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def available_solvers() -> list:
    """The registered IK backends; see :func:`robokin.ik.available_solvers`."""
    from .ik import available_solvers as _available

    return _available()
