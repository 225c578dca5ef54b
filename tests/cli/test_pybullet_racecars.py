"""Issue 17, "Smaller": two real pybullet_data files that urdfdom reads, as robokin must read them."""

from __future__ import annotations

from pathlib import Path

from lxml import etree

from robokin.io import read_urdf, robot_from_urdf_string, urdf_from_robot

RACECAR = Path(__file__).resolve().parents[1] / "corpus" / "pybullet_data" / "racecar"


def test_convert_keeps_the_text_inside_a_collision(run, tmp_path):
    """racecar.urdf has the word ``robot`` inside left_rear_wheel's <collision>; convert dropped it."""
    out = tmp_path / "racecar.urdf"
    r = run("convert", RACECAR / "racecar.urdf", "-o", out)
    assert r.exit_code == 0, r.stderr
    [collision] = etree.parse(str(out)).getroot().xpath("link[@name='left_rear_wheel']/collision")
    assert collision.text.strip() == "robot"
    assert collision.find("origin") is not None and collision.find("geometry/cylinder") is not None


def test_text_round_trips_in_the_model_everywhere_it_is_kept(tmp_path):
    text = ('<robot name="r">note &amp; more<link name="a">in link<visual>v<geometry>g<box size="1 1 1">b</box>'
            '</geometry></visual><collision>c<origin xyz="0 0 0">o</origin><geometry><sphere radius="1"/></geometry>'
            '</collision><inertial>i<mass value="1"/></inertial></link>'
            '<joint name="j" type="fixed">jt<parent link="a"/><child link="b"/></joint><link name="b"/></robot>')
    robot = robot_from_urdf_string(text)
    [a, _] = robot.links
    assert (robot.text, a.text, a.visuals[0].text, a.visuals[0].geometry.text,
            a.visuals[0].geometry.shapes[0].text, a.collisions[0].text, a.collisions[0].origin.text,
            a.inertial.text, robot.joints[0].text) == ("note & more", "in link", "v", "g", "b", "c", "o", "i", "jt")
    again = robot_from_urdf_string(urdf_from_robot(robot))
    assert again == robot


def test_the_racecar_round_trip_is_equal_and_keeps_the_word():
    robot = read_urdf(RACECAR / "racecar.urdf", problems=[])
    again = robot_from_urdf_string(urdf_from_robot(robot), problems=[])
    assert again == robot
    assert [(link.name, c.text) for link in again.links for c in link.collisions if c.text] == [
        ("left_rear_wheel", "robot")]


def test_fk_reads_racecar_differential_with_a_warning_for_the_four_number_scale(run):
    """A mesh scale of four numbers touches no kinematics: one warning line, exit 0 (already so
    in the code as found, since issue 8; kept here with the real file)."""
    path = RACECAR / "racecar_differential.urdf"
    r = run("fk", path, "--format", "json")
    assert r.exit_code == 0, r.stderr
    [warning] = r.stderr.splitlines()
    assert warning.startswith(f"{path}:16:9: warning: <mesh> attribute 'scale': '1 1 1 1' has 4 components")
    assert "chassis" in r.json()["poses"]
