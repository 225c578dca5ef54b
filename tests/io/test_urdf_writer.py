"""The URDF writer: lossless round trips, exact numbers, order, and loading in other consumers."""

from __future__ import annotations

import io
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from lxml import etree

from robokin.io import read_urdf, robot_from_urdf_string, urdf_from_robot, write_urdf
from robokin.io.urdf_writer import format_number
from robokin.model import Joint, Link, Mimic, Robot

from ._model_strategies import robots

DATA = Path(__file__).parent / "data"
ROBOTS = Path(__file__).resolve().parents[2] / "robots"
FILES = sorted(DATA.glob("*.urdf")) + sorted(ROBOTS.glob("*.urdf"))


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_round_trip_of_files_is_equal_and_stable(path):
    robot = read_urdf(path)
    text = urdf_from_robot(robot)
    again = robot_from_urdf_string(text, "out.urdf")
    assert again == robot
    assert urdf_from_robot(again) == text


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_every_element_and_attribute_is_written(path):
    """Independently of the model: the same elements with the same attribute names come out."""
    def census(tree):
        return Counter((el.tag, tuple(sorted(el.attrib))) for el in tree.iter() if isinstance(el.tag, str))

    original = etree.parse(str(path))
    written = etree.fromstring(urdf_from_robot(read_urdf(path)).encode())
    assert census(written) == census(original.getroot())


def test_top_level_document_order_is_kept():
    path = DATA / "oddities.urdf"
    tags = lambda root: [(el.tag, el.get("name")) for el in root if isinstance(el.tag, str)]  # noqa: E731
    original = etree.parse(str(path)).getroot()
    written = etree.fromstring(urdf_from_robot(read_urdf(path)).encode())
    assert tags(written) == tags(original)


def test_elements_not_in_top_order_are_appended():
    from dataclasses import replace

    robot = read_urdf(DATA / "everything.urdf")
    edited = replace(robot, links=robot.links + (Link(name="added"),), joints=robot.joints[:-1])
    root = etree.fromstring(urdf_from_robot(edited).encode())
    children = [el for el in root if isinstance(el.tag, str)]
    assert (children[-1].tag, children[-1].get("name")) == ("link", "added")
    assert "plane" not in [el.get("name") for el in children if el.tag == "joint"]
    assert children[0].get("name") == "red" and children[-2].tag == "something_unknown"
    assert robot_from_urdf_string(urdf_from_robot(edited)) == edited


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(robots)
def test_round_trip_of_generated_models(robot):
    problems: list = []  # generated text may look like xacro's ${...}: recorded, not raised
    assert robot_from_urdf_string(urdf_from_robot(robot), problems=problems) == robot
    assert {p.kind for p in problems} <= {"xacro-markup"}


@pytest.mark.parametrize("value, text", [
    (0.0, "0"), (-0.0, "0"), (10.0, "10"), (-3.0, "-3"), (0.1, "0.1"), (1e-05, "1e-05"),
    (1e20, "1e+20"), (1 / 3, "0.3333333333333333"), (2.5, "2.5"),
])
def test_format_number(value, text):
    assert format_number(value) == text
    assert float(format_number(value)) == value


def test_special_characters_survive():
    name = 'a&b <c> "d" \'e\'\n\tf'
    robot = Robot(name=name, links=(Link(name=name),),
                  joints=(Joint(name="j", type="revolute", mimic=Mimic(joint=name)),))
    again = robot_from_urdf_string(urdf_from_robot(robot))
    assert again.name == name and again.links[0].name == name and again.joints[0].mimic.joint == name


def test_write_urdf_writes_the_document(tmp_path):
    robot = read_urdf(DATA / "everything.urdf")
    out = tmp_path / "out.urdf"
    write_urdf(robot, out, protect=[DATA / "everything.urdf"])
    assert read_urdf(out) == robot


# --- other consumers load what robokin writes, with the same values ----------------------------------

CONSUMER_FILES = [DATA / "everything.urdf"] + sorted(ROBOTS.glob("*.urdf"))


def _origin_matrix(joint):
    return joint.origin.matrix if joint.origin is not None else np.eye(4)


@pytest.mark.parametrize("path", CONSUMER_FILES, ids=lambda p: p.name)
def test_written_urdf_loads_in_urdf_parser_py(path, capsys):
    from urdf_parser_py.urdf import URDF

    robot = read_urdf(path)
    parsed = URDF.from_xml_string(urdf_from_robot(robot).encode())
    assert [j.name for j in parsed.joints] == [j.name for j in robot.joints]
    assert [link.name for link in parsed.links] == [link.name for link in robot.links]
    for ours, theirs in zip(robot.joints, parsed.joints, strict=True):
        assert theirs.type == ours.type and (theirs.parent, theirs.child) == (ours.parent, ours.child)
        if ours.origin is not None and ours.origin.xyz is not None:
            assert tuple(theirs.origin.xyz) == ours.origin.xyz
        if ours.origin is not None and ours.origin.rpy is not None:
            assert tuple(theirs.origin.rpy) == ours.origin.rpy
        if ours.axis is not None:
            assert tuple(theirs.axis) == ours.axis
        if ours.limit is not None:
            default0 = lambda v: 0.0 if v is None else v  # noqa: E731  (urdf_parser_py's default)
            assert (theirs.limit.lower, theirs.limit.upper) == (default0(ours.limit.lower),
                                                                default0(ours.limit.upper))
            assert (theirs.limit.effort, theirs.limit.velocity) == (ours.limit.effort, ours.limit.velocity)
        if ours.mimic is not None:
            assert (theirs.mimic.joint, theirs.mimic.multiplier, theirs.mimic.offset) == (
                ours.mimic.joint, ours.mimic.multiplier, ours.mimic.offset)
        if ours.safety_controller is not None:
            assert theirs.safety_controller.k_velocity == ours.safety_controller.k_velocity
        if ours.calibration is not None:
            assert theirs.calibration.rising == ours.calibration.rising
    for ours, theirs in zip(robot.links, parsed.links, strict=True):
        if ours.inertial is not None and ours.inertial.mass is not None:
            assert theirs.inertial.mass == ours.inertial.mass
            assert theirs.inertial.inertia.ixx == ours.inertial.inertia.ixx
    assert len(parsed.transmissions) == sum(o.tag == "transmission" for o in robot.other)


@pytest.mark.parametrize("path", CONSUMER_FILES, ids=lambda p: p.name)
def test_written_urdf_loads_in_yourdfpy(path):
    import yourdfpy

    robot = read_urdf(path)
    loaded = yourdfpy.URDF.load(io.StringIO(urdf_from_robot(robot)), load_meshes=False,
                                load_collision_meshes=False, build_scene_graph=False)
    theirs = {j.name: j for j in loaded.robot.joints}
    assert set(theirs) == {j.name for j in robot.joints}
    for ours in robot.joints:
        j = theirs[ours.name]
        assert j.type == ours.type and (j.parent, j.child) == (ours.parent, ours.child)
        if ours.origin is None or ours.origin.quat_xyzw is None:  # yourdfpy reads URDF 1.0: no quat_xyzw
            assert np.allclose(j.origin if j.origin is not None else np.eye(4), _origin_matrix(ours), atol=1e-12)
        if ours.limit is not None:
            assert (j.limit.lower, j.limit.upper) == (ours.limit.lower, ours.limit.upper)
        if ours.mimic is not None:
            assert (j.mimic.joint, j.mimic.multiplier, j.mimic.offset) == (
                ours.mimic.joint, ours.mimic.multiplier, ours.mimic.offset)
    masses = {link.name: link.inertial.mass for link in loaded.robot.links if link.inertial is not None}
    assert masses == {link.name: link.inertial.mass for link in robot.links
                      if link.inertial is not None and link.inertial.mass is not None}


def test_namespaced_attributes_and_elements_round_trip():
    text = ('<robot name="r" xmlns:ext="http://example.com/ext" ext:a="1">'
            '<link name="l" ext:b="2"><ext:thing x="y"/></link><ext:top/></robot>')
    robot = robot_from_urdf_string(text)
    assert robot.links[0].extra_attrs == (("{http://example.com/ext}b", "2"),)
    assert [e.tag for e in robot.links[0].extra] == ["ext:thing"] and robot.other[0].tag == "ext:top"
    written = urdf_from_robot(robot)
    assert 'ext:b="2"' in written and written.count("xmlns:ext=") == 1
    assert robot_from_urdf_string(written) == robot
