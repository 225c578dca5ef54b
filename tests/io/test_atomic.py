"""Atomic writes: all or nothing, never over an input."""

from __future__ import annotations

import os
import stat

import pytest

from robokin.errors import RobokinError
from robokin.io import atomic as atomic_module
from robokin.io import atomic_write_text, read_urdf, write_urdf


def _leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


def test_writes_text(tmp_path):
    target = tmp_path / "out.urdf"
    atomic_write_text(target, "héllo\n")
    assert target.read_bytes() == "héllo\n".encode()
    atomic_write_text(target, "second")
    assert target.read_text() == "second" and _leftovers(tmp_path) == []


def test_failure_in_replace_leaves_target_untouched(tmp_path, monkeypatch):
    target = tmp_path / "out.urdf"
    target.write_text("ORIGINAL")

    def broken_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic_module.os, "replace", broken_replace)
    with pytest.raises(RobokinError, match="No space left on device"):
        atomic_write_text(target, "NEW CONTENT")
    assert target.read_text() == "ORIGINAL"
    assert _leftovers(tmp_path) == []


def test_failure_while_writing_leaves_target_untouched(tmp_path, monkeypatch):
    target = tmp_path / "out.urdf"
    target.write_text("ORIGINAL")

    def broken_fsync(fd):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(atomic_module.os, "fsync", broken_fsync)
    with pytest.raises(RobokinError, match="Input/output error"):
        atomic_write_text(target, "NEW CONTENT")
    assert target.read_text() == "ORIGINAL" and _leftovers(tmp_path) == []


def test_interrupt_removes_the_temporary_and_propagates(tmp_path, monkeypatch):
    target = tmp_path / "out.urdf"
    target.write_text("ORIGINAL")

    def interrupted(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(atomic_module.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        atomic_write_text(target, "NEW")
    assert target.read_text() == "ORIGINAL" and _leftovers(tmp_path) == []


def test_refuses_to_overwrite_an_input(tmp_path):
    source = tmp_path / "robot.urdf"
    source.write_text("<robot name='r'/>")
    with pytest.raises(RobokinError, match="refusing to overwrite"):
        atomic_write_text(source, "clobbered", protect=[source])
    # the same file under another name (a hard link, a relative path) is refused too
    alias = tmp_path / "alias.urdf"
    os.link(source, alias)
    with pytest.raises(RobokinError, match="is an input"):
        atomic_write_text(alias, "clobbered", protect=[str(source)])
    assert source.read_text() == "<robot name='r'/>"


def test_protect_allows_other_targets_and_missing_inputs(tmp_path):
    source = tmp_path / "robot.urdf"
    source.write_text("x")
    atomic_write_text(tmp_path / "other.urdf", "y", protect=[source, tmp_path / "missing.urdf"])
    assert (tmp_path / "other.urdf").read_text() == "y"


def test_symlink_target_is_followed_when_asked(tmp_path):
    real = tmp_path / "real.urdf"
    real.write_text("old")
    link = tmp_path / "link.urdf"
    link.symlink_to(real)
    atomic_write_text(link, "new", follow_symlinks=True)
    assert link.is_symlink() and real.read_text() == "new"


def test_keeps_the_mode_of_an_existing_file(tmp_path):
    target = tmp_path / "out.urdf"
    target.write_text("x")
    target.chmod(0o640)
    atomic_write_text(target, "y")
    assert stat.S_IMODE(target.stat().st_mode) == 0o640


def test_missing_directory_is_a_clear_error(tmp_path):
    with pytest.raises(RobokinError, match="no such directory"):
        atomic_write_text(tmp_path / "nope" / "out.urdf", "x")


def test_write_urdf_refuses_its_input(tmp_path):
    source = tmp_path / "r.urdf"
    source.write_text('<robot name="r"><link name="a"/></robot>')
    robot = read_urdf(source)
    with pytest.raises(RobokinError, match="refusing"):
        write_urdf(robot, source, protect=[source])
    assert source.read_text() == '<robot name="r"><link name="a"/></robot>'
