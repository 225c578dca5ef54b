"""Compiled FK and Jacobian of one chain over a population (numba, ``cache=True``): the inner loop of
the ``bio`` backend's evaluation, on robokin's chain kernels (:mod:`robokin.kinematics._chain_kernels`)."""

from __future__ import annotations

import numpy as np
from numba import njit

from ...kinematics._chain_kernels import chain_fk, chain_jacobian

__all__ = ["population_chain"]


@njit(cache=True, nogil=True, error_model="numpy")
def population_chain(X, pre, pre_kind, kind, axis, axis_code, var, mult, off, R_out, p_out, J_out):
    """For each row of X [P, n] (the chain's variables): T_base_tip into R_out [P, 3, 3], p_out [P, 3]
    and the geometric Jacobian (rows [v; w], base frame) into J_out [P, 6, n]."""
    P = X.shape[0]
    E = kind.shape[0]
    n = X.shape[1]
    axes_w = np.empty((E, 3))
    points_w = np.empty((E, 3))
    tmp = np.empty((3, 3))
    R = np.empty((3, 3))
    p = np.empty(3)
    J = np.empty((6, n))
    for i in range(P):
        chain_fk(X[i], pre, pre_kind, kind, axis, axis_code, var, mult, off, R, p, axes_w, points_w, tmp)
        chain_jacobian(p, kind, var, mult, axes_w, points_w, J)
        R_out[i] = R
        p_out[i] = p
        J_out[i] = J
