"""Readers and writers: URDF (hardened lxml), xacro (sandboxed), DH tables; atomic writes.

:func:`load` picks the reader by the file's extension. lxml, the xacro sandbox and the DH reader
are imported only when a file needs them.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence

from ..errors import ParseError
from ..model import Robot
from .atomic import atomic_write_text
from .problems import ParseProblem
from .urdf_reader import read_urdf, robot_from_urdf_string
from .urdf_writer import urdf_from_robot, write_urdf

__all__ = [
    "load", "read_urdf", "robot_from_urdf_string", "urdf_from_robot", "write_urdf",
    "atomic_write_text", "ParseProblem", "ACCEPTED_EXTENSIONS",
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
        xacro_args: ``name -> value`` for xacro's ``$(arg name)``.
        problems: a list to record value-level problems in instead of raising (URDF and xacro).
        allow_eval: let xacro's ``$(eval ...)`` run (still sandboxed); off by default.

    Raises:
        ParseError: no such file, an unknown extension (the message lists the accepted ones), or
            a description that cannot be read.
    """
    name = os.fspath(path)
    lower = name.lower()
    if not os.path.exists(name):
        raise ParseError("no such file", name)
    if os.path.isdir(name):
        raise ParseError("is a directory; give a description file", name)
    if lower.endswith(_XACRO):
        from .xacro_sandbox import expand_xacro

        text = expand_xacro(name, dict(xacro_args) if xacro_args is not None else None,
                            [os.fspath(p) for p in package_paths], allow_eval=allow_eval)
        return robot_from_urdf_string(text, name, problems=problems, source_format="xacro")
    if lower.endswith(_DH):
        from .dh import load_dh

        return load_dh(name)
    if lower.endswith(_URDF):
        return read_urdf(name, problems=problems)
    raise ParseError(f"unknown file type; robokin reads {', '.join(ACCEPTED_EXTENSIONS)}", name)
