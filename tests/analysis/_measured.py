"""A robokin command run in a fresh process, measured (wall time, peak memory), for the DoS cases
of issue 22: a case holds when robokin ends within 30 s, under 1.5 GB, with one clear error line."""

from __future__ import annotations

from dataclasses import dataclass

from ..measure_helpers import run_measured

#: what a hostile input may cost at most
SECONDS, MEGABYTES = 30.0, 1536.0


@dataclass(frozen=True)
class CliRun:
    """exit code, stdout, stderr, wall time [s], peak resident memory of the process [MiB]."""

    code: int
    stdout: str
    stderr: str
    seconds: float
    mb: float

    def holds(self) -> bool:
        return self.seconds < SECONDS and self.mb < MEGABYTES


def run_cli(*args: object, timeout_s: float = 90.0) -> CliRun:
    """``robokin ARGS`` through robokin's own ``main()`` inside the measuring wrapper."""
    body = f"""
import io, contextlib
from robokin.cli.app import main
out, err = io.StringIO(), io.StringIO()
code = 0
with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
    try:
        main({[str(a) for a in args]!r})
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
outcome["result"] = [code, out.getvalue(), err.getvalue()]
"""
    m = run_measured(body, timeout_s=timeout_s, env={"COLUMNS": "120"})
    assert m.error is None, m.error
    code, stdout, stderr = m.result  # type: ignore[misc]
    return CliRun(code, stdout, stderr, m.seconds, m.self_mb)
