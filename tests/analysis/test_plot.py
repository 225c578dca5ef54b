"""``robokin plot`` and the workspace picture: the drawn geometry against Pinocchio and closed forms,
and the pixels of the written pictures."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from matplotlib.image import imread

import robokin
from robokin.analysis.plot_skeleton import plot_skeleton, skeleton
from robokin.analysis.plot_workspace import plot_workspace, projection
from robokin.analysis.workspace import workspace
from robokin.errors import RobokinError, UnknownNameError

from ..cli.conftest import ROBOTS
from ..robots_test_helpers import PinocchioMap, random_configurations, read_joints
from ._robots import two_r


def _urdf_axes(path) -> dict[str, np.ndarray]:
    out = {}
    for el in ET.parse(path).getroot().findall("joint"):
        axis = el.find("axis")
        xyz = [float(v) for v in axis.get("xyz").split()] if axis is not None else [1.0, 0.0, 0.0]
        out[el.get("name")] = np.array(xyz) / np.linalg.norm(xyz)
    return out


@pytest.mark.parametrize("name", ["panda.urdf", "gripper_arm.urdf", "puma560_dh.urdf"])
def test_skeleton_geometry_matches_pinocchio(name):
    path = ROBOTS / name
    robot = robokin.load(path)
    cr = robot.compiled
    q = random_configurations(cr.joint_names, read_joints(path), 1, seed=3)[0]
    sk = skeleton(robot, q)
    pin_poses = PinocchioMap(path, cr.joint_names).poses(q, cr.link_names)
    joints = {j.child: j for j in robot.tree_joints}
    assert len(sk.segments) == len(robot.tree_joints)
    for parent, child, a, b in sk.segments:
        assert joints[child].parent == parent
        assert np.allclose(a, pin_poses[parent][:3, 3], atol=1e-10)
        assert np.allclose(b, pin_poses[child][:3, 3], atol=1e-10)
    axes = _urdf_axes(path)
    moving = [j for j in robot.tree_joints if j.type in ("revolute", "continuous", "prismatic")]
    assert len(sk.axes) == len(moving)
    for (joint, kind, point, direction), j in zip(sk.axes, moving):
        assert joint == j.name and kind == ("P" if j.type == "prismatic" else "R")
        assert np.allclose(point, pin_poses[j.child][:3, 3], atol=1e-10)
        assert np.allclose(direction, pin_poses[j.child][:3, :3] @ axes[j.name], atol=1e-10)


@pytest.mark.parametrize("name", ["mobile_base.urdf", "floating_base.urdf"])
def test_multi_axis_joints_walk_to_their_child_pose(name):
    """A planar or floating joint draws one arrow per elementary motion, each in the frame its
    earlier motions made: walking them with the configuration must end at the child's FK pose."""
    robot = robokin.load(ROBOTS / name)
    cr = robot.compiled
    q = np.random.default_rng(1).uniform(-1.0, 1.0, cr.dof)
    sk = skeleton(robot, q)
    poses = robot.fk(q)
    for link in cr.links[1:]:
        if len(link.motions) < 3:
            continue
        mine = [a for a in sk.axes if a[0] == link.joint.name]
        assert len(mine) == len(link.motions)
        # the last motion is a rotation: its arrow starts where the child frame is
        assert np.allclose(mine[-1][2], poses[link.name][:3, 3], atol=1e-12)
        if robot.joint(link.joint.name).type == "planar":  # the rotation axis is the plane normal
            assert np.allclose(mine[-1][3], poses[link.name][:3, :3] @ np.asarray(cr.motions[link.motions[-1]].axis))
        assert [a[1] for a in mine[:2]] == ["P", "P"]
        assert not np.allclose(mine[0][2], mine[-1][2])  # the translations moved the frame


def test_default_frames():
    urdf = robokin.load(ROBOTS / "gripper_arm.urdf")
    leaves = {"tcp", "finger_left", "finger_right", "camera_optical_frame"}
    assert set(skeleton(urdf).frames) == {"base_link"} | leaves
    dh = robokin.load(ROBOTS / "puma560.dh.yaml")
    assert skeleton(dh).frames == list(dh.compiled.link_names)  # the DH frame picture
    assert skeleton(urdf, frames=["all"]).frames == list(urdf.compiled.link_names)
    with pytest.raises(UnknownNameError, match="valid links"):
        skeleton(urdf, frames=["nope"])


def _segment_pixels(path, fig) -> np.ndarray:
    """(x, y) of the pixels in the segments' grey 0.25 inside the 3-D axes (not the title's text)."""
    img = imread(path)[..., :3]
    scale = img.shape[1] / fig.canvas.get_width_height()[0]
    box = fig.axes[0].get_window_extent()
    rows, cols = np.nonzero(np.all(np.abs(img - 64 / 255) < 0.005, axis=-1))
    x, y = cols / scale, (img.shape[0] - rows) / scale
    keep = (x > box.x0) & (x < box.x1) & (y > box.y0) & (y < box.y1)
    return np.stack([x[keep], y[keep]], -1)


def test_picture_follows_the_configuration(tmp_path):
    """A 2R seen from above: stretched along x at q = (0, 0) its links are a horizontal stroke,
    at q1 = pi/2 a vertical one."""
    robot = two_r(0.5, 0.4)
    spans = []
    for q1 in (0.0, math.pi / 2):
        out = tmp_path / f"q{q1:.2f}.png"
        fig = plot_skeleton(robot, [q1, 0.0], out, view=(-90.0, 90.0), frames=[], labels=False)
        P = _segment_pixels(out, fig)
        assert len(P) > 1000
        lo, hi = np.percentile(P, [5, 95], axis=0)  # robust to a few grey pixels of tick labels
        spans.append(hi - lo)
    (wide_x, thin_y), (thin_x, wide_y) = spans
    assert wide_x > 20 * thin_y and wide_y > 20 * thin_x
    assert wide_x == pytest.approx(wide_y, rel=0.05)  # equal axis scaling: the same 0.9 m long


def test_svg_names_the_frames(tmp_path):
    out = tmp_path / "panda.svg"
    plot_skeleton(robokin.load(ROBOTS / "panda.urdf"), None, out, frames=["panda_link4"])
    text = out.read_text()
    assert text.startswith("<?xml") and "<svg" in text and "panda_link4" in text
    assert "panda_link5" not in text


def test_projection_keeps_empty_lines_empty():
    v = np.full((2, 2, 3), np.nan)
    v[0, 0] = [0.1, 0.5, np.nan]
    assert projection(v, 2, "max")[0, 0] == 0.5 and np.isnan(projection(v, 2, "max")[1, 1])
    assert projection(v, 2, "sum")[0, 0] == pytest.approx(0.6)


def test_workspace_picture_shows_the_ring(tmp_path):
    """The 2R ring (inner radius 0.3, outer 0.9) in the picture: coloured on the ring, blank in
    the hole and outside, pixels located through the axes' own data transform."""
    l1, l2 = 0.6, 0.3
    ws = workspace(two_r(l1, l2), "tool", samples=300_000, voxel=0.02)
    out = tmp_path / "ring.png"
    fig = plot_workspace(ws, out, color="count")
    ax = fig.axes[0]
    img = imread(out)[..., :3]
    h = img.shape[0]

    def pixel(x, y):
        px, py = ax.transData.transform((x, y)) * (img.shape[1] / fig.canvas.get_width_height()[0])
        return img[int(round(h - py)), int(round(px))]

    white = np.ones(3)
    for r, a in [(0.6, 0.3), (0.45, 2.0), (0.8, -1.0)]:
        assert not np.allclose(pixel(r * math.cos(a), r * math.sin(a)), white, atol=0.05)
    for r, a in [(0.15, 0.7), (0.98, 0.3)]:
        assert np.allclose(pixel(r * math.cos(a), r * math.sin(a)), white, atol=0.05)
    with pytest.raises(RobokinError, match="--dexterous"):
        plot_workspace(ws, tmp_path / "share.png", color="share")


def test_three_views_of_a_volume(tmp_path):
    ws = workspace(robokin.load(ROBOTS / "ur5_dh.urdf"), "flange", samples=20_000, voxel=0.1)
    fig = plot_workspace(ws, tmp_path / "ur5.svg")
    titles = [ax.get_title() for ax in fig.axes[:3]]
    assert titles == ["top (along z)", "front (along y)", "side (along x)"]
    assert [ax.get_xlabel() for ax in fig.axes[:3]] == ["x [m]", "x [m]", "y [m]"]
    assert "manipulability" in fig.axes[3].get_ylabel()  # the colour bar: manipulability by default
