"""The compiled chain kernels against the independent scipy reference FK, finite differences and the
numpy rotation log; the counter-based generator's range and independence of call order."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from robokin.ik import _kernel
from robokin.ik.verify import rotation_vectors
from robokin.kinematics import _chain_kernels as K
from tests.kinematics._random_robots import random_robots, reference_fk


def _chain_eval(ch, x):  # type: ignore[no-untyped-def]
    E, n = len(ch.kind), ch.n
    R, p, aw, pw, tmp = np.empty((3, 3)), np.empty(3), np.empty((E, 3)), np.empty((E, 3)), np.empty((3, 3))
    J = np.empty((6, n))
    K.chain_fk(np.asarray(x, float), *ch.kernel_args(), R, p, aw, pw, tmp)
    K.chain_jacobian(p, ch.kind, ch.var, ch.mult, aw, pw, J)
    return R, p, J


@settings(max_examples=60, deadline=None)
@given(robot=random_robots(), data=st.data())
def test_chain_fk_and_jacobian_match_the_reference(robot, data) -> None:  # type: ignore[no-untyped-def]
    cr = robot.compiled
    tip = data.draw(st.sampled_from(cr.link_names[1:] or cr.link_names))
    base = data.draw(st.sampled_from([cr.links[i].name for i in cr.ancestors(cr.link_index[tip])]))
    ch = cr.chain(base, tip)
    q = np.array(data.draw(st.lists(st.floats(-2.5, 2.5), min_size=cr.dof, max_size=cr.dof)), dtype=float)
    ref = reference_fk(robot, q)
    T_ref = np.linalg.inv(ref[base]) @ ref[tip]
    R, p, J = _chain_eval(ch, q[ch.variables])
    np.testing.assert_allclose(R, T_ref[:3, :3], atol=1e-9)
    np.testing.assert_allclose(p, T_ref[:3, 3], atol=1e-9)
    # Jacobian columns by central differences of the reference FK (mimic joints move with their source)
    h = 1e-6
    for c, v in enumerate(ch.variables):
        dq = np.zeros(cr.dof)
        dq[v] = h
        Tp = np.linalg.inv(reference_fk(robot, q + dq)[base]) @ reference_fk(robot, q + dq)[tip]
        Tm = np.linalg.inv(reference_fk(robot, q - dq)[base]) @ reference_fk(robot, q - dq)[tip]
        v_lin = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T_ref[:3, :3].T
        w = np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / 2
        np.testing.assert_allclose(J[:3, c], v_lin, atol=2e-6)
        np.testing.assert_allclose(J[3:, c], w, atol=2e-6)


@settings(max_examples=200, deadline=None)
@given(axis=st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda a: np.linalg.norm(a) > 1e-3),
       angle=st.one_of(st.floats(0.0, np.pi), st.floats(np.pi - 1e-3, np.pi), st.floats(0, 1e-7)))
def test_rotation_log_inverts_exp_everywhere_including_near_pi(axis, angle) -> None:  # type: ignore[no-untyped-def]
    a = np.array(axis) / np.linalg.norm(axis)
    w = a * angle
    M = Rotation.from_rotvec(w).as_matrix()
    out = np.empty(3)
    K.rotation_log(M, out)
    expected = w
    if angle > np.pi - 1e-9:  # axis * pi and -axis * pi are the same rotation
        expected = w if np.dot(out, w) >= 0 else -w
    np.testing.assert_allclose(out, expected, atol=1e-7)
    np.testing.assert_allclose(rotation_vectors(M), out, atol=1e-9)


def test_uniform01_is_in_range_deterministic_and_order_free() -> None:
    values = np.array([[_kernel.uniform01(7, t, a, 0) for a in range(200)] for t in range(5)])
    assert values.min() >= 0.0 and values.max() < 1.0
    again = np.array([[_kernel.uniform01(7, t, a, 0) for a in reversed(range(200))] for t in range(5)])[:, ::-1]
    np.testing.assert_array_equal(values, again)
    # roughly uniform, and different keys give different streams
    assert abs(values.mean() - 0.5) < 0.05 and 0.07 < values.var() < 0.1
    assert not np.allclose(values[0], values[1])
    assert _kernel.uniform01(7, 0, 1, 0) != _kernel.uniform01(8, 0, 1, 0)


def _reference_choice(x, ok, in_limits, pos, rot, seed, tol, all_solutions):
    """The rule written out plainly: solutions by distance to the seed (stable), then a solution is
    kept unless a kept one is within tol in every variable; without a solution the in-limit
    candidate with the least pos / 1e-6 + rot / 1e-6."""
    good = [k for k in range(len(x)) if ok[k]]
    good.sort(key=lambda k: float(np.sum((x[k] - seed) ** 2)))
    kept: list[int] = []
    for k in good:
        if not any(np.all(np.abs(x[k] - x[j]) <= tol) for j in kept):
            kept.append(k)
    if not all_solutions:
        kept = kept[:1]
    if kept:
        return kept, kept[0]
    scores = [(pos[k] / 1e-6 + rot[k] / 1e-6, k) for k in range(len(x)) if in_limits[k]]
    return [], (min(scores)[1] if scores else -1)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 40), st.integers(1, 7), st.booleans())
def test_choose_is_the_nearest_first_greedy_rule(seed, K, n, all_solutions) -> None:  # type: ignore[no-untyped-def]
    from robokin.ik._verify_kernel import choose_batch, choose_one

    rng = np.random.default_rng(seed)
    tol = 1e-6
    base = rng.uniform(-3, 3, (max(1, K // 3), n))
    # near-duplicates on both sides of the tolerance in one variable, exact copies, and far rows
    x = base[rng.integers(0, len(base), (3, K))]
    x = x + rng.choice([0.0, 0.5 * tol, 0.99 * tol, 1.01 * tol, 3 * tol, 1.0], (3, K, 1)) * \
        (np.arange(n) == rng.integers(0, n))[None, None, :]
    ok = rng.random((3, K)) < rng.choice([0.0, 0.8])
    in_limits = ok | (rng.random((3, K)) < 0.5)
    pos, rot = rng.random((3, K)) * 1e-3, rng.random((3, K)) * 1e-3
    seeds = rng.uniform(-3, 3, (3, n))
    idx = np.empty((3, K), dtype=np.int64)
    count, pick = np.empty(3, dtype=np.int64), np.empty(3, dtype=np.int64)
    choose_batch(np.ascontiguousarray(x), ok, in_limits, pos, rot, seeds, 1e-6, 1e-6, all_solutions, tol, idx, count,
                 pick)
    for i in range(3):
        kept, chosen = _reference_choice(x[i], ok[i], in_limits[i], pos[i], rot[i], seeds[i], tol, all_solutions)
        assert idx[i, :count[i]].tolist() == kept and pick[i] == chosen
        one = np.empty(K, dtype=np.int64)
        c, p = choose_one(np.ascontiguousarray(x[i]), ok[i], in_limits[i], pos[i], rot[i], seeds[i], 1e-6, 1e-6,
                          all_solutions, tol, one)
        assert one[:c].tolist() == kept and p == chosen
