"""IN04 inertia-ill-conditioned."""

from __future__ import annotations

from collections.abc import Iterator

from .._geometry import drake_tolerance, principal_moments
from ..fixes.inertial import conditioned_fix
from ..rule import CheckContext, Finding, Rule
from ._util import is_zero_inertia, massive_links, moments_text, opt, q, span_of

__all__ = ["InertiaIllConditioned"]


class InertiaIllConditioned(Rule):
    """An ill-conditioned inertia tensor (largest / smallest principal moment > max_ratio).

    An inertia tensor whose largest principal moment is more than ``max_ratio`` times its
    smallest (a zero smallest moment included).

    Why: such bodies make the dynamics stiff: simulators (MuJoCo, Gazebo, Drake) need tiny
    time steps or jitter, and inverse dynamics loses precision. Real links are rarely thinner
    than a rod of 1:1000; a tiny moment is usually a unit error (mm^2 vs m^2) or a placeholder.

    Fails:
        <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1e-7"/></inertial>

    Passes:
        <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="0.01"/></inertial>

    Fix (unsafe), only for a smallest principal moment that is numerically zero (within Drake's
    tolerance: 1e-17 next to 0.2, as in pybullet_data's cube_no_rotation; MuJoCo refuses the file):
    that moment raised to the largest / ``max_ratio``, the principal axes kept. Otherwise none: an
    ill-conditioned tensor may be right (a thin rod); changing it is a modelling decision.

    Options: max_ratio (float, 1e6): largest allowed ratio of largest to smallest principal moment
    """

    code = "IN04"
    name = "inertia-ill-conditioned"
    severity = "info"
    options = {"max_ratio": 1e6}
    fix_kinds = ("unsafe",)
    target_severity = {"mujoco": "warning", "gazebo": "warning", "drake": "warning"}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        max_ratio = float(opt(self, ctx, "max_ratio"))
        for link, _, I in massive_links(ctx.robot):
            if is_zero_inertia(I):
                continue  # numerically zero: IN03's finding
            tol = drake_tolerance(I)
            a, b, c = principal_moments(I)
            if a < -tol or c <= 0:
                continue  # not semidefinite (IN02) or all zero (IN03)
            if a <= 0 or c / a > max_ratio:
                ratio = "infinite" if a <= 0 else f"{c / a:.3g}"
                yield Finding(f"link {q(link.name)}: inertia is ill-conditioned: principal moments "
                              f"{moments_text((a, b, c))}, ratio {ratio} > {max_ratio:g}",
                              span_of(link.inertial.inertia, link.inertial, link),
                              fix=conditioned_fix(link, I, max_ratio))
