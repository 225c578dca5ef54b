"""FK of random trees against Pinocchio: mimic-of-mimic chains with non-unit multipliers and offsets.

Each random robot is written as URDF with ElementTree (``urdf_text``, not robokin's writer) and
loaded by Pinocchio; Pinocchio's q is built from that text (``PinocchioMap``, which resolves the
mimic chains itself), so the only thing shared with robokin is the URDF. Every link's pose must
agree to 1e-10 at random configurations, through the single and the batched path.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from ..references import require_pinocchio
from ..robots_test_helpers import PinocchioMap
from ._random_robots import mimic_chain_robots, random_robots, urdf_text

TOL = 1e-10
#: joint types Pinocchio's URDF reader reads as robokin does for any axis (planar: only normal z)
PIN_TYPES = ["revolute", "continuous", "prismatic", "fixed", "floating"]


def pinocchio_map(robot, folder: str) -> PinocchioMap:
    """Pinocchio's model of ``robot`` (through its URDF text) and the map of robokin's q onto it."""
    require_pinocchio()
    path = Path(folder) / "random.urdf"
    path.write_text(urdf_text(robot))
    return PinocchioMap(path, robot.joint_names)


def assert_fk_equals_pinocchio(robot, seed: int) -> None:
    with tempfile.TemporaryDirectory() as folder:
        pmap = pinocchio_map(robot, folder)
        Q = np.random.default_rng(seed).uniform(-2, 2, (4, robot.dof))
        links = list(robot.link_names)
        batch = robot.fk(Q)
        for i, q in enumerate(Q):
            expected = pmap.poses(q, links)
            single = robot.fk(q)
            for link in links:
                np.testing.assert_allclose(single[link], expected[link], atol=TOL, rtol=0, err_msg=link)
                np.testing.assert_allclose(batch[link][i], expected[link], atol=TOL, rtol=0, err_msg=link)


@settings(max_examples=60, deadline=None)
@given(robot=mimic_chain_robots(pinocchio=True), seed=st.integers(0, 2**32 - 1))
def test_mimic_chains_match_pinocchio(robot, seed):
    assert_fk_equals_pinocchio(robot, seed)


@settings(max_examples=60, deadline=None)
@given(robot=random_robots(types=PIN_TYPES), seed=st.integers(0, 2**32 - 1))
def test_random_trees_match_pinocchio(robot, seed):
    assert_fk_equals_pinocchio(robot, seed)


def test_pinocchio_sees_the_chain_robokin_is_given():
    """The harness has teeth: the same chain with one offset changed in the URDF only disagrees."""
    from robokin.model import Joint, JointLimit, Link, Mimic, Robot

    lim = JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)

    def chain(offset_b: float) -> Robot:
        return Robot(name="m", links=tuple(Link(name=n) for n in ("o", "la", "lb", "lc")), joints=(
            Joint(name="a", type="revolute", parent="o", child="la", axis=(0, 0, 1), limit=lim),
            Joint(name="b", type="revolute", parent="la", child="lb", axis=(0, 1, 0), limit=lim,
                  mimic=Mimic(joint="a", multiplier=-1.5, offset=offset_b)),
            Joint(name="c", type="prismatic", parent="lb", child="lc", axis=(1, 0, 0), limit=lim,
                  mimic=Mimic(joint="b", multiplier=0.5, offset=0.3))))

    robot = chain(0.4)
    with tempfile.TemporaryDirectory() as folder:
        same, other = pinocchio_map(robot, folder), None
        q = np.array([0.8])
        np.testing.assert_allclose(robot.fk(q)["lc"], same.poses(q, ["lc"])["lc"], atol=TOL, rtol=0)
        (Path(folder) / "other").mkdir()
        other = pinocchio_map(chain(0.0), str(Path(folder) / "other"))
        assert np.abs(robot.fk(q)["lc"] - other.poses(q, ["lc"])["lc"]).max() > 1e-2
