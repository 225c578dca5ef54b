from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"


class Result:
    def __init__(self, code: int, stdout: str, stderr: str) -> None:
        self.exit_code, self.stdout, self.stderr = code, stdout, stderr

    def json(self):  # type: ignore[no-untyped-def]
        return json.loads(self.stdout)


@pytest.fixture
def run():
    """Run ``robokin ARGS`` in typer's CliRunner isolation (pinned width), through robokin's own
    ``main()`` so that its exit codes and one-line error messages are what is tested."""
    from robokin.cli.app import main

    runner = CliRunner()

    def _run(*args: object, input: str | None = None, env: dict | None = None) -> Result:
        with runner.isolation(input=input, env={"COLUMNS": "120", **(env or {})}) as (out, err, _):
            try:
                main([str(a) for a in args])
                code = 0
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
            sys.stdout.flush()
            sys.stderr.flush()
            return Result(code, out.getvalue().decode(), err.getvalue().decode())

    return _run
