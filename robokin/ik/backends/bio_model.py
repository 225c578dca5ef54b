"""The goals of a multi-goal problem as vectorised residuals and Jacobians over a population.

A population is P configurations of the problem's n variables (the union of the goal links'
chains from the root; every other robot variable stays at the seed's value). Each goal link's pose
and geometric Jacobian come from its chain from the root, evaluated for the whole population by one
compiled call (:mod:`robokin.ik.backends.bio_kernel` on robokin's chain kernels); the residuals are
assembled in numpy over the population. The errors reported are recomputed with ``robot.fk``. The residual of
goal g is ``sqrt(weight_g) * r_g`` so that the cost is ``sum ||residual||^2``:

    pose          [R_t^T (p - p_t); log(R_t^T R)] * sqrt(axis weights)   [R_t^T J_v; J_l^-1 R_t^T J_w]
    position      p - p_t                                                 J_v
    orientation   log(R_t^T R)                                            J_l^-1(log) R_t^T J_w
    direction     R a - d                                                 -[R a]x J_w
    look_at       R a - u,  u = (t - p) / |t - p|                         -[R a]x J_w + (I - u u^T) J_v / |t - p|
    displacement  q - q_ref                                               I
    joint_centre  (q - c) / h  (c, h: centre and half range of the limits) diag(1 / h)
    manipulab.    1 / (1 + m / m_0),  m = sqrt(det(J_v J_v^T))            finite differences
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ...errors import ModelError, UnknownNameError
from .. import goals as G

if TYPE_CHECKING:
    from ...model import Robot

__all__ = ["GoalModel", "problem_variables"]

_M0 = 0.01


def _skew(v: np.ndarray) -> np.ndarray:
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)


def _log_jacobian_inverse(phi: np.ndarray) -> np.ndarray:
    """J_l^-1(phi) (P, 3, 3): d log(exp([w]) M) / dw at log M = phi, so that the rotation rows are
    exact, not first order: I - [phi]/2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [phi]^2."""
    t = np.linalg.norm(phi, axis=1)
    K = _skew(phi)
    safe = np.where(t < 1e-6, 1.0, t)
    c = np.where(t < 1e-6, 1.0 / 12.0, 1.0 / safe ** 2 - (1.0 + np.cos(safe)) / (2.0 * safe * np.sin(safe)))
    c = np.where(np.abs(np.pi - t) < 1e-6, 1.0 / np.pi ** 2, c)
    return np.eye(3)[None] - 0.5 * K + c[:, None, None] * (K @ K)


def problem_variables(robot: Robot, goals: list[G.Goal]) -> np.ndarray:
    """Robot variable indices the goals act on: the union of the spatial goals' chains from the root
    (every variable when there is no spatial goal)."""
    cr = robot.compiled
    variables: set[int] = set()
    spatial = False
    for goal in goals:
        if goal.link is None:
            continue
        spatial = True
        for name in (goal.link, getattr(goal, "base", None)):
            if name is not None:
                if name not in cr.link_index:
                    raise UnknownNameError("link", name, cr.link_names)
                variables.update(int(v) for v in cr.chain(None, name).variables)
    if not spatial:
        return np.arange(cr.dof, dtype=np.int64)
    return np.array(sorted(variables), dtype=np.int64)


class GoalModel:
    """Residuals, Jacobians and errors of ``goals`` over the variables ``variables`` of ``robot``.

    Args:
        q_fixed: the full robot vector (dof,) that supplies the variables not solved for, and the
            reference of a MinimalDisplacement goal without one.
        lower, upper: the variables' limits (n,).
    """

    def __init__(self, robot: Robot, goals: list[G.Goal], variables: np.ndarray, q_fixed: np.ndarray,
                 lower: np.ndarray, upper: np.ndarray) -> None:
        cr = robot.compiled
        self.robot, self.cr, self.goals, self.variables = robot, cr, list(goals), variables
        self.q_fixed = np.asarray(q_fixed, dtype=float)
        self.lower, self.upper = lower, upper
        self.n = len(variables)
        links: list[int] = []
        for goal in self.goals:
            for name in (goal.link, getattr(goal, "base", None)):
                if name is not None:
                    if name not in cr.link_index:
                        raise UnknownNameError("link", name, cr.link_names)
                    if cr.link_index[name] not in links:
                        links.append(cr.link_index[name])
        self.links = tuple(links)
        where = {int(v): k for k, v in enumerate(variables)}
        self._chains = {}
        for index in self.links:
            ch = cr.chain(None, cr.links[index].name)
            # a chain variable the problem does not solve for (above a goal's base) keeps q_fixed's value
            self._chains[index] = (ch, np.array([where.get(int(v), -1) for v in ch.variables], dtype=np.int64))
        bounded = np.isfinite(lower) & np.isfinite(upper) & (upper > lower)
        self.centre = np.zeros(len(lower))
        self.half = np.full(len(lower), np.inf)
        self.centre[bounded] = 0.5 * (lower[bounded] + upper[bounded])   # (-inf + inf would warn)
        self.half[bounded] = 0.5 * (upper[bounded] - lower[bounded])
        self.reference = [self._reference(g) for g in self.goals]
        self.sizes = [self._size(g) for g in self.goals]
        self.rows = int(sum(self.sizes))

    def _reference(self, goal: G.Goal) -> np.ndarray | None:
        if not isinstance(goal, G.MinimalDisplacement):
            return None
        ref = goal.reference
        if ref is None:
            return self.q_fixed[self.variables].copy()
        if isinstance(ref, dict):
            from ...kinematics.fk import as_configuration

            return as_configuration(self.cr, ref)[self.variables]
        ref = np.asarray(ref, dtype=float)
        if ref.shape != (self.cr.dof,):
            raise ModelError(f"MinimalDisplacement: the reference has shape {ref.shape}; expected ({self.cr.dof},)")
        return ref[self.variables]

    def _size(self, goal: G.Goal) -> int:
        if isinstance(goal, G.Pose):
            return 6
        if isinstance(goal, (G.Position, G.Orientation, G.Direction, G.LookAt)):
            return 3
        if isinstance(goal, (G.MinimalDisplacement, G.JointCentre)):
            return self.n
        return 1

    def full(self, X: np.ndarray) -> np.ndarray:
        """Robot vectors (P, dof) from the variables X (P, n)."""
        Q = np.repeat(self.q_fixed[None, :], X.shape[0], axis=0)
        Q[:, self.variables] = X
        return Q

    def _evaluate(self, X: np.ndarray) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Per goal link (and base): T_root_link as (R (P, 3, 3), p (P, 3)) and its geometric
        Jacobian over the problem's variables (P, 6, n), from the compiled chain kernels."""
        from ..._jit import KernelRun

        run = KernelRun(True)   # populations are batches: always compiled (announced when it compiles)
        P = X.shape[0]
        out = {}
        for index, (ch, columns) in self._chains.items():
            R, p = np.empty((P, 3, 3)), np.empty((P, 3))
            Jc = np.empty((P, 6, ch.n))
            Xc = np.repeat(self.q_fixed[ch.variables][None, :], P, axis=0)
            solved = columns >= 0
            Xc[:, solved] = X[:, columns[solved]]
            run.call("robokin.ik.backends.bio_kernel", "population_chain", np.ascontiguousarray(Xc),
                     *ch.kernel_args(), R, p, Jc)
            J = np.zeros((P, 6, self.n))
            J[:, :, columns[solved]] = Jc[:, :, solved]
            out[index] = (R, p, J)
        return out

    def _relative(self, frames: dict, goal: G.Goal) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(R, p, J) of the goal's link in the frame of its base (the root when None)."""
        R, p, J = frames[self.cr.link_index[goal.link]]
        base = getattr(goal, "base", None)
        if base is None or self.cr.link_index[base] == 0:
            return R, p, J
        Rb, pb, Jb = frames[self.cr.link_index[base]]
        RbT = np.swapaxes(Rb, 1, 2)
        d = p - pb
        Jv = J[:, :3] - Jb[:, :3] + _skew(d) @ Jb[:, 3:]
        Jw = J[:, 3:] - Jb[:, 3:]
        return RbT @ R, np.einsum("pij,pj->pi", RbT, d), np.concatenate([RbT @ Jv, RbT @ Jw], axis=1)

    def _manipulability(self, X: np.ndarray, goal: G.Goal) -> np.ndarray:
        _, _, J = self._relative(self._evaluate(X), goal)
        Jv = J[:, :3]
        m = np.sqrt(np.maximum(np.linalg.det(Jv @ np.swapaxes(Jv, 1, 2)), 0.0))
        return 1.0 / (1.0 + m / _M0)

    def residuals(self, X: np.ndarray, jacobian: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
        """Weighted residuals (P, m) of X (P, n), and with ``jacobian`` their Jacobians (P, m, n)."""
        from ..verify import rotation_vectors

        P = X.shape[0]
        frames = self._evaluate(X) if self.links else {}
        r = np.empty((P, self.rows))
        Jr = np.zeros((P, self.rows, self.n)) if jacobian else None
        row = 0
        for g, goal, size in zip(range(len(self.goals)), self.goals, self.sizes):
            s = np.sqrt(goal.weight)
            sl = slice(row, row + size)
            row += size
            if isinstance(goal, G.SPATIAL):
                R, p, J = self._relative(frames, goal)
            if isinstance(goal, (G.Pose, G.Position, G.Orientation)):
                Rt = goal.T[:3, :3] if isinstance(goal, G.Pose) else (goal.R if isinstance(goal, G.Orientation)
                                                                      else np.eye(3))
                parts, jparts = [], []
                if not isinstance(goal, G.Orientation):
                    pt = goal.T[:3, 3] if isinstance(goal, G.Pose) else goal.xyz
                    parts.append((p - pt) @ Rt)
                    if jacobian:
                        jparts.append(Rt.T @ J[:, :3])
                if not isinstance(goal, G.Position):
                    phi = rotation_vectors(Rt.T @ R)
                    parts.append(phi)
                    if jacobian:
                        jparts.append(_log_jacobian_inverse(phi) @ (Rt.T @ J[:, 3:]))
                w = np.sqrt(goal.axis_weights) if isinstance(goal, G.Pose) else 1.0
                r[:, sl] = s * w * np.concatenate(parts, axis=1)
                if jacobian:
                    Jr[:, sl] = s * (np.concatenate(jparts, axis=1) * (w[:, None] if isinstance(w, np.ndarray) else w))
            elif isinstance(goal, (G.Direction, G.LookAt)):
                a = R @ goal.axis
                if isinstance(goal, G.Direction):
                    u = np.broadcast_to(goal.direction, a.shape)
                else:
                    v = goal.target - p
                    dist = np.maximum(np.linalg.norm(v, axis=1), 1e-9)
                    u = v / dist[:, None]
                r[:, sl] = s * (a - u)
                if jacobian:
                    Ja = -_skew(a) @ J[:, 3:]
                    if isinstance(goal, G.LookAt):
                        proj = np.eye(3)[None] - u[:, :, None] * u[:, None, :]
                        Ja = Ja + proj @ J[:, :3] / dist[:, None, None]
                    Jr[:, sl] = s * Ja
            elif isinstance(goal, G.MinimalDisplacement):
                r[:, sl] = s * (X - self.reference[g])
                if jacobian:
                    Jr[:, sl] = s * np.eye(self.n)[None]
            elif isinstance(goal, G.JointCentre):
                r[:, sl] = s * (X - self.centre) / self.half
                if jacobian:
                    Jr[:, sl] = s * np.diag(1.0 / self.half)[None]
            elif isinstance(goal, G.Manipulability):
                r[:, sl.start] = s * self._manipulability(X, goal)
                if jacobian:
                    h = 1e-6
                    for k in range(self.n):
                        Xk = X.copy()
                        Xk[:, k] += h
                        Jr[:, sl.start, k] = s * (self._manipulability(Xk, goal) - r[:, sl.start] / s) / h
        return r, Jr

    def separable(self) -> list[tuple[slice, np.ndarray]]:
        """For each goal with a tolerance on a link: (its residual rows, the variables that move its
        link or base and no other such goal's), where that set is not empty: the independent parts of
        the problem, such as the two arms of a dual-arm reach."""
        spatial = []
        row = 0
        for goal, size in zip(self.goals, self.sizes):
            if isinstance(goal, G.SPATIAL) and goal.has_tolerance and goal.weight > 0:
                mask = np.zeros(self.n, dtype=bool)
                for name in (goal.link, getattr(goal, "base", None)):
                    if name is not None:
                        _, columns = self._chains[self.cr.link_index[name]]
                        mask[columns[columns >= 0]] = True
                spatial.append((slice(row, row + size), mask))
            row += size
        if not spatial:
            return []
        # how many such goals move each variable: a goal's own variables are those only it moves,
        # and some other goal moves a variable when the count exceeds the goal's own mask (linear)
        users = np.sum([mask for _, mask in spatial], axis=0)
        out = []
        for rows, mask in spatial:
            own = mask & (users == 1)
            if own.any() and np.any(users > mask):
                out.append((rows, own))
        return out

    def cost(self, X: np.ndarray) -> np.ndarray:
        """sum of weighted squared residuals, (P,)."""
        r, _ = self.residuals(X)
        return np.sum(r * r, axis=1)

    def task_rows(self) -> np.ndarray:
        """Rows of the residual that belong to goals with a tolerance."""
        mask = np.zeros(self.rows, dtype=bool)
        row = 0
        for goal, size in zip(self.goals, self.sizes):
            if goal.has_tolerance and goal.weight > 0:
                mask[row:row + size] = True
            row += size
        return mask

    def errors(self, q: np.ndarray) -> np.ndarray:
        """(G, 2) position [m] and rotation [rad] error of each goal at the full robot vector q,
        recomputed with robokin's FK (``robot.fk``); NaN where a goal has no such error."""
        from ..verify import rotation_vectors

        out = np.full((len(self.goals), 2), np.nan)
        for g, goal in enumerate(self.goals):
            if not isinstance(goal, G.SPATIAL):
                continue
            T = np.asarray(self.robot.fk(q, link=goal.link, base=getattr(goal, "base", None)))
            R, p = T[:3, :3], T[:3, 3]
            if isinstance(goal, G.Pose):
                w = goal.axis_weights
                dp = goal.T[:3, :3].T @ (p - goal.T[:3, 3])
                rv = rotation_vectors(goal.T[:3, :3].T @ R)
                if np.any(w[:3] > 0):
                    out[g, 0] = float(np.sqrt(np.sum(np.where(w[:3] > 0, dp * dp, 0.0))))
                if np.any(w[3:] > 0):
                    out[g, 1] = float(np.sqrt(np.sum(np.where(w[3:] > 0, rv * rv, 0.0))))
            elif isinstance(goal, G.Position):
                out[g, 0] = float(np.linalg.norm(p - goal.xyz))
            elif isinstance(goal, G.Orientation):
                out[g, 1] = float(np.linalg.norm(rotation_vectors(goal.R.T @ R)))
            else:
                a = R @ goal.axis
                u = goal.direction if isinstance(goal, G.Direction) else goal.target - p
                norm = float(np.linalg.norm(u))
                u = u / norm if norm > 0 else u
                out[g, 1] = float(np.arctan2(np.linalg.norm(np.cross(a, u)), float(a @ u)))
        return out

    def met(self, errors: np.ndarray) -> np.ndarray:
        """(G,) True / False for goals with a tolerance, None for the others (object array)."""
        out = np.full(len(self.goals), None, dtype=object)
        for g, goal in enumerate(self.goals):
            if not goal.has_tolerance:
                continue
            tp, tr = goal.tolerances()
            ok = True
            if tp is not None and np.isfinite(errors[g, 0]):
                ok &= bool(errors[g, 0] <= tp)
            if tr is not None and np.isfinite(errors[g, 1]):
                ok &= bool(errors[g, 1] <= tr)
            out[g] = ok
        return out

