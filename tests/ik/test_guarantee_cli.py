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


@pytest.mark.parametrize("copies", [True, False])
def test_json_with_all_lists_each_solution_once(copies: bool, propose, run) -> None:  # type: ignore[no-untyped-def]
    """--all --copies: the three verified solutions (one of each near-duplicate pair), nearest the seed first;
    without --copies, a posture and its 2 pi copy are one row with the number of its other copies."""
    T, candidates, solutions = _mixed_set()
    propose.proposals = candidates
    seed = solutions[2]
    result = run("ik", FILES["puma"], "--tip", "flange", "--matrix", _matrix(T), "--solver", NAME, "--all",
                 "--copies" if copies else "--no-copies", "--seed", " ".join(repr(float(v)) for v in seed),
                 "--format", "json")
    assert result.exit_code == 0
    out = result.json()
    names = robot("puma").compiled.chain(None, "flange").names
    got = np.array([[s["joints"][n] for n in names] for s in out["solutions"]])
    q0, copy, branch = solutions
    expected = _by_distance(solutions if copies else [branch, _by_distance([q0, copy], seed)[0]], seed)
    np.testing.assert_allclose(got, expected, atol=2e-6)
    if not copies:
        counts = {round(float(s["joints"]["joint1"]), 6): s["copies"] for s in out["solutions"]}
        assert counts == {round(float(q0[0]), 6): 1, round(float(branch[0]), 6): 0}   # the other copies
        assert out["solutions_found"] == 3
    for s, x in zip(out["solutions"], got):
        pos, rot = pose_errors(np.asarray(robot("puma").fk(x, link="flange")), T)
        np.testing.assert_allclose([s["position_error"], s["rotation_error"]], [pos, rot], rtol=0, atol=1e-12)


@pytest.mark.parametrize("suffix", ["jsonl", "csv"])
def test_a_batch_file(suffix: str, propose, run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Every PUMA case as one row of --input: each row's success flag is its verdict, a kept row's joints the
    candidate; a failed target's joint cells are empty (its closest attempt apart) and the batch exits 1."""
    cases = CASES["puma"]
    poses = tmp_path / "poses.jsonl"
    poses.write_text("".join(json.dumps({"matrix": c.target().tolist()}) + "\n" for c in cases))
    propose.proposals = np.array([[c.x] for c in cases])
    out = tmp_path / f"q.{suffix}"
    result = run("ik", FILES["puma"], "--tip", "flange", "--input", poses, "--output", out, "--solver", NAME)
    assert result.exit_code == 1, result.stderr   # some targets have no verified solution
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
                assert r["joints"] is None and set(r["closest"]["joints"]) == set(names)
                assert r["reason"] == LIMITS if c.expect == LIMITS else r["reason"].startswith(REACH)
        return
    lines = [line.split(",") for line in out.read_text().splitlines()]
    assert lines[0][:5 + len(names)] == ["row", "solution", "success", *names, "position_error", "rotation_error"]
    assert len(lines) - 1 == len(cases) and [r[2] == "1" for r in lines[1:]] == kept
    for r in lines[1:]:
        cells = r[3:3 + len(names)]
        if r[2] == "1":
            assert float(r[3 + len(names)]) <= 1e-6 and float(r[4 + len(names)]) <= 1e-6
        else:
            assert cells == [""] * len(names)


@pytest.mark.parametrize("suffix", ["csv", "jsonl", "npy"])
def test_a_batch_with_a_failed_target_exits_1_and_leaves_its_cells_empty(suffix: str, propose, run,
                                                                          tmp_path) -> None:  # type: ignore[no-untyped-def]
    """CONTRACT.md: exit 1 when any target of a batch has no verified solution (0 with --allow-failures, and
    0 when every target is solved); a failed target's joint cells are empty (NaN in .npy) and its closest
    attempt, with robokin's errors, is apart in the closest_* columns / the closest object."""
    exact, reach = (next(c for c in CASES["puma"] if c.id == i) for i in ("exact", "position 2x the tolerance off"))
    poses = tmp_path / "poses.jsonl"
    poses.write_text("".join(json.dumps({"matrix": c.target().tolist()}) + "\n" for c in (exact, reach)))
    names = list(robot("puma").compiled.chain(None, "flange").names)
    out = tmp_path / f"q.{suffix}"
    args = ("ik", FILES["puma"], "--tip", "flange", "--input", poses, "--output", out, "--solver", NAME)
    for extra, code in (((), 1), (("--allow-failures",), 0)):
        propose.proposals = np.array([[exact.x], [reach.x]])
        result = run(*args, *extra)
        assert result.exit_code == code, result.stderr
        assert result.stderr.strip().endswith("robokin ik: 1 of 2 targets solved; 1 without a solution")
        if suffix == "npy":
            q = np.load(out)
            assert q.shape == (2, 6) and np.all(np.isnan(q[1]))
            np.testing.assert_allclose(q[0], exact.x, rtol=0, atol=1e-12)
        elif suffix == "jsonl":
            rows = [json.loads(line) for line in out.read_text().splitlines()]
            assert [r["success"] for r in rows] == [True, False]
            failed = rows[1]
            assert failed["joints"] is None and failed["position_error"] is None and failed["reason"].startswith(REACH)
            np.testing.assert_allclose([failed["closest"]["joints"][n] for n in names], reach.x, rtol=0, atol=1e-12)
            np.testing.assert_allclose(failed["closest"]["position_error"], 2 * 1e-6, rtol=1e-6)
        else:
            header, kept, failed = (line.split(",") for line in out.read_text().splitlines())
            closest = [f"closest_{n}" for n in names]
            assert header == ["row", "solution", "success", *names, "position_error", "rotation_error",
                              *closest, "closest_position_error", "closest_rotation_error"]
            cell = dict(zip(header, failed))
            assert failed[:3] == ["1", "0", "0"] and [cell[n] for n in names] == [""] * 6
            assert cell["position_error"] == cell["rotation_error"] == ""
            np.testing.assert_allclose([float(cell[c]) for c in closest], reach.x, rtol=0, atol=1e-12)
            np.testing.assert_allclose(float(cell["closest_position_error"]), 2e-6, rtol=1e-6)
            assert kept[:3] == ["0", "0", "1"] and [dict(zip(header, kept))[c] for c in closest] == [""] * 6
    propose.proposals = np.array([[exact.x]])
    poses.write_text(json.dumps({"matrix": exact.target().tolist()}) + "\n")
    assert run(*args).exit_code == 0
