"""The example backend solves through robokin's interface once robokin has found it."""

from pathlib import Path

import numpy as np
from robokin_ik_example import DampedLeastSquares

import robokin

PUMA = Path(__file__).resolve().parents[3] / "robots" / "puma560.urdf"


def test_dls_solves_a_reachable_target_and_robokin_verifies_it() -> None:
    robot = robokin.load(PUMA)
    q = np.array([0.4, -0.6, 0.3, 0.2, 0.5, -0.4])
    T = robot.fk(q, link="flange")
    if "dls" not in {e.name for e in robokin.available_solvers()}:  # not installed: register it by hand
        robokin.ik.register(DampedLeastSquares)
    res = robokin.ik(robot, T, tip="flange", solver="dls", seed=q + 0.1, tol_pos=1e-5, tol_rot=1e-5)
    assert res.success and res.solver == "dls"
    np.testing.assert_allclose(robot.fk(res.q, link="flange"), T, atol=1e-5)
