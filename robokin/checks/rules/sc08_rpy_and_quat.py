"""SC08 origin-rpy-and-quat."""

from __future__ import annotations

from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import iter_origins, span_of

__all__ = ["OriginRpyAndQuat"]


class OriginRpyAndQuat(Rule):
    """An ``<origin>`` gives both ``rpy`` and ``quat_xyzw``.

    Why: URDF 1.1 allows one or the other. urdfdom refuses the file ("Both rpy and quat_xyzw
    orientations are defined"); readers that accept it pick one, and which one differs.

    Fails:
        <origin xyz="0 0 0" rpy="0 0 1.57" quat_xyzw="0 0 0 1"/>

    Passes:
        <origin xyz="0 0 0" quat_xyzw="0 0 0.7071068 0.7071068"/>

    Fix: none: which of rpy and quat_xyzw is right is not in the file.

    Options: none
    """

    code = "SC08"
    name = "origin-rpy-and-quat"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for owner, pose in iter_origins(ctx.robot):
            if pose.rpy is not None and pose.quat_xyzw is not None:
                yield Finding(f"{owner}: origin has both rpy and quat_xyzw; keep one", span_of(pose))
