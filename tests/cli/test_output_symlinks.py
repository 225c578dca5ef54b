"""Writes through symbolic links a repository ships (issue 22, item 1).

A repository with ``out/poses.csv -> ../../victim.txt`` (or a folder ``out -> ..``): every command
that writes a file refuses the path with one line naming the link (exit 2) and leaves the victim
as it was, unless ``--follow-symlinks`` says to write through it.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from .conftest import ROBOTS

VICTIM = "VICTIM-CONTENT\n"


@pytest.fixture
def repo(tmp_path, monkeypatch):
    """A checked-out repository (the working folder) next to a victim file outside it."""
    (tmp_path / "victim.txt").write_text(VICTIM)
    root = tmp_path / "repo"
    (root / "out").mkdir(parents=True)
    (root / "q.csv").write_text("0,0,0\n0.1,0.2,0.3\n")
    (root / "poses.csv").write_text("0.6,0.3,0,0,0,0.4\n")
    monkeypatch.chdir(root)
    return root


P3 = str(ROBOTS / "planar3r.urdf")
P3DH = str(ROBOTS / "planar3r.dh.yaml")

#: (command line with OUT for the output, the output's file name)
WRITERS = [
    (["fk", P3, "--input", "q.csv", "-o", "OUT"], "poses.csv"),
    (["ik", P3, "--tip", "tool", "--input", "poses.csv", "-o", "OUT"], "q.csv"),
    (["convert", P3, "-o", "OUT"], "robot.urdf"),
    (["dh2urdf", P3DH, "-o", "OUT"], "robot.urdf"),
    (["urdf2dh", P3, "--base", "base_link", "--tip", "tool", "-o", "OUT"], "arm.dh.yaml"),
    (["dh", "convert", P3DH, "--to", "standard", "-o", "OUT"], "arm.dh.yaml"),
    (["plot", P3, "-o", "OUT"], "arm.png"),
    (["workspace", P3, "--tip", "tool", "--samples", "2000", "--output", "OUT"], "map.npz"),
    (["workspace", P3, "--tip", "tool", "--samples", "2000", "--plot", "OUT"], "map.png"),
]
IDS = ["fk", "ik", "convert", "dh2urdf", "urdf2dh", "dh-convert", "plot", "workspace-output", "workspace-plot"]


def _args(command: list[str], out: str) -> list[str]:
    return [out if a == "OUT" else a for a in command]


@pytest.mark.parametrize(("command", "name"), WRITERS, ids=IDS)
def test_a_symlinked_output_is_refused(run, repo, command, name):
    link = repo / "out" / name
    link.symlink_to(Path("..") / ".." / "victim.txt")
    r = run(*_args(command, f"out/{name}"))
    assert r.exit_code == 2, (r.stdout, r.stderr)
    [line] = r.stderr.strip().splitlines()
    assert "symbolic link" in line and f"out/{name}" in line and "--follow-symlinks" in line, line
    assert (repo.parent / "victim.txt").read_text() == VICTIM
    assert link.is_symlink()


@pytest.mark.parametrize(("command", "name"), WRITERS[:3], ids=IDS[:3])
def test_a_symlinked_folder_below_the_working_folder_is_refused(run, repo, command, name):
    (repo / "up").symlink_to("..")
    r = run(*_args(command, f"up/{name}"))
    assert r.exit_code == 2, (r.stdout, r.stderr)
    assert "passes through the symbolic link up" in r.stderr, r.stderr
    assert not (repo.parent / name).exists()
    # the same folder named through its absolute path below the working folder
    r = run(*_args(command, str(repo / "up" / name)))
    assert r.exit_code == 2 and "symbolic link" in r.stderr, r.stderr
    assert not (repo.parent / name).exists()


def test_a_dangling_link_does_not_create_its_target(run, repo):
    (repo / "out" / "robot.urdf").symlink_to(repo.parent / "created.urdf")
    r = run("convert", P3, "-o", "out/robot.urdf")
    assert r.exit_code == 2 and "symbolic link" in r.stderr
    assert not (repo.parent / "created.urdf").exists()


@pytest.mark.parametrize(("command", "name"), [WRITERS[0], WRITERS[2]], ids=["fk", "convert"])
def test_follow_symlinks_writes_through_the_link(run, repo, command, name):
    target = repo.parent / "wanted"
    (repo / "out" / name).symlink_to(target)
    r = run(*_args(command, f"out/{name}"), "--follow-symlinks")
    assert r.exit_code == 0, r.stderr
    assert (repo / "out" / name).is_symlink() and target.read_text() != ""
    (repo / "up").symlink_to("..")
    assert run(*_args(command, f"up/{name}"), "--follow-symlinks").exit_code == 0
    assert (repo.parent / name).exists()


def test_a_plain_output_and_folders_above_the_working_folder_are_fine(run, repo, tmp_path):
    assert run("convert", P3, "-o", "out/robot.urdf").exit_code == 0
    # a link among the folders above the working folder (``/tmp`` on macOS) is the user's choice
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "alias").symlink_to(tmp_path / "elsewhere")
    r = run("convert", P3, "-o", str(tmp_path / "alias" / "robot.urdf"))
    assert r.exit_code == 0, r.stderr
    assert (tmp_path / "elsewhere" / "robot.urdf").exists()


def test_the_library_refuses_links_unless_told(tmp_path):
    from robokin.errors import RobokinError
    from robokin.io.atomic import atomic_write_text, following_symlinks

    real = tmp_path / "real.txt"
    real.write_text("old")
    link = tmp_path / "link.txt"
    link.symlink_to(real)
    with pytest.raises(RobokinError, match="is a symbolic link"):
        atomic_write_text(link, "new")
    assert real.read_text() == "old"
    atomic_write_text(link, "new", follow_symlinks=True)
    assert real.read_text() == "new" and link.is_symlink()
    with following_symlinks():
        atomic_write_text(link, "newer")
    assert real.read_text() == "newer"
    with pytest.raises(RobokinError):
        atomic_write_text(link, "again")  # the block is over
    assert os.readlink(link) == str(real)
