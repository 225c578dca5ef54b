"""What `check` prints about hostile files (issue 22, items 2, 3 and 5).

- A repository symlink to a secret outside it (``creds.dh.csv -> ~/.git-credentials``) is not
  read, in a folder search or named; nothing of it reaches any format.
- Messages quote a bounded, escaped excerpt of what the file holds, never the raw cell.
- A file name holding a newline and ``::error``, or ESC, stays one escaped line in text/concise.
- A file name that is not UTF-8 keeps every format valid: SARIF names it as a percent-escaped
  URI of its bytes, JSON and github write valid UTF-8.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path
from urllib.parse import quote

import pytest

from robokin.checks import check_paths

from ..cli.conftest import ROBOTS

SECRET = "ghp_TOPSECRET7f3a9c"
FORMATS = ["text", "concise", "json", "github", "sarif"]


@pytest.fixture
def repo(tmp_path, monkeypatch):
    """A repository (the working folder) whose links point at a home folder's secrets."""
    home = tmp_path / "home"
    home.mkdir()
    (home / ".git-credentials").write_text(f"https://me:{SECRET}@github.com\nhttps://me:{SECRET}2@gitlab.com\n")
    (home / "secret.urdf").write_text(f'<robot name="{SECRET}"><link name="{SECRET}"/><bad/></robot>')
    root = tmp_path / "repo"
    (root / "robots").mkdir(parents=True)
    shutil.copy(ROBOTS / "planar3r.urdf", root / "robots" / "arm.urdf")
    (root / "creds.dh.csv").symlink_to(home / ".git-credentials")
    (root / "robots" / "up.dh.yaml").symlink_to(Path("..") / ".." / "home" / ".git-credentials")
    (root / "robots" / "other.urdf").symlink_to(home / "secret.urdf")
    monkeypatch.chdir(root)
    return root


@pytest.mark.parametrize("fmt", FORMATS)
def test_a_secret_behind_a_repository_symlink_is_not_read(run, repo, fmt):
    r = run("check", ".", "--format", fmt, env={"GITHUB_ACTIONS": "false"})
    assert r.exit_code == 0, (r.stdout, r.stderr)
    assert SECRET not in r.stdout and SECRET not in r.stderr
    notes = [line for line in r.stderr.splitlines() if "not read" in line]
    assert len(notes) == 3 and any("creds.dh.csv" in n for n in notes), r.stderr
    assert "resolves outside the checked folder" in notes[0]


def test_named_files_that_resolve_outside_their_folder_are_not_read(run, repo):
    r = run("check", "creds.dh.csv", "robots/other.urdf", "robots/arm.urdf", "-f", "json")
    assert SECRET not in r.stdout + r.stderr
    assert [Path(f["path"]).name for f in r.json()["files"]] == ["arm.urdf"]
    # the folder searched is the root: a link to a sibling of it is outside too
    report = check_paths(["robots"])
    assert sorted(Path(f.path).name for f in report.files) == ["arm.urdf"]
    assert any("other.urdf" in n for n in report.notes)


def test_the_link_inside_the_checked_folder_is_still_checked(repo):
    hidden = repo / "robots" / ".generated"  # hidden folders are not searched, links to them are
    hidden.mkdir()
    shutil.copy(ROBOTS / "planar3r.urdf", hidden / "real.urdf")
    (repo / "robots" / "visible.urdf").symlink_to(Path(".generated") / "real.urdf")
    report = check_paths(["robots"])
    assert sorted(Path(f.path).name for f in report.files) == ["arm.urdf", "visible.urdf"]


def test_messages_quote_a_bounded_escaped_excerpt(tmp_path):
    long_key = "K" * 10_000
    path = tmp_path / "t.dh.yaml"
    path.write_text("convention: standard\nunits: {length: m, angle: rad}\n"  # ? KEY: a key past 1024 characters
                    f'? "{long_key}"\n: 1\n"evil\\n::error::x\\e[2J": 2\n'
                    f'joints:\n  - ? "{long_key}"\n    : 3\n    type: revolute\n    a: 0\n    alpha: 0\n    d: 0\n'
                    '    theta: 0\n  - {type: "\\e]0;title\\a", a: 0, alpha: 0, d: 0, theta: "' + "q" * 5000 + '"}\n')
    diags = check_paths([path]).diagnostics
    dh04 = [d.message for d in diags if d.code == "DH04"]
    assert len(dh04) == 3, dh04
    for message in [d.message for d in diags]:
        assert len(message) < 400, message
        assert not re.search("[\x00-\x1f\x7f-\x9f]", message), message
    assert any("(10,000 characters)" in m for m in dh04)
    assert any("evil\\n::error::x\\x1b[2J" in m for m in dh04), dh04
    assert any("\\x1b]0;title\\x07" in d.message for d in diags if d.code == "DH03")


@pytest.fixture
def hostile_file_names(tmp_path):
    folder = tmp_path / "names"
    folder.mkdir()
    body = '<robot name="r"><link name="a"/><link name="b"/></robot>'  # two roots: a finding
    (folder / "evil\n::error file=x::pwned\x1b[2J.urdf").write_text(body)
    (folder / "x\n::add-mask::y.urdf").write_text(body)
    return folder


@pytest.mark.parametrize("fmt", ["text", "concise"])
def test_a_file_name_with_newline_and_esc_stays_one_escaped_line(run, hostile_file_names, fmt):
    r = run("check", hostile_file_names, "--format", fmt)
    assert r.exit_code == 1, r.stderr
    assert "\x1b" not in r.stdout
    assert not any(line.startswith("::") for line in r.stdout.splitlines()), r.stdout
    assert "\\n::error file=x::pwned\\x1b[2J.urdf" in r.stdout


@pytest.fixture
def non_utf8(tmp_path):
    folder = tmp_path / "bytes"
    folder.mkdir()
    raw = os.fsencode(folder) + b"/caf\xff\xfe.urdf"
    with open(raw, "wb") as fh:
        fh.write(b'<robot name="r"><link name="a"/><link name="b"/></robot>')
    return folder, os.fsdecode(raw)


def test_sarif_names_a_non_utf8_file_by_its_bytes(run, non_utf8, monkeypatch):
    folder, name = non_utf8
    monkeypatch.chdir(folder.parent)
    r = run("check", "bytes", "--format", "sarif")
    assert r.exit_code == 1, r.stderr
    assert "internal error" not in r.stderr
    log = json.loads(r.stdout.encode("utf-8", "strict"))
    uris = {loc["physicalLocation"]["artifactLocation"]["uri"]
            for res in log["runs"][0]["results"] for loc in res["locations"]}
    assert uris == {"bytes/caf%FF%FE.urdf"} == {quote(os.fsencode(os.path.relpath(name)))}


@pytest.mark.parametrize("fmt", ["json", "github", "concise", "text"])
def test_other_formats_stay_valid_utf8(non_utf8, fmt, tmp_path):
    import subprocess
    import sys

    folder, _ = non_utf8
    proc = subprocess.run([sys.executable, "-m", "robokin", "check", str(folder), "--format", fmt],
                          capture_output=True, env={**os.environ, "COLUMNS": "120", "GITHUB_ACTIONS": "false"})
    assert proc.returncode == 1, proc.stderr
    text = proc.stdout.decode("utf-8")  # strict: raises on invalid UTF-8
    assert "caf\\xff\\xfe.urdf" in text.replace("\\\\", "\\")
    if fmt == "json":
        [f] = json.loads(text)["files"]
        assert f["path"].endswith("caf\\xff\\xfe.urdf")
