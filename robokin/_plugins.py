"""Entry points of installed distributions, and never of one that lies in the current folder.

robokin's plugins (``robokin.checks`` rules, ``robokin.ik_solvers`` backends) are code, found
through ``importlib.metadata``, which reads every ``*.dist-info`` folder on ``sys.path``. Run as
``python -m robokin`` (or from any script in the folder), the current folder is on ``sys.path``,
so a repository under check could ship a fake ``evil-1.0.dist-info`` whose entry point names a
module of its own, and robokin would import it. :func:`trusted_entry_points` leaves out every
distribution found in the current folder or below it, with a note saying so; ``python -m
robokin`` also drops the current folder from ``sys.path`` before importing anything else
(robokin/__main__.py).
"""

from __future__ import annotations

import os
from typing import Any

__all__ = ["trusted_entry_points", "distribution_folder", "drop_working_folder_from_path"]


def distribution_folder(ep: Any) -> str | None:
    """The real folder the entry point's distribution metadata lies in, or None when unknown."""
    dist = getattr(ep, "dist", None)
    locate = getattr(dist, "locate_file", None)
    if locate is None:
        return None
    try:
        return os.path.realpath(os.fspath(locate("")))
    except (OSError, TypeError, ValueError):
        return None


def _inside(path: str, folder: str) -> bool:
    return path == folder or path.startswith(folder.rstrip(os.sep) + os.sep)


def trusted_entry_points(group: str) -> tuple[list[Any], list[tuple[Any, str]]]:
    """The entry points of ``group``, and those left out with why (``(entry point, reason)``).

    Left out: a distribution whose metadata lies in the current working folder or below it.

    Raises:
        Exception: whatever ``importlib.metadata.entry_points`` raises on broken metadata.
    """
    from importlib import metadata

    eps = list(metadata.entry_points(group=group))
    try:
        cwd = os.path.realpath(os.getcwd())
    except OSError:  # the working folder was removed: nothing can lie in it
        return eps, []
    kept: list[Any] = []
    skipped: list[tuple[Any, str]] = []
    for ep in eps:
        where = distribution_folder(ep)
        if where is not None and _inside(where, cwd):
            skipped.append((ep, f"not loaded: its distribution lies in the current folder ({where}); "
                                "plugins load only from installed distributions"))
        else:
            kept.append(ep)
    return kept, skipped


def drop_working_folder_from_path(path: list[str]) -> None:
    """Remove the current folder ("", ".", or its absolute path) from ``path`` (``sys.path``), as
    ``python -P`` would have: what robokin imports must not come from the folder it checks."""
    try:
        cwd = os.path.realpath(os.getcwd())
    except OSError:
        cwd = None
    path[:] = [p for p in path if p not in ("", ".") and (cwd is None or os.path.realpath(p) != cwd)]
