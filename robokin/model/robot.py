"""The robot: a name, its links, joints, materials and the elements robokin keeps verbatim.

``Robot`` is data. Kinematics, IK, checks and io are functions over it; the few methods here
(``fk``, ``jacobian``) are thin conveniences that compile the robot once and cache the result.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

from ..errors import UnknownNameError
from .elements import JOINT_TYPE_DOF, Joint, Link, Material, RawElement, SourceSpan, _Element

if TYPE_CHECKING:
    import numpy as np

    from ..kinematics.compiled import CompiledRobot

__all__ = ["Robot", "variable_names_of"]

PLANAR_SUFFIXES = ("x", "y", "theta")
FLOATING_SUFFIXES = ("x", "y", "z", "roll", "pitch", "yaw")


def variable_names_of(joint: Joint) -> tuple[str, ...]:
    """The names of the joint variables a joint contributes, in order.

    A 1-dof joint contributes its own name; a planar joint ``J`` contributes ``J/x``, ``J/y``,
    ``J/theta``; a floating joint ``J/x``, ``J/y``, ``J/z``, ``J/roll``, ``J/pitch``, ``J/yaw``.
    Mimic and fixed joints contribute nothing.
    """
    if joint.mimic is not None or joint.type not in JOINT_TYPE_DOF:
        return ()
    n = JOINT_TYPE_DOF[joint.type]
    if n == 1:
        return (joint.name or "",)
    suffixes = PLANAR_SUFFIXES if joint.type == "planar" else FLOATING_SUFFIXES if n == 6 else ()
    return tuple(f"{joint.name}/{s}" for s in suffixes)


@dataclass(frozen=True, kw_only=True)
class Robot(_Element):
    """A robot description.

    Attributes:
        name: ``<robot name>``.
        version: ``<robot version>`` as written (None: absent, meaning 1.0).
        links, joints, materials: in document order; duplicates and dangling references are
            kept so that ``check`` can report them.
        source: the file it was read from, if any.
        source_format: ``"urdf"``, ``"xacro"`` or ``"dh"``.
        metadata: reader-specific extras (``doctype`` and ``entities`` if the XML declared them,
            never resolved; ``dh_table`` for DH input); not compared by ``==``.
        other: top-level elements in document order that are not links, joints or materials
            (transmission, gazebo, sensor, anything unknown), kept verbatim.
    """

    name: str | None = None
    version: str | None = None
    links: tuple[Link, ...] = ()
    joints: tuple[Joint, ...] = ()
    materials: tuple[Material, ...] = ()
    other: tuple[RawElement, ...] = ()
    source: str | None = field(default=None, compare=False)
    source_format: str = field(default="urdf", compare=False)
    source_text: str | None = field(default=None, compare=False, repr=False)
    namespaces: tuple[tuple[str | None, str], ...] = ()
    top_order: tuple[str, ...] = field(default=(), compare=False, repr=False)
    span_root: SourceSpan | None = field(default=None, compare=False, repr=False)
    metadata: dict[str, Any] = field(default_factory=dict, compare=False, repr=False, hash=False)

    # -- lookup -------------------------------------------------------------------------------

    @cached_property
    def _links_by_name(self) -> dict[str, Link]:
        out: dict[str, Link] = {}
        for link in self.links:
            if link.name is not None:
                out.setdefault(link.name, link)
        return out

    @cached_property
    def _joints_by_name(self) -> dict[str, Joint]:
        out: dict[str, Joint] = {}
        for joint in self.joints:
            if joint.name is not None:
                out.setdefault(joint.name, joint)
        return out

    def link(self, name: str) -> Link:
        """The link called ``name``; UnknownNameError lists the valid names."""
        try:
            return self._links_by_name[name]
        except KeyError:
            raise UnknownNameError("link", name, self._links_by_name) from None

    def joint(self, name: str) -> Joint:
        """The joint called ``name``; UnknownNameError lists the valid names."""
        try:
            return self._joints_by_name[name]
        except KeyError:
            raise UnknownNameError("joint", name, self._joints_by_name) from None

    def has_link(self, name: str) -> bool:
        return name in self._links_by_name

    def has_joint(self, name: str) -> bool:
        return name in self._joints_by_name

    # -- the tree -------------------------------------------------------------------------------

    @cached_property
    def roots(self) -> tuple[str, ...]:
        """Links that are no joint's child, in document order."""
        children = {j.child for j in self.joints}
        return tuple(name for name in self._links_by_name if name not in children)

    @property
    def root(self) -> str | None:
        """The root link, or None when there is not exactly one."""
        return self.roots[0] if len(self.roots) == 1 else None

    @cached_property
    def child_joints(self) -> dict[str, tuple[Joint, ...]]:
        """Parent link name -> its child joints in document order."""
        out: dict[str, list[Joint]] = {}
        for j in self.joints:
            if j.parent is not None:
                out.setdefault(j.parent, []).append(j)
        return {k: tuple(v) for k, v in out.items()}

    @cached_property
    def tree_joints(self) -> tuple[Joint, ...]:
        """Joints reachable from the root, depth first, siblings in document order.

        Cycles and second parents are not followed (each link is entered once).
        """
        if self.root is None:
            return ()
        return _depth_first(self.root, self.child_joints)

    @property
    def link_names(self) -> tuple[str, ...]:
        """Links of the tree, root first, in the order of ``tree_joints``."""
        if self.root is None:
            return tuple(self._links_by_name)
        return (self.root, *(j.child for j in self.tree_joints))

    @cached_property
    def joint_names(self) -> tuple[str, ...]:
        """The joint variables (movable, non-mimic joints; planar 3, floating 6), in tree order."""
        return tuple(v for j in self.tree_joints for v in variable_names_of(j))

    @property
    def dof(self) -> int:
        return len(self.joint_names)

    # -- kinematics conveniences ----------------------------------------------------------------

    @cached_property
    def compiled(self) -> CompiledRobot:
        """The robot compiled into arrays and generated code (built on first use, then cached)."""
        from ..kinematics.compiled import compile_robot

        return compile_robot(self)

    def fk(self, q: Any = None, link: str | None = None, base: str | None = None,
           compiled: bool | None = None) -> np.ndarray | dict[str, np.ndarray]:
        """Forward kinematics; see :func:`robokin.kinematics.fk`."""
        from ..kinematics.fk import fk

        return fk(self, q, link=link, base=base, compiled=compiled)

    def jacobian(self, q: Any, link: str, base: str | None = None, frame: str = "base") -> np.ndarray:
        """Geometric Jacobian; see :func:`robokin.kinematics.jacobian`."""
        from ..kinematics.jacobian import jacobian

        return jacobian(self, q, link=link, base=base, frame=frame)


def _depth_first(root: str, child_joints: dict[str, tuple[Joint, ...]]) -> tuple[Joint, ...]:
    out: list[Joint] = []
    seen = {root}

    def visit(link: str) -> None:
        # an explicit stack: files are untrusted and may be deep
        stack: list[tuple[str, int]] = [(link, 0)]
        while stack:
            name, i = stack.pop()
            kids = child_joints.get(name, ())
            while i < len(kids) and kids[i].child in seen:
                i += 1
            if i >= len(kids):
                continue
            j = kids[i]
            seen.add(j.child)  # type: ignore[arg-type]
            out.append(j)
            stack.append((name, i + 1))
            stack.append((j.child, 0))  # type: ignore[arg-type]

    visit(root)
    return tuple(out)
