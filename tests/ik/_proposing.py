"""A test-only IK backend that proposes the configurations a test chose, and the independent checks of
what robokin reports: its limits (a mimic joint's own limits included), its FK errors.

The backend is registered with :func:`robokin.ik.register`, the path built-ins and entry-point plugins
take, so whatever robokin does with a plugin's answer it does with these proposals.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from scipy.spatial.transform import Rotation

import robokin
from robokin.ik import Backend, Candidates

NAME = "propose"
#: the reasons robokin gives (robokin/ik/assemble.py), as the guarantee tests expect them
LIMITS = "every configuration the backend proposed violates the joint limits"
REACH = "no configuration within the joint limits reaches the target"


class ProposingBackend(Backend):
    """Proposes ``proposals``: (K, n) chain configurations for every target, or (N, K, n) per target
    (NaN rows: fewer candidates). Believes nothing, checks nothing: robokin must."""

    name: ClassVar[str] = NAME
    kind: ClassVar[str] = "numeric"
    description: ClassVar[str] = "test only: proposes the configurations a test chose"
    capabilities: ClassVar[frozenset[str]] = frozenset({"pose", "position", "weights", "batch", "all"})

    def __init__(self) -> None:
        self.proposals: np.ndarray | None = None
        self.notes: list[str | None] | None = None   # per target: the backend's own word on a failure
        self.problems: list = []

    def solve(self, problem) -> Candidates:  # type: ignore[no-untyped-def]
        self.problems.append(problem)
        X = np.asarray(self.proposals, dtype=float)
        if X.ndim == 1:
            X = X[None, :]
        if X.ndim == 2:
            X = np.broadcast_to(X, (problem.n_targets, *X.shape))
        assert X.shape[0] == problem.n_targets and X.shape[2] == problem.chain.n, (X.shape, problem.chain.n)
        N = X.shape[0]
        return Candidates(np.array(X), np.zeros(N, dtype=np.int64), np.zeros(N, dtype=np.int64), notes=self.notes)


def offset_target(T: np.ndarray, d_pos=(0.0, 0.0, 0.0), d_rot=(0.0, 0.0, 0.0)) -> np.ndarray:  # type: ignore[no-untyped-def]
    """A target that the pose T misses by exactly ``d_pos`` [m] and ``d_rot`` [rad] (a rotation vector), both
    in the target's frame: R_t^T (p - p_t) = d_pos and log(R_t^T R) = d_rot."""
    out = np.eye(4)
    out[:3, :3] = T[:3, :3] @ Rotation.from_rotvec(np.asarray(d_rot, float)).inv().as_matrix()
    out[:3, 3] = T[:3, 3] - out[:3, :3] @ np.asarray(d_pos, float)
    return out


def pose_errors(T: np.ndarray, T_target: np.ndarray, weights=None) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """(position [m], rotation [rad]) error of T against T_target over the weighted axes of the target frame,
    by scipy: the test's own arithmetic, not robokin's."""
    w = np.ones(6) if weights is None else np.asarray(weights, float)
    Rt = T_target[:3, :3]
    dp = Rt.T @ (T[:3, 3] - T_target[:3, 3])
    rv = Rotation.from_matrix(Rt.T @ T[:3, :3]).as_rotvec()
    return float(np.linalg.norm(dp[w[:3] > 0])), float(np.linalg.norm(rv[w[3:] > 0]))


def joint_values(robot: robokin.Robot, q: np.ndarray) -> dict[str, float]:
    """Every movable joint's value at the robot vector q, mimic joints from their source (URDF semantics)."""
    index = {n: i for i, n in enumerate(robot.joint_names)}
    joints = {j.name: j for j in robot.joints}
    values: dict[str, float] = {}

    def value(name: str) -> float:
        if name not in values:
            j = joints[name]
            if j.mimic is not None:
                values[name] = j.mimic.effective_multiplier * value(j.mimic.joint) + j.mimic.effective_offset
            else:
                values[name] = float(q[index[name]])
        return values[name]

    for j in robot.joints:
        if j.type in ("revolute", "prismatic", "continuous"):
            value(j.name)
    return values


def limit_violations(robot: robokin.Robot, q: np.ndarray, slack: float = 1e-10) -> list[str]:
    """The joints (mimic joints included) whose value at q lies outside their URDF limits."""
    joints = {j.name: j for j in robot.joints}
    out = []
    for name, v in joint_values(robot, q).items():
        j = joints[name]
        if j.type == "continuous" or j.limit is None or j.limit.lower is None or j.limit.upper is None:
            continue
        if not j.limit.lower - slack <= v <= j.limit.upper + slack:
            out.append(f"{name}={v!r} outside [{j.limit.lower}, {j.limit.upper}]")
    return out


def assert_reported_are_solutions(robot: robokin.Robot, res, targets: np.ndarray, tip: str, base: str | None = None,  # type: ignore[no-untyped-def]
                                  tol_pos: float = 1e-6, tol_rot: float = 1e-6, weights=None) -> None:  # type: ignore[no-untyped-def]
    """The guarantee, checked independently for every solution of an IKResult or IKBatchResult: within the
    joint limits (mimic joints included), within the tolerances by robot.fk and scipy, and the errors it
    reports are those errors. ``q`` lies within the limits even on failure."""
    results = [res[i] for i in range(len(res))] if isinstance(res, robokin.ik.IKBatchResult) else [res]
    targets = np.asarray(targets, float).reshape(len(results), 4, 4)
    for r, T_t in zip(results, targets):
        assert not limit_violations(robot, r.q), limit_violations(robot, r.q)
        assert len(r.solutions) == len(r.solution_errors)
        if r.success:
            assert len(r.solutions) >= 1
            np.testing.assert_array_equal(r.q, r.solutions[0])
        else:
            assert len(r.solutions) == 0 and r.reason
        for q, (e_pos, e_rot) in zip(r.solutions, r.solution_errors):
            assert not limit_violations(robot, q), limit_violations(robot, q)
            pos, rot = pose_errors(np.asarray(robot.fk(q, link=tip, base=base)), T_t, weights)
            assert pos <= tol_pos and (rot <= tol_rot or r.position_only), (pos, rot)
            assert abs(e_pos - pos) < 1e-12 and (r.position_only or abs(e_rot - rot) < 1e-12), ((e_pos, pos),
                                                                                              (e_rot, rot))


def newton(robot: robokin.Robot, T_target: np.ndarray, q: np.ndarray, tip: str, steps: int = 8) -> np.ndarray:
    """The configuration near q (a full robot vector) whose tip reaches T_target to rounding, by Newton steps
    on robot.fk and robot.jacobian (a square, well-conditioned arm): candidates with chosen errors."""
    q = np.array(q, dtype=float)
    for _ in range(steps):
        T = np.asarray(robot.fk(q, link=tip))
        e = np.concatenate([T_target[:3, 3] - T[:3, 3],
                            Rotation.from_matrix(T_target[:3, :3] @ T[:3, :3].T).as_rotvec()])
        q = q + np.linalg.lstsq(robot.jacobian(q, link=tip), e, rcond=None)[0]
    return q
