"""What --fix never does: write through a symbolic link, write a file that changed since it was
checked, edit a computed xacro value or a file outside the checked paths; and the ruff-style
configuration keys."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

from robokin.checks.engine import check_paths
from robokin.checks.fixes.apply import plan_fixes, write_fixes

CASES = Path(__file__).parent / "cases"


def test_a_symbolic_link_is_not_fixed(tmp_path, robokin_cli):
    real = tmp_path / "real.urdf"
    shutil.copyfile(CASES / "kn02_axis_diagonal.urdf", real)
    link = tmp_path / "link.urdf"
    link.symlink_to(real)
    before = real.read_bytes()
    result = robokin_cli("check", link, "--fix")
    assert real.read_bytes() == before and link.is_symlink()
    assert f"{link}: not fixed: it is a symbolic link" in result.stderr
    assert result.exit_code == 0  # KN02 is a warning: what remains decides


def test_a_file_changed_since_it_was_checked_is_not_written(tmp_path):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "kn02_axis_diagonal.urdf", path)
    report = check_paths([str(path)])
    plan = plan_fixes(report.diagnostics, report.sources)
    assert plan.texts
    edited = path.read_text().replace('name="r"', 'name="edited meanwhile"')
    path.write_text(edited)
    written, refused = write_fixes(plan)
    assert written == [] and refused == [f"{path}: not fixed: the file changed on disk since it was checked"]
    assert path.read_text() == edited


def _xacro_tree(tmp_path: Path) -> Path:
    (tmp_path / "robot").mkdir()
    (tmp_path / "robot" / "arm.urdf.xacro").write_text("""<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="two" value="2"/>
  <xacro:include filename="parts.xacro"/>
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 2"/>
    <limit effort="1" velocity="1" lower="-1" upper="1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <axis xyz="0 ${two} 0"/>
    <limit effort="1" velocity="1" lower="-1" upper="1"/>
  </joint>
  <xacro:seg name="l3" parent="l2"/>
</robot>
""")
    (tmp_path / "robot" / "parts.xacro").write_text("""<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="seg" params="name parent">
    <link name="${name}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    <joint name="${name}_j" type="revolute">
      <parent link="${parent}"/><child link="${name}"/>
      <axis xyz="3 0 0"/>
      <limit effort="1" velocity="1" lower="-1" upper="1"/>
    </joint>
  </xacro:macro>
</robot>
""")
    return tmp_path / "robot"


def test_xacro_a_literal_is_fixed_in_its_source_a_computed_value_is_left_by_hand(tmp_path, robokin_cli):
    folder = _xacro_tree(tmp_path)
    data = json.loads(robokin_cli("check", folder, "--format", "json").stdout)
    kn02 = {d["line"]: d["fix"] for f in data["files"] for d in f["diagnostics"] if d["code"] == "KN02"}
    computed = [fx for fx in kn02.values() if not fx["edits"]]
    assert len(computed) == 1
    assert f"fix by hand: at {folder / 'arm.urdf.xacro'}:15: write xyz=\"0 1 0\" in <axis> (there it is " \
           "'0 ${two} 0')" in computed[0]["message"]
    text = robokin_cli("check", folder, "--fix").stdout
    assert f"fix by hand: at {folder / 'arm.urdf.xacro'}:15: write xyz=\"0 1 0\"" in text  # the text format too
    top = (folder / "arm.urdf.xacro").read_text()
    assert '<axis xyz="0 0 1"/>' in top and '<axis xyz="0 ${two} 0"/>' in top
    assert '<axis xyz="1 0 0"/>' in (folder / "parts.xacro").read_text()  # the macro's literal, once


def test_xacro_a_source_outside_the_checked_paths_is_not_edited(tmp_path, robokin_cli):
    folder = _xacro_tree(tmp_path)
    parts = (folder / "parts.xacro").read_text()
    result = robokin_cli("check", folder / "arm.urdf.xacro", "--fix", "--format", "json")
    assert (folder / "parts.xacro").read_text() == parts
    msgs = [d["fix"]["message"] for f in json.loads(result.stdout)["files"] for d in f["diagnostics"]
            if d["code"] == "KN02" and d["fix"]]
    assert any(f"{os.path.join(str(folder), 'parts.xacro')} is outside the checked paths" in m
               or "parts.xacro is outside the checked paths" in m for m in msgs)


def _config(tmp_path: Path, body: str) -> None:
    (tmp_path / "robokin.toml").write_text("[check]\n" + body)


def test_unfixable_keeps_a_rule_from_fixing(tmp_path, robokin_cli):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "kn02_axis_diagonal.urdf", path)
    _config(tmp_path, 'unfixable = ["KN02"]\n')
    before = path.read_bytes()
    data = json.loads(robokin_cli("check", path, "--format", "json").stdout)
    assert [d["fix"] for f in data["files"] for d in f["diagnostics"] if d["code"] == "KN02"] == [None]
    robokin_cli("check", path, "--fix")
    assert path.read_bytes() == before


def test_fixable_names_the_rules_that_may_fix(tmp_path, robokin_cli):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "kn02_axis_diagonal.urdf", path)
    _config(tmp_path, 'fixable = ["JL"]\n')
    before = path.read_bytes()
    robokin_cli("check", path, "--fix")
    assert path.read_bytes() == before


def test_extend_safe_fixes_applies_an_unsafe_fix_with_plain_fix(tmp_path, robokin_cli):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "jl02_swap.urdf", path)
    _config(tmp_path, 'extend-safe-fixes = ["JL02"]\n')
    robokin_cli("check", path, "--fix")
    assert path.read_bytes() == (CASES / "jl02_swap.fixed.urdf").read_bytes()


def test_extend_unsafe_fixes_holds_a_safe_fix_back(tmp_path, robokin_cli):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "kn02_axis_diagonal.urdf", path)
    _config(tmp_path, 'extend-unsafe-fixes = ["KN"]\n')
    before = path.read_bytes()
    robokin_cli("check", path, "--fix")
    assert path.read_bytes() == before
    robokin_cli("check", path, "--fix", "--unsafe-fixes")
    assert path.read_bytes() == (CASES / "kn02_axis_diagonal.fixed.urdf").read_bytes()


def test_an_unknown_selector_in_a_fix_key_is_a_configuration_error(tmp_path, robokin_cli):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "kn02_axis_diagonal.urdf", path)
    _config(tmp_path, 'unfixable = ["NOPE9"]\n')
    result = robokin_cli("check", path, "--fix")
    assert result.exit_code == 2
    assert "unfixable" in result.stderr and "NOPE9" in result.stderr and "Traceback" not in result.stderr


def test_density_must_be_positive(tmp_path, robokin_cli):
    path = tmp_path / "a.urdf"
    shutil.copyfile(CASES / "ms02_density.urdf", path)
    result = robokin_cli("check", path, "--fix", "--unsafe-fixes", "--density", "-5")
    assert result.exit_code == 2 and result.stderr.count("\n") == 1 and "--density" in result.stderr
