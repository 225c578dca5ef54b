"""Hostile and malformed input: every file is a finding (exit 1), nothing leaks, nothing hangs.

The corpus is in tests/checks/hostile/; the big and binary files are generated here, into tmp_path.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robokin.checks import check, check_paths
from robokin.cli.app import app

CORPUS = Path(__file__).parent / "hostile"
ENV = {"COLUMNS": "120", "GITHUB_ACTIONS": "false"}
SECRET = "TOPSECRET-7f3a9c"
runner = CliRunner()


@pytest.fixture
def corpus(tmp_path, monkeypatch):
    """The corpus, plus generated files, plus a secret that entities and $(env) try to read."""
    root = tmp_path / "corpus"
    shutil.copytree(CORPUS, root)
    (root / "secret.txt").write_text(SECRET + "\n")  # what the XXE probes point at
    monkeypatch.setenv("ROBOKIN_TEST_SECRET", SECRET)  # what the xacro $(env) probe asks for
    monkeypatch.chdir(root)  # a xacro that escaped would write here
    (root / "binary.urdf").write_bytes(bytes(range(256)) * 64)
    (root / "png_named.urdf").write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(200))
    (root / "deep.urdf").write_text('<robot name="deep">' + "<a>" * 5000 + "</a>" * 5000 + "</robot>")
    (root / "utf16_garbage.urdf").write_bytes(b"\xff\xfe" + "<robot name='x'>\ud800".encode("utf-16-le", "surrogatepass"))
    return root


def test_every_hostile_file_is_an_error_finding_and_exit_1(corpus):
    result = runner.invoke(app, ["check", "--format", "json", str(corpus)], env=ENV)
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
    data = json.loads(result.stdout)
    names = {Path(f["path"]).name for f in data["files"]}
    expected = {p.name for p in corpus.iterdir() if p.suffix in (".urdf", ".xacro")}
    assert names == expected
    for f in data["files"]:
        severities = [d["severity"] for d in f["diagnostics"]]
        assert "error" in severities, f
        assert all(d["code"] != "RK00" for d in f["diagnostics"]), f  # never an internal error


def test_nothing_is_read_or_leaked_or_executed(corpus):
    for fmt in ("json", "text", "sarif", "github"):
        result = runner.invoke(app, ["check", "--format", fmt, str(corpus)], env=ENV)
        assert SECRET not in result.output, fmt
        assert "root:" not in result.output  # /etc/passwd
    assert not (corpus / "pwned").exists()


def test_xxe_probe_reads_nothing(corpus):
    diags = check(corpus / "xxe_file.urdf")
    assert diags and all(SECRET not in d.message for d in diags)
    assert any(d.severity == "error" for d in diags)


@pytest.mark.parametrize("name", ["entity_bomb.urdf", "quadratic_blowup.urdf"])
def test_entity_bombs_are_findings(corpus, name):  # how fast: benchmarks/limits.py
    diags = check(corpus / name)
    assert any(d.severity == "error" for d in diags)


def test_fifty_megabyte_file_is_a_finding_quickly(tmp_path):
    big = tmp_path / "big.urdf"
    link = b'  <link name="l"><visual><geometry><box size="1 1 1"/></geometry></visual></link>\n'
    with big.open("wb") as fh:
        fh.write(b'<robot name="big">\n')
        fh.write(link * (50_000_000 // len(link)))
        fh.write(b"</robot>\n")
    assert big.stat().st_size >= 50_000_000
    report = check_paths([big])  # how fast: benchmarks/limits.py
    [result] = report.files
    assert result.diagnostics and result.diagnostics[0].severity == "error"
    assert report.exit_code == 1


@pytest.mark.parametrize("name", ["empty.urdf", "whitespace_only.urdf", "not_xml.urdf", "unclosed.urdf"])
def test_malformed_files_point_at_a_line(corpus, name):
    [diag] = check(corpus / name)
    assert diag.severity == "error"
    if name == "unclosed.urdf":
        assert diag.line == 4
