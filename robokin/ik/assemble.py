"""From a backend's candidates to the result: verify, keep what is valid, order, deduplicate.

Shared by every backend. Vectorised over targets and candidates, with the greedy deduplication
compiled (:mod:`._verify_kernel`, ``choose_one`` and ``choose_batch``): a Python step is taken only per target that
failed, to write its reason.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import numpy as np

from .result import IKBatchResult, IKResult
from .verify import verify

if TYPE_CHECKING:
    from .backend import Candidates
    from .problem import IKProblem

__all__ = ["assemble", "DEDUP_TOL"]

#: candidates closer than this in every chain variable [rad, m] are one solution
DEDUP_TOL = 1e-6
_CHOOSE = "robokin.ik._verify_kernel"


def _elapsed(problem: IKProblem, start: float) -> float:
    """The solve's time: since ``start``, less the time spent loading or compiling kernels."""
    return max(time.perf_counter() - start - problem.kernels.load_s, 0.0)


def _reason(problem: IKProblem, i: int, any_candidate: bool, any_in_limits: bool, pos: float, rot: float,
            restarts: int, note: str | None) -> str:
    tol = f"{problem.tol_pos:g} m" + ("" if problem.position_only else f" and {problem.tol_rot:g} rad")
    if note:
        text = note
    elif not any_candidate:
        text = "the backend proposed no configuration"
    elif not any_in_limits:
        text = "every configuration the backend proposed violates the joint limits"
    else:
        closest = f"{pos:.3g} m" + ("" if problem.position_only else f", {rot:.3g} rad")
        text = (f"no configuration within the joint limits reaches the target to {tol} "
                f"({restarts + 1} attempt{'s' if restarts else ''}; closest: {closest})")
    distance = float(np.linalg.norm(problem.p_target[i]))
    reach = problem.reach()
    if distance > reach:
        text += (f"; the target is {distance:.4g} m from the origin of {problem.base!r}, beyond the chain's "
                 f"reach of at most {reach:.4g} m ({distance - reach:.3g} m too far)")
    return text


def _collision_step(problem: IKProblem, x: np.ndarray, owner: np.ndarray, ok: np.ndarray,
                    collided: dict[int, Any] | None) -> tuple[np.ndarray, dict[int, str]]:
    """``ok`` less the colliding candidates, and the reason of each target left with none
    (:mod:`.collision_step`, run after the verification on the candidates that passed it); those
    targets go into ``collided`` too (target -> (first pair, solutions rejected)) when given."""
    from .collision_step import reason_of

    ok, rejected = problem.collision.reject(problem, x, owner, ok)
    if collided is not None:
        collided.update(rejected)
    return ok, {t: reason_of(r) for t, r in rejected.items()}


def _assemble_single(problem: IKProblem, candidates: Candidates, solver: str, start: float,
                     explain: bool = True, collided: dict[int, Any] | None = None) -> IKResult:
    """assemble() for one target whose candidates are all present: the same rules on 1-D arrays."""
    K = candidates.x.shape[1]
    x, in_limits, pos, rot, ok = verify(problem, candidates.x[0], np.zeros(K, dtype=np.int64))
    why: dict[int, str] = {}
    if problem.collision is not None:
        ok, why = _collision_step(problem, x, np.zeros(K, dtype=np.int64), ok, collided)
    seed = problem.seed_chain[0]
    idx = np.empty(K, dtype=np.int64)
    count, pick = problem.kernels.call(_CHOOSE, "choose_one", x, ok, in_limits, pos, rot, seed,
                                       float(problem.tol_pos), float(problem.tol_rot),
                                       bool(problem.all_solutions), DEDUP_TOL, idx)
    idx = idx[:count]
    success = count > 0
    q = problem.seed[0].copy()
    if pick >= 0 and (success or np.isfinite(pos[pick])):
        q[problem.chain.variables] = x[pick]
        chosen = (float(pos[pick]), float(rot[pick]))
    else:  # nothing within the limits: the clamped seed and its errors
        q[problem.chain.variables] = np.clip(seed, problem.lower, problem.upper)
        _, _, p0, r0, _ = verify(problem, q[problem.chain.variables][None, :], np.zeros(1, dtype=np.int64))
        chosen = (float(p0[0]), float(r0[0]))
    reason = None if success or not explain else _reason(problem, 0, True, bool(in_limits.any()), chosen[0], chosen[1],
                                          int(candidates.restarts[0]),
                                          why.get(0) or (candidates.notes[0] if candidates.notes else None))
    sols = np.repeat(problem.seed[:1], count, axis=0)
    sols[:, problem.chain.variables] = x[idx]
    labels = tuple(candidates.branches[0, idx].tolist()) if candidates.branches is not None else ()
    errors = np.empty((count, 2))
    errors[:, 0], errors[:, 1] = pos[idx], rot[idx]
    return IKResult(success=success, q=q, solutions=sols, position_error=chosen[0], rotation_error=chosen[1],
                    solution_errors=errors, solver=solver,
                    iterations=int(candidates.iterations[0]), restarts=int(candidates.restarts[0]),
                    time_s=_elapsed(problem, start), reason=reason, base=problem.base, tip=problem.tip,
                    joint_names=problem.compiled.joint_names, chain_joints=problem.chain.names, branches=labels,
                    position_only=problem.position_only)


def assemble(problem: IKProblem, candidates: Candidates, solver: str, start: float, explain: bool = True,
             collided: dict[int, Any] | None = None) -> IKResult | IKBatchResult:
    """Verify the candidates (robokin's FK, limits, tolerances) and build the result; without
    ``explain`` a failed target's ``reason`` is left None (the collision step assembles again).
    ``collided`` receives the targets whose every solution collides (see :func:`_collision_step`)."""
    N, K, n = candidates.x.shape
    if N == 1 and not problem.batched and not np.isnan(candidates.x).any():
        return _assemble_single(problem, candidates, solver, start, explain, collided)
    flat = candidates.x.reshape(N * K, n)
    present = ~np.any(np.isnan(flat), axis=1) if n else np.ones(N * K, dtype=bool)
    x = np.zeros((N * K, n))
    in_limits = np.zeros(N * K, dtype=bool)
    pos = np.full(N * K, np.inf)
    rot = np.full(N * K, np.inf)
    ok = np.zeros(N * K, dtype=bool)
    owner = np.repeat(np.arange(N), K)
    if np.all(present):
        x, in_limits, pos, rot, ok = verify(problem, flat, owner)
    elif np.any(present):
        x[present], in_limits[present], pos[present], rot[present], ok[present] = verify(
            problem, flat[present], owner[present])
    why: dict[int, str] = {}
    if problem.collision is not None:
        ok, why = _collision_step(problem, x, owner, ok, collided)
    x, in_limits, pos, rot, ok, present = (a.reshape(N, K, *a.shape[1:])
                                           for a in (x, in_limits, pos, rot, ok, present))
    seeds = problem.seed_chain
    # per target, compiled: the solutions nearest the seed first (deduplicated with all_solutions),
    # and the chosen candidate: the nearest solution, or on failure the closest candidate in limits
    idx = np.empty((N, K), dtype=np.int64)
    count = np.empty(N, dtype=np.int64)
    pick = np.empty(N, dtype=np.int64)
    problem.kernels.call(_CHOOSE, "choose_batch", x, ok, in_limits, pos, rot, seeds, float(problem.tol_pos),
                         float(problem.tol_rot), bool(problem.all_solutions), DEDUP_TOL, idx, count, pick)
    success = count > 0
    has = pick >= 0
    rows = np.arange(N)
    safe = np.where(has, pick, 0)
    chosen_x = np.where(has[:, None], x[rows, safe], np.clip(seeds, problem.lower, problem.upper))
    chosen_pos = np.where(has, pos[rows, safe], np.nan)
    chosen_rot = np.where(has, rot[rows, safe], np.nan)
    if not np.all(has):  # no candidate within the limits: report the (clamped) seed's errors
        missing = np.flatnonzero(~has)
        _, _, chosen_pos[missing], chosen_rot[missing], _ = verify(problem, chosen_x[missing], missing)
    reasons: list[str | None] = [None] * N
    for i in np.flatnonzero(~success) if explain else ():
        reasons[i] = _reason(problem, int(i), bool(present[i].any()), bool(in_limits[i].any()),
                             float(chosen_pos[i]), float(chosen_rot[i]), int(candidates.restarts[i]),
                             why.get(int(i)) or (candidates.notes[i] if candidates.notes else None))
    q = problem.seed.copy()
    q[:, problem.chain.variables] = chosen_x
    # the kept solutions, packed to the front of each row
    width = max(1, int(count.max())) if problem.all_solutions else 1
    src = idx[:, :width]                                    # candidate index of each kept solution
    valid = np.arange(width)[None, :] < count[:, None]
    sol_x = x[rows[:, None], src]
    sol_pos = np.where(valid, pos[rows[:, None], src], np.nan)
    sol_rot = np.where(valid, rot[rows[:, None], src], np.nan)
    labels = None
    if candidates.branches is not None:
        labels = np.where(valid, candidates.branches[rows[:, None], src], "")
    common = dict(solver=solver, base=problem.base, tip=problem.tip, joint_names=problem.compiled.joint_names,
                  chain_joints=problem.chain.names, position_only=problem.position_only)
    elapsed = _elapsed(problem, start)
    if not problem.batched:
        k = int(valid[0].sum())
        sols = np.repeat(problem.seed[:1], k, axis=0)
        sols[:, problem.chain.variables] = sol_x[0, :k]
        return IKResult(success=bool(success[0]), q=q[0], solutions=sols,
                        position_error=float(chosen_pos[0]), rotation_error=float(chosen_rot[0]),
                        solution_errors=np.stack([sol_pos[0, :k], sol_rot[0, :k]], axis=1),
                        iterations=int(candidates.iterations[0]), restarts=int(candidates.restarts[0]),
                        time_s=elapsed, reason=reasons[0],
                        branches=tuple(str(b) for b in labels[0, :k]) if labels is not None else (), **common)
    solutions = sol_errors = None
    if problem.all_solutions:
        solutions = np.repeat(problem.seed[:, None, :], width, axis=1)
        solutions[:, :, problem.chain.variables] = sol_x
        solutions[~valid] = np.nan
        sol_errors = np.stack([sol_pos, sol_rot], axis=2)
    return IKBatchResult(success=success, q=q, position_error=chosen_pos, rotation_error=chosen_rot,
                         iterations=candidates.iterations.copy(), restarts=candidates.restarts.copy(),
                         time_s=elapsed, reason=tuple(reasons), solutions=solutions,
                         valid=valid if problem.all_solutions else None, solution_errors=sol_errors,
                         branches=labels if problem.all_solutions else None, **common)
