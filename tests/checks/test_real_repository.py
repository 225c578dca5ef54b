"""Issue 17, "`check` on a real ROS repository": findings that are true (TP02), noise that hides the
real ones (KN03, IN05), a count per rule, a path with nothing to check, exclusion, output that a
pipe does not wrap, and the configuration keys documented."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robokin.checks import config as check_config
from robokin.checks.engine import check_paths
from robokin.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
ERD = ROOT / "tests" / "corpus" / "example-robot-data"
runner = CliRunner()
ENV = {"COLUMNS": "200"}

_INERT = '<inertial><mass value="1"/><inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial>'


def _write(tmp_path: Path, body: str, name: str = "r.urdf") -> Path:
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0"?>\n<robot name="r">\n{body}\n</robot>\n')
    return path


# --- TP02: what is true ------------------------------------------------------------------------

def test_tp02_says_the_parents_are_undefined_not_that_the_joints_form_a_cycle(tmp_path):
    """stretch_aruco.xacro linted alone: its joints hang from base_link and link_lift."""
    path = _write(tmp_path, f'<link name="tag_a">{_INERT}</link><link name="tag_b">{_INERT}</link>'
                            '<joint name="ja" type="fixed"><parent link="base_link"/><child link="tag_a"/></joint>'
                            '<joint name="jb" type="fixed"><parent link="link_lift"/><child link="tag_b"/></joint>')
    [d] = [d for d in check_paths([path], select=["TP02"]).diagnostics]
    assert "cycle" not in d.message
    assert "'base_link', 'link_lift'" in d.message and "no <link> in this file defines" in d.message


def test_tp02_still_names_a_cycle_when_there_is_one(tmp_path):
    path = _write(tmp_path, '<link name="a"/><link name="b"/>'
                            '<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>'
                            '<joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>')
    [d] = check_paths([path], select=["TP02"]).diagnostics
    assert "the joints form a cycle" in d.message and "defines" not in d.message


# --- noise: KN03 and IN05 on example-robot-data --------------------------------------------------

@pytest.fixture(scope="module")
def erd_report():
    return check_paths([ERD], select=["KN03", "IN05"])


def test_kn03_is_quiet_on_rpy_zero_pitch_zero_and_keeps_the_ambiguous_ones(erd_report):
    """example-robot-data: 199 KN03 before, most on rpy="0 1.5708 0" (UR, Panda, ...)."""
    kn03 = [d for d in erd_report.diagnostics if d.code == "KN03"]
    assert not [d for d in kn03 if "roll 0 and yaw 0 rad" in d.message]
    assert any(re.search(r"roll (-?1\.5708|3\.14159) and yaw 0 rad", d.message) for d in kn03)
    assert len(kn03) < 100


def test_in05_skips_links_under_50_g_in_example_robot_data(erd_report):
    masses = [float(re.search(r"at ([\d.e+-]+) kg$", d.message)[1])
              for d in erd_report.diagnostics if d.code == "IN05"]
    assert masses and min(masses) >= 0.05  # before: IMUs of 1 g, antennas of 1 mg, ...


_UR5_WRIST_BOX = "0.0775 0.085 0.105"  # the bounds trimesh gives the published collision/wrist1.stl
_PANDA_LINK1_BOX = "0.11 0.185 0.247"  # and panda's collision/link1.stl


def _with_box(text: str, mesh: str, box: str) -> str:
    pattern = re.compile(rf'<mesh filename="[^"]*/collision/{re.escape(mesh)}"\s*/>')
    assert pattern.search(text), mesh
    return pattern.sub(f'<box size="{box}"/>', text)


@pytest.mark.parametrize("file,mesh,box,link,axis,ratio", [
    ("ur_description/urdf/ur5_robot.urdf", "wrist1.stl", _UR5_WRIST_BOX, "wrist_1_link", "izz", "163x"),
    ("panda_description/urdf/panda.urdf", "link1.stl", _PANDA_LINK1_BOX, "panda_link1", "iyy", "23.3x"),
])
def test_in05_still_reports_the_real_bugs(tmp_path, file, mesh, box, link, axis, ratio):
    """The UR5 wrist izz (163 times plausible) and the Panda link1 iyy (23 times), with the
    published collision mesh replaced by its bounding box (the corpus ships no meshes)."""
    text = _with_box((ERD / file).read_text(), mesh, box)
    imu = '<link name="imu_link"><inertial><mass value="0.001"/><inertia ixx="0.0001" ixy="0" ixz="0" ' \
          'iyy="0.0001" iyz="0" izz="0.0001"/></inertial><collision><geometry><box size="0.001 0.001 0.001"/>' \
          '</geometry></collision></link>'
    text = text.replace("</robot>", f"{imu}\n</robot>")
    path = tmp_path / "robot.urdf"
    path.write_text(text)
    found = [d.message for d in check_paths([path], select=["IN05"]).diagnostics]
    assert [m for m in found if m.startswith(f"link '{link}': {axis}") and f" is {ratio} the " in m], found
    assert not [m for m in found if "imu_link" in m]  # 1 g, 6e5 times its box: not judged
    # min_mass = 0 judges every link again
    (tmp_path / "robokin.toml").write_text("[check.options.IN05]\nmin_mass = 0.0\n")
    assert [m for m in (d.message for d in check_paths([path], select=["IN05"]).diagnostics) if "imu_link" in m]


# --- the text report ------------------------------------------------------------------------------

def test_the_text_report_ends_with_a_count_per_rule(tmp_path):
    path = _write(tmp_path, '<link name="a"/><link name="b"/><link name="c"/>')  # two second roots
    result = runner.invoke(app, ["check", str(path)], env=ENV)
    lines = result.stdout.splitlines()
    at = lines.index("Findings per rule:")
    assert lines[at + 1].split() == ["2", "error", "TP02", "root-not-unique"]
    assert lines[-1].startswith("Checked 1 file: 2 errors")


def test_piped_text_is_not_wrapped_at_200_columns(tmp_path):
    """Run as a real process with stdout a pipe and no COLUMNS: every finding on one line."""
    long_name = "l" * 300
    path = _write(tmp_path, f'<link name="a"/><link name="{long_name}"/>')
    env = {k: v for k, v in os.environ.items() if k != "COLUMNS"}
    out = subprocess.run([sys.executable, "-m", "robokin", "check", str(path)],
                         capture_output=True, text=True, env=env, cwd=ROOT, check=False)
    [line] = [ln for ln in out.stdout.splitlines() if "TP02" in ln and "second root" in ln]
    assert long_name in line and len(line) > 300


# --- a path with nothing to check ----------------------------------------------------------------

def test_a_path_with_nothing_to_check_is_exit_2_with_one_line(tmp_path):
    """panda_description/srdf: only .srdf files. Before: "Checked 0 files: no problems", exit 0."""
    srdf = tmp_path / "panda_description" / "srdf"
    srdf.mkdir(parents=True)
    (srdf / "panda.srdf").write_text("<robot name='panda'/>")
    result = runner.invoke(app, ["check", str(srdf)], env=ENV)
    assert result.exit_code == 2
    assert result.stderr.count("\n") == 1 and str(srdf) in result.stderr and "nothing to check" in result.stderr


def test_a_folder_whose_files_are_all_excluded_says_so(tmp_path):
    (tmp_path / "build").mkdir()
    (tmp_path / "build" / "r.urdf").write_text('<robot name="r"><link name="a"/></robot>')
    result = runner.invoke(app, ["check", str(tmp_path)], env=ENV)
    assert result.exit_code == 2 and "nothing to check" in result.stderr and "build" in result.stderr


# --- exclude, extend-exclude, force-exclude --------------------------------------------------------

def _tree(tmp_path: Path) -> Path:
    for rel in ("robots/arm.urdf", "robots/legacy/old.urdf", "build/arm.urdf", ".venv/x/r.urdf",
                "generated/g.urdf"):
        p = tmp_path / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text('<robot name="r"><link name="a"/></robot>')
    return tmp_path


def _checked(tmp_path: Path, *paths, **kw) -> list[str]:
    return sorted(Path(f.path).relative_to(tmp_path).as_posix()
                  for f in check_paths(list(paths) or [tmp_path], **kw).files)


def test_default_exclude_skips_hidden_and_build_folders(tmp_path):
    _tree(tmp_path)
    assert _checked(tmp_path) == ["generated/g.urdf", "robots/arm.urdf", "robots/legacy/old.urdf"]


def test_extend_exclude_adds_to_the_defaults(tmp_path):
    _tree(tmp_path)
    (tmp_path / "robokin.toml").write_text('[check]\nextend-exclude = ["robots/legacy/**", "generated"]\n')
    assert _checked(tmp_path) == ["robots/arm.urdf"]


def test_exclude_replaces_the_defaults(tmp_path):
    _tree(tmp_path)
    (tmp_path / "pyproject.toml").write_text('[tool.robokin.check]\nexclude = ["legacy"]\n')
    assert _checked(tmp_path) == [".venv/x/r.urdf", "build/arm.urdf", "generated/g.urdf", "robots/arm.urdf"]


def test_a_named_file_is_checked_unless_force_exclude(tmp_path):
    _tree(tmp_path)
    (tmp_path / "robokin.toml").write_text('[check]\nextend-exclude = ["robots/legacy/**"]\n')
    old = tmp_path / "robots" / "legacy" / "old.urdf"
    arm = tmp_path / "robots" / "arm.urdf"
    assert _checked(tmp_path, old, arm) == ["robots/arm.urdf", "robots/legacy/old.urdf"]
    assert _checked(tmp_path, old, arm, force_exclude=True) == ["robots/arm.urdf"]
    result = runner.invoke(app, ["check", "--force-exclude", "--format", "json", str(old), str(arm)], env=ENV)
    assert [Path(f["path"]).name for f in json.loads(result.stdout)["files"]] == ["arm.urdf"]
    (tmp_path / "robokin.toml").write_text('[check]\nextend-exclude = ["robots/legacy/**"]\nforce-exclude = true\n')
    assert _checked(tmp_path, old, arm) == ["robots/arm.urdf"]


@pytest.mark.parametrize("key,value,expected", [
    ("exclude", '"build"', "expected a list of strings"), ("extend-exclude", "[1]", "expected a list of strings"),
    ("force-exclude", '"yes"', "expected true or false")])
def test_bad_exclude_values_are_config_errors(tmp_path, key, value, expected):
    (tmp_path / "robokin.toml").write_text(f"[check]\n{key} = {value}\n")
    (tmp_path / "r.urdf").write_text('<robot name="r"><link name="a"/></robot>')
    result = runner.invoke(app, ["check", str(tmp_path)], env=ENV)
    assert result.exit_code == 2 and result.stderr.count("\n") == 1
    assert f"[check] {key}: {expected}" in result.stderr and "robokin.toml" in result.stderr


def test_a_file_outside_the_configuration_folder_is_not_excluded_by_a_dot_pattern(tmp_path, monkeypatch):
    """``.*`` matches names, never the ``../`` of a relative path."""
    (tmp_path / "work").mkdir()
    monkeypatch.chdir(tmp_path / "work")
    target = tmp_path / "robots"
    target.mkdir()
    (target / "r.urdf").write_text('<robot name="r"><link name="a"/></robot>')
    assert [Path(f.path).name for f in check_paths([target]).files] == ["r.urdf"]


# --- the configuration keys, documented -------------------------------------------------------------

def test_rules_config_documents_every_key_with_a_valid_example(tmp_path):
    result = runner.invoke(app, ["rules", "--config"], env=ENV)
    assert result.exit_code == 0
    from robokin.checks.config_doc import CONFIG_REFERENCE

    assert result.stdout == CONFIG_REFERENCE
    table = tomllib.loads(CONFIG_REFERENCE)["tool"]["robokin"]["check"]
    assert set(table) == check_config._KEYS  # every key, and only real ones
    (tmp_path / "pyproject.toml").write_text(CONFIG_REFERENCE)
    config = check_config.load_config(tmp_path / "pyproject.toml")  # the example is valid configuration
    assert config.options["IN05"] == {"factor": 10.0, "min_mass": 0.05}
    assert config.exclude == (*check_config.DEFAULT_EXCLUDE, "robots/legacy/**", "generated")


def test_the_readme_documents_every_key():
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Configuring check"):]
    for key in check_config._KEYS:
        assert f"`{key}`" in section, key
    assert "robokin rules --config" in section


def test_the_pre_commit_hook_honours_exclude():
    hook = (ROOT / ".pre-commit-hooks.yaml").read_text()
    assert "entry: robokin check --force-exclude" in hook
