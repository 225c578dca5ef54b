"""IN02 inertia-not-positive-definite."""

from __future__ import annotations

from collections.abc import Iterator

from .._geometry import drake_tolerance, principal_moments
from ..fixes.inertial import geometry_fix, nearest_fix
from ..rule import CheckContext, Finding, Rule
from ._util import is_zero_inertia, massive_links, moments_text, opt, q, span_of

__all__ = ["InertiaNotPositiveDefinite"]


class InertiaNotPositiveDefinite(Rule):
    """A link with mass whose inertia tensor is not positive semidefinite.

    A link with mass whose inertia tensor has a negative principal moment (it is not
    positive semidefinite).

    Why: a negative moment means negative kinetic energy for some rotation; the mass matrix
    loses definiteness and every simulator (Gazebo, MuJoCo, Drake) refuses or blows up, while
    urdfdom's ``check_urdf`` accepts it. Common causes: a negative diagonal, or off-diagonal
    products of inertia copied with the wrong sign convention (URDF wants the tensor's entries,
    i.e. ixy = -integral(x y dm)). Tolerance as Drake's: 10 * eps * max(1, trace / 2).

    Fails:
        <inertial><mass value="1"/><inertia ixx="0.01" ixy="0.05" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>

    Passes:
        <inertial><mass value="1"/><inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>

    Fix: when the tensor breaks the rule only by rounding (no principal moment moves by more than
    ``fix_tolerance`` of the largest), the nearest valid tensor, safe: the principal moments
    projected onto the valid set (the smallest change, in the Euclidean norm of the moments), the
    principal axes kept. Otherwise, unsafe, {inertia from geometry} When a shape has
    no volume (a mesh that is not found or cannot be read): the nearest valid tensor, unsafe.

    Options: fix_tolerance (float, 1e-3): the largest relative change of a principal moment that
    the safe fix makes
    """

    code = "IN02"
    name = "inertia-not-positive-definite"
    severity = "error"
    options = {"fix_tolerance": 1e-3}
    fix_kinds = ("safe", "unsafe")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link, _, I in massive_links(ctx.robot):
            if is_zero_inertia(I):
                continue  # numerically zero: IN03's finding
            moments = principal_moments(I)
            if moments[0] < -drake_tolerance(I):
                yield Finding(f"link {q(link.name)}: inertia is not positive semidefinite: principal moments "
                              f"{moments_text(moments)}", span_of(link.inertial.inertia, link.inertial, link),
                              fix=nearest_fix(link, I, float(opt(self, ctx, "fix_tolerance")))
                              or geometry_fix(ctx, link)
                              or nearest_fix(link, I, float("inf"), safe=False))
