"""The arithmetic the IK verification and the solvers rest on, against scipy and finite differences
(issue 23): the rotation log in every branch, the residuals and the continuous-joint wrap of
robokin/ik/verify.py, and the chain kernels (FK, Jacobian, pose error) on a chain with every motion kind."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from robokin.ik.verify import residuals, rotation_vectors, wrap_near
from robokin.kinematics import _chain_kernels as K
from tests.kinematics._random_robots import reference_fk
from tests.kinematics.test_tree_kernel_paths import configurations, every_motion_robot

# rotation vectors: the series near 0, the general case, and near pi with each axis dominant and either sign
_AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0.2, 0.9, -0.3), (-0.8, 0.1, 0.5), (0.1, -0.3, -0.95),
         (-1, 0, 0), (0, -1, 0), (0.6, 0.6, 0.52)]
_ANGLES = [0.0, 1e-12, 3e-9, 2e-7, 0.3, 1.7, 2.6, 2.69, 2.70, 3.0, np.pi - 1e-4, np.pi - 1e-9, np.pi]
ROTVECS = np.array([np.asarray(a, float) / np.linalg.norm(a) * t for a in _AXES for t in _ANGLES])


def _same_rotation_vector(got: np.ndarray, expected: np.ndarray, atol: float) -> None:
    for g, e in zip(np.atleast_2d(got), np.atleast_2d(expected)):
        if np.linalg.norm(e) > np.pi - 1e-6 and np.dot(g, e) < 0:   # axis * pi and -axis * pi: one rotation
            e = -e
        np.testing.assert_allclose(g, e, rtol=0, atol=atol)


def test_rotation_log_in_every_branch() -> None:
    for w in ROTVECS:
        M = Rotation.from_rotvec(w).as_matrix()
        out = np.full(3, np.nan)
        K.rotation_log(np.ascontiguousarray(M), out)
        _same_rotation_vector(out, w, 1e-9)


def test_rotation_log_of_a_transposed_rotation_is_the_negated_vector() -> None:
    """The sign of the axis near pi follows the antisymmetric part: R and R^T give opposite vectors."""
    for w in ROTVECS[np.linalg.norm(ROTVECS, axis=1) > 2.7]:
        if np.linalg.norm(w) > np.pi - 1e-6:
            continue
        M = Rotation.from_rotvec(w).as_matrix()
        a, b = np.empty(3), np.empty(3)
        K.rotation_log(np.ascontiguousarray(M), a)
        K.rotation_log(np.ascontiguousarray(M.T), b)
        np.testing.assert_allclose(a, -b, rtol=0, atol=1e-9)
        np.testing.assert_allclose(a, w, rtol=0, atol=1e-9)


def test_rotation_vectors_in_every_branch_and_any_batch_shape() -> None:
    Ms = Rotation.from_rotvec(ROTVECS).as_matrix()
    _same_rotation_vector(rotation_vectors(Ms), ROTVECS, 1e-9)
    grid = rotation_vectors(Ms.reshape(len(_AXES), len(_ANGLES), 3, 3))
    assert grid.shape == (len(_AXES), len(_ANGLES), 3)
    _same_rotation_vector(grid.reshape(-1, 3), ROTVECS, 1e-9)
    _same_rotation_vector(rotation_vectors(Ms[7]), ROTVECS[7], 1e-9)
    _same_rotation_vector(rotation_vectors(Ms[40].tolist()), ROTVECS[40], 1e-9)   # any array-like


@pytest.mark.parametrize("weights", [np.ones(6), [1, 0, 1, 1, 1, 1], [0, 0, 1, 1, 0, 1], [1, 1, 1, 0, 0, 0],
                                     [2, 1, 0.5, 0, 3, 0]])
def test_residuals_are_the_errors_in_the_target_frame_over_the_weighted_axes(weights) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(0)
    w = np.asarray(weights, float)
    Rt = Rotation.random(40, random_state=1).as_matrix()
    pt = rng.normal(size=(40, 3))
    d_pos = rng.normal(size=(40, 3)) * 1e-3
    d_rot = ROTVECS[rng.integers(0, len(ROTVECS), 40)]
    T = np.tile(np.eye(4), (40, 1, 1))
    T[:, :3, :3] = Rt @ Rotation.from_rotvec(d_rot).as_matrix()
    T[:, :3, 3] = pt + np.einsum("mij,mj->mi", Rt, d_pos)
    pos, rot = residuals(T, Rt, pt, w)
    np.testing.assert_allclose(pos, np.linalg.norm(d_pos * (w[:3] > 0), axis=1), rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(rot, np.linalg.norm(np.abs(d_rot) * (w[3:] > 0), axis=1), rtol=0, atol=1e-9)


def test_wrap_near_moves_only_continuous_entries_to_within_pi_of_the_reference() -> None:
    x = np.array([[3 * np.pi + 0.25, 7.0, -3 * np.pi - 0.5, 0.4], [-10.0, 2.0, 100.0, -7.0]])
    ref = np.array([[0.0, 0.0, -2.0, 0.0], [5.0, -2.0, 0.0, 3.0]])
    continuous = np.array([True, False, True, True])
    out = wrap_near(x, ref, continuous)
    np.testing.assert_array_equal(out[:, 1], x[:, 1])
    d = out - ref
    assert np.all(np.abs(d[:, continuous]) <= np.pi)
    turns = (out - x) / (2 * np.pi)
    np.testing.assert_allclose(turns, np.round(turns), rtol=0, atol=1e-12)
    np.testing.assert_allclose(out[0, [0, 2, 3]], [0.25 - np.pi, -np.pi - 0.5, 0.4], rtol=0, atol=1e-12)


# -- the chain kernels --------------------------------------------------------------------------------------------

CHAINS = [(None, "l16"), (None, "l18"), ("l3", "l16"), ("l5", "l13"), ("l4", "l18")]


def _chain_eval(ch, x):  # type: ignore[no-untyped-def]
    E, n = len(ch.kind), ch.n
    R, p, aw, pw = np.full((3, 3), np.nan), np.full(3, np.nan), np.full((E, 3), np.nan), np.full((E, 3), np.nan)
    J = np.full((6, n), np.nan)
    K.chain_fk(np.ascontiguousarray(x, dtype=float), *ch.kernel_args(), R, p, aw, pw, np.empty((3, 3)))
    K.chain_jacobian(p, ch.kind, ch.var, ch.mult, aw, pw, J)
    return R, p, J


def _relative(robot, q, base, tip) -> np.ndarray:  # type: ignore[no-untyped-def]
    ref = reference_fk(robot, q)
    return np.linalg.inv(ref[base or "l0"]) @ ref[tip]


@pytest.mark.parametrize("base, tip", CHAINS)
def test_chain_fk_and_jacobian_on_every_motion_kind(base, tip) -> None:  # type: ignore[no-untyped-def]
    robot = every_motion_robot()
    ch = robot.compiled.chain(base, tip)
    for q in configurations(3, seed=7):
        T = _relative(robot, q, base, tip)
        R, p, J = _chain_eval(ch, q[ch.variables])
        np.testing.assert_allclose(R, T[:3, :3], rtol=0, atol=1e-12)
        np.testing.assert_allclose(p, T[:3, 3], rtol=0, atol=1e-12)
        h = 1e-6
        for c, v in enumerate(ch.variables):   # columns by central differences (mimic joints add to their source)
            dq = np.zeros_like(q)
            dq[v] = h
            Tp, Tm = _relative(robot, q + dq, base, tip), _relative(robot, q - dq, base, tip)
            dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T
            w = np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / 2
            np.testing.assert_allclose(J[:3, c], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), rtol=0, atol=1e-7)
            np.testing.assert_allclose(J[3:, c], w, rtol=0, atol=1e-7)


def test_pose_error_is_the_deviation_in_the_target_frame() -> None:
    rng = np.random.default_rng(2)
    for w in ROTVECS[::3]:
        Rt = Rotation.random(random_state=int(rng.integers(1000))).as_matrix()
        pt = rng.normal(size=3)
        d = rng.normal(size=3) * 0.1
        R = Rt @ Rotation.from_rotvec(w).as_matrix()
        p = pt + Rt @ d
        J = rng.normal(size=(6, 5))
        err, Je = np.full(6, np.nan), np.full((6, 5), np.nan)
        K.pose_error(R, p, np.ascontiguousarray(Rt), pt, J, err, Je, np.empty((3, 3)))
        np.testing.assert_allclose(err[:3], d, rtol=0, atol=1e-12)
        _same_rotation_vector(err[3:], w, 1e-9)
        np.testing.assert_allclose(Je[:3], Rt.T @ J[:3], rtol=0, atol=1e-12)
        np.testing.assert_allclose(Je[3:], Rt.T @ J[3:], rtol=0, atol=1e-12)
