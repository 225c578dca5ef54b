"""``robokin rules`` and the pre-commit hook definition."""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml
from typer.testing import CliRunner

from robokin.checks import all_rules
from robokin.checks.registry import rule_doc
from robokin.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
ENV = {"COLUMNS": "200"}
runner = CliRunner()


def test_rules_lists_every_rule_with_its_columns():
    result = runner.invoke(app, ["rules"], env=ENV)
    assert result.exit_code == 0
    rows = {line.split()[0]: line.split() for line in result.stdout.splitlines()[1:] if line.strip()}
    for rule in all_rules():
        row = rows[rule.code]
        assert row[1] == rule.name and row[2] == rule.severity
        assert row[3] == ("on" if rule.default_enabled else "off")


def test_rules_json_lists_every_rule():
    result = runner.invoke(app, ["rules", "--format", "json"], env=ENV)
    data = json.loads(result.stdout)["rules"]
    assert [r["code"] for r in data] == [r.code for r in all_rules()]
    xml01 = next(r for r in data if r["code"] == "XML01")
    assert xml01["name"] == "xml-not-well-formed" and xml01["default_enabled"] is True
    assert xml01["doc"].startswith(xml01["summary"])


def test_rules_code_prints_the_documentation_by_code_or_name():
    by_code = runner.invoke(app, ["rules", "RK01"], env=ENV)
    by_name = runner.invoke(app, ["rules", "unused-suppression"], env=ENV)
    assert by_code.exit_code == 0 and by_code.stdout == by_name.stdout
    doc = rule_doc(next(r for r in all_rules() if r.code == "RK01"))
    for line in doc.splitlines():
        assert line.rstrip() in by_code.stdout  # printed whole, unwrapped
    assert "Why" in by_code.stdout and "Failing" in by_code.stdout and "Passing" in by_code.stdout


def test_rules_unknown_code_is_exit_2_with_a_suggestion():
    result = runner.invoke(app, ["rules", "NOPE01"], env=ENV)
    assert result.exit_code == 2
    assert "NOPE01" in result.stderr and result.stderr.count("\n") == 1
    near = runner.invoke(app, ["rules", "xml-not-wellformed"], env=ENV)
    assert near.exit_code == 2 and "did you mean xml-not-well-formed" in near.stderr


def test_pre_commit_hook_definition():
    [hook] = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    assert hook["id"] == "robokin-check"
    assert hook["entry"] == "robokin check --force-exclude" and hook["language"] == "python"
    files = re.compile(hook["files"])
    for name in ("robots/puma560.urdf", "arm.urdf.xacro", "a.xacro", "t.dh.yaml", "t.dh.yml",
                 "t.dh.toml", "t.dh.csv"):
        assert files.search(name), name
    for name in ("setup.py", "params.yaml", "urdf.md", "x.urdf.bak"):
        assert not files.search(name), name
