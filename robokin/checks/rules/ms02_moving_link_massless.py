"""MS02 moving-link-massless."""

from __future__ import annotations

from collections.abc import Iterator

from ..fixes.inertial import geometry_fix
from ..rule import CheckContext, Finding, Rule
from ._util import q, span_of, topology

__all__ = ["MovingLinkMassless"]


class MovingLinkMassless(Rule):
    """A moving link without mass (no <inertial>, or mass 0 with the links fixed to it).

    A link moved by a joint that has no mass: no ``<inertial>``, or mass 0, counting the
    links fixed to it (which simulators merge into it).

    Why: a simulator must accelerate every moving body. Gazebo drops a massless link *and every
    link below it* (with a console warning nobody reads); MuJoCo refuses the model ("mass and
    inertia of moving bodies must be larger than mjMINVAL"); Drake and Pinocchio give singular
    mass matrices (Drake refuses to simulate a massless body at the end of a chain). An error
    under ``--target mujoco``, ``gazebo`` or ``drake``. Zero-mass links on fixed joints (tool
    frames, sensor mounts) are ordinary frames and not reported.

    Fails:
        <link name="forearm"/>
        <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/>...</joint>

    Passes:
        <link name="forearm"><inertial><mass value="0.8"/>
          <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial></link>
        <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/>...</joint>

    Fix (unsafe), only with ``--density`` (kg/m^3; there is no default, since the file says nothing
    of what the link is made of): mass = density x the volume of its geometry, and the box,
    cylinder, sphere and capsule in closed form, meshes through trimesh (the exact volume integral
    of a watertight mesh, else its convex hull; the message says which), several shapes summed with
    the parallel-axis theorem, the ``<inertial><origin>`` moved to their centre of mass (an existing
    rotation kept, the full tensor written in that frame). Unsafe: it assumes a uniform density.
    None when a shape has no volume (a mesh that is not found or cannot be read).

    Options: none
    """

    code = "MS02"
    name = "moving-link-massless"
    severity = "warning"
    target_severity = {"mujoco": "error", "gazebo": "error", "drake": "error"}
    fix_kinds = ("unsafe",)

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        topo = topology(ctx.robot)
        for name, links in topo.links_by_name.items():
            movers = [j for j in topo.parent_joints.get(name, ()) if j.is_movable]
            if not movers or topo.lumped_mass.get(name, 0.0) > 0:
                continue
            link, joint = links[0], movers[0]
            if link.inertial is not None and link.inertial.mass is not None and link.inertial.mass < 0:
                continue  # a negative mass is MS01's finding
            if link.inertial is None:
                what = "has no <inertial>"
            elif link.inertial.mass is None:
                what = "has no mass"
            else:
                what = "has mass 0 kg"
            fixed_note = " (nor do the links fixed to it)" if any(
                j.type == "fixed" for j in topo.child_joints.get(name, ())) else ""
            yield Finding(f"link {q(name)} moves ({joint.type} joint {q(joint.name)}) but {what}{fixed_note}; "
                          "Gazebo drops it and every link below, MuJoCo refuses it",
                          span_of(link.inertial.mass_span if link.inertial is not None else None,
                                  link.inertial, link),
                          fix=geometry_fix(ctx, link, density=ctx.density) if ctx.density is not None else None)
