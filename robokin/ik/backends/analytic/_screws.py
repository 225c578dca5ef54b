"""The canonical form: a revolute chain as screws about lines in the base frame.

Any description of a serial chain (a URDF with any base and tool transforms, a DH table in either
convention, joint offsets, axis signs, mimic multipliers) compiles to
``T_base_tip = C_0 M_0(v_0) C_1 ... M_{E-1}(v_{E-1}) C_E`` with ``v_e = mult_e x_{var_e} + off_e``
(:mod:`robokin.kinematics.chain`). Collecting the constants gives the product of exponentials

    T_base_tip(v) = S_0(v_0) S_1(v_1) ... S_{E-1}(v_{E-1}) T_zero,

where S_e(t) is the rotation by t [rad] about the line through ``c[e]`` with unit direction ``h[e]``
(both in the base frame, at v = 0) and ``T_zero`` is the tip's pose at v = 0. The closed forms only
need these lines: which ones meet, which are parallel, and where.

Two operations keep the form: :func:`reversed_screws` (T^-1 is a chain of the same kind, tip to
base) and :func:`fixed_screws` (one joint frozen at a value, as the free joint of a 7-DOF arm).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ....kinematics.chain import Chain

__all__ = ["Screws", "screws_of", "reversed_screws", "fixed_screws", "screw_matrix"]


@dataclass(frozen=True, eq=False)
class Screws:
    """A revolute chain as lines. h: unit axes, shape (E, 3); c: a point on each axis [m], shape (E, 3);
    T_zero: the tip's pose at v = 0, shape (4, 4); all in the base frame."""

    h: np.ndarray
    c: np.ndarray
    T_zero: np.ndarray

    @property
    def E(self) -> int:
        return int(self.h.shape[0])


def screws_of(chain: Chain) -> Screws:
    """The lines of a chain of rotations (the caller checks that every motion is a rotation)."""
    E = len(chain.kind)
    h, c = np.empty((E, 3)), np.empty((E, 3))
    T = np.eye(4)
    for e in range(E):
        C = np.eye(4)
        C[:3, :4] = chain.pre[e]
        T = T @ C
        c[e] = T[:3, 3]
        a = T[:3, :3] @ chain.axis[e]
        h[e] = a / np.linalg.norm(a)
    C = np.eye(4)
    C[:3, :4] = chain.pre[E]
    return Screws(h, c, T @ C)


def screw_matrix(h: np.ndarray, c: np.ndarray, t: float) -> np.ndarray:
    """The rigid motion (4, 4) of a rotation by t [rad] about the line through c with direction h."""
    k = np.array([[0.0, -h[2], h[1]], [h[2], 0.0, -h[0]], [-h[1], h[0], 0.0]])
    R = np.eye(3) + np.sin(t) * k + (1.0 - np.cos(t)) * (k @ k)
    G = np.eye(4)
    G[:3, :3] = R
    G[:3, 3] = c - R @ c
    return G


def reversed_screws(s: Screws) -> Screws:
    """The chain of T^-1, tip to base: T^-1(v) = S'_0(v_{E-1}) ... S'_{E-1}(v_0) T_zero^-1 with the lines
    mapped by T_zero^-1 and their directions negated (so the values v keep their signs)."""
    Ti = np.linalg.inv(s.T_zero)
    h = -(s.h[::-1] @ Ti[:3, :3].T)
    c = s.c[::-1] @ Ti[:3, :3].T + Ti[:3, 3]
    return Screws(np.ascontiguousarray(h), np.ascontiguousarray(c), Ti)


def fixed_screws(s: Screws, j: int, t: float) -> Screws:
    """The chain with joint j frozen at value t [rad]: S_j(t) moves every later line and the tip."""
    G = screw_matrix(s.h[j], s.c[j], t)
    h, c = s.h.copy(), s.c.copy()
    h[j + 1:] = h[j + 1:] @ G[:3, :3].T
    c[j + 1:] = c[j + 1:] @ G[:3, :3].T + G[:3, 3]
    keep = np.arange(s.E) != j
    return Screws(h[keep], c[keep], G @ s.T_zero)


def fk_screws(s: Screws, v: np.ndarray) -> np.ndarray:
    """T_base_tip (4, 4) at motion values v (E,) [rad] (for tests and checks)."""
    T = np.eye(4)
    for e in range(s.E):
        T = T @ screw_matrix(s.h[e], s.c[e], float(v[e]))
    return T @ s.T_zero
