"""Jacobians of very long chains for the workspace, by the compiled chain kernels.

``robokin.kinematics.jacobian`` runs generated straight-line code whose size grows with the tree:
on a chain of thousands of links writing and compiling it takes minutes. From
:data:`robokin.kinematics.fk.KERNEL_LINKS` links on (where FK already switches to the compiled
kernel), the workspace takes its Jacobians from the chain kernels instead, one configuration at a
time, in O(E) each and without a per-robot compile. A base that is not an ancestor of the tip has
no chain; those keep the generated code.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import ModelError

if TYPE_CHECKING:
    from ..model import Robot

__all__ = ["jacobians", "yoshikawa"]


def _chain(robot: Robot, tip: str, base: str | None):  # type: ignore[no-untyped-def]
    from ..kinematics.fk import KERNEL_LINKS

    cr = robot.compiled
    if len(cr.links) < KERNEL_LINKS:
        return None
    try:
        return cr.chain(base, tip)
    except ModelError:
        return None


def jacobians(robot: Robot, Q: np.ndarray, tip: str, base: str | None) -> np.ndarray:
    """Geometric Jacobians of ``tip`` relative to ``base`` in the base frame, rows [v; w]: shape
    (N, 6, n) for Q (N, dof), n the chain's variables on long chains (the others' columns are 0,
    and left out), the robot's dof otherwise."""
    chain = _chain(robot, tip, base)
    if chain is None:
        return np.asarray(robot.jacobian(Q, link=tip, base=base)).reshape(len(Q), 6, -1)
    from ..kinematics import _chain_kernels as K

    E, n = len(chain.kind), chain.n
    R, p, tmp = np.empty((3, 3)), np.empty(3), np.empty((3, 3))
    axes_w, points_w = np.empty((E, 3)), np.empty((E, 3))
    out = np.empty((len(Q), 6, n))
    X = np.ascontiguousarray(Q[:, chain.variables], dtype=float)
    args = chain.kernel_args()
    for i in range(len(Q)):
        K.chain_fk(X[i], *args, R, p, axes_w, points_w, tmp)
        K.chain_jacobian(p, chain.kind, chain.var, chain.mult, axes_w, points_w, out[i])
    return out


def yoshikawa(robot: Robot, Q: np.ndarray, tip: str, base: str | None, batch: int = 64) -> np.ndarray:
    """Yoshikawa's manipulability (the product of the singular values of J), shape (N,); on long
    chains sqrt(det(J J^T)) from the kernels' Jacobians, ``batch`` configurations at a time."""
    if _chain(robot, tip, base) is None:
        from ..kinematics import manipulability

        return np.atleast_1d(manipulability(robot, Q, tip, base=base))
    out = np.empty(len(Q))
    for start in range(0, len(Q), batch):
        J = jacobians(robot, Q[start:start + batch], tip, base)
        if J.shape[-1] < 6:
            out[start:start + batch] = np.prod(np.linalg.svd(J, compute_uv=False), axis=-1)
            continue
        out[start:start + batch] = np.sqrt(np.maximum(np.linalg.det(J @ np.swapaxes(J, 1, 2)), 0.0))
    return out
