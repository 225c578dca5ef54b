"""What a solver backend is: a class with a name, a kind, capabilities and a ``solve`` method.

A backend turns an :class:`~robokin.ik.problem.IKProblem` into :class:`Candidates`: configurations
of the chain variables it believes solve the targets. It does not verify them, apply the limits,
wrap continuous joints or build the result: :mod:`robokin.ik.solve` does that once for all
backends, so a backend that is wrong is caught, never believed.

Two ways to write one:

- subclass :class:`Backend` and implement ``solve`` (or ``solve_one`` per target): closed forms,
  optimisers, bindings to other libraries;
- subclass :class:`StepBackend` and implement only ``step``: the shared attempt loop (seed, random
  in-limit restarts, clamping to the limits, the iteration and attempt budgets) does the rest.

Register it with :func:`robokin.ik.register`, or from another package through the entry-point group
``robokin.ik_solvers`` (see ``examples/robokin-ik-example``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

if TYPE_CHECKING:
    from .problem import IKProblem

__all__ = ["Backend", "StepBackend", "Candidates", "CAPABILITIES", "KINDS"]

KINDS = ("numeric", "analytic", "stochastic")
#: what a backend can be asked for
CAPABILITIES = {
    "pose": "full 6-D pose targets",
    "position": "position-only targets",
    "weights": "per-axis weights (free axes)",
    "batch": "many targets in one compiled call",
    "all": "every distinct solution (all_solutions=True)",
    "goals": "several weighted goals over the whole tree (goals=[...])",
}


@dataclass
class Candidates:
    """A backend's proposals, before verification.

    Attributes:
        x: chain-variable configurations, shape (N, K, n), NaN rows where target i has fewer than K.
            Without ``all_solutions`` give the answer (or the closest attempt) in slot 0.
        iterations: shape (N,), iterations spent per target.
        restarts: shape (N,), attempts after the first per target.
        branches: optional (N, K) labels of the solution branches (analytic backends).
        notes: optional per-target text the result's ``reason`` quotes on failure.
    """

    x: np.ndarray
    iterations: np.ndarray
    restarts: np.ndarray
    branches: np.ndarray | None = None
    notes: list[str | None] | None = None

    @classmethod
    def stack(cls, per_target: list[np.ndarray], iterations, restarts, branches=None, notes=None) -> Candidates:
        """From a list of (K_i, n) arrays, NaN-padded to the largest K."""
        n = per_target[0].shape[1] if per_target else 0
        K = max([len(c) for c in per_target] + [1])
        x = np.full((len(per_target), K, n), np.nan)
        for i, c in enumerate(per_target):
            x[i, :len(c)] = c
        labels = None
        if branches is not None:
            labels = np.full((len(per_target), K), "", dtype=object)
            for i, b in enumerate(branches):
                labels[i, :len(b)] = b
        return cls(x, np.asarray(iterations, dtype=np.int64), np.asarray(restarts, dtype=np.int64), labels, notes)


class Backend:
    """Base class of IK backends.

    Class attributes:
        name: the registry name (``solver="name"``).
        kind: ``numeric``, ``analytic`` or ``stochastic``.
        description: one line for ``robokin solvers``.
        capabilities: a subset of :data:`CAPABILITIES`.
        requires: modules that must import for the backend to be available.
        install: the pip line that makes it available.
    """

    name: ClassVar[str] = ""
    kind: ClassVar[str] = "numeric"
    description: ClassVar[str] = ""
    capabilities: ClassVar[frozenset[str]] = frozenset({"pose", "position", "weights"})
    requires: ClassVar[tuple[str, ...]] = ()
    install: ClassVar[str | None] = None

    def applies(self, problem: IKProblem) -> str | None:
        """None when this backend can solve ``problem``; else the reason it cannot."""
        if problem.position_only and "position" not in self.capabilities:
            return f"{self.name} solves full poses only"
        if not problem.position_only and not np.all(problem.weights > 0) and "weights" not in self.capabilities:
            return f"{self.name} does not take per-axis weights"
        return None

    def solve(self, problem: IKProblem) -> Candidates:
        """Candidates for every target; the default calls :meth:`solve_one` per target."""
        per, iters, restarts = [], [], []
        for i in range(problem.n_targets):
            x, it, rs = self.solve_one(problem, i)
            per.append(np.asarray(x, dtype=float).reshape(-1, problem.chain.n))
            iters.append(it)
            restarts.append(rs)
        return Candidates.stack(per, iters, restarts)

    def solve_one(self, problem: IKProblem, i: int) -> tuple[np.ndarray, int, int]:
        """Candidates (K, n) for target i, iterations, restarts."""
        raise NotImplementedError(f"backend {self.name!r} implements neither solve nor solve_one")


class StepBackend(Backend):
    """A backend that writes only the iteration step; the attempt loop is shared.

    The loop, per target: start at the seed (then at random in-limit points), evaluate the tip's
    residual e (6,) = [R_t^T (p - p_t); log(R_t^T R)] in the target frame and its Jacobian J_e
    (6, n), stop when the weighted errors are within the tolerances, else
    ``x <- clamp(x + step(J_e, e, w), lower, upper)``; restart after ``max_iterations``.
    """

    def step(self, J: np.ndarray, e: np.ndarray, w: np.ndarray) -> np.ndarray:
        """dx (n,) that reduces the weighted residual ``1/2 e^T diag(w) e``; J (6, n), e (6,), w (6,)."""
        raise NotImplementedError

    def solve_one(self, problem: IKProblem, i: int) -> tuple[np.ndarray, int, int]:
        call = problem.kernels.call
        chain = "robokin.kinematics._chain_kernels"
        ch = problem.chain
        n, E = ch.n, len(ch.kind)
        R, p, tmp = np.empty((3, 3)), np.empty(3), np.empty((3, 3))
        axes_w, points_w = np.empty((E, 3)), np.empty((E, 3))
        J, Je, err = np.empty((6, n)), np.empty((6, n)), np.empty(6)
        lo_s, hi_s = problem.sample_bounds()
        seed = np.clip(problem.seed_chain[i], problem.lower, problem.upper)
        w = problem.weights
        best, best_x, iterations = np.inf, seed.copy(), 0
        deadline = time.perf_counter() + problem.timeout
        for attempt in range(problem.max_attempts):
            if attempt == 0:
                x = seed.copy()
            else:
                u = np.array([call("robokin.ik._kernel", "uniform01", problem.random_state, problem.target_keys[i],
                                   attempt, k) for k in range(n)])
                x = np.where(lo_s < hi_s, lo_s + (hi_s - lo_s) * u, seed)
            for _ in range(problem.max_iterations + 1):
                call(chain, "chain_fk", x, *ch.kernel_args(), R, p, axes_w, points_w, tmp)
                call(chain, "chain_jacobian", p, ch.kind, ch.var, ch.mult, axes_w, points_w, J)
                call(chain, "pose_error", R, p, problem.R_target[i], problem.p_target[i], J, err, Je, tmp)
                ep = float(np.sqrt(np.sum((err[:3] ** 2)[w[:3] > 0])))
                er = float(np.sqrt(np.sum((err[3:] ** 2)[w[3:] > 0])))
                score = ep / problem.tol_pos + er / problem.tol_rot
                if score < best:
                    best, best_x = score, x.copy()
                if ep <= 0.5 * problem.tol_pos and er <= 0.5 * problem.tol_rot:
                    return x[None, :], iterations, attempt
                iterations += 1
                x = np.clip(x + self.step(Je, err, w), problem.lower, problem.upper)
            if time.perf_counter() > deadline:
                break
        return best_x[None, :], iterations, problem.max_attempts - 1
