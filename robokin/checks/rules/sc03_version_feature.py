"""SC03 urdf-version-lacks-feature."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Capsule
from ..rule import CheckContext, Finding, Rule
from ._util import iter_limits, iter_origins, iter_shapes, q, span_of
from ._version import SUPPORTED, urdf_version, version_text

__all__ = ["UrdfVersionLacksFeature"]

#: ``<limit>`` attributes that exist from URDF 1.2
_LIMITS_1_2 = ("acceleration", "deceleration", "jerk")


class UrdfVersionLacksFeature(Rule):
    """A feature the declared URDF version lacks (quat_xyzw, capsule before 1.1; acceleration limits before 1.2).

    The file uses something its declared URDF version (no ``version`` means 1.0) does not have.
    urdfdom 6 ignores it, with a warning, and so do the consumers built on it:

    - ``<origin quat_xyzw>`` before 1.1: the frame silently loses its rotation (an error).
    - ``<capsule>`` before 1.1: the geometry is dropped, and with it the visual or collision
      (an error).
    - ``<limit acceleration deceleration jerk>`` before 1.2: the limits are ignored (a warning;
      Drake-ready files write ``drake:acceleration`` instead).

    Why: the consumer reads a different robot than the one written; declare the version that
    has the feature (``version="1.1"`` or ``"1.2"``), or drop the feature.

    Fails:
        <robot name="r">
          <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
            <origin quat_xyzw="0 0 0.7071068 0.7071068"/></joint>
        </robot>

    Passes:
        <robot name="r" version="1.1">
          <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
            <origin quat_xyzw="0 0 0.7071068 0.7071068"/></joint>
        </robot>

    Fix: none: whether the feature or the version is wrong is not in the file.

    Options: none
    """

    code = "SC03"
    name = "urdf-version-lacks-feature"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        robot = ctx.robot
        if robot is None:
            return
        version = urdf_version(robot)
        if version is None or version not in SUPPORTED:
            return  # an unknown version is SC02's finding
        shown = version_text(robot)
        if version < (1, 1):
            for owner, pose in iter_origins(robot):
                if pose.quat_xyzw is not None:
                    yield Finding(f"{owner}: origin uses quat_xyzw, which URDF {shown} does not have; "
                                  f"declare version=\"1.1\" or use rpy", span_of(pose))
            for link, kind, item, shape in iter_shapes(robot):
                if isinstance(shape, Capsule):
                    yield Finding(f"link {q(link.name)} {kind}: <capsule> needs URDF 1.1, the file is {shown}: "
                                  f"urdfdom drops the geometry; declare version=\"1.1\"", span_of(shape, item))
        if version < (1, 2):
            for joint, limit in iter_limits(robot):
                used = [a for a in _LIMITS_1_2 if getattr(limit, a) is not None]
                if used:
                    yield Finding(f"joint {q(joint.name)}: <limit> {', '.join(used)} need{'s' * (len(used) == 1)} "
                                  f"URDF 1.2, the file is {shown}: urdfdom ignores "
                                  f"{'them' if len(used) > 1 else 'it'}; declare version=\"1.2\"",
                                  span_of(limit, joint), severity="warning")
