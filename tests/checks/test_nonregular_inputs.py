"""Inputs that are not regular files: a FIFO (given directly or found in a folder), a device
behind a symlink, a symlink loop, a broken symlink. Each is refused with a clear message or
becomes a finding; loops in a folder are skipped; nothing blocks or prints a traceback.

Every command runs in its own process with a timeout: a regression that blocks on a FIFO fails
the test instead of stalling the suite.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from robokin.checks import check_paths
from robokin.checks.engine import discover
from robokin.errors import ConfigError, ParseError
from robokin.io import load

GOOD = '<robot name="ok"><link name="base"/></robot>\n'


def robokin(*args: str, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "robokin", *args], capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, "COLUMNS": "200"})


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    d = tmp_path / "robots"
    d.mkdir()
    (d / "good.urdf").write_text(GOOD)
    os.mkfifo(d / "pipe.urdf")
    os.mkfifo(d / "pipe.urdf.xacro")
    os.mkfifo(d / "pipe.dh.yaml")
    (d / "zero.urdf").symlink_to("/dev/zero")          # a device behind a name
    (d / "loop.urdf").symlink_to("loop.urdf")          # a loop onto itself
    (d / "a.urdf").symlink_to("b.urdf")                # a loop of two
    (d / "b.urdf").symlink_to("a.urdf")
    (d / "broken.urdf").symlink_to(d / "nowhere.urdf")  # inside the folder (one outside is not read)
    (d / "dirloop").symlink_to(d)                      # a folder loop: not followed
    return d


def test_a_folder_with_fifos_devices_and_loops_is_checked_in_one_pass(folder, alarm):
    outside: list[str] = []
    names = sorted(Path(p).name for p in discover([folder], outside=outside))
    assert names == ["broken.urdf", "good.urdf", "pipe.dh.yaml", "pipe.urdf", "pipe.urdf.xacro"]
    # the loops are skipped, the folder loop not followed, /dev/zero is outside the folder
    assert [Path(p).name for p in outside] == ["zero.urdf"]
    out = robokin("check", "--format", "json", str(folder))
    assert out.returncode == 1, out.stderr
    assert "zero.urdf: not read: it resolves outside the checked folder" in out.stderr
    assert "Traceback" not in out.stderr + out.stdout
    files = {Path(f["path"]).name: f["diagnostics"] for f in json.loads(out.stdout)["files"]}
    assert files["good.urdf"] == [] or all(d["severity"] != "error" for d in files["good.urdf"])
    for name, why in [("pipe.urdf", "not a regular file (a FIFO)"),
                      ("pipe.urdf.xacro", "not a regular file"),
                      ("pipe.dh.yaml", "not a regular file (a FIFO)"),
                      ("broken.urdf", "a broken symbolic link")]:
        errors = [d for d in files[name] if d["severity"] == "error"]
        assert errors and why in errors[0]["message"], (name, files[name])
        assert all(d["code"] != "RK00" for d in files[name])


@pytest.mark.parametrize("command", [["tree"], ["info"], ["fk"], ["convert", "-o", "OUT"]])
@pytest.mark.parametrize("name, why", [
    ("pipe.urdf", "not a regular file (a FIFO)"),
    ("pipe.urdf.xacro", "not a regular file"),
    ("zero.urdf", "not a regular file (a device)"),
    ("loop.urdf", "a symbolic link loop"),
    ("broken.urdf", "a broken symbolic link"),
])
def test_commands_refuse_a_non_regular_file_with_one_line(folder, tmp_path, command, name, why):
    args = [a.replace("OUT", str(tmp_path / "out.urdf")) for a in command]
    out = robokin(args[0], str(folder / name), *args[1:])
    assert out.returncode == 2
    assert why in out.stderr and len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert not (tmp_path / "out.urdf").exists()


def test_check_refuses_a_loop_given_by_name(folder, alarm):
    with pytest.raises(ConfigError, match="a symbolic link loop"):
        check_paths([folder / "a.urdf"])
    out = robokin("check", str(folder / "loop.urdf"))
    assert out.returncode == 2 and "a symbolic link loop" in out.stderr


def test_check_of_a_fifo_given_directly_is_a_finding(folder):
    out = robokin("check", str(folder / "pipe.urdf"), timeout=30)
    assert out.returncode == 1 and "not a regular file (a FIFO)" in out.stdout


@pytest.fixture
def alarm():
    """In-process calls that might block on a FIFO get 20 s, then raise instead of hanging."""
    def ring(signum, frame):
        raise TimeoutError("blocked on a non-regular file")

    old = signal.signal(signal.SIGALRM, ring)
    signal.alarm(20)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


@pytest.mark.parametrize("name", ["pipe.urdf", "pipe.urdf.xacro", "pipe.dh.yaml", "zero.urdf",
                                  "loop.urdf"])
def test_load_refuses_without_opening(folder, alarm, name):
    with pytest.raises(ParseError) as info:
        load(folder / name)
    assert getattr(info.value, "kind", None) == "io"
    assert info.value.path == str(folder / name)
