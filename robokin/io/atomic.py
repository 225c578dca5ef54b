"""Atomic file writes: the target is either the old file or the complete new one, never half.

The text goes to a temporary file in the target's directory (same file system), is flushed and
fsynced, and then ``os.replace``\\ s the target in one step. On any failure the temporary file is
removed and the target is untouched. A write that would overwrite one of the command's inputs
(``protect``) is refused before anything is written.

A repository can ship symbolic links: ``out/poses.csv -> ../../victim.txt``, or a folder ``out ->
~/.ssh``. So an output path that is a symbolic link, or that passes through one below the current
folder, is refused unless symbolic links are followed: ``follow_symlinks=True``, or
:func:`following_symlinks` (what the commands' ``--follow-symlinks`` sets).
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterable, Iterator
from contextvars import ContextVar

from ..errors import RobokinError

__all__ = ["atomic_write_text", "atomic_write_bytes", "following_symlinks", "symlink_in_path"]

_FOLLOW: ContextVar[bool] = ContextVar("robokin_follow_symlinks", default=False)


@contextlib.contextmanager
def following_symlinks(follow: bool = True) -> Iterator[None]:
    """Within the block, writes whose ``follow_symlinks`` is None follow symbolic links (True) or
    refuse them (False, the default outside any block)."""
    token = _FOLLOW.set(bool(follow))
    try:
        yield
    finally:
        _FOLLOW.reset(token)


def symlink_in_path(path: str | os.PathLike[str]) -> str | None:
    """The first symbolic link an output path passes through, or None.

    Checked, as the path is written (``..`` is not folded, since the system resolves it after
    the link): the file itself, and every folder of the path that lies below the current folder
    (a relative path's folders, or an absolute path's below the working directory). Folders
    above the current one (``/tmp`` as a link on macOS) are the user's own choice.
    """
    text = os.fspath(path)
    if os.path.islink(text):
        return text
    cwd = os.getcwd()
    if os.path.isabs(text):
        prefix = cwd.rstrip(os.sep) + os.sep
        if not text.startswith(prefix):
            return None
        rest = text[len(prefix):]
    else:
        rest = text
    current = cwd
    parts = [p for p in rest.split(os.sep) if p not in ("", ".")]
    for part in parts[:-1]:
        current = os.path.join(current, part)
        if part != ".." and os.path.islink(current):
            return current if os.path.isabs(text) else os.path.relpath(current, cwd)
    return None


def atomic_write_text(path: str | os.PathLike[str], text: str, *,
                      protect: Iterable[str | os.PathLike[str]] = (), encoding: str = "utf-8",
                      follow_symlinks: bool | None = None) -> None:
    """Write ``text`` to ``path`` atomically.

    Args:
        path: the target file.
        text: the content.
        protect: files that must not be overwritten (the inputs); compared with os.path.samefile.
        encoding: the text encoding.
        follow_symlinks: True writes through symbolic links (the file a link points to is
            replaced); False refuses a path that is one or passes through one
            (:func:`symlink_in_path`); None: as :func:`following_symlinks` says (default False).

    Raises:
        RobokinError: ``path`` is one of ``protect`` or a refused symbolic link, its folder does
            not exist, or writing failed (then ``path`` is untouched).
    """
    atomic_write_bytes(path, text.encode(encoding), protect=protect, follow_symlinks=follow_symlinks)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes, *,
                       protect: Iterable[str | os.PathLike[str]] = (),
                       follow_symlinks: bool | None = None) -> None:
    """Write ``data`` to ``path`` atomically (a picture, an ``.npz``); see :func:`atomic_write_text`."""
    shown = os.fspath(path)
    follow = _FOLLOW.get() if follow_symlinks is None else follow_symlinks
    if not follow and (link := symlink_in_path(shown)) is not None:
        what = "is a symbolic link" if link == shown else f"passes through the symbolic link {link}"
        raise RobokinError(f"refusing to write {shown}: it {what} (to {os.readlink(link)}); "
                           "pass --follow-symlinks to write through it")
    # not folded with abspath: "x/../y" is where the system puts it, not where the text suggests
    target = os.path.realpath(shown) if follow else shown
    _refuse_inputs(target, shown, protect)
    folder = os.path.dirname(target) or os.curdir
    if not os.path.isdir(folder):
        raise RobokinError(f"cannot write {shown}: no such directory {folder}")
    try:
        mode = stat.S_IMODE(os.stat(target, follow_symlinks=follow).st_mode)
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
