"""What the viewer draws, as numbers: geometry in the link frames, meshes read in robokin's worker
or listed as not drawn, equivalent inertia boxes, workspace voxels, findings placed on links."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.checks._geometry import box_inertia, cylinder_inertia
from robokin.errors import RobokinError
from robokin.io import robot_from_urdf_string
from robokin.view.findings import link_tints, place_findings
from robokin.view.geometry import DEFAULT_COLOR, robot_geometry
from robokin.view.inertia import equivalent_box, inertia_boxes
from robokin.view.voxels import load_voxels


def _robot(tmp_path, body: str, name: str = "r.urdf"):  # type: ignore[no-untyped-def]
    path = tmp_path / name
    path.write_text(f'<robot name="r">{body}</robot>')
    return robokin.load(str(path)), path


def _bounds(parts) -> np.ndarray:  # type: ignore[no-untyped-def]
    v = np.concatenate([p.vertices for p in parts])
    return np.stack([v.min(axis=0), v.max(axis=0)])


def test_primitives_are_placed_at_their_origin_in_the_material_colour(tmp_path):  # type: ignore[no-untyped-def]
    robot, _ = _robot(tmp_path, '''<material name="blue"><color rgba="0 0 1 1"/></material>
      <link name="a">
        <visual><origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/><geometry><box size="0.2 0.4 0.6"/></geometry>
          <material name="blue"/></visual>
        <visual><origin xyz="0 0 -1"/><geometry><cylinder radius="0.1" length="0.5"/></geometry></visual>
      </link>''')
    parts = robot_geometry(robot).links["a"].visual
    box, cylinder = parts
    # the box turned 90 deg about z: its 0.4 m side lies along x
    assert np.allclose(_bounds([box]), [[0.8, 1.9, 2.7], [1.2, 2.1, 3.3]], atol=1e-6)
    assert box.color == (0, 0, 255), "the robot-level material's colour"
    assert np.allclose(_bounds([cylinder]), [[-0.1, -0.1, -1.25], [0.1, 0.1, -0.75]], atol=1e-6)
    assert cylinder.color == DEFAULT_COLOR


def test_a_mesh_is_read_in_robokins_worker_scaled_and_placed(tmp_path):  # type: ignore[no-untyped-def]
    import trimesh

    (tmp_path / "meshes").mkdir()
    trimesh.creation.box(extents=(1.0, 2.0, 3.0)).export(tmp_path / "meshes" / "part.stl")
    robot, _ = _robot(tmp_path, '''<link name="a"><visual><origin xyz="0 0 1"/>
        <geometry><mesh filename="meshes/part.stl" scale="0.1 0.1 0.1"/></geometry></visual></link>''')
    geometry = robot_geometry(robot)
    assert geometry.problems == []
    assert np.allclose(_bounds(geometry.links["a"].visual), [[-0.05, -0.1, 0.85], [0.05, 0.1, 1.15]], atol=1e-6)


def test_meshes_that_cannot_be_had_are_listed_and_never_a_crash(tmp_path):  # type: ignore[no-untyped-def]
    (tmp_path / "broken.stl").write_bytes(b"solid x\nthis is not an STL at all\n" * 10)
    robot, _ = _robot(tmp_path, '''
      <link name="missing_with_collision">
        <visual><geometry><mesh filename="package://nowhere/meshes/a.stl"/></geometry></visual>
        <collision><origin xyz="0 0 0.5"/><geometry><sphere radius="0.2"/></geometry></collision>
      </link>
      <link name="missing_alone"><visual><geometry><mesh filename="gone.dae"/></geometry></visual></link>
      <link name="broken"><visual><geometry><mesh filename="broken.stl"/></geometry></visual></link>
      <joint name="j1" type="fixed"><parent link="missing_with_collision"/><child link="missing_alone"/></joint>
      <joint name="j2" type="fixed"><parent link="missing_with_collision"/><child link="broken"/></joint>''')
    geometry = robot_geometry(robot)
    problems = {p.link: p for p in geometry.problems}
    assert set(problems) == {"missing_with_collision", "missing_alone", "broken"}
    assert "nowhere" in problems["missing_with_collision"].reason
    assert problems["missing_with_collision"].drawn_as == "collision geometry"
    stand_in = geometry.links["missing_with_collision"].visual
    assert len(stand_in) == 1 and stand_in[0].stand_in
    assert np.allclose(_bounds(stand_in), [[-0.2, -0.2, 0.3], [0.2, 0.2, 0.7]], atol=0.02)
    assert problems["missing_alone"].drawn_as is None and geometry.links["missing_alone"].visual == []
    assert problems["broken"].drawn_as is None


@pytest.mark.parametrize("size", [(0.1, 0.2, 0.3), (0.5, 0.05, 0.05)])
def test_the_equivalent_box_of_a_box_is_the_box(size):  # type: ignore[no-untyped-def]
    sides, R, valid = equivalent_box(2.0, box_inertia(2.0, size))
    assert valid
    assert np.allclose(np.sort(sides), np.sort(size))
    assert np.isclose(np.linalg.det(R), 1.0)
    # each side lies along the axis its length belongs to
    for side, axis in zip(sides, R.T):
        assert np.isclose(side, size[int(np.argmax(np.abs(axis)))])


def test_the_equivalent_box_of_a_tensor_no_body_has_is_flagged():  # type: ignore[no-untyped-def]
    _, _, valid = equivalent_box(1.0, np.diag([0.01, 0.01, 0.05]))   # 0.01 + 0.01 < 0.05
    assert not valid
    _, _, valid = equivalent_box(1.0, cylinder_inertia(1.0, 0.1, 0.4))
    assert valid


def test_inertia_boxes_sit_at_the_centre_of_mass_in_the_link_frame(tmp_path):  # type: ignore[no-untyped-def]
    I = box_inertia(3.0, (0.1, 0.2, 0.4))
    robot, _ = _robot(tmp_path, f'''<link name="a"><inertial><origin xyz="0.1 0 0.2" rpy="0 0 1.5707963267948966"/>
        <mass value="3"/><inertia ixx="{I[0, 0]}" iyy="{I[1, 1]}" izz="{I[2, 2]}" ixy="0" ixz="0" iyz="0"/>
      </inertial></link>''')
    (box,) = inertia_boxes(robot)
    assert np.allclose(box.T_link_box[:3, 3], [0.1, 0, 0.2])
    # the 0.2 m side runs along the inertial frame's y axis, which the yaw turns onto the link's -x
    extent = np.abs(box.T_link_box[:3, :3]) @ np.asarray(box.size)
    assert np.allclose(extent, [0.2, 0.1, 0.4], atol=1e-9)


def test_workspace_voxels_from_a_written_map(tmp_path):  # type: ignore[no-untyped-def]
    from robokin.analysis.workspace import workspace

    robot = robokin.load("robots/planar3r.urdf")
    tip = robot.compiled.link_names[-1]
    ws = workspace(robot, tip, samples=20_000, manipulability_share=0.0)
    path = tmp_path / "map.npz"
    ws.save(str(path))
    voxels = load_voxels(path, robot)
    assert voxels.total == int(np.count_nonzero(ws.counts)) and not voxels.dexterous
    assert np.all(voxels.centres >= ws.bounds_min - ws.voxel) and np.all(voxels.centres <= ws.bounds_max + ws.voxel)
    # a map with shares is coloured by them: all reached green, none reached red
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    occupied = np.argwhere(arrays["counts"] > 0)
    share = np.full(arrays["counts"].shape, np.nan)
    share[tuple(occupied[0])], share[tuple(occupied[1])] = 1.0, 0.0
    arrays["share"] = share
    np.savez_compressed(tmp_path / "dex.npz", **arrays)
    dex = load_voxels(tmp_path / "dex.npz", robot)
    assert dex.dexterous
    assert tuple(dex.colors[0]) == (40, 180, 60) and tuple(dex.colors[1]) == (215, 40, 40)


def test_a_workspace_map_of_another_robot_is_refused(tmp_path):  # type: ignore[no-untyped-def]
    from robokin.analysis.workspace import workspace

    ur5 = robokin.load("robots/ur5.urdf")
    ws = workspace(ur5, "tool0", samples=2_000, manipulability_share=0.0)
    ws.save(str(tmp_path / "ur5.npz"))
    with pytest.raises(RobokinError, match=r"ur5\.npz: its tip link 'tool0' is not a link of robot 'planar3r'"):
        load_voxels(tmp_path / "ur5.npz", robokin.load("robots/planar3r.urdf"))
    (tmp_path / "junk.npz").write_bytes(b"PK\x03\x04 not a zip")
    with pytest.raises(RobokinError, match="junk.npz: not a workspace map"):
        load_voxels(tmp_path / "junk.npz", ur5)


def test_findings_are_placed_on_their_link_or_the_joints_child(tmp_path):  # type: ignore[no-untyped-def]
    robot, path = _robot(tmp_path, '''
      <link name="base"/>
      <link name="arm"><inertial><mass value="-1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="hand"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><limit lower="1" upper="-1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="fixed"><parent link="arm"/><child link="hand"/></joint>''')
    placed = place_findings(robot, robokin.check(str(path)))
    on = {(p.kind, p.name, p.link) for p in placed if p.diagnostic.severity == "error"}
    assert ("link", "arm", "arm") in on          # the negative mass
    assert ("joint", "j1", "arm") in on          # the inverted limits, on the joint's child
    tints = link_tints(placed)
    assert tints.get("arm") == (220, 30, 30) and "hand" not in tints


def test_urdf_strings_have_no_source_folder_and_still_draw():  # type: ignore[no-untyped-def]
    robot = robot_from_urdf_string('<robot name="s"><link name="a"><visual><geometry><sphere radius="1"/>'
                                   '</geometry></visual></link></robot>')
    assert len(robot_geometry(robot).links["a"].visual) == 1
