"""Which files ``robokin check`` reads: files as given, folders searched, ``exclude`` applied.

A folder is searched (sorted) for ``*.urdf``, ``*.xacro`` and ``*.dh.*``; what its configuration
excludes is skipped (by default hidden files and folders and build trees, see
:data:`robokin.checks.config.DEFAULT_EXCLUDE`). A file named on the command line is checked even
when excluded, unless ``force-exclude`` (as ruff does, so that a pre-commit hook honours the
configuration). A path with nothing to check is a usage error: a mistyped CI path must not pass.
"""

from __future__ import annotations

import errno
import os
import re
from collections.abc import Callable, Iterable

from ..errors import ConfigError
from .config import CheckConfig

__all__ = ["discover", "kind_of", "is_description"]

_DH_RE = re.compile(r"\.dh\.[^./\\]+$", re.I)
_DEFAULTS = CheckConfig()


def kind_of(path: str | os.PathLike[str]) -> str:
    """``"xacro"`` for ``*.xacro``, ``"dh"`` for ``*.dh.*``, else ``"urdf"``."""
    name = os.path.basename(os.fspath(path)).lower()
    if name.endswith(".xacro"):
        return "xacro"
    return "dh" if _DH_RE.search(name) else "urdf"


def is_description(name: str) -> bool:
    """True for a file name robokin checks in a folder: ``*.urdf``, ``*.xacro``, ``*.dh.*``."""
    low = name.lower()
    return low.endswith((".urdf", ".xacro")) or bool(_DH_RE.search(low))


def discover(paths: Iterable[str | os.PathLike[str]], *,
             config_for: Callable[[str], CheckConfig] | None = None,
             force_exclude: bool | None = None, outside: list[str] | None = None) -> list[str]:
    """The files to check, each once (compared after resolving symbolic links).

    Args:
        paths: files and folders.
        config_for: the configuration of a file or folder (its ``exclude`` and
            ``force-exclude``); None: the defaults.
        force_exclude: exclude named files too (None: as configured).
        outside: receives the files left out because they resolve outside their root.

    Symbolic links to folders are not followed, and a symbolic link loop found in a folder is
    skipped. A file that resolves outside its root (the folder searched, or the folder a file
    given by name is in), such as a repository's link ``creds.dh.csv -> ~/.git-credentials``, is
    not read: it goes to ``outside``. Anything else with a matching name is checked, so that a
    FIFO or a device named ``robot.urdf`` becomes a finding (the loader refuses it without
    opening it).

    Raises:
        ConfigError: a path that does not exist, a symbolic link loop given by name, or a
            folder with nothing to check.
    """
    config_for = config_for or (lambda _path: _DEFAULTS)
    out: list[str] = []
    seen: set[str] = set()

    def add(p: str, root: str) -> None:
        key = os.path.realpath(p)  # never raises on a loop, unlike Path.resolve
        if not _is_inside(key, root):
            if outside is not None:
                outside.append(p)
        elif key not in seen:
            seen.add(key)
            out.append(p)

    for raw in paths:
        p = os.fspath(raw)
        if os.path.isdir(p):
            found, skipped = _search(p, config_for)
            if not found:
                raise ConfigError(_nothing_message(p, skipped))
            root = os.path.realpath(p)
            for f in found:
                add(f, root)
        elif _is_link_loop(p):
            raise ConfigError(f"{p}: a symbolic link loop")
        elif os.path.exists(p):
            config = config_for(p)
            forced = force_exclude if force_exclude is not None else bool(config.force_exclude)
            if not (forced and config.excludes(p)):
                add(p, os.path.realpath(os.path.dirname(p) or os.curdir))
        else:
            raise ConfigError(f"{p}: no such file or folder")
    return out


def _search(top: str, config_for: Callable[[str], CheckConfig]) -> tuple[list[str], list[str]]:
    """(the description files below ``top``, sorted; the files and folders exclusion skipped)."""
    found: list[str] = []
    skipped: list[str] = []
    for folder, dirs, files in os.walk(top):
        kept = []
        for d in sorted(dirs):
            full = os.path.join(folder, d)
            if config_for(full).excludes(full):
                skipped.append(full + os.sep)
            else:
                kept.append(d)
        dirs[:] = kept
        for name in sorted(files):
            if not is_description(name):
                continue
            full = os.path.normpath(os.path.join(folder, name))
            if _is_link_loop(full):
                continue
            if config_for(full).excludes(full):
                skipped.append(full)
            else:
                found.append(full)
    return found, skipped


def _nothing_message(path: str, skipped: list[str]) -> str:
    message = f"{path}: nothing to check: no *.urdf, *.xacro or *.dh.* file in this folder"
    if skipped:
        shown = ", ".join(os.path.relpath(s, path) for s in skipped[:3])
        more = f" and {len(skipped) - 3} more" if len(skipped) > 3 else ""
        message += f" outside what the configuration excludes ({shown}{more}; see exclude, extend-exclude)"
    return message


def _is_inside(real: str, root: str) -> bool:
    return real == root or real.startswith(root.rstrip(os.sep) + os.sep)


def _is_link_loop(path: str) -> bool:
    try:
        os.stat(path)
    except OSError as exc:
        return exc.errno == errno.ELOOP
    return False
