"""Small helpers shared by the rules: option lookup, message formatting, a cached topology.

Rules see untrusted models: names may be None or duplicated, joints may dangle, the graph may
hold cycles. Everything here tolerates that and never recurses over the graph.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

from ...model import Joint, Link, Pose, Robot, SourceSpan
from ...text import excerpt

__all__ = [
    "opt", "q", "num", "span_of", "joint_units", "Topology", "topology", "iter_origins",
    "iter_geometries", "is_finite", "file_span", "inertial_tensor", "moments_text", "INERTIA_ZERO_FLOOR",
    "is_zero_inertia", "resolve_mesh", "local_mesh_path",
]


def opt(rule: Any, ctx: Any, name: str) -> Any:
    """The rule's option ``name``: the configured value, else the rule's default."""
    options = getattr(ctx, "options", None) or {}
    return options.get(name, type(rule).options[name])


def q(name: str | None) -> str:
    """A name as it appears in messages: ``'elbow'``, or ``(unnamed)``; quoted, escaped and
    bounded (:func:`robokin.text.excerpt`), since it comes from the file."""
    return "(unnamed)" if name is None or name == "" else excerpt(name, 100)


def num(x: float | None) -> str:
    """A number as it appears in messages, short but exact enough (6 significant digits)."""
    if x is None:
        return "(absent)"
    try:
        return f"{float(x):.6g}"
    except (TypeError, ValueError):
        return str(x)


def is_finite(*xs: Any) -> bool:
    """True when every value is a real, finite number."""
    try:
        return all(x is not None and math.isfinite(float(x)) for x in xs)
    except (TypeError, ValueError):
        return False


def span_of(*candidates: Any) -> SourceSpan | None:
    """The first candidate that is a span, or the ``.span`` of the first element that has one."""
    for c in candidates:
        if c is None:
            continue
        if isinstance(c, SourceSpan):
            return c
        span = getattr(c, "span", None)
        if span is not None:
            return span
    return None


def joint_units(joint_type: str | None) -> tuple[str, str, str]:
    """(position, velocity, effort) units of a joint type: rad, rad/s, N m or m, m/s, N."""
    if joint_type == "prismatic":
        return "m", "m/s", "N"
    return "rad", "rad/s", "N m"


@dataclass
class Topology:
    """The joint graph of a robot, computed once per robot and shared by the rules.

    Attributes:
        links_by_name: link name -> every link of that name (duplicates kept), document order.
        joints_by_name: joint name -> every joint of that name.
        parent_joints: child link name -> every joint naming it as child.
        child_joints: parent link name -> every joint naming it as parent.
        lumped_mass: link name -> its mass [kg] plus that of every link hanging below it on
            fixed joints (what Gazebo's fixed-joint lumping leaves on the link); absent masses
            and negative or non-finite ones count as 0.
    """

    links_by_name: dict[str, list[Link]] = field(default_factory=dict)
    joints_by_name: dict[str, list[Joint]] = field(default_factory=dict)
    parent_joints: dict[str, list[Joint]] = field(default_factory=dict)
    child_joints: dict[str, list[Joint]] = field(default_factory=dict)
    _lumped: dict[str, float] | None = None

    @property
    def lumped_mass(self) -> dict[str, float]:
        if self._lumped is None:
            self._lumped = {name: self._lump(name) for name in self.links_by_name}
        return self._lumped

    def _lump(self, start: str) -> float:
        total, seen, stack = 0.0, {start}, [start]
        while stack:
            name = stack.pop()
            for link in self.links_by_name.get(name, ())[:1]:
                m = link.inertial.mass if link.inertial is not None else None
                if is_finite(m) and m > 0:
                    total += float(m)
            for j in self.child_joints.get(name, ()):
                if j.type == "fixed" and j.child is not None and j.child not in seen:
                    seen.add(j.child)
                    stack.append(j.child)
        return total

    def is_moving(self, link_name: str) -> bool:
        """True when some joint with a movable type has this link as its child."""
        return any(j.is_movable for j in self.parent_joints.get(link_name, ()))


_CACHE: list[tuple[Robot, Topology]] = []


def topology(robot: Robot) -> Topology:
    """The :class:`Topology` of ``robot``, cached by identity for the last few robots."""
    for r, t in _CACHE:
        if r is robot:
            return t
    t = Topology()
    for link in robot.links or ():
        if link.name is not None:
            t.links_by_name.setdefault(link.name, []).append(link)
    for joint in robot.joints or ():
        if joint.name is not None:
            t.joints_by_name.setdefault(joint.name, []).append(joint)
        if joint.child is not None:
            t.parent_joints.setdefault(joint.child, []).append(joint)
        if joint.parent is not None:
            t.child_joints.setdefault(joint.parent, []).append(joint)
    _CACHE.insert(0, (robot, t))
    del _CACHE[4:]
    return t


def iter_origins(robot: Robot) -> Iterator[tuple[str, Pose]]:
    """Every ``<origin>`` of the robot with a readable owner: ``("joint 'elbow'", pose)``, ..."""
    for joint in robot.joints or ():
        if joint.origin is not None:
            yield f"joint {q(joint.name)}", joint.origin
    for link in robot.links or ():
        owner = f"link {q(link.name)}"
        if link.inertial is not None and link.inertial.origin is not None:
            yield f"{owner} inertial", link.inertial.origin
        for kind, items in (("visual", link.visuals), ("collision", link.collisions)):
            for item in items or ():
                if item.origin is not None:
                    yield f"{owner} {kind}", item.origin


def iter_geometries(robot: Robot) -> Iterator[tuple[Link, str, Any]]:
    """Every (link, "visual" | "collision", element) whose ``geometry`` may be inspected."""
    for link in robot.links or ():
        for kind, items in (("visual", link.visuals), ("collision", link.collisions)):
            for item in items or ():
                yield link, kind, item


def iter_shapes(robot: Robot) -> Iterator[tuple[Link, str, Any, Any]]:
    """Every (link, "visual" | "collision", element, shape) of the links' geometries."""
    for link, kind, item in iter_geometries(robot):
        for shape in (item.geometry.shapes if item.geometry is not None else ()) or ():
            yield link, kind, item, shape


def iter_limits(robot: Robot, types: tuple[str, ...] | None = None) -> Iterator[tuple[Any, Any]]:
    """Every (joint, ``<limit>``) of the joints that have one, of the given types (None: all)."""
    for joint in robot.joints or ():
        if joint.limit is not None and (types is None or joint.type in types):
            yield joint, joint.limit


def file_span(ctx: Any, line: int | None = None, column: int | None = None) -> SourceSpan:
    """A span into the checked file itself (line 0: the whole file)."""
    return SourceSpan(getattr(ctx, "path", None), int(line or 0), int(column or 0), "")


def inertial_tensor(link: Link) -> Any:
    """(mass [kg], I (3, 3) [kg m^2]) of a link with a finite positive mass and a finite
    ``<inertia>``, else None. Absent entries count as 0."""
    import numpy as np

    inertial = link.inertial
    if inertial is None or inertial.inertia is None or not is_finite(inertial.mass) or inertial.mass <= 0:
        return None
    I = inertial.inertia.matrix
    if not np.all(np.isfinite(I)):
        return None
    return float(inertial.mass), I


def massive_links(robot: Any) -> Iterator[tuple[Link, float, Any]]:
    """(link, mass [kg], I (3, 3) [kg m^2]) for every link with a usable inertia (see
    :func:`inertial_tensor`), in document order."""
    for link in robot.links or ():
        got = inertial_tensor(link)
        if got is not None:
            yield link, got[0], got[1]


#: Principal moments at most this large are numerical noise [kg m^2]: a tensor whose moments are all
#: within it is "zero" (IN03), not ill-conditioned or indefinite. An absolute floor, since a tensor's
#: own scale cannot tell noise from signal: it is far below any physical link (a 1 g part of
#: 0.03 mm radius has 1e-12) and far above the rounding left in CAD exports (a 1.34 kg head with
#: ixy = 2.4e-35 and every other entry 0).
INERTIA_ZERO_FLOOR = 1e-12


def is_zero_inertia(I: Any) -> bool:
    """True when every principal moment of the (3, 3) tensor is within :data:`INERTIA_ZERO_FLOOR`."""
    import numpy as np

    if np.max(np.abs(I)) > INERTIA_ZERO_FLOOR:  # the spectral norm is at least the largest entry
        return False
    return bool(np.max(np.abs(np.linalg.eigvalsh(0.5 * I + 0.5 * I.T))) <= INERTIA_ZERO_FLOOR)


def moments_text(values: Iterable[float]) -> str:
    """Principal moments for messages: ``0.1, 0.2, 0.5 kg m^2``."""
    return ", ".join(f"{float(v):.4g}" for v in values) + " kg m^2"


def resolve_mesh(ctx: Any, filename: str | None) -> Any:
    """``robokin.io.packages.resolve_uri`` of a mesh or texture ``filename`` relative to the
    checked file, with the context's package paths; None when there is nothing to resolve."""
    import os

    if not filename or not str(filename).strip():
        return None
    from ...io.packages import resolve_uri

    base = os.path.dirname(os.path.abspath(ctx.path)) if getattr(ctx, "path", None) else os.getcwd()
    return resolve_uri(str(filename), base, tuple(getattr(ctx, "package_paths", ()) or ()))


def local_mesh_path(ctx: Any, filename: str | None) -> str | None:
    """The local file a mesh ``filename`` names, when it resolves and exists; else None."""
    import os

    try:
        resolved = resolve_mesh(ctx, filename)
    except Exception:  # noqa: BLE001 - resolution problems are AS0x findings, not crashes
        return None
    if resolved is None or resolved.path is None:
        return None
    path = os.fspath(resolved.path)
    return path if os.path.isfile(path) else None
