"""``bio``: BioIK-class memetic multi-goal IK (Ruppel et al., ICRA 2018), on robokin's FK.

Several weighted goals over the whole tree (:mod:`robokin.ik.goals`) are one cost,
``sum_g weight_g ||r_g(q)||^2`` (:mod:`robokin.ik.backends.bio_model`). The search is memetic:

* a small population (16) lives within the limits, started at the seed and at uniform random points;
* each generation the better half takes Levenberg-Marquardt steps on the weighted cost (damping
  lambda = 0.03 E + 1e-9, as the lm backend) and the best of them is polished by LM on the goals
  that have a tolerance only, which finds an exact answer near the weighted optimum;
* the others are replaced by children: recombination of two elites (a uniform blend), a swarm term
  (the child keeps a share of its slot's last move, pulled towards the best, as in particle swarm
  optimisation) and Gaussian mutation whose size adapts (it shrinks while the best improves, grows
  when it stalls); a child now and then is drawn anew (BioIK's extinction);
* when the goals fall into independent parts (goals whose links move by variables no other goal
  uses, such as two arms) and the search stalls, two children per generation are the best with the variables of its
  worst part drawn anew and relearnt by LM: a part stuck in a local minimum restarts alone;
* the search ends when every goal with a tolerance is met and, if other goals shape the answer, the
  best such answer has not improved for ``patience`` generations; or at the generation cap or the
  time budget.

Randomness comes from ``numpy.random.default_rng((random_state, key))``: the same problem and
random_state give the same answer (the time budget only caps the work).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..backend import Backend, Candidates

if TYPE_CHECKING:
    from ..problem import IKProblem
    from .bio_model import GoalModel

__all__ = ["BioBackend", "SearchResult", "memetic_search", "BIO_DEFAULTS"]

BIO_DEFAULTS = {"population": 16, "elites": 3, "max_generations": 300, "patience": 8, "timeout": 1.0}
_LAMBDA_SCALE, _LAMBDA_BIAS = 0.03, 1e-9
_ELITE_STEPS = 2        # weighted LM steps per elite per generation
_POLISH_STEPS = 12      # task-only LM steps of the best per generation
_EXTINCTION = 0.1       # share of children drawn anew
_MAX_BOOST = 1e4        # damping boosts after which a row's LM gives up
_PART_RESTARTS = 2      # children per generation that restart the worst independent part
_PART_PATIENCE = 2      # generations without improvement before they do


@dataclass
class SearchResult:
    """x: the best variables found (n,); feasible: it met the tolerances in the search's own check;
    generations, iterations: generations and LM steps spent."""

    x: np.ndarray
    feasible: bool
    generations: int
    iterations: int


def _lm(model: GoalModel, X: np.ndarray, lower: np.ndarray, upper: np.ndarray, steps: int,
        rows: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, int]:
    """Damped Gauss-Newton (LM) steps on every row of X (P, n), clamped to the limits; only the
    residual rows ``rows`` when given. Returns (X, cost (P,), steps taken)."""
    X = X.copy()
    n = X.shape[1]
    taken = 0
    r, J = model.residuals(X, jacobian=True)
    if rows is not None:
        r, J = r[:, rows], J[:, rows]
    cost = np.sum(r * r, axis=1)
    boost = np.ones(len(X))   # a rejected step is tried again with ten times the damping
    for _ in range(steps):
        lam = (_LAMBDA_SCALE * 0.5 * cost + _LAMBDA_BIAS) * boost
        H = np.swapaxes(J, 1, 2) @ J + lam[:, None, None] * np.eye(n)[None]
        g = np.einsum("pmn,pm->pn", J, r)
        dx = -np.linalg.solve(H, g[..., None])[..., 0]
        # an active set at the limits: a joint on a bound whose step points out of the range is held
        # there and the step is solved again without it (clipping alone stalls on the bound)
        held = ((X <= lower) & (dx < 0)) | ((X >= upper) & (dx > 0))
        if np.any(held):
            rows_held = np.flatnonzero(held.any(axis=1))
            free = ~held[rows_held]
            Jf = J[rows_held] * free[:, None, :]
            Hf = np.swapaxes(Jf, 1, 2) @ Jf + lam[rows_held, None, None] * np.eye(n)[None]
            gf = np.einsum("pmn,pm->pn", Jf, r[rows_held])
            dx[rows_held] = -np.linalg.solve(Hf, gf[..., None])[..., 0] * free
        trial = np.clip(X + dx, lower, upper)
        rt, Jt = model.residuals(trial, jacobian=True)
        if rows is not None:
            rt, Jt = rt[:, rows], Jt[:, rows]
        ct = np.sum(rt * rt, axis=1)
        better = ct < cost
        taken += 1
        boost = np.where(better, np.maximum(1.0, boost * 0.1), boost * 10.0)
        if not np.any(better) and np.all(boost > _MAX_BOOST):
            break
        X[better], r[better], J[better], cost[better] = trial[better], rt[better], Jt[better], ct[better]
    return X, cost, taken


def _feasible(model: GoalModel, x: np.ndarray) -> bool:
    met = model.met(model.errors(model.full(x[None, :])[0]))
    return all(m is None or m for m in met)


def _shape(model: GoalModel, x: np.ndarray, lower: np.ndarray, upper: np.ndarray, rows: np.ndarray,
           rounds: int = 40) -> tuple[np.ndarray, int]:
    """Move the answer x towards the goals without a tolerance while it stays an answer: a weighted
    LM step, then LM on the goals with a tolerance, kept while it meets them and lowers the cost."""
    best = x[None, :].copy()
    best_cost = float(model.cost(best)[0])
    taken = 0
    for _ in range(rounds):
        trial, _, k1 = _lm(model, best, lower, upper, _ELITE_STEPS)
        trial, _, k2 = _lm(model, trial, lower, upper, _POLISH_STEPS, rows)
        taken += k1 + k2
        cost = float(model.cost(trial)[0])
        if not (cost < best_cost - 1e-12 and _feasible(model, trial[0])):
            break
        best, best_cost = trial, cost
    return best[0], taken


def memetic_search(model: GoalModel, lower: np.ndarray, upper: np.ndarray, seed: np.ndarray,
                   sample_lo: np.ndarray, sample_hi: np.ndarray, *, random_state: int = 0, key: int = 0,
                   timeout: float = 1.0, max_generations: int = 300, population: int = 16, elites: int = 3,
                   patience: int = 8) -> SearchResult:
    """The memetic search (see the module docstring) from ``seed`` (n,) within [lower, upper]; new
    individuals are drawn within [sample_lo, sample_hi]."""
    rng = np.random.default_rng((int(random_state), int(key) & 0xFFFFFFFF))
    n = len(seed)
    P, E = max(population, elites + 2), max(1, elites)
    span = np.where(sample_hi > sample_lo, sample_hi - sample_lo, 0.0)
    X = sample_lo + span * rng.random((P, n))
    X[0] = np.clip(seed, lower, upper)
    velocity = np.zeros((P, n))
    sigma = 0.25
    rows = model.task_rows()
    only_tasks = bool(np.all(rows)) or not np.any(rows)
    parts = model.separable()
    best_x, best_cost, best_feasible = X[0].copy(), np.inf, False
    since, iterations, deadline = 0, 0, None
    generations = 0
    while generations < max_generations:
        generations += 1
        cost = model.cost(X)
        order = np.argsort(cost, kind="stable")
        X, velocity, cost = X[order], velocity[order], cost[order]
        top = max(E, P // 2)   # the memetic step: the better half learns (LM) before it breeds
        X[:top], cost[:top], taken = _lm(model, X[:top], lower, upper, _ELITE_STEPS)
        iterations += taken
        order = np.argsort(cost, kind="stable")
        X, velocity, cost = X[order], velocity[order], cost[order]
        candidate = X[:1]
        if np.any(rows) and not only_tasks:
            candidate, _, taken = _lm(model, candidate, lower, upper, _POLISH_STEPS, rows)
            iterations += taken
            X[0] = candidate[0]
        elif only_tasks:
            candidate, _, taken = _lm(model, candidate, lower, upper, _POLISH_STEPS)
            iterations += taken
            X[0] = candidate[0]
        c_total = float(model.cost(candidate)[0])
        r_task, _ = model.residuals(candidate)
        # the tolerances are checked on robokin's FK only once the weighted task residual is small
        feasible = float(np.sum(r_task[0, rows] ** 2)) < 1e-6 * max(1.0, float(rows.sum())) and \
            _feasible(model, candidate[0])
        improved = (feasible and not best_feasible) or (feasible == best_feasible and c_total < best_cost - 1e-12)
        if improved:
            best_x, best_cost, best_feasible = candidate[0].copy(), c_total, feasible
            since = 0
            sigma = max(0.02, sigma * 0.7)
        else:
            since += 1
            sigma = min(0.5, sigma * 1.3)
        if best_feasible and (only_tasks or since >= patience or not np.any(rows)):
            break
        now = time.perf_counter()
        deadline = deadline or now + timeout
        if now > deadline:
            break
        # children: blend of two elites, swarm momentum towards the best, adaptive mutation, extinction
        a = rng.integers(0, E, P - E)
        b = rng.integers(0, max(E, P // 2), P - E)
        u = rng.random((P - E, 1))
        child = X[a] + u * (X[b] - X[a])
        child += 0.5 * velocity[E:] + 0.5 * rng.random((P - E, 1)) * (X[0] - child)
        child += sigma * span * rng.standard_normal((P - E, n))
        fresh = rng.random(P - E) < _EXTINCTION
        child[fresh] = sample_lo + span * rng.random((int(fresh.sum()), n))
        child = np.clip(child, lower, upper)
        if parts and not best_feasible and since >= _PART_PATIENCE:
            # independent parts (two arms): the best with the variables of its worst part drawn anew and
            # that part relearnt, so a part stuck in a local minimum restarts without losing the others
            r_best, _ = model.residuals(X[:1])
            worst = max(parts, key=lambda part: float(np.sum(r_best[0, part[0]] ** 2)))
            if float(np.sum(r_best[0, worst[0]] ** 2)) > 0.0:
                restart = np.repeat(X[:1], _PART_RESTARTS, axis=0)
                own = worst[1]
                restart[:, own] = sample_lo[own] + span[own] * rng.random((_PART_RESTARTS, int(own.sum())))
                restart, _, taken = _lm(model, np.clip(restart, lower, upper), lower, upper, _POLISH_STEPS)
                iterations += taken
                child[-_PART_RESTARTS:] = restart
        velocity[E:] = child - X[E:]
        X[E:] = child
    return SearchResult(best_x, best_feasible, generations, iterations)


class BioBackend(Backend):
    """Memetic multi-goal IK; also solves single-pose problems (one Pose goal)."""

    name = "bio"
    kind = "stochastic"
    description = ("BioIK-class memetic search: a population (evolution and particle swarm) within the limits, "
                   "elites refined by LM; several weighted goals over the whole tree")
    capabilities: ClassVar[frozenset[str]] = frozenset({"pose", "position", "weights", "goals"})

    def solve_goals(self, model: GoalModel, lower: np.ndarray, upper: np.ndarray, seed: np.ndarray,
                    sample_lo: np.ndarray, sample_hi: np.ndarray, **settings: object) -> SearchResult:
        """The goals capability: the variables that best meet ``model``'s goals (see memetic_search).

        Goals without a tolerance only shape the answer, so they must not cost it: when the search on
        the weighted cost meets no answer (the soft goals held the population where the goals with
        a tolerance cannot be met), the goals with a tolerance are searched alone and that answer is
        then moved towards the soft goals, one weighted step and one polish at a time, for as long
        as it stays an answer and the weighted cost falls."""
        from .bio_model import GoalModel

        found = memetic_search(model, lower, upper, seed, sample_lo, sample_hi, **settings)  # type: ignore[arg-type]
        rows = model.task_rows()
        if found.feasible or not rows.any() or rows.all():
            return found
        tasks = [g for g in model.goals if g.has_tolerance and g.weight > 0]
        task_model = GoalModel(model.robot, tasks, model.variables, model.q_fixed, model.lower, model.upper)
        first = memetic_search(task_model, lower, upper, seed, sample_lo, sample_hi, **settings)  # type: ignore[arg-type]
        generations = found.generations + first.generations
        iterations = found.iterations + first.iterations
        if not first.feasible:
            return SearchResult(found.x, False, generations, iterations)
        x, taken = _shape(model, first.x, lower, upper, rows)
        return SearchResult(x, True, generations, iterations + taken)

    def solve(self, problem: IKProblem) -> Candidates:
        from .. import goals as G
        from .bio_model import GoalModel

        ch = problem.chain
        lo_s, hi_s = problem.sample_bounds()
        opts = {k: problem.options.get(k, v) for k, v in BIO_DEFAULTS.items() if k != "timeout"}
        xs, iterations = [], []
        base = problem.base if problem.base != problem.compiled.links[0].name else None
        for i in range(problem.n_targets):
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = problem.R_target[i], problem.p_target[i]
            goal = G.Pose(problem.tip, T, base=base, tol_pos=problem.tol_pos, tol_rot=problem.tol_rot,
                          axis_weights=problem.weights)
            model = GoalModel(problem.robot, [goal], ch.variables, problem.seed[i], problem.lower, problem.upper)
            seed = np.clip(problem.seed_chain[i], problem.lower, problem.upper)
            found = memetic_search(model, problem.lower, problem.upper, seed, lo_s, hi_s,
                                   random_state=problem.random_state, key=int(problem.target_keys[i]),
                                   timeout=problem.timeout, **opts)
            xs.append(found.x[None, :])
            iterations.append(found.iterations)
        return Candidates.stack(xs, iterations, np.zeros(problem.n_targets, dtype=np.int64))
