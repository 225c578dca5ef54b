"""Helpers for tests that run over the robots in ``robots/``: an independent reading of their joints,
random in-limit configurations, and the mapping of robokin's joint variables onto Pinocchio's q.

The joints are read here with the standard library's ElementTree, not with robokin's reader, so
that a test comparing robokin against Pinocchio does not inherit a robokin parsing mistake (a
mimic offset read as 0, a limit read from the wrong attribute) through its own set-up.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "ROBOTS_DIR", "JointInfo", "robot_urdf_paths", "read_joints", "read_link_names",
    "variable_bounds", "random_configurations", "matrix_from_rpy", "quat_xyzw_from_matrix",
    "PinocchioMap",
]

ROBOTS_DIR = Path(__file__).resolve().parents[1] / "robots"

#: Sampling range for variables without position limits: continuous joints, planar and floating
#: coordinates. Wider than one turn on purpose, so that angle wrapping is exercised.
_ANGLE_RANGE = (-4.0, 4.0)      # [rad]
_LENGTH_RANGE = (-2.0, 2.0)     # [m]

_PLANAR = ("x", "y", "theta")
_FLOATING = ("x", "y", "z", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class JointInfo:
    """What the tests need of one ``<joint>``.

    Attributes:
        name, type: as written.
        lower, upper: ``<limit>`` bounds [rad] or [m]; None where absent.
        mimic: (source joint, multiplier, offset) or None.
    """

    name: str
    type: str
    lower: float | None
    upper: float | None
    mimic: tuple[str, float, float] | None


def robot_urdf_paths() -> list[Path]:
    """Every ``robots/*.urdf``, sorted (hand-written and DH-generated alike)."""
    return sorted(ROBOTS_DIR.glob("*.urdf"))


def read_joints(path: str | Path) -> dict[str, JointInfo]:
    """The joints of a URDF file by name, in document order."""
    root = ET.parse(path).getroot()
    out: dict[str, JointInfo] = {}
    for el in root.findall("joint"):
        limit = el.find("limit")
        mimic = el.find("mimic")
        lower = upper = None
        if limit is not None:
            lower = float(limit.get("lower", "0"))
            upper = float(limit.get("upper", "0"))
        m = None
        if mimic is not None:
            m = (mimic.get("joint", ""), float(mimic.get("multiplier", "1")),
                 float(mimic.get("offset", "0")))
        out[el.get("name", "")] = JointInfo(el.get("name", ""), el.get("type", ""), lower, upper, m)
    return out


def read_link_names(path: str | Path) -> list[str]:
    """The ``<link>`` names of a URDF file, in document order."""
    return [el.get("name", "") for el in ET.parse(path).getroot().findall("link")]


def _split_variable(variable: str, joints: dict[str, JointInfo]) -> tuple[JointInfo, str | None]:
    """Variable name -> (its joint, the coordinate suffix of a planar/floating joint or None)."""
    if variable in joints:
        return joints[variable], None
    name, _, suffix = variable.rpartition("/")
    joint = joints[name]
    expected = _PLANAR if joint.type == "planar" else _FLOATING
    assert suffix in expected, f"{variable!r} is not a coordinate of {joint.type} joint {name!r}"
    return joint, suffix


def variable_bounds(variables: list[str] | tuple[str, ...], joints: dict[str, JointInfo]
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Sampling bounds per variable, shapes (dof,), (dof,) [rad] or [m]."""
    lo, hi = [], []
    for v in variables:
        joint, suffix = _split_variable(v, joints)
        if joint.type in ("revolute", "prismatic"):
            assert joint.lower is not None and joint.upper is not None, f"{joint.name} has no limit"
            bounds = (joint.lower, joint.upper)
        elif joint.type == "continuous" or suffix in ("theta", "roll", "pitch", "yaw"):
            bounds = _ANGLE_RANGE
        else:
            bounds = _LENGTH_RANGE
        lo.append(bounds[0])
        hi.append(bounds[1])
    return np.array(lo), np.array(hi)


def random_configurations(variables: list[str] | tuple[str, ...], joints: dict[str, JointInfo],
                          n: int, seed: int) -> np.ndarray:
    """n uniformly random configurations within the limits, shape (n, dof)."""
    lo, hi = variable_bounds(variables, joints)
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, len(variables)))


def matrix_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rz(yaw) @ Ry(pitch) @ Rx(roll), shape (3, 3), written out from the elementary rotations."""
    def rx(a: float) -> np.ndarray:
        return np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])

    def ry(a: float) -> np.ndarray:
        return np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])

    def rz(a: float) -> np.ndarray:
        return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])

    return rz(yaw) @ ry(pitch) @ rx(roll)


def quat_xyzw_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method), shape (4,)."""
    t = np.trace(R)
    if t > 0:
        s = 2.0 * math.sqrt(1.0 + t)
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, s / 4]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = [0.0, 0.0, 0.0, (R[k, j] - R[j, k]) / s]
        q[i] = s / 4
        q[j] = (R[j, i] + R[i, j]) / s
        q[k] = (R[k, i] + R[i, k]) / s
    return np.array(q) / np.linalg.norm(q)


class PinocchioMap:
    """Pinocchio's model of a URDF and the map from robokin's q to Pinocchio's q.

    The model is built without Pinocchio's mimic support (it refuses a mimic joint visited before
    its source, and Pinocchio orders siblings by name): every mimic joint stays an ordinary joint,
    and its value is set here to ``multiplier * value(source) + offset`` from the URDF text.

    Pinocchio's q per joint type: revolute and prismatic 1 value; continuous (cos, sin); planar
    (x, y, cos theta, sin theta); floating (x, y, z, qx, qy, qz, qw) with the rotation
    Rz(yaw) Ry(pitch) Rx(roll).
    """

    def __init__(self, path: str | Path, variables: list[str] | tuple[str, ...]) -> None:
        import pinocchio as pin

        self.pin = pin
        self.model = pin.buildModelFromUrdf(str(path))
        self.data = self.model.createData()
        self.joints = read_joints(path)
        self.variables = tuple(variables)

    def q(self, q_robokin: np.ndarray) -> np.ndarray:
        """Pinocchio's configuration for one robokin configuration of shape (dof,), shape (nq,)."""
        values: dict[str, float] = {}
        coords: dict[str, dict[str, float]] = {}
        for v, x in zip(self.variables, q_robokin, strict=True):
            joint, suffix = _split_variable(v, self.joints)
            if suffix is None:
                values[joint.name] = float(x)
            else:
                coords.setdefault(joint.name, {})[suffix] = float(x)
        def value(name: str, depth: int = 0) -> float:
            """A joint's value; a mimic's from its source's, which may itself be a mimic."""
            if name not in values:
                assert depth < len(self.joints), f"mimic cycle through {name!r}"
                source, multiplier, offset = self.joints[name].mimic  # type: ignore[misc]
                values[name] = multiplier * value(source, depth + 1) + offset
            return values[name]

        for joint in self.joints.values():
            if joint.mimic is not None:
                value(joint.name)
        out = self.pin.neutral(self.model)
        for jid in range(1, self.model.njoints):
            name = self.model.names[jid]
            i = self.model.joints[jid].idx_q
            kind = self.joints[name].type
            if kind in ("revolute", "prismatic"):
                out[i] = values[name]
            elif kind == "continuous":
                out[i:i + 2] = math.cos(values[name]), math.sin(values[name])
            elif kind == "planar":
                c = coords[name]
                out[i:i + 4] = c["x"], c["y"], math.cos(c["theta"]), math.sin(c["theta"])
            elif kind == "floating":
                c = coords[name]
                R = matrix_from_rpy(c["roll"], c["pitch"], c["yaw"])
                out[i:i + 3] = c["x"], c["y"], c["z"]
                out[i + 3:i + 7] = quat_xyzw_from_matrix(R)
            else:  # pragma: no cover - a joint type Pinocchio made a joint of that we do not know
                raise AssertionError(f"unexpected joint {name!r} of type {kind!r}")
        return out

    def poses(self, q_robokin: np.ndarray, links: list[str] | tuple[str, ...]) -> dict[str, np.ndarray]:
        """T_root_link of each link by Pinocchio, each shape (4, 4)."""
        pin = self.pin
        pin.framesForwardKinematics(self.model, self.data, self.q(q_robokin))
        out: dict[str, Any] = {}
        for link in links:
            fid = self.model.getFrameId(link, pin.FrameType.BODY)
            assert fid < len(self.model.frames), f"Pinocchio has no body frame {link!r}"
            out[link] = self.data.oMf[fid].homogeneous.copy()
        return out
