"""A serial chain base -> tip of the compiled tree, flattened into arrays for the compiled kernels.

The chain is a sequence of elementary motions (see :mod:`robokin.kinematics.compiled`), each one
preceded by a constant transform, and a constant tail transform to the tip:

    T_base_tip(q) = C_0 M_0(v_0) C_1 M_1(v_1) ... C_{E-1} M_{E-1}(v_{E-1}) C_E

C_e folds every joint origin (and every fixed joint) between motion e-1 and motion e. The value of
motion e is ``v_e = mult[e] * x[var[e]] + off[e]``, where x are the *chain variables*: every robot
variable that drives a motion of the chain, in robot order. A mimic joint on the chain whose source
joint is off the chain still moves the tip, so its source is a chain variable too.

Kernels read the arrays; :class:`Chain` keeps the names and the map back into the robot's q.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ModelError, UnknownNameError

if TYPE_CHECKING:
    from .compiled import CompiledRobot

__all__ = ["Chain", "chain_of", "fold_tree_mimic_limits", "AXIS_GENERAL", "PRE_IDENTITY", "PRE_TRANSLATION",
           "PRE_GENERAL"]

#: axis codes: 0, 1, 2 for +x, +y, +z; 3, 4, 5 for -x, -y, -z; 6 for any other unit axis
AXIS_GENERAL = 6
#: kinds of the constant transforms C_e
PRE_IDENTITY, PRE_TRANSLATION, PRE_GENERAL = 0, 1, 2
_EXACT = 4 * np.finfo(float).eps


@dataclass(frozen=True, eq=False)
class Chain:
    """The chain from ``base`` to ``tip`` as arrays (E motions, n chain variables).

    Attributes:
        base, tip: link names.
        variables: robot variable index of each chain variable, shape (n,), ascending.
        names: the chain variables' names, shape (n,).
        pre: the constant transforms C_0 .. C_E as top 3x4 rows, shape (E + 1, 3, 4).
        pre_kind: PRE_IDENTITY, PRE_TRANSLATION or PRE_GENERAL per C_e, shape (E + 1,).
        kind: 0 rotation, 1 translation, per motion, shape (E,).
        axis: unit axis in the motion's frame, shape (E, 3).
        axis_code: 0-5 for +-x, +-y, +-z, AXIS_GENERAL otherwise, shape (E,).
        var: chain variable index per motion, shape (E,).
        mult, off: value = mult * x[var] + off, shape (E,).
        lower, upper: chain variable limits [rad] or [m], shape (n,), +-inf where unbounded; a
            mimic joint's own limits are folded into its source's (value = m x + o within them).
        angular: True where the variable is an angle, shape (n,).
        joints: the names of the URDF joints of the chain's motions, shape (E,).
    """

    base: str
    tip: str
    variables: np.ndarray
    names: tuple[str, ...]
    pre: np.ndarray
    pre_kind: np.ndarray
    kind: np.ndarray
    axis: np.ndarray
    axis_code: np.ndarray
    var: np.ndarray
    mult: np.ndarray
    off: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    angular: np.ndarray
    joints: tuple[str, ...] = field(default=())

    @property
    def n(self) -> int:
        """Number of chain variables."""
        return len(self.variables)

    @cached_property
    def continuous(self) -> np.ndarray:
        """Angular variables without bounds (continuous joints, planar and floating rotations)."""
        return self.angular & ~np.isfinite(self.lower) & ~np.isfinite(self.upper)

    def kernel_args(self) -> tuple:
        """The arrays in the order the kernels take them."""
        return (self.pre, self.pre_kind, self.kind, self.axis, self.axis_code, self.var, self.mult, self.off)


def _axis_code(axis: tuple[float, float, float]) -> int:
    nonzero = [i for i, a in enumerate(axis) if a != 0.0]
    if len(nonzero) == 1 and abs(axis[nonzero[0]]) == 1.0:
        i = nonzero[0]
        return i if axis[i] > 0 else i + 3
    return AXIS_GENERAL


def _pre_kind(C: np.ndarray) -> int:
    R = C[:3, :3]
    if np.all(np.abs(R - np.eye(3)) <= _EXACT):
        return PRE_IDENTITY if np.all(C[:3, 3] == 0.0) else PRE_TRANSLATION
    return PRE_GENERAL


def path_between(cr: CompiledRobot, base: str, tip: str) -> list[int]:
    """Link indices from base (exclusive) to tip (inclusive); ModelError if tip is not below base."""
    for name in (base, tip):
        if name not in cr.link_index:
            raise UnknownNameError("link", name, cr.link_index)
    b, t = cr.link_index[base], cr.link_index[tip]
    path: list[int] = []
    index = t
    while index >= 0 and index != b:
        path.append(index)
        index = cr.links[index].parent
    if index != b:
        raise ModelError(f"link {tip!r} is not below link {base!r} in the tree of {cr.name!r}, so there is "
                         f"no chain from {base!r} to {tip!r}; the base must be an ancestor of the tip "
                         f"(ancestors of {tip!r}: {', '.join(cr.links[i].name for i in cr.ancestors(t))})")
    return path[::-1]


def chain_of(cr: CompiledRobot, base: str | None, tip: str) -> Chain:
    """The chain of ``cr`` from ``base`` (None: the root) to ``tip``.

    Raises:
        UnknownNameError: base or tip is not a link of the tree (the message lists the links).
        ModelError: tip is not below base.
    """
    base = base if base is not None else cr.links[0].name
    path = path_between(cr, base, tip)
    pres: list[np.ndarray] = []
    current = np.eye(4)
    motions = []
    for index in path:
        link = cr.links[index]
        current = current @ link.T_parent_joint
        for m in link.motions:
            pres.append(current)
            motions.append(cr.motions[m])
            current = np.eye(4)
    pres.append(current)
    pre = np.array([C[:3, :4] for C in pres], dtype=float).reshape(len(pres), 3, 4)
    if not np.all(np.isfinite(pre)):
        bad = sorted({cr.links[i].joint.name for i in path if cr.links[i].joint is not None
                      and not np.all(np.isfinite(cr.links[i].T_parent_joint))})
        raise ModelError(f"the chain {base!r} -> {tip!r} has joint origins whose composition is not finite"
                         f"{' (' + ', '.join(map(str, bad)) + ')' if bad else ''}")
    variables = sorted({m.variable for m in motions})
    local = {v: i for i, v in enumerate(variables)}
    lower = cr.lower[variables].astype(float).copy()
    upper = cr.upper[variables].astype(float).copy()
    _fold_mimic_limits(cr, motions, local, lower, upper)
    return Chain(
        base=base, tip=tip,
        variables=np.array(variables, dtype=np.int64),
        names=tuple(cr.joint_names[v] for v in variables),
        pre=pre,
        pre_kind=np.array([_pre_kind(C) for C in pres], dtype=np.int64),
        kind=np.array([0 if m.kind == "R" else 1 for m in motions], dtype=np.int64),
        axis=np.array([m.axis for m in motions], dtype=float).reshape(len(motions), 3),
        axis_code=np.array([_axis_code(m.axis) for m in motions], dtype=np.int64),
        var=np.array([local[m.variable] for m in motions], dtype=np.int64),
        mult=np.array([m.multiplier for m in motions], dtype=float),
        off=np.array([m.offset for m in motions], dtype=float),
        lower=lower, upper=upper,
        angular=cr.angular[variables].copy(),
        joints=tuple(m.joint for m in motions),
    )


def fold_tree_mimic_limits(cr: CompiledRobot, variables: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> None:
    """Intersect the bounds lower, upper (n,) of the robot variables ``variables`` (n,) with those that every
    mimic joint of the tree following one of them implies, on the chain or off it: a mimic joint moves with
    its source wherever it is, so a value of the source that puts it outside its own limits is not a
    configuration of the robot. (:class:`Chain`'s limits fold only the chain's own mimic joints.)"""
    local = {int(v): i for i, v in enumerate(variables)}
    _fold_mimic_limits(cr, [m for m in cr.motions if m.variable in local], local, lower, upper)


def _fold_mimic_limits(cr: CompiledRobot, motions: list, local: dict[int, int], lower: np.ndarray,
                       upper: np.ndarray) -> None:
    """Intersect each source variable's bounds with those a mimic joint's own limits imply."""
    joints = {link.joint.name: link.joint for link in cr.links if link.joint is not None}
    for m in motions:
        joint = joints.get(m.joint)
        if joint is None or joint.mimic is None or joint.type not in ("revolute", "prismatic"):
            continue
        lim = joint.limit
        if lim is None or lim.lower is None or lim.upper is None or m.multiplier == 0.0:
            continue
        lo, hi = (lim.lower - m.offset) / m.multiplier, (lim.upper - m.offset) / m.multiplier
        if lo > hi:
            lo, hi = hi, lo
        i = local[m.variable]
        if math.isfinite(lo) and math.isfinite(hi):
            lower[i], upper[i] = max(lower[i], lo), min(upper[i], hi)
