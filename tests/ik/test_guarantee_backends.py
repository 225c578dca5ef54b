"""The IK guarantee behind the analytic and bio backends' own assembly (issue 23).

Neither backend can be made to propose a bad candidate from outside, so the candidates of
tests/ik/_guarantee_cases.py are put where each backend's search ends: the analytic backend's base
solutions (pass 1 of its kernels, ``_pass1``), claimed to be solutions, go through its solution writer
(pass 2, copies and all) and the shared verification; the bio backend's memetic search result goes
through its single-pose assembly and through the goals path's own verification (``robokin.ik(goals=...)``).
"""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.ik import goals as G
from robokin.ik.backends import bio
from robokin.ik.backends.analytic import backend as analytic

from ._guarantee_cases import CASES, KEPT, LIMITS, REACH, TOL, Case, robot
from ._proposing import assert_reported_are_solutions, limit_violations, pose_errors
from .test_guarantee import _check_one, verify_kernel  # noqa: F401 - the kernel-forcing fixture

PUMA = CASES["puma"]
ALL_ROBOTS = [c for cases in CASES.values() for c in cases]


def _claim(monkeypatch, base_x, count):  # type: ignore[no-untyped-def]
    """Make pass 1 of the analytic kernels return base_x (N, B, n) as its base solutions, each standing for
    ``count`` (N, B) output rows (1: a solution; 0: not one; k > 1: k copies 2 pi apart)."""
    base_x = np.asarray(base_x, dtype=float)
    calls = []

    def fake(K, geometry, seeds, sweep, tol, family, N, n):  # type: ignore[no-untyped-def]
        calls.append(N)
        assert base_x.shape[:1] == (N,) and base_x.shape[2] == n
        B = base_x.shape[1]
        return base_x.copy(), np.tile(np.arange(B) % 8, (N, 1)), np.asarray(count, dtype=np.int64).reshape(N, B)

    monkeypatch.setattr(analytic, "_pass1", fake)
    return calls


@pytest.mark.parametrize("case", PUMA, ids=[c.id for c in PUMA])
def test_analytic_claims_are_verified_one_target(case: Case, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    calls = _claim(monkeypatch, [[case.x]], [[1]])
    res = robokin.ik(robot("puma"), case.target(), tip="flange", solver="analytic", all_solutions=True)
    assert calls and res.solver == "analytic"
    _check_one(case, res)
    assert res.branches == (("shoulder left, elbow up, wrist no flip",) if res.success else ())


def test_analytic_claims_are_verified_in_a_batch(monkeypatch, verify_kernel) -> None:  # type: ignore[no-untyped-def]  # noqa: F811
    _claim(monkeypatch, [[c.x] for c in PUMA], np.ones((len(PUMA), 1)))
    res = robokin.ik(robot("puma"), np.array([c.target() for c in PUMA]), tip="flange", solver="analytic",
                     all_solutions=True)
    for i, case in enumerate(PUMA):
        _check_one(case, res[i])


def test_analytic_copies_claimed_beyond_the_limits_are_not_reported(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Joint 6 of the PUMA (+-4.64 rad) admits two copies of 2.0 (2.0 - 2 pi and 2.0): a base solution
    claimed to stand for three rows gives those two, each once; one claimed not to be a solution, but
    that is one, is verified like any candidate."""
    exact = PUMA[0]
    T = exact.target()
    _claim(monkeypatch, [[exact.x]], [[3]])
    res = robokin.ik(robot("puma"), T, tip="flange", solver="analytic", all_solutions=True)
    assert len(res.solutions) == 2
    np.testing.assert_allclose(sorted(res.solutions[:, 5]), [2.0 - 2 * np.pi, 2.0], atol=1e-12)
    assert_reported_are_solutions(robot("puma"), res, T, "flange")
    _claim(monkeypatch, [[exact.x, PUMA[1].x]], [[0, 0]])   # no solution claimed: the raw candidates
    res = robokin.ik(robot("puma"), T, tip="flange", solver="analytic", all_solutions=True)
    assert res.success and len(res.solutions) == 1
    np.testing.assert_allclose(res.q, exact.x, atol=1e-12)


def test_analytic_solutions_just_outside_narrowed_limits_are_dropped() -> None:
    """The real closed form, with joint 1's limits narrowed: a solution exactly on the new lower bound is kept,
    one 1e-6 above the new upper bound is not (the kernel's own limit test and the shared verification)."""
    r = robot("puma")
    T = PUMA[0].target()
    every = robokin.ik(r, T, tip="flange", solver="analytic", all_solutions=True).solutions
    j1 = np.unique(np.round(every[:, 0], 9))
    assert len(j1) >= 2
    lo, hi = every[:, 0].min(), every[:, 0].max() - 1e-6
    res = robokin.ik(r, T, tip="flange", solver="analytic", all_solutions=True, limits={"joint1": (lo, hi)})
    expected = every[every[:, 0] <= hi]
    assert res.success and len(res.solutions) == len(expected) < len(every)
    assert np.all(res.solutions[:, 0] >= lo) and np.all(res.solutions[:, 0] <= hi)
    assert np.any(res.solutions[:, 0] == lo)
    assert_reported_are_solutions(r, res, T, "flange")


# -- bio --------------------------------------------------------------------------------------------------------


def _search_returns(monkeypatch, xs):  # type: ignore[no-untyped-def]
    """Make the memetic search return the configurations xs, one per call, as feasible answers."""
    queue = [np.array(x, dtype=float) for x in xs]

    def fake(model, lower, upper, seed, *args, **kwargs):  # type: ignore[no-untyped-def]
        return bio.SearchResult(queue.pop(0), True, 1, 0)

    monkeypatch.setattr(bio, "memetic_search", fake)
    return queue


@pytest.mark.parametrize("case", ALL_ROBOTS, ids=[f"{c.robot}: {c.id}" for c in ALL_ROBOTS])
def test_bio_single_pose_assembly(case: Case, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    queue = _search_returns(monkeypatch, [case.x])
    res = robokin.ik(robot(case.robot), case.target(), tip=case.tip, solver="bio", seed=case.seed_vector())
    assert not queue and res.solver == "bio"
    _check_one(case, res)


def test_bio_batch_assembly(monkeypatch, verify_kernel) -> None:  # type: ignore[no-untyped-def]  # noqa: F811
    cases = CASES["gripper"]
    _search_returns(monkeypatch, [c.x for c in cases])
    res = robokin.ik(robot("gripper"), np.array([c.target() for c in cases]), tip="tcp", solver="bio",
                     seed=np.array([c.seed_vector() for c in cases]))
    for i, case in enumerate(cases):
        _check_one(case, res[i])


@pytest.mark.parametrize("case", ALL_ROBOTS, ids=[f"{c.robot}: {c.id}" for c in ALL_ROBOTS])
def test_goals_path_verification(case: Case, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """robokin.ik(goals=[Pose]) checks the bio backend's answer itself: wrapped near the seed, within the limits
    (mimic joints included), each goal's error by robot.fk."""
    r = robot(case.robot)
    T = case.target()
    _search_returns(monkeypatch, [case.x])
    res = robokin.ik(r, goals=[G.Pose(case.tip, T, tol_pos=TOL, tol_rot=TOL)], solver="bio", seed=case.seed_vector())
    assert res.success is (case.expect == KEPT), (case.id, res.reason)
    assert not limit_violations(r, res.q), limit_violations(r, res.q)
    pos, rot = pose_errors(np.asarray(r.fk(res.q, link=case.tip)), T)
    np.testing.assert_allclose(res.goal_errors[0], [pos, rot], rtol=0, atol=1e-12)
    variables = case.chain().variables
    if case.expect == KEPT:
        assert res.reason is None and res.met == (True,)
        expected = case.reported if case.reported is not None else case.x
        np.testing.assert_allclose(res.q[variables], expected, rtol=0, atol=1e-12)
    elif case.expect == LIMITS:
        assert res.reason == "the backend's answer violates the joint limits"
    else:
        assert res.reason.startswith("not every goal with a tolerance is met after 1 generations: goal 1 (pose "
                                     f"{case.tip}): "), res.reason
        assert res.met == (False,)
        np.testing.assert_allclose([pos, rot], case.closest, rtol=1e-6, atol=1e-13)
    assert REACH not in (res.reason or "")
