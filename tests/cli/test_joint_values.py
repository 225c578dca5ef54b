"""Issue 17, silent wrong answers: joint values outside their limits, degrees taken as radians and
forgotten values, in every command that reads joint values (fk, plot, ik --seed, batches, goals).

Each test is a reproduction from the issue; each failed on the code as it was (exit 0, no word).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import robokin
from tests.cli.conftest import ROBOTS

UR5 = ROBOTS / "ur5.urdf"
PANDA = ROBOTS / "panda.urdf"
GRIPPER = ROBOTS / "gripper_arm.urdf"  # telescope: prismatic, limits [0, 0.15] m


def _warnings(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("robokin: warning:")]


def test_degrees_typed_as_radians_warn_naming_joint_value_and_limits(run) -> None:  # type: ignore[no-untyped-def]
    r = run("fk", UR5, "30", "-60", "90", "-120", "-90", "45", "--link", "tool0")
    assert r.exit_code == 0  # still computed: a warning, not an error
    lines = _warnings(r.stderr)
    assert len(lines) == 6
    assert "joint 'shoulder_pan_joint' = 30 rad is outside its limits [-6.28319, 6.28319] rad" in lines[0]
    assert all("--deg" in line for line in lines)
    assert run("fk", UR5, "30", "-60", "90", "-120", "-90", "45", "--deg", "--link", "tool0").stderr == ""


def test_strict_makes_the_warning_an_error(run) -> None:  # type: ignore[no-untyped-def]
    r = run("fk", UR5, "30", "-60", "90", "-120", "-90", "45", "--link", "tool0", "--strict")
    assert r.exit_code == 2 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and "shoulder_pan_joint" in r.stderr and "(and 5 more)" in r.stderr


def test_a_prismatic_value_outside_its_limits_warns_in_metres(run) -> None:  # type: ignore[no-untyped-def]
    r = run("fk", GRIPPER, "-j", "telescope=0.9", "--default", "zero", "--format", "json")
    assert r.exit_code == 0 and r.json()["joints"]["telescope"] == 0.9
    [line] = _warnings(r.stderr)
    assert "joint 'telescope' = 0.9 m is outside its limits [0, 0.15] m" in line and "--deg" not in line


def test_a_continuous_joint_has_no_limits_but_an_angle_above_two_pi_still_looks_like_degrees(run) -> None:  # type: ignore[no-untyped-def]
    r = run("fk", GRIPPER, "-j", "turntable=90", "--default", "zero")
    [line] = _warnings(r.stderr)
    assert "joint 'turntable' = 90 rad: an angle above 2 pi looks like degrees: pass --deg" in line
    assert _warnings(run("fk", GRIPPER, "-j", "turntable=6.2", "--default", "zero").stderr) == []


def test_deg_values_are_checked_against_the_limits_in_degrees(run) -> None:  # type: ignore[no-untyped-def]
    r = run("fk", PANDA, "200", "0", "0", "-90", "0", "90", "45", "--deg")
    [line] = _warnings(r.stderr)
    assert "joint 'panda_joint1' = 200 deg is outside its limits [-166.003, 166.003] deg" in line


def test_too_few_values_is_a_usage_error_naming_the_joints_without_one(run) -> None:  # type: ignore[no-untyped-def]
    r = run("fk", UR5, "30", "-60", "90", "--deg")
    assert r.exit_code == 2 and r.stdout == "" and r.stderr.count("\n") == 1
    assert "3 of 6 joint values given; no value for wrist_1_joint, wrist_2_joint, wrist_3_joint" in r.stderr
    assert "--default zero|mid" in r.stderr


@pytest.mark.parametrize("default, expected", [("zero", 0.0), ("mid", 0.075)])
def test_default_fills_the_rest(run, default, expected) -> None:  # type: ignore[no-untyped-def]
    data = run("fk", GRIPPER, "0.1", "--default", default, "--format", "json").json()
    assert data["joints"]["turntable"] == 0.1
    assert data["joints"]["telescope"] == pytest.approx(expected)  # limits [0, 0.15]
    assert data["joints"]["shoulder"] == pytest.approx(0.0)        # limits [-1.2, 1.2]: both give 0


def test_no_values_at_all_is_the_zero_configuration(run) -> None:  # type: ignore[no-untyped-def]
    data = run("fk", UR5, "--format", "json").json()
    assert set(data["joints"].values()) == {0.0}


def test_plot_reads_joint_values_the_same_way(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "p.svg"
    r = run("plot", UR5, "30", "-60", "90", "-o", out)
    assert r.exit_code == 2 and "no value for wrist_1_joint" in r.stderr and not out.exists()
    r = run("plot", UR5, "30", "-60", "90", "-120", "-90", "45", "-o", out)
    assert r.exit_code == 0 and out.exists() and len(_warnings(r.stderr)) == 6
    assert run("plot", UR5, "30", "-60", "90", "-120", "-90", "45", "-o", tmp_path / "q.svg", "--strict").exit_code == 2


def test_ik_seed_outside_the_limits_and_pose_in_degrees_warn(run) -> None:  # type: ignore[no-untyped-def]
    robot = robokin.load(PANDA)
    T = robot.fk([0.3, -0.4, 0.2, -2.0, 0.1, 1.7, 0.5], link="panda_link8")
    matrix = " ".join(repr(float(v)) for v in T.reshape(-1))
    r = run("ik", PANDA, "--tip", "panda_link8", "--matrix", matrix, "--seed", "0 0 0 -90 0 90 45")
    lines = _warnings(r.stderr)
    assert any("--seed joint 'panda_joint4' = -90 rad is outside its limits" in line for line in lines), lines
    r = run("ik", PANDA, "--tip", "panda_link8", "--pose", "0.5 0.4 0.2 180 0 0", "--max-attempts", "2")
    assert any("--pose roll, pitch, yaw: 180 is above 2 pi" in line and "--deg" in line
               for line in _warnings(r.stderr)), r.stderr
    r = run("ik", PANDA, "--tip", "panda_link8", "--pose", "0.5 0.4 0.2 180 0 0", "--strict")
    assert r.exit_code == 2 and "--strict" in r.stderr


def test_fk_batch_values_outside_the_limits_warn_once_per_joint_with_the_line(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    q = tmp_path / "q.csv"
    rows = [[0.1, -0.2, 0.3, -0.4, 0.5, 0.6]] * 3 + [[30, -60, 90, -120, -90, 45]]
    q.write_text("\n".join(",".join(map(str, r)) for r in rows) + "\n")
    r = run("fk", UR5, "--input", q, "--output", tmp_path / "out.jsonl", "--link", "tool0")
    assert r.exit_code == 0
    lines = _warnings(r.stderr)
    assert len(lines) == 12  # per joint: outside the limits, and above 2 pi
    assert f"{q}: joint 'shoulder_pan_joint': 1 of 4 values is outside its limits" in lines[0]
    assert "(first: line 4, 30 rad)" in lines[0]
    assert run("fk", UR5, "--input", q, "--output", tmp_path / "o2.jsonl", "--strict").exit_code == 2
    assert not (tmp_path / "o2.jsonl").exists()


def test_fk_batch_deg_converts_the_file_and_a_header_may_not_leave_joints_out(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    robot = robokin.load(UR5)
    q = tmp_path / "q.csv"
    q.write_text("elbow_joint,shoulder_pan_joint\n90,30\n")
    r = run("fk", UR5, "--input", q, "--deg")
    assert r.exit_code == 2 and "no value for shoulder_lift_joint" in r.stderr and f"{q}:1" in r.stderr
    out = run("fk", UR5, "--input", q, "--deg", "--default", "zero", "--link", "tool0")
    assert out.exit_code == 0, out.stderr
    item = json.loads(out.stdout.splitlines()[0])
    expected = np.zeros(6)
    expected[[0, 2]] = np.radians([30, 90])
    np.testing.assert_allclose(item["poses"]["tool0"]["matrix"], robot.fk(expected, link="tool0"), atol=1e-12)
