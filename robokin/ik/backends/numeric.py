"""``lm`` and ``newton``: the attempt loop of :mod:`robokin.ik._kernel`, driven in blocks.

The kernel runs a block of attempts per call; between blocks the driver checks the time budget, so
the budget caps the work without making the answer depend on timing: attempt k always starts from
the same point, whatever the block size or the machine's speed. A single target runs on the calling
thread; a batch runs in parallel over targets (ranges of them on the kernel threads, robokin._threads).

A single target's first block runs the kernel interpreted (``problem.kernels``, see
:func:`robokin.ik.problem.kernel_form`): most targets converge within it, in milliseconds and
without compiled code. The blocks after it run compiled; the attempts are the same either way, so
the answer does not depend on which form ran them.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..backend import Backend, Candidates

if TYPE_CHECKING:
    from ..problem import IKProblem

__all__ = ["LMBackend", "NewtonBackend", "run_attempts", "LAMBDA_SCALE", "LAMBDA_BIAS", "STALL"]

#: lm damping lambda = LAMBDA_SCALE * E + LAMBDA_BIAS, E = 1/2 e^T W e (tuned on Panda, PUMA, UR5)
LAMBDA_SCALE = 0.03
LAMBDA_BIAS = 1e-9
#: an attempt ends when the error has not improved by 1 % for this many iterations
STALL = 5
_FIRST_BLOCK = 8       # attempts in the first kernel call; later blocks double up to _MAX_BLOCK
_MAX_BLOCK = 128


def _common(problem: IKProblem) -> tuple:
    ch = problem.chain
    lo_s, hi_s = problem.sample_bounds()
    return ch.kernel_args(), lo_s, hi_s


_KERNEL = "robokin.ik._kernel"
METHOD_LM, METHOD_NEWTON = 0, 1   # the kernel's method codes (robokin.ik._kernel)


def _next_block(block: int, done_attempts: int, seconds: float, remaining: float) -> int:
    """The next block's attempts: twice the last, up to _MAX_BLOCK, and no more than the time
    left allows at the last block's pace (a long chain's attempts take milliseconds each: a block
    sized by count alone would overrun the budget many times over)."""
    nxt = min(2 * block, _MAX_BLOCK)
    if done_attempts > 0 and seconds > 0.0:
        nxt = min(nxt, max(1, int(remaining / (seconds / done_attempts))))
    return nxt


def _search_clock(problem: IKProblem) -> float:
    """Seconds on a clock that stops while kernels load or compile: the budget is the search's."""
    return time.perf_counter() - problem.kernels.load_s


def run_attempts(problem: IKProblem, method: int, max_attempts: int, max_iterations: int) -> Candidates:
    """Run the attempt loop for every target: the first converged attempt of each, or its closest."""
    if problem.n_targets == 1:
        return _run_one(problem, method, max_attempts, max_iterations)
    args, lo_s, hi_s = _common(problem)
    N, n = problem.n_targets, problem.chain.n
    seeds = np.ascontiguousarray(np.clip(problem.seed_chain, problem.lower, problem.upper))
    tail = (problem.weights, )
    stall = STALL if method == METHOD_LM else max_iterations
    keys = problem.target_keys
    x_out = np.empty((N, n))
    attempt_out = np.full(N, -1, dtype=np.int64)
    iters = np.zeros(N, dtype=np.int64)
    errors = np.full((N, 2), np.inf)
    budget = problem.timeout * max(1, N / 2)
    deadline = None   # set after the first call: compiling or loading the kernel is not the search's time
    done = np.zeros(N, dtype=bool)
    best_x = seeds.copy()
    best_score = np.full(N, np.inf)
    a0, block = 0, _FIRST_BLOCK
    scale = np.array([1.0 / problem.tol_pos, 1.0 / problem.tol_rot])
    while a0 < max_attempts and not np.all(done):
        a1 = min(max_attempts, a0 + block)
        t_block = _search_clock(problem)
        problem.kernels.call_ranges(_KERNEL, "solve_batch", N, *args, problem.R_target, problem.p_target, *tail, seeds,
                             problem.lower, problem.upper, lo_s, hi_s, method, problem.tol_pos, problem.tol_rot,
                             max_iterations, stall, LAMBDA_SCALE, LAMBDA_BIAS, a0, a1, problem.random_state, keys,
                             ~done, x_out, attempt_out, iters, errors)
        score = errors @ scale
        better = ~done & (score < best_score)
        best_x[better], best_score[better] = x_out[better], score[better]
        done |= attempt_out >= 0
        now = _search_clock(problem)
        deadline = deadline or now + budget
        if now > deadline:
            a0 = a1
            break
        a0, block = a1, _next_block(block, a1 - a0, now - t_block, deadline - now)
    restarts = np.where(attempt_out >= 0, attempt_out, a0 - 1).astype(np.int64)
    return Candidates(best_x[:, None, :], iters, restarts)


def _run_one(problem: IKProblem, method: int, max_attempts: int, max_iterations: int) -> Candidates:
    """run_attempts for one target, on the calling thread, with as little Python around it as can be.
    The first block runs in the problem's kernel form; the later ones compiled (see the module)."""
    args, lo_s, hi_s = _common(problem)
    seed = np.clip(problem.seed_chain[0], problem.lower, problem.upper)
    stall = STALL if method == METHOD_LM else max_iterations
    key = problem.target_keys[0]
    x, best_x = np.empty(problem.chain.n), seed
    best_score, total, a0, block, deadline = np.inf, 0, 0, _FIRST_BLOCK, None
    while a0 < max_attempts:
        a1 = min(max_attempts, a0 + block)
        t_block = _search_clock(problem)
        a, it, ep, er = problem.kernels.call(
            _KERNEL, "solve_first", *args, problem.R_target[0], problem.p_target[0], problem.weights, seed,
            problem.lower, problem.upper, lo_s, hi_s, method, problem.tol_pos, problem.tol_rot, max_iterations,
            stall, LAMBDA_SCALE, LAMBDA_BIAS, a0, a1, problem.random_state, key, x)
        total += it
        if a >= 0:
            return Candidates(x[None, None, :], np.array([total]), np.array([a]))
        problem.kernels.escalate()
        score = ep / problem.tol_pos + er / problem.tol_rot
        if score < best_score:
            best_score, best_x = score, x.copy()
        now = _search_clock(problem)
        deadline = deadline or now + problem.timeout
        if now > deadline:
            a0 = a1
            break
        a0, block = a1, _next_block(block, a1 - a0, now - t_block, deadline - now)
    return Candidates(best_x[None, None, :], np.array([total]), np.array([a0 - 1]))


def run_all(problem: IKProblem, method: int, max_attempts: int, max_iterations: int) -> Candidates:
    """Every attempt run to its end for each target; the converged ones, distinct, as candidates."""
    args, lo_s, hi_s = _common(problem)
    N, n = problem.n_targets, problem.chain.n
    seeds = np.ascontiguousarray(np.clip(problem.seed_chain, problem.lower, problem.upper))
    stall = STALL if method == METHOD_LM else max_iterations
    keys = problem.target_keys
    per_target, iters, restarts = [], [], []
    deadline = None   # set after the first call: compiling or loading the kernel is not the search's time
    for i in range(N):
        found: list[np.ndarray] = []
        total, a0, block = 0, 0, _FIRST_BLOCK
        while a0 < max_attempts and (deadline is None or _search_clock(problem) <= deadline):
            a1 = min(max_attempts, a0 + block)
            xs = np.empty((a1 - a0, n))
            ok = np.zeros(a1 - a0, dtype=np.bool_)
            t_block = _search_clock(problem)
            total += problem.kernels.call(
                _KERNEL, "solve_all", *args, problem.R_target[i], problem.p_target[i], problem.weights, seeds[i],
                problem.lower, problem.upper, lo_s, hi_s, method, problem.tol_pos, problem.tol_rot,
                max_iterations, stall, LAMBDA_SCALE, LAMBDA_BIAS, a0, a1, problem.random_state, keys[i], xs, ok)
            problem.kernels.escalate()
            found.extend(xs[ok])
            now = _search_clock(problem)
            deadline = deadline or now + problem.timeout * N
            a0, block = a1, _next_block(block, a1 - a0, now - t_block, deadline - now)
        per_target.append(_distinct(np.array(found).reshape(-1, n)))
        iters.append(total)
        restarts.append(a0 - 1)
    return Candidates.stack(per_target, iters, restarts)


def _distinct(x: np.ndarray, tol: float = 1e-4) -> np.ndarray:
    """Rows of x that differ from every earlier kept row by more than tol somewhere (clusters of
    attempts that converged to the same solution collapse to their first member)."""
    kept: list[np.ndarray] = []
    for row in x:
        if all(np.max(np.abs(row - k)) > tol for k in kept):
            kept.append(row)
    return np.array(kept).reshape(-1, x.shape[1])


class _CompiledLoop(Backend):
    method: ClassVar[int] = 0
    #: (max_attempts, max_iterations) used unless the caller gives them; None: the problem's defaults
    own_budget: ClassVar[tuple[int, int] | None] = None
    capabilities = frozenset({"pose", "position", "weights", "batch", "all"})
    requires = ("numba",)

    def budget(self, problem: IKProblem) -> tuple[int, int]:
        attempts, iterations = problem.max_attempts, problem.max_iterations
        if self.own_budget is not None:
            if "max_attempts" not in problem.explicit:
                attempts = self.own_budget[0]
            if "max_iterations" not in problem.explicit:
                iterations = self.own_budget[1]
        return attempts, iterations

    def solve(self, problem: IKProblem) -> Candidates:
        attempts, iterations = self.budget(problem)
        if problem.all_solutions:
            return run_all(problem, self.method, max(attempts, 64), iterations)
        return run_attempts(problem, self.method, attempts, iterations)


class LMBackend(_CompiledLoop):
    """Levenberg-Marquardt with error-scaled damping and random restarts."""

    name = "lm"
    description = "Levenberg-Marquardt, error-scaled damping (Sugihara 2011), limits, random restarts; compiled"
    method = METHOD_LM


class NewtonBackend(_CompiledLoop):
    """KDL's ChainIkSolverPos_NR_JL: Newton steps through a truncated pseudo-inverse, clamped to the
    limits, from the seed only (KDL has no restarts; raise ``max_attempts`` to add them)."""

    name = "newton"
    description = "Newton-Raphson, truncated pseudo-inverse, joint-limit clamping (KDL's NR_JL); compiled"
    method = METHOD_NEWTON
    own_budget = (1, 100)  # KDL's defaults: no restarts, 100 iterations
