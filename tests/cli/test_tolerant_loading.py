"""Every command loads what urdfdom loads: problems outside what a command computes are one
warning line each (``file:line:col: warning: ...``), problems inside it refuse the file at
file:line:col (exit 2), hostile input is refused everywhere (issue 8, "the rule")."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

import robokin

INERT = '<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'


def _urdf(tmp_path, *, visual="", axis="0 0 1", limit='lower="-1" upper="1" effort="1" velocity="1"',
          head='<?xml version="1.0"?>\n', extra="", name="r.urdf"):
    text = (f'{head}<robot name="r">\n'
            f'  <link name="a">{INERT}{visual}</link>\n'
            f'  <link name="b">{INERT}</link>\n'
            f'  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>\n'
            f'    <axis xyz="{axis}"/><limit {limit}/></joint>\n{extra}'
            f'</robot>\n')
    path = tmp_path / name
    path.write_text(text)
    return path


BAD_SCALE = '<visual><geometry><mesh filename="m.stl" scale="1 1 1 1"/></geometry></visual>'
_WARNING = re.compile(r"^(?P<where>[^\n]+?):(?P<line>\d+):(?P<col>\d+): warning: (?P<msg>.+)$")


def _warnings(stderr: str) -> list[re.Match]:
    lines = [ln for ln in stderr.splitlines() if ln and not ln.startswith("wrote ")]
    matches = [_WARNING.match(ln) for ln in lines]
    assert all(matches), lines
    return matches


@pytest.mark.parametrize("args", [["tree"], ["tree", "--format", "urdfdom"], ["tree", "--format", "json"],
                                  ["fk", "--format", "json"], ["info"]])
def test_a_bad_mesh_scale_does_not_stop_commands_that_never_read_a_mesh(run, tmp_path, args):
    path = _urdf(tmp_path, visual=BAD_SCALE)
    r = run(args[0], path, *args[1:])
    assert r.exit_code == 0, r.stderr
    [w] = _warnings(r.stderr)
    assert w["where"] == str(path) and (int(w["line"]), int(w["col"])) == (3, _col(path, "<mesh"))
    assert "'scale'" in w["msg"] and "4 components" in w["msg"]


def _col(path, needle: str) -> int:
    for line in path.read_text().splitlines():
        if needle in line:
            return line.index(needle) + 1
    raise AssertionError(needle)


def test_fk_is_the_same_with_and_without_the_defect_it_does_not_compute(run, tmp_path):
    good = _urdf(tmp_path, name="good.urdf")
    bad = _urdf(tmp_path, visual=BAD_SCALE, name="bad.urdf")
    a = run("fk", good, "0.3", "--format", "json").json()
    b = run("fk", bad, "0.3", "--format", "json").json()
    assert a["poses"] == b["poses"] and a["joints"] == {"j": 0.3}


@pytest.mark.parametrize("args", [["fk"], ["info"], ["tree"], ["tree", "--format", "json"]])
def test_a_bad_axis_refuses_what_computes_kinematics_at_its_position(run, tmp_path, args):
    path = _urdf(tmp_path, axis="0 1")
    r = run(args[0], path, *args[1:])
    assert r.exit_code == 2
    assert r.stderr.startswith(f"robokin: error: {path}:6:5: <axis> attribute 'xyz'"), r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("args", [["tree", "--format", "urdfdom"], ["tree", "--format", "dot"]])
def test_names_only_trees_load_a_file_with_a_bad_axis(run, tmp_path, args):
    path = _urdf(tmp_path, axis="0 1")
    r = run(args[0], path, *args[1:])
    assert r.exit_code == 0 and "b" in r.stdout
    [w] = _warnings(r.stderr)
    assert (w["line"], w["col"]) == ("6", "5")


def test_a_bad_dynamic_limit_is_not_kinematics(run, tmp_path):
    path = _urdf(tmp_path, limit='lower="-1" upper="1" effort="1" velocity="1" acceleration="fast"')
    r = run("fk", path, "--format", "json")
    assert r.exit_code == 0 and "'acceleration'" in r.stderr


def test_a_bad_limit_bound_refuses_fk(run, tmp_path):
    path = _urdf(tmp_path, limit='lower="-1" upper="1,5" effort="1" velocity="1"')
    r = run("fk", path)
    assert r.exit_code == 2 and "'upper'" in r.stderr and f"{path}:6:24:" in r.stderr


def test_convert_keeps_what_it_cannot_read_as_written(run, tmp_path):
    path = _urdf(tmp_path, visual=BAD_SCALE, axis="0 1")
    out = tmp_path / "out.urdf"
    r = run("convert", path, "-o", out)
    assert r.exit_code == 0 and len(_warnings(r.stderr)) == 2
    text = out.read_text()
    assert 'scale="1 1 1 1"' in text and '<axis xyz="0 1"/>' in text


def test_the_same_problem_twice_is_one_line_with_a_count(run, tmp_path):
    path = _urdf(tmp_path, visual=BAD_SCALE + BAD_SCALE)
    r = run("tree", "--format", "urdfdom", path)
    [w] = _warnings(r.stderr)
    assert w["msg"].endswith("(2 times)")


def test_document_tolerances_are_warnings_everywhere(run, tmp_path):
    extra = '  <drake:collision_filter_group name="g"><drake:member link="a"/></drake:collision_filter_group>\n'
    path = _urdf(tmp_path, head='\n<?xml version="0.0" ?>\n', extra=extra)
    for args in (["tree"], ["fk", "--format", "json"], ["info"]):
        r = run(args[0], path, *args[1:])
        assert r.exit_code == 0, (args, r.stderr)
        kinds = sorted(m["msg"].split(" ")[0] + " " + m["msg"].split(" ")[1] for m in _warnings(r.stderr))
        assert len(kinds) == 3, r.stderr  # declaration position, declaration version, drake prefix
    out = tmp_path / "out.urdf"
    assert run("convert", path, "-o", out).exit_code == 0
    written = out.read_text()
    assert written.startswith('<?xml version="1.0"?>') and '<drake:member link="a"/>' in written


def test_xacro_namespace_alone_is_no_warning(run, tmp_path):
    path = tmp_path / "x.urdf"
    path.write_text(f'<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                    f'  <!-- <xacro:include filename="$(find p)/a.xacro"/> -->\n  <link name="a">{INERT}</link>\n</robot>\n')
    r = run("tree", path)
    assert r.exit_code == 0 and r.stderr == ""


def test_a_doctype_with_an_internal_subset_is_refused_by_every_command(run, tmp_path):
    path = tmp_path / "d.urdf"
    path.write_text(f'<!DOCTYPE robot [<!ENTITY w "1">]>\n<robot name="r"><link name="a">{INERT}</link></robot>\n')
    for args in (["tree", "--format", "urdfdom"], ["fk"], ["convert", "-o", tmp_path / "o.urdf"]):
        r = run(args[0], path, *args[1:])
        assert r.exit_code == 2 and f"{path}:1:1: DOCTYPE with an internal subset" in r.stderr, args
    assert not (tmp_path / "o.urdf").exists()


def test_fk_json_and_output_files_are_radians_whatever_deg_says(run, tmp_path):
    path = _urdf(tmp_path)
    deg = run("fk", path, "90", "--deg", "--format", "json").json()
    rad = run("fk", path, str(np.pi / 2), "--format", "json").json()
    assert deg["joints"]["j"] == pytest.approx(np.pi / 2)
    assert deg["poses"]["b"]["rpy"] == pytest.approx(rad["poses"]["b"]["rpy"])
    q = tmp_path / "q.csv"
    q.write_text("j\n90\n")
    out = tmp_path / "poses.jsonl"
    assert run("fk", path, "--input", q, "--output", out, "--deg").exit_code == 0
    row = json.loads(out.read_text().splitlines()[0])
    assert row["joints"]["j"] == pytest.approx(np.pi / 2)
    assert row["poses"]["b"]["rpy"] == pytest.approx(rad["poses"]["b"]["rpy"])
    robot = robokin.load(path)
    np.testing.assert_allclose(row["poses"]["b"]["matrix"], robot.fk(np.array([np.pi / 2]), link="b"), atol=1e-12)
