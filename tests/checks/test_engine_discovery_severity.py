"""Engine behaviour that hand mutations showed nothing pinned: hidden files, each file once, and how
a finding's own severity meets ``--target``'s."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from robokin.checks import check_paths, registry
from robokin.checks.engine import discover
from robokin.checks.rule import CheckContext, Finding, Rule


def test_hidden_files_are_skipped_in_a_folder_but_checked_when_named(tmp_path):
    for name in ("arm.urdf", ".arm.urdf", ".backup.dh.yaml", "x.xacro"):
        (tmp_path / name).write_text("")
    assert [Path(p).name for p in discover([tmp_path])] == ["arm.urdf", "x.xacro"]
    assert [Path(p).name for p in discover([tmp_path / ".arm.urdf"])] == [".arm.urdf"]


def test_each_file_is_checked_once_however_it_is_named(tmp_path):
    (tmp_path / "sub").mkdir()
    f = tmp_path / "sub" / "r.urdf"
    f.write_text('<robot name="r"><link name="a"/></robot>')
    (tmp_path / "alias").symlink_to(tmp_path / "sub")
    paths = [f, tmp_path / "sub", str(f), tmp_path / "sub" / ".." / "sub" / "r.urdf", tmp_path / "alias" / "r.urdf"]
    assert discover(paths) == [os.fspath(f)]
    assert len(check_paths(paths).files) == 1


class _Graded(Rule):
    """Test rule: one finding per link named ``graded_<severity>``, with that severity of its own.

    Why: tests. Fails: <link name="graded_info"/>. Passes: <link name="plain"/>.
    Options: none
    """

    code = "ZY01"
    name = "test-graded"
    severity = "warning"
    target_severity = {"mujoco": "error", "drake": "info"}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        for link in ctx.robot.links if ctx.robot is not None else ():
            name = link.name or ""
            if name.startswith("graded_"):
                yield Finding(f"link {name}", link.span, name.split("_", 1)[1] or None)


@pytest.fixture
def graded():
    registry.all_rules()
    registry.register(_Graded)
    yield
    registry.unregister(_Graded.code)


@pytest.mark.parametrize("target,expected", [
    (None, {"graded_info": "info", "graded_error": "error", "graded_": "warning"}),
    # a target raises a finding to its severity, never lowers one that states its own
    ("mujoco", {"graded_info": "error", "graded_error": "error", "graded_": "error"}),
    ("drake", {"graded_info": "info", "graded_error": "error", "graded_": "info"}),
])
def test_a_target_meets_a_findings_own_severity(graded, tmp_path, target, expected):
    f = tmp_path / "g.urdf"
    f.write_text('<robot name="g"><link name="graded_info"/><link name="graded_error"/><link name="graded_"/></robot>')
    got = {d.message.split()[1]: d.severity for d in check_paths([f], select=["ZY01"], target=target).diagnostics}
    assert got == expected
