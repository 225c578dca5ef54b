"""The whole compiled tree as flat arrays, for the compiled all-links FK kernel.

Links are in topological order (a parent before its children), so one pass from the root fills
every frame. Link l's frame is its parent's, times the constant origin ``origin[l]`` (3 x 4, its
kind 0 identity, 1 translation, 2 general), times its motions ``m_start[l] .. m_end[l] - 1``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .chain import _EXACT, PRE_GENERAL, _axis_code, _pre_kind

if TYPE_CHECKING:
    from .compiled import CompiledRobot

__all__ = ["TreeArrays", "tree_arrays"]


@dataclass(frozen=True, eq=False)
class TreeArrays:
    """Shapes: L links, M motions. See the module docstring."""

    parent: np.ndarray        # (L,) int64, -1 for the root
    origin: np.ndarray        # (L, 3, 4)
    origin_kind: np.ndarray   # (L,) int64: 0 identity, 1 translation, 2 signed permutation, 3 general
    perm: np.ndarray          # (L, 3) int64: kind 2, column j of the rotation is sign[j] * e_perm[j]
    sign: np.ndarray          # (L, 3)
    m_start: np.ndarray       # (L,) int64
    m_end: np.ndarray         # (L,) int64
    kind: np.ndarray          # (M,) int64: 0 rotation, 1 translation
    axis: np.ndarray          # (M, 3)
    axis_code: np.ndarray     # (M,) int64
    var: np.ndarray           # (M,) int64: index into q
    mult: np.ndarray          # (M,)
    off: np.ndarray           # (M,)

    def kernel_args(self) -> tuple:
        return (self.parent, self.origin, self.origin_kind, self.perm, self.sign, self.m_start, self.m_end,
                self.kind, self.axis, self.axis_code, self.var, self.mult, self.off)


def tree_arrays(cr: CompiledRobot) -> TreeArrays:
    """The arrays of ``cr`` (build once; :meth:`CompiledRobot.arrays` caches them)."""
    L, M = len(cr.links), len(cr.motions)
    origin = np.zeros((L, 3, 4))
    origin_kind = np.zeros(L, dtype=np.int64)
    perm = np.tile(np.arange(3, dtype=np.int64), (L, 1))
    sign = np.ones((L, 3))
    m_start = np.zeros(L, dtype=np.int64)
    m_end = np.zeros(L, dtype=np.int64)
    for i, link in enumerate(cr.links):
        origin[i] = link.T_parent_joint[:3, :4]
        origin_kind[i] = _pre_kind(link.T_parent_joint)
        if origin_kind[i] == PRE_GENERAL:
            signed = _signed_permutation(link.T_parent_joint[:3, :3])
            if signed is not None:
                origin_kind[i] = 2
                perm[i], sign[i] = signed
            else:
                origin_kind[i] = 3
        if link.motions:
            m_start[i], m_end[i] = link.motions[0], link.motions[-1] + 1
    motions = cr.motions
    return TreeArrays(
        parent=np.array([link.parent for link in cr.links], dtype=np.int64),
        origin=origin, origin_kind=origin_kind, perm=perm, sign=sign, m_start=m_start, m_end=m_end,
        kind=np.array([0 if m.kind == "R" else 1 for m in motions], dtype=np.int64).reshape(M),
        axis=np.array([m.axis for m in motions], dtype=float).reshape(M, 3),
        axis_code=np.array([_axis_code(m.axis) for m in motions], dtype=np.int64).reshape(M),
        var=np.array([m.variable for m in motions], dtype=np.int64).reshape(M),
        mult=np.array([m.multiplier for m in motions], dtype=float).reshape(M),
        off=np.array([m.offset for m in motions], dtype=float).reshape(M),
    )


def _signed_permutation(R: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """(perm, sign) with R[:, j] = sign[j] * e_perm[j] when every entry of R is 0 or +-1 (to 4 eps)."""
    rounded = np.round(R)
    if np.any(np.abs(R - rounded) > _EXACT) or not np.all(np.sum(np.abs(rounded), axis=0) == 1):
        return None
    perm = np.argmax(np.abs(rounded), axis=0).astype(np.int64)
    return perm, rounded[perm, np.arange(3)].astype(float)
