"""IN05 inertia-implausible-for-geometry."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from .._geometry import bounding_solid
from ..fixes.inertial import geometry_fix
from ..rule import CheckContext, Finding, Rule
from ._util import inertial_tensor, local_mesh_path, num, opt, q, span_of

__all__ = ["InertiaImplausibleForGeometry"]

_AXES = ("ixx", "iyy", "izz")


class InertiaImplausibleForGeometry(Rule):
    """A link's inertia is an order of magnitude away from that of its collision geometry.

    Why: the inertia of a link is bounded by its shape: a 1 kg link that fits in a 0.1 m box
    cannot have a moment of 0.5 kg m^2. Large mismatches come from unit mistakes (g mm^2 for
    kg m^2), tensors copied from another link, or placeholder values, and make simulated arms
    sluggish or twitchy (Gazebo, MuJoCo, Drake) and identified dynamics wrong. robokin computes
    the tensor of a solid with the collision shape's bounds (a mesh through trimesh: the box of
    its scaled bounds; several shapes: the box around them) at the link's mass, and compares the
    diagonal in the inertial frame; axes whose expected moment is under 10% of the largest are
    skipped (thin directions say little). Links lighter than ``min_mass`` are skipped: IMUs,
    antennas, camera frames and virtual links of a few grams carry placeholder inertias (1e-6,
    1e-4 kg m^2) that are 10^3 to 10^5 times their shape's and hardly move an arm's dynamics, and
    on real repositories they outnumber the heavy links whose moment is a real mistake (on
    example-robot-data 6.0.0, 169 of 248 findings were on links under 50 g). Meshes are loaded
    in robokin's limited mesh worker and what they give is cached across runs; a mesh that cannot
    be loaded is AS04's finding, and IN05 says nothing about its link.

    Fails:
        <link name="l"><inertial><mass value="1"/>
            <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.5"/></inertial>
          <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision></link>

    Passes:
        <link name="l"><inertial><mass value="1"/>
            <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.0017"/></inertial>
          <collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision></link>

    Fix (unsafe): {inertia from geometry} None when a shape has no volume (a
    mesh that is not found or cannot be read).

    Options: factor (float, 10.0): ratio (either way) from which a moment is implausible;
    meshes (bool, true): size mesh collision shapes by loading them with trimesh;
    min_mass (float, 0.05): links lighter than this [kg] are not judged (0: every link)
    """

    code = "IN05"
    name = "inertia-implausible-for-geometry"
    severity = "warning"
    options = {"factor": 10.0, "meshes": True, "min_mass": 0.05}
    fix_kinds = ("unsafe",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        factor = float(opt(self, ctx, "factor"))
        use_meshes = bool(opt(self, ctx, "meshes"))
        min_mass = float(opt(self, ctx, "min_mass"))
        mesh_path_of = (lambda m: local_mesh_path(ctx, m.filename)) if use_meshes else None
        for link in ctx.robot.links or ():
            got = inertial_tensor(link)
            if got is None or not link.collisions:
                continue
            mass, I = got
            if mass < min_mass:
                continue
            shapes = []
            for c in link.collisions:
                if c.geometry is None or len(c.geometry.shapes or ()) != 1:
                    shapes = []
                    break
                pose = c.origin
                R = pose.rotation if pose is not None else np.eye(3)
                p = pose.translation if pose is not None else np.zeros(3)
                shapes.append((c.geometry.shapes[0], R, p))
            if not shapes:
                continue
            try:
                solid = bounding_solid(shapes, mesh_path_of)
            except (ValueError, TypeError, ZeroDivisionError, FloatingPointError):
                solid = None
            if solid is None:
                continue
            R_link_inertial = link.inertial.origin.rotation if link.inertial.origin is not None else np.eye(3)
            with np.errstate(all="ignore"):  # absurd sizes give inf; they are skipped below
                expected = R_link_inertial.T @ solid.inertia(mass) @ R_link_inertial
            exp_diag, got_diag = np.diag(expected), np.diag(I)
            if not (np.all(np.isfinite(exp_diag)) and exp_diag.max() > 0):
                continue
            worst, worst_ratio = None, 1.0
            for k in range(3):
                if exp_diag[k] < 0.1 * exp_diag.max() or got_diag[k] <= 0:
                    continue
                ratio = got_diag[k] / exp_diag[k]
                off = max(ratio, 1.0 / ratio)
                if off >= factor and off > max(worst_ratio, 1.0 / worst_ratio):
                    worst, worst_ratio = k, ratio
            if worst is None:
                continue
            how = f"{worst_ratio:.3g}x" if worst_ratio >= 1 else f"1/{1 / worst_ratio:.3g}"
            yield Finding(f"link {q(link.name)}: {_AXES[worst]} {got_diag[worst]:.4g} kg m^2 is {how} the "
                          f"{exp_diag[worst]:.4g} kg m^2 of a {solid.description} at {num(mass)} kg",
                          span_of(link.inertial.inertia, link.inertial, link), fix=geometry_fix(ctx, link))
