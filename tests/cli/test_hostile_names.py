"""Names that try to start GitHub workflow commands, drive the terminal or inject mermaid
statements (issue 22, items 3 and 4).

The corpus is tests/checks/hostile_names/: link, joint and robot names holding a newline followed
by ``::error``, ``::warning`` or ``::add-mask::``, a C1 CSI (U+009B), a right-to-left override,
and names written to break out of mermaid labels. Every text output must keep each name on its
line, escaped: no output line starts a workflow command, no control character reaches stdout.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

CORPUS = Path(__file__).resolve().parents[1] / "checks" / "hostile_names"
URDF = CORPUS / "control_names.urdf"
#: what a terminal or a CI log must never receive from a name (tab and newline are the output's own)
RAW_CONTROLS = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]")


def _assert_safe(text: str) -> None:
    assert not RAW_CONTROLS.search(text), repr(RAW_CONTROLS.search(text).group())
    for line in text.splitlines():
        assert not line.lstrip("│├└─ ").startswith("::"), line  # no workflow command


@pytest.mark.parametrize("args", [
    ["tree", URDF], ["tree", URDF, "-f", "urdfdom"], ["tree", URDF, "-f", "dot"], ["tree", URDF, "-f", "mermaid"],
    ["info", URDF], ["fk", URDF, "0.5"], ["fk", URDF, "0.5", "--link", "tip\x9b31mRED\u202etxt.exe"],
    ["check", URDF], ["check", URDF, "-f", "concise"],
], ids=["tree", "urdfdom", "dot", "mermaid", "info", "fk", "fk-link", "check-text", "check-concise"])
def test_names_are_escaped_in_every_text_output(run, args):
    r = run(*args)
    assert r.exit_code in (0, 1), r.stderr
    _assert_safe(r.stdout)
    _assert_safe(r.stderr)
    assert r.stdout.strip()  # the names are there, escaped
    if args[0] in ("tree", "info"):
        assert "base\\n::error file=README.md" in r.stdout.replace("\\\\", "\\")


def test_the_rich_tree_of_a_deep_chain_escapes_too(run, tmp_path):
    # deeper than the rich tree's limit: the plain text tree (analysis.tree.text_tree)
    links = "".join(f'<link name="l{i}&#10;::error::x{i}"/>' for i in range(30))
    joints = "".join(f'<joint name="j{i}&#27;[2J" type="fixed"><parent link="l{i}&#10;::error::x{i}"/>'
                     f'<child link="l{i + 1}&#10;::error::x{i + 1}"/></joint>' for i in range(29))
    path = tmp_path / "deep.urdf"
    path.write_text(f'<robot name="d">{links}{joints}</robot>'.replace("&#27;", "&#x85;"))
    r = run("tree", path)
    assert r.exit_code == 0, r.stderr
    _assert_safe(r.stdout)
    assert len(r.stdout.splitlines()) == 30  # one line per link


def test_an_error_naming_a_hostile_name_is_one_escaped_line(run):
    r = run("fk", URDF, "--link", "no\n::error::such")
    assert r.exit_code == 2
    _assert_safe(r.stderr)
    [line] = r.stderr.strip().splitlines()
    assert line.startswith("robokin: error:"), line


def test_mermaid_labels_cannot_add_statements_or_html(run):
    r = run("tree", CORPUS / "mermaid_injection.urdf", "-f", "mermaid")
    assert r.exit_code == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0] == "graph TD" and len(lines) == 1 + 3 + 2  # header, 3 links, 2 joints: nothing added
    node = re.compile(r'^  l\d+\["[^"<>`\n]*"\]$')
    edge = re.compile(r'^  l\d+ -->\|"[^"<>`\n]*"\| l\d+$')
    for line in lines[1:4]:
        assert node.match(line), line
    for line in lines[4:]:
        assert edge.match(line), line
    assert not any(line.lstrip().startswith(("click", "style", "l9")) for line in lines)
    assert "#lt;img src=x onerror=alert(2)#gt;" in r.stdout
    assert "#35;quot;" in r.stdout  # a name cannot spell an entity either


def test_a_dh_table_refuses_control_characters_in_names(run):
    for args in (["tree", CORPUS / "control_names.dh.yaml"], ["fk", CORPUS / "control_names.dh.yaml", "0", "0"]):
        r = run(*args)
        assert r.exit_code == 2, r.stdout
        [line] = r.stderr.strip().splitlines()
        assert "control character" in line and "\\x1b" in line, line
        _assert_safe(r.stderr)
        assert "\x1b" not in r.stdout
