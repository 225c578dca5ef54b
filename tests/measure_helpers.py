"""Measuring a denial-of-service case: run a snippet in a fresh wrapper process and report its
wall time and peak memory, the wrapper's own (the "main process" that must survive) apart from
its children's (the limited workers).

``resource.getrusage(RUSAGE_CHILDREN)`` inside the wrapper covers the workers it waited for;
``RUSAGE_SELF`` is the wrapper alone. The wrapper itself is killed after ``timeout_s``, so a hang
fails the test instead of stalling the suite.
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
outcome["seconds"] = time.perf_counter() - start
outcome["self_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
outcome["children_mb"] = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
sys.__stdout__.write("\\n@@MEASURED@@" + json.dumps(outcome, default=str) + "\\n")
"""


@dataclass(frozen=True)
class Measured:
    """What :func:`run_measured` saw.

    Attributes:
        seconds: wall time of the snippet [s].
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
    return Measured(data["seconds"], data["self_mb"], data["children_mb"], data["error"],
                    data["result"])


def baseline_mb() -> float:
    """The peak memory of a wrapper that only imports robokin's I/O (for comparison)."""
    return run_measured("import robokin.io, robokin.checks").self_mb
