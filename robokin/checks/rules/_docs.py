"""Text that several rules' documentation shares, written once: a rule's docstring names it as
``{name}`` and :func:`robokin.checks.registry.rule_doc` puts it in."""

from __future__ import annotations

__all__ = ["SHARED"]

SHARED = {
    "inertia from geometry": (
        "inertia from the link's collision geometry (its visual geometry when it has no collision "
        "geometry) at the link's mass: box, cylinder, sphere and capsule in closed form, meshes through "
        "trimesh (the exact volume integral of a watertight mesh, else its convex hull; the message says "
        "which), several shapes summed with the parallel-axis theorem, the ``<inertial><origin>`` moved "
        "to their centre of mass (an existing rotation kept, the full tensor written in that frame). "
        "Unsafe: it assumes a uniform density."),
}
