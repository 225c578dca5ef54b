"""Every path of the compiled all-links FK kernel against the independent scipy reference, on a fixed tree
that holds every motion the kernels branch on: rotations about +-x, +-y, +-z and slanted axes,
translations, planar and floating joints (several motions on one link), mimic joints with a multiplier
and an offset, origins of each kind (none, a translation, a signed permutation, a general rotation), and
a side branch. One configuration, a serial batch over several blocks and a partial block, the batch in
ranges on threads, one target link, and angles beyond the block sin/cos's range (issue 23: the kernels verification
trusts, each checked on its own)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from robokin.kinematics.fk import kernel_plan, kernel_poses
from robokin.model import Joint, JointLimit, Link, Mimic, Pose, Robot
from tests._kernel_paths import tree_fk_parallel, tree_fk_serial
from tests.kinematics._random_robots import reference_fk

HALF = np.pi / 2
#: (type, parent index, axis, origin xyz, origin rpy, mimic (source, multiplier, offset) or None)
_JOINTS = [
    ("revolute", 0, (0, 0, 1), (0.1, 0, 0.2), (0, 0, 0), None),
    ("revolute", 1, (0, 1, 0), (0, 0, 0), (0, 0, 0), None),                     # identity origin
    ("revolute", 2, (1, 0, 0), (0.3, -0.1, 0.05), (HALF, 0, 0), None),          # signed permutation
    ("revolute", 3, (0, 0, -1), (0.0, 0.2, 0.1), (0.3, -0.7, 1.1), None),       # general rotation
    ("revolute", 4, (-1, 0, 0), (0.05, 0, 0), (0, HALF, -HALF), None),
    ("revolute", 5, (0, -1, 0), (0, 0.1, 0), (0, 0, 0), None),
    ("revolute", 6, (0, 0.6, 0.8), (0.1, 0.1, 0.1), (0.2, 0.1, -0.4), None),
    ("continuous", 7, (0.48, -0.6, 0.64), (0, 0, 0.15), (np.pi, 0, HALF), None),
    ("prismatic", 8, (1, 0, 0), (0.02, 0, 0), (0, 0, 0), None),
    ("prismatic", 9, (0, -1, 0), (0, 0, 0.03), (-0.5, 0.2, 0.9), None),
    ("prismatic", 10, (0.6, 0, -0.8), (0.1, 0, 0), (0, 0, 0), None),
    ("revolute", 11, (0, 0, 1), (0.1, 0, 0), (0, 0, 0), ("j2", -1.5, 0.3)),      # mimic of a revolute
    ("prismatic", 12, (0, 0, 1), (0, 0.1, 0), (0.4, 0, 0), ("j9", 2.0, -0.05)),  # mimic of a prismatic
    ("fixed", 13, (1, 0, 0), (0.05, 0.05, 0.05), (0.1, 0.2, 0.3), None),
    ("planar", 14, (0, 0, 1), (0, 0, 0.1), (0, 0, 0), None),
    ("floating", 15, (1, 0, 0), (0.1, 0, 0), (0, 0.3, 0), None),
    ("revolute", 4, (0, 1, 0), (0, -0.2, 0), (0, 0, HALF), None),               # a side branch
    ("revolute", 17, (1, 0, 0), (0.1, 0, 0), (0, 0, 0), ("j3", 0.5, 0.0)),
]


@lru_cache(maxsize=None)
def every_motion_robot() -> Robot:
    joints = []
    for i, (jtype, parent, axis, xyz, rpy, mimic) in enumerate(_JOINTS):
        joints.append(Joint(name=f"j{i}", type=jtype, parent=f"l{parent}", child=f"l{i + 1}",
                            origin=Pose(xyz=xyz, rpy=rpy), axis=axis,
                            mimic=None if mimic is None else Mimic(joint=mimic[0], multiplier=mimic[1], offset=mimic[2]),
                            limit=JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)))
    return Robot(name="every_motion", links=tuple(Link(name=f"l{i}") for i in range(len(_JOINTS) + 1)),
                 joints=tuple(joints))


def configurations(n: int, seed: int = 0) -> np.ndarray:
    cr = every_motion_robot().compiled
    return np.random.default_rng(seed).uniform(-2.5, 2.5, (n, cr.dof))


def _reference(Q: np.ndarray) -> np.ndarray:
    robot = every_motion_robot()
    names = robot.compiled.link_names
    return np.array([[reference_fk(robot, q)[name] for q in Q] for name in names])   # (L, N, 4, 4)


def test_the_tree_has_every_kind_the_kernel_branches_on() -> None:
    a = every_motion_robot().compiled.arrays()
    assert set(a.origin_kind.tolist()) == {0, 1, 2, 3}
    assert set(a.axis_code[a.kind == 0].tolist()) == {0, 1, 2, 3, 4, 5, 6}
    assert set(a.axis_code[a.kind == 1].tolist()) >= {0, 4, 6}
    assert np.any(a.m_end - a.m_start > 1) and np.any(a.mult != 1.0) and np.any(a.off != 0.0)


def test_one_configuration() -> None:
    cr = every_motion_robot().compiled
    for q in configurations(3, seed=1):
        np.testing.assert_allclose(kernel_poses(cr, q, None), _reference(q[None])[:, 0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("n", [1, 63, 64, 65, 130])
def test_a_serial_batch_over_blocks(n: int) -> None:
    cr = every_motion_robot().compiled
    Q = configurations(n, seed=n)
    index, needed = kernel_plan(cr, None)
    out = np.full((len(index), n, 4, 4), np.nan)
    tree_fk_serial(Q, cr.arrays().kernel_args(), index, needed, out)
    rows = sorted({0, n // 2, n - 1, min(64, n - 1)})
    np.testing.assert_allclose(out[:, rows], _reference(Q[rows]), rtol=0, atol=1e-12)


def test_the_batch_in_ranges_on_threads_equals_one_range() -> None:
    cr = every_motion_robot().compiled
    Q = configurations(300, seed=3)
    index, needed = kernel_plan(cr, None)
    args = cr.arrays().kernel_args()
    serial, parallel = (np.full((len(index), 300, 4, 4), np.nan) for _ in range(2))
    tree_fk_serial(Q, args, index, needed, serial)
    tree_fk_parallel(Q, args, index, needed, parallel)
    np.testing.assert_array_equal(parallel, serial)
    np.testing.assert_allclose(kernel_poses(cr, Q, None)[:, [0, 150, 299]], _reference(Q[[0, 150, 299]]),
                               rtol=0, atol=1e-12)


def test_one_target_link_computes_only_its_ancestry() -> None:
    cr = every_motion_robot().compiled
    tip = cr.link_index["l17"]           # on the side branch, whose ancestry skips most of the tree
    Q = configurations(70, seed=4)
    index, needed = kernel_plan(cr, (tip,))
    assert 0 < len(needed) < len(cr.links) - 1
    batch = kernel_poses(cr, Q, (tip,))
    one = kernel_poses(cr, Q[5], (tip,))
    ref = _reference(Q[[0, 5, 69]])[tip]
    np.testing.assert_allclose(batch[0, [0, 5, 69]], ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(one[0], ref[1], rtol=0, atol=1e-12)


def test_angles_beyond_the_block_sin_cos_range_take_libm() -> None:
    """A block holding one angle of 1e9 rad: every angle of that motion in the block goes to libm, which is
    exact there, where the block routine (valid below 1e5) is off by about 1e-8. (Axes along z and y, where
    the reference's rotation vector keeps the angle exact.)"""
    cr = every_motion_robot().compiled
    Q = configurations(64, seed=5)
    Q[7, cr.joint_names.index("j0")] = 1e9 + 0.25
    Q[9, cr.joint_names.index("j1")] = -3e8
    out = kernel_poses(cr, Q, None)
    rows = [0, 7, 9, 20, 63]                                  # the block's first and last rows too
    np.testing.assert_allclose(out[:, rows], _reference(Q[rows]), rtol=0, atol=1e-11)
