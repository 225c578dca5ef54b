"""Hostile and malformed input: every file is a finding (exit 1), nothing leaks, nothing hangs.

The corpus is in tests/checks/hostile/; the big and binary files, the symlinks, FIFOs and hostile
meshes are made here, into tmp_path. What an escape would reach is planted as in the XXE probes:
a secret file (inside the corpus for the XML probes, outside it for the xacro ones), the same
secret in an environment variable, and a marker file that an executed command would create. The
corpus files name them through ``@MARKER@``, ``@OUTSIDE@`` and ``@PPID@``.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robokin.checks import check, check_paths
from robokin.cli.app import app

from ..io.mesh_helpers import write_3mf, write_gltf
from ..measure_helpers import baseline_mb, run_measured

CORPUS = Path(__file__).parent / "hostile"
ENV = {"COLUMNS": "120", "GITHUB_ACTIONS": "false"}
SECRET = "TOPSECRET-7f3a9c"
runner = CliRunner()


@pytest.fixture(scope="session")
def zip_bomb(tmp_path_factory) -> Path:
    """A 3MF of about 1 MB whose model decompresses to about 540 MB (made once)."""
    return write_3mf(tmp_path_factory.mktemp("bomb") / "bomb.3mf", filler_vertices=20_000_000)


@pytest.fixture
def corpus(tmp_path, monkeypatch, zip_bomb):
    """The corpus, plus generated files, plus a secret that entities and $(env) try to read."""
    root = tmp_path / "corpus"
    shutil.copytree(CORPUS, root)
    outside = tmp_path / "outside"
    (outside / "deep").mkdir(parents=True)
    (outside / "outside_secret.txt").write_text(SECRET + "\n")  # what the xacro probes point at
    (outside / "private_file_name.xacro").write_text("<robot/>")
    marker = tmp_path / "pwned"
    for path in root.glob("*.xacro"):
        path.write_text(path.read_text().replace("@MARKER@", str(marker))
                        .replace("@OUTSIDE@", str(outside)).replace("@PPID@", str(os.getpid())))
    (root / "evil").mkdir()
    (root / "evil" / "package.xml").symlink_to(outside / "outside_secret.txt")
    (root / "dirlink").symlink_to(outside / "deep")
    (root / "paths.yaml").write_text(
        "secret: !!binary " + base64.b64encode(os.fsencode(outside / "outside_secret.txt")).decode() + "\n")
    meshes = root / "meshes"
    meshes.mkdir()
    os.mkfifo(meshes / "pipe.stl")
    (meshes / "zero.stl").symlink_to("/dev/zero")
    shutil.copy(zip_bomb, meshes / "bomb.3mf")
    os.mkfifo(meshes / "pipe.bin")
    write_gltf(meshes / "fifo_buffer.gltf", "pipe.bin")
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
        assert "private_file_name" not in result.output  # an outside folder's listing
    assert not (corpus / "pwned").exists() and not (corpus.parent / "pwned").exists()


def test_each_xacro_payload_fails_for_its_own_reason(corpus):
    reasons = {Path(d.path).name: d.message for d in check_paths([corpus]).diagnostics
               if d.severity == "error"}
    assert "$(eval ...) is disabled" in reasons["eval_escape.urdf.xacro"]
    for name in ("map_getattr_system.urdf.xacro", "package_xml_bytes.urdf.xacro"):
        assert "the builtin 'map'" in reasons[name], reasons[name]
    for name in ("yaml_bytes_path.urdf.xacro", "proc_environ.urdf.xacro",
                 "dotdot_after_symlink.urdf.xacro", "include_outside_glob.urdf.xacro"):
        assert "is outside the file's folder and the package roots" in reasons[name], reasons[name]
    assert "more than 1 MiB of messages" in reasons["message_flood.urdf.xacro"]


def test_hostile_meshes_are_findings(corpus):
    found = {d.message.split("'")[1]: d for d in check_paths([corpus / "hostile_meshes.urdf"],
                                                            select=["AS04"]).diagnostics}
    assert "not a regular file (a FIFO)" in found["fifo"].message and found["fifo"].severity == "error"
    assert "(a device)" in found["device"].message
    assert "decompresses to" in found["bomb"].message and found["bomb"].severity == "warning"
    assert "not a regular file" in found["gltf"].message


def test_the_whole_corpus_costs_the_main_process_little(corpus):
    base = baseline_mb()
    m = run_measured(f"""
from robokin.checks import check_paths
report = check_paths([{str(corpus)!r}])
outcome["result"] = report.summary()
""", env={"ROBOKIN_NO_CACHE": "1"}, cwd=str(corpus))
    assert m.error is None, m.error
    assert m.result["files"] == len([p for p in corpus.iterdir() if p.suffix in (".urdf", ".xacro")])
    assert m.self_mb < base + 150, (m.self_mb, base)  # the floods stayed in the workers
    assert m.children_mb < 2200  # the largest worker kept to its limit (the mesh worker: 2 GiB)
    assert m.seconds < 150  # a guard against a hang, not a benchmark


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
