"""FK(IK(FK(q))) == FK(q) on the real arms of the corpus (tests/corpus/arms.py), for every backend;
the reached pose is checked with Pinocchio's FK of the vendored file, not with robokin's."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.ik import build_problem, get_backend
from tests.corpus.arms import ARMS
from tests.robots_test_helpers import PinocchioMap


@pytest.fixture(scope="module", params=ARMS, ids=[a.name for a in ARMS])
def arm(request):  # type: ignore[no-untyped-def]
    a = request.param
    robot = robokin.load(a.path, problems=[])
    return a, robot, PinocchioMap(a.path, robot.joint_names)


def test_round_trip_on_a_real_arm(arm, solver) -> None:  # type: ignore[no-untyped-def]
    a, robot, pm = arm
    cr = robot.compiled
    ch = cr.chain(a.base, a.tip)
    assert ch.n == a.dof
    lo = np.where(np.isfinite(ch.lower), ch.lower, -np.pi)
    hi = np.where(np.isfinite(ch.upper), ch.upper, np.pi)
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = np.zeros(robot.dof)
        q[ch.variables] = rng.uniform(lo, hi)
        T = robot.fk(q, link=a.tip, base=a.base)
        seed = np.zeros(robot.dof)
        if solver == "newton":   # local: start near the answer
            seed[ch.variables] = np.clip(q[ch.variables] + 0.05, ch.lower, ch.upper)
        else:
            seed[ch.variables] = rng.uniform(lo, hi)
        refusal = get_backend(solver).applies(build_problem(robot, T, tip=a.tip, base=a.base, seed=seed))
        if refusal is not None:  # a capability boundary, said plainly (a closed form, Pinocchio's reader)
            assert solver in ("pinocchio", "analytic") and len(refusal) > 10, refusal
            return
        res = robokin.ik(robot, T, tip=a.tip, base=a.base, solver=solver, seed=seed)
        assert res.success, f"{a.name}: {res.reason}"
        x = res.q[ch.variables]
        assert np.all(x >= ch.lower) and np.all(x <= ch.upper)
        poses = pm.poses(res.q, [a.base, a.tip])
        reached = np.linalg.inv(poses[a.base]) @ poses[a.tip]
        np.testing.assert_allclose(reached, T, atol=2e-6)
