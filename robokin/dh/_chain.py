"""A serial chain of a Robot between two links, as data for urdf2dh, and its own FK.

The FK here is deliberately independent of :mod:`robokin.kinematics` (a product of URDF origins
and Rodrigues rotations) so that urdf2dh can verify its table against the URDF by itself.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConversionError
from ..model import Joint, Robot

__all__ = ["Chain", "chain_between", "chain_fk"]

_DH_TYPES = ("revolute", "continuous", "prismatic")


@dataclass(frozen=True)
class Chain:
    """The joints from ``base`` to ``tip`` (fixed ones included), in order.

    Attributes:
        joints: every joint on the path, base first.
        movable: the revolute, continuous and prismatic ones among them (the DH rows).
    """

    base: str
    tip: str
    joints: tuple[Joint, ...]

    @property
    def movable(self) -> tuple[Joint, ...]:
        return tuple(j for j in self.joints if j.type in _DH_TYPES)


def chain_between(robot: Robot, base: str, tip: str) -> Chain:
    """The path base -> tip; ConversionError where DH cannot express it.

    Raises:
        UnknownNameError: base or tip is not a link (the message lists the links).
        ConversionError: base is not an ancestor of tip; a planar, floating or unknown joint type,
            a mimic joint, or a zero axis on the path.
    """
    robot.link(base)
    robot.link(tip)
    parent_joint: dict[str, Joint] = {}
    for j in robot.joints:
        if j.child is not None:
            parent_joint.setdefault(j.child, j)
    path: list[Joint] = []
    link = tip
    while link != base:
        j = parent_joint.get(link)
        if j is None or len(path) > len(robot.joints):
            raise ConversionError(f"link {base!r} is not an ancestor of {tip!r}: urdf2dh needs a serial "
                                  f"chain from --base down to --tip")
        path.append(j)
        link = j.parent  # type: ignore[assignment]
    path.reverse()
    for j in path:
        if j.type in ("planar", "floating"):
            raise ConversionError(
                f"joint {j.name!r} is {j.type}: a DH row has one revolute or prismatic variable, so a "
                f"{j.type} joint cannot be expressed; pick a chain without it (e.g. --base {j.child})")
        if j.type not in (*_DH_TYPES, "fixed"):
            raise ConversionError(f"joint {j.name!r} has type {j.type!r}, which DH cannot express")
        if j.mimic is not None and j.type != "fixed":
            raise ConversionError(
                f"joint {j.name!r} mimics joint {j.mimic.joint!r}: a DH table has one independent "
                f"variable per row, so a mimic joint cannot be expressed; choose --tip before it")
        if j.type != "fixed" and np.linalg.norm(j.effective_axis) < 1e-12:
            raise ConversionError(f"joint {j.name!r} has a zero axis")
    if not any(j.type in _DH_TYPES for j in path):
        raise ConversionError(f"no revolute or prismatic joint between {base!r} and {tip!r}")
    return Chain(base, tip, tuple(path))


def _unit(v: tuple[float, float, float]) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    return a / np.linalg.norm(a)


def _motion(joint: Joint, q: np.ndarray) -> np.ndarray:
    """Shape (N, 4, 4): rotation about (revolute, continuous) or translation along the axis."""
    u = _unit(joint.effective_axis)
    M = np.zeros(q.shape + (4, 4))
    M[:, 3, 3] = 1.0
    if joint.type == "prismatic":
        M[:, :3, :3] = np.eye(3)
        M[:, :3, 3] = q[:, None] * u
        return M
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    s, c = np.sin(q)[:, None, None], np.cos(q)[:, None, None]
    M[:, :3, :3] = np.eye(3) + s * K + (1 - c) * (K @ K)
    return M


def chain_fk(chain: Chain, q: np.ndarray) -> np.ndarray:
    """T_base_tip of the chain, q shape (n,) or (N, n) in the order of ``chain.movable``."""
    q = np.asarray(q, dtype=float)
    single = q.ndim == 1
    q = np.atleast_2d(q)
    T = np.broadcast_to(np.eye(4), (q.shape[0], 4, 4)).copy()
    k = 0
    for j in chain.joints:
        if j.origin is not None:
            T = T @ j.origin.matrix
        if j.type in _DH_TYPES:
            T = T @ _motion(j, q[:, k])
            k += 1
    return T[0] if single else T
