"""Fixtures of the fix tests: robokin's CLI in typer's isolation, and a case copied to tmp_path."""

from __future__ import annotations

import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from typer.testing import CliRunner

CASES = Path(__file__).parent / "cases"


@dataclass
class Result:
    exit_code: int
    stdout: str
    stderr: str


@pytest.fixture
def robokin_cli():
    """Run ``robokin ARGS`` through robokin's own ``main()`` (exit codes and stderr as a user sees)."""
    from robokin.cli.app import main

    runner = CliRunner()

    def _run(*args: object) -> Result:
        with runner.isolation(env={"COLUMNS": "160"}) as (out, err, _):
            try:
                main([str(a) for a in args])
                code = 0
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
            sys.stdout.flush()
            sys.stderr.flush()
            return Result(code, out.getvalue().decode(), err.getvalue().decode())

    return _run


@pytest.fixture
def case(tmp_path):
    """Copy ``cases/NAME.urdf`` to tmp_path and return (the copy, the expected fixed bytes)."""

    def _case(name: str) -> tuple[Path, bytes]:
        dst = tmp_path / f"{name}.urdf"
        shutil.copyfile(CASES / f"{name}.urdf", dst)
        return dst, (CASES / f"{name}.fixed.urdf").read_bytes()

    return _case
