"""A robokin IK backend in a few lines: damped least squares with a fixed damping.

Only the step is written here. robokin's shared loop does the rest: the seed and random in-limit
restarts, clamping to the joint limits, the budgets, and, once the backend answers, the
verification by robokin's own FK. Install this package (``pip install examples/robokin-ik-example``)
and ``robokin solvers`` lists ``dls``.
"""

from __future__ import annotations

import numpy as np

from robokin.ik import StepBackend

__all__ = ["DampedLeastSquares"]


class DampedLeastSquares(StepBackend):
    """dx = -J^T (J J^T + lambda^2 I)^-1 e on the weighted residual (Wampler 1986; Nakamura 1986)."""

    name = "dls"
    kind = "numeric"
    description = "damped least squares, fixed damping 0.05 (example plugin)"
    capabilities = frozenset({"pose", "position", "weights"})
    damping = 0.05

    def step(self, J: np.ndarray, e: np.ndarray, w: np.ndarray) -> np.ndarray:
        s = np.sqrt(w)
        A, b = s[:, None] * J, s * e
        return -A.T @ np.linalg.solve(A @ A.T + self.damping ** 2 * np.eye(6), b)
