"""``IKProblem``: everything a backend needs, validated once, before any backend runs.

Build one with :func:`build_problem` (``robokin.ik`` does). A backend reads the problem and
returns candidate configurations of the chain variables; the shared code in
:mod:`robokin.ik.solve` verifies them by robokin's FK, applies the limits and builds the result.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from .._jit import KernelRun, interpreted_seconds
from ..errors import ModelError, RobokinError, UnknownNameError

if TYPE_CHECKING:
    from ..kinematics.chain import Chain
    from ..kinematics.compiled import CompiledRobot
    from ..model import Robot

__all__ = ["IKProblem", "IKTargetError", "build_problem", "DEFAULTS"]

#: defaults of the tolerances and budgets (the CLI shows the same)
DEFAULTS = {
    "tol_pos": 1e-6,          # [m]
    "tol_rot": 1e-6,          # [rad]
    "timeout": 1.0,           # [s] per target: a cap; attempts normally end first
    "max_attempts": 500,      # the seed, then random restarts
    "max_iterations": 14,     # per attempt
}
_ROTATION_TOL = 1e-6


class IKTargetError(RobokinError, ValueError):
    """A target that is not a pose: wrong shape, not finite, or a matrix that is not a rotation."""


@dataclass(frozen=True, eq=False)
class IKProblem:
    """An IK problem on the chain base -> tip, for one target or N.

    Attributes:
        robot: the description; ``compiled`` its kinematic tree.
        chain: the base -> tip chain (see :class:`robokin.kinematics.chain.Chain`).
        R_target: target rotations of the tip in the base frame, shape (N, 3, 3).
        p_target: target positions [m], shape (N, 3).
        batched: False when a single target was given (N = 1 then).
        weights: per-axis weights of the residual in the *target* frame, [x, y, z, rx, ry, rz],
            shape (6,); an axis with weight 0 is free (position-only: [1, 1, 1, 0, 0, 0]).
        seed: full robot configurations the search starts from, shape (N, dof) [rad, m]; joints off
            the chain keep these values in the answer.
        lower, upper: chain-variable limits used, shape (n,), +-inf where unbounded: the description's,
            intersected with those of every mimic joint that follows a chain variable (on the chain or
            off it), then the caller's ``limits``.
        tol_pos, tol_rot: success tolerances [m], [rad], on the weighted axes.
        timeout: time budget per target [s].
        max_attempts: attempts per target (the seed, then random in-limit restarts).
        max_iterations: iterations per attempt.
        random_state: seeds the restarts; the same value gives the same answers.
        all_solutions: ask for every distinct solution the backend can find.
        options: backend-specific options (for example ``objective`` for ``trac``).
        explicit: the budget options the caller gave (``timeout``, ``max_attempts``,
            ``max_iterations``); a backend may choose its own defaults for the others.
        kernels: the form of the kernels this problem runs (see :func:`kernel_form`) and the
            time spent loading them, which the result's ``time_s`` leaves out.
        collision: with ``collision_free=True``, the self-collision step that rejects colliding
            solutions after the verification (:class:`robokin.ik.collision_step.CollisionStep`).
    """

    robot: Robot
    compiled: CompiledRobot
    chain: Chain
    R_target: np.ndarray
    p_target: np.ndarray
    batched: bool
    weights: np.ndarray
    seed: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    tol_pos: float = DEFAULTS["tol_pos"]
    tol_rot: float = DEFAULTS["tol_rot"]
    timeout: float = DEFAULTS["timeout"]
    max_attempts: int = DEFAULTS["max_attempts"]
    max_iterations: int = DEFAULTS["max_iterations"]
    random_state: int = 0
    all_solutions: bool = False
    options: Mapping[str, Any] = field(default_factory=dict)
    explicit: frozenset[str] = frozenset()
    kernels: KernelRun = field(default_factory=lambda: KernelRun(True))
    collision: Any = None

    @property
    def base(self) -> str:
        return self.chain.base

    @property
    def tip(self) -> str:
        return self.chain.tip

    @property
    def n_targets(self) -> int:
        return self.R_target.shape[0]

    @cached_property
    def position_only(self) -> bool:
        return bool(np.all(self.weights[3:] == 0.0))

    @cached_property
    def seed_chain(self) -> np.ndarray:
        """The seeds' chain variables, shape (N, n), C-ordered (one layout: one compiled signature
        of each kernel that takes it)."""
        return np.ascontiguousarray(self.seed[:, self.chain.variables])

    @cached_property
    def target_keys(self) -> np.ndarray:
        """A 63-bit key per target, a hash of its pose and its seed, shape (N,) int64. Random restarts
        are keyed on it (with ``random_state`` and the attempt number), so a target gets the same
        restarts alone or anywhere in a batch."""
        rows = np.concatenate([self.R_target.reshape(self.n_targets, 9), self.p_target, self.seed_chain], axis=1)
        return self.kernels.call("robokin.ik._kernel", "row_keys", np.ascontiguousarray(rows))

    @cached_property
    def _sample_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = self.lower.copy(), self.upper.copy()
        unbounded = ~(np.isfinite(lo) & np.isfinite(hi))
        angle = unbounded & self.chain.angular
        lo[angle], hi[angle] = -math.pi, math.pi
        length = unbounded & ~self.chain.angular
        lo[length], hi[length] = 0.0, 0.0
        return lo, hi

    def sample_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds random restarts are drawn from, shape (n,) each: the limits, [-pi, pi] for an
        unbounded angle, and an empty range (the seed's value is kept) for an unbounded length."""
        return self._sample_bounds

    def reach(self) -> float:
        """An upper bound of the distance from the base origin the tip can reach [m] (tight: the
        farthest sampled configuration comes within a few percent); see :mod:`robokin.ik.reach`."""
        from .reach import reach_bound

        return reach_bound(self.chain, self.lower, self.upper)


def _one_pose(T: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool, bool] | None:
    """_as_targets for one (4, 4) rigid transform, checked in plain floats; None to take the general path
    (which explains what is wrong)."""
    t = T.tolist()
    if not all(math.isfinite(v) for row in t for v in row) or t[3] != [0.0, 0.0, 0.0, 1.0]:
        return None
    r = [row[:3] for row in t[:3]]
    for i in range(3):
        for j in range(i, 3):
            dot = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2]
            if abs(dot - (1.0 if i == j else 0.0)) > _ROTATION_TOL:
                return None
    det = (r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
           + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]))
    if det < 0:
        return None
    return T[None, :3, :3].copy(), T[None, :3, 3].copy(), False, False


def _as_targets(target: Any) -> tuple[np.ndarray, np.ndarray, bool, bool]:
    """(R (N,3,3), p (N,3), batched, position_only) from (4,4), (N,4,4), (3,) or (N,3)."""
    if isinstance(target, np.ndarray) and target.shape == (4, 4) and target.dtype == np.float64:
        fast = _one_pose(target)
        if fast is not None:
            return fast
    try:
        T = np.asarray(target, dtype=float)
    except (TypeError, ValueError) as exc:
        raise IKTargetError(f"the target is not an array of numbers: {exc}") from None
    if not np.all(np.isfinite(T)):
        raise IKTargetError("the target holds a value that is not finite")
    if T.shape == (3,) or (T.ndim == 2 and T.shape[1] == 3 and T.shape != (3, 3)):
        batched = T.ndim == 2
        p = T.reshape(-1, 3)
        return np.broadcast_to(np.eye(3), (p.shape[0], 3, 3)).copy(), p.copy(), batched, True
    if T.shape[-2:] != (4, 4) or T.ndim not in (2, 3):
        raise IKTargetError(f"the target has shape {T.shape}; expected (4, 4) or (N, 4, 4) for poses, "
                            "(3,) or (N, 3) for positions")
    batched = T.ndim == 3
    T = T.reshape(-1, 4, 4)
    R = T[:, :3, :3]
    ortho = np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)).max(axis=(1, 2))
    det = (R[:, 0, 0] * (R[:, 1, 1] * R[:, 2, 2] - R[:, 1, 2] * R[:, 2, 1])
           - R[:, 0, 1] * (R[:, 1, 0] * R[:, 2, 2] - R[:, 1, 2] * R[:, 2, 0])
           + R[:, 0, 2] * (R[:, 1, 0] * R[:, 2, 1] - R[:, 1, 1] * R[:, 2, 0]))
    bad = np.flatnonzero((ortho > _ROTATION_TOL) | (det < 0))
    if bad.size:
        which = f"target {bad[0]}" if batched else "the target"
        raise IKTargetError(f"{which}: the upper-left 3x3 is not a rotation matrix (R R^T deviates from I by "
                            f"{ortho[bad[0]]:.2g}, det {det[bad[0]]:.3g}); give a rigid transform")
    if np.any(np.abs(T[:, 3] - [0.0, 0.0, 0.0, 1.0]) > 1e-12):
        raise IKTargetError("the target's last row is not [0, 0, 0, 1]")
    return np.ascontiguousarray(R), np.ascontiguousarray(T[:, :3, 3]), batched, False


def _as_seed(cr: CompiledRobot, seed: Any, n: int) -> np.ndarray:
    if seed is None:
        return np.zeros((n, cr.dof))
    if isinstance(seed, Mapping):
        from ..kinematics.fk import as_configuration

        return np.broadcast_to(as_configuration(cr, seed), (n, cr.dof)).copy()
    s = np.asarray(seed, dtype=float)
    if s.shape == (cr.dof,):
        s = np.broadcast_to(s, (n, cr.dof))
    if s.shape != (n, cr.dof):
        raise ModelError(f"the seed has shape {s.shape}; expected ({cr.dof},) or ({n}, {cr.dof}): the robot's "
                         f"joint variables ({', '.join(cr.joint_names)})")
    if not np.all(np.isfinite(s)):
        raise ModelError("the seed holds a value that is not finite")
    return np.array(s, dtype=float)


def _limits(cr: CompiledRobot, chain: Chain, limits: Mapping[str, tuple[float, float]] | None
            ) -> tuple[np.ndarray, np.ndarray]:
    from ..kinematics.chain import fold_tree_mimic_limits

    lower, upper = chain.lower.copy(), chain.upper.copy()
    fold_tree_mimic_limits(cr, chain.variables, lower, upper)   # mimic joints off the chain follow it too
    for name, bounds in (limits or {}).items():
        if name not in chain.names:
            raise UnknownNameError("chain joint variable", name, chain.names)
        lo, hi = (float(b) for b in bounds)
        if not lo <= hi:
            raise ModelError(f"limits for {name!r}: lower {lo:g} is above upper {hi:g}")
        i = chain.names.index(name)
        lower[i], upper[i] = lo, hi
    empty = np.flatnonzero(lower > upper)
    if empty.size:
        name = chain.names[empty[0]]
        raise ModelError(f"joint variable {name!r} has no admissible value: its limits and those of the mimic "
                         f"joints that follow it do not overlap ([{lower[empty[0]]:g}, {upper[empty[0]]:g}])")
    return lower, upper


def _weights(weights: Any, position_only: bool) -> np.ndarray:
    if weights is None:
        w = np.ones(6)
    else:
        w = np.asarray(weights, dtype=float)
        if w.shape != (6,) or not np.all(np.isfinite(w)) or np.any(w < 0) or not np.any(w > 0):
            raise ModelError(f"weights must be 6 finite numbers >= 0, not all 0, for [x, y, z, rx, ry, rz]; got "
                             f"{weights!r}")
        w = w.copy()
    if position_only:
        w[3:] = 0.0
    return w


def build_problem(robot: Robot, target: Any, *, tip: str, base: str | None = None, seed: Any = None,
                  position_only: bool = False, weights: Any = None,
                  limits: Mapping[str, tuple[float, float]] | None = None,
                  tol_pos: float = DEFAULTS["tol_pos"], tol_rot: float = DEFAULTS["tol_rot"],
                  timeout: float | None = None, max_attempts: int | None = None,
                  max_iterations: int | None = None, random_state: int | None = 0,
                  all_solutions: bool = False, compiled: bool | None = None, collision: Any = None,
                  **options: Any) -> IKProblem:
    """Validate the inputs and build an :class:`IKProblem`.

    Args:
        target: T_base_tip (4, 4) or (N, 4, 4); or a position (3,) or (N, 3) [m] (position only).
        tip, base: links; base None is the root. The tip must be below the base.
        seed: the start, a full robot vector (dof,) or (N, dof) or a mapping name -> value.
        position_only: ignore the target's orientation.
        weights: [x, y, z, rx, ry, rz] in the target frame, >= 0; 0 frees an axis.
        limits: name -> (lower, upper) overriding the description's limits of chain variables.
        tol_pos [m], tol_rot [rad], timeout [s], max_attempts, max_iterations: see IKProblem.
        random_state: an int >= 0 (None: 0); the restarts depend on it and nothing else.
        compiled: run the compiled kernels (True), the interpreted ones (False), or choose
            (None, see :func:`kernel_form`). Both give the same answer to the bit.
        collision: the self-collision step (:func:`robokin.ik.collision_step.collision_step`), or None.

    Raises:
        UnknownNameError: tip, base or a limits name that does not exist (lists the valid names).
        ModelError: tip not below base, bad seed, limits or weights.
        IKTargetError: a target that is not a pose or a position.
    """
    cr = robot.compiled
    chain = cr.chain(base, tip)
    budget = {"timeout": timeout, "max_attempts": max_attempts, "max_iterations": max_iterations}
    explicit = frozenset(k for k, v in budget.items() if v is not None)
    timeout, max_attempts, max_iterations = (DEFAULTS[k] if v is None else v for k, v in budget.items())
    R, p, batched, given_position = _as_targets(target)
    position_only = position_only or given_position
    for name, value in (("tol_pos", tol_pos), ("tol_rot", tol_rot), ("timeout", timeout)):
        if not (math.isfinite(value) and value > 0):
            raise ModelError(f"{name} must be a positive number, not {value!r}")
    for name, value in (("max_attempts", max_attempts), ("max_iterations", max_iterations)):
        if int(value) != value or value < 1:
            raise ModelError(f"{name} must be a whole number >= 1, not {value!r}")
    state = 0 if random_state is None else int(random_state)
    if state < 0:
        raise ModelError(f"random_state must be >= 0, not {random_state!r}")
    lower, upper = _limits(cr, chain, limits)
    return IKProblem(
        robot=robot, compiled=cr, chain=chain, R_target=R, p_target=p, batched=batched,
        weights=_weights(weights, position_only), seed=_as_seed(cr, seed, R.shape[0]), lower=lower, upper=upper,
        tol_pos=float(tol_pos), tol_rot=float(tol_rot), timeout=float(timeout), max_attempts=int(max_attempts),
        max_iterations=int(max_iterations), random_state=state, all_solutions=bool(all_solutions),
        options=dict(options), explicit=explicit, kernels=KernelRun(kernel_form(compiled, R.shape[0], chain.n)),
        collision=collision,
    )


#: [s] of interpreted kernel time after which a process runs single targets compiled too
INTERPRETED_BUDGET = 0.25


#: chains with more variables than this run compiled (interpreted, an attempt would take seconds)
INTERPRETED_MAX_VARIABLES = 32


def kernel_form(compiled: bool | None, n_targets: int, n_variables: int = 6) -> bool | None:
    """The kernels an IK call runs: as asked; compiled for a batch, for a chain of more than
    INTERPRETED_MAX_VARIABLES variables, and for one target once the process has spent
    :data:`INTERPRETED_BUDGET` in interpreted kernels (a program that keeps asking); else None:
    interpreted, and compiled only if the search outgrows its first block of attempts. One target
    then needs no compiled code: the first ``robokin ik`` of an installation does not wait for
    numba. The two forms give the same answer to the bit (robokin._jit)."""
    if compiled is not None:
        return bool(compiled)
    if n_targets > 1 or n_variables > INTERPRETED_MAX_VARIABLES or interpreted_seconds() > INTERPRETED_BUDGET:
        return True
    return None
