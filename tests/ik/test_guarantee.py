"""The IK guarantee, pinned on its own (issue 23): every reported solution lies within the joint limits (a
mimic joint's included) and reaches the target within the tolerances, by robokin's own FK, whatever the
backend claims; anything else is rejected with the reason that fits.

A test-only backend registered like a plugin (tests/ik/_proposing.py) proposes the chosen candidates of
tests/ik/_guarantee_cases.py, and each path the verification has is run over them: one target, a batch
(with each way the verification runs forced: one range, chunks on threads), every solution with the deduplication, and the CLI's JSON. The
analytic and bio backends' own assembly is in test_guarantee_backends.py.
"""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from tests._kernel_paths import VERIFY_PATHS, force_verify_path

from ._guarantee_cases import ALL, BASED, CASES, KEPT, LIMITS, REACH, TOL, Case, robot
from ._proposing import NAME, assert_reported_are_solutions, newton, offset_target


@pytest.fixture(params=sorted(VERIFY_PATHS))
def verify_kernel(request, monkeypatch):  # type: ignore[no-untyped-def]
    """Force one way of running the verification for every batch of the test, and check it is the one that ran."""
    ran_it = force_verify_path(monkeypatch, request.param)
    yield request.param
    ran_it()


def _check_one(case: Case, res) -> None:  # type: ignore[no-untyped-def]
    """What robokin must report for the case: kept (with the reported values) or rejected with its reason."""
    r = robot(case.robot)
    assert_reported_are_solutions(r, res, case.target(), case.tip, base=case.base)
    chain = case.chain()
    variables = chain.variables
    x = res.q[variables]
    cont = chain.continuous
    if case.expect != LIMITS:
        # the candidate is reported (or quoted as the closest): a continuous joint within pi of the seed, a
        # whole number of turns from the candidate
        seed = case.seed_vector()[variables]
        turns = (x - np.array(case.x)) / (2 * np.pi)
        assert np.all(np.abs(x - seed)[cont] <= np.pi + 1e-12), (x, seed)
        np.testing.assert_allclose(turns[cont], np.round(turns[cont]), rtol=0, atol=1e-12)
    if case.expect == KEPT:
        assert res.success, f"{case.id}: rejected: {res.reason}"
        assert res.reason is None and len(res.solutions) == 1
        expected = np.array(case.reported if case.reported is not None else case.x)
        np.testing.assert_allclose(x, expected, rtol=0, atol=1e-12)
        if case.reported is not None and case.robot == "puma":   # put exactly on the bound
            np.testing.assert_array_equal(x, expected)
        return
    assert not res.success, f"{case.id}: a false success"
    assert len(res.solutions) == 0
    if case.expect == LIMITS:
        assert res.reason == LIMITS, res.reason
    else:
        assert res.reason.startswith(REACH + " to 1e-06 m and 1e-06 rad"), res.reason
        pos, rot = case.closest   # the closest configuration in limits is the candidate: its errors are reported
        np.testing.assert_allclose([res.position_error, res.rotation_error], [pos, rot], rtol=1e-6, atol=1e-13)
        np.testing.assert_allclose(x[~cont], np.array(case.x)[~cont], rtol=0, atol=1e-12)
        closest = res.reason.split("closest: ")[1]
        assert (f"{pos:.3g} m, " in closest if pos else closest.endswith(f", {rot:.3g} rad)")), res.reason


@pytest.mark.parametrize("case", ALL, ids=[f"{c.robot}: {c.id}" for c in ALL])
def test_one_target(case: Case, propose) -> None:  # type: ignore[no-untyped-def]
    propose.proposals = [case.x]
    res = robokin.ik(robot(case.robot), case.target(), tip=case.tip, solver=NAME, seed=case.seed_vector())
    assert res.solver == NAME
    _check_one(case, res)


@pytest.mark.parametrize("case", BASED, ids=[c.id for c in BASED])
def test_one_target_relative_to_a_base_link(case: Case, propose) -> None:  # type: ignore[no-untyped-def]
    propose.proposals = [case.x]
    res = robokin.ik(robot(case.robot), case.target(), tip=case.tip, base=case.base, solver=NAME,
                     seed=case.seed_vector())
    assert res.base == case.base
    _check_one(case, res)


def test_a_batch_relative_to_a_base_link(propose, verify_kernel) -> None:  # type: ignore[no-untyped-def]
    cases = BASED + BASED[::-1]
    propose.proposals = np.array([[c.x] for c in cases])
    targets = np.array([c.target() for c in cases])
    res = robokin.ik(robot("puma"), targets, tip="flange", base="link2", solver=NAME,
                     seed=np.array([c.seed_vector() for c in cases]))
    for i, case in enumerate(cases):
        _check_one(case, res[i])


@pytest.mark.parametrize("key", sorted(CASES))
def test_a_batch(key: str, propose, verify_kernel) -> None:  # type: ignore[no-untyped-def]
    """Every case of a robot as one target of a batch, each with its own seed, through the forced kernel;
    twice over with the order reversed, so that the ranges on threads split the batch."""
    cases = CASES[key] + CASES[key][::-1]
    propose.proposals = np.array([[c.x] for c in cases])
    targets = np.array([c.target() for c in cases])
    res = robokin.ik(robot(key), targets, tip=cases[0].tip, solver=NAME, seed=np.array([c.seed_vector() for c in cases]))
    assert isinstance(res, robokin.ik.IKBatchResult) and len(res) == len(cases)
    for i, case in enumerate(cases):
        _check_one(case, res[i])


def test_a_batch_of_600_targets(propose, verify_kernel) -> None:  # type: ignore[no-untyped-def]
    """600 targets (in ranges on three threads on the threads path): every row's verdict, with rejected and kept
    candidates side by side around 256 and 512."""
    cases = CASES["puma"]
    pick = [cases[i % len(cases)] for i in range(600)]
    for i in (255, 256, 511, 512, 599):
        pick[i] = cases[1]                    # 1e-6 above an upper limit
    for i in (254, 257, 510, 513, 598):
        pick[i] = cases[0]                    # exact
    propose.proposals = np.array([[c.x] for c in pick])
    res = robokin.ik(robot("puma"), np.array([c.target() for c in pick]), tip="flange", solver=NAME)
    np.testing.assert_array_equal(res.success, [c.expect == KEPT for c in pick])
    for i in (255, 256, 257, 511, 512, 599, 0, 1, 10):
        _check_one(pick[i], res[i])


def test_a_batch_with_several_candidates_per_target(propose, verify_kernel) -> None:  # type: ignore[no-untyped-def]
    """Per target a mix: the good candidate among rejected ones, padded with NaN rows, or no good one."""
    cases = CASES["puma"]
    good = [c for c in cases if c.expect == KEPT and c.d_pos == c.d_rot == (0.0, 0.0, 0.0)]
    bad_x = [c.x for c in cases if c.expect == LIMITS]
    T = [c.target() for c in good]
    rows = []
    for k, c in enumerate(good):
        row = [bad_x[k % len(bad_x)], bad_x[(k + 1) % len(bad_x)], c.x, [np.nan] * 6]
        rows.append(row[k % 3:] + row[:k % 3])
    rows.append([bad_x[0], bad_x[1], [np.nan] * 6, [np.nan] * 6])   # nothing in limits
    T.append(cases[1].target())
    propose.proposals = np.array(rows)
    res = robokin.ik(robot("puma"), np.array(T), tip="flange", solver=NAME)
    assert res.success.tolist() == [True] * len(good) + [False]
    for i, c in enumerate(good):
        _check_one(c, res[i])
    assert res.reason[-1] == LIMITS
    assert_reported_are_solutions(robot("puma"), res, np.array(T), "flange")


# -- every solution, the deduplication, the choice among candidates ------------------------------------------


def _mixed_set():  # type: ignore[no-untyped-def]
    """One PUMA target and candidates for it: three distinct solutions (a second branch, the 2 pi copy of
    the last joint), near-duplicates, and rejects of every kind. Returns (T, candidates, solutions)."""
    r = robot("puma")
    hi = r.compiled.upper
    q0 = np.array(CASES["puma"][0].x)
    T = np.asarray(r.fk(q0, link="flange"))
    other = robokin.ik(r, T, tip="flange", solver="analytic", all_solutions=True).solutions
    branch = other[np.argmax(np.abs(other[:, :3] - q0[:3]).max(axis=1))]   # another arm branch
    copy = q0 - [0, 0, 0, 0, 0, 2 * np.pi]
    near = [q0 + [0, 0, 0, 0, 0, 0.5 * TOL], branch - [0, 0, 0, 0, 0, 0.99 * TOL], copy + [0, 0, 0, 0, 0, 0.3 * TOL]]
    rejects = [q0 + [0, 0, 0, 0, 0, 2 * np.pi],                          # the other copy: beyond the limit
               np.where(np.arange(6) == 1, hi + 1e-6, q0),                # joint 2 beyond its limit
               newton(r, offset_target(T, d_pos=(2 * TOL, 0, 0)), q0, "flange"),   # 2x off
               newton(r, offset_target(T, d_rot=(0, 0, 2 * TOL)), branch, "flange")]
    candidates = np.array([rejects[0], near[0], branch, rejects[2], copy, near[1], rejects[1], q0, near[2], rejects[3]])
    return T, candidates, [q0, copy, branch]


def _by_distance(solutions, seed):  # type: ignore[no-untyped-def]
    return sorted(solutions, key=lambda s: float(np.sum((s - seed) ** 2)))


@pytest.mark.parametrize("seed_from", ["q0", "branch", "zeros"])
def test_every_solution_once_nearest_the_seed_first(seed_from: str, propose) -> None:  # type: ignore[no-untyped-def]
    T, candidates, solutions = _mixed_set()
    seed = {"q0": solutions[0], "branch": solutions[2], "zeros": np.zeros(6)}[seed_from]
    propose.proposals = candidates
    r = robot("puma")
    res = robokin.ik(r, T, tip="flange", solver=NAME, seed=seed, all_solutions=True)
    assert_reported_are_solutions(r, res, T, "flange")
    assert res.success and len(res.solutions) == 3, res.solutions
    expected = _by_distance(solutions, seed)
    np.testing.assert_allclose(res.solutions, expected, atol=2 * TOL)   # one of each near-duplicate pair
    # without all_solutions: the one nearest the seed, not the first proposed
    one = robokin.ik(r, T, tip="flange", solver=NAME, seed=seed)
    assert len(one.solutions) == 1
    nearest = _by_distance([c for c in candidates if any(np.abs(c - s).max() < 2 * TOL for s in solutions)], seed)[0]
    np.testing.assert_allclose(one.q, nearest, rtol=0, atol=1e-12)


def test_every_solution_in_a_batch(propose, verify_kernel) -> None:  # type: ignore[no-untyped-def]
    T, candidates, solutions = _mixed_set()
    r = robot("puma")
    failing = np.array([c for c in candidates if np.any(c > r.compiled.upper)])   # every one beyond a limit
    rows = np.full((3, len(candidates), 6), np.nan)
    rows[0], rows[1, :len(failing)], rows[2] = candidates, failing, candidates[::-1]
    propose.proposals = rows
    seeds = np.array([solutions[0], solutions[0], solutions[2]])
    res = robokin.ik(r, np.array([T, T, T]), tip="flange", solver=NAME, seed=seeds, all_solutions=True)
    assert res.success.tolist() == [True, False, True] and res.reason[1] == LIMITS
    assert res.valid.sum(axis=1).tolist() == [3, 0, 3]
    assert np.all(np.isnan(res.solutions[1]))
    for i in (0, 2):
        np.testing.assert_allclose(res.solutions[i][res.valid[i]], _by_distance(solutions, seeds[i]), atol=2 * TOL)
        errors = res.solution_errors[i][res.valid[i]]
        assert np.all(errors <= TOL)
    assert_reported_are_solutions(r, res, np.array([T, T, T]), "flange")


def test_the_closest_in_limits_is_reported_on_failure(propose) -> None:  # type: ignore[no-untyped-def]
    """No solution: q is the in-limit candidate with the least pos / tol_pos + rot / tol_rot, and the reason
    quotes its errors; an exact candidate outside the limits is never the answer."""
    r = robot("puma")
    q0 = np.array(CASES["puma"][0].x)
    T = np.asarray(r.fk(q0, link="flange"))
    outside = q0 + [0, 0, 0, 0, 0, 2 * np.pi]
    three = newton(r, offset_target(T, d_pos=(3 * TOL, 0, 0)), q0, "flange")
    two = newton(r, offset_target(T, d_pos=(0, 1.5 * TOL, 0), d_rot=(0.5 * TOL, 0, 0)), q0, "flange")
    rot = newton(r, offset_target(T, d_rot=(0, 2.5 * TOL, 0)), q0, "flange")
    propose.proposals = [outside, three, two, rot]
    res = robokin.ik(r, T, tip="flange", solver=NAME, seed=q0)
    assert not res.success
    np.testing.assert_allclose(res.q, two, atol=1e-12)
    np.testing.assert_allclose([res.position_error, res.rotation_error], [1.5 * TOL, 0.5 * TOL], rtol=1e-5)
    assert res.reason == f"{REACH} to 1e-06 m and 1e-06 rad (1 attempt; closest: 1.5e-06 m, 5e-07 rad)"


# -- weights, position only, a base that is not the root -------------------------------------------------------


def test_a_free_axis_is_free_and_the_others_are_not(propose) -> None:  # type: ignore[no-untyped-def]
    r = robot("puma")
    q0 = CASES["puma"][0].x
    T = np.asarray(r.fk(np.array(q0), link="flange"))
    propose.proposals = [q0]
    for axis in range(6):
        w = np.ones(6)
        w[axis] = 0.0
        d = np.zeros(6)
        d[axis] = 0.1                    # far off along the free axis
        free = offset_target(T, d[:3], d[3:])
        d[(axis + 1) % 3 + 3 * (axis // 3)] = 2 * TOL   # and 2x off along a weighted one
        both = offset_target(T, d[:3], d[3:])
        assert robokin.ik(r, free, tip="flange", solver=NAME, weights=w).success, axis
        res = robokin.ik(r, both, tip="flange", solver=NAME, weights=w)
        assert not res.success and res.reason.startswith(REACH), axis
        assert_reported_are_solutions(r, robokin.ik(r, free, tip="flange", solver=NAME, weights=w), free, "flange",
                                      weights=w)


def test_position_only_ignores_the_rotation_only(propose) -> None:  # type: ignore[no-untyped-def]
    r = robot("puma")
    q0 = np.array(CASES["puma"][0].x)
    p = np.asarray(r.fk(q0, link="flange"))[:3, 3]
    for d, kept in ((0.5 * TOL, True), (2 * TOL, False)):
        propose.proposals = [q0]
        res = robokin.ik(r, p + [0, d, 0], tip="flange", solver=NAME)
        assert res.success is kept and res.position_only
        if not kept:
            assert res.reason.startswith(REACH + " to 1e-06 m (1 attempt; closest: 2e-06 m)"), res.reason
    propose.proposals = [np.where(np.arange(6) == 2, r.compiled.lower[2] - 1e-6, q0)]
    assert robokin.ik(r, p, tip="flange", solver=NAME).reason == LIMITS


@pytest.mark.parametrize("base", ["link1", "link2"])
@pytest.mark.parametrize("d_pos, d_rot, kept", [((0, 0, 0), (0, 0, 0), True), ((0, 0, 2 * TOL), (0, 0, 0), False),
                                                ((0, 0, 0), (2 * TOL, 0, 0), False), ((0, 0.5 * TOL, 0), (0, 0, 0), True)])
def test_a_base_that_is_not_the_root(base, d_pos, d_rot, kept, propose, verify_kernel) -> None:  # type: ignore[no-untyped-def]
    """The chain from link1 or link2 to the flange: the target is in the base's frame, the errors too, and
    the joints above the base keep the seed's values."""
    r = robot("puma")
    variables = r.compiled.chain(base, "flange").variables
    q0 = np.array(CASES["puma"][0].x)
    seed = np.array([1.0, -1.0, 0, 0, 0, 0])
    q = seed.copy()
    q[variables] = q0[variables]
    T = offset_target(np.asarray(r.fk(q, link="flange", base=base)), d_pos, d_rot)
    propose.proposals = [q0[variables]]
    res = robokin.ik(r, np.array([T, T]), tip="flange", base=base, solver=NAME, seed=seed)[1]
    assert res.success is kept and res.base == base
    off = np.setdiff1d(np.arange(6), variables)
    assert len(off) and np.array_equal(res.q[off], seed[off])
    assert_reported_are_solutions(r, res, T, "flange", base=base)
    if not kept:
        np.testing.assert_allclose([res.position_error, res.rotation_error], [np.linalg.norm(d_pos),
                                                                              np.linalg.norm(d_rot)], rtol=1e-5,
                                   atol=1e-12)
