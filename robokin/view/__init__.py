"""``robokin view``: the robot in a browser (viser), with joint sliders, an IK drag handle, the
findings of ``robokin check`` on the links, inertia boxes, workspace voxels and a ghost of a second
description. Needs the ``view`` extra: ``pip install "robokin[view]"``.

>>> from robokin.view import Viewer, ViewOptions
>>> viewer = Viewer("robots/panda.urdf", robokin.load, ViewOptions(check=True))
>>> url = viewer.start(port=8080)          # serves until viewer.stop()
"""

from __future__ import annotations

from typing import Any

__all__ = ["Viewer", "ViewOptions", "require_viewer"]


def require_viewer() -> None:
    """Raise MissingDependencyError (its message the pip line) unless viser can be imported."""
    from ..errors import MissingDependencyError

    try:
        import viser  # noqa: F401
    except ImportError:
        raise MissingDependencyError("viser", "view", "robokin view") from None


def __getattr__(name: str) -> Any:
    if name in ("Viewer", "ViewOptions"):
        from . import viewer

        return getattr(viewer, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
