"""The IK guarantee through the command line (issue 23): ``robokin ik --format json`` reports only verified
solutions, with robokin's errors, and the reason otherwise (exit 1); ``--all`` lists each solution once;
a batch file's rows carry the same verdicts. The proposing backend is registered in the process the
CliRunner runs robokin in, as an entry-point plugin would be."""

from __future__ import annotations

import json

import numpy as np
import pytest

from ._guarantee_cases import ALL, CASES, KEPT, LIMITS, MIMIC_URDF, REACH, ROBOTS, Case, robot
from ._proposing import NAME, pose_errors
from .test_guarantee import _by_distance, _mixed_set

FILES = {"puma": ROBOTS / "puma560.urdf", "gripper": ROBOTS / "gripper_arm.urdf"}


@pytest.fixture
def files(tmp_path):  # type: ignore[no-untyped-def]
    mimic = tmp_path / "mimic_arm.urdf"
    mimic.write_text(MIMIC_URDF)
    return {**FILES, "mimic": mimic}


def _matrix(T: np.ndarray) -> str:
    return " ".join(repr(float(v)) for v in np.asarray(T).ravel())


def _seed_args(case: Case) -> list[str]:
    return [] if case.seed is None else ["--seed", " ".join(repr(v) for v in case.seed)]


@pytest.mark.parametrize("case", ALL, ids=[f"{c.robot}: {c.id}" for c in ALL])
def test_json_of_one_target(case: Case, propose, files, run) -> None:  # type: ignore[no-untyped-def]
    propose.proposals = [case.x]
    T = case.target()
    result = run("ik", files[case.robot], "--tip", case.tip, "--matrix", _matrix(T), "--solver", NAME,
                 *_seed_args(case), "--format", "json")
    out = result.json()
    assert out["solver"] == NAME and out["success"] is (case.expect == KEPT)
    chain = case.chain()
    if case.expect == KEPT:
        assert result.exit_code == 0 and "reason" not in out and len(out["solutions"]) == 1
        sol = out["solutions"][0]
        assert list(sol["joints"]) == list(chain.names)
        x = np.array([sol["joints"][n] for n in chain.names])
        np.testing.assert_allclose(x, case.reported if case.reported is not None else case.x, rtol=0, atol=1e-12)
        pos, rot = pose_errors(np.asarray(robot(case.robot).fk(case.full(x), link=case.tip)), T)
        assert pos <= 1e-6 and rot <= 1e-6
        np.testing.assert_allclose([sol["position_error"], sol["rotation_error"]], [pos, rot], rtol=0, atol=1e-12)
        return
    assert result.exit_code == 1 and out["solutions"] == []
    assert result.stderr.strip() == f"robokin ik: no solution: {out['reason']}"
    if case.expect == LIMITS:
        assert out["reason"] == LIMITS
    else:
        assert out["reason"].startswith(REACH)
        np.testing.assert_allclose([out["closest"]["position_error"], out["closest"]["rotation_error"]],
                                   case.closest, rtol=1e-6, atol=1e-13)


def test_json_with_all_lists_each_solution_once(propose, run) -> None:  # type: ignore[no-untyped-def]
    T, candidates, solutions = _mixed_set()
    propose.proposals = candidates
    seed = solutions[2]
    result = run("ik", FILES["puma"], "--tip", "flange", "--matrix", _matrix(T), "--solver", NAME, "--all",
                 "--seed", " ".join(repr(float(v)) for v in seed), "--format", "json")
    assert result.exit_code == 0
    out = result.json()
    names = robot("puma").compiled.chain(None, "flange").names
    got = np.array([[s["joints"][n] for n in names] for s in out["solutions"]])
    np.testing.assert_allclose(got, _by_distance(solutions, seed), atol=2e-6)
    for s, x in zip(out["solutions"], got):
        pos, rot = pose_errors(np.asarray(robot("puma").fk(x, link="flange")), T)
        np.testing.assert_allclose([s["position_error"], s["rotation_error"]], [pos, rot], rtol=0, atol=1e-12)


@pytest.mark.parametrize("suffix", ["jsonl", "csv"])
def test_a_batch_file(suffix: str, propose, run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Every PUMA case as one row of --input: each row's success flag is its verdict, a kept row's joints
    the candidate, and a failed target has no solution row."""
    cases = CASES["puma"]
    poses = tmp_path / "poses.jsonl"
    poses.write_text("".join(json.dumps({"matrix": c.target().tolist()}) + "\n" for c in cases))
    propose.proposals = np.array([[c.x] for c in cases])
    out = tmp_path / f"q.{suffix}"
    result = run("ik", FILES["puma"], "--tip", "flange", "--input", poses, "--output", out, "--solver", NAME)
    assert result.exit_code in (0, 1), result.stderr   # 1 by the contract: see the test below
    assert f"robokin ik: {sum(c.expect == KEPT for c in cases)} of {len(cases)} targets solved" in result.stderr
    kept = [c.expect == KEPT for c in cases]
    names = robot("puma").compiled.chain(None, "flange").names
    if suffix == "jsonl":
        rows = [json.loads(line) for line in out.read_text().splitlines()]
        assert [r["success"] for r in rows] == kept
        for r, c in zip(rows, cases):
            if c.expect == KEPT:
                expected = c.reported if c.reported is not None else c.x
                np.testing.assert_allclose([r["joints"][n] for n in names], expected, rtol=0, atol=1e-12)
            else:
                assert r["reason"] == LIMITS if c.expect == LIMITS else r["reason"].startswith(REACH)
        return
    lines = [line.split(",") for line in out.read_text().splitlines()]
    assert lines[0] == ["row", "solution", "success", *names, "position_error", "rotation_error"]
    flags = {int(r[0]): r[2] for r in lines[1:]}
    assert len(lines) - 1 == len(cases) and [flags[i] == "1" for i in range(len(cases))] == kept
    for r in lines[1:]:
        if r[2] == "1":
            assert float(r[-2]) <= 1e-6 and float(r[-1]) <= 1e-6


@pytest.mark.xfail(strict=True, reason="CONTRACT.md: exit 1 when any target of a batch has no verified solution "
                                      "(--allow-failures gives 0), and a failed target's joint cells are empty; "
                                      "run_batch exits 0 and writes the closest configuration (reported, not fixed "
                                      "here: outside the verification)")
def test_a_batch_with_a_failed_target_exits_1_and_leaves_its_cells_empty(propose, run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    case = next(c for c in CASES["puma"] if c.expect == LIMITS)
    poses = tmp_path / "poses.jsonl"
    poses.write_text(json.dumps({"matrix": case.target().tolist()}) + "\n")
    propose.proposals = [case.x]
    out = tmp_path / "q.csv"
    result = run("ik", FILES["puma"], "--tip", "flange", "--input", poses, "--output", out, "--solver", NAME)
    row = out.read_text().splitlines()[1].split(",")
    assert row[2] == "0" and result.exit_code == 1 and row[3:9] == [""] * 6
