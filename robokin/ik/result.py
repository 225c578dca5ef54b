"""The one result type every backend's answer becomes, single and batched.

Every number here was recomputed by robokin's FK from the configuration it describes, never taken
from a backend, and every configuration reported as a solution lies within the joint limits.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["IKResult", "IKBatchResult", "IKGoalsResult"]


@dataclass(frozen=True, eq=False)
class IKResult:
    """The answer for one target.

    Attributes:
        success: a solution within the limits and the tolerances was found.
        q: the full robot vector (dof,) [rad, m]: the first solution, or on failure the closest
            configuration found (within the limits); joints off the chain keep the seed's values.
        solutions: every solution found, shape (K, dof), the first equal to ``q``; (0, dof) on
            failure. Without ``all_solutions`` K is at most 1.
        position_error, rotation_error: of ``q`` [m], [rad], on the weighted axes.
        solution_errors: (K, 2) position and rotation error of each solution.
        branches: a label per solution where the backend names its branches (analytic), else ().
        solver: the backend that answered.
        iterations: iterations spent (all attempts); restarts: attempts after the first.
        time_s: wall time of the call [s].
        reason: why there is no solution (None on success).
        base, tip, joint_names: the chain; ``joint_names`` are the robot's variables (``q``'s order).
        chain_joints: the chain variables' names (a subset of joint_names).
    """

    success: bool
    q: np.ndarray
    solutions: np.ndarray
    position_error: float
    rotation_error: float
    solution_errors: np.ndarray
    solver: str
    iterations: int
    restarts: int
    time_s: float
    reason: str | None
    base: str
    tip: str
    joint_names: tuple[str, ...]
    chain_joints: tuple[str, ...]
    branches: tuple[str, ...] = field(default=())
    position_only: bool = False


@dataclass(frozen=True, eq=False)
class IKBatchResult:
    """The answers for N targets.

    Attributes:
        success: shape (N,) bool.
        q: shape (N, dof): each target's first solution, or its closest configuration on failure.
        position_error, rotation_error: shape (N,) [m], [rad], of ``q``.
        solutions: with ``all_solutions``: shape (N, K, dof), NaN-padded; else None.
        valid: with ``all_solutions``: shape (N, K), True where ``solutions`` holds a solution.
        solution_errors: with ``all_solutions``: shape (N, K, 2), position and rotation errors.
        branches: with ``all_solutions`` and a backend that names branches: (N, K) labels ("" padded).
        iterations, restarts: shape (N,) int.
        reason: per target, None on success.
        solver, time_s, base, tip, joint_names, chain_joints: as in :class:`IKResult`.
    """

    success: np.ndarray
    q: np.ndarray
    position_error: np.ndarray
    rotation_error: np.ndarray
    solver: str
    iterations: np.ndarray
    restarts: np.ndarray
    time_s: float
    reason: tuple[str | None, ...]
    base: str
    tip: str
    joint_names: tuple[str, ...]
    chain_joints: tuple[str, ...]
    solutions: np.ndarray | None = None
    valid: np.ndarray | None = None
    solution_errors: np.ndarray | None = None
    branches: np.ndarray | None = None
    position_only: bool = False

    def __len__(self) -> int:
        return int(self.success.shape[0])

    def __getitem__(self, i: int) -> IKResult:
        """The answer for target ``i`` as an :class:`IKResult`."""
        if self.solutions is not None and self.valid is not None and self.solution_errors is not None:
            sols = self.solutions[i][self.valid[i]]
            errors = self.solution_errors[i][self.valid[i]]
        else:
            sols = self.q[i][None, :] if self.success[i] else np.zeros((0, self.q.shape[1]))
            errors = np.tile([self.position_error[i], self.rotation_error[i]], (len(sols), 1))
        labels = tuple(str(b) for b in self.branches[i][self.valid[i]]) if self.branches is not None else ()
        return IKResult(bool(self.success[i]), self.q[i].copy(), sols.copy(), float(self.position_error[i]),
                        float(self.rotation_error[i]), errors, self.solver, int(self.iterations[i]),
                        int(self.restarts[i]), self.time_s / max(len(self), 1), self.reason[i], self.base, self.tip,
                        self.joint_names, self.chain_joints, labels, self.position_only)


@dataclass(frozen=True, eq=False)
class IKGoalsResult:
    """The answer to several goals at once (``robokin.ik(robot, goals=[...])``).

    Attributes:
        success: every goal with a tolerance meets it, within the joint limits.
        q: the full robot vector (dof,) [rad, m]; variables no goal acts on keep the seed's values.
        goal_errors: (G, 2) position [m] and rotation [rad] error of each goal, recomputed by robokin's
            FK; NaN where the goal has no such error (a position goal's rotation, a joint-space goal).
        met: per goal True / False, or None for a goal without a tolerance.
        goal_costs: (G,) each goal's weighted squared residual at ``q``.
        solver, iterations (LM steps), generations, time_s [s], reason (None on success).
        goals: the goals; joint_names: the robot's variables (``q``'s order); variables: the ones solved for.
    """

    success: bool
    q: np.ndarray
    goal_errors: np.ndarray
    solver: str
    iterations: int
    time_s: float
    reason: str | None
    goals: tuple = ()
    met: tuple = ()
    goal_costs: np.ndarray | None = None
    joint_names: tuple[str, ...] = ()
    variables: tuple[str, ...] = ()
    generations: int = 0
