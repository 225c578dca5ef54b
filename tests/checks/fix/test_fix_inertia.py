"""Inertia from geometry against independent answers: the closed forms (written here, in their
textbook form), trimesh's ``moment_inertia`` for watertight meshes, and MuJoCo's
``inertiafromgeom`` (exact mesh inertia, the same density) on 17 real Panda and UR5 collision meshes
of example-robot-data (copied to ``meshes/``, see its README)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robokin.checks.fixes.inertia import combine, link_solids, nearest_valid_moments, solid_of
from robokin.model import Box, Capsule, Collision, Cylinder, Geometry, Link, Mesh, Pose, Sphere
from tests.references import require_module

MESHES = Path(__file__).parent / "meshes"


def _props(shape, mass=None, density=None, xyz=(0, 0, 0), rpy=(0, 0, 0), mesh_path=None):
    link = Link(name="l", collisions=(Collision(origin=Pose(xyz=xyz, rpy=rpy), geometry=Geometry(shapes=(shape,))),))
    solids, kind = link_solids(link, lambda m: mesh_path)
    assert kind == "collision"
    return combine(solids, mass=mass, density=density)


def test_box_cylinder_sphere_capsule_in_closed_form():
    m = 2.0
    p = _props(Box(size=(0.1, 0.2, 0.3)), mass=m)
    assert np.allclose(p.inertia, np.diag([m * (0.04 + 0.09) / 12, m * (0.01 + 0.09) / 12, m * (0.01 + 0.04) / 12]))
    r, h = 0.05, 0.2
    p = _props(Cylinder(radius=r, length=h), mass=m)
    assert np.allclose(p.inertia, np.diag([m * (3 * r * r + h * h) / 12] * 2 + [m * r * r / 2]))
    p = _props(Sphere(radius=r), mass=m)
    assert np.allclose(p.inertia, np.eye(3) * 2 / 5 * m * r * r)
    # capsule: cylinder mass mc and sphere mass ms split by volume (a textbook form, not the code's)
    vc, vs = math.pi * r * r * h, 4 / 3 * math.pi * r ** 3
    mc, ms = m * vc / (vc + vs), m * vs / (vc + vs)
    axial = mc * r * r / 2 + 2 / 5 * ms * r * r
    side = mc * (h * h / 12 + r * r / 4) + ms * (2 * r * r / 5 + h * h / 4 + 3 * h * r / 8)
    p = _props(Capsule(radius=r, length=h), mass=m)
    assert np.allclose(p.inertia, np.diag([side, side, axial]), rtol=1e-12)


def test_a_massless_link_takes_its_mass_from_the_density():
    p = _props(Box(size=(0.1, 0.2, 0.3)), density=1000.0)
    assert p.mass == pytest.approx(1000 * 0.006)


def test_an_origin_moves_and_turns_the_tensor():
    m = 1.0
    p = _props(Box(size=(0.1, 0.2, 0.3)), mass=m, xyz=(0.1, 0.2, 0.3), rpy=(0, 0, math.pi / 2))
    assert np.allclose(p.com, [0.1, 0.2, 0.3])
    # turned a quarter about z: the x and y moments trade places
    assert np.allclose(p.inertia, np.diag([m * (0.01 + 0.09) / 12, m * (0.04 + 0.09) / 12, m * (0.01 + 0.04) / 12]))


def _trimesh():
    import trimesh

    return trimesh


def test_a_watertight_mesh_equals_trimesh_moment_inertia_with_its_scale(tmp_path):
    trimesh = _trimesh()
    mesh = trimesh.creation.annulus(r_min=0.02, r_max=0.05, height=0.1)
    mesh.apply_translation([0.01, -0.02, 0.03])
    path = tmp_path / "ring.stl"
    mesh.export(path)
    scale = (1.0, 2.0, 0.5)
    p = _props(Mesh(filename=str(path), scale=scale), mass=3.0, mesh_path=str(path))
    scaled = mesh.copy()
    scaled.apply_scale(scale)
    scaled.density = 3.0 / scaled.volume
    assert scaled.is_watertight
    assert np.allclose(p.com, scaled.center_mass, atol=1e-9)
    assert np.allclose(p.inertia, scaled.moment_inertia, rtol=1e-6, atol=1e-12)
    assert "watertight: exact volume integral" in p.how


def test_an_open_mesh_uses_its_convex_hull_and_says_so(tmp_path):
    trimesh = _trimesh()
    mesh = trimesh.creation.box(extents=(0.1, 0.2, 0.3))
    mesh.update_faces(np.arange(len(mesh.faces)) != 0)  # one triangle off: not watertight
    assert not mesh.is_watertight
    path = tmp_path / "open.stl"
    mesh.export(path)
    p = _props(Mesh(filename=str(path)), mass=1.0, mesh_path=str(path))
    assert "not watertight: its convex hull" in p.how
    assert np.allclose(p.inertia, np.diag([(0.04 + 0.09) / 12, (0.01 + 0.09) / 12, (0.01 + 0.04) / 12]), rtol=1e-6)


def test_several_shapes_sum_by_the_parallel_axis_theorem_as_trimesh_does_for_two_bodies():
    trimesh = _trimesh()
    a, b = (0.1, 0.1, 0.1), (0.2, 0.05, 0.05)
    link = Link(name="l", collisions=(
        Collision(origin=Pose(xyz=(0, 0, 0)), geometry=Geometry(shapes=(Box(size=a),))),
        Collision(origin=Pose(xyz=(0.3, 0.1, 0)), geometry=Geometry(shapes=(Box(size=b),)))))
    solids, _ = link_solids(link, lambda m: None)
    p = combine(solids, mass=2.0)
    both = trimesh.util.concatenate([trimesh.creation.box(extents=a),
                                     trimesh.creation.box(extents=b).apply_translation([0.3, 0.1, 0])])
    both.density = 2.0 / both.volume
    assert np.allclose(p.com, both.center_mass)
    assert np.allclose(p.inertia, both.moment_inertia, rtol=1e-9)


def test_visual_geometry_stands_in_when_there_is_no_collision():
    from robokin.model import Visual

    link = Link(name="l", visuals=(Visual(geometry=Geometry(shapes=(Sphere(radius=0.1),))),))
    solids, kind = link_solids(link, lambda m: None)
    assert kind == "visual" and solids[0].volume == pytest.approx(4 / 3 * math.pi * 1e-3)


def test_a_mesh_that_is_not_found_gives_no_solid():
    assert isinstance(solid_of(Mesh(filename="package://nowhere/x.stl"), None), str)


def test_the_nearest_valid_moments_are_the_euclidean_projection():
    # (0.01, 0.02, 0.031): the triangle face a + b - c >= 0 is the only one violated; the projection
    # moves each moment by a third of the violation along (1, 1, -1)
    got = nearest_valid_moments(np.array([0.01, 0.02, 0.031]), 0.0)
    assert np.allclose(got, [0.01 + 0.001 / 3, 0.02 + 0.001 / 3, 0.031 - 0.001 / 3])
    got = nearest_valid_moments(np.array([-0.001, 0.5, 0.5]), 0.0)  # the PSD face
    assert np.allclose(got, [0.0, 0.5, 0.5])


# --- MuJoCo on real meshes -------------------------------------------------------------------------

def test_mesh_inertia_equals_mujoco_inertiafromgeom_exact_on_real_meshes(tmp_path, monkeypatch):
    mujoco = require_module("mujoco", "mujoco", "MuJoCo")
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT to the working folder on a warning
    meshes = sorted(str(p) for p in MESHES.glob("*/*.stl"))
    density = 1000.0
    for path in meshes:
        xml = f"""<mujoco><compiler inertiafromgeom="true"/>
          <asset><mesh name="m" file="{path}" inertia="exact"/></asset>
          <worldbody><body name="b"><freejoint/><geom type="mesh" mesh="m" density="{density}"/></body></worldbody>
        </mujoco>"""
        model = mujoco.MjModel.from_xml_string(xml)
        p = _props(Mesh(filename=path), density=density, mesh_path=path)
        assert p.mass == pytest.approx(model.body_mass[1], rel=1e-6), path
        assert np.allclose(np.linalg.eigvalsh(p.inertia), np.sort(model.body_inertia[1]), rtol=1e-5), path
        assert np.allclose(p.com, model.body_ipos[1], atol=1e-9), path
    assert len(meshes) == 17
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
