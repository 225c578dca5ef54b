"""``robokin view`` in a real headless Chromium: the robot is drawn, a slider moved in the page moves
the link it drives and changes the server's configuration, a target typed for the IK handle gives a
configuration whose FK reaches it, and ``--check`` colours the link of a known finding.

The server's configuration is read from the page's "As a command" box, which the server writes
(``robokin fk FILE q...``) after every change; the pictures are screenshots of the scene.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import robokin

from .page import Page, centroid, changed, command_values, reddish, serve, yellow

PANDA = "robots/panda.urdf"
UR5 = "tests/corpus/example-robot-data/ur_description/urdf/ur5_robot.urdf"   # Universal Robots' own, via example-robot-data


@pytest.fixture(scope="module")
def panda(browser):  # type: ignore[no-untyped-def]
    with serve(PANDA) as served:
        page = Page(browser, served.url)
        yield page
        page.close()


def _reset(page: Page, path: str = PANDA) -> list[float]:
    """Back to the zero configuration moved into the limits, once the server reports it."""
    cr = robokin.load(path).compiled
    zero = np.clip(0.0, cr.lower, cr.upper)
    page.button("zero")
    return command_values(page.wait_text("As a command", lambda v: np.allclose(command_values(v), zero)))


def _near(mask: np.ndarray, point: np.ndarray, radius: int = 12) -> bool:
    x, y = int(point[0]), int(point[1])
    return bool(mask[max(y - radius, 0):y + radius, max(x - radius, 0):x + radius].any())


def test_the_robot_is_drawn(panda):  # type: ignore[no-untyped-def]
    _reset(panda)
    drawn = panda.settle()
    panda.checkbox("Visual meshes")
    empty = panda.settle()
    panda.checkbox("Visual meshes")
    again = panda.settle()
    robot_pixels = changed(drawn, empty)
    assert robot_pixels.mean() > 0.01, "the robot covers almost nothing of the scene"
    assert changed(drawn, again).mean() < 0.001, "showing the meshes again gives another picture"
    ys, xs = np.nonzero(robot_pixels)
    height, width = drawn.shape[:2]
    # the camera frames the robot: it is in the middle of the scene, not cut off at an edge
    assert 0.2 * width < xs.mean() < 0.8 * width and 0.15 * height < ys.mean() < 0.85 * height
    assert ys.min() > 2 and ys.max() < height - 3


def test_a_slider_moved_in_the_page_changes_the_servers_configuration(panda):  # type: ignore[no-untyped-def]
    before = _reset(panda)
    panda.click_slider("panda_joint4", 0.1)
    after = command_values(panda.wait_text("As a command", lambda v: command_values(v) != before))
    lower, upper = -3.0718, -0.0698
    assert after[3] == pytest.approx(lower + 0.1 * (upper - lower), abs=0.1)
    assert after[:3] + after[4:] == before[:3] + before[4:], "another joint moved"


def test_the_picture_changes_where_the_moved_link_is(panda):  # type: ignore[no-untyped-def]
    before = _reset(panda)
    panda.button_containing("panda_link0")
    base = centroid(yellow(panda.settle()))
    panda.button_containing("panda_link6")
    first = panda.settle()
    start = centroid(yellow(first))
    panda.click_slider("panda_joint4", 0.1)
    panda.wait_text("As a command", lambda v: command_values(v) != before)
    second = panda.settle()
    end = centroid(yellow(second))
    assert np.linalg.norm(end - start) > 40, "the selected link did not move on the screen"
    moved = changed(first, second)
    assert _near(moved, start) and _near(moved, end), "the picture did not change where the link was and is"
    assert not _near(moved, base, radius=8), "the root link, which joint 4 does not move, was redrawn elsewhere"


def test_a_target_set_for_the_handle_gives_a_configuration_whose_fk_reaches_it(panda):  # type: ignore[no-untyped-def]
    before = _reset(panda)
    panda.pick("Tip", "panda_link8")
    target = "0.45 0.1 0.4 3.14159 0 0.3"
    panda.type_text("Target", target)
    q = command_values(panda.wait_text("As a command", lambda v: command_values(v) != before))
    robot = robokin.load(PANDA)
    T = robot.fk(q, link="panda_link8")
    x, y, z, roll, pitch, yaw = (float(v) for v in target.split())
    from robokin.kinematics.transforms import matrix_from_xyz_rpy

    want = matrix_from_xyz_rpy((x, y, z), (roll, pitch, yaw))
    assert np.allclose(T[:3, 3], want[:3, 3], atol=1e-5)   # the command shows 9 digits
    assert np.allclose(T[:3, :3], want[:3, :3], atol=1e-5)
    panda.page.get_by_text(re.compile(r"^reached: solver `?\w+`?, [\d.]+ ms")).wait_for(timeout=10_000)


def test_a_published_arm_without_its_meshes(browser):  # type: ignore[no-untyped-def]
    """UR5 as example-robot-data ships it, meshes not vendored: the meshes are listed as not drawn,
    the skeleton shows the arm, and the elbow slider moves the wrist."""
    with serve(UR5) as served:
        page = Page(browser, served.url)
        try:
            assert page.page.get_by_text("Meshes not drawn (").count() == 1
            drawn = page.settle()
            page.checkbox("Skeleton")
            empty = page.settle()
            page.checkbox("Skeleton")
            assert changed(drawn, empty).mean() > 0.001, "nothing of the arm is drawn"
            page.button_containing("wrist_3_link")
            first = page.settle()
            start = centroid(yellow(first))
            before = command_values(page.text("As a command"))
            page.click_slider("elbow_joint", 0.85)
            after = command_values(page.wait_text("As a command", lambda v: command_values(v) != before))
            assert after[2] != before[2] and after[:2] == before[:2]
            end = centroid(yellow(page.settle()))
            assert np.linalg.norm(end - start) > 30
        finally:
            page.close()


BAD_LINK = """<robot name="two">
  <link name="good">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
  </link>
  <joint name="j" type="revolute">
    <parent link="good"/><child link="bad"/><origin xyz="0 0 0.6"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="bad">
    <inertial><mass value="1"/><inertia ixx="-0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
  </link>
</robot>
"""


def test_check_colours_the_link_of_a_known_finding(browser, tmp_path):  # type: ignore[no-untyped-def]
    """link 'bad' has a negative principal moment (IN02, an error): with --check it is drawn red,
    and clicking the finding selects it; link 'good' is not red."""
    path = tmp_path / "two.urdf"
    path.write_text(BAD_LINK)
    findings = robokin.check(str(path))
    assert any(d.code == "IN02" and "bad" in d.element for d in findings)
    with serve(str(path), "--check") as served:
        page = Page(browser, served.url)
        try:
            coloured = page.settle()
            red = reddish(coloured)
            assert red.mean() > 0.002, "no link is drawn red"
            page.button_containing("IN02 link bad")
            bad = yellow(page.settle())
            assert (red & bad).sum() > 0.5 * bad.sum(), "the red link is not the one the finding names"
            page.button("good")
            good = yellow(page.settle())
            assert not (red & good).any(), "the link without findings is red too"
            page.checkbox("Colour the links")
            assert reddish(page.settle()).sum() < 0.05 * red.sum(), "the colours stay when turned off"
        finally:
            page.close()
