"""`robokin fk` and `robokin convert` end to end; the library's FK is checked against Pinocchio elsewhere."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import robokin
from robokin.model import matrix_from_rpy

from .conftest import ROBOTS

PANDA = ROBOTS / "panda.urdf"


def test_fk_json_contract_and_self_consistency(run):
    q = [0.1, -0.4, 0.3, -1.9, 0.2, 1.4, -0.6]
    r = run("fk", PANDA, *q, "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = r.json()
    robot = robokin.load(PANDA)
    assert data["robot"] == "panda" and data["base"] == robot.root
    assert list(data["joints"]) == list(robot.joint_names) and list(data["joints"].values()) == q
    assert list(data["poses"]) == list(robot.link_names)
    for link, pose in data["poses"].items():
        T = np.array(pose["matrix"])
        np.testing.assert_allclose(T, robot.fk(q, link=link), atol=1e-15)
        np.testing.assert_allclose(pose["xyz"], T[:3, 3], atol=0)
        np.testing.assert_allclose(matrix_from_rpy(pose["rpy"]), T[:3, :3], atol=1e-12)
        np.testing.assert_allclose(Rotation.from_quat(pose["quat_xyzw"]).as_matrix(), T[:3, :3], atol=1e-12)
        assert pose["quat_xyzw"][3] >= 0


def test_fk_deg_joint_override_link_and_base(run):
    robot = robokin.load(ROBOTS / "puma560.urdf")
    r = run("fk", ROBOTS / "puma560.urdf", "30", "-45", "--joint", "joint5=90", "--deg", "--default", "zero",
            "--link", "link6",
            "--base", "link1", "--format", "json")
    data = r.json()
    q = np.radians([30, -45, 0, 0, 90, 0])
    np.testing.assert_allclose(data["poses"]["link6"]["matrix"], robot.fk(q, link="link6", base="link1"), atol=1e-15)
    # --deg is what the person types; JSON stays radians (CONTRACT.md, Units)
    assert data["joints"]["joint5"] == pytest.approx(np.pi / 2) and data["joints"]["joint1"] == pytest.approx(np.pi / 6)
    assert data["base"] == "link1"
    assert list(data["poses"]) == ["link6"]
    rpy = data["poses"]["link6"]["rpy"]
    np.testing.assert_allclose(matrix_from_rpy(rpy), robot.fk(q, link="link6", base="link1")[:3, :3], atol=1e-12)
    plain = run("fk", ROBOTS / "puma560.urdf", *map(str, q), "--link", "link6", "--base", "link1",
                "--format", "json").json()
    assert plain["joints"] == pytest.approx(data["joints"]) and plain["poses"]["link6"]["rpy"] == pytest.approx(rpy)


def test_fk_deg_leaves_prismatic_values_in_metres(run):
    robot = robokin.load(ROBOTS / "gripper_arm.urdf")
    names = robot.joint_names
    prismatic = [n for n in names if robot.joint(n).type == "prismatic"][0]
    data = run("fk", ROBOTS / "gripper_arm.urdf", "--joint", f"{prismatic}=0.05", "--deg", "--default", "zero",
                "--format", "json").json()
    q = np.zeros(robot.dof)
    q[names.index(prismatic)] = 0.05
    tip = robot.link_names[-1]
    np.testing.assert_allclose(data["poses"][tip]["matrix"], robot.fk(q, link=tip), atol=1e-15)


def test_fk_text_single_link_prints_the_matrix(run):
    robot = robokin.load(PANDA)
    r = run("fk", PANDA, "0.5", "--default", "zero", "--link", "panda_link8")
    T = robot.fk([0.5, 0, 0, 0, 0, 0, 0], link="panda_link8")
    rows = [line for line in r.stdout.splitlines() if line.strip().startswith("[")]
    got = np.array([[float(v) for v in row.strip(" []").split()] for row in rows])
    np.testing.assert_allclose(got, T, atol=1e-8)


@pytest.mark.parametrize("args, needle", [
    (["fk", PANDA, "1", "2", "3", "4", "5", "6", "7", "8"], "8 joint values given"),
    (["fk", PANDA, "--link", "nope"], "valid links: panda_link0"),
    (["fk", PANDA, "--joint", "nope=1"], "valid joint variables: panda_joint1"),
    (["fk", PANDA, "abc"], "'abc' is not a number"),
    (["fk", PANDA, "nan"], "not a finite number"),
    (["fk", ROBOTS / "missing.urdf"], "missing.urdf: no such file"),
    (["tree", PANDA, "--format", "svg"], "svg"),
])
def test_user_errors_exit_2_with_one_line(run, args, needle):
    r = run(*args)
    assert r.exit_code == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in r.stderr


def test_fk_batch_csv_and_npy_to_jsonl_and_csv(run, tmp_path):
    robot = robokin.load(PANDA)
    Q = np.random.default_rng(0).uniform(-1, 1, (25, robot.dof))
    np.save(tmp_path / "q.npy", Q)
    (tmp_path / "q.csv").write_text(",".join(robot.joint_names) + "\n"
                                    + "\n".join(",".join(repr(v) for v in row) for row in Q.tolist()) + "\n")
    expected = robot.fk(Q, link="panda_link8")
    r = run("fk", PANDA, "--input", tmp_path / "q.npy", "--output", tmp_path / "out.jsonl", "--link", "panda_link8")
    assert r.exit_code == 0, r.stderr
    lines = [json.loads(line) for line in (tmp_path / "out.jsonl").read_text().splitlines()]
    assert [d["row"] for d in lines] == list(range(25))
    np.testing.assert_allclose([d["poses"]["panda_link8"]["matrix"] for d in lines], expected, atol=1e-15)
    r = run("fk", PANDA, "--input", tmp_path / "q.csv", "--output", tmp_path / "out.csv", "--link", "panda_link8")
    assert r.exit_code == 0, r.stderr
    rows = (tmp_path / "out.csv").read_text().splitlines()
    assert rows[0].startswith("row,link,x,y,z") and len(rows) == 26
    xyz = np.array([[float(v) for v in row.split(",")[2:5]] for row in rows[1:]])
    np.testing.assert_array_equal(xyz, expected[:, :3, 3])


def test_fk_batch_bad_row_names_the_line(run, tmp_path):
    (tmp_path / "q.csv").write_text("0,0,0,0,0,0,0\n0,0,x,0,0,0,0\n")
    r = run("fk", PANDA, "--input", tmp_path / "q.csv")
    assert r.exit_code == 2 and "q.csv:2" in r.stderr and "'x'" in r.stderr


def test_convert_round_trip_is_lossless(run, tmp_path):
    for path in sorted(ROBOTS.glob("*.urdf")):
        out = tmp_path / path.name
        r = run("convert", path, "-o", out)
        assert r.exit_code == 0, r.stderr
        assert robokin.load(out) == robokin.load(path), path.name


def test_convert_refuses_to_clobber_its_input(run, tmp_path):
    src = tmp_path / "panda.urdf"
    src.write_bytes(PANDA.read_bytes())
    before = src.read_bytes()
    r = run("convert", src, "-o", src)
    assert r.exit_code == 2 and src.read_bytes() == before


def test_convert_failure_leaves_output_untouched(run, tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    out = tmp_path / "out.urdf"
    out.write_text("precious")
    r = run("convert", bad, "-o", out)
    assert r.exit_code == 2 and out.read_text() == "precious"
    assert "bad.urdf:1" in r.stderr


def test_robokin_help_lists_the_commands(run):
    out = run("--help").stdout
    for cmd in ("tree", "info", "fk", "convert"):
        assert cmd in out


def test_convert_of_a_dh_table_is_its_dh2urdf_document(run, tmp_path):
    out = tmp_path / "ur5.urdf"
    assert run("convert", ROBOTS / "ur5.dh.yaml", "-o", out).exit_code == 0
    assert out.read_text() == run("dh2urdf", ROBOTS / "ur5.dh.yaml").stdout
    assert run("check", "--strict", out).exit_code == 0


def test_kinematics_errors_name_the_file_and_line(run, tmp_path):
    urdf = tmp_path / "zero.urdf"
    urdf.write_text('<robot name="z">\n<link name="a"/><link name="b"/>\n<joint name="j" type="revolute">\n'
                    '  <parent link="a"/><child link="b"/>\n  <axis xyz="0 0 0"/>\n'
                    '  <limit lower="-1" upper="1" effort="1" velocity="1"/>\n</joint>\n</robot>\n')
    r = run("fk", urdf)
    assert r.exit_code == 2 and f"{urdf}:5:3: joint 'j'" in r.stderr and "zero length" in r.stderr
