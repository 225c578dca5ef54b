"""The audit hook and the path checks of the xacro worker (:mod:`._xacro_worker`).

:func:`install_audit_hook` is called once, after the worker's imports and patches, and stays on
for the life of the process: there is no flag to turn it off, and its state (the roots, the
approved code objects) lives in closures that evaluated code has no way to name. It refuses new
imports, process creation, sockets, ctypes, file writes and deletions, reads and listings outside
the roots or of anything but regular files and folders, and execution of any code object that the
expression guard did not compile.

Paths are compared after ``os.fsdecode`` and ``os.path.realpath`` (:func:`real_path`), never
lexically, so a bytes path, a symlink out, or ``..`` after a symlink lands where the OS would.

Standalone (imports nothing from robokin): the worker loads it by file path.
"""

from __future__ import annotations

import os
import stat
import sys

__all__ = ["SandboxViolation", "real_path", "is_inside", "is_special", "shown", "install_audit_hook",
           "BLOCKED_EVENTS"]

BLOCKED_EVENTS = (
    "os.system", "os.exec", "os.spawn", "os.posix_spawn", "os.fork", "os.forkpty", "os.kill",
    "os.killpg", "subprocess.Popen", "socket.", "ctypes.", "os.remove", "os.rename", "os.rmdir",
    "os.mkdir", "os.symlink", "os.link", "os.chmod", "os.chown", "os.truncate", "os.utime",
    "os.chdir", "os.chroot", "os.putenv", "os.unsetenv", "shutil.", "sys.setprofile",
    "sys.settrace", "sys._getframe", "sys._current_frames", "sys._current_exceptions",
    "code.__new__", "function.__new__", "object.__setattr__", "object.__delattr__",
    "sys.addaudithook", "pty.", "webbrowser.", "urllib.", "http.", "ftplib.", "smtplib.",
    "telnetlib.", "marshal.", "pickle.", "builtins.input", "builtins.breakpoint", "gc.",
    "os.add_dll_directory", "os.startfile", "winreg.", "msvcrt.", "resource.setrlimit",
    "fcntl.", "mmap.", "os.setxattr", "os.removexattr", "os.chflags", "os.lchflags", "syslog.",
    "sqlite3.", "_posixsubprocess.",
)


class SandboxViolation(Exception):
    """A read outside the allowed folders, or of something that is not a regular file."""


def real_path(path: object, what: str) -> str:
    """``path`` (str, bytes or os.PathLike) made absolute and resolved: ``os.fsdecode``, then
    ``os.path.realpath``, which resolves each symlink before the ``..`` that follows it (a
    lexical ``abspath`` or ``normpath`` first would not: ``link/../x`` is not ``x``).

    Raises:
        SandboxViolation: anything else (a bytearray, a number), or a NUL byte.
    """
    try:
        text = os.fsdecode(path)  # type: ignore[arg-type]
    except TypeError:
        raise SandboxViolation(f"{what}: a file name must be text, not {type(path).__name__}") \
            from None
    if "\0" in text:
        raise SandboxViolation(f"{what}: a file name with a NUL byte")
    return os.path.realpath(text)


def is_inside(real: str, roots: list[str]) -> bool:
    """Whether the resolved path ``real`` is one of ``roots`` or below one (roots resolved)."""
    return any(real == r or real.startswith(r.rstrip(os.sep) + os.sep) for r in roots)


def is_special(real: str) -> bool:
    """An existing path that is neither a regular file nor a folder (FIFO, device, socket)."""
    try:
        mode = os.stat(real).st_mode
    except OSError:
        return False  # missing: opening it fails by itself
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def shown(value: object) -> str:
    try:
        return os.fsdecode(value)  # type: ignore[arg-type]
    except TypeError:
        return repr(value)


def install_audit_hook(roots: list[str], approved: set[int]) -> None:
    """Install the hook for the rest of the process's life (there is no way to turn it off)."""

    def check_path(path: object, what: str) -> None:
        if isinstance(path, int):
            return  # an open descriptor: it was checked when it was opened
        try:
            real = real_path(bytes(path) if isinstance(path, (bytearray, memoryview)) else path,
                             what)
        except SandboxViolation as exc:
            raise RuntimeError(f"sandbox: {exc}") from None
        if not is_inside(real, roots):
            raise RuntimeError(f"sandbox: {what} {shown(path)!r} refused")
        if is_special(real):
            raise RuntimeError(f"sandbox: {what} {shown(path)!r} refused: not a regular file")

    def audit(event: str, args: tuple) -> None:
        if event == "exec":
            if id(args[0]) not in approved:
                raise RuntimeError("sandbox: execution of unchecked code refused")
        elif event == "import":
            if args[0] not in sys.modules:
                raise RuntimeError(f"sandbox: import of {args[0]!r} refused")
        elif event == "open":
            path, mode, flags = (list(args) + [None, None])[:3]
            writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
                isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT
                                                    | os.O_TRUNC | os.O_APPEND))
            if writing:
                raise RuntimeError(f"sandbox: writing {shown(path)!r} refused")
            check_path(path, "reading")
        elif event in ("os.listdir", "os.scandir"):
            check_path("." if not args or args[0] is None else args[0], "listing")
        elif event.startswith(BLOCKED_EVENTS):
            raise RuntimeError(f"sandbox: {event} refused")

    sys.addaudithook(audit)
