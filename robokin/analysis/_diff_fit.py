"""Identifying how two serial chains' FK relate: joint signs, zero offsets, base and tool transforms.

Chain A has variables q (n,), chain B variables p (n,), matched one to one. The model is

    T_B(p) = X T_A(q) Y,   p_i = s_i q_i + o_i,   s_i in {+1, -1}

with X = T_baseB_baseA and Y = T_tipA_tipB constant. The offset of the first joint can always be
traded for a rotation (or translation) of X about (along) that joint's axis, and the last joint's
for Y: those two offsets are fixed at 0, so a moved zero of the first or last joint shows as a base
or tool transform (reported with the joint it is equivalent to).

Signs: the Killing form w_i . w_j and the Klein form w_i . v_j + w_j . v_i of two joint twists are
unchanged by any rigid motion, and for consecutive joints they do not depend on q either (rotating
about axis i keeps the angle and the distance between axes i and i+1). So where they are not both
zero (the axes are neither perpendicular and intersecting) they give s_i s_{i+1}; the other sign
choices are enumerated, fewest flips first. For each sign choice the offsets, X and Y are fitted
by Levenberg-Marquardt (scipy) on FK over random configurations, X and Y started from the
hand-eye solution (Kabsch on the rotation vectors of relative motions, then linear least squares
for the translation), the offsets from 0 and from seeded random starts. The first fit whose FK
error is below the tolerance wins; the result is then verified on fresh configurations.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ._diff_axes import sample_bounds, sign_choices, zero_correspondences

__all__ = ["ChainFK", "Fit", "fit_chains", "matrix_from_rotvec", "rotation_angles"]

_SNAP_STEP = math.pi / 12       # offsets within _SNAP_TOL of a multiple of 15 deg are snapped onto it
_SNAP_TOL = 1e-8
_BUDGET = 24                    # least-squares runs at most
_SEARCHES = 16                  # sign choices searched for zero correspondences at most
_SEARCHES_LONG = 4              # on chains of more than _SHORT joints (a search costs about n^2)
_STARTS_LONG = 8                # starts of each such search (24 on shorter chains)
_SHORT = 10
_MAX_NFEV = 40                  # residual evaluations per run, per parameter
_MAX_ITERATIONS = 100           # and at most


@dataclass(frozen=True)
class ChainFK:
    """One chain as functions of its n variables.

    Attributes:
        fk: q (N, n) -> T_base_tip (N, 4, 4).
        jacobian: q (n,) -> geometric Jacobian (6, n), rows [v; w] of the tip origin, base frame;
            q (N, n) -> (N, 6, n).
        angular: (n,) True for angles [rad], False for lengths [m].
        lower, upper: (n,) the limits, +-inf where unbounded.
    """

    fk: Callable[[np.ndarray], np.ndarray]
    jacobian: Callable[[np.ndarray], np.ndarray]
    angular: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


@dataclass(frozen=True)
class Fit:
    """The relation found (see the module docstring).

    Attributes:
        signs: (n,) +1 or -1; offsets: (n,) [rad] or [m] (first and last are 0 by convention).
        X: T_baseB_baseA (4, 4); Y: T_tipA_tipB (4, 4).
        position_error, rotation_error: the largest FK mismatch over the verification
            configurations after the relation [m], [rad].
        raw_position_error, raw_rotation_error: the same with no relation applied (p = q, X = Y = I).
        explained: the errors are within the tolerance.
        geometry: the axes are placed differently (the caller's finding): no relation was sought.
    """

    signs: np.ndarray
    offsets: np.ndarray
    X: np.ndarray
    Y: np.ndarray
    position_error: float
    rotation_error: float
    raw_position_error: float
    raw_rotation_error: float
    explained: bool
    geometry: bool = False


def matrix_from_rotvec(r: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) of a rotation vector (3,) [rad] (Rodrigues)."""
    theta = float(np.linalg.norm(r))
    K = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    if theta < 1e-12:
        return np.eye(3) + K
    return np.eye(3) + math.sin(theta) / theta * K + (1.0 - math.cos(theta)) / theta ** 2 * (K @ K)


def rotation_angles(R: np.ndarray) -> np.ndarray:
    """Rotation angle [rad] of rotation matrices (..., 3, 3), in [0, pi]."""
    from ..ik.verify import rotation_vectors

    return np.linalg.norm(rotation_vectors(R), axis=-1)


def _compose(X: np.ndarray, T: np.ndarray, Y: np.ndarray) -> np.ndarray:
    return X @ T @ Y


def _errors(T_pred: np.ndarray, T_B: np.ndarray) -> tuple[float, float]:
    pos = np.linalg.norm(T_pred[:, :3, 3] - T_B[:, :3, 3], axis=1)
    rot = rotation_angles(np.swapaxes(T_pred[:, :3, :3], 1, 2) @ T_B[:, :3, :3])
    return float(pos.max(initial=0.0)), float(rot.max(initial=0.0))


def _kabsch(b: np.ndarray, a: np.ndarray) -> np.ndarray:
    """R minimising sum ||R b_k - a_k||^2, b and a (K, 3)."""
    H = b.T @ a
    U, _, Vt = np.linalg.svd(H)
    D = np.diag([1.0, 1.0, float(np.sign(np.linalg.det(Vt.T @ U.T)) or 1.0)])
    return Vt.T @ D @ U.T


def _hand_eye(T_A: np.ndarray, T_B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(X, Y) with T_B ~ X T_A Y from pairs of poses (2K, 4, 4): even rows k, odd rows k' near k."""
    from ..ik.verify import rotation_vectors
    from ..kinematics.transforms import invert_transform

    A = invert_transform(T_A[0::2]) @ T_A[1::2]
    B = invert_transform(T_B[0::2]) @ T_B[1::2]
    alpha, beta = rotation_vectors(A[:, :3, :3]), rotation_vectors(B[:, :3, :3])
    R_Y = _kabsch(beta, alpha) if np.linalg.norm(alpha) > 1e-9 else np.eye(3)
    # A_k Y = Y B_k  ->  (R_Ak - I) t_Y = R_Y t_Bk - t_Ak
    M = (A[:, :3, :3] - np.eye(3)).reshape(-1, 3)
    rhs = (np.einsum("ij,kj->ki", R_Y, B[:, :3, 3]) - A[:, :3, 3]).reshape(-1)
    t_Y = np.linalg.lstsq(M, rhs, rcond=None)[0]
    Y = np.eye(4)
    Y[:3, :3], Y[:3, 3] = R_Y, t_Y
    X_k = T_B @ invert_transform(T_A @ Y)
    U, _, Vt = np.linalg.svd(X_k[:, :3, :3].mean(axis=0))
    X = np.eye(4)
    X[:3, :3] = U @ np.diag([1.0, 1.0, float(np.sign(np.linalg.det(U @ Vt)) or 1.0)]) @ Vt
    X[:3, 3] = (X_k[:, :3, 3]).mean(axis=0)
    return X, Y


def _sample(chain: ChainFK, count: int, rng: np.random.Generator) -> np.ndarray:
    """Configurations (count, n) drawn within :func:`sample_bounds`."""
    lo, hi = sample_bounds(chain)
    return rng.uniform(lo, hi, (count, len(chain.angular)))


def _se3(xi: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = matrix_from_rotvec(xi[:3])
    T[:3, 3] = xi[3:]
    return T


class _Problem:
    """The least-squares problem of one sign choice over fixed sample configurations."""

    def __init__(self, A: ChainFK, B: ChainFK, q: np.ndarray, T_A: np.ndarray, signs: np.ndarray,
                 length: float) -> None:
        self.B, self.q, self.T_A, self.signs, self.length = B, q, T_A, signs, length
        self.n = q.shape[1]
        self.mid = np.arange(1, self.n - 1)   # the offsets that are fitted

    def offsets(self, o_mid: np.ndarray) -> np.ndarray:
        o = np.zeros(self.n)
        o[self.mid] = o_mid
        return o

    def poses_B(self, o_mid: np.ndarray) -> np.ndarray:
        return self.B.fk(self.q * self.signs + self.offsets(o_mid))

    def _predicted(self, x: np.ndarray, X0: np.ndarray, Y0: np.ndarray) -> np.ndarray:
        k = len(self.mid)
        return _compose(X0 @ _se3(x[k:k + 6]), self.T_A, _se3(x[k + 6:k + 12]) @ Y0)

    def _stack(self, p: np.ndarray, R: np.ndarray) -> np.ndarray:
        """Positions (N, 3, ...) / length and rotations (N, 3, 3, ...) as residual rows."""
        rest = p.shape[2:]
        return np.concatenate([(p / self.length).reshape(-1, *rest), R.reshape(-1, *rest)])

    def residual(self, x: np.ndarray, X0: np.ndarray, Y0: np.ndarray) -> np.ndarray:
        pred = self._predicted(x, X0, Y0)
        T_B = self.poses_B(x[:len(self.mid)])
        return self._stack(pred[:, :3, 3] - T_B[:, :3, 3], pred[:, :3, :3] - T_B[:, :3, :3])

    def jacobian(self, x: np.ndarray, X0: np.ndarray, Y0: np.ndarray, offsets: bool) -> np.ndarray:
        """d residual / d x: the offsets' columns from B's geometric Jacobian (dp = J_v do,
        dR = [J_w do]x R), the 12 transform parameters' by central differences of X T_A Y alone."""
        k = len(self.mid)
        columns = []
        if offsets and k:
            p = self.q * self.signs + self.offsets(x[:k])
            T_B, J = self.B.fk(p), self.B.jacobian(p)
            w = J[:, 3:][:, :, self.mid]                                   # (N, 3, k)
            dR = np.cross(np.moveaxis(w, 1, 2)[:, :, None, :], np.moveaxis(T_B[:, :3, :3], 1, 2)[:, None, :, :])
            dR = np.moveaxis(dR, (1, 2, 3), (3, 2, 1))                     # (N, 3 rows, 3 columns, k)
            columns.append(-self._stack(J[:, :3][:, :, self.mid], dR))
        h = 1e-6
        for i in range(k, k + 12):
            up, down = x.copy(), x.copy()
            up[i] += h
            down[i] -= h
            P, M = self._predicted(up, X0, Y0), self._predicted(down, X0, Y0)
            dP = (P - M) / (2 * h)
            columns.append(self._stack(dP[:, :3, 3], dP[:, :3, :3])[:, None])
        return np.concatenate(columns, axis=1)

    def solve(self, o_mid: np.ndarray, fit_offsets: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """(offsets of the middle joints, X, Y, max |residual|) from a start."""
        from scipy.optimize import least_squares

        T_B = self.poses_B(o_mid)
        X0, Y0 = _hand_eye(self.T_A, T_B)
        k = len(self.mid)
        if fit_offsets and k:
            x0 = np.concatenate([o_mid, np.zeros(12)])
            fun = lambda x: self.residual(x, X0, Y0)  # noqa: E731
            jac = lambda x: self.jacobian(x, X0, Y0, True)  # noqa: E731
        else:
            x0 = np.zeros(12)
            fun = lambda x: self.residual(np.concatenate([o_mid, x]), X0, Y0)  # noqa: E731
            jac = lambda x: self.jacobian(np.concatenate([o_mid, x]), X0, Y0, False)  # noqa: E731
        res = least_squares(fun, x0, jac=jac, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                            max_nfev=min(_MAX_NFEV * (len(x0) + 1), _MAX_ITERATIONS))
        x = res.x if fit_offsets and k else np.concatenate([o_mid, res.x])
        X, Y = X0 @ _se3(x[k:k + 6]), _se3(x[k + 6:k + 12]) @ Y0
        return x[:k], X, Y, float(np.abs(res.fun).max(initial=0.0))


def _lazy(function, *args, **kwargs):  # type: ignore[no-untyped-def]
    """The items of function(*args) computed only when the first is asked for."""
    yield from function(*args, **kwargs)


def _wrap(o: np.ndarray, angular: np.ndarray) -> np.ndarray:
    return np.where(angular, (o + math.pi) % (2 * math.pi) - math.pi, o)


def _snap(o: np.ndarray, angular: np.ndarray) -> np.ndarray:
    out = o.copy()
    for i, v in enumerate(o):
        step = _SNAP_STEP if angular[i] else 1e-3
        near = round(v / step) * step
        if abs(v - near) < _SNAP_TOL:
            out[i] = near + 0.0
    return out


def _near_identity(T: np.ndarray) -> bool:
    return float(np.abs(T - np.eye(4)).max()) < 1e-9


def fit_chains(A: ChainFK, B: ChainFK, *, tol: float = 1e-9, samples: int = 64, random_state: int = 0,
               length: float = 1.0, geometry_differs: bool = False, fixed_signs: dict[int, int] | None = None,
               fit: bool = True, guess: tuple[np.ndarray, np.ndarray] | None = None) -> Fit:
    """The relation between chains A and B with the same number of variables (see the module docstring).

    Args:
        tol: FK agreement [m] and [rad] for ``explained``.
        samples: configurations the result is verified on.
        random_state: seeds the sample configurations and the offset starts.
        length: a characteristic length of the chains [m], scaling position residuals.
        geometry_differs: the caller found the axes placed differently: FK is compared, no relation sought.
        fixed_signs: joint index -> the sign the axes already tell (see :func:`sign_choices`).
        fit: False to compare FK only (chains too long to fit): then only ``guess`` is tried, as it is.
        guess: (signs, offsets) (n,) each, read from the axes (:func:`._diff_table.guess_relation`):
            tried first, from its offsets (the first and last put into the transforms).
    """
    rng = np.random.default_rng(random_state)
    n = len(A.angular)
    q_check = _sample(A, samples, rng)
    T_A_check = A.fk(q_check)
    raw = _errors(T_A_check, B.fk(q_check))
    if raw[0] <= tol and raw[1] <= tol:
        return Fit(np.ones(n), np.zeros(n), np.eye(4), np.eye(4), *raw, *raw, True)
    if n == 0:
        X = B.fk(np.zeros((1, 0)))[0] @ np.linalg.inv(T_A_check[0])
        pos, rot = _errors(_compose(X, T_A_check[:1], np.eye(4)), B.fk(np.zeros((1, 0))))
        return Fit(np.zeros(0), np.zeros(0), X, np.eye(4), pos, rot, *raw, pos <= tol and rot <= tol)
    if geometry_differs:   # no relation exists
        return Fit(np.ones(n), np.zeros(n), np.eye(4), np.eye(4), *raw, *raw, False, True)
    if not fit:
        if guess is not None:
            signs, offsets = guess[0], _snap(_wrap(guess[1], B.angular), B.angular)
            pos, rot = _errors(T_A_check, B.fk(q_check * signs + offsets))
            if pos <= tol and rot <= tol:
                return Fit(signs, offsets, np.eye(4), np.eye(4), pos, rot, *raw, True)
        return Fit(np.ones(n), np.zeros(n), np.eye(4), np.eye(4), *raw, *raw, False)
    count = max(8, 2 * n + 4)
    base = _sample(A, count, rng)
    near = base + rng.uniform(-0.3, 0.3, base.shape) * np.where(A.angular, 1.0, 0.1)
    q_fit = np.empty((2 * count, n))
    q_fit[0::2], q_fit[1::2] = base, near
    T_A_fit = A.fk(q_fit)
    best: tuple[tuple[int, int], float, np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
    starts_rng = np.random.default_rng(random_state + 1)
    k = max(n - 2, 0)
    J_B0 = B.jacobian(np.zeros(n))
    runs = searches = 0
    max_searches, starts = (_SEARCHES, 24) if n <= _SHORT else (_SEARCHES_LONG, _STARTS_LONG)
    choices = sign_choices(A, B, length, fixed_signs)
    if guess is not None:
        choices = itertools.chain([guess[0]], (c for c in choices if not np.array_equal(c, guess[0])))
    for signs in choices:
        flips = int(np.sum(signs < 0))
        if (best is not None and flips >= best[0][0]) or runs >= _BUDGET or searches >= max_searches:
            break   # an explanation with as few differences is known, or the budget is spent
        if best is not None and flips + 1 >= best[0][0]:
            # only these flips alone would be simpler: no offsets, no transforms
            pos, rot = _errors(T_A_check, B.fk(q_check * signs))
            if pos <= tol and rot <= tol:
                best = ((flips, flips), max(pos, rot), signs, np.zeros(n), np.eye(4), np.eye(4))
            continue
        searches += 1
        problem = _Problem(A, B, q_fit, T_A_fit, signs, length)
        first = [-guess[0] * guess[1]] if guess is not None and np.array_equal(signs, guess[0]) else []
        for q_star in itertools.chain(first, _lazy(zero_correspondences, A, J_B0, signs, length, starts_rng,
                                                   starts=starts)):
            if runs >= _BUDGET:
                break
            o_mid = -(signs * q_star)[problem.mid]
            guess = _snap(_wrap(problem.offsets(o_mid), B.angular), B.angular)
            if best is not None and (flips + int(np.sum(np.abs(guess) > 1e-6)), flips) >= best[0]:
                continue   # cannot be simpler than what is known
            o_mid, X, Y, err = problem.solve(o_mid)
            runs += 1
            if err > 1e-10:
                continue
            offsets = _snap(_wrap(problem.offsets(o_mid), B.angular), B.angular)
            # the simplest explanation: fewest differences (flips, moved zeros, base and tool), then flips
            moved = int(np.sum(offsets != 0.0)) + (not _near_identity(X)) + (not _near_identity(Y))
            key = (flips + moved, flips)
            if best is None or key < best[0]:
                best = (key, err, signs, offsets, X, Y)
            break
    if best is None:   # no relation found: the best FK fit from zero offsets, for its numbers
        signs = np.ones(n)
        problem = _Problem(A, B, q_fit, T_A_fit, signs, length)
        o_mid, X, Y, err = problem.solve(np.zeros(k))
        best = ((3 * n, n), err, signs, problem.offsets(o_mid), X, Y)
    _, _, signs, offsets, X, Y = best
    problem = _Problem(A, B, q_fit, T_A_fit, signs, length)
    _, X, Y, _ = problem.solve(offsets[problem.mid], fit_offsets=False)
    pos, rot = _errors(_compose(X, T_A_check, Y), B.fk(q_check * signs + offsets))
    return Fit(signs, offsets, X, Y, pos, rot, *raw, pos <= tol and rot <= tol)
