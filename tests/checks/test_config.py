"""Configuration: discovery walking up, precedence, per-file-ignores, options, errors (exit 2)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robokin.checks import check
from robokin.checks.config import find_config, load_config
from robokin.cli.app import app
from robokin.errors import ConfigError

DATA = Path(__file__).parent / "data_engine"
ENV = {"COLUMNS": "120", "GITHUB_ACTIONS": "false"}
runner = CliRunner()


def codes(diags) -> set[str]:
    return {d.code for d in diags}


@pytest.fixture
def tree(tmp_path):
    """tmp/pyproject.toml (select ZZ), tmp/robots/findings.urdf, tmp/robots/legacy/findings.urdf."""
    (tmp_path / "robots" / "legacy").mkdir(parents=True)
    shutil.copy(DATA / "findings.urdf", tmp_path / "robots" / "findings.urdf")
    shutil.copy(DATA / "findings.urdf", tmp_path / "robots" / "legacy" / "findings.urdf")
    return tmp_path


def test_config_found_walking_up_from_the_file(zz, tree):
    (tree / "pyproject.toml").write_text('[tool.robokin.check]\nselect = ["ZZ01"]\n')
    assert codes(check(tree / "robots" / "legacy" / "findings.urdf")) == {"ZZ01"}


def test_nearest_config_wins_and_robokin_toml_beats_pyproject(zz, tree):
    (tree / "pyproject.toml").write_text('[tool.robokin.check]\nselect = ["ZZ01"]\n')
    (tree / "robots" / "pyproject.toml").write_text('[tool.robokin.check]\nselect = ["ZZ02"]\n')
    assert codes(check(tree / "robots" / "findings.urdf")) == {"ZZ02"}
    (tree / "robots" / "robokin.toml").write_text('[check]\nselect = ["ZZ05"]\n')
    assert codes(check(tree / "robots" / "findings.urdf")) == {"ZZ05"}
    assert find_config(tree / "robots" / "legacy" / "findings.urdf").path == tree / "robots" / "robokin.toml"


def test_pyproject_without_tool_robokin_is_skipped(zz, tree):
    (tree / "pyproject.toml").write_text('[tool.robokin.check]\nselect = ["ZZ01"]\n')
    (tree / "robots" / "pyproject.toml").write_text('[project]\nname = "other"\n')
    assert codes(check(tree / "robots" / "findings.urdf")) == {"ZZ01"}


def test_cli_select_overrides_config_select_and_ignore_adds(zz, tree):
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ01"]\nignore = ["ZZ05"]\n')
    f = tree / "robots" / "findings.urdf"
    assert codes(check(f, select=["ZZ"])) == {"ZZ01", "ZZ02"}
    assert codes(check(f, select=["ZZ"], ignore=["ZZ02"])) == {"ZZ01"}


def test_per_file_ignores_relative_to_the_config_folder(zz, tree):
    (tree / "robokin.toml").write_text(
        '[check]\nselect = ["ZZ"]\n[check.per-file-ignores]\n"robots/legacy/*.urdf" = ["ZZ01", "test-warn-joint"]\n')
    assert codes(check(tree / "robots" / "findings.urdf")) == {"ZZ01", "ZZ02", "ZZ05"}
    assert codes(check(tree / "robots" / "legacy" / "findings.urdf")) == {"ZZ05"}


def test_strict_and_target_from_config(zz, tree):
    f = str(tree / "robots" / "findings.urdf")
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ05"]\n')
    assert runner.invoke(app, ["check", f], env=ENV).exit_code == 0
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ05"]\nstrict = true\n')
    assert runner.invoke(app, ["check", f], env=ENV).exit_code == 1
    assert runner.invoke(app, ["check", "--no-strict", f], env=ENV).exit_code == 0
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ05"]\ntarget = "mujoco"\n')
    assert [d.severity for d in check(f)] == ["error"]


def test_rule_options_typed_by_defaults(zz, tree):
    f = tree / "robots" / "findings.urdf"
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ01"]\n[check.options.ZZ01]\nprefix = "mass"\n')
    [diag] = check(f)
    assert "massless" in diag.message
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ01"]\n[check.options.test-bad-link]\nlimit = 1\n')
    assert check(f) == []  # only the first link, 'base', is looked at
    assert load_config(tree / "robokin.toml").options == {"ZZ01": {"limit": 1}}


def test_severity_override(zz, tree):
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ01"]\n[check.severity]\nZZ = "info"\n')
    assert [d.severity for d in check(tree / "robots" / "findings.urdf")] == ["info"]


@pytest.mark.parametrize("body, words", [
    ('[check]\nselct = ["ZZ"]\n', ["robokin.toml", "selct"]),
    ('[check]\nselect = "ZZ"\n', ["select", "list of strings"]),
    ('[check]\nselect = ["NOPE42"]\n', ["select", "NOPE42"]),
    ('[check]\nstrict = "yes"\n', ["strict"]),
    ('[check]\ntarget = "unity"\n', ["target", "unity"]),
    ('[check.options.ZZ01]\nprefx = "x"\n', ["options.ZZ01", "prefx"]),
    ('[check.options.ZZ01]\nlimit = 1.5\n', ["options.ZZ01.limit", "int"]),
    ('[check.options.QQ99]\nx = 1\n', ["QQ99"]),
    ('[check.per-file-ignores]\n"*.urdf" = ["ZZ99"]\n', ["per-file-ignores", "ZZ99"]),
    ('[check\nselect = 1', ["not valid TOML"]),
])
def test_bad_config_is_exit_2_with_one_line_naming_file_and_key(zz, tree, body, words):
    (tree / "robokin.toml").write_text(body)
    with pytest.raises(ConfigError) as info:
        check(tree / "robots" / "findings.urdf")
    for word in words:
        assert word in str(info.value)
    result = runner.invoke(app, ["check", str(tree / "robots" / "findings.urdf")], env=ENV)
    assert result.exit_code == 2
    assert result.stderr.startswith("robokin: error: ") and result.stderr.count("\n") == 1
    assert "Traceback" not in result.output


def test_explicit_config_file_replaces_the_search(zz, tree):
    (tree / "robokin.toml").write_text('[check]\nselect = ["ZZ01"]\n')
    other_pyproject = tree / "sub" / "pyproject.toml"
    other_pyproject.parent.mkdir()
    other_pyproject.write_text('[tool.robokin.check]\nselect = ["ZZ02"]\n')
    result = runner.invoke(app, ["check", "--config", str(other_pyproject), "--format", "concise",
                                 str(tree / "robots" / "findings.urdf")], env=ENV)
    assert "ZZ02" in result.stdout and "ZZ01" not in result.stdout
    result = runner.invoke(app, ["check", "--config", str(tree / "missing.toml"), str(tree)], env=ENV)
    assert result.exit_code == 2 and "not found" in result.stderr
