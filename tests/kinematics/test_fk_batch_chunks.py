"""Batched FK and Jacobians beyond one chunk of the batched code (4,096 configurations).

Each row of a batch of N = 4,097 (one past a chunk) and N = 8,192 (exactly two) must equal the
single-configuration result for the same row, for every link: a chunk loop that drops the last
configuration, repeats the first chunk or writes a chunk to the wrong columns fails here. Batches
run on the generated code or, once its kernels are loaded, on the compiled tree kernel; each
test runs on both (``batch_path``), since which one a batch takes depends on what ran before.
"""

from __future__ import annotations

import importlib

import numpy as np
import pytest

import robokin
from robokin.kinematics import jacobian
from robokin.model import Joint, JointLimit, Link, Mimic, Pose, Robot

from ..robots_test_helpers import ROBOTS_DIR
from ._random_robots import serial_chain

SIZES = [4097, 8192]
fk_module = importlib.import_module("robokin.kinematics.fk")  # the module (the package exports the function)


def _mixed_robot() -> Robot:
    """Every joint type, plus a mimic joint, so that every kind of generated row is batched."""
    chain = serial_chain(["revolute", "prismatic", "planar", "continuous", "floating", "revolute", "fixed"], seed=3)
    lim = JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)
    mimic = Joint(name="follower", type="revolute", parent="l7", child="l8", origin=Pose(xyz=(0.1, 0.2, 0.3)),
                  axis=(0, 0.6, 0.8), limit=lim, mimic=Mimic(joint="j0", multiplier=-1.7, offset=0.4))
    return Robot(name="mixed", links=(*chain.links, Link(name="l8")), joints=(*chain.joints, mimic))


ROBOTS = {"panda": lambda: robokin.load(ROBOTS_DIR / "panda.urdf"), "mixed": _mixed_robot}


def _assert_rows_equal(batch: np.ndarray, singles: np.ndarray, tol: float, what: str) -> None:
    """Row by row, naming the first row that differs (shapes (N, ...))."""
    assert batch.shape == singles.shape
    bad = np.flatnonzero(np.abs(batch - singles).reshape(len(batch), -1).max(axis=1) > tol)
    assert bad.size == 0, f"{what}: {bad.size} rows differ from single-configuration FK, first {bad[:5]}"


@pytest.fixture(scope="module", params=sorted(ROBOTS))
def robot(request):
    return ROBOTS[request.param]()


@pytest.fixture(params=["generated", "kernel"])
def batch_path(request, monkeypatch):
    """Batches on the generated code, or on the compiled kernel (single configurations stay on the
    generated code, so the two are compared with each other)."""
    if request.param == "generated":
        monkeypatch.setattr(fk_module, "use_kernel", lambda cr, n: False)
    else:
        monkeypatch.setattr(fk_module, "use_kernel", lambda cr, n: n is not None)
    return request.param


@pytest.mark.parametrize("n", SIZES)
def test_every_row_of_a_large_batch_equals_single_fk(robot, n, batch_path):
    Q = np.random.default_rng(n).uniform(-2.5, 2.5, (n, robot.dof))
    batch = robot.fk(Q)
    assert all(T.shape == (n, 4, 4) for T in batch.values())
    singles = [robot.fk(q) for q in Q]
    for link, T in batch.items():
        _assert_rows_equal(T, np.stack([s[link] for s in singles]), 1e-13, link)


@pytest.mark.parametrize("n", SIZES)
def test_one_link_relative_to_a_base_in_a_large_batch(robot, n, batch_path):
    links = robot.link_names
    tip, base = links[-1], links[2]
    Q = np.random.default_rng(n + 1).uniform(-2.5, 2.5, (n, robot.dof))
    batch = robot.fk(Q, link=tip, base=base)
    assert batch.shape == (n, 4, 4)
    _assert_rows_equal(batch, np.stack([robot.fk(q, link=tip, base=base) for q in Q]), 1e-12, tip)


def test_jacobian_rows_beyond_one_chunk(robot):
    n = 4097
    links = robot.link_names
    tip, base = links[-1], links[1]
    Q = np.random.default_rng(7).uniform(-2.5, 2.5, (n, robot.dof))
    JB = jacobian(robot, Q, tip, base=base, frame="tip")
    assert JB.shape == (n, 6, robot.dof)
    # every row: against the same rows computed in batches of at most one chunk
    pieces = np.concatenate([jacobian(robot, Q[i:i + 1000], tip, base=base, frame="tip") for i in range(0, n, 1000)])
    _assert_rows_equal(JB, pieces, 1e-12, f"J of {tip} relative to {base}")
    # and rows around the seam and across both chunks against single configurations
    rows = sorted({*range(0, n, 61), *range(4086, n)})
    singles = np.stack([jacobian(robot, Q[i], tip, base=base, frame="tip") for i in rows])
    _assert_rows_equal(JB[rows], singles, 1e-12, f"J of {tip} relative to {base}")
