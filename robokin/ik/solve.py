"""``robokin.ik``: build the problem, pick the backend, verify what it proposes, build the result."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

from ..errors import ModelError, SolverUnavailableError
from .assemble import DEDUP_TOL, assemble
from .problem import build_problem
from .registry import get_entry, registered

if TYPE_CHECKING:
    from ..model import Robot
    from .backend import Backend
    from .problem import IKProblem
    from .result import IKBatchResult, IKResult

__all__ = ["ik", "select_backend", "assemble", "DEDUP_TOL"]


def select_backend(solver: str, problem: IKProblem) -> tuple[str, Backend]:
    """The backend for ``solver``.

    ``"auto"`` is ``analytic`` where a closed form covers the chain's joints, and for an arm with
    one joint more than a closed form (a free joint) when every solution is asked for or a
    ``free_joint`` is named; else ``lm``. For one answer on a redundant arm ``lm`` is the faster
    (about 3x for one target, 20x in a batch) and as reliable; the free joint's sweep pays when the
    whole family is wanted.

    Raises:
        UnknownNameError, SolverUnavailableError: see :func:`robokin.ik.registry.get_backend`.
        ModelError: the named backend cannot solve this problem (the reason is given).
    """
    if solver == "auto":
        entry = registered("analytic")
        if entry is not None and entry.available:
            try:
                backend = entry.backend()
                if backend.applies(problem) is None and (
                        backend.analysis(problem).family.free < 0 or problem.all_solutions
                        or problem.options.get("free_joint") is not None):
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
       goals: Any = None, collision_free: Any = False, srdf: Any = None, package_paths: Any = (),
       **options: Any) -> IKResult | IKBatchResult:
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
        collision_free: reject solutions whose links collide (needs ``robokin[collision]``); the
            pairs checked leave out the adjacent ones and those ``srdf`` disables (an Srdf, a path,
            or None: the SRDF beside the robot's file by the ROS layout); ``package_paths`` find
            its meshes. A numeric backend restarts from new seeds when its answer collides. A
            :class:`~robokin.ik.collision_step.CollisionStep` built once (``collision_step(robot)``)
            may be passed instead of True, so that many calls load the geometry once.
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
    step = None
    if collision_free is not False and collision_free is not None:
        from .collision_step import CollisionStep, collision_step

        step = collision_free if isinstance(collision_free, CollisionStep) else \
            collision_step(robot, srdf=srdf, package_paths=package_paths)
    problem = build_problem(robot, target, tip=tip, base=base, seed=seed, position_only=position_only,
                            all_solutions=all_solutions, collision=step, **options)
    name, backend = select_backend(solver, problem)
    candidates = backend.solve(problem)
    collided: dict[int, Any] = {}
    result = assemble(problem, candidates, name, start, explain=step is None, collided=collided)
    if step is not None:
        import numpy as np

        from .collision_step import restart_colliding

        if collided or not np.all(result.success):   # restart where every answer collided; the reasons
            again = restart_colliding(problem, backend, candidates, np.array(sorted(collided), dtype=np.int64))
            result = assemble(problem, candidates if again is None else again, name, start)
    return result
