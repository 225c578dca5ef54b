"""Atomic file writes: the target is either the old file or the complete new one, never half.

The text goes to a temporary file in the target's directory (same file system), is flushed and
fsynced, and then ``os.replace``\\ s the target in one step. On any failure the temporary file is
removed and the target is untouched. A write that would overwrite one of the command's inputs
(``protect``) is refused before anything is written.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterable

from ..errors import RobokinError

__all__ = ["atomic_write_text", "atomic_write_bytes"]


def atomic_write_text(path: str | os.PathLike[str], text: str, *,
                      protect: Iterable[str | os.PathLike[str]] = (), encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically.

    Args:
        path: the target file. A symbolic link is followed (the file it points to is replaced).
        text: the content.
        protect: files that must not be overwritten (the inputs); compared with os.path.samefile.
        encoding: the text encoding.

    Raises:
        RobokinError: ``path`` is one of ``protect``, its folder does not exist, or writing failed
            (then ``path`` is untouched).
    """
    atomic_write_bytes(path, text.encode(encoding), protect=protect)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes, *,
                       protect: Iterable[str | os.PathLike[str]] = ()) -> None:
    """Write ``data`` to ``path`` atomically (a picture, an ``.npz``); see :func:`atomic_write_text`."""
    target = os.path.realpath(os.fspath(path))
    shown = os.fspath(path)
    _refuse_inputs(target, shown, protect)
    folder = os.path.dirname(target)
    if not os.path.isdir(folder):
        raise RobokinError(f"cannot write {shown}: no such directory {folder}")
    try:
        mode = stat.S_IMODE(os.stat(target).st_mode)
    except FileNotFoundError:
        mode = 0o666 & ~_umask()
    except OSError as exc:
        raise RobokinError(f"cannot write {shown}: {exc.strerror}") from None
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(target)}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise RobokinError(f"cannot write {shown}: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise RobokinError(f"cannot write {shown}: {exc.strerror or exc}") from None
        raise
    _fsync_dir(folder)


def _refuse_inputs(target: str, shown: str, protect: Iterable[str | os.PathLike[str]]) -> None:
    if not os.path.exists(target):
        return
    for p in protect:
        try:
            same = os.path.samefile(target, p)
        except OSError:
            continue
        if same:
            raise RobokinError(f"refusing to overwrite {shown}: it is an input ({os.fspath(p)}); "
                               "choose another output file")


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(folder: str) -> None:
    """Make the rename durable where the platform allows it."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
