"""Measuring a denial-of-service case: run a snippet in a fresh wrapper process and report its
wall time and peak memory, the wrapper's own (the "main process" that must survive) apart from
its children's (the limited workers).

``resource.getrusage(RUSAGE_CHILDREN)`` inside the wrapper covers the workers it waited for;
``RUSAGE_SELF`` is the wrapper alone. The wrapper itself is killed after ``timeout_s``, so a hang
fails the test instead of stalling the suite.

The time a case costs is the smaller of its wall time and its CPU time (the wrapper's and its
children's): a CI machine shared with other jobs stretches the wall time, threads that run at once
stretch the CPU time, and neither is work the input made robokin do. A hang that spends no CPU is
caught by the timeout.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from dataclasses import dataclass

_WRAPPER = """
import json, resource, sys, time
start = time.perf_counter()
outcome = {{"error": None, "result": None}}
try:
{body}
except BaseException as exc:
    outcome["error"] = f"{{type(exc).__name__}}: {{getattr(exc, 'reason', None) or exc}}"
outcome["wall_s"] = time.perf_counter() - start
_me, _kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
outcome["cpu_s"] = _me.ru_utime + _me.ru_stime + _kids.ru_utime + _kids.ru_stime
outcome["self_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
outcome["children_mb"] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
sys.__stdout__.write("\\n@@MEASURED@@" + json.dumps(outcome, default=str) + "\\n")
"""


@dataclass(frozen=True)
class Measured:
    """What :func:`run_measured` saw.

    Attributes:
        seconds: the snippet's cost [s]: the smaller of its wall time and its CPU time.
        self_mb: peak resident memory of the wrapper (the caller's process) [MiB].
        children_mb: peak resident memory of the largest child it waited for [MiB].
        error: ``"Type: reason"`` of the exception the snippet raised, or None.
        result: what the snippet stored in ``outcome["result"]``.
    """

    seconds: float
    self_mb: float
    children_mb: float
    error: str | None
    result: object


def run_measured(body: str, *, timeout_s: float = 120.0, env: dict | None = None,
                 cwd: str | None = None) -> Measured:
    """Run ``body`` (statements; may set ``outcome["result"]``) in a new Python process."""
    code = _WRAPPER.format(body=textwrap.indent(textwrap.dedent(body).strip(), "    "))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout_s, env={**os.environ, **(env or {})}, cwd=cwd)
    marker = proc.stdout.rfind("@@MEASURED@@")
    assert marker >= 0, f"the wrapper died (rc {proc.returncode}): {proc.stderr[-2000:]}"
    data = json.loads(proc.stdout[marker + len("@@MEASURED@@"):])
    return Measured(min(data["wall_s"], data["cpu_s"]), data["self_mb"], data["children_mb"], data["error"],
                    data["result"])


def baseline_mb() -> float:
    """The peak memory of a wrapper that only imports robokin's I/O (for comparison)."""
    return run_measured("import robokin.io, robokin.checks").self_mb
