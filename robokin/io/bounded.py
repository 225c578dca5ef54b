"""Reading a user's file with bounds: a regular file only, never more than a cap of bytes.

Every reader of a file a user names (goal files, DH tables, batch inputs, configuration) goes
through :func:`read_bounded`, as URDF files do through the XML reader: a FIFO would block for
ever, ``/dev/zero`` would never end, and a file over the cap is refused before it is read. The
file is opened without blocking and checked on the open descriptor, so a path swapped for a FIFO
between the check and the read is refused too.
"""

from __future__ import annotations

import os
import stat

from ..errors import ParseError

__all__ = ["read_bounded", "read_bounded_text", "size_text"]


def size_text(n: int) -> str:
    """A byte count for messages: ``1 MiB``, ``64 MiB``, ``512 KiB``, ``300 bytes``."""
    for unit, shift in (("GiB", 30), ("MiB", 20), ("KiB", 10)):
        if n >= 1 << shift and n % (1 << shift) == 0:
            return f"{n >> shift} {unit}"
    return f"{n:,} bytes"


def read_bounded(path: str | os.PathLike[str], max_bytes: int, *, what: str = "file") -> bytes:
    """The bytes of the regular file ``path``, at most ``max_bytes`` of them.

    Args:
        path: the file (symbolic links are followed).
        max_bytes: the cap; a larger file is refused without reading it.
        what: what the file is, for messages ("goal file", "DH table", ...).

    Raises:
        ParseError: no such file, a folder, a FIFO, a device or a socket (``kind = "io"``), or a
            file over the cap (``kind = "size"``); the message names the file.
    """
    from . import check_regular_file

    name = os.fspath(path)
    check_regular_file(name)  # the message for a missing file, a folder, a FIFO, a link loop
    try:
        fd = os.open(name, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise ParseError(f"cannot read the {what}: {exc.strerror or exc}", name, kind="io") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):  # swapped after the check
            raise ParseError(f"the {what} is not a regular file; robokin reads only regular files", name, kind="io")
        if st.st_size > max_bytes:
            raise ParseError(f"the {what} is {st.st_size:,} bytes, over the {size_text(max_bytes)} limit", name,
                             kind="size")
        chunks, total = [], 0
        while total <= max_bytes:
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
    except OSError as exc:
        raise ParseError(f"cannot read the {what}: {exc.strerror or exc}", name, kind="io") from None
    finally:
        os.close(fd)
    if total > max_bytes:  # it grew while being read
        raise ParseError(f"the {what} is over the {size_text(max_bytes)} limit", name, kind="size")
    return b"".join(chunks)


def read_bounded_text(path: str | os.PathLike[str], max_bytes: int, *, what: str = "file") -> str:
    """:func:`read_bounded` decoded as UTF-8 (a leading byte-order mark is dropped).

    Raises:
        ParseError: as read_bounded, or bytes that are not UTF-8 (with the line of the first one).
    """
    data = read_bounded(path, max_bytes, what=what)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise ParseError(f"the {what} is not UTF-8 text (byte {exc.start + 1})", os.fspath(path), line,
                         kind="encoding") from None
