"""What an SRDF's groups and group states mean for a robot: joints, the chain, joint values.

- :func:`group_joints`: a group's joints (its joints, the joints that carry its links, the joints
  of its chains, and its subgroups', recursively), in tree order;
- :func:`group_chain`: the (base, tip) a group spans, for ``robokin ik --group``: its ``<chain>``
  when it has one, else the serial chain its joints lie on;
- :func:`state_values`: a group state as joint variable -> value [rad, m] (``--state NAME``);
- :func:`srdf_for`: the SRDF named with ``--srdf``, or the one found by the ROS layout.
"""

from __future__ import annotations

import os

from ..errors import ModelError, ParseError
from ..model import Robot, variable_names_of
from .srdf import Srdf, find_srdf, read_srdf, srdf_candidate

__all__ = ["group_joints", "group_chain", "state_values", "state_configuration", "srdf_for"]


def _where(srdf: Srdf, line: int | None) -> str:
    return f"{srdf.path or 'SRDF'}{f':{line}' if line else ''}"


def group_joints(srdf: Srdf, robot: Robot, name: str) -> tuple[str, ...]:
    """The joints of group ``name``, in the robot's tree order.

    Raises:
        UnknownNameError: no such group, or a group naming a link or joint the robot lacks.
        ModelError: a group that contains itself, or a chain whose tip is not below its base.
    """
    found: set[str] = set()
    _collect(srdf, robot, name, found, ())
    return tuple(j.name for j in robot.tree_joints if j.name in found)


def _collect(srdf: Srdf, robot: Robot, name: str, found: set[str], stack: tuple[str, ...]) -> None:
    if name in stack:
        raise ModelError(f"{_where(srdf, srdf.group(name).line)}: group {name!r} contains itself "
                         f"({' -> '.join([*stack, name])})")
    group = srdf.group(name)
    parent_joint = {j.child: j.name for j in robot.tree_joints}
    for joint in group.joints:
        robot.joint(joint)
        found.add(joint)
    for link in group.links:
        robot.link(link)
        if link in parent_joint:
            found.add(parent_joint[link])  # type: ignore[arg-type]
    for base, tip in group.chains:
        robot.link(base)
        robot.link(tip)
        path, link = [], tip
        while link != base:
            if link not in parent_joint:
                raise ModelError(f"{_where(srdf, group.line)}: group {name!r}: chain tip {tip!r} is not below "
                                 f"its base {base!r}")
            path.append(parent_joint[link])
            link = robot.joint(parent_joint[link]).parent  # type: ignore[arg-type,assignment]
        found.update(path)  # type: ignore[arg-type]
    for sub in group.subgroups:
        _collect(srdf, robot, sub, found, (*stack, name))


def group_chain(srdf: Srdf, robot: Robot, name: str) -> tuple[str, str]:
    """(base, tip) of group ``name``: its chain if it has exactly one, else the parent link of its
    topmost joint and the child link of its deepest, which must lie on one serial chain.

    Raises:
        UnknownNameError: see :func:`group_joints`.
        ModelError: a group with several chains, no joints, or joints on several branches.
    """
    group = srdf.group(name)
    if len(group.chains) == 1 and not group.subgroups:
        return group.chains[0]
    if len(group.chains) > 1:
        raise ModelError(f"{_where(srdf, group.line)}: group {name!r} has {len(group.chains)} chains; "
                         "--group needs one (name the chain's group, or give --base and --tip)")
    joints = group_joints(srdf, robot, name)
    if not joints:
        raise ModelError(f"{_where(srdf, group.line)}: group {name!r} has no joints: no chain to solve for")
    by_name = {j.name: j for j in robot.tree_joints}
    children = {by_name[j].child for j in joints}
    parents = {by_name[j].parent for j in joints}
    tips = [c for c in children if c not in parents]
    bases = [by_name[j].parent for j in joints if by_name[j].parent not in children]
    if len(tips) != 1 or len(set(bases)) != 1:
        raise ModelError(f"{_where(srdf, group.line)}: group {name!r} is not one serial chain (its joints end "
                         f"in {', '.join(sorted(map(str, tips)))}); give --base and --tip")
    base, tip = bases[0], tips[0]
    # every joint of the group must lie on the path base -> tip
    on_path, link = set(), tip
    parent_joint = {j.child: j for j in robot.tree_joints}
    while link != base:
        joint = parent_joint[link]
        on_path.add(joint.name)
        link = joint.parent
    if not set(joints) <= on_path:
        raise ModelError(f"{_where(srdf, group.line)}: group {name!r} is not one serial chain; give --base and --tip")
    return str(base), str(tip)


def state_values(srdf: Srdf, robot: Robot, name: str) -> tuple[dict[str, float], list[str]]:
    """Group state ``name`` as joint variable -> value [rad, m] (robot.joint_names' names), and the
    joints it names that the robot lacks (ignored: a virtual joint such as Pinocchio's ``root_joint``
    for the floating base, or a joint of another variant of the robot).

    Values of fixed and mimic joints are ignored (a mimic joint follows its source). A planar joint
    takes 3 values (x, y, theta), a floating one 6 (x, y, z, roll, pitch, yaw); MoveIt's 7
    (a quaternion) are read as x, y, z and the quaternion's roll, pitch, yaw.

    Raises:
        UnknownNameError: no such state.
        ParseError: a joint given the wrong number of values (with the state's line).
    """
    state = srdf.state(name)
    out: dict[str, float] = {}
    lacking: list[str] = []
    for joint_name, values in state.values:
        if not robot.has_joint(joint_name):
            lacking.append(joint_name)
            continue
        joint = robot.joint(joint_name)
        variables = variable_names_of(joint)
        if not variables:
            continue
        if len(variables) == 6 and len(values) == 7:
            import numpy as np

            from ..kinematics.transforms import rpy_from_matrix
            from ..model.elements import matrix_from_quat_xyzw

            T = np.eye(4)
            T[:3, :3] = matrix_from_quat_xyzw(values[3:])
            values = (*values[:3], *rpy_from_matrix(T).tolist())
        if len(values) != len(variables):
            raise ParseError(f"group state {name!r}: joint {joint_name!r} needs {len(variables)} value"
                             f"{'s' * (len(variables) > 1)}, the state gives {len(values)}", srdf.path, state.line,
                             kind="srdf")
        out.update(zip(variables, (float(v) for v in values)))
    return out, lacking


def srdf_for(description: str | os.PathLike[str] | None, explicit: str | os.PathLike[str] | None = None,
             *, needed_for: str | None = None) -> Srdf | None:
    """The SRDF ``explicit`` (``--srdf``), else the one beside ``description`` by the ROS layout
    (``../srdf/NAME.srdf``), else None; with ``needed_for`` (an option's name) a missing SRDF is a
    ModelError saying where it was looked for."""
    if explicit is not None:
        return read_srdf(explicit)
    found = find_srdf(description) if description is not None else None
    if found is not None:
        return read_srdf(found)
    if needed_for is not None:
        where = "" if description is None else f" (there is no {srdf_candidate(description)})"
        raise ModelError(f"{needed_for} needs an SRDF: give --srdf FILE{where}")
    return None


def state_configuration(robot: Robot, srdf: Srdf, name: str, fill=None):  # type: ignore[no-untyped-def]
    """Group state ``name`` as a full configuration (robot.dof,) [rad, m]: the state's values, and
    ``fill`` (an array (dof,); default zeros) for the joints it does not name. For the viewer and
    other callers that want the state as q; the CLI's ``--state`` goes through :func:`state_values`."""
    import numpy as np

    values, _ = state_values(srdf, robot, name)
    q = np.zeros(robot.dof) if fill is None else np.array(fill, dtype=float).reshape(robot.dof)
    index = {n: i for i, n in enumerate(robot.joint_names)}
    for variable, value in values.items():
        q[index[variable]] = value
    return q
