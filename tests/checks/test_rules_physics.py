"""The physics rules against independent numbers: trimesh's inertia of primitives, Drake's
tolerance at the boundary, frames of the inertial and collision origins, --target severities."""

from __future__ import annotations

import textwrap

import numpy as np
import pytest
import trimesh

from robokin.checks._geometry import box_inertia, cylinder_inertia, sphere_inertia
from robokin.checks.engine import check_paths


def _check(tmp_path, body: str, select=None, name="r.urdf", **kw):
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0"?>\n<robot name="r">\n{textwrap.dedent(body)}\n</robot>\n')
    report = check_paths([str(path)], select=select, **kw)
    return report.diagnostics


def _link(name="base", mass=1.0, I=(0.0017, 0, 0, 0.0017, 0, 0.0017), extra="", rpy=None):
    origin = f'<origin xyz="0 0 0" rpy="{rpy}"/>' if rpy else ""
    ixx, ixy, ixz, iyy, iyz, izz = I
    return (f'<link name="{name}"><inertial>{origin}<mass value="{mass}"/>'
            f'<inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" iyy="{iyy}" iyz="{iyz}" izz="{izz}"/></inertial>{extra}</link>')


def test_primitive_inertia_matches_trimesh() -> None:
    box = trimesh.creation.box(extents=(0.1, 0.2, 0.3))
    box.density = 2.0 / box.volume
    np.testing.assert_allclose(box_inertia(2.0, (0.1, 0.2, 0.3)), box.moment_inertia, rtol=1e-9, atol=1e-12)
    cyl = trimesh.creation.cylinder(radius=0.05, height=0.4, sections=256)
    cyl.density = 3.0 / cyl.volume
    np.testing.assert_allclose(cylinder_inertia(3.0, 0.05, 0.4), cyl.moment_inertia, rtol=2e-3, atol=1e-9)
    sph = trimesh.creation.icosphere(subdivisions=5, radius=0.2)
    sph.density = 1.5 / sph.volume
    np.testing.assert_allclose(sphere_inertia(1.5, 0.2), sph.moment_inertia, rtol=2e-3, atol=1e-9)


def test_triangle_inequality_uses_drakes_tolerance(tmp_path) -> None:
    # a thin plate is exactly on the boundary (a + b == c): valid
    assert _check(tmp_path, _link(I=(1, 0, 0, 1, 0, 2)), select=["IN01"]) == []
    found = _check(tmp_path, _link(I=(1, 0, 0, 1, 0, 2.000001)), select=["IN01"])
    assert [d.code for d in found] == ["IN01"] and "1 + 1 < 2" in found[0].message


def test_negative_moment_within_tolerance_is_not_reported(tmp_path) -> None:
    assert _check(tmp_path, _link(I=(1, 0, 0, 1, 0, -1e-17)), select=["IN02"]) == []
    found = _check(tmp_path, _link(I=(1, 0, 0, 1, 0, -1e-3)), select=["IN02"])
    assert len(found) == 1 and found[0].element == "link[@name='base']/inertial/inertia"


def test_inertia_checks_skip_massless_and_point_masses(tmp_path) -> None:
    body = _link(mass=0, I=(1, 5, 0, 1, 0, 1))
    assert _check(tmp_path, body, select=["IN01", "IN02", "IN04"]) == []
    assert [d.code for d in _check(tmp_path, _link(mass=2, I=(0, 0, 0, 0, 0, 0)), select=["IN"])] == ["IN03"]


def test_implausible_inertia_names_axis_ratio_and_solid(tmp_path) -> None:
    col = '<collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision>'
    found = _check(tmp_path, _link(I=(0.5, 0, 0, 0.5, 0, 0.5), extra=col), select=["IN05"])
    assert len(found) == 1
    assert found[0].message == ("link 'base': izz 0.5 kg m^2 is 300x the 0.001667 kg m^2 of a solid box "
                                "0.1x0.1x0.3 m at 1 kg")
    # 3x off is within an order of magnitude
    assert _check(tmp_path, _link(I=(0.025, 0, 0, 0.025, 0, 0.005), extra=col), select=["IN05"]) == []
    # far too small is reported as a fraction
    low = _check(tmp_path, _link(I=(1e-5, 0, 0, 1e-5, 0, 1e-5), extra=col), select=["IN05"])
    assert len(low) == 1 and " is 1/" in low[0].message


def test_implausible_inertia_respects_the_inertial_and_collision_frames(tmp_path) -> None:
    m = 1.0
    ixx, iyy, izz = (m / 12 * (0.1**2 + 0.3**2), m / 12 * (0.1**2 + 0.3**2), m / 12 * (0.1**2 + 0.1**2))
    # the collision box is long along z; rotated 90 deg about x in the link, it is long along y
    col = '<collision><origin rpy="1.5707963 0 0"/><geometry><box size="0.1 0.1 0.3"/></geometry></collision>'
    assert _check(tmp_path, _link(I=(ixx, 0, 0, izz, 0, iyy), extra=col), select=["IN05"]) == []
    # the tensor of the unrotated box, compared with the rotated collision: the thin axis is 5x off
    # (not an order of magnitude) -- but a 40x squashed one is reported
    found = _check(tmp_path, _link(I=(ixx, 0, 0, izz / 40, 0, iyy), extra=col), select=["IN05"])
    assert len(found) == 1 and found[0].message.startswith("link 'base': iyy")
    # the same tensor stated in an inertial frame rotated like the collision is fine again
    assert _check(tmp_path, _link(I=(ixx, 0, 0, iyy, 0, izz), extra=col, rpy="1.5707963 0 0"),
                  select=["IN05"]) == []


def test_implausible_inertia_sizes_meshes_through_trimesh(tmp_path) -> None:
    (tmp_path / "meshes").mkdir()
    trimesh.creation.box(extents=(100.0, 100.0, 300.0)).export(tmp_path / "meshes" / "link.stl")  # in mm
    col = '<collision><geometry><mesh filename="meshes/link.stl" scale="0.001 0.001 0.001"/></geometry></collision>'
    assert _check(tmp_path, _link(I=(0.008, 0, 0, 0.008, 0, 0.0017), extra=col), select=["IN05"]) == []
    found = _check(tmp_path, _link(I=(0.5, 0, 0, 0.5, 0, 0.5), extra=col), select=["IN05"])
    assert len(found) == 1 and "bounding mesh link.stl" in found[0].message
    # with the option off, meshes are not loaded and there is no opinion
    (tmp_path / "robokin.toml").write_text("[check.options.IN05]\nmeshes = false\n")
    assert _check(tmp_path, _link(I=(0.5, 0, 0, 0.5, 0, 0.5), extra=col), select=["IN05"]) == []


ARM = """
<link name="base"/>
<link name="arm"/>
<joint name="elbow" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
"""


@pytest.mark.parametrize("target,severity", [(None, "warning"), ("mujoco", "error"), ("gazebo", "error"),
                                             ("drake", "error"), ("pinocchio", "warning")])
def test_massless_moving_link_severity_follows_the_target(tmp_path, target, severity) -> None:
    found = _check(tmp_path, ARM, select=["MS02"], target=target)
    assert [(d.code, d.severity) for d in found] == [("MS02", severity)]
    assert "'arm'" in found[0].message and "'elbow'" in found[0].message


def test_massless_frames_on_fixed_joints_are_not_reported(tmp_path) -> None:
    body = ARM.replace('<link name="arm"/>', _link("arm")) + """
<link name="tool0"/>
<joint name="flange" type="fixed"><parent link="arm"/><child link="tool0"/></joint>"""
    assert _check(tmp_path, body, select=["MS02"]) == []


def test_mass_lumped_from_fixed_children_counts(tmp_path) -> None:
    body = ARM + _link("motor") + """
<joint name="housing" type="fixed"><parent link="arm"/><child link="motor"/></joint>"""
    assert _check(tmp_path, body, select=["MS02"]) == []



@pytest.mark.parametrize("target,severity", [(None, "warning"), ("pinocchio", "error"), ("drake", "error"),
                                             ("gazebo", "warning")])
def test_locked_limit_range_severity_follows_the_target(tmp_path, target, severity) -> None:
    body = ARM.replace('<limit lower="-1" upper="1" effort="1" velocity="1"/>', '<limit effort="1" velocity="1"/>')
    found = _check(tmp_path, body, select=["JL01"], target=target)
    assert [(d.code, d.severity) for d in found] == [("JL01", severity)]


@pytest.mark.parametrize("target,severity", [(None, "info"), ("gazebo", "warning"), ("mujoco", "warning"),
                                             ("pinocchio", "info")])
def test_visual_without_collision_severity_follows_the_target(tmp_path, target, severity) -> None:
    body = ARM.replace('<link name="arm"/>', '<link name="arm"><visual><geometry><sphere radius="0.1"/></geometry>'
                       '</visual></link>')
    found = _check(tmp_path, body, select=["GE03"], target=target)
    assert [(d.code, d.severity) for d in found] == [("GE03", severity)]
