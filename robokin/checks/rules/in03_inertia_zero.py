"""IN03 inertia-zero-with-mass."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from ..fixes.inertial import geometry_fix
from ..rule import CheckContext, Finding, Rule
from ._util import INERTIA_ZERO_FLOOR, is_zero_inertia, massive_links, num, q, span_of

__all__ = ["InertiaZeroWithMass"]


class InertiaZeroWithMass(Rule):
    """A link with mass whose inertia tensor is zero (every principal moment at most 1e-12 kg m^2).

    A link with mass whose inertia tensor is all zeros, or numerically so: every principal
    moment is within 1e-12 kg m^2 of zero. The tolerance is an absolute floor, since a tensor's
    own scale cannot tell noise from signal; it lies far below any physical link (a 1 g part of
    0.03 mm radius) and far above the rounding CAD exporters leave (``ixy="2.4e-35"`` with every
    other entry 0 is a point mass, not an ill-conditioned tensor, IN04). Applies to every URDF
    version (urdfdom checks no inertia in any).

    Why: a point mass cannot be rotated by a torque without infinite angular acceleration.
    MuJoCo refuses moving bodies with zero inertia, Gazebo's solvers go unstable, ODE divides by
    zero. Usually the tensor was left as a placeholder: compute it from the geometry.

    Fails:
        <inertial><mass value="2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>

    Passes:
        <inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>

    Fix (unsafe): {inertia from geometry} None when a shape has no volume (a
    mesh that is not found or cannot be read).

    Options: none
    """

    code = "IN03"
    name = "inertia-zero-with-mass"
    severity = "warning"
    target_severity = {"mujoco": "error", "gazebo": "error"}
    fix_kinds = ("unsafe",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link, mass, I in massive_links(ctx.robot):
            if not np.any(I):
                yield Finding(f"link {q(link.name)}: mass {num(mass)} kg but the inertia tensor is all zero",
                              span_of(link.inertial.inertia, link.inertial, link), fix=geometry_fix(ctx, link))
            elif is_zero_inertia(I):
                yield Finding(f"link {q(link.name)}: mass {num(mass)} kg but the inertia tensor is numerically "
                              f"zero (every principal moment within {INERTIA_ZERO_FLOOR:g} kg m^2)",
                              span_of(link.inertial.inertia, link.inertial, link), fix=geometry_fix(ctx, link))
