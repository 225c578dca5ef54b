"""The collision library (coal, Pinocchio's successor of FCL), imported on first use.

Collision checking is optional (``pip install "robokin[collision]"``); without coal every entry
point raises :class:`~robokin.errors.MissingDependencyError`, whose message is that pip line.
"""

from __future__ import annotations

from typing import Any

from ..errors import MissingDependencyError

__all__ = ["coal", "is_available"]


def coal(feature: str = "self-collision checking") -> Any:
    """The ``coal`` module; MissingDependencyError naming ``feature`` when it is not installed."""
    try:
        import coal as module
    except ImportError:
        raise MissingDependencyError("coal", "collision", feature) from None
    return module


def is_available() -> bool:
    """Whether coal imports."""
    try:
        import coal  # noqa: F401
    except ImportError:
        return False
    return True
