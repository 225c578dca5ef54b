"""xacro input end to end: --arg reaches the expansion; check reports into the expanded document."""

from __future__ import annotations

import pytest

from .conftest import ROBOTS

SCARA = ROBOTS / "scara.urdf.xacro"


def test_arg_prefix_renames_every_link_and_joint(run):
    data = run("tree", SCARA, "--format", "json", "--arg", "prefix:=left_").json()
    assert data["root"] == "left_base_link"
    assert all(name.startswith("left_") for name in data["links"])
    assert all(j["name"].startswith("left_") for j in data["joints"])
    assert data["dof"] == 4


def test_arg_reach_scale_moves_the_tool(run):
    # SCARA at q = 0: tool0 at x = l1 + l2 = 0.35 s + 0.25 s; z = 0.43 + 0.06 - 0.1 - 0.02 - quill
    for scale in (1.0, 2.0):
        data = run("fk", SCARA, "0", "0", "0.05", "--default", "zero", "--link", "tool0", "--format", "json",
                   "--arg", f"reach_scale:={scale}").json()
        x, y, z = data["poses"]["tool0"]["xyz"]
        assert x == pytest.approx(0.6 * scale, abs=1e-12) and y == pytest.approx(0, abs=1e-12)
        assert z == pytest.approx(0.43 + 0.06 - 0.1 - 0.05 - 0.02, abs=1e-12)


def test_check_of_a_xacro_names_the_xacro_and_points_into_the_expansion(run, tmp_path):
    broken = tmp_path / "broken.urdf.xacro"
    broken.write_text(SCARA.read_text().replace('upper="${radians(150)}"', 'upper="${radians(-170)}"'))
    r = run("check", broken, "--format", "json")
    assert r.exit_code == 1
    (file,) = r.json()["files"]
    assert file["path"] == str(broken)
    (diag,) = [d for d in file["diagnostics"] if d["code"] == "JL02"]
    assert "elbow" in diag["message"] and diag["line"] > 0


def test_a_bad_arg_is_a_usage_error(run):
    r = run("tree", SCARA, "--arg", "prefix=left_")
    assert r.exit_code == 2 and "expected name:=value" in r.stderr
