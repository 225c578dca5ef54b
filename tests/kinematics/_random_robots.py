"""Random robot trees built directly from model dataclasses, and an independent reference FK.

The reference FK multiplies 4x4 matrices joint by joint with scipy's rotations, sharing no code
with robokin's generated FK, so that agreement means something.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from robokin.model import Joint, JointLimit, Link, Mimic, Pose, Robot

#: joint axes: along +-x, +-y, +-z (the generated code's one-hot case), slanted, and two that are not
#: unit vectors (URDF consumers normalize the axis: robokin, Pinocchio, urdfdom's users alike)
AXES = [(0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 0, -1), (-1, 0, 0), (0, 0.6, 0.8), (0.48, -0.6, 0.64),
        (0, 0, 2.5), (0.3, -0.4, 0)]
TYPES = ["revolute", "continuous", "prismatic", "fixed", "planar", "floating"]

floats = st.floats(-2.0, 2.0, allow_nan=False)
angles = st.one_of(floats, st.sampled_from([0.0, np.pi / 2, -np.pi / 2, np.pi]))


@st.composite
def random_robots(draw, max_links: int = 8, types: list[str] | None = None) -> Robot:  # type: ignore[no-untyped-def]
    n = draw(st.integers(1, max_links))
    types = types or TYPES
    joints = []
    one_dof: list[str] = []   # every 1-dof joint so far, mimic joints included: mimics of mimics arise
    for i in range(n):
        parent = draw(st.integers(0, i))
        jtype = draw(st.sampled_from(types))
        mimic = None
        if jtype in ("revolute", "continuous", "prismatic") and one_dof and draw(st.booleans()) and draw(st.booleans()):
            mimic = Mimic(joint=draw(st.sampled_from(one_dof)), multiplier=draw(floats), offset=draw(floats))
        origin = Pose(xyz=(draw(floats), draw(floats), draw(floats)), rpy=(draw(angles), draw(angles), draw(angles)))
        if draw(st.integers(0, 5)) == 0:
            q = np.array([draw(floats), draw(floats), draw(floats), draw(floats)]) + [0, 0, 0, 3.0]
            origin = Pose(xyz=origin.xyz, quat_xyzw=tuple(float(v) for v in q))
        name = f"j{i}"
        joints.append(Joint(name=name, type=jtype, parent=f"l{parent}", child=f"l{i + 1}", origin=origin,
                            axis=draw(st.sampled_from(AXES)), mimic=mimic,
                            limit=JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)))
        if jtype in ("revolute", "continuous", "prismatic"):
            one_dof.append(name)
    return Robot(name="random", links=tuple(Link(name=f"l{i}") for i in range(n + 1)), joints=tuple(joints))


#: mimic multipliers away from 1 (either sign) and offsets away from 0: with these, composing a
#: chain wrongly (an offset not scaled by the multiplier that follows it, a multiplier applied
#: twice) changes the answer by far more than the tolerance
_multipliers = st.tuples(st.sampled_from([-1.0, 1.0]), st.floats(0.3, 0.8) | st.floats(1.3, 2.5)).map(
    lambda t: t[0] * t[1])
_offsets = st.tuples(st.sampled_from([-1.0, 1.0]), st.floats(0.2, 1.5)).map(lambda t: t[0] * t[1])


@st.composite
def mimic_chain_robots(draw, pinocchio: bool = False) -> Robot:  # type: ignore[no-untyped-def]
    """A random tree holding a mimic-of-mimic chain (2 to 4 levels deep) with non-unit multipliers
    and non-zero offsets, mimic joints sometimes written before their source and sometimes on
    another branch. ``pinocchio``: only joints Pinocchio's URDF reader reads as robokin does
    (planar only with normal z, rpy origins).
    """
    types = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar"]
    kinds = ["revolute", "continuous", "prismatic"]
    n_chain = draw(st.integers(3, 5))       # the source and 2 to 4 mimic levels
    n_other = draw(st.integers(0, 4))
    n = n_chain + n_other
    chain_slots = sorted(draw(st.permutations(range(n)))[:n_chain])
    order = draw(st.permutations(range(n_chain)))  # which chain member sits in which slot
    chain_at = {slot: order[k] for k, slot in enumerate(chain_slots)}
    joints: list[Joint] = []
    for i in range(n):
        parent = draw(st.integers(0, i))
        if i in chain_at:
            level = chain_at[i]
            jtype = draw(st.sampled_from(kinds))
            mimic = None if level == 0 else Mimic(joint=f"c{level - 1}", multiplier=draw(_multipliers),
                                                 offset=draw(_offsets))
            name = f"c{level}"
        else:
            jtype, mimic, name = draw(st.sampled_from(types)), None, f"j{i}"
        if pinocchio and jtype == "planar":
            axis = (0, 0, 1)
        else:
            axis = draw(st.sampled_from(AXES))
        origin = Pose(xyz=(draw(floats), draw(floats), draw(floats)), rpy=(draw(angles), draw(angles), draw(angles)))
        joints.append(Joint(name=name, type=jtype, parent=f"l{parent}", child=f"l{i + 1}", origin=origin,
                            axis=axis, mimic=mimic,
                            limit=JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0)))
    return Robot(name="mimics", links=tuple(Link(name=f"l{i}") for i in range(n + 1)), joints=tuple(joints))


def urdf_text(robot: Robot) -> str:
    """The URDF of a robot built here, written with ElementTree (not robokin's writer), so that a
    reader other than robokin (Pinocchio) sees the same robot. Quaternion origins become rpy."""
    import xml.etree.ElementTree as ET

    root = ET.Element("robot", name=robot.name or "r")
    for link in robot.links:
        ET.SubElement(root, "link", name=link.name or "")
    for j in robot.joints:
        el = ET.SubElement(root, "joint", name=j.name or "", type=j.type or "")
        if j.origin is not None:
            o = j.origin
            rpy = (Rotation.from_quat(o.quat_xyzw).as_euler("xyz") if o.quat_xyzw is not None
                   else (o.rpy or (0.0, 0.0, 0.0)))
            ET.SubElement(el, "origin", xyz=" ".join(repr(float(v)) for v in (o.xyz or (0, 0, 0))),
                          rpy=" ".join(repr(float(v)) for v in rpy))
        ET.SubElement(el, "parent", link=j.parent or "")
        ET.SubElement(el, "child", link=j.child or "")
        if j.axis is not None:
            ET.SubElement(el, "axis", xyz=" ".join(repr(float(v)) for v in j.axis))
        if j.limit is not None and j.type in ("revolute", "prismatic", "continuous"):
            lim = j.limit
            attrs = {"effort": repr(lim.effort), "velocity": repr(lim.velocity)}
            if j.type != "continuous":
                attrs |= {"lower": repr(lim.lower), "upper": repr(lim.upper)}
            ET.SubElement(el, "limit", attrs)
        if j.mimic is not None:
            ET.SubElement(el, "mimic", joint=j.mimic.joint or "", multiplier=repr(j.mimic.effective_multiplier),
                          offset=repr(j.mimic.effective_offset))
    return ET.tostring(root, encoding="unicode")


def _unit(v) -> np.ndarray:  # type: ignore[no-untyped-def]
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _T(R=None, p=None) -> np.ndarray:  # type: ignore[no-untyped-def]
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = R
    if p is not None:
        T[:3, 3] = p
    return T


def _origin(pose: Pose) -> np.ndarray:
    if pose.quat_xyzw is not None:
        R = Rotation.from_quat(pose.quat_xyzw).as_matrix()
    else:
        R = Rotation.from_euler("xyz", pose.rpy or (0, 0, 0)).as_matrix()  # extrinsic x, y, z = URDF rpy
    return _T(R, pose.xyz or (0, 0, 0))


def reference_fk(robot: Robot, q: np.ndarray) -> dict[str, np.ndarray]:
    """T_root_link for every link, the slow and obvious way."""
    values: dict[str, float | tuple] = {}
    k = 0
    for j in robot.tree_joints:
        width = {"revolute": 1, "continuous": 1, "prismatic": 1, "fixed": 0, "planar": 3, "floating": 6}[j.type]
        if j.mimic is None:
            values[j.name] = tuple(q[k:k + width])
            k += width
    for j in robot.tree_joints:  # mimic values from their (possibly mimicking) sources
        if j.mimic is not None:
            src, m, o = j.mimic.joint, j.mimic.effective_multiplier, j.mimic.effective_offset
            chain = [(m, o)]
            while robot.joint(src).mimic is not None:
                mm = robot.joint(src).mimic
                chain.append((mm.effective_multiplier, mm.effective_offset))
                src = mm.joint
            v = values[src][0]
            for mult, off in reversed(chain):
                v = mult * v + off
            values[j.name] = (v,)
    poses = {robot.root: np.eye(4)}
    for j in robot.tree_joints:
        v = values.get(j.name, ())
        a = _unit(j.effective_axis) if j.type != "floating" else None
        if j.type in ("revolute", "continuous"):
            M = _T(Rotation.from_rotvec(a * v[0]).as_matrix())
        elif j.type == "prismatic":
            M = _T(p=a * v[0])
        elif j.type == "planar":
            ref = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
            e1 = _unit(ref - ref.dot(a) * a)
            e2 = np.cross(a, e1)
            M = _T(p=v[0] * e1 + v[1] * e2) @ _T(Rotation.from_rotvec(a * v[2]).as_matrix())
        elif j.type == "floating":
            M = _T(Rotation.from_euler("xyz", v[3:6]).as_matrix(), v[0:3])
        else:
            M = np.eye(4)
        poses[j.child] = poses[j.parent] @ _origin(j.origin) @ M
    return poses


def serial_chain(types: list[str], seed: int = 0) -> Robot:
    """A deterministic chain of the given joint types with random origins and axes."""
    rng = np.random.default_rng(seed)
    joints = tuple(
        Joint(name=f"j{i}", type=t, parent=f"l{i}", child=f"l{i + 1}",
              origin=Pose(xyz=tuple(rng.uniform(-1, 1, 3)), rpy=tuple(rng.uniform(-3, 3, 3))),
              axis=AXES[i % len(AXES)], limit=JointLimit(lower=-3.0, upper=3.0, effort=1.0, velocity=1.0))
        for i, t in enumerate(types))
    return Robot(name="chain", links=tuple(Link(name=f"l{i}") for i in range(len(types) + 1)), joints=joints)
