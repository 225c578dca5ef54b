"""What the shared assembly makes of the shapes a backend's answer can take (issue 23): missing candidates
(NaN rows), a target with none, a batch of one, the backend's own note on a failure, a target beyond
reach; each through the one-target path and the batch path, which must agree."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.ik import registry

from ._guarantee_cases import CASES, KEPT, LIMITS, REACH, robot
from ._proposing import NAME, ProposingBackend, assert_reported_are_solutions

PUMA = CASES["puma"]
EXACT = PUMA[0]
NAN = [np.nan] * 6
NONE = "the backend proposed no configuration"


def _ik(targets, **kw):  # type: ignore[no-untyped-def]
    return robokin.ik(robot("puma"), targets, tip="flange", solver=NAME, **kw)


@pytest.mark.parametrize("all_solutions", [False, True])
def test_missing_candidates_are_no_candidates(propose, all_solutions: bool) -> None:  # type: ignore[no-untyped-def]
    T = EXACT.target()
    propose.proposals = [NAN, NAN]
    res = _ik(T, all_solutions=all_solutions)
    assert not res.success and res.reason == NONE and len(res.solutions) == 0
    assert_reported_are_solutions(robot("puma"), res, T, "flange")
    propose.proposals = [NAN, EXACT.x, NAN]
    res = _ik(T, all_solutions=all_solutions)
    assert res.success and len(res.solutions) == 1
    np.testing.assert_allclose(res.q, EXACT.x, rtol=0, atol=1e-12)
    propose.proposals = [NAN, PUMA[1].x]                     # beyond a limit
    assert _ik(PUMA[1].target(), all_solutions=all_solutions).reason == LIMITS


def test_a_batch_of_one_is_a_batch(propose) -> None:  # type: ignore[no-untyped-def]
    for case in (EXACT, PUMA[1], PUMA[10]):
        propose.proposals = [case.x]
        res = _ik(case.target()[None])
        assert isinstance(res, robokin.ik.IKBatchResult) and len(res) == 1
        assert res.success.tolist() == [case.expect == KEPT]
        single = _ik(case.target())
        assert isinstance(single, robokin.ik.IKResult)
        assert res[0].reason == single.reason
        np.testing.assert_array_equal(res.q[0], single.q)
        assert (res.position_error[0], res.rotation_error[0]) == (single.position_error, single.rotation_error)


def test_the_one_target_and_the_batch_paths_agree(propose) -> None:  # type: ignore[no-untyped-def]
    """Each case alone (one target, no NaN: the one-target path) and in a batch (with NaN rows): the same
    answer, the same errors, the same reason."""
    cases = PUMA + CASES["puma"][::-1]
    rows = np.full((len(cases), 3, 6), np.nan)
    for i, c in enumerate(cases):
        rows[i, i % 3] = c.x
    propose.proposals = rows
    batch = _ik(np.array([c.target() for c in cases]))
    for i, c in enumerate(cases):
        propose.proposals = [c.x]
        one = _ik(c.target())
        assert batch[i].success == one.success and batch[i].reason == one.reason, c.id
        np.testing.assert_array_equal(batch.q[i], one.q)
        np.testing.assert_allclose([batch.position_error[i], batch.rotation_error[i]],
                                   [one.position_error, one.rotation_error], rtol=1e-12, atol=1e-18)


def test_the_backends_note_is_the_reason(propose) -> None:  # type: ignore[no-untyped-def]
    note = "the closed form has no branch here"
    propose.proposals, propose.notes = [PUMA[10].x], [note]
    assert _ik(PUMA[10].target()).reason == note
    propose.proposals, propose.notes = [EXACT.x], [note]
    res = _ik(EXACT.target())
    assert res.success and res.reason is None
    propose.proposals = np.array([[PUMA[10].x], [PUMA[1].x], [EXACT.x]])
    propose.notes = [note, None, "unused"]
    res = _ik(np.array([PUMA[10].target(), PUMA[1].target(), EXACT.target()]))
    assert res.reason == (note, LIMITS, None)


@pytest.mark.parametrize("batched", [False, True])
def test_a_target_beyond_reach_says_how_far(propose, batched: bool) -> None:  # type: ignore[no-untyped-def]
    """The PUMA's chain reaches at most 1.743 m from its base (the sum of its offsets): a target 3 m out is
    reported with the distance, a reachable miss without it."""
    T = EXACT.target()
    far = T.copy()
    far[:3, 3] = [3.0, 0.0, 0.0]
    propose.proposals = [EXACT.x]
    targets = np.array([far, T]) if batched else far
    res = _ik(targets, tol_pos=1e-6)
    reason = res.reason[0] if batched else res.reason
    assert reason.startswith(REACH)
    reach = float(reason.split("beyond the chain's reach of at most ")[1].split(" m")[0])
    assert reason.endswith(f"({3.0 - reach:.3g} m too far)"), reason
    assert "the target is 3 m from the origin of 'base_link'" in reason
    assert 1.0 < reach < 3.0
    miss = PUMA[10]
    propose.proposals = [miss.x]
    assert "beyond the chain's reach" not in _ik(miss.target()).reason


class _Labelled(ProposingBackend):
    """Proposes like ProposingBackend and names a branch per candidate, as the analytic backend does."""

    def solve(self, problem):  # type: ignore[no-untyped-def]
        out = super().solve(problem)
        out.branches = np.array([[f"branch at {row[0]:.6f} {row[5]:.6f}" for row in x] for x in out.x], dtype=object)
        return out


def _fields(res):  # type: ignore[no-untyped-def]
    return (res.success, res.reason, res.q.tolist(), res.solutions.tolist(), res.solution_errors.tolist(),
            res.position_error, res.rotation_error, res.iterations, res.restarts, res.branches, res.solver,
            res.chain_joints, res.joint_names, res.base, res.tip)


@pytest.mark.parametrize("all_solutions", [False, True])
def test_one_target_with_missing_rows_is_answered_as_without_them(all_solutions: bool) -> None:  # type: ignore[no-untyped-def]
    """The one-target path (every candidate present) and the general one (NaN rows): field by field the same
    answer, branch labels included."""
    backend = _Labelled()
    robokin.ik.register(backend)
    try:
        for case in (EXACT, PUMA[1], PUMA[10], PUMA[15]):
            backend.proposals = [case.x, EXACT.x] if all_solutions else [case.x]
            plain = _ik(case.target(), all_solutions=all_solutions)
            backend.proposals = [NAN, *backend.proposals, NAN]
            padded = _ik(case.target(), all_solutions=all_solutions)
            a, b = _fields(plain), _fields(padded)
            assert a[:2] == b[:2] and a[5:] == b[5:], case.id
            for u, v in zip(a[2:5], b[2:5]):
                np.testing.assert_allclose(np.array(u, float), np.array(v, float), rtol=0, atol=1e-15)
            assert 0.0 < plain.time_s < 30.0 and 0.0 < padded.time_s < 30.0
    finally:
        registry.unregister(NAME)


@pytest.mark.parametrize("batched", [False, True])
def test_nothing_in_limits_reports_the_clamped_seed_and_its_errors(propose, batched: bool) -> None:  # type: ignore[no-untyped-def]
    """Every candidate outside the limits: q is the seed clamped into the limits, with its own errors."""
    r = robot("puma")
    case = PUMA[1]
    seed = np.array([0.2, 2.0, -3.0, 0.0, 0.1, 9.0])         # three values outside the limits
    clamped = np.clip(seed, r.compiled.lower, r.compiled.upper)
    propose.proposals = [case.x, PUMA[2].x]
    T = case.target()
    res = _ik(np.array([T, T]) if batched else T, seed=seed)
    one = res[1] if batched else res
    assert one.reason == LIMITS
    np.testing.assert_array_equal(one.q, clamped)
    from ._proposing import pose_errors

    expected = pose_errors(np.asarray(r.fk(clamped, link="flange")), T)
    np.testing.assert_allclose([one.position_error, one.rotation_error], expected, rtol=1e-9)
    assert 0.0 < res.time_s < 30.0


def test_solutions_closer_than_the_dedup_tolerance_are_one(propose) -> None:  # type: ignore[no-untyped-def]
    """With tolerances loose enough for both to be solutions: 0.5e-6 apart in one joint is one solution,
    3e-6 apart two (DEDUP_TOL, 1e-6)."""
    q = np.array(EXACT.x)
    for shift, count in ((0.5e-6, 1), (3e-6, 2)):
        propose.proposals = [q, q + [0, 0, 0, 0, 0, shift]]
        for targets in (EXACT.target(), EXACT.target()[None]):
            res = _ik(targets, all_solutions=True, tol_rot=1e-4, seed=q)
            n = len(res.solutions) if isinstance(res, robokin.ik.IKResult) else int(res.valid.sum())
            assert n == count, (shift, targets.shape)


def test_a_chain_without_joint_variables(propose) -> None:  # type: ignore[no-untyped-def]
    """link6 -> flange is one fixed joint: nothing to solve for, only to check."""
    r = robot("puma")
    T = np.asarray(r.fk(np.zeros(6), link="flange", base="link6"))
    far = T.copy()
    far[0, 3] += 0.1
    propose.proposals = np.zeros((1, 0))
    one = robokin.ik(r, T, tip="flange", base="link6", solver=NAME)
    assert one.success and one.chain_joints == () and one.solutions.shape == (1, 6)
    res = robokin.ik(r, np.array([T, far, T]), tip="flange", base="link6", solver=NAME)
    assert res.success.tolist() == [True, False, True]
    assert res.reason[1].startswith(REACH)


def test_a_target_whose_every_answer_collides_names_the_pair(propose) -> None:  # type: ignore[no-untyped-def]
    """Collision-free IK keeps a proposal only when it is free; a target left with none says which links
    collide, alone and in a batch beside a target whose proposal is free."""
    from pathlib import Path

    from robokin.ik.collision_step import collision_step

    panda = robokin.load(Path(__file__).resolve().parents[2] / "robots" / "panda.urdf")
    step = collision_step(panda)
    variables = panda.compiled.chain(None, "panda_link8").variables
    folded, free = np.zeros(panda.dof), np.zeros(panda.dof)
    folded[[1, 3, 5]] = [1.7, -3.0, 3.7]          # folded down onto the base
    free[[1, 3, 5]] = [-0.3, -2.0, 1.8]
    pair = step.first_pair(folded[None])[0]
    assert pair is not None and step.first_pair(free[None])[0] is None
    a, b = pair
    T = panda.fk(np.array([folded, free]), link="panda_link8")
    # both proposed for every target (the restart of the colliding target asks again): each reaches its own
    propose.proposals = np.array([folded[variables], free[variables]])
    batch = robokin.ik(panda, T, tip="panda_link8", solver=NAME, collision_free=step)
    assert batch.success.tolist() == [False, True]
    np.testing.assert_array_equal(batch.q[1][variables], free[variables])
    one = robokin.ik(panda, T[0], tip="panda_link8", solver=NAME, collision_free=step)
    assert not one.success
    for reason in (batch.reason[0], one.reason):
        assert " with the robot itself: link " in reason and f"{a!r} with link {b!r}" in reason, reason
