"""Readers and writers: URDF (hardened lxml), xacro (sandboxed), DH tables; atomic writes.

:func:`load` picks the reader by the file's extension. lxml, the xacro sandbox and the DH reader
are imported only when a file needs them.
"""

from __future__ import annotations

import errno
import os
import stat
from collections.abc import Mapping, Sequence

from ..errors import ParseError
from ..model import Robot
from .atomic import atomic_write_text
from .problems import ParseProblem
from .urdf_reader import read_urdf, robot_from_urdf_string
from .urdf_writer import urdf_from_robot, write_urdf

__all__ = [
    "load", "read_urdf", "robot_from_urdf_string", "urdf_from_robot", "write_urdf",
    "atomic_write_text", "ParseProblem", "ACCEPTED_EXTENSIONS", "check_regular_file",
]

_URDF = (".urdf", ".xml")
_XACRO = (".urdf.xacro", ".xacro")
_DH = (".dh.yaml", ".dh.yml", ".dh.toml", ".dh.csv")
#: Every extension :func:`load` reads.
ACCEPTED_EXTENSIONS = _URDF + _XACRO + _DH


def load(path: str | os.PathLike[str], *, package_paths: Sequence[str | os.PathLike[str]] = (),
         xacro_args: Mapping[str, str] | None = None, problems: list[ParseProblem] | None = None,
         allow_eval: bool = False) -> Robot:
    """Read a robot description, choosing the reader by extension.

    Args:
        path: ``.urdf`` or ``.xml`` (URDF), ``.xacro`` or ``.urdf.xacro`` (expanded in a sandbox,
            then read as URDF), ``.dh.yaml``, ``.dh.yml``, ``.dh.toml`` or ``.dh.csv`` (DH table).
        package_paths: extra roots searched for ``package://`` and ``$(find PKG)``.
        xacro_args: ``name -> value`` for xacro's ``$(arg name)``. A xacro file's Robot has
            ``metadata["xacro_includes"]`` (the files it included) and
            ``metadata["source_positions"]`` (see :func:`robot_from_urdf_string`).
        problems: a list to record value-level problems in instead of raising (URDF and xacro).
        allow_eval: let xacro's ``$(eval ...)`` run (still sandboxed); off by default.

    Raises:
        ParseError: no such file, not a regular file (a folder, a FIFO, a device, a symbolic link
            loop), an unknown extension (the message lists the accepted ones), or a description
            that cannot be read.
    """
    name = os.fspath(path)
    lower = name.lower()
    check_regular_file(name)
    if lower.endswith(_XACRO):
        from .xacro_sandbox import expand_xacro_document

        expansion = expand_xacro_document(name, dict(xacro_args) if xacro_args is not None else None,
                                          [os.fspath(p) for p in package_paths], allow_eval=allow_eval)
        robot = robot_from_urdf_string(expansion.text, name, problems=problems, source_format="xacro",
                                       origins=expansion.origins)
        robot.metadata["xacro_includes"] = expansion.includes
        return robot
    if lower.endswith(_DH):
        from .dh import load_dh

        return load_dh(name)
    if lower.endswith(_URDF):
        return read_urdf(name, problems=problems)
    raise ParseError(f"unknown file type; robokin reads {', '.join(ACCEPTED_EXTENSIONS)}", name)


def check_regular_file(path: str) -> None:
    """Refuse anything but an existing regular file (symbolic links followed).

    A FIFO or a device (``robot.urdf -> /dev/zero``) would block a reader or never end; a folder
    or a link loop cannot be read at all.

    Raises:
        ParseError: with ``kind = "io"`` and the reason in a few words.
    """
    try:
        mode = os.stat(path).st_mode
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            reason = "a symbolic link loop"
        elif isinstance(exc, FileNotFoundError):
            reason = "a broken symbolic link" if os.path.islink(path) else "no such file"
        else:
            reason = f"cannot read: {exc.strerror or exc}"
        raise _io_error(reason, path) from None
    if stat.S_ISDIR(mode):
        raise _io_error("is a directory; give a description file", path)
    if not stat.S_ISREG(mode):
        kind = "a FIFO" if stat.S_ISFIFO(mode) else "a device" if stat.S_ISCHR(mode) or \
            stat.S_ISBLK(mode) else "a socket" if stat.S_ISSOCK(mode) else "special"
        raise _io_error(f"not a regular file ({kind}); robokin reads only regular files", path)


def _io_error(reason: str, path: str) -> ParseError:
    error = ParseError(reason, path)
    error.kind = "io"  # type: ignore[attr-defined]  # the file, not its content
    return error
