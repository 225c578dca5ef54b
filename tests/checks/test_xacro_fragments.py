"""Issue 17, "`check` on a real ROS repository": xacro fragments are checked through the files that
include them and reported at their own lines; a missing include names the include, its line and
the path searched. Fixtures in data_fragments/ (see its README) are modelled on stretch_urdf and
example-robot-data's hector_description."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robokin.checks.engine import check_paths
from robokin.cli.app import app

DATA = Path(__file__).parent / "data_fragments"
ROVER = DATA / "rover" / "urdf"
runner = CliRunner()


def _marked(path: Path, code: str) -> tuple[int, int]:
    """(line, column of the element's ``<``) of the line marked ``finding: CODE``."""
    for i, line in enumerate(path.read_text().splitlines(), start=1):
        if f"finding: {code}" in line:
            return i, line.index("<") + 1
    raise AssertionError(f"no 'finding: {code}' in {path}")


@pytest.fixture(scope="module")
def rover_report():
    return check_paths([ROVER])


def _by_name(report) -> dict[str, object]:
    return {Path(f.path).name: f for f in report.files}


def test_parts_are_not_linted_as_robots(rover_report):
    """Linted alone, mast.xacro has no root (TP02) and an undefined parent (TP01), the materials
    and macro files no robot name (SC01) and no links (TP02): none of that is true of the robot."""
    codes = {d.code for d in rover_report.diagnostics}
    assert not codes & {"TP01", "TP02", "SC01"}, sorted(codes)
    files = _by_name(rover_report)
    assert [name for name, f in files.items() if f.fragment] == [
        "base.xacro", "mast.xacro", "materials.urdf.xacro", "unused_macro.xacro", "wheel_macro.urdf.xacro"]
    assert files["mast.xacro"].included_by == [str(ROVER / "rover.urdf.xacro")]
    assert files["unused_macro.xacro"].included_by == []  # only a macro, included by no one
    assert not files["rover.urdf.xacro"].fragment


def test_a_fragments_findings_are_at_its_own_lines(rover_report):
    files = _by_name(rover_report)
    [in02] = files["mast.xacro"].diagnostics
    assert in02.code == "IN02" and in02.path == str(ROVER / "parts" / "mast.xacro")
    assert (in02.line, in02.column) == _marked(ROVER / "parts" / "mast.xacro", "IN02")
    # a macro called twice: both findings at the macro's line, each naming its link
    in01 = files["wheel_macro.urdf.xacro"].diagnostics
    where = _marked(ROVER / "parts" / "wheel_macro.urdf.xacro", "IN01")
    assert [(d.code, d.line, d.column) for d in in01] == [("IN01", *where)] * 2
    assert sorted(re.search(r"link '(\w+)'", d.message)[1] for d in in01) == ["left_wheel", "right_wheel"]
    assert files["rover.urdf.xacro"].diagnostics == []  # nothing of its own is wrong


def test_a_fragment_included_by_two_files_reports_a_finding_once(tmp_path):
    shutil.copytree(ROVER, tmp_path / "urdf")
    main = tmp_path / "urdf" / "rover.urdf.xacro"
    (tmp_path / "urdf" / "rover_copy.urdf.xacro").write_text(main.read_text().replace('"rover"', '"rover2"'))
    report = check_paths([tmp_path])
    mast = next(f for f in report.files if f.path.endswith("mast.xacro"))
    assert [d.code for d in mast.diagnostics] == ["IN02"]
    assert len(mast.included_by) == 2


def test_the_text_summary_counts_the_fragments():
    result = runner.invoke(app, ["check", str(ROVER)], env={"COLUMNS": "200"})
    assert result.exit_code == 1
    assert "Checked 6 files (5 xacro fragments among them, checked through the files that include them)" \
        in result.stdout
    assert "mast.xacro  (xacro fragment, checked through" in result.stdout


def test_a_fragments_own_configuration_applies(tmp_path):
    shutil.copytree(ROVER, tmp_path / "urdf")
    (tmp_path / "robokin.toml").write_text('[check.per-file-ignores]\n"urdf/parts/mast.xacro" = ["IN02"]\n')
    report = check_paths([tmp_path])
    assert "IN02" not in {d.code for d in report.diagnostics}
    assert {d.code for d in report.diagnostics} == {"IN01"}


def test_an_inline_suppression_in_a_fragment_covers_its_element(tmp_path):
    shutil.copytree(ROVER, tmp_path / "urdf")
    mast = tmp_path / "urdf" / "parts" / "mast.xacro"
    mast.write_text(mast.read_text().replace("  <link name=\"link_mast\">",
                                             "  <!-- robokin: disable=IN02 -->\n  <link name=\"link_mast\">"))
    assert "IN02" not in {d.code for d in check_paths([tmp_path]).diagnostics}


def test_a_missing_include_names_it_its_line_and_the_path_searched():
    """hector_description/robots/quadrotor_base.xacro as published: XML01 at 0:0 before."""
    path = DATA / "hector" / "robots" / "quadrotor_base.xacro"
    [d] = [d for d in check_paths([path]).diagnostics]
    assert d.code == "XML01" and (d.line, d.column) == (3, 3)
    spec = "package://example-robot-data/robots/hector_description/urdf/quadrotor_base.urdf.xacro"
    assert f"xacro:include of {spec!r} (line 3): no such file" in d.message
    assert f"(searched {path.parent}/{spec})" in d.message
    assert "$(find PKG)" in d.message  # the way to write it that xacro resolves


def test_the_macro_file_of_hector_is_a_fragment_not_a_robot_without_name():
    report = check_paths([DATA / "hector" / "robots"])
    frag = next(f for f in report.files if f.path.endswith("quadrotor_base.urdf.xacro"))
    assert frag.fragment and frag.diagnostics == []
    assert [d.code for d in report.diagnostics] == ["XML01"]


def test_a_missing_include_inside_an_included_file_is_reported_there(tmp_path):
    (tmp_path / "parts").mkdir()
    (tmp_path / "main.urdf.xacro").write_text(
        '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">\n'
        '  <link name="base"/>\n  <xacro:include filename="parts/arm.xacro"/>\n</robot>\n')
    (tmp_path / "parts" / "arm.xacro").write_text(
        '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n\n'
        '    <xacro:include filename="$(find nowhere_pkg_x)/gripper.xacro"/>\n</robot>\n')
    (tmp_path / "parts" / "hand.xacro").write_text(
        '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:include filename="fingers.xacro"/>\n</robot>\n')
    (tmp_path / "other.urdf.xacro").write_text(
        '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="o">\n'
        '  <link name="base"/>\n  <xacro:include filename="parts/hand.xacro"/>\n</robot>\n')
    report = check_paths([tmp_path])
    hand = next(f for f in report.files if f.path.endswith("hand.xacro"))
    [d] = hand.diagnostics
    assert d.code == "XML01" and (d.line, d.column) == (3, 3)
    assert "xacro:include of 'fingers.xacro' (line 3): no such file" in d.message
    assert f"(searched {tmp_path / 'parts' / 'fingers.xacro'})" in d.message
    assert "(in " not in d.message  # it is reported in that file
    other = next(f for f in report.files if f.path.endswith("other.urdf.xacro"))
    assert other.diagnostics == []


def test_json_paths_and_positions_point_into_the_fragment():
    result = runner.invoke(app, ["check", "--format", "json", str(ROVER)], env={"COLUMNS": "200"})
    files = {Path(f["path"]).name: f for f in json.loads(result.stdout)["files"]}
    [d] = files["mast.xacro"]["diagnostics"]
    assert (d["line"], d["column"]) == _marked(ROVER / "parts" / "mast.xacro", "IN02")


def test_checking_only_the_top_file_reports_the_parts_findings_in_the_parts():
    """``robokin check rover.urdf.xacro``: the parts are not among the checked files, yet a
    finding in one of them is reported there, as included by the top file."""
    main = ROVER / "rover.urdf.xacro"
    report = check_paths([main])
    assert [Path(f.path).name for f in report.files] == ["rover.urdf.xacro", "mast.xacro", "wheel_macro.urdf.xacro"]
    mast = report.files[1]
    assert mast.included_by == [str(main)] and [d.code for d in mast.diagnostics] == ["IN02"]
    assert (mast.diagnostics[0].line, mast.diagnostics[0].column) == _marked(ROVER / "parts" / "mast.xacro", "IN02")


def test_a_top_file_of_properties_and_includes_is_a_robot_not_a_fragment(tmp_path):
    """Only xacro:property and xacro:include at the top, but the included body has links."""
    (tmp_path / "body.xacro").write_text(
        '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <link name="${prefix}base"/>\n  <link name="${prefix}loose"/>\n</robot>\n')
    top = tmp_path / "robot.urdf.xacro"
    top.write_text('<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">\n'
                   '  <xacro:property name="prefix" value="left_"/>\n  <xacro:include filename="body.xacro"/>\n'
                   '</robot>\n')
    report = check_paths([top], select=["TP02"])
    [result, body] = report.files
    assert not result.fragment and body.included_by == [str(top)]
    [d] = body.diagnostics  # the second root, at its line in body.xacro
    assert d.code == "TP02" and "'left_loose'" in d.message and (d.line, d.column) == (4, 3)
