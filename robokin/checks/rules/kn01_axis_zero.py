"""KN01 joint-axis-zero."""

from __future__ import annotations

import math
from collections.abc import Iterator

from ..rule import CheckContext, Finding, Rule
from ._util import is_finite, num, q, span_of

__all__ = ["JointAxisZero", "MOVING_AXIS_TYPES", "ZERO_LENGTH", "axis_length"]

#: Joint types whose motion is defined by ``<axis>`` (planar: the plane's normal).
MOVING_AXIS_TYPES = ("revolute", "continuous", "prismatic", "planar")
#: An axis shorter than this is zero: too short to give a direction [unitless].
ZERO_LENGTH = 1e-12


def axis_length(axis: tuple[float, float, float]) -> tuple[float, tuple[float, float, float] | None]:
    """(length, unit vector) of a finite axis, by a scaled norm: the components are divided by
    the largest magnitude first, so that neither ``1e200`` (whose square overflows) nor
    ``1e-200`` (whose square underflows) is lost. The length is ``inf`` when it exceeds the
    largest float; the unit vector is None for the zero vector."""
    comps = [float(c) for c in axis]
    scale = max(abs(c) for c in comps)
    if scale == 0.0:
        return 0.0, None
    scaled = [c / scale for c in comps]
    norm = math.hypot(*scaled)  # in [1, sqrt(3)]
    unit = (scaled[0] / norm, scaled[1] / norm, scaled[2] / norm)
    with_scale = scale * norm
    return (with_scale if math.isfinite(with_scale) else math.inf), unit


class JointAxisZero(Rule):
    """A movable joint whose ``<axis xyz>`` is the zero vector.

    Why: the axis is the direction the joint moves along or about; a zero axis has none, so FK
    and the Jacobian are meaningless (the joint does nothing, or a normalizing consumer divides
    by zero). urdfdom accepts it; Drake and Gazebo reject it.

    Fails:
        <joint name="elbow" type="revolute">...<axis xyz="0 0 0"/></joint>

    Passes:
        <joint name="elbow" type="revolute">...<axis xyz="0 0 1"/></joint>

    Fix: none: the axis that was meant is not in the file.

    Options: none
    """

    code = "KN01"
    name = "joint-axis-zero"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for joint in ctx.robot.joints or ():
            axis = joint.axis
            if joint.type not in MOVING_AXIS_TYPES or axis is None or not is_finite(*axis):
                continue
            if axis_length(axis)[0] < ZERO_LENGTH:
                shown = " ".join(num(c) for c in axis)
                yield Finding(f"{joint.type} joint {q(joint.name)}: axis ({shown}) is zero, so the joint "
                              "moves along nothing", span_of(joint.axis_span, joint))
