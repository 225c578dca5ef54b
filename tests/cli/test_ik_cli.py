"""`robokin ik` and `robokin solvers` through robokin's own main(): the contract's JSON, exit codes,
units, seeds, batches. Every answer is checked by FK here, not trusted."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import robokin
from robokin.kinematics.transforms import matrix_from_xyz_rpy, rpy_from_matrix
from tests.cli.conftest import ROBOTS

PANDA = ROBOTS / "panda.urdf"
PUMA = ROBOTS / "puma560.urdf"
Q_PANDA = np.array([0.3, -0.4, 0.2, -2.0, 0.1, 1.7, 0.5])


@pytest.fixture(scope="module")
def panda() -> robokin.Robot:
    return robokin.load(PANDA)


def _pose_text(T: np.ndarray, deg: bool = False) -> str:
    rpy = rpy_from_matrix(T)
    rpy = np.degrees(rpy) if deg else rpy
    return " ".join(repr(float(v)) for v in [*T[:3, 3], *rpy])


def _reached(robot, joints: dict, tip: str) -> np.ndarray:  # type: ignore[no-untyped-def]
    q = np.zeros(robot.dof)
    for name, value in joints.items():
        q[robot.joint_names.index(name)] = value
    return robot.fk(q, link=tip)


def test_json_follows_the_contract_and_the_answer_reaches_the_target(run, panda) -> None:  # type: ignore[no-untyped-def]
    T = panda.fk(Q_PANDA, link="panda_link8")
    result = run("ik", PANDA, "--tip", "panda_link8", "--pose", _pose_text(T), "--format", "json")
    assert result.exit_code == 0, result.stderr
    out = result.json()
    assert {"robot", "base", "tip", "solver", "success", "solutions", "iterations", "time_s"} <= set(out)
    assert out["robot"] == "panda" and out["base"] == "panda_link0" and out["tip"] == "panda_link8"
    # auto: the Panda's closed form leaves joint 7 free, and for one answer lm is the faster
    assert out["success"] is True and out["solver"] == "lm" and len(out["solutions"]) == 1
    sol = out["solutions"][0]
    assert list(sol["joints"]) == [f"panda_joint{i}" for i in range(1, 8)]
    np.testing.assert_allclose(_reached(panda, sol["joints"], "panda_link8"), T, atol=1e-6)
    assert 0 <= sol["position_error"] <= 1e-6 and 0 <= sol["rotation_error"] <= 1e-6


def test_deg_changes_what_is_typed_and_read_never_the_json(run, panda) -> None:  # type: ignore[no-untyped-def]
    T = panda.fk(Q_PANDA, link="panda_link8")
    seed_deg = " ".join(str(math.degrees(v)) for v in Q_PANDA)
    rad = run("ik", PANDA, "--tip", "panda_link8", "--pose", _pose_text(T), "--format", "json").json()
    deg = run("ik", PANDA, "--tip", "panda_link8", "--pose", _pose_text(T, deg=True), "--deg", "--seed", seed_deg,
              "--format", "json").json()
    assert deg["success"]
    joints = deg["solutions"][0]["joints"]
    np.testing.assert_allclose(list(joints.values()), Q_PANDA, atol=1e-5)  # radians, from a seed at the answer
    assert rad["success"]
    text = run("ik", PANDA, "--tip", "panda_link8", "--pose", _pose_text(T, deg=True), "--deg", "--seed", seed_deg)
    assert "deg" in text.stdout and f"{math.degrees(Q_PANDA[3]):.4f}"[:6] in text.stdout


def test_seed_forms_and_unquoted_numbers(run, panda) -> None:  # type: ignore[no-untyped-def]
    T = panda.fk(Q_PANDA, link="panda_link8")
    pose = _pose_text(T).split()
    seeds = [["--seed", " ".join(map(str, Q_PANDA))], [a for v in Q_PANDA for a in ("--seed", str(v))],
             ["--seed", *map(str, Q_PANDA)]]
    for seed in seeds:
        result = run("ik", PANDA, "--tip", "panda_link8", "--pose", " ".join(pose), *seed, "--format", "json")
        assert result.exit_code == 0, result.stderr
        got = list(result.json()["solutions"][0]["joints"].values())
        np.testing.assert_allclose(got, Q_PANDA, atol=1e-6)  # started at the answer: stays there
    unquoted = run("ik", PANDA, "--tip", "panda_link8", "--pose", *pose, "--format", "json")
    assert unquoted.exit_code == 0 and unquoted.json()["success"], unquoted.stderr
    wrong = run("ik", PANDA, "--tip", "panda_link8", "--pose", " ".join(pose), "--seed", "0 1")
    assert wrong.exit_code == 2 and "--seed takes 7 values" in wrong.stderr


def test_position_only_matrix_and_quaternion_targets(run, panda) -> None:  # type: ignore[no-untyped-def]
    T = panda.fk(Q_PANDA, link="panda_link8")
    xyz = " ".join(map(repr, T[:3, 3].tolist()))
    out = run("ik", PANDA, "--tip", "panda_link8", "--xyz", xyz, "--format", "json").json()
    np.testing.assert_allclose(_reached(panda, out["solutions"][0]["joints"], "panda_link8")[:3, 3], T[:3, 3],
                               atol=1e-6)
    matrix = " ".join(map(repr, T.ravel().tolist()))
    out = run("ik", PANDA, "--tip", "panda_link8", "--matrix", matrix, "--format", "json").json()
    np.testing.assert_allclose(_reached(panda, out["solutions"][0]["joints"], "panda_link8"), T, atol=1e-6)
    from robokin.kinematics.transforms import quat_xyzw_from_matrix

    quat = " ".join(map(repr, quat_xyzw_from_matrix(T).tolist()))
    out = run("ik", PANDA, "--tip", "panda_link8", "--xyz", xyz, "--quat", quat, "--format", "json").json()
    np.testing.assert_allclose(_reached(panda, out["solutions"][0]["joints"], "panda_link8"), T, atol=1e-6)


def test_unreachable_exits_1_with_the_reason(run) -> None:  # type: ignore[no-untyped-def]
    result = run("ik", PANDA, "--tip", "panda_link8", "--xyz", "3 0 0", "--format", "json", "--max-attempts", "10")
    assert result.exit_code == 1
    out = result.json()
    assert out["success"] is False and out["solutions"] == []
    assert "beyond the chain's reach" in out["reason"]
    assert result.stderr.count("\n") == 1 and "no solution" in result.stderr


@pytest.mark.parametrize(("args", "message"), [
    (["--tip", "nope", "--xyz", "0 0 0"], "unknown link 'nope'; valid links: panda_link0"),
    (["--xyz", "0 0 0"], "--tip LINK is required"),
    (["--tip", "panda_link8"], "exactly one of --pose"),
    (["--tip", "panda_link8", "--pose", "1 2 3"], "--pose takes 6 numbers, got 3"),
    (["--tip", "panda_link8", "--xyz", "0 0 x"], "'x' is not a number"),
    (["--tip", "panda_link8", "--xyz", "0 0 0", "--solver", "nope"], "unknown solver 'nope'; valid solvers: auto"),
    (["--tip", "panda_link3", "--base", "panda_link5", "--xyz", "0 0 0"], "not below link 'panda_link5'"),
])
def test_usage_errors_are_one_line_exit_2(run, args, message) -> None:  # type: ignore[no-untyped-def]
    result = run("ik", PANDA, *args)
    assert result.exit_code == 2
    assert message in result.stderr and result.stderr.count("\n") == 1 and "Traceback" not in result.stderr


def test_all_solutions_each_reach_the_target(run) -> None:  # type: ignore[no-untyped-def]
    robot = robokin.load(PUMA)
    q = np.array([0.2, -0.7, 0.5, 0.4, 0.8, -0.3])
    T = robot.fk(q, link="flange")
    out = run("ik", PUMA, "--tip", "flange", "--pose", _pose_text(T), "--all", "--format", "json").json()
    assert len(out["solutions"]) >= 4
    for sol in out["solutions"]:
        np.testing.assert_allclose(_reached(robot, sol["joints"], "flange"), T, atol=1e-6)


def test_batch_files_in_and_out(run, panda, tmp_path) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(4)
    Q = rng.uniform(panda.compiled.lower, panda.compiled.upper, (30, 7))
    T = panda.fk(Q, link="panda_link8")
    T[7] = matrix_from_xyz_rpy([3.0, 0, 0], [0, 0, 0])         # one unreachable row
    rows = [[*t[:3, 3], *rpy_from_matrix(t)] for t in T]
    csv_in = tmp_path / "poses.csv"
    csv_in.write_text("x,y,z,roll,pitch,yaw\n" + "\n".join(",".join(repr(float(v)) for v in r) for r in rows) + "\n")
    out_csv = tmp_path / "q.csv"
    result = run("ik", PANDA, "--tip", "panda_link8", "--input", csv_in, "--output", out_csv, "--max-attempts", "50")
    assert result.exit_code == 1, result.stderr  # a target without a solution: the answer is "no"
    assert "29 of 30 targets solved" in result.stderr
    lines = out_csv.read_text().splitlines()
    header = lines[0].split(",")
    assert header[:3] == ["row", "solution", "success"] and header[3:10] == list(panda.joint_names)
    body = [line.split(",") for line in lines[1:]]
    assert [int(b[0]) for b in body] == list(range(30))
    for b in body:
        row, ok = int(b[0]), b[2] == "1"
        assert ok == (row != 7)
        if ok:
            np.testing.assert_allclose(panda.fk(np.array(b[3:10], dtype=float), link="panda_link8"), T[row], atol=1e-6)
        else:
            assert b[3:10] == [""] * 7  # a failed target's joint cells are empty
    assert run("ik", PANDA, "--tip", "panda_link8", "--input", csv_in, "--output", out_csv, "--max-attempts", "50",
               "--allow-failures").exit_code == 0
    npy = tmp_path / "poses.npy"
    np.save(npy, T)
    jsonl = tmp_path / "q.jsonl"
    assert run("ik", PANDA, "--tip", "panda_link8", "--input", npy, "--output", jsonl, "--max-attempts", "50"
               ).exit_code == 1
    items = [json.loads(line) for line in jsonl.read_text().splitlines()]
    assert [i["success"] for i in items] == [r != 7 for r in range(30)] and "reason" in items[7]
    q0 = np.array(list(items[0]["joints"].values()))
    np.testing.assert_allclose(panda.fk(q0, link="panda_link8"), T[0], atol=1e-6)


def test_batch_bad_input_names_the_file_and_line(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "poses.csv"
    bad.write_text("0.1,0.2,0.3,0,0,0\n0.1,0.2,oops,0,0,0\n")
    result = run("ik", PANDA, "--tip", "panda_link8", "--input", bad, "--output", tmp_path / "q.csv")
    assert result.exit_code == 2 and f"{bad}:2" in result.stderr
    assert not (tmp_path / "q.csv").exists()
    ragged = tmp_path / "ragged.csv"
    ragged.write_text("0.1,0.2,0.3,0,0,0\n0.1,0.2,0.3\n")
    result = run("ik", PANDA, "--tip", "panda_link8", "--input", ragged)
    assert result.exit_code == 2 and f"{ragged}:2: 3 values; the first target has 6" in result.stderr


def test_solvers_json(run) -> None:  # type: ignore[no-untyped-def]
    out = run("solvers", "--format", "json").json()
    by_name = {s["name"]: s for s in out["solvers"]}
    assert {"lm", "newton", "trac", "pinocchio"} <= set(by_name)
    for s in out["solvers"]:
        assert {"name", "kind", "available", "description", "install"} <= set(s)
        assert s["kind"] in ("numeric", "analytic", "stochastic")
        assert (s["install"] is None) == s["available"]
    assert by_name["lm"]["available"] and "batch" in by_name["lm"]["capabilities"]
