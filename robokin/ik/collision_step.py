"""Collision-free IK (``collision_free=True``): a step after the verification, and the restarts.

The verification (:mod:`.verify`, compiled) decides whether a candidate is a solution by the
limits and the tolerances; this step then rejects, among the candidates that passed, those whose
links collide (the full robot configuration: the candidate on the chain, the seed elsewhere),
checked with coal (:mod:`robokin.collision`). The pairs checked are every pair of links with
collision geometry less the adjacent ones and the pairs the SRDF disables; without an SRDF, less
the pairs already in collision at the default configuration (the Setup Assistant's "Default"),
which are part of the design rather than a collision.

A numeric backend returns the first attempt that converged; when the result has targets without a
solution whose answers collided, :func:`restart_colliding` runs the backend again for those
targets only, from new seeds (random configurations within the limits, drawn from the target's key
and the draw number), up to :data:`RESTARTS` times, adds what it finds to the candidates, and the
result is assembled again. A target whose answer is free costs one check;
verdicts are kept per configuration, so no configuration is checked twice.
"""

from __future__ import annotations

import dataclasses
import os
import time
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from ..collision import Pair, SelfCollision
    from ..model import Robot
    from .backend import Backend, Candidates
    from .problem import IKProblem

__all__ = ["CollisionStep", "collision_step", "restart_colliding", "ROUNDS", "RESTARTS"]

#: restarts after a colliding answer: the backend runs again from a new random seed (its own
#: attempts after that one as usual) for the targets left
RESTARTS = 16
#: the bio backend's searches again after a colliding answer
ROUNDS = 16


class CollisionStep:
    """Self-collision verdicts of full configurations, remembered per configuration.

    Args:
        checker: the pairs to check (:class:`robokin.collision.SelfCollision`).
        package_paths: where its meshes were found (a copy sent to another process, a Dask worker,
            loads the geometry again from them: coal's objects do not travel).
    """

    def __init__(self, checker: SelfCollision, package_paths: Iterable[str] = ()) -> None:
        self._checker: SelfCollision | None = checker
        self._spec = (checker.robot, checker.pairs, tuple(package_paths), checker.margin)
        self._memo: dict[bytes, Pair | None] = {}
        self.checked = 0

    @property
    def checker(self) -> SelfCollision:
        if self._checker is None:
            from ..collision import SelfCollision, collision_geometry

            robot, pairs, roots, margin = self._spec
            geometry = collision_geometry(robot, package_paths=roots, links=sorted({n for p in pairs for n in p}))
            self._checker = SelfCollision(robot, geometry, pairs, margin=margin)
        return self._checker

    def __getstate__(self) -> dict[str, Any]:
        return {"_checker": None, "_spec": self._spec, "_memo": {}, "checked": 0}

    def first_pair(self, Q: np.ndarray) -> list[Pair | None]:
        """The first colliding pair (or None) of each full configuration Q (M, dof)."""
        keys = [row.tobytes() for row in np.ascontiguousarray(Q, dtype=float)]
        todo = [k for k, key in enumerate(keys) if key not in self._memo]
        if todo:
            hits = self.checker.collisions(Q[todo], first=True)
            self.checked += len(todo)
            for k, row in zip(todo, hits):
                first = int(np.argmax(row)) if row.any() else -1
                self._memo[keys[k]] = self.checker.pairs[first] if first >= 0 else None
        return [self._memo[key] for key in keys]

    def reject(self, problem: IKProblem, x: np.ndarray, target_index: np.ndarray, ok: np.ndarray
               ) -> tuple[np.ndarray, dict[int, tuple[Pair, int]]]:
        """``ok`` less the candidates that collide, and per target whose solutions all collided the
        first pair met and how many solutions were rejected.

        Args:
            x: candidates, verified and wrapped, shape (M, n); target_index (M,); ok (M,).
        """
        ok = ok.copy()
        passed = np.flatnonzero(ok)
        if not len(passed):
            return ok, {}
        Q = problem.seed[target_index[passed]].copy()
        Q[:, problem.chain.variables] = x[passed]
        rejected: dict[int, tuple[Pair, int]] = {}
        for k, hit in zip(passed, self.first_pair(Q)):
            if hit is not None:
                ok[k] = False
                t = int(target_index[k])
                first, count = rejected.get(t, (hit, 0))
                rejected[t] = (first, count + 1)
        still = set(target_index[ok].tolist())
        return ok, {t: v for t, v in rejected.items() if t not in still}


def reason_of(rejected: tuple[Pair, int]) -> str:
    """The reason for a target whose every solution collides."""
    (a, b), count = rejected
    many = f"all {count} solutions found collide" if count > 1 else "the solution found collides"
    return f"{many} with the robot itself: link {a!r} with link {b!r} (the first pair met)"


def collision_step(robot: Robot, *, srdf: Any = None, package_paths: Iterable[str | os.PathLike[str]] = (),
                   margin: float = 0.0) -> CollisionStep:
    """The step for ``robot``: its collision geometry, the pairs to check, and the SRDF's exclusions.

    Args:
        srdf: an :class:`robokin.io.srdf.Srdf`, a path to one, or None (the SRDF beside the robot's
            file by the ROS layout, if there is one).
        package_paths: roots for ``package://`` meshes.
        margin: pairs closer than this [m] count as colliding.

    Raises:
        MissingDependencyError: coal is not installed.
    """
    from ..collision import SelfCollision, collision_geometry, default_configuration
    from ..io.srdf import Srdf, read_srdf
    from ..io.srdf_groups import srdf_for

    if srdf is not None and not isinstance(srdf, Srdf):
        srdf = read_srdf(srdf)
    elif srdf is None and robot.source:
        srdf = srdf_for(robot.source)
    roots = [os.fspath(p) for p in package_paths]
    geometry = collision_geometry(robot, package_paths=roots)
    disabled = set(srdf.disabled_pairs()) if srdf is not None else set()
    checker = SelfCollision.all_pairs(robot, geometry, disabled=disabled, margin=margin)
    if srdf is None:
        at_default = checker.colliding_pairs(default_configuration(robot.compiled))
        if at_default:
            checker = SelfCollision(robot, geometry, [p for p in checker.pairs if p not in set(at_default)],
                                    margin=margin)
    return CollisionStep(checker, roots)


def _free(problem: IKProblem, x: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Whether some candidate of each target of ``targets`` is a collision-free solution, shape
    (len(targets),); x holds their candidates, shape (len(targets), K, n)."""
    from .verify import verify

    _, K, n = x.shape
    flat = x.reshape(len(targets) * K, n)
    owner = np.repeat(np.arange(len(targets)), K)
    present = ~np.any(np.isnan(flat), axis=1) if n else np.ones(len(flat), dtype=bool)
    free = np.zeros(len(targets), dtype=bool)
    if present.any():
        verified, _, _, _, ok = verify(problem, flat[present], targets[owner[present]])
        kept, _ = problem.collision.reject(problem, verified, targets[owner[present]], ok)
        free[np.unique(owner[present][kept])] = True
    return free


#: attempt numbers the restart rounds draw their seeds from (the backends' attempts never reach them)
_ROUND_ATTEMPT = 1 << 40


def _round_seeds(problem: IKProblem, targets: np.ndarray, draws: np.ndarray) -> np.ndarray:
    """Full seeds for restarts of the targets ``targets`` (M,): the chain at a random point within
    the limits (the same counter-based draws as the backends' restarts, keyed on the target, the
    random state and the draw number ``draws`` (M,)), the rest as the original seed."""
    lo, hi = problem.sample_bounds()
    seeds = problem.seed[targets].copy()
    n = problem.chain.n
    uniform = problem.kernels.function("robokin.ik._kernel", "uniform01")
    problem.kernels.call("robokin.ik._kernel", "uniform01", problem.random_state, 0, _ROUND_ATTEMPT, 0)
    keys = problem.target_keys[targets].tolist()
    for row, (key, draw) in enumerate(zip(keys, draws.tolist())):
        u = np.array([uniform(problem.random_state, key, _ROUND_ATTEMPT + draw, k) for k in range(n)])
        chain = seeds[row, problem.chain.variables]
        seeds[row, problem.chain.variables] = np.where(lo < hi, lo + (hi - lo) * u, chain)
    return seeds


def restart_colliding(problem: IKProblem, backend: Backend, candidates: Candidates, targets: np.ndarray
                      ) -> Candidates | None:
    """Run ``backend`` again for the targets ``targets`` (indices), whose solutions all collide
    (see the module); the candidates with what the restarts found, or None when there is nothing
    to restart.

    Only the answers a restart adds are verified and checked."""
    from .backend import Candidates

    if problem.all_solutions or backend.kind != "numeric" or not len(targets):
        return None
    free = np.zeros(len(targets), dtype=bool)
    deadline = time.perf_counter() + problem.timeout * max(1, len(targets) / 2)
    problem.kernels.escalate()   # the search outgrew a quick answer: the restarts run compiled
    position = {int(t): r for r, t in enumerate(targets)}
    for draw in range(RESTARTS):
        need = targets[~free]
        if not len(need) or time.perf_counter() > deadline:
            break
        sub = dataclasses.replace(
            problem, R_target=problem.R_target[need], p_target=problem.p_target[need],
            seed=_round_seeds(problem, need, np.full(len(need), draw)), batched=len(need) > 1 or problem.batched,
            random_state=(problem.random_state * 1_000_003 + draw + 1) % (1 << 62))
        found = backend.solve(sub)
        N, K, n = candidates.x.shape
        x = np.full((N, K + found.x.shape[1], n), np.nan)
        x[:, :K] = candidates.x
        x[need, K:] = found.x
        iterations, restarts = candidates.iterations.copy(), candidates.restarts.copy()
        iterations[need] += found.iterations
        restarts[need] += found.restarts + 1
        candidates = Candidates(x, iterations, restarts, None, candidates.notes)
        free[[position[int(t)] for t in need]] |= _free(problem, found.x, need)
    return candidates


def search_without_collision(robot: Robot, avoid: list[Any], search: Any, found: Any, key: int, q_seed: np.ndarray,
                             variables: np.ndarray, bounds: tuple[np.ndarray, np.ndarray], deadline: float
                             ) -> tuple[Any, Any]:
    """The bio backend's ``avoid_self_collision``: run ``search(key, start)`` again, from a random
    start within ``bounds`` and a new key, while its answer has a checked pair closer than the
    largest margin asked (up to :data:`ROUNDS` times, and while time is left); return (the answer
    kept, a function q -> shortfall [m])."""
    goal = max(avoid, key=lambda g: g.margin)
    step = collision_step(robot, srdf=goal.srdf, package_paths=goal.package_paths, margin=goal.margin)

    def shortfall(q: np.ndarray) -> float:
        clear = step.checker.clearances(q)
        return float(max(0.0, goal.margin - clear.min())) if len(clear) else 0.0

    def full(x: Any) -> np.ndarray:
        q = q_seed.copy()
        q[variables] = np.asarray(x, dtype=float)
        return q

    best, best_short = found, shortfall(full(found.x))
    for round_ in range(1, ROUNDS + 1):
        if (best.feasible and best_short <= 0.0) or time.perf_counter() > deadline:
            break
        rng = np.random.default_rng([int(key) & ((1 << 63) - 1), round_])
        lo, hi = bounds
        again = search((key * 1_000_003 + round_) % (1 << 62), lo + (hi - lo) * rng.random(len(lo)))
        short = shortfall(full(again.x))
        if (again.feasible, -short) > (best.feasible, -best_short):
            best, best_short = again, short
    return best, shortfall
