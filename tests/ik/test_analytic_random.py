"""Property tests of the analytic backend over random geometries of every family, not just the shipped
robots: random DH parameters satisfying only the family's conditions, written (a) as a URDF with random
joint frames, axis signs, zero offsets, base and tool transforms, and (b) as DH tables in both
conventions. Every answer is checked with Pinocchio's FK (an independent implementation): each returned
solution reaches the target to 1e-10 and lies within the limits, the configuration the target came from
is among the solutions, and the branch labels are distinct."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin  # the test extra's independent FK: missing must fail, not skip
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import robokin
from robokin.dh import DHConvention, DHJointType, DHRow, DHTable, convert_convention, robot_from_dh
from robokin.io import robot_from_urdf_string, urdf_from_robot

TWO_PI = 2 * math.pi
#: families: (name, joints, expected family text in the detection summary)
FAMILIES = {
    "wrist-1": "axes 4, 5, 6 meet in a point; axes 1, 2 meet",
    "wrist-2": "axes 4, 5, 6 meet in a point; axes 2, 3 meet",
    "wrist-3": "axes 4, 5, 6 meet in a point; axes 2, 3 parallel",
    "wrist-4": "axes 4, 5, 6 meet in a point; axes 1, 2 parallel",
    "shoulder-56": "spherical shoulder: axes 1, 2, 3 meet in a point",
    "shoulder-45": "spherical shoulder: axes 1, 2, 3 meet in a point",
    "shoulder-56p": "spherical shoulder: axes 1, 2, 3 meet in a point",
    "parallel": "axes 2, 3, 4 parallel, axes 5, 6 meet",
    "parallel-rev": "axes 3, 4, 5 parallel, axes 1, 2 meet",
    "planar3": "planar 3R",
    "planar2": "planar 2R",
    "srs7": "with joint",
}


def _rot(axis: int, t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R = np.eye(3)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
    return R


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _random_pose(rng: np.random.Generator, reach: float = 0.5) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = _random_rotation(rng)
    T[:3, 3] = rng.uniform(-reach, reach, 3)
    return T


def dh_rows(family: str, rng: np.random.Generator) -> list[tuple[float, float, float]]:
    """Standard-DH (a, alpha, d) per joint: random, except what the family requires."""
    def a() -> float:
        return float(rng.choice([-1, 1]) * rng.uniform(0.1, 0.5))

    def alpha() -> float:  # a twist well away from 0 and pi
        return float(rng.choice([-1, 1]) * rng.uniform(0.4, math.pi - 0.4))

    def flat() -> float:  # parallel axes, either direction
        return float(rng.choice([0.0, math.pi]))

    def d() -> float:
        return float(rng.uniform(-0.3, 0.3))

    n = {"planar2": 2, "planar3": 3, "srs7": 7}.get(family, 6)
    rows = [[a(), alpha(), d()] for _ in range(n)]
    if family.startswith("wrist"):
        rows[3][0] = rows[4][0] = rows[4][2] = 0.0          # axes 4, 5, 6 meet
        case = int(family[-1])
        if case == 1:
            rows[0][0] = 0.0
        elif case == 2:
            rows[1][0] = 0.0
        elif case == 3:
            rows[1][1] = flat()
        else:
            rows[0][1] = flat()
    elif family.startswith("shoulder"):
        rows[0][0] = rows[1][0] = rows[1][2] = 0.0          # axes 1, 2, 3 meet
        if family == "shoulder-56":
            rows[4][0] = 0.0
        elif family == "shoulder-45":
            rows[3][0] = 0.0
        else:
            rows[4][1] = flat()
    elif family == "parallel":
        rows[1][1], rows[2][1], rows[4][0] = flat(), flat(), 0.0
    elif family == "parallel-rev":
        rows[2][1], rows[3][1], rows[0][0] = flat(), flat(), 0.0
    elif family.startswith("planar"):
        for r in rows[:-1]:
            r[1] = flat()
    elif family == "srs7":  # S-R-S: axes 1, 2, 3 and 5, 6, 7 meet, the elbow in between
        rows[0][0] = rows[1][0] = rows[1][2] = 0.0
        rows[2][0] = rows[3][0] = rows[3][2] = 0.0          # axes 3, 4, 5 meet at the elbow... and
        rows[4][0] = rows[5][0] = rows[5][2] = 0.0          # axes 5, 6, 7 at the wrist
        rows[2][2] = rng.uniform(0.3, 0.5)
        rows[4][2] = rng.uniform(0.3, 0.5)
    return [tuple(r) for r in rows]  # type: ignore[misc]


def dh_frames(rows, base: np.ndarray, theta: np.ndarray) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    """Standard DH frames F_0 = base, F_i = F_{i-1} Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)."""
    frames = [base]
    for (a, al, d), th in zip(rows, theta):
        A = np.eye(4)
        A[:3, :3] = _rot(2, th) @ _rot(0, al)
        A[:3, 3] = [a * math.cos(th), a * math.sin(th), d]
        frames.append(frames[-1] @ A)
    return frames


def _origin(T: np.ndarray) -> str:
    R = T[:3, :3]
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    roll = math.atan2(R[2, 1], R[2, 2])
    yaw = math.atan2(R[1, 0], R[0, 0])
    xyz = " ".join(repr(float(v)) for v in T[:3, 3])
    return f'<origin xyz="{xyz}" rpy="{float(roll)!r} {float(pitch)!r} {float(yaw)!r}"/>'


def random_urdf(rows, rng: np.random.Generator, lower: float = -math.pi, upper: float = math.pi) -> str:  # type: ignore[no-untyped-def]
    """A URDF of the chain with random joint frames (any axis direction in the joint's frame, axis sign,
    zero offset, a point anywhere on the axis), a random mount and a random tool."""
    n = len(rows)
    base = _random_pose(rng)
    theta0 = rng.uniform(-math.pi, math.pi, n)     # the URDF's zero is the DH configuration theta0
    F = dh_frames(rows, base, theta0)
    parts = ['<robot name="random">', '<link name="world"/>']
    previous = np.eye(4)
    parent = "world"
    for i in range(n):
        Q = np.eye(4)
        Q[:3, :3] = _random_rotation(rng)
        slide = np.eye(4)
        slide[2, 3] = rng.uniform(-0.2, 0.2)       # another point of the axis
        J = F[i] @ slide @ Q                        # the joint frame; the axis is F[i]'s z
        sign = float(rng.choice([-1.0, 1.0]))
        axis = sign * (Q[:3, :3].T @ np.array([0.0, 0.0, 1.0]))
        parts += [f'<link name="l{i + 1}"/>',
                  f'<joint name="j{i + 1}" type="revolute"><parent link="{parent}"/><child link="l{i + 1}"/>',
                  _origin(np.linalg.solve(previous, J)),
                  f'<axis xyz="{float(axis[0])!r} {float(axis[1])!r} {float(axis[2])!r}"/>',
                  f'<limit lower="{lower!r}" upper="{upper!r}" effort="1" velocity="1"/></joint>']
        previous, parent = J, f"l{i + 1}"
    tool = F[n] @ _random_pose(rng, 0.2)
    parts += ['<link name="tool"/>', f'<joint name="tool_joint" type="fixed"><parent link="{parent}"/>'
              f'<child link="tool"/>{_origin(np.linalg.solve(previous, tool))}</joint>', "</robot>"]
    return "\n".join(parts)


def random_table(rows, rng: np.random.Generator, convention: str) -> DHTable:  # type: ignore[no-untyped-def]
    theta = rng.uniform(-math.pi, math.pi, len(rows))
    table = DHTable(convention=DHConvention.STANDARD, base=_random_pose(rng), tool=_random_pose(rng, 0.2),
                    rows=tuple(DHRow(type=DHJointType.REVOLUTE, a=a, alpha=al, d=d, theta=float(th),
                                     name=f"j{i + 1}", lower=-math.pi, upper=math.pi)
                               for i, ((a, al, d), th) in enumerate(zip(rows, theta))),
                    name="random", tool_link="tool")
    return convert_convention(table, convention)


class PinFK:
    """T_root_tool by Pinocchio from the URDF text (all joints revolute, q in the URDF's order)."""

    def __init__(self, urdf: str, tip: str, joint_names) -> None:  # type: ignore[no-untyped-def]
        self.model = pin.buildModelFromXML(urdf)
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(tip)
        index = {self.model.names[j]: self.model.joints[j].idx_q for j in range(1, self.model.njoints)}
        self.order = [index[n] for n in joint_names]

    def __call__(self, q: np.ndarray) -> np.ndarray:
        qp = np.zeros(self.model.nq)
        qp[self.order] = q
        pin.framesForwardKinematics(self.model, self.data, qp)
        return self.data.oMf[self.frame].homogeneous.copy()


def pose_errors(A: np.ndarray, B: np.ndarray) -> tuple[float, float]:
    dR = A[:3, :3].T @ B[:3, :3]
    s = np.linalg.norm([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / 2
    return float(np.linalg.norm(A[:3, 3] - B[:3, 3])), float(math.atan2(s, (np.trace(dR) - 1) / 2))


def wrapped_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = np.abs(a - b) % TWO_PI
    return np.minimum(d, TWO_PI - d)


def check_answer(robot: robokin.Robot, fk: PinFK, q: np.ndarray, tip: str, family_text: str,
                 seed: np.ndarray | None = None, position_only: bool = False) -> robokin.ik.IKResult:
    """Solve FK(q) with every solution and check what the module docstring says."""
    T = fk(q)
    target = T[:3, 3] if position_only else T
    res = robokin.ik(robot, target, tip=tip, solver="analytic", all_solutions=True, seed=seed)
    from robokin.ik.backends.analytic import analyse

    fam = analyse(robot.compiled.chain(None, tip), position_only).family
    assert fam is not None and family_text in fam.summary, fam
    assert res.success, res.reason
    assert res.solver == "analytic"
    lo, hi = robot.compiled.lower, robot.compiled.upper
    for sol in res.solutions:
        dp, dr = pose_errors(fk(sol), T)
        assert dp <= 1e-10 and (position_only or dr <= 1e-10), (dp, dr)
        assert np.all(sol >= lo - 1e-10) and np.all(sol <= hi + 1e-10)
    if not position_only:
        nearest = wrapped_distance(res.solutions, q).max(axis=1).min()
        assert nearest <= 1e-6, f"the configuration of the target is not among the {len(res.solutions)} solutions"
    # one configuration per branch (per value of a free joint): solutions sharing a label are 2 pi copies
    free = fam.free
    groups: dict[tuple, np.ndarray] = {}
    for sol, label in zip(res.solutions, res.branches):
        key = (label, round(float(np.mod(sol[free], TWO_PI)), 6) % round(TWO_PI, 6) if free >= 0 else None)
        if key in groups:
            assert wrapped_distance(groups[key], sol).max() <= 1e-6, f"two configurations labelled {label!r}"
        groups[key] = sol
    return res


def _q(rng: np.random.Generator, n: int) -> np.ndarray:
    return rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, n)


SIX = ["wrist-1", "wrist-2", "wrist-3", "wrist-4", "shoulder-56", "shoulder-45", "shoulder-56p", "parallel",
       "parallel-rev"]


@pytest.mark.parametrize("family", SIX + ["planar3"])
@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_geometry_as_urdf_with_arbitrary_frames(family: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    rows = dh_rows(family, rng)
    text = random_urdf(rows, rng)
    robot = robot_from_urdf_string(text)
    names = [f"j{i + 1}" for i in range(len(rows))]
    fk = PinFK(text, "tool", names)
    res = check_answer(robot, fk, _q(rng, len(rows)), "tool", FAMILIES[family], seed=_q(rng, len(rows)))
    assert len(res.solutions) <= (2 if family.startswith("planar") else 8)


@pytest.mark.parametrize("convention", ["standard", "modified"])
@pytest.mark.parametrize("family", SIX)
@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_geometry_as_a_dh_table(family: str, convention: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    table = random_table(dh_rows(family, rng), rng, convention)
    robot = robot_from_dh(table)
    text = urdf_from_robot(robot)
    fk = PinFK(text, "tool", [r.name for r in table.rows])
    check_answer(robot, fk, _q(rng, 6), "tool", FAMILIES[family], seed=_q(rng, 6))


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_srs_arm_with_a_free_joint(seed: int) -> None:
    """Seeded with the target's own value of the free joint, the sweep contains the original configuration."""
    rng = np.random.default_rng(seed)
    rows = dh_rows("srs7", rng)
    text = random_urdf(rows, rng)
    robot = robot_from_urdf_string(text)
    fk = PinFK(text, "tool", [f"j{i + 1}" for i in range(7)])
    q = _q(rng, 7)
    res = check_answer(robot, fk, q, "tool", FAMILIES["srs7"], seed=q)
    assert len(res.solutions) > 8, "a sweep of the free joint gives a family of solutions"


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_planar_arms_pose_and_position(seed: int) -> None:
    rng = np.random.default_rng(seed)
    rows = dh_rows("planar2", rng)
    text = random_urdf(rows, rng)
    robot = robot_from_urdf_string(text)
    fk = PinFK(text, "tool", ["j1", "j2"])
    q = _q(rng, 2)
    res = check_answer(robot, fk, q, "tool", FAMILIES["planar2"], seed=_q(rng, 2))
    assert len(res.solutions) <= 2
    res = check_answer(robot, fk, q, "tool", FAMILIES["planar2"], position_only=True)
    assert np.min(wrapped_distance(res.solutions, q).max(axis=1)) <= 1e-6


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_nearly_ideal_lines_are_solved_to_rounding_by_newton_steps(seed: int) -> None:
    """Axes 4 and 5 miss each other by 2e-8 m (a URDF written with rounded numbers): within the detection
    tolerance, so the closed form of the ideal wrist applies, and the Newton steps on the true lines take
    each solution from ~1e-8 to 1e-10."""
    from robokin.ik.backends.analytic import analyse

    rng = np.random.default_rng(seed)
    rows = dh_rows("wrist-1", rng)
    rows[3] = (2e-8, rows[3][1], rows[3][2])
    text = random_urdf(rows, rng)
    robot = robot_from_urdf_string(text)
    fam = analyse(robot.compiled.chain(None, "tool")).family
    assert fam is not None and not fam.exact
    fk = PinFK(text, "tool", [f"j{i + 1}" for i in range(6)])
    check_answer(robot, fk, _q(rng, 6), "tool", FAMILIES["wrist-1"], seed=_q(rng, 6))
