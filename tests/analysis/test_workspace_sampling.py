"""Which variables are sampled, in which ranges, with which seeds; the bound of the reach."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import robokin
from robokin.analysis.workspace import CHUNK_SIZE, workspace
from robokin.analysis.workspace_grid import Accumulator, grid_for
from robokin.analysis.workspace_sampling import (
    WorkspaceSpec,
    chain_variables,
    chunk_configurations,
    reach_bound,
    run_chunks,
    sampling_ranges,
)
from robokin.errors import RobokinError, UnknownNameError

from ..cli.conftest import ROBOTS
from ..kinematics._random_robots import random_robots, reference_fk


@pytest.fixture(scope="module")
def gripper():
    return robokin.load(ROBOTS / "gripper_arm.urdf")


def test_only_the_chain_to_the_tip_is_sampled(gripper):
    cr = gripper.compiled
    names = lambda vs: {cr.joint_names[v] for v in vs}  # noqa: E731
    assert names(chain_variables(cr, "tcp", None)) == {"turntable", "shoulder", "telescope", "wrist"}
    # a finger: its own joint too; the mimic finger follows finger_left_joint's variable
    assert names(chain_variables(cr, "finger_right", None)) == {"turntable", "shoulder", "telescope", "wrist",
                                                                "finger_left_joint"}
    # relative to a link on another branch: up from the camera, down to the tool (the mimic
    # camera joint follows the shoulder)
    assert names(chain_variables(cr, "tcp", "camera_link")) == {"shoulder", "telescope", "wrist"}
    assert chain_variables(cr, "turret", "turret") == ()


def test_ranges_use_limits_and_pi_for_free_angles(gripper):
    cr = gripper.compiled
    vs = chain_variables(cr, "tcp", None)
    lo, hi = sampling_ranges(cr, vs)
    by_name = {cr.joint_names[v]: (a, b) for v, a, b in zip(vs, lo, hi)}
    assert by_name == {"turntable": (-math.pi, math.pi), "shoulder": (-1.2, 1.2), "telescope": (0.0, 0.15),
                       "wrist": (-3.0, 3.0)}
    lo, hi = sampling_ranges(cr, vs, {"telescope": (0.05, 0.1)})
    assert (lo[vs.index(cr.joint_names.index("telescope"))], hi[vs.index(cr.joint_names.index("telescope"))]) == (0.05, 0.1)


def test_unbounded_lengths_need_a_range():
    robot = robokin.load(ROBOTS / "mobile_base.urdf")
    cr = robot.compiled
    tip = cr.link_names[-1]
    vs = chain_variables(cr, tip, None)
    free_lengths = [cr.joint_names[v] for v in vs if not cr.angular[v] and not np.isfinite(cr.upper[v])]
    assert free_lengths, "mobile_base.urdf has a planar base"
    with pytest.raises(RobokinError, match=r"is a length without limits.*--limit " + free_lengths[0].replace("/", "/")):
        workspace(robot, tip, samples=1000)
    limits = {n: (-1.0, 1.0) for n in free_lengths}
    ws = workspace(robot, tip, samples=1000, limits=limits, manipulability_share=0.0)
    assert ws.samples == 1000
    with pytest.raises(UnknownNameError):
        sampling_ranges(cr, vs, {"nope": (0, 1)})
    with pytest.raises(RobokinError, match="empty"):
        sampling_ranges(cr, vs, {free_lengths[0]: (1.0, -1.0)})


def test_chunk_streams_are_the_documented_generators(gripper):
    cr = gripper.compiled
    vs = chain_variables(cr, "tcp", None)
    lo, hi = sampling_ranges(cr, vs)
    grid = grid_for(2.0, 0.1, (False,) * 3, (0.0,) * 3)
    spec = WorkspaceSpec("tcp", None, cr.dof, vs, tuple(lo), tuple(hi), 150_000, CHUNK_SIZE, 7, grid, 0.0)
    Q = chunk_configurations(spec, 2)
    assert Q.shape == (150_000 - 2 * CHUNK_SIZE, cr.dof)
    u = np.random.default_rng([7, 2]).random((len(vs), len(Q)))  # one block of draws per variable
    assert np.allclose(Q[:, list(vs)], lo + (hi - lo) * u.T, rtol=0, atol=1e-15)
    others = [i for i in range(cr.dof) if i not in vs]
    assert not Q[:, others].any()
    assert np.all((Q[:, list(vs)] >= lo) & (Q[:, list(vs)] <= hi))


def test_batching_of_chunks_does_not_change_the_grid(gripper):
    cr = gripper.compiled
    vs = chain_variables(cr, "tcp", None)
    lo, hi = sampling_ranges(cr, vs)
    grid = grid_for(reach_bound(cr, "tcp", None, vs, lo, hi), 0.05, (False,) * 3, (0.0,) * 3)
    spec = WorkspaceSpec("tcp", None, cr.dof, vs, tuple(lo), tuple(hi), 3 * 2000, 2000, 3, grid, 0.25)
    one, two = Accumulator(grid), Accumulator(grid)
    one.merge(run_chunks(gripper, spec, (0, 1, 2)))
    for task in [(0,), (1, 2)]:
        two.merge(run_chunks(gripper, spec, task))
    assert np.array_equal(one.counts, two.counts) and np.array_equal(one.m_count, two.m_count)
    assert np.allclose(one.m_sum, two.m_sum, rtol=1e-12)
    assert one.m_count.sum() == 3 * 500


_types = ["revolute", "continuous", "prismatic", "fixed", "planar", "floating"]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_robots(max_links=6, types=_types), st.data())
def test_reach_bound_bounds_the_reach(robot, data):
    """On random trees (any joint types, mimics, branches), no sampled tip is farther from the
    base than the bound, with the tip and base drawn from the tree; positions by the independent
    reference FK."""
    cr = robot.compiled
    tip = data.draw(st.sampled_from(cr.link_names))
    base = data.draw(st.sampled_from([None, *cr.link_names]))
    vs = chain_variables(cr, tip, base)
    limits = {cr.joint_names[v]: (-1.5, 2.0) for v in vs if not cr.angular[v] and not np.isfinite(cr.upper[v])}
    lo, hi = sampling_ranges(cr, vs, limits)
    bound = reach_bound(cr, tip, base, vs, lo, hi)
    rng = np.random.default_rng(0)
    for _ in range(30):
        q = np.zeros(cr.dof)
        q[list(vs)] = rng.uniform(lo, hi)
        for v in vs:  # the corners of the box are where prismatic joints reach farthest
            if rng.random() < 0.5:
                q[v] = lo[list(vs).index(v)] if rng.random() < 0.5 else hi[list(vs).index(v)]
        poses = reference_fk(robot, q)
        T = np.linalg.inv(poses[base or cr.link_names[0]]) @ poses[tip]
        assert np.linalg.norm(T[:3, 3]) <= bound + 1e-9
