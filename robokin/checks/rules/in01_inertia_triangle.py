"""IN01 inertia-triangle-inequality."""

from __future__ import annotations

from collections.abc import Iterator

from .._geometry import drake_tolerance, principal_moments
from ..fixes.inertial import geometry_fix, nearest_fix
from ..rule import CheckContext, Finding, Rule
from ._util import is_zero_inertia, massive_links, moments_text, opt, q, span_of

__all__ = ["InertiaTriangleInequality"]


class InertiaTriangleInequality(Rule):
    """Principal moments of inertia that break the triangle inequality.

    A positive semidefinite inertia whose principal moments break the triangle inequality
    (the largest exceeds the sum of the other two).

    Why: for any real mass distribution the principal moments satisfy ``a + b >= c``; a tensor
    that does not corresponds to no body. Drake refuses it (``CouldBePhysicallyValid``), MuJoCo
    refuses it ("inertia must satisfy A + B >= C"), Gazebo's solvers go unstable. Typical cause:
    a value typed in the wrong attribute, or the tensor of another link. Tolerance as Drake's:
    10 * eps * max(1, trace / 2).

    Fails:
        <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/></inertial>

    Passes:
        <inertial><mass value="1"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.05"/></inertial>

    Fix: when the tensor breaks the rule only by rounding (no principal moment moves by more than
    ``fix_tolerance`` of the largest), the nearest valid tensor, safe: the principal moments
    projected onto the valid set (the smallest change, in the Euclidean norm of the moments), the
    principal axes kept. Otherwise, unsafe, {inertia from geometry} When a shape has
    no volume (a mesh that is not found or cannot be read): the nearest valid tensor, unsafe.

    Options: fix_tolerance (float, 1e-3): the largest relative change of a principal moment that
    the safe fix makes
    """

    code = "IN01"
    name = "inertia-triangle-inequality"
    severity = "error"
    options = {"fix_tolerance": 1e-3}
    fix_kinds = ("safe", "unsafe")

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        for link, _, I in massive_links(ctx.robot):
            if is_zero_inertia(I):
                continue  # numerically zero: IN03's finding
            tol = drake_tolerance(I)
            a, b, c = principal_moments(I)
            if a < -tol:
                continue  # not even semidefinite: IN02's finding
            if a + b < c - tol:
                yield Finding(f"link {q(link.name)}: principal moments {moments_text((a, b, c))} break the "
                              f"triangle inequality ({a:.4g} + {b:.4g} < {c:.4g})",
                              span_of(link.inertial.inertia, link.inertial, link),
                              fix=nearest_fix(link, I, float(opt(self, ctx, "fix_tolerance")))
                              or geometry_fix(ctx, link)
                              or nearest_fix(link, I, float("inf"), safe=False))
