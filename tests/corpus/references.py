"""The independent references the corpus tests compare against: urdfdom's ``check_urdf`` (the
``cmeel-urdfdom`` wheel that ``pin`` installs) and Pinocchio. Missing ones fail, never skip."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path


def check_urdf_binary() -> str:
    """The path of urdfdom's check_urdf: beside this interpreter (the venv), else on PATH."""
    here = Path(sys.executable).parent / "check_urdf"
    found = str(here) if here.is_file() and os.access(here, os.X_OK) else shutil.which("check_urdf")
    assert found, "urdfdom's check_urdf is missing: install the test extra (pin brings cmeel-urdfdom)"
    return found


def check_urdf(path: str | os.PathLike[str], timeout: float = 30.0) -> subprocess.CompletedProcess:
    """Run check_urdf on a file (stdout is the tree when it parses; returncode 0 then)."""
    return subprocess.run([check_urdf_binary(), os.fspath(path)], capture_output=True, text=True,
                          timeout=timeout)
