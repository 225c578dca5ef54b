"""Expanding a xacro file as untrusted code: in a subprocess with limits, through a whitelist.

A xacro file is a program: its ``${...}`` expressions are Python, and xacro's own guard against
``__import__`` is known to be bypassable. :func:`expand_xacro` therefore runs the real ``xacro``
package in a child process (:mod:`._xacro_worker`, started by :mod:`._worker`) that

- starts isolated (``python -I -S``) with an empty environment, in a fresh empty working folder,
  with no inherited file descriptors but its pipes and, on Linux, ``PR_SET_NO_NEW_PRIVS``;
  ``$(env)`` and ``$(optenv)`` see only the variables passed in ``env``, xacro arguments travel in
  the JSON request;
- is limited in wall-clock time (``timeout_s``), CPU time, address space (``memory_mb``), file
  size (0: it cannot write) and processes; its stdout and stderr are read incrementally and capped
  (:data:`ANSWER_CAP`, :data:`MESSAGES_CAP`): a flood kills it with a clear error;
- checks every expression against a whitelist on Python's AST and at run time
  (:mod:`._xacro_guard`), refuses ``$(eval ...)`` unless ``allow_eval``, keeps ``xacro:include``
  and ``load_yaml`` inside the file's folder and the package roots, and refuses through an audit
  hook every import, subprocess, socket, file write and unchecked code execution.

``$(find PKG)`` is answered here, in the parent, with :mod:`robokin.io.packages` (no ROS needed):
the worker never reads a ``package.xml`` outside the roots.

Every failure becomes one :class:`robokin.errors.ParseError` with the path and a one-line reason;
one that lies in an included file carries ``origin = (file, line, column)`` (line and column
None when unknown) and ``includes``, the files read before it. The caller re-parses the returned
text with the hardened URDF parser; :func:`expand_xacro_document` also gives, for every element
of the expansion, the file, line and column it was expanded from.
"""

from __future__ import annotations

import os
import stat
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from ..errors import ParseError
from . import packages as _packages

__all__ = ["expand_xacro", "expand_xacro_document", "XacroExpansion", "ANSWER_CAP", "MESSAGES_CAP"]

_WORKER = Path(__file__).with_name("_xacro_worker.py")
#: The most the worker may answer [bytes]: the expanded document (robokin reads at most 32 MiB)
#: as JSON.
ANSWER_CAP = 80 << 20
#: The most the worker may write on stderr (xacro's messages and warnings) [bytes].
MESSAGES_CAP = 1 << 20


@dataclass(frozen=True)
class XacroExpansion:
    """A xacro file's expansion and where its elements came from.

    Attributes:
        text: the expanded document, as xacro's own command line prints it.
        origins: per element of ``text`` in document order, ``(file, line, column)`` of the start
            tag it was expanded from (absolute path, 1-based), or None where unknown.
        includes: the absolute paths of the files ``xacro:include`` read.
    """

    text: str
    origins: tuple[tuple[str, int, int] | None, ...] = ()
    includes: tuple[str, ...] = ()


def expand_xacro(path: str | Path, args: Mapping[str, str] | None = None,
                 package_paths: Sequence[str | Path] = (), allow_eval: bool = False,
                 timeout_s: float = 10.0, memory_mb: int = 1024,
                 env: Mapping[str, str] | None = None) -> str:
    """Expand the xacro file ``path`` in a sandboxed subprocess and return the URDF XML text;
    the arguments and errors are :func:`expand_xacro_document`'s."""
    return expand_xacro_document(path, args, package_paths, allow_eval, timeout_s, memory_mb, env).text


def expand_xacro_document(path: str | Path, args: Mapping[str, str] | None = None,
                          package_paths: Sequence[str | Path] = (), allow_eval: bool = False,
                          timeout_s: float = 10.0, memory_mb: int = 1024,
                          env: Mapping[str, str] | None = None) -> XacroExpansion:
    """Expand the xacro file ``path`` in a sandboxed subprocess: the URDF XML text, and where
    each of its elements came from.

    Args:
        path: the ``.xacro`` / ``.urdf.xacro`` file.
        args: xacro arguments (``--arg name:=value``), seen by ``$(arg name)``; they override
            ``<xacro:arg>`` defaults.
        package_paths: ``--package-path`` roots for ``$(find PKG)``; they are also folders that
            includes and ``load_yaml`` may read.
        allow_eval: allow ``$(eval ...)`` (still restricted to the expression whitelist). The
            sandbox is a defence, not a promise: use it for files you trust.
        timeout_s: wall-clock limit of the expansion [s].
        memory_mb: address-space limit of the child process [MiB].
        env: the only environment variables ``$(env)`` / ``$(optenv)`` can see (default none).

    Returns:
        The :class:`XacroExpansion`.

    Raises:
        ParseError: the file is unreadable, xacro fails, an expression is forbidden, a read
            leaves the allowed folders, or a limit is exceeded; ``reason`` is one line.
    """
    from ._worker import Limits, Worker, WorkerFailure

    if not timeout_s > 0 or memory_mb <= 0:
        raise ValueError(f"timeout_s and memory_mb must be positive, not {timeout_s}, {memory_mb}")
    file = Path(path).absolute()
    _check_input(file, str(path))
    request = _request(file, args or {}, package_paths, allow_eval, env or {})
    finder = _Finder(file, package_paths)
    limits = Limits(cpu_s=timeout_s + 1, memory_mb=memory_mb, stdout_cap=ANSWER_CAP,
                    stderr_cap=MESSAGES_CAP)
    deadline = time.monotonic() + timeout_s
    try:
        with Worker.start(str(_WORKER), limits) as worker:
            worker.send(request)
            while True:
                message = worker.receive(deadline)
                if isinstance(message, dict) and message.get("type") == "find":
                    worker.send(finder(message.get("name")))
                    continue
                break
    except WorkerFailure as exc:
        raise ParseError(_failure_reason(exc, timeout_s, memory_mb), str(path)) from None
    return _answer(message, str(path), memory_mb)


def _check_input(file: Path, shown: str) -> None:
    """The file must exist and be a regular file (a FIFO or a device would block or never end)."""
    try:
        mode = os.stat(file).st_mode
    except FileNotFoundError:
        raise ParseError("no such xacro file", shown) from None
    except OSError as exc:
        raise ParseError(f"cannot read: {exc.strerror or exc}", shown) from None
    if not stat.S_ISREG(mode):
        raise ParseError("not a file" if stat.S_ISDIR(mode) else "not a regular file", shown)


class _Finder:
    """Answers the worker's ``$(find NAME)``: the folder, and whether the worker may read it."""

    def __init__(self, file: Path, package_paths: Sequence[str | Path]) -> None:
        self._start = str(file.parent)
        self._roots = [os.path.abspath(os.fspath(p)) for p in package_paths]
        self._ros = [os.path.abspath(p) for p in _packages.ros_package_path()]

    def __call__(self, name: object) -> dict:
        if not isinstance(name, str):
            return {"folder": None, "readable": False}
        folder = _packages.find_package(name, self._start, self._roots, ros_paths=self._ros)
        if folder is None:
            return {"folder": None, "readable": False}
        real = os.path.realpath(folder)
        readable = _packages.package_xml_name(folder) is not None or any(
            real == os.path.realpath(p) for p in self._roots)
        return {"folder": str(folder), "readable": readable}


def _request(file: Path, args: Mapping[str, str], package_paths: Sequence[str | Path],
             allow_eval: bool, env: Mapping[str, str]) -> dict:
    roots = [os.path.abspath(os.fspath(p)) for p in package_paths]
    ros = [os.path.abspath(p) for p in _packages.ros_package_path()]
    read_roots = [str(file.parent), *roots, *ros]
    own = _enclosing_package(file.parent)
    if own is not None:
        read_roots.append(own)
    return {
        "path": str(file),
        "args": {str(k): str(v) for k, v in args.items()},
        "env": {str(k): str(v) for k, v in env.items()},
        "read_roots": read_roots,
        "allow_eval": bool(allow_eval),
        "sys_path": _worker_sys_path(),
    }


def _enclosing_package(folder: Path) -> str | None:
    """The nearest folder at or above ``folder`` that holds a package.xml (the file's package)."""
    for candidate in (folder, *folder.parents):
        if _packages.package_xml_name(candidate) is not None:
            return str(candidate)
    return None


def _worker_sys_path() -> list[str]:
    """The folders the worker needs on sys.path: where xacro, yaml and lxml are installed."""
    import importlib.util

    entries: list[str] = []
    for name in ("xacro", "yaml", "lxml"):
        spec = importlib.util.find_spec(name)
        if spec is None or not spec.origin:
            raise ParseError(f"cannot expand xacro: the {name!r} package is not installed"
                             " (pip install xacro)")
        parent = str(Path(spec.origin).parent.parent)
        if parent not in entries:
            entries.append(parent)
    return entries


def _answer(answer: object, path: str, memory_mb: int) -> XacroExpansion:
    """The expansion of a successful answer, or the ParseError the failed one means."""
    if not isinstance(answer, dict) or answer.get("type") != "answer":
        raise ParseError("the xacro worker answered something unexpected", path)
    if answer.get("ok") is True and isinstance(answer.get("text"), str):
        return XacroExpansion(answer["text"], _origins(answer), _paths(answer.get("includes")))
    kind = answer.get("kind")
    message = str(answer.get("message") or "xacro failed")
    if kind == "memory":
        message = f"xacro expansion exceeded the memory limit ({memory_mb} MiB)"
    elif kind not in ("forbidden", "sandbox", "include"):
        message = f"xacro: {message}"
    file = answer.get("file")
    line = answer.get("line") if isinstance(answer.get("line"), int) else None
    column = answer.get("column") if isinstance(answer.get("column"), int) else None
    origin = None
    if isinstance(file, str) and os.path.abspath(file) != os.path.abspath(path):
        message += f" (in {file}" + (f", line {line})" if line is not None else ")")
        origin = (os.path.abspath(file), line, column)
        line = column = None  # the position is in the included file, not in ``path``
    error = ParseError(message, path, line, column)
    error.origin = origin  # type: ignore[attr-defined]
    error.includes = _paths(answer.get("includes"))  # type: ignore[attr-defined]
    raise error


def _paths(value: object) -> tuple[str, ...]:
    if not isinstance(value, list):
        return ()
    return tuple(os.path.abspath(v) for v in value if isinstance(v, str))


def _origins(answer: dict) -> tuple[tuple[str, int, int] | None, ...]:
    """The answer's ``origins`` with file indices replaced by paths; malformed entries None."""
    files, raw = answer.get("files"), answer.get("origins")
    if not isinstance(files, list) or not isinstance(raw, list):
        return ()
    out: list[tuple[str, int, int] | None] = []
    for item in raw:
        ok = (isinstance(item, list) and len(item) == 3 and all(isinstance(v, int) for v in item)
              and 0 <= item[0] < len(files) and isinstance(files[item[0]], str))
        out.append((files[item[0]], item[1], item[2]) if ok else None)
    return tuple(out)


def _failure_reason(exc: object, timeout_s: float, memory_mb: int) -> str:
    """One line for a worker that gave no answer."""
    kind = getattr(exc, "kind", None)
    if kind == "stderr-cap":
        return (f"xacro wrote more than {MESSAGES_CAP >> 20} MiB of messages (xacro.message,"
                " warnings); the expansion was stopped")
    if kind == "stdout-cap":
        return f"the expanded document is larger than {ANSWER_CAP >> 20} MiB; the expansion was stopped"
    if kind == "start":
        return f"cannot start the xacro worker: {exc}"
    if getattr(exc, "out_of_time", False):
        return f"xacro expansion exceeded {timeout_s:g} s"
    if getattr(exc, "out_of_memory", False):
        return f"xacro expansion exceeded the memory limit ({memory_mb} MiB)"
    rc = getattr(exc, "returncode", None)
    if isinstance(rc, int) and rc < 0:
        return f"the xacro worker was killed by signal {-rc}"
    return f"the xacro worker failed (exit code {rc})"
