"""A child process for untrusted work (xacro expansion, mesh loading): limited, isolated, and read
through capped pipes.

:meth:`Worker.start` runs ``python -I -S -X utf8 SCRIPT`` with

- a hard CPU limit, an address-space limit, no file writes (``RLIMIT_FSIZE`` 0), no core dumps
  and, where asked, no new processes;
- on Linux ``PR_SET_NO_NEW_PRIVS`` (no set-uid or file-capability gains through ``exec``);
- the environment given (nothing of the caller's), a fresh empty working folder, and no
  inherited file descriptors besides its three pipes (``close_fds``, ``pass_fds=()``);
- its own session, so that killing it kills whatever it started.

The two talk in JSON lines: :meth:`Worker.send` writes one to the child's stdin,
:meth:`Worker.receive` returns the next one from its stdout. Both output pipes are read
incrementally; more than ``stdout_cap`` bytes pending on stdout, more than ``stderr_cap`` bytes on
stderr, or the deadline passing kills the child and raises :class:`WorkerFailure`, so a flood or a
hang never costs the caller more than the caps.
"""

from __future__ import annotations

import functools
import json
import math
import os
import selectors
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = ["Limits", "Worker", "WorkerFailure"]

_CHUNK = 1 << 16
_STDERR_TAIL = 1 << 13


@dataclass(frozen=True)
class Limits:
    """Resource limits of a worker.

    Attributes:
        cpu_s: CPU time [s] (the kernel stops the process past it).
        memory_mb: address space [MiB].
        stdout_cap: bytes that may wait unread on stdout (one answer line at most this long).
        stderr_cap: bytes the worker may write on stderr in its life.
        no_processes: forbid new processes (RLIMIT_NPROC 0; threads count too on Linux).
    """

    cpu_s: float
    memory_mb: int
    stdout_cap: int = 1 << 20
    stderr_cap: int = 1 << 20
    no_processes: bool = True


class WorkerFailure(Exception):
    """The worker did not answer: ``kind`` is ``"timeout"``, ``"stdout-cap"``, ``"stderr-cap"``,
    ``"exited"`` (it ended without answering; ``returncode`` and ``stderr_tail`` say more),
    ``"protocol"`` (a line that is not JSON) or ``"start"`` (it could not be started)."""

    def __init__(self, kind: str, message: str, returncode: int | None = None,
                 stderr_tail: bytes = b"") -> None:
        super().__init__(message)
        self.kind = kind
        self.returncode = returncode
        self.stderr_tail = stderr_tail

    @property
    def out_of_memory(self) -> bool:
        """Whether the worker's last words were a MemoryError."""
        return b"MemoryError" in self.stderr_tail or b"failed to map segment" in self.stderr_tail

    @property
    def out_of_time(self) -> bool:
        """Killed by the CPU limit (SIGXCPU, then SIGKILL at the hard limit) or our deadline."""
        return self.kind == "timeout" or self.returncode in (-signal.SIGXCPU, -signal.SIGKILL)


class Worker:
    """A running worker; use :meth:`start`, then :meth:`send` / :meth:`receive`, then
    :meth:`close` (or use it as a context manager)."""

    def __init__(self, proc: subprocess.Popen, cwd: str, limits: Limits) -> None:
        self._proc = proc
        self._cwd = cwd
        self._limits = limits
        self._pending = bytearray()
        self._stderr_total = 0
        self._stderr_tail = b""
        self._selector = selectors.DefaultSelector()
        assert proc.stdout is not None and proc.stderr is not None
        self._out_fd = proc.stdout.fileno()
        self._err_fd = proc.stderr.fileno()
        self._selector.register(self._out_fd, selectors.EVENT_READ)
        self._selector.register(self._err_fd, selectors.EVENT_READ)
        self._open = {self._out_fd, self._err_fd}

    @classmethod
    def start(cls, script: str, limits: Limits, env: Mapping[str, str] | None = None,
              args: Sequence[str] = ()) -> Worker:
        """Start ``python -I -S -X utf8 script *args`` under ``limits``, in a new empty folder.

        Raises:
            WorkerFailure: ``kind="start"`` when the process cannot be started.
        """
        cwd = tempfile.mkdtemp(prefix="robokin-worker-")
        try:
            proc = subprocess.Popen(
                [sys.executable, "-I", "-S", "-X", "utf8", script, *args],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, bufsize=0,
                env=dict(env or {}), cwd=cwd, preexec_fn=_preexec(limits), close_fds=True,
                pass_fds=(), start_new_session=True)
        except (OSError, subprocess.SubprocessError) as exc:
            shutil.rmtree(cwd, ignore_errors=True)
            raise WorkerFailure("start", f"cannot start a worker process: "
                                         f"{getattr(exc, 'strerror', None) or exc}") from None
        return cls(proc, cwd, limits)

    # -- talking -----------------------------------------------------------------------------
    def send(self, message: Any) -> None:
        """Write ``message`` as one JSON line on the worker's stdin."""
        data = (json.dumps(message, ensure_ascii=False) + "\n").encode("utf-8")
        stdin = self._proc.stdin
        assert stdin is not None
        try:
            stdin.write(data)
            stdin.flush()
        except (BrokenPipeError, OSError, ValueError):
            raise self._ended() from None

    def receive(self, deadline: float) -> Any:
        """The next JSON line from the worker's stdout, waiting until ``deadline``
        (a :func:`time.monotonic` value) at most.

        Raises:
            WorkerFailure: timeout, a cap reached (the worker is killed), the worker ended, or a
                line that is not JSON.
        """
        while True:
            newline = self._pending.find(b"\n")
            if newline >= 0:
                line = bytes(self._pending[:newline])
                del self._pending[:newline + 1]
                try:
                    return json.loads(line.decode("utf-8"))
                except (UnicodeDecodeError, ValueError):
                    self.kill()
                    raise WorkerFailure("protocol", "the worker answered something that is not"
                                                    " JSON") from None
            if self._out_fd not in self._open:
                raise self._ended()
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                self.kill()
                raise WorkerFailure("timeout", "the worker ran out of time")
            for key, _ in self._selector.select(remaining):
                self._read(key.fd)

    def _read(self, fd: int) -> None:
        try:
            chunk = os.read(fd, _CHUNK)
        except OSError:
            chunk = b""
        if not chunk:
            self._selector.unregister(fd)
            self._open.discard(fd)
            return
        if fd == self._out_fd:
            self._pending += chunk
            if len(self._pending) > self._limits.stdout_cap:
                self.kill()
                raise WorkerFailure("stdout-cap", f"the worker's answer passed "
                                                  f"{_size(self._limits.stdout_cap)}")
        else:
            self._stderr_total += len(chunk)
            self._stderr_tail = (self._stderr_tail + chunk)[-_STDERR_TAIL:]
            if self._stderr_total > self._limits.stderr_cap:
                self.kill()
                raise WorkerFailure("stderr-cap", f"the worker wrote more than "
                                                  f"{_size(self._limits.stderr_cap)} of messages")

    def _ended(self) -> WorkerFailure:
        """The failure for a worker whose stdout closed: wait (briefly) for its exit status."""
        try:
            returncode = self._proc.wait(timeout=2.0)
        except subprocess.TimeoutExpired:
            self.kill()
            returncode = self._proc.returncode
        # what it said last, up to the cap
        deadline = time.monotonic() + 0.5
        while self._err_fd in self._open and time.monotonic() < deadline:
            try:
                for key, _ in self._selector.select(0.1):
                    if key.fd == self._err_fd:
                        self._read(key.fd)
            except WorkerFailure:
                break
        return WorkerFailure("exited", f"the worker ended (exit code {returncode})", returncode,
                             self._stderr_tail)

    # -- ending ------------------------------------------------------------------------------
    @property
    def alive(self) -> bool:
        return self._proc.poll() is None

    def kill(self) -> None:
        """Kill the worker and everything in its session."""
        if self._proc.poll() is None:
            try:
                os.killpg(self._proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
            try:
                self._proc.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                pass

    def close(self, grace_s: float = 2.0) -> None:
        """Close its stdin (a worker that loops on requests then ends), wait ``grace_s`` at most,
        kill it if it is still there, and remove its working folder."""
        for stream in (self._proc.stdin,):
            try:
                if stream is not None:
                    stream.close()
            except OSError:
                pass
        try:
            self._proc.wait(timeout=grace_s)
        except subprocess.TimeoutExpired:
            self.kill()
        for stream in (self._proc.stdout, self._proc.stderr):
            try:
                if stream is not None:
                    stream.close()
            except OSError:
                pass
        self._selector.close()
        shutil.rmtree(self._cwd, ignore_errors=True)

    def __enter__(self) -> Worker:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close(grace_s=0.5 if exc[0] is not None else 2.0)


def _size(n: int) -> str:
    return f"{n / (1 << 20):g} MiB" if n >= 1 << 20 else f"{n} bytes"


@functools.lru_cache(maxsize=1)
def _prctl() -> Any:
    """libc's prctl, loaded in the parent (never between fork and exec); None off Linux."""
    if not sys.platform.startswith("linux"):
        return None
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        prctl = libc.prctl
    except (OSError, AttributeError):
        return None
    prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong,
                      ctypes.c_ulong]
    prctl.restype = ctypes.c_int
    return prctl


_PR_SET_NO_NEW_PRIVS = 38


def _preexec(limits: Limits):  # type: ignore[no-untyped-def]
    """The function run in the child between fork and exec: limits and no_new_privs."""
    import resource

    cpu = max(1, math.ceil(limits.cpu_s))
    memory = int(limits.memory_mb) * 1024 * 1024
    settings = [(resource.RLIMIT_CPU, (cpu, cpu + 1)), (resource.RLIMIT_AS, (memory, memory)),
                (resource.RLIMIT_FSIZE, (0, 0)), (resource.RLIMIT_CORE, (0, 0))]
    if limits.no_processes:
        settings.append((resource.RLIMIT_NPROC, (0, 0)))
    prctl = _prctl()

    def apply() -> None:
        for limit, value in settings:
            try:
                resource.setrlimit(limit, value)
            except (ValueError, OSError):
                pass
        if prctl is not None and prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise OSError("prctl(PR_SET_NO_NEW_PRIVS) failed")

    return apply
