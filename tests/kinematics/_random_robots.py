"""Random robot trees built directly from model dataclasses, and an independent reference FK.

The reference FK multiplies 4x4 matrices joint by joint with scipy's rotations, sharing no code
with robokin's generated FK, so that agreement means something.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from robokin.model import Joint, JointLimit, Link, Mimic, Pose, Robot

AXES = [(0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 0, -1), (-1, 0, 0), (0, 0.6, 0.8), (0.48, -0.6, 0.64)]
TYPES = ["revolute", "continuous", "prismatic", "fixed", "planar", "floating"]

floats = st.floats(-2.0, 2.0, allow_nan=False)
angles = st.one_of(floats, st.sampled_from([0.0, np.pi / 2, -np.pi / 2, np.pi]))


@st.composite
def random_robots(draw, max_links: int = 8, types: list[str] | None = None) -> Robot:  # type: ignore[no-untyped-def]
    n = draw(st.integers(1, max_links))
    types = types or TYPES
    joints = []
    one_dof: list[str] = []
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
        if jtype in ("revolute", "continuous", "prismatic") and mimic is None:
            one_dof.append(name)
    return Robot(name="random", links=tuple(Link(name=f"l{i}") for i in range(n + 1)), joints=tuple(joints))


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
