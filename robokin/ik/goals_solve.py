"""``robokin.ik(robot, goals=[...])``: several goals at once, solved by a backend with ``goals``,
verified by robokin's FK.

The variables are the union of the spatial goals' chains from the root (all of the robot's when
only joint-space goals are given); every other variable keeps the seed's value. The answer is
checked here, not believed: continuous joints are wrapped near the seed, every variable must lie
within its limits (mimic joints' limits folded in), and each goal's error is recomputed with
``robot.fk``. ``success`` means every goal with a tolerance meets it.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ModelError
from .result import IKGoalsResult

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["solve_goals"]

_SLACK = 1e-10


def _bounds(robot: Robot, variables: np.ndarray,
            limits: dict[str, tuple[float, float]] | None) -> tuple[np.ndarray, np.ndarray]:
    """Limits of the variables: the robot's, intersected with those that every mimic joint following one
    of them implies (on a goal's chain or off it), then the caller's overrides."""
    from ..kinematics.chain import fold_tree_mimic_limits

    cr = robot.compiled
    lower, upper = cr.lower[variables].astype(float).copy(), cr.upper[variables].astype(float).copy()
    fold_tree_mimic_limits(cr, variables, lower, upper)
    names = [cr.joint_names[v] for v in variables]
    for name, bounds in (limits or {}).items():
        if name not in names:
            from ..errors import UnknownNameError

            raise UnknownNameError("joint variable of the goals", name, names)
        lo, hi = (float(b) for b in bounds)
        if not lo <= hi:
            raise ModelError(f"limits for {name!r}: lower {lo:g} is above upper {hi:g}")
        lower[names.index(name)], upper[names.index(name)] = lo, hi
    return lower, upper


def _seed(robot: Robot, seed: Any) -> np.ndarray:
    from ..kinematics.fk import as_configuration

    q = as_configuration(robot.compiled, seed)
    if q.ndim != 1:
        raise ModelError(f"a goals problem takes one seed ({robot.dof},), not shape {q.shape}")
    return np.array(q, dtype=float)


def _key(goals: Sequence[Any], seed: np.ndarray) -> int:
    """A 32-bit key of the goals' numbers and the seed: the random stream of this problem."""
    parts = [seed]
    for g in goals:
        for value in vars(g).values():
            if isinstance(value, np.ndarray):
                parts.append(value.ravel())
            elif isinstance(value, (int, float)):
                parts.append(np.array([float(value)]))
    data = np.concatenate([np.asarray(p, dtype=float).ravel() for p in parts]).tobytes()
    import zlib

    return zlib.crc32(data)


def solve_goals(robot: Robot, goals: Sequence[Any], *, solver: str = "auto", seed: Any = None,
                **options: Any) -> IKGoalsResult:
    """Solve several goals at once (see the module docstring).

    Args:
        goals: :mod:`robokin.ik.goals` objects.
        solver: ``"auto"`` (``bio``) or a backend with the ``goals`` capability.
        seed: the start, a full robot vector (dof,) or a mapping name -> value (None: zeros).
        **options: ``timeout`` [s], ``max_generations``, ``population``, ``elites``, ``patience``,
            ``random_state``, ``limits`` (name -> (lower, upper)).

    Raises:
        ModelError: no goals, a goal that is not a goal, a backend without ``goals``, bad options.
        UnknownNameError: a goal's link, or a limits name, that does not exist.
    """
    from . import goals as G
    from .backends.bio import BIO_DEFAULTS
    from .backends.bio_model import GoalModel, problem_variables
    from .registry import get_entry
    from .verify import wrap_near

    start = time.perf_counter()
    goals = list(goals)
    if not goals:
        raise ModelError("goals=[] holds no goal")
    for g in goals:
        if not isinstance(g, G.Goal):
            raise ModelError(f"{g!r} is not a goal (robokin.ik.goals.Pose, Position, ...)")
    name = "bio" if solver == "auto" else solver
    entry = get_entry(name)
    if "goals" not in entry.capabilities:
        from .registry import solver_entries

        able = [e.name for e in solver_entries() if "goals" in e.capabilities]
        raise ModelError(f"solver {name!r} cannot solve several goals; solvers that can: {', '.join(able)}")
    backend = entry.backend()
    unknown = set(options) - {*BIO_DEFAULTS, "random_state", "limits"}
    if unknown:
        raise ModelError(f"unknown option(s) for a goals problem: {', '.join(sorted(unknown))}; known: "
                         f"{', '.join(sorted({*BIO_DEFAULTS, 'random_state', 'limits'}))}")
    random_state = int(options.pop("random_state", 0) or 0)
    if random_state < 0:
        raise ModelError(f"random_state must be >= 0, not {random_state}")
    limits = options.pop("limits", None)
    q_seed = _seed(robot, seed)
    avoid = [g for g in goals if isinstance(g, G.AvoidSelfCollision)]
    searched = [g for g in goals if not isinstance(g, G.AvoidSelfCollision)]
    if not searched:
        raise ModelError("avoid_self_collision needs another goal to search for (a pose, a position, ...)")
    all_goals, goals = goals, searched
    variables = problem_variables(robot, goals)
    lower, upper = _bounds(robot, variables, limits)
    model = GoalModel(robot, goals, variables, q_seed, lower, upper)
    cr = robot.compiled
    angular = cr.angular[variables]
    lo_s = np.where(np.isfinite(lower), lower, np.where(angular, -np.pi, q_seed[variables]))
    hi_s = np.where(np.isfinite(upper), upper, np.where(angular, np.pi, q_seed[variables]))
    settings = {**BIO_DEFAULTS, **options}
    for opt in ("population", "elites", "max_generations", "patience"):
        if int(settings[opt]) != settings[opt] or settings[opt] < 1:
            raise ModelError(f"{opt} must be a whole number >= 1, not {settings[opt]!r}")
    if not (np.isfinite(settings["timeout"]) and settings["timeout"] > 0):
        raise ModelError(f"timeout must be a positive number, not {settings['timeout']!r}")
    found = backend.solve_goals(model, lower, upper, q_seed[variables], lo_s, hi_s, random_state=random_state,
                                key=_key(goals, q_seed), **settings)
    if avoid:
        from .collision_step import search_without_collision

        found, shortfall = search_without_collision(
            robot, avoid, lambda key, start_x: backend.solve_goals(model, lower, upper, start_x, lo_s, hi_s,
                                                                   random_state=random_state, key=key, **settings),
            found, _key(goals, q_seed), q_seed, variables, (lo_s, hi_s), time.perf_counter() + settings["timeout"])
    # verification: wrap, limits, errors recomputed by robokin's FK
    continuous = angular & ~np.isfinite(lower) & ~np.isfinite(upper)
    x = wrap_near(np.asarray(found.x, dtype=float), q_seed[variables], continuous)
    in_limits = bool(np.all((x >= lower - _SLACK) & (x <= upper + _SLACK)))
    x = np.clip(x, lower, upper)
    q = q_seed.copy()
    q[variables] = x
    errors = model.errors(q)
    met = model.met(errors)
    if avoid:
        errors, met = _with_collision_goal(all_goals, goals, errors, met, shortfall(q))
        goals = all_goals
    success = in_limits and all(m is None or m for m in met)
    r, _ = model.residuals(x[None, :])
    costs, row = [], 0
    for size in model.sizes:
        costs.append(float(np.sum(r[0, row:row + size] ** 2)))
        row += size
    if avoid:
        searched_costs = iter(costs)
        costs = [0.0 if isinstance(g, G.AvoidSelfCollision) else next(searched_costs) for g in goals]
    reason = None
    if not success:
        reason = _reason(goals, errors, met, in_limits, found.generations)
    return IKGoalsResult(success=success, q=q, goal_errors=errors, solver=name, iterations=int(found.iterations),
                         time_s=time.perf_counter() - start, reason=reason, goals=tuple(goals), met=tuple(met),
                         goal_costs=np.array(costs), joint_names=cr.joint_names,
                         variables=tuple(cr.joint_names[v] for v in variables), generations=int(found.generations))


def _with_collision_goal(all_goals: list[Any], searched: list[Any], errors: np.ndarray, met: Any,
                        shortfall: float) -> tuple[np.ndarray, list[Any]]:
    """Errors and verdicts of every goal, in the caller's order: the searched goals' as computed,
    each AvoidSelfCollision goal's (shortfall [m], NaN) and whether it is 0."""
    from .goals import AvoidSelfCollision

    by_goal = {id(g): k for k, g in enumerate(searched)}
    out_errors, out_met = np.empty((len(all_goals), 2)), []
    for k, g in enumerate(all_goals):
        if isinstance(g, AvoidSelfCollision):
            out_errors[k] = (shortfall, np.nan)
            out_met.append(shortfall <= 0.0)
        else:
            out_errors[k] = errors[by_goal[id(g)]]
            out_met.append(met[by_goal[id(g)]])
    return out_errors, out_met


def _reason(goals: list[Any], errors: np.ndarray, met: np.ndarray, in_limits: bool, generations: int) -> str:
    if not in_limits:
        return "the backend's answer violates the joint limits"
    missed = []
    for g, goal in enumerate(goals):
        if met[g] is False:
            pos, rot = errors[g]
            tp, tr = goal.tolerances()
            parts = []
            if goal.kind == "avoid_self_collision":
                parts.append(f"the closest checked pair is {pos:.3g} m short of the {goal.margin:g} m margin")
            elif tp is not None and np.isfinite(pos) and pos > tp:
                parts.append(f"{pos:.3g} m > {tp:g} m")
            if tr is not None and np.isfinite(rot) and rot > tr:
                parts.append(f"{rot:.3g} rad > {tr:g} rad")
            missed.append(f"goal {g + 1} ({goal.kind} {goal.link}): {', '.join(parts)}")
    return f"not every goal with a tolerance is met after {generations} generations: " + "; ".join(missed)
