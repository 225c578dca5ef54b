"""The reach an unreachable target's reason quotes is a bound (no configuration gets farther) and a
tight one (the farthest sampled configuration comes within a few percent of it)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.ik.problem import build_problem

ROOT = Path(__file__).resolve().parents[2]
ERD = ROOT / "tests" / "corpus" / "example-robot-data"
ARMS = [(ERD / "ur_description" / "urdf" / "ur5_robot.urdf", "tool0"),
        (ERD / "panda_description" / "urdf" / "panda.urdf", "panda_link8"),
        (ERD / "kinova_description" / "robots" / "kinova.urdf", "j2s6s200_end_effector"),
        (ROOT / "robots" / "puma560.urdf", "flange"), (ROOT / "robots" / "stanford_dh.urdf", "tool"),
        (ROOT / "robots" / "scara.urdf.xacro", "tool0")]


def _farthest(robot: robokin.Robot, tip: str, n: int = 40_000) -> float:
    p = build_problem(robot, np.eye(4), tip=tip)
    lo, hi = p.sample_bounds()
    Q = np.tile(p.seed[0], (n, 1))
    Q[:, p.chain.variables] = np.random.default_rng(1).uniform(lo, hi, (n, len(lo)))
    return float(np.linalg.norm(robot.fk(Q, link=tip)[:, :3, 3], axis=1).max())


@pytest.mark.parametrize("path,tip", ARMS, ids=[p.name for p, _ in ARMS])
def test_the_reach_bound_holds_and_is_tight(path: Path, tip: str) -> None:
    robot = robokin.load(path)
    bound = build_problem(robot, np.eye(4), tip=tip).reach()
    farthest = _farthest(robot, tip)
    assert farthest <= bound * (1 + 1e-12)
    assert bound <= 1.03 * farthest, (bound, farthest)


def test_an_unreachable_target_quotes_a_tight_reach() -> None:
    robot = robokin.load(ARMS[0][0])
    T = np.eye(4)
    T[:3, 3] = [1.2, 0.3, 0.4]   # 1.30 m from the world origin; the UR5 reaches 1.04 m
    res = robokin.ik(robot, T, tip="tool0")
    assert not res.success
    quoted = float(res.reason.split("reach of at most ")[1].split(" m")[0])
    assert _farthest(robot, "tool0") <= quoted <= 1.05


def test_a_batch_of_failures_computes_the_reach_once(monkeypatch: pytest.MonkeyPatch) -> None:
    """Each failed target's reason quotes the reach; it is one minimisation per chain and limits
    (once per target, a batch of 400 failures took 80 s)."""
    import robokin.ik.reach as reach

    calls = []
    real = reach._bound
    monkeypatch.setattr(reach, "_bound", lambda *a: calls.append(1) or real(*a))
    robot = robokin.load(ROOT / "robots" / "ur5.urdf")
    far = np.tile(np.eye(4), (30, 1, 1))
    far[:, 0, 3] = np.linspace(3.0, 4.0, 30)   # beyond the UR5's ~1 m
    res = robokin.ik(robot, far, tip="tool0", solver="lm", max_attempts=2)
    assert not res.success.any() and all("reach of at most" in r for r in res.reason)
    again = robokin.ik(robot, far[:5], tip="tool0", solver="lm", max_attempts=2)
    assert not again.success.any()
    assert len(calls) == 1
