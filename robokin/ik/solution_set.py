"""Presenting many IK solutions: 2 pi copies folded, a cap, nearest the seed first.

A revolute joint whose limits span more than one turn (the UR5's +-2 pi) gives every posture of
the arm again at q + 2 pi k for each joint that can take the extra turn: 8 branches become 256
solutions. Such copies put every link in the same place; a user choosing among postures wants
one row per posture, with the number of copies it has. :func:`fold_copies` groups the solutions
(already ordered nearest the seed first) into postures and keeps the first of each.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["COPY_TOL", "fold_copies", "choose_solutions"]

#: two solutions whose every variable agrees to this [rad, m] (angles modulo 2 pi) are copies
COPY_TOL = 1e-5


def fold_copies(solutions: np.ndarray, angular: np.ndarray,
                tol: float = COPY_TOL) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Group solutions that differ only by whole turns of angular variables.

    Args:
        solutions: shape (K, n) [rad, m], in the order to keep (nearest the seed first).
        angular: shape (n,) bool, True where a variable is an angle (compared modulo 2 pi).
        tol: agreement per variable [rad, m].

    Returns:
        (keep, copies, group): the index of the first solution of each group, in order, shape (G,);
        for each group the number of its other solutions, shape (G,); and each solution's group,
        shape (K,).
    """
    X = np.asarray(solutions, dtype=float)
    K = X.shape[0]
    group = np.full(K, -1, dtype=np.int64)
    keep, copies = [], []
    for k in range(K):
        if group[k] >= 0:
            continue
        d = X - X[k]
        wrapped = np.where(angular[None, :], (d + math.pi) % (2 * math.pi) - math.pi, d)
        members = np.all(np.abs(wrapped) <= tol, axis=1) & (group < 0)
        group[members] = len(keep)
        keep.append(k)
        copies.append(int(members.sum()) - 1)
    return np.array(keep, dtype=np.int64), np.array(copies, dtype=np.int64), group


def choose_solutions(solutions: np.ndarray, angular: np.ndarray, *, copies: bool,
                     max_solutions: int | None) -> tuple[np.ndarray, np.ndarray, int]:
    """Which solutions to show: (indices, copy counts, how many there were before the cap).

    With ``copies`` every solution is shown, each with its group's count; without, the first of
    each group. ``max_solutions`` keeps the first that many (the nearest the seed).
    """
    keep, counts, group = fold_copies(solutions, angular)
    if copies:
        keep, counts = np.arange(len(group), dtype=np.int64), counts[group]
    total = len(keep)
    if max_solutions is not None:
        keep, counts = keep[:max_solutions], counts[:max_solutions]
    return keep, counts, total
