"""``trac``: TRAC-IK's recipe on robokin's kernels. Levenberg-Marquardt attempts with random restarts
alternate with an SQP run (scipy's SLSQP on the same weighted residual, bounded by the limits)
within one time budget; the first verified answer wins, or, for the objectives that compare
answers, every answer found in the budget is ranked.

Objectives (TRAC-IK's names):
    speed      the first solution (default);
    distance   the solution nearest the seed, searching for the whole budget;
    manip1     the solution with the largest manipulability, the product of J's singular values;
    manip2     the solution with the largest ratio of J's smallest to largest singular value.

TRAC-IK's default budget is 5 ms; ``speed`` keeps robokin's budget (attempts, then the timeout),
the ranking objectives spend the timeout, 5 ms unless one is given.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..backend import Backend, Candidates

if TYPE_CHECKING:
    from ..problem import IKProblem

__all__ = ["TracBackend", "OBJECTIVES"]

OBJECTIVES = ("speed", "distance", "manip1", "manip2")
RANKING_BUDGET = 0.005   # [s], TRAC-IK's default timeout
_LM_BLOCK = 4            # LM attempts between two SQP runs
_SQP_OFFSET = 1 << 30    # SQP starts draw from attempt numbers the LM attempts never use


class _Residual:
    """The weighted residual of one target and its gradient, on the chain kernels (in the problem's
    kernel form)."""

    def __init__(self, problem: IKProblem, i: int) -> None:
        self.kernels = problem.kernels
        ch = problem.chain
        self.args = ch.kernel_args()
        n, E = ch.n, len(ch.kind)
        self.R, self.p = np.empty((3, 3)), np.empty(3)
        self.axes_w, self.points_w, self.tmp = np.empty((E, 3)), np.empty((E, 3)), np.empty((3, 3))
        self.J, self.Je, self.err = np.empty((6, n)), np.empty((6, n)), np.empty(6)
        self.Rt, self.pt, self.w = problem.R_target[i], problem.p_target[i], problem.weights
        self.kind, self.var, self.mult = ch.kind, ch.var, ch.mult

    def evaluate(self, x: np.ndarray) -> None:
        call, chain = self.kernels.call, "robokin.kinematics._chain_kernels"
        call(chain, "chain_fk", np.ascontiguousarray(x, dtype=float), *self.args, self.R, self.p, self.axes_w,
             self.points_w, self.tmp)
        call(chain, "chain_jacobian", self.p, self.kind, self.var, self.mult, self.axes_w, self.points_w, self.J)
        call(chain, "pose_error", self.R, self.p, self.Rt, self.pt, self.J, self.err, self.Je, self.tmp)

    def cost(self, x: np.ndarray) -> tuple[float, np.ndarray]:
        """(1/2 e^T W e, its gradient J_e^T W e)."""
        self.evaluate(x)
        we = self.w * self.err
        return 0.5 * float(we @ self.err), self.Je.T @ we

    def errors(self, x: np.ndarray) -> tuple[float, float]:
        self.evaluate(x)
        e2 = self.err ** 2
        return float(np.sqrt(e2[:3][self.w[:3] > 0].sum())), float(np.sqrt(e2[3:][self.w[3:] > 0].sum()))


def _sqp(problem: IKProblem, residual: _Residual, x0: np.ndarray) -> np.ndarray:
    from scipy.optimize import minimize

    bounds = [(lo if np.isfinite(lo) else None, hi if np.isfinite(hi) else None)
              for lo, hi in zip(problem.lower, problem.upper)]
    res = minimize(residual.cost, x0, jac=True, method="SLSQP", bounds=bounds,
                   options={"maxiter": 100, "ftol": 1e-20})
    return np.clip(res.x, problem.lower, problem.upper)


def _score(objective: str, x: np.ndarray, seed: np.ndarray, residual: _Residual, continuous: np.ndarray) -> float:
    """Lower is better."""
    if objective == "distance":
        d = x - seed
        d = np.where(continuous, (d + np.pi) % (2 * np.pi) - np.pi, d)
        return float(d @ d)
    residual.evaluate(x)
    s = np.linalg.svd(residual.J, compute_uv=False)
    if objective == "manip1":
        return -float(np.prod(s))
    return -float(s.min() / s.max()) if s.max() > 0 else 0.0


class TracBackend(Backend):
    """LM restarts raced against SLSQP within one budget, TRAC-IK's objectives."""

    name = "trac"
    kind = "numeric"
    description = ("TRAC-IK-class: LM with restarts alternated with SQP (scipy SLSQP) in one budget; objectives "
                   "speed, distance, manip1, manip2")
    capabilities = frozenset({"pose", "position", "weights", "all"})
    requires = ("numba", "scipy")

    def applies(self, problem: IKProblem) -> str | None:
        objective = problem.options.get("objective", "speed")
        if objective not in OBJECTIVES:
            return f"unknown objective {objective!r}; trac knows {', '.join(OBJECTIVES)}"
        return super().applies(problem)

    def solve(self, problem: IKProblem) -> Candidates:
        per, iters, restarts = [], [], []
        for i in range(problem.n_targets):
            x, it, rs = self._solve_target(problem, i)
            per.append(x)
            iters.append(it)
            restarts.append(rs)
        return Candidates.stack(per, iters, restarts)

    def _solve_target(self, problem: IKProblem, i: int) -> tuple[np.ndarray, int, int]:
        from .numeric import LAMBDA_BIAS, LAMBDA_SCALE, METHOD_LM, STALL, _search_clock

        objective = problem.options.get("objective", "speed")
        ranking = objective != "speed" or problem.all_solutions
        budget = problem.timeout if (not ranking or "timeout" in problem.explicit) else RANKING_BUDGET
        deadline = np.inf   # set after the first LM block: loading the kernel is not the search's time
        ch = problem.chain
        lo_s, hi_s = problem.sample_bounds()
        seed = np.clip(problem.seed_chain[i], problem.lower, problem.upper)
        residual = _Residual(problem, i)
        found: list[np.ndarray] = []
        total = 0
        a0 = 0
        sqp_runs = 0
        best_x, best_score = seed.copy(), np.inf
        while a0 < problem.max_attempts:
            a1 = min(problem.max_attempts, a0 + _LM_BLOCK)
            xs = np.empty((a1 - a0, ch.n))
            ok = np.zeros(a1 - a0, dtype=np.bool_)
            total += problem.kernels.call(
                "robokin.ik._kernel", "solve_all", *ch.kernel_args(), problem.R_target[i], problem.p_target[i],
                problem.weights, seed, problem.lower, problem.upper, lo_s, hi_s, METHOD_LM, problem.tol_pos,
                problem.tol_rot, problem.max_iterations, STALL, LAMBDA_SCALE, LAMBDA_BIAS, a0, a1,
                problem.random_state, problem.target_keys[i], xs, ok)
            problem.kernels.escalate()
            found.extend(xs[ok])
            a0 = a1
            if deadline == np.inf:
                deadline = _search_clock(problem) + budget
            if found and not ranking:
                break
            if _search_clock(problem) > deadline:
                break
            key = problem.target_keys[i]
            start = np.array([problem.kernels.call("robokin.ik._kernel", "uniform01", problem.random_state, key,
                                                   _SQP_OFFSET + sqp_runs, k) for k in range(ch.n)])
            start = np.where(lo_s < hi_s, lo_s + (hi_s - lo_s) * start, seed)
            sqp_runs += 1
            x = _sqp(problem, residual, start)
            ep, er = residual.errors(x)
            score = ep / problem.tol_pos + er / problem.tol_rot
            if score < best_score:
                best_x, best_score = x, score
            if ep <= 0.5 * problem.tol_pos and er <= 0.5 * problem.tol_rot:
                found.append(x)
                if not ranking:
                    break
            if _search_clock(problem) > deadline:
                break
        if not found:
            return best_x[None, :], total, a0 + sqp_runs - 1
        if problem.all_solutions:
            return np.array(found), total, a0 + sqp_runs - 1
        scores = [_score(objective, x, seed, residual, ch.continuous) for x in found] if ranking else [0.0]
        return found[int(np.argmin(scores))][None, :], total, a0 + sqp_runs - 1
