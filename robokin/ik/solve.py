"""``robokin.ik``: build the problem, pick the backend, verify what it proposes, build the result."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError, SolverUnavailableError
from .backend import Candidates
from .problem import build_problem
from .registry import get_entry, registered
from .result import IKBatchResult, IKResult
from .verify import verify

if TYPE_CHECKING:
    from ..model import Robot
    from .backend import Backend
    from .problem import IKProblem

__all__ = ["ik", "select_backend", "DEDUP_TOL"]

#: candidates closer than this in every chain variable [rad, m] are one solution
DEDUP_TOL = 1e-6


def select_backend(solver: str, problem: IKProblem) -> tuple[str, Backend]:
    """The backend for ``solver`` (``"auto"``: ``analytic`` where it applies, else ``lm``).

    Raises:
        UnknownNameError, SolverUnavailableError: see :func:`robokin.ik.registry.get_backend`.
        ModelError: the named backend cannot solve this problem (the reason is given).
    """
    if solver == "auto":
        entry = registered("analytic")
        if entry is not None and entry.available:
            try:
                backend = entry.backend()
                if backend.applies(problem) is None:
                    return "analytic", backend
            except SolverUnavailableError:
                pass
        solver = "lm"
    backend = get_entry(solver).backend()
    reason = backend.applies(problem)
    if reason is not None:
        raise ModelError(f"solver {solver!r} cannot solve this problem: {reason}")
    return solver, backend


def ik(robot: Robot, target: Any = None, *, tip: str | None = None, base: str | None = None,
       solver: str = "auto", seed: Any = None, all_solutions: bool = False, position_only: bool = False,
       goals: Any = None, **options: Any) -> IKResult | IKBatchResult:
    """Inverse kinematics of the chain base -> tip.

    Args:
        robot: a loaded description.
        target: T_base_tip, shape (4, 4), or N of them (N, 4, 4); or positions (3,) / (N, 3) [m].
        tip: the link to place; base: the frame of the target (None: the root link).
        solver: a registered backend name (``robokin.ik.available_solvers()``) or ``"auto"``.
        seed: the start, a full robot vector (dof,) or (N, dof), or a mapping name -> value.
        all_solutions: every distinct solution the backend finds (``solutions``; batched also
            ``valid``), ordered nearest the seed first.
        position_only: ignore the orientation.
        goals: several goals over the tree (``robokin.ik.goals``), for a backend with ``goals``.
        **options: ``weights``, ``limits``, ``tol_pos``, ``tol_rot``, ``timeout``,
            ``max_attempts``, ``max_iterations``, ``random_state``, and backend options.

    Returns:
        An IKResult for one target, an IKBatchResult for N.

    The answer is verified by robokin's own FK: every solution lies within the joint limits (and
    the limits of mimic joints), continuous joints are wrapped to within pi of the seed, and the
    errors are recomputed, never taken from the backend.
    """
    start = time.perf_counter()
    if goals is not None:
        from .goals_solve import solve_goals

        return solve_goals(robot, goals, solver=solver, seed=seed, **options)
    if tip is None:
        raise ModelError("ik needs the tip link (tip=...)")
    if target is None:
        raise ModelError("ik needs a target: a pose (4, 4), poses (N, 4, 4) or positions (3,) / (N, 3)")
    problem = build_problem(robot, target, tip=tip, base=base, seed=seed, position_only=position_only,
                            all_solutions=all_solutions, **options)
    name, backend = select_backend(solver, problem)
    candidates = backend.solve(problem)
    return assemble(problem, candidates, name, start)


def _dedup_sorted(x: np.ndarray, seed: np.ndarray) -> np.ndarray:
    """Indices of distinct rows of x (K, n), nearest the seed first: a row is kept when it is farther than
    DEDUP_TOL (in some variable) from every row kept before it. The distances are computed in one array
    operation (all pairs up to 1024 rows, else each row against the kept ones), not pair by pair."""
    order = np.argsort(np.sum((x - seed) ** 2, axis=1), kind="stable")
    xs = x[order]
    K = len(xs)
    keep = np.ones(K, dtype=bool)
    if K <= 1024:
        near = np.max(np.abs(xs[:, None, :] - xs[None, :, :]), axis=2) <= DEDUP_TOL
        near[np.tril_indices(K)] = False          # only earlier rows count, and not a row itself
        if near.any():
            for k in np.flatnonzero(near.any(axis=0)):
                keep[k] = not np.any(near[:k, k] & keep[:k])
    else:
        for k in range(1, K):
            keep[k] = not np.any(np.max(np.abs(xs[:k][keep[:k]] - xs[k]), axis=1) <= DEDUP_TOL)
    return order[keep].astype(np.int64)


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
                f"({restarts + 1} attempts; closest: {closest})")
    distance = float(np.linalg.norm(problem.p_target[i]))
    reach = problem.reach()
    if distance > reach:
        text += (f"; the target is {distance:.4g} m from the origin of {problem.base!r}, beyond the chain's "
                 f"reach of at most {reach:.4g} m ({distance - reach:.3g} m too far)")
    return text


def _assemble_one(problem: IKProblem, candidates: Candidates, solver: str, start: float) -> IKResult:
    """assemble() for one target and one candidate, the common case, without the general bookkeeping."""
    x, in_limits, pos, rot, ok = verify(problem, candidates.x[0], np.zeros(1, dtype=np.int64))
    q = problem.seed[0].copy()
    q[problem.chain.variables] = x[0]
    success = bool(ok[0])
    reason = None if success else _reason(problem, 0, True, bool(in_limits[0]), float(pos[0]), float(rot[0]),
                                          int(candidates.restarts[0]), candidates.notes[0] if candidates.notes
                                          else None)
    label = (str(candidates.branches[0, 0]),) if success and candidates.branches is not None else ()
    return IKResult(success=success, q=q, solutions=q[None, :] if success else np.zeros((0, len(q))),
                    position_error=float(pos[0]), rotation_error=float(rot[0]),
                    solution_errors=np.array([[pos[0], rot[0]]]) if success else np.zeros((0, 2)),
                    solver=solver, iterations=int(candidates.iterations[0]), restarts=int(candidates.restarts[0]),
                    time_s=time.perf_counter() - start, reason=reason, base=problem.base, tip=problem.tip,
                    joint_names=problem.compiled.joint_names, chain_joints=problem.chain.names, branches=label,
                    position_only=problem.position_only)


def _assemble_single_candidates(problem: IKProblem, candidates: Candidates, solver: str, start: float,
                                x: np.ndarray, in_limits: np.ndarray, pos: np.ndarray, rot: np.ndarray,
                                ok: np.ndarray) -> IKBatchResult:
    """The batch result when each target has one candidate: vectorised, a Python step only per failure."""
    q = problem.seed.copy()
    q[:, problem.chain.variables] = x
    reasons: list[str | None] = [None] * len(ok)
    for i in np.flatnonzero(~ok):
        reasons[i] = _reason(problem, int(i), True, bool(in_limits[i]), float(pos[i]), float(rot[i]),
                             int(candidates.restarts[i]), candidates.notes[i] if candidates.notes else None)
    return IKBatchResult(success=ok.copy(), q=q, position_error=pos.copy(), rotation_error=rot.copy(),
                         iterations=candidates.iterations.copy(), restarts=candidates.restarts.copy(),
                         time_s=time.perf_counter() - start, reason=tuple(reasons), solver=solver, base=problem.base,
                         tip=problem.tip, joint_names=problem.compiled.joint_names,
                         chain_joints=problem.chain.names, position_only=problem.position_only)


def assemble(problem: IKProblem, candidates: Candidates, solver: str, start: float) -> IKResult | IKBatchResult:
    """Verify the candidates and build the result (shared by every backend)."""
    N, K, n = candidates.x.shape
    if N == 1 and K == 1 and not problem.batched and not np.any(np.isnan(candidates.x)):
        return _assemble_one(problem, candidates, solver, start)
    flat = candidates.x.reshape(N * K, n)
    owner = np.repeat(np.arange(N), K)
    present = ~np.any(np.isnan(flat), axis=1) if n else np.ones(N * K, dtype=bool)
    x = np.full((N * K, n), np.nan)
    in_limits = np.zeros(N * K, dtype=bool)
    pos = np.full(N * K, np.inf)
    rot = np.full(N * K, np.inf)
    ok = np.zeros(N * K, dtype=bool)
    if np.any(present):
        x[present], in_limits[present], pos[present], rot[present], ok[present] = verify(
            problem, flat[present], owner[present])
    x, in_limits, pos, rot, ok = (a.reshape(N, K, *a.shape[1:]) for a in (x, in_limits, pos, rot, ok))
    if K == 1 and not problem.all_solutions and candidates.branches is None and np.all(present):
        return _assemble_single_candidates(problem, candidates, solver, start, x[:, 0], in_limits[:, 0],
                                           pos[:, 0], rot[:, 0], ok[:, 0])
    score = np.where(in_limits, pos / problem.tol_pos + rot / problem.tol_rot, np.inf)
    seeds = problem.seed_chain
    dof = problem.compiled.dof
    success = np.any(ok, axis=1)
    chosen_x = np.clip(seeds, problem.lower, problem.upper)
    chosen_pos = np.full(N, np.nan)
    chosen_rot = np.full(N, np.nan)
    sol_lists: list[np.ndarray] = []
    reasons: list[str | None] = []
    labels: list[list[str]] = []
    for i in range(N):
        if success[i]:
            good = np.flatnonzero(ok[i])
            keep = good[_dedup_sorted(x[i, good], seeds[i])] if problem.all_solutions or len(good) > 1 else good
            if not problem.all_solutions:
                keep = keep[:1]
            best = keep[0]
            reasons.append(None)
        else:
            keep = np.zeros(0, dtype=np.int64)
            best = int(np.argmin(score[i])) if np.isfinite(score[i]).any() else -1
            note = candidates.notes[i] if candidates.notes else None
            reasons.append(_reason(problem, i, bool(np.any(present.reshape(N, K)[i])), bool(np.any(in_limits[i])),
                                   float(pos[i, best]) if best >= 0 else np.inf,
                                   float(rot[i, best]) if best >= 0 else np.inf,
                                   int(candidates.restarts[i]), note))
        if best >= 0:
            chosen_x[i], chosen_pos[i], chosen_rot[i] = x[i, best], pos[i, best], rot[i, best]
        sol_lists.append(keep)
        if candidates.branches is not None:
            labels.append([str(candidates.branches[i, k]) for k in keep])
    q = problem.seed.copy()
    q[:, problem.chain.variables] = chosen_x
    if np.any(np.isnan(chosen_pos)):  # no candidate at all: report the (clamped) seed's errors
        missing = np.flatnonzero(np.isnan(chosen_pos))
        _, _, chosen_pos[missing], chosen_rot[missing], _ = verify(problem, chosen_x[missing], missing)
    elapsed = time.perf_counter() - start
    common = dict(solver=solver, base=problem.base, tip=problem.tip, joint_names=problem.compiled.joint_names,
                  chain_joints=problem.chain.names, position_only=problem.position_only)
    if not problem.batched:
        keep = sol_lists[0]
        sols = np.repeat(q[:1], len(keep), axis=0)
        sols[:, problem.chain.variables] = x[0, keep]
        return IKResult(success=bool(success[0]), q=q[0], solutions=sols,
                        position_error=float(chosen_pos[0]), rotation_error=float(chosen_rot[0]),
                        solution_errors=np.stack([pos[0, keep], rot[0, keep]], axis=1),
                        iterations=int(candidates.iterations[0]), restarts=int(candidates.restarts[0]),
                        time_s=elapsed, reason=reasons[0], branches=tuple(labels[0]) if labels else (), **common)
    solutions = valid = branch_arr = sol_errors = None
    if problem.all_solutions:
        width = max([len(k) for k in sol_lists] + [1])
        solutions = np.full((N, width, dof), np.nan)
        valid = np.zeros((N, width), dtype=bool)
        sol_errors = np.full((N, width, 2), np.nan)
        branch_arr = np.full((N, width), "", dtype=object) if labels else None
        for i, keep in enumerate(sol_lists):
            solutions[i, :len(keep)] = problem.seed[i]
            solutions[i, :len(keep)][:, problem.chain.variables] = x[i, keep]
            valid[i, :len(keep)] = True
            sol_errors[i, :len(keep), 0], sol_errors[i, :len(keep), 1] = pos[i, keep], rot[i, keep]
            if branch_arr is not None:
                branch_arr[i, :len(keep)] = labels[i]
    return IKBatchResult(success=success, q=q, position_error=chosen_pos, rotation_error=chosen_rot,
                         iterations=candidates.iterations.copy(), restarts=candidates.restarts.copy(),
                         time_s=elapsed, reason=tuple(reasons), solutions=solutions, valid=valid,
                         solution_errors=sol_errors, branches=branch_arr, **common)
