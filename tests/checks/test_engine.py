"""The check engine: exit codes, strict, selection, folders, parse failures, rule crashes, plugins."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robokin.checks import check, check_paths, registry
from robokin.checks.engine import discover, kind_of
from robokin.cli.app import app

from .conftest import zz_module

DATA = Path(__file__).parent / "data_engine"
ENV = {"COLUMNS": "120", "GITHUB_ACTIONS": "false"}
runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, ["check", *args], env=ENV)


def codes(report_or_diags) -> list[str]:
    diags = getattr(report_or_diags, "diagnostics", report_or_diags)
    return [d.code for d in diags]


# --- exit codes and strict -------------------------------------------------------------------

def test_clean_file_exits_0(zz):
    result = run("--select", "ZZ", str(DATA / "clean.urdf"))
    assert result.exit_code == 0, result.output
    assert "no problems" in result.stdout


def test_error_finding_exits_1(zz):
    result = run("--select", "ZZ", "--format", "concise", str(DATA / "findings.urdf"))
    assert result.exit_code == 1
    assert "ZZ01 [error] link 'bad1' is bad" in result.stdout


def test_warnings_exit_0_unless_strict(zz):
    path = str(DATA / "warn_only.urdf")
    assert run("--select", "ZZ", path).exit_code == 0
    assert run("--select", "ZZ", "--strict", path).exit_code == 1


def test_usage_errors_exit_2_with_one_line(zz):
    for args in (["--select", "NOPE99", str(DATA / "clean.urdf")],
                 [str(DATA / "does-not-exist.urdf")],
                 ["--format", "xml", str(DATA / "clean.urdf")]):
        result = run(*args)
        assert result.exit_code == 2, args
        assert "Traceback" not in result.output
    result = run("--select", "NOPE99", str(DATA / "clean.urdf"))
    assert result.stderr.strip().count("\n") == 0
    assert "NOPE99" in result.stderr


# --- selection -------------------------------------------------------------------------------

@pytest.mark.parametrize("select", ["ZZ01", "zz01", "test-bad-link", "ZZ0", "ZZ"])
def test_select_by_code_prefix_group_and_name(zz, select):
    found = codes(check(DATA / "findings.urdf", select=[select]))
    assert "ZZ01" in found
    if select in ("ZZ01", "zz01", "test-bad-link"):
        assert set(found) == {"ZZ01"}


def test_ignore_by_code_name_and_group(zz):
    base = set(codes(check(DATA / "findings.urdf", select=["ZZ"])))
    assert {"ZZ01", "ZZ02", "ZZ05"} <= base
    assert "ZZ01" not in codes(check(DATA / "findings.urdf", select=["ZZ"], ignore=["ZZ01"]))
    assert "ZZ02" not in codes(check(DATA / "findings.urdf", select=["ZZ"], ignore=["test-warn-joint"]))
    assert codes(check(DATA / "findings.urdf", select=["ZZ"], ignore=["ZZ"])) == []


def test_more_specific_select_beats_group_ignore(zz):
    found = set(codes(check(DATA / "findings.urdf", select=["ZZ01"], ignore=["ZZ"])))
    assert found == {"ZZ01"}


def test_opt_in_rule_runs_only_when_selected(zz, tmp_path):
    f = tmp_path / "n.urdf"
    f.write_text('<robot name="n"><link name="note"/></robot>')
    assert "ZZ04" not in codes(check(f))
    assert codes(check(f, select=["ZZ04"])) == ["ZZ04"]


def test_cli_select_accepts_comma_lists_and_repeats(zz):
    result = run("--select", "ZZ01,ZZ02", "--select", "ZZ05", "--format", "json", str(DATA / "findings.urdf"))
    found = {d["code"] for d in json.loads(result.stdout)["files"][0]["diagnostics"]}
    assert found == {"ZZ01", "ZZ02", "ZZ05"}


def test_target_raises_severity(zz):
    plain = [d for d in check(DATA / "findings.urdf", select=["ZZ05"])]
    raised = [d for d in check(DATA / "findings.urdf", select=["ZZ05"], target="mujoco")]
    assert [d.severity for d in plain] == ["warning"]
    assert [d.severity for d in raised] == ["error"]
    assert run("--select", "ZZ05", "--target", "gazebo", str(DATA / "findings.urdf")).exit_code == 0
    assert run("--select", "ZZ05", "--target", "mujoco", str(DATA / "findings.urdf")).exit_code == 1


# --- files and folders -----------------------------------------------------------------------

def test_folder_is_searched_sorted_skipping_hidden(tmp_path):
    (tmp_path / "b").mkdir()
    (tmp_path / ".hidden").mkdir()
    for name in ("z.urdf", "a.xacro", "b/m.dh.yaml", "b/readme.txt", ".hidden/x.urdf", "arm.urdf.xacro"):
        (tmp_path / name).write_text("")
    found = [Path(p).relative_to(tmp_path).as_posix() for p in discover([tmp_path])]
    assert found == ["a.xacro", "arm.urdf.xacro", "z.urdf", "b/m.dh.yaml"]
    assert [kind_of(p) for p in found] == ["xacro", "xacro", "urdf", "dh"]


def test_every_file_of_a_folder_in_one_pass(zz, tmp_path):
    for name in ("clean.urdf", "findings.urdf", "warn_only.urdf", "broken.urdf"):
        shutil.copy(DATA / name, tmp_path / name)
    report = check_paths([tmp_path], select=["ZZ", "XML01", "RK03"])
    assert [Path(f.path).name for f in report.files] == ["broken.urdf", "clean.urdf", "findings.urdf",
                                                         "warn_only.urdf"]
    by_name = {Path(f.path).name: f for f in report.files}
    assert by_name["clean.urdf"].diagnostics == []
    assert by_name["findings.urdf"].robot_name == "findings"
    assert by_name["broken.urdf"].robot_name is None
    assert report.exit_code == 1


def test_unparseable_file_is_a_finding_not_a_crash():
    result = run("--format", "json", str(DATA / "broken.urdf"))
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    [diag] = data["files"][0]["diagnostics"]
    assert diag["severity"] == "error"
    assert diag["line"] >= 3  # the parser's position of the problem
    assert data["files"][0]["robot"] is None


def test_unreadable_without_a_specific_rule_falls_back_to_rk03(monkeypatch):
    registry.all_rules()
    monkeypatch.setattr(registry, "_by_code", {c: r for c, r in registry._by_code.items()
                                               if not c.startswith("XML")})
    diags = check(DATA / "broken.urdf")
    assert codes(diags) == ["RK03"]
    assert diags[0].severity == "error" and diags[0].line == 4
    assert "malformed XML" in diags[0].message


def test_ignored_parse_rule_does_not_fall_back_to_rk03():
    assert codes(check(DATA / "broken.urdf", ignore=["XML01"])) == []


# --- robustness --------------------------------------------------------------------------------

def test_crashing_rule_becomes_internal_error_and_others_still_run(zz):
    report = check_paths([DATA / "crash.urdf"], select=["ZZ"])
    found = codes(report)
    assert "ZZ01" in found  # the other rule ran on the same file
    [internal] = [d for d in report.diagnostics if d.code == "RK00"]
    assert "ZZ03" in internal.message and "ZeroDivisionError" in internal.message
    result = run("--select", "ZZ", str(DATA / "crash.urdf"))
    assert result.exit_code == 2  # an internal error is never a clean or an ordinary failing run
    assert "Traceback" not in result.output


def test_broken_plugin_is_a_note_and_does_not_stop_the_cli(monkeypatch):
    class _EP:
        def __init__(self, name, value, obj):
            self.name, self.value, self._obj = name, value, obj

        def load(self):
            if isinstance(self._obj, Exception):
                raise self._obj
            return self._obj

    good = zz_module().WarnJoint
    eps = [_EP("broken", "nowhere:Rule", ImportError("no module named nowhere")),
           _EP("good", "zz:WarnJoint", good)]
    import importlib.metadata

    monkeypatch.setattr(importlib.metadata, "entry_points", lambda group=None: eps)
    monkeypatch.setattr(registry, "_loaded", False)
    monkeypatch.setattr(registry, "_by_code", {})
    monkeypatch.setattr(registry, "_by_name", {})
    monkeypatch.setattr(registry, "_notes", [])
    rules = {r.code for r in registry.all_rules()}
    assert "ZZ02" in rules and "XML01" in rules
    assert any("broken" in n and "ImportError" in n for n in registry.load_notes())
    result = run("--select", "ZZ02", str(DATA / "warn_only.urdf"))
    assert result.exit_code == 0
    assert "broken" in result.stderr and "ZZ02" in result.stdout


def test_registry_validates_rules():
    zzmod = zz_module()

    class NoDoc(zzmod.Rule):
        code, name = "QQ01", "no-doc"

    class BadName(zzmod.Rule):
        """doc"""
        code, name = "QQ02", "Bad_Name"

    class Clash(zzmod.Rule):
        """doc"""
        code, name = "XML01", "another-name"

    for cls, word in ((NoDoc, "docstring"), (BadName, "kebab"), (Clash, "clashes")):
        with pytest.raises(registry.RuleRegistrationError, match=word):
            registry.register(cls)
    assert registry.get_rule("xml-not-well-formed").code == "XML01"
    assert registry.get_rule("xml01").code == "XML01"


def test_check_api_returns_sorted_diagnostics(zz):
    diags = check(DATA / "findings.urdf", select=["ZZ"])
    assert diags == sorted(diags)
    assert {d.code for d in diags} == {"ZZ01", "ZZ02", "ZZ05"}
    bad = next(d for d in diags if d.code == "ZZ01")
    assert (bad.line, bad.column, bad.element) == (8, 3, "link[@name='bad1']")
