"""The robot compiled once into arrays: topological order, parents, elementary motions, limits.

Every joint becomes zero or more *elementary motions*, each a rotation about or a translation
along a unit axis in the frame reached after the joint's origin and the joint's earlier motions:

    revolute / continuous   R(axis)
    prismatic               P(axis)
    planar (normal n)       P(e1), P(e2), R(n)      e1, e2 an orthonormal basis of the plane
    floating                P(x), P(y), P(z), R(z), R(y), R(x)   (translation, then yaw-pitch-roll)

A motion's value is ``multiplier * q[variable] + offset``; a mimic joint's motion uses its
source joint's variable, so mimic joints add no variables. This is what the generated FK code
(:mod:`robokin.kinematics.codegen`) and the Jacobian read.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ModelError
from ..model import Joint, SourceSpan, variable_names_of

if TYPE_CHECKING:
    from ..model import Robot
    from .arrays import TreeArrays
    from .chain import Chain

__all__ = ["Motion", "CompiledRobot", "compile_robot", "plane_basis"]

_AXIS_TOL = 1e-12


def _where(joint: Joint, span: SourceSpan | None = None) -> str:
    """``file:line:col: `` of a joint (or of one of its elements), when it was read from a file."""
    span = span or joint.span
    if span is None or span.path is None:
        return ""
    return f"{span.path}:{span.line}:{span.column}: "


@dataclass(frozen=True)
class Motion:
    """One elementary motion.

    Attributes:
        kind: ``"R"`` (rotation about ``axis``) or ``"P"`` (translation along ``axis``).
        axis: unit axis in the motion's frame, shape (3,).
        variable: index of the joint variable in q that drives it.
        multiplier, offset: value = multiplier * q[variable] + offset ([rad] or [m]).
        link: index of the link whose frame the joint's last motion produces.
        joint: name of the URDF joint.
    """

    kind: str
    axis: tuple[float, float, float]
    variable: int
    multiplier: float
    offset: float
    link: int
    joint: str


@dataclass(frozen=True)
class CompiledLink:
    """A link in topological order: its parent link, the joint that carries it, its motions."""

    name: str
    parent: int                 # index of the parent link, -1 for the root
    joint: Joint | None         # the joint whose child this link is (None for the root)
    T_parent_joint: np.ndarray  # the joint origin, shape (4, 4)
    motions: tuple[int, ...]    # indices into CompiledRobot.motions, in order of application


@dataclass(frozen=True, eq=False)
class CompiledRobot:
    """The kinematic tree as arrays. Build with :func:`compile_robot`; immutable afterwards.

    Attributes:
        name: the robot's name.
        links: in topological order (root first, depth first).
        link_index: link name -> index into ``links``.
        joint_names: the joint variables, shape-defining for q: ``q.shape[-1] == dof``.
        motions: every elementary motion in topological order.
        lower, upper: variable limits, shape (dof,), [rad] or [m]; +-inf where unbounded.
        angular: shape (dof,), True where the variable is an angle [rad] (else a length [m]).
    """

    name: str
    links: tuple[CompiledLink, ...]
    link_index: dict[str, int]
    joint_names: tuple[str, ...]
    motions: tuple[Motion, ...]
    lower: np.ndarray
    upper: np.ndarray
    angular: np.ndarray
    _functions: dict = field(default_factory=dict, repr=False)

    @property
    def dof(self) -> int:
        return len(self.joint_names)

    @property
    def link_names(self) -> tuple[str, ...]:
        return tuple(link.name for link in self.links)

    def ancestors(self, index: int) -> list[int]:
        """Link indices from the root to ``index`` inclusive."""
        chain = []
        while index >= 0:
            chain.append(index)
            index = self.links[index].parent
        return chain[::-1]

    def ancestry(self, targets: Iterable[int]) -> list[int]:
        """Sorted indices of the targets and all their ancestors, in time linear in the tree
        (each link is visited once, however many targets share it)."""
        seen = bytearray(len(self.links))
        for index in targets:
            while index >= 0 and not seen[index]:
                seen[index] = 1
                index = self.links[index].parent
        return [i for i, s in enumerate(seen) if s]

    def function(self, targets: tuple[int, ...] | None, batch: bool, motions: bool = False):
        """The generated FK function for these target links (None: all), cached."""
        key = (targets, batch, motions)
        fn = self._functions.get(key)
        if fn is None:
            from .codegen import generate_fk

            fn = self._functions[key] = generate_fk(self, targets, batch=batch, with_motions=motions)
        return fn

    def chain(self, base: str | None, tip: str) -> Chain:
        """The chain base -> tip as kernel arrays (:func:`robokin.kinematics.chain.chain_of`), cached."""
        key = ("chain", base, tip)
        ch = self._functions.get(key)
        if ch is None:
            from .chain import chain_of

            ch = self._functions[key] = chain_of(self, base, tip)
        return ch

    def arrays(self) -> TreeArrays:
        """The tree as flat arrays for the compiled FK kernel (:mod:`robokin.kinematics.arrays`), cached."""
        arrays = self._functions.get("arrays")
        if arrays is None:
            from .arrays import tree_arrays

            arrays = self._functions["arrays"] = tree_arrays(self)
        return arrays

    def __getstate__(self) -> dict:
        # generated functions are not picklable; they are rebuilt on first use after unpickling
        state = dict(self.__dict__)
        state["_functions"] = {}
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)


def plane_basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """An orthonormal basis (e1, e2) of the plane with unit ``normal``; e1 x e2 = normal.

    e1 is x projected into the plane (y when x is within ~25 deg of the normal); for normal z
    this gives e1 = x, e2 = y.
    """
    ref = np.array([1.0, 0.0, 0.0]) if abs(normal[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = ref - ref.dot(normal) * normal
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(normal, e1)


def _unit_axis(joint: Joint) -> tuple[float, float, float]:
    axis = np.asarray(joint.effective_axis, dtype=float)
    if not np.all(np.isfinite(axis)):
        raise ModelError(f"{_where(joint, joint.axis_span)}joint {joint.name!r}: axis "
                         f"{tuple(joint.effective_axis)} is not finite")
    scale = float(np.abs(axis).max())   # scaled first: the norm of (1e200, 1e200, 0) must not overflow
    norm = scale * float(np.linalg.norm(axis / scale)) if scale > 0 else 0.0
    if norm < _AXIS_TOL:
        raise ModelError(f"{_where(joint, joint.axis_span)}joint {joint.name!r}: axis "
                         f"{tuple(joint.effective_axis)} has zero length; a movable joint needs a direction")
    unit = (axis / scale) / (norm / scale)
    # keep exact components exact: a (0, 0, 1) axis must stay (0, 0, 1)
    return tuple(float(c) for c in unit)  # type: ignore[return-value]


_X, _Y, _Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


def _joint_motions(joint: Joint, first_variable: int, source: tuple[int, float, float] | None,
                   link: int) -> list[Motion]:
    """The motions of one joint; ``source`` = (variable, multiplier, offset) for a mimic joint."""
    name = joint.name or ""
    if joint.type == "fixed":
        return []
    if joint.type in ("revolute", "continuous", "prismatic"):
        var, mult, off = source if source is not None else (first_variable, 1.0, 0.0)
        kind = "P" if joint.type == "prismatic" else "R"
        return [Motion(kind, _unit_axis(joint), var, mult, off, link, name)]
    if source is not None:
        raise ModelError(f"{_where(joint)}joint {name!r}: a {joint.type} joint cannot mimic another joint")
    if joint.type == "planar":
        n = np.asarray(_unit_axis(joint))
        e1, e2 = plane_basis(n)
        axes = [("P", tuple(map(float, e1)), 0), ("P", tuple(map(float, e2)), 1), ("R", tuple(map(float, n)), 2)]
    elif joint.type == "floating":
        # variables x, y, z, roll, pitch, yaw; applied as Trans(x, y, z) Rz(yaw) Ry(pitch) Rx(roll)
        axes = [("P", _X, 0), ("P", _Y, 1), ("P", _Z, 2), ("R", _Z, 5), ("R", _Y, 4), ("R", _X, 3)]
    else:
        raise ModelError(f"{_where(joint)}joint {name!r}: unknown joint type {joint.type!r}")
    return [Motion(k, a, first_variable + v, 1.0, 0.0, link, name) for k, a, v in axes]  # type: ignore[arg-type]


def _limits(joint: Joint, count: int) -> list[tuple[float, float]]:
    lim = joint.limit
    if joint.type in ("revolute", "prismatic") and lim is not None:
        lo = -math.inf if lim.lower is None else lim.lower
        hi = math.inf if lim.upper is None else lim.upper
        return [(lo, hi)]
    return [(-math.inf, math.inf)] * count


def compile_robot(robot: Robot) -> CompiledRobot:
    """Compile a robot's tree (from its single root) into a :class:`CompiledRobot`.

    Raises:
        ModelError: no single root, a zero axis on a movable joint, a mimic of a missing or
            non-1-dof joint, a mimic cycle, or an unknown joint type in the tree.
    """
    if robot.root is None:
        roots = ", ".join(robot.roots) or "none"
        where = f"{robot.source}: " if robot.source else ""
        raise ModelError(f"{where}robot {robot.name!r} needs exactly one root link for kinematics (roots: {roots})")
    tree = robot.tree_joints
    names = robot.joint_names
    variable_of: dict[str, int] = {}
    position = {name: i for i, name in enumerate(names)}
    for joint in tree:
        vs = variable_names_of(joint)
        if len(vs) == 1:
            variable_of[joint.name or ""] = position[vs[0]]

    links = [CompiledLink(robot.root, -1, None, np.eye(4), ())]
    link_index = {robot.root: 0}
    motions: list[Motion] = []
    bounds: list[tuple[float, float]] = []
    angular: list[bool] = []
    next_variable = 0
    for joint in tree:
        index = len(links)
        source = _mimic_source(robot, joint, variable_of)
        own = len(variable_names_of(joint))
        new = _joint_motions(joint, next_variable, source, index)
        if source is None:
            bounds += _limits(joint, own)
            angular += [any(m.kind == "R" for m in new if m.variable == v)
                        for v in range(next_variable, next_variable + own)]
            next_variable += own
        first = len(motions)
        motions += new
        origin = joint.origin.matrix if joint.origin is not None else np.eye(4)
        links.append(CompiledLink(joint.child or "", link_index[joint.parent or ""], joint, origin,
                                  tuple(range(first, len(motions)))))
        link_index[joint.child or ""] = index

    _check_finite(links, motions)
    dof = len(names)
    lower = np.array([b[0] for b in bounds], dtype=float).reshape(dof)
    upper = np.array([b[1] for b in bounds], dtype=float).reshape(dof)
    return CompiledRobot(robot.name or "", tuple(links), link_index, names, tuple(motions), lower, upper,
                         np.array(angular, dtype=bool).reshape(dof))


def _check_finite(links: list[CompiledLink], motions: list[Motion]) -> None:
    """Refuse constants that are not finite, or whose composition along the tree overflows (two
    origins of 1e308 m), naming the joint; generated code and kernels then never meet inf or nan."""
    for m in motions:
        if not (math.isfinite(m.multiplier) and math.isfinite(m.offset)):
            raise ModelError(f"joint {m.joint!r}: its mimic multiplier {m.multiplier:g} or offset {m.offset:g} "
                             "(composed along a chain of mimic joints) is not a finite number")
    reach = [0.0] * len(links)   # an upper bound of |p_link| at any configuration, along the tree
    for i, link in enumerate(links[1:], 1):
        step = sum(abs(float(v)) for v in link.T_parent_joint[:3, 3])  # Python floats: inf, no warning
        reach[i] = reach[link.parent] + step
        if not (math.isfinite(reach[i]) and np.all(np.isfinite(link.T_parent_joint))):
            joint = link.joint.name if link.joint is not None else link.name
            raise ModelError(f"{_where(link.joint) if link.joint is not None else ''}joint {joint!r}: the joint "
                             "origins up to it add up to a distance that is not a finite number; robokin refuses a "
                             "model whose kinematics cannot be computed in floating point")


def _mimic_source(robot: Robot, joint: Joint, variable_of: dict[str, int]) -> tuple[int, float, float] | None:
    """(variable, multiplier, offset) a mimic joint follows, resolving chains of mimics."""
    if joint.mimic is None:
        return None
    mult, off = 1.0, 0.0
    seen = {joint.name}
    current = joint
    while current.mimic is not None:
        m = current.mimic
        # value = m * value(target) + o, composed along the chain
        mult, off = mult * m.effective_multiplier, off + mult * m.effective_offset
        target = m.joint
        if target in seen:
            raise ModelError(f"{_where(joint)}joint {joint.name!r}: mimic cycle through {target!r}")
        if target is None or not robot.has_joint(target):
            raise ModelError(f"{_where(joint)}joint {joint.name!r} mimics {target!r}, which does not exist")
        seen.add(target)
        current = robot.joint(target)
    if current.name not in variable_of:
        raise ModelError(f"{_where(joint)}joint {joint.name!r} mimics {current.name!r}, "
                         "which is not a 1-dof joint of the tree")
    return variable_of[current.name], mult, off
