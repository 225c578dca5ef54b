"""The general 6R closed form (Raghavan-Roth, Manocha-Canny; see robokin/ik/backends/analytic/_general.py) on
the arms that meet neither Pieper's nor the UR-type conditions (xArm6, PiPER, Jaco 2 j2n6s200, CRX-10iA,
fixtures of this folder), on random 6R geometries (hypothesis, as URDF and as DH tables in both conventions)
and on a 7R chain over a general 6R remainder. Every solution is checked with Pinocchio's FK; completeness
against a dense numeric search (LM from many seeds, deduplicated)."""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import robokin
from robokin.dh import robot_from_dh
from robokin.ik.backends.analytic import analyse, describe
from robokin.io import robot_from_urdf_string, urdf_from_robot
from tests.ik.test_analytic_random import PinFK, dh_rows, pose_errors, random_table, random_urdf, wrapped_distance

FIXTURES = Path(__file__).resolve().parent / "fixtures"
ARMS = ("xarm6", "piper", "jaco2_j2n6s200", "crx10ia")
GENERAL = "general 6R (at most 16 solutions)"


@lru_cache(maxsize=None)
def _arm(name: str) -> tuple[robokin.Robot, PinFK, str]:
    text = (FIXTURES / f"{name}.urdf").read_text()
    robot = robot_from_urdf_string(text)
    tip = robot.compiled.links[-1].name
    return robot, PinFK(text, tip, robot.compiled.joint_names), tip


def _in_limits(robot: robokin.Robot, rng: np.random.Generator, n: int) -> np.ndarray:
    cr = robot.compiled
    lo, hi = np.maximum(cr.lower, -math.pi) + 1e-3, np.minimum(cr.upper, math.pi) - 1e-3
    return rng.uniform(lo, hi, (n, len(lo)))


def _distinct(sols: np.ndarray, tol: float = 1e-5) -> np.ndarray:
    """The solutions modulo 2 pi, one of each, (K, dof)."""
    out: list[np.ndarray] = []
    for s in sols:
        if not any(wrapped_distance(s, o).max() < tol for o in out):
            out.append(s)
    return np.array(out).reshape(-1, sols.shape[-1])


def _check(robot: robokin.Robot, fk: PinFK, tip: str, q: np.ndarray) -> np.ndarray:
    """IK of FK(q) with every solution: each reaches the target to 1e-10 by Pinocchio and lies within the
    limits, none is NaN, q is among them. Returns the solutions."""
    T = fk(q)
    res = robokin.ik(robot, T, tip=tip, solver="analytic", all_solutions=True)
    assert res.success, res.reason
    sols = np.asarray(res.solutions)
    assert np.all(np.isfinite(sols))
    lo, hi = robot.compiled.lower, robot.compiled.upper
    for s in sols:
        dp, dr = pose_errors(fk(s), T)
        assert dp <= 1e-10 and dr <= 1e-10, (dp, dr)
        assert np.all(s >= lo - 1e-10) and np.all(s <= hi + 1e-10)
    nearest = wrapped_distance(sols, q).max(axis=1).min()
    assert nearest <= 1e-6, f"the configuration of the target is not among the {len(sols)} solutions"
    return sols


@pytest.mark.parametrize("name", ARMS)
def test_the_arms_without_another_closed_form_are_general_6r(name: str) -> None:
    robot, _, tip = _arm(name)
    d = describe(robot.compiled.chain(None, tip))
    assert d["family"] == "general 6R" and d["detail"].startswith(GENERAL), d


def test_info_names_the_case(run) -> None:  # type: ignore[no-untyped-def]
    r = run("info", str(FIXTURES / "xarm6.urdf"))
    assert r.exit_code == 0, r.stderr
    assert GENERAL in r.stdout


@pytest.mark.parametrize("name", ARMS)
def test_every_solution_a_dense_numeric_search_finds_is_found(name: str) -> None:
    """LM from 400 random seeds on each of 3 targets: every distinct answer is among the closed form's."""
    robot, fk, tip = _arm(name)
    rng = np.random.default_rng(11)
    for q in _in_limits(robot, rng, 3):
        sols = _check(robot, fk, tip, q)
        seeds = _in_limits(robot, rng, 400)
        T = fk(q)
        nr = robokin.ik(robot, np.broadcast_to(T, (len(seeds), 4, 4)).copy(), tip=tip, solver="lm", seed=seeds)
        found = np.asarray(nr.q)[np.asarray(nr.success)]
        for s in _distinct(found, 1e-3):   # (LM stops at its tolerance: near a singularity 1e-5 rad off)
            assert wrapped_distance(sols, s).max(axis=1).min() <= 1e-3, f"LM found {s}, the closed form did not"


def test_two_solutions_nearly_sharing_the_eigenvalue_angle_are_both_found() -> None:
    """A CRX-10iA target whose 8 solutions pair up with close values of joint 2: the determinant's roots
    were near-double (complex by 0.007 after rounding, all 8 lost); the matrix polynomial's eigenvalues are not."""
    robot, fk, tip = _arm("crx10ia")
    q = np.array([2.2456373, -2.92894017, 1.95727361, -2.03791584, 2.28065274, 0.26050853])
    sols = _check(robot, fk, tip, q)
    assert len(_distinct(sols)) == 8


@pytest.mark.parametrize("name", ["jaco2_j2n6s200", "xarm6"])
@pytest.mark.parametrize("joint", range(6))
def test_a_joint_at_pi_the_half_angle_pole(name: str, joint: int) -> None:
    robot, fk, tip = _arm(name)
    q = _in_limits(robot, np.random.default_rng(joint), 1)[0]
    cr = robot.compiled
    value = math.pi if cr.upper[joint] >= math.pi else (-math.pi if cr.lower[joint] <= -math.pi else None)
    if value is None:
        pytest.skip("the joint's limits exclude pi")
    q[joint] = value
    _check(robot, fk, tip, q)


@pytest.mark.parametrize("name", ARMS)
def test_singular_targets_have_no_nan_and_every_answer_reaches_them(name: str) -> None:
    """The zero configuration (axes aligned: singular for most of these arms, often a continuum of solutions,
    so the configuration itself need not be the representative returned) and joint 5 at 0 (wrist axes lined
    up): an answer, every solution finite and on the target by Pinocchio, to 1e-9 here (Newton converges
    linearly where the Jacobian loses rank: the xArm6's zero pose ends at 4e-10 rad compiled)."""
    robot, fk, tip = _arm(name)
    cr = robot.compiled
    q = _in_limits(robot, np.random.default_rng(5), 1)[0]
    q[4] = float(np.clip(0.0, cr.lower[4], cr.upper[4]))
    for config in (np.clip(np.zeros(6), cr.lower, cr.upper), q):
        T = fk(config)
        res = robokin.ik(robot, T, tip=tip, solver="analytic", all_solutions=True)
        assert res.success, res.reason
        assert np.all(np.isfinite(res.solutions))
        for s in res.solutions:
            dp, dr = pose_errors(fk(s), T)
            assert dp <= 1e-9 and dr <= 1e-9, (dp, dr)


def test_a_batch_gives_every_solution_of_each_target_with_valid() -> None:
    robot, fk, tip = _arm("xarm6")
    Q = _in_limits(robot, np.random.default_rng(3), 40)
    T = np.array([fk(q) for q in Q])
    res = robokin.ik(robot, T, tip=tip, solver="analytic", all_solutions=True)
    assert res.solutions.ndim == 3 and res.solutions.shape[0] == 40 and res.solutions.shape[2] == 6
    assert res.valid.shape == res.solutions.shape[:2]
    assert np.all(np.isnan(res.solutions[~res.valid]))
    for i, q in enumerate(Q):
        sols = res.solutions[i][res.valid[i]]
        assert wrapped_distance(sols, q).max(axis=1).min() <= 1e-6
        for s in sols:
            dp, dr = pose_errors(fk(s), T[i])
            assert dp <= 1e-10 and dr <= 1e-10
        one = robokin.ik(robot, T[i], tip=tip, solver="analytic", all_solutions=True)
        assert len(one.solutions) == len(sols)


def test_a_degenerate_chain_is_refused_with_a_reason_not_answered_wrongly() -> None:
    """Axes 1-4 meeting pairwise with 3 and 4 parallel (a = 0 on joints 1..4): every formulation of the
    elimination is degenerate (the right side's products vanish, or Sigma is rounding); the backend must
    say there is no closed form rather than return a subset of the solutions."""
    rows = [(0.0, -1.35, 0.282), (0.0, -0.782, -0.097), (0.0, 0.0, -0.053), (0.0, math.pi, -0.288),
            (0.46, 1.627, 0.0), (0.438, -0.604, 0.028)]
    robot = robot_from_urdf_string(random_urdf(rows, np.random.default_rng(0)))
    a = analyse(robot.compiled.chain(None, "tool"))
    assert a.family is None or "general" not in a.family.summary, a.family


def _random_general(rng: np.random.Generator) -> list[tuple[float, float, float]]:
    return dh_rows("general", rng)   # no family's condition: random (a, alpha, d), twists away from 0 and pi


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_6r_geometry_as_urdf_contains_the_configuration(seed: int) -> None:
    rng = np.random.default_rng(seed)
    text = random_urdf(_random_general(rng), rng)
    robot = robot_from_urdf_string(text)
    names = [f"j{i + 1}" for i in range(6)]
    fam = analyse(robot.compiled.chain(None, "tool")).family
    assert fam is not None and fam.summary.startswith(GENERAL), fam
    _check(robot, PinFK(text, "tool", names), "tool", rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, 6))


@pytest.mark.parametrize("convention", ["standard", "modified"])
@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_6r_geometry_as_a_dh_table_contains_the_configuration(convention: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    table = random_table(_random_general(rng), rng, convention)
    robot = robot_from_dh(table)
    fk = PinFK(urdf_from_robot(robot), "tool", [r.name for r in table.rows])
    _check(robot, fk, "tool", rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, 6))


@settings(max_examples=4, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_6r_every_numeric_answer_is_found(seed: int) -> None:
    """The count of the closed form equals the distinct answers of LM from 300 seeds (or exceeds them: a
    sparse search misses some); none of LM's is missing."""
    rng = np.random.default_rng(seed)
    text = random_urdf(_random_general(rng), rng)
    robot = robot_from_urdf_string(text)
    fk = PinFK(text, "tool", [f"j{i + 1}" for i in range(6)])
    q = rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, 6)
    sols = _check(robot, fk, "tool", q)
    seeds = rng.uniform(-math.pi, math.pi, (300, 6))
    nr = robokin.ik(robot, np.broadcast_to(fk(q), (300, 4, 4)).copy(), tip="tool", solver="lm", seed=seeds)
    found = _distinct(np.asarray(nr.q)[np.asarray(nr.success)], 1e-3)
    for s in found:
        assert wrapped_distance(sols, s).max(axis=1).min() <= 1e-3
    assert len(_distinct(sols, 1e-3)) >= len(found)


@settings(max_examples=4, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_a_7r_chain_over_a_general_6r_sweeps_its_free_joint(seed: int) -> None:
    """Seeded with the target's own value of the free joint, the sweep contains the configuration."""
    rng = np.random.default_rng(seed)
    rows = [*_random_general(rng), _random_general(rng)[0]]
    text = random_urdf(rows, rng)
    robot = robot_from_urdf_string(text)
    fam = analyse(robot.compiled.chain(None, "tool")).family
    assert fam is not None and fam.summary.startswith("general 6R") and fam.free >= 0, fam
    fk = PinFK(text, "tool", [f"j{i + 1}" for i in range(7)])
    q = rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, 7)
    T = fk(q)
    res = robokin.ik(robot, T, tip="tool", solver="analytic", all_solutions=True, seed=q)
    assert res.success
    for s in res.solutions:
        dp, dr = pose_errors(fk(s), T)
        assert dp <= 1e-10 and dr <= 1e-10
    assert wrapped_distance(res.solutions, q).max(axis=1).min() <= 1e-6
