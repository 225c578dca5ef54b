"""The viewer in this process, without a browser: the IK handle's API, closed-form solutions, mimic
joints, reload on change, the ghost, selection, the pose readout, and the overlays' numbers."""

from __future__ import annotations

import shutil
import time

import numpy as np
import pytest

import robokin
from robokin.errors import RobokinError
from robokin.kinematics.transforms import invert_transform, matrix_from_xyz_rpy
from robokin.view import Viewer, ViewOptions
from robokin.view.scene import HIGHLIGHT

from .page import free_port


@pytest.fixture
def viewer_of():  # type: ignore[no-untyped-def]
    started = []

    def start(path: str, **options) -> Viewer:  # type: ignore[no-untyped-def]
        v = Viewer(path, robokin.load, ViewOptions(**options))
        v.start(port=free_port())
        started.append(v)
        return v

    yield start
    for v in started:
        v.stop()


def _rotation_angle(R: np.ndarray) -> float:
    return float(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))


def test_a_target_set_through_the_handle_api_is_reached_by_fk(viewer_of):  # type: ignore[no-untyped-def]
    v = viewer_of("robots/panda.urdf")
    v.ik.set_tip("panda_link8")
    q_goal = np.array([0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5])
    T = v.robot.fk(q_goal, link="panda_link8")
    v.ik.set_target(T)
    assert v.ik.wait()
    D = invert_transform(v.robot.fk(v.q, link="panda_link8")) @ T
    assert np.linalg.norm(D[:3, 3]) < 1e-6 and _rotation_angle(D[:3, :3]) < 1e-6
    assert tuple(v.ik.marker.color) == (40, 190, 80)
    assert v.ik.last.success and "reached" in v.ik.status.content
    assert np.allclose(v.ik.handle.position, T[:3, 3]), "the handle is not at the target"


def test_an_unreachable_target_turns_the_handle_red_and_keeps_the_closest_configuration(viewer_of):  # type: ignore[no-untyped-def]
    v = viewer_of("robots/panda.urdf")
    v.ik.set_tip("panda_link8")
    v.ik.position_only.value = True
    seed = v.q
    T = matrix_from_xyz_rpy((2.5, 0.0, 0.5), (0.0, 0.0, 0.0))   # the Panda reaches about 1.2 m
    v.ik.set_target(T)
    assert v.ik.wait()
    assert tuple(v.ik.marker.color) == (230, 30, 30)
    assert "unreachable" in v.ik.status.content
    cr = v.robot.compiled
    assert np.all(v.q >= cr.lower - 1e-12) and np.all(v.q <= cr.upper + 1e-12)
    tip = lambda q: v.robot.fk(q, link="panda_link8")[:3, 3]  # noqa: E731
    assert np.linalg.norm(tip(v.q) - T[:3, 3]) < np.linalg.norm(tip(seed) - T[:3, 3]), "it did not move closer"


def test_a_closed_form_arm_offers_every_solution(viewer_of):  # type: ignore[no-untyped-def]
    v = viewer_of("robots/puma560.urdf")
    v.ik.set_tip("flange")
    assert v.ik.closed_form
    T = v.robot.fk([0.3, -0.6, 0.4, 0.5, 0.7, -0.2], link="flange")
    v.ik.set_target(T)
    assert v.ik.wait()
    k = len(v.ik.solutions)
    assert k >= 4 and v.ik.choice.visible and v.ik.choice.max == k
    seen = set()
    for i in range(k):
        v.ik.choose(i)
        assert np.allclose(v.q, v.ik.solutions[i])
        assert np.allclose(v.robot.fk(v.q, link="flange"), T, atol=1e-6)
        seen.add(tuple(np.round(v.q, 6)))
    assert len(seen) == k, "the selector shows the same configuration twice"


def test_mimic_joints_follow_their_leader_and_have_no_slider(viewer_of):  # type: ignore[no-untyped-def]
    v = viewer_of("robots/gripper_arm.urdf")
    assert [s.label for s in v.joints.sliders] == list(v.robot.compiled.joint_names)
    assert "finger_right_joint" not in [s.label for s in v.joints.sliders]
    q = v.q
    q[v.robot.compiled.joint_names.index("finger_left_joint")] = 0.03
    q[v.robot.compiled.joint_names.index("shoulder")] = 0.4
    v.set_configuration(q)
    values = v.joint_values(v.q)
    assert values["finger_right_joint"] == pytest.approx(-0.03)
    assert values["camera_tilt"] == pytest.approx(-0.5 * 0.4 + 0.2)
    assert "finger_right_joint" in v.joints.mimic_text.content and "-0.03" in v.joints.mimic_text.content
    # the mimic joint's link is where the leader's value puts it
    finger = v.pose("finger_right")
    assert np.allclose(finger, v.robot.fk(v.q, link="finger_right"))


def test_sliders_in_degrees_show_degrees_and_keep_radians(viewer_of):  # type: ignore[no-untyped-def]
    v = viewer_of("robots/panda.urdf", deg=True)
    q = v.q
    q[0] = 0.5
    v.set_configuration(q)
    assert v.joints.sliders[0].value == pytest.approx(np.degrees(0.5), abs=1e-9)
    assert v.joints.sliders[0].max == pytest.approx(np.degrees(2.8973))
    assert v.q[0] == 0.5


def test_the_selected_link_is_highlighted_and_its_pose_is_a_pose_argument(viewer_of):  # type: ignore[no-untyped-def]
    import shlex

    v = viewer_of("robots/panda.urdf")
    q = np.array([0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5])
    v.set_configuration(q)
    v.select("panda_link5")
    assert v.scene.color_of("panda_link5") == HIGHLIGHT
    assert v.scene.color_of("panda_link4") != HIGHLIGHT
    words = shlex.split(v.pose_panel.pose.value)
    assert words[:5] == ["robokin", "ik", "robots/panda.urdf", "--tip", "panda_link5"]
    numbers = [float(x) for x in words[words.index("--pose") + 1].split()]
    T = matrix_from_xyz_rpy(numbers[:3], numbers[3:])
    assert np.allclose(T, v.robot.fk(q, link="panda_link5"), atol=1e-5)
    v.select("panda_link4")
    assert v.scene.color_of("panda_link5") != HIGHLIGHT


def test_watch_reloads_a_changed_file_keeping_the_joint_values(viewer_of, tmp_path):  # type: ignore[no-untyped-def]
    path = tmp_path / "planar3r.urdf"
    shutil.copy("robots/planar3r.urdf", path)
    v = viewer_of(str(path), watch=True)
    old_robot = v.robot
    q = np.array([0.3, -0.2, 0.1])
    v.set_configuration(q)
    text = path.read_text()
    assert 'name="joint2"' in text
    time.sleep(0.05)
    path.write_text(text.replace('<robot name="planar3r"', '<robot name="planar3r_edited"'))
    deadline = time.monotonic() + 10
    while v.robot is old_robot and time.monotonic() < deadline:
        time.sleep(0.1)
    assert v.robot.name == "planar3r_edited"
    assert np.allclose(v.q, q), "the joint values were lost in the reload"
    assert "reloaded" in v.scene_panel.notice.content
    path.write_text("<robot name='broken'><link name='a'></robot>")   # not XML
    deadline = time.monotonic() + 10
    while "reload failed" not in v.scene_panel.notice.content and time.monotonic() < deadline:
        time.sleep(0.1)
    assert "reload failed" in v.scene_panel.notice.content and v.robot.name == "planar3r_edited"


def test_the_ghost_of_b_follows_the_same_joint_values_by_name(viewer_of):  # type: ignore[no-untyped-def]
    v = viewer_of("robots/panda.urdf", compare="robots/panda_dh.urdf")
    q = np.array([0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.5])
    v.set_configuration(q)
    b = v.ghost.robot_b
    q_b = v.ghost.configuration(q)
    assert list(b.compiled.joint_names[:7]) == list(v.robot.compiled.joint_names)
    assert np.allclose(q_b[:7], q)
    poses_b = b.fk(q_b)
    for i, name in enumerate(b.compiled.link_names):
        assert np.allclose(v.ghost.scene.frames[i].position, poses_b[name][:3, 3])
    assert "robokin diff" in v.ghost.summary()


def test_a_description_b_that_cannot_be_read_is_an_error_before_serving(tmp_path):  # type: ignore[no-untyped-def]
    with pytest.raises(RobokinError):
        Viewer("robots/panda.urdf", robokin.load, ViewOptions(compare=str(tmp_path / "missing.urdf")))
