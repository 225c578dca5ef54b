"""Expanding a xacro file as untrusted code: in a subprocess with limits, through a whitelist.

A xacro file is a program: its ``${...}`` expressions are Python, and xacro's own guard against
``__import__`` is known to be bypassable. :func:`expand_xacro` therefore runs the real ``xacro``
package in a child process (:mod:`._xacro_worker`) that

- starts isolated (``python -I -S``) with an empty environment; ``$(env)`` and ``$(optenv)`` see
  only the variables passed in ``env``, xacro arguments travel in the JSON request;
- is limited in wall-clock time (``timeout_s``), CPU time, address space (``memory_mb``), file
  size (0: it cannot write) and processes;
- checks every expression against a whitelist on Python's AST before xacro evaluates it
  (:mod:`._xacro_guard`), refuses ``$(eval ...)`` unless ``allow_eval``, keeps ``xacro:include``
  and ``load_yaml`` inside the file's folder and the package roots, resolves ``$(find PKG)`` with
  :mod:`robokin.io.packages` (no ROS needed), and refuses through an audit hook every import,
  subprocess, socket, file write and unchecked code execution.

Every failure becomes one :class:`robokin.errors.ParseError` with the path and a one-line reason.
The caller re-parses the returned text with the hardened URDF parser.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path

from ..errors import ParseError
from . import packages as _packages

__all__ = ["expand_xacro"]

_WORKER = Path(__file__).with_name("_xacro_worker.py")


def expand_xacro(path: str | Path, args: Mapping[str, str] | None = None,
                 package_paths: Sequence[str | Path] = (), allow_eval: bool = False,
                 timeout_s: float = 10.0, memory_mb: int = 1024,
                 env: Mapping[str, str] | None = None) -> str:
    """Expand the xacro file ``path`` in a sandboxed subprocess and return the URDF XML text.

    Args:
        path: the ``.xacro`` / ``.urdf.xacro`` file.
        args: xacro arguments (``--arg name:=value``), seen by ``$(arg name)``; they override
            ``<xacro:arg>`` defaults.
        package_paths: ``--package-path`` roots for ``$(find PKG)``; they are also folders that
            includes and ``load_yaml`` may read.
        allow_eval: allow ``$(eval ...)`` (still restricted to the expression whitelist).
        timeout_s: wall-clock limit of the expansion [s].
        memory_mb: address-space limit of the child process [MiB].
        env: the only environment variables ``$(env)`` / ``$(optenv)`` can see (default none).

    Returns:
        The expanded document, as xacro's own command line prints it.

    Raises:
        ParseError: the file is unreadable, xacro fails, an expression is forbidden, a read
            leaves the allowed folders, or a limit is exceeded; ``reason`` is one line.
    """
    if not timeout_s > 0 or memory_mb <= 0:
        raise ValueError(f"timeout_s and memory_mb must be positive, not {timeout_s}, {memory_mb}")
    file = Path(path).absolute()
    if not file.is_file():
        raise ParseError("no such xacro file" if not file.exists() else "not a file", str(path))
    request = _request(file, args or {}, package_paths, allow_eval, env or {})
    try:
        proc = subprocess.run(
            [sys.executable, "-I", "-S", "-X", "utf8", str(_WORKER)],
            input=json.dumps(request).encode(), capture_output=True, timeout=timeout_s,
            env={}, cwd=str(file.parent), preexec_fn=_limits(timeout_s, memory_mb),
            close_fds=True, start_new_session=True)
    except subprocess.TimeoutExpired:
        raise ParseError(f"xacro expansion exceeded {timeout_s:g} s", str(path)) from None
    except OSError as exc:
        raise ParseError(f"cannot start the xacro worker: {exc.strerror or exc}", str(path)) \
            from None
    return _answer(proc, str(path), timeout_s, memory_mb)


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
        "package_paths": roots,
        "ros_paths": ros,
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


def _limits(timeout_s: float, memory_mb: int):  # type: ignore[no-untyped-def]
    """The preexec function that limits the child: CPU, address space, file size, processes."""
    cpu_s = max(1, math.ceil(timeout_s)) + 1
    memory = int(memory_mb) * 1024 * 1024

    def apply() -> None:
        import resource

        for limit, value in ((resource.RLIMIT_CPU, cpu_s), (resource.RLIMIT_AS, memory),
                             (resource.RLIMIT_FSIZE, 0), (resource.RLIMIT_CORE, 0),
                             (resource.RLIMIT_NPROC, 0)):
            try:
                resource.setrlimit(limit, (value, value))
            except (ValueError, OSError):
                pass

    return apply


def _answer(proc: subprocess.CompletedProcess, path: str, timeout_s: float,
            memory_mb: int) -> str:
    """The text of a successful answer, or the ParseError the failed one means."""
    try:
        answer = json.loads(proc.stdout.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        answer = None
    if not isinstance(answer, dict):
        raise ParseError(_crash_reason(proc, timeout_s, memory_mb), path)
    if answer.get("ok") is True and isinstance(answer.get("text"), str):
        return answer["text"]
    kind = answer.get("kind")
    message = str(answer.get("message") or "xacro failed")
    if kind == "memory":
        message = f"xacro expansion exceeded the memory limit ({memory_mb} MiB)"
    elif kind not in ("forbidden", "sandbox"):
        message = f"xacro: {message}"
    file = answer.get("file")
    line = answer.get("line") if isinstance(answer.get("line"), int) else None
    column = answer.get("column") if isinstance(answer.get("column"), int) else None
    if isinstance(file, str) and os.path.abspath(file) != os.path.abspath(path):
        message += f" (in {file})"
        line = column = None  # the position is in the included file, not in ``path``
    raise ParseError(message, path, line, column)


def _crash_reason(proc: subprocess.CompletedProcess, timeout_s: float, memory_mb: int) -> str:
    rc = proc.returncode
    if rc in (-signal.SIGXCPU, -signal.SIGKILL):
        return f"xacro expansion exceeded {timeout_s:g} s"
    if b"MemoryError" in proc.stderr:
        return f"xacro expansion exceeded the memory limit ({memory_mb} MiB)"
    if rc is not None and rc < 0:
        return f"the xacro worker was killed by signal {-rc}"
    return f"the xacro worker failed (exit code {rc})"
