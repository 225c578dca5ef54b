"""Reading, finding and writing SRDF files; groups and states against a robot."""

from __future__ import annotations

import pytest

import robokin
from robokin.errors import ModelError, ParseError, UnknownNameError
from robokin.io.srdf import find_srdf, parse_srdf, read_srdf, srdf_text
from robokin.io.srdf_groups import group_chain, group_joints, state_configuration, state_values

from .conftest import PANDA_SRDF, PANDA_URDF

TALOS_LIKE = """<?xml version="1.0"?>
<robot name="r">
  <virtual_joint name="world" type="floating" parent_frame="odom" child_link="base"/>
  <group name="arm"><chain base_link="base" tip_link="l2"/></group>
  <group name="both"><group name="arm"/><joint name="j3"/></group>
  <group name="loop"><group name="loop"/></group>
  <group_state name="up" group="arm"><joint name="j1" value="0.5"/><joint name="j2" value="-1"/>
    <joint name="root_joint" value="0 0 1 0 0 0 1"/></group_state>
  <end_effector name="tool" parent_link="l2" group="arm" parent_group="both"/>
  <disable_collisions link1="base" link2="l1" reason="Adjacent"/>
  <!-- a comment that stays -->
  <disable_collisions link1="l2" link2="base" reason="Never"/>
  <passive_joint name="j3"/>
</robot>
"""
ROBOT = """<robot name="r">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="base"/><child link="l3"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>"""


@pytest.fixture()
def robot():
    return robokin.io.robot_from_urdf_string(ROBOT)


def test_reads_groups_states_effectors_and_matrix():
    s = parse_srdf(TALOS_LIKE, "r.srdf")
    assert [g.name for g in s.groups] == ["arm", "both", "loop"]
    assert s.group("arm").chains == (("base", "l2"),)
    assert s.group("both").subgroups == ("arm",) and s.group("both").joints == ("j3",)
    assert s.state("up").values[0] == ("j1", (0.5,))
    assert s.end_effectors[0].parent_group == "both"
    assert set(s.disabled_pairs()) == {("base", "l1"), ("base", "l2")}
    assert s.disabled_pairs()[("base", "l2")].line == 12


def test_group_chain_and_joints(robot):
    s = parse_srdf(TALOS_LIKE)
    assert group_chain(s, robot, "arm") == ("base", "l2")
    assert group_joints(s, robot, "both") == ("j1", "j2", "j3")
    with pytest.raises(ModelError, match="not one serial chain"):
        group_chain(s, robot, "both")
    with pytest.raises(ModelError, match="contains itself"):
        group_joints(s, robot, "loop")
    with pytest.raises(UnknownNameError, match="valid SRDF groups: arm, both, loop"):
        group_chain(s, robot, "legs")


def test_panda_arm_group_is_the_chain_of_its_joints():
    s = read_srdf(PANDA_SRDF)
    assert group_chain(s, robokin.load(PANDA_URDF), "arm") == ("panda_link0", "panda_link7")


def test_state_values_skip_joints_the_robot_lacks(robot):
    values, lacking = state_values(parse_srdf(TALOS_LIKE), robot, "up")
    assert values == {"j1": 0.5, "j2": -1.0} and lacking == ["root_joint"]
    q = state_configuration(robot, parse_srdf(TALOS_LIKE), "up")
    assert q.tolist() == [0.5, -1.0, 0.0]


def test_update_replaces_only_the_matrix():
    s = parse_srdf(TALOS_LIKE, "r.srdf")
    text = srdf_text("r", [("a", "b", "Never")], update=s)
    again = parse_srdf(text)
    assert [d.link1 + d.link2 + d.reason for d in again.disabled] == ["abNever"]
    assert again.groups == tuple(g.__class__(**{**g.__dict__, "line": h.line}) for g, h in zip(s.groups, again.groups))
    assert again.group_states[0].values == s.group_states[0].values
    assert again.end_effectors[0].name == "tool"
    assert "<!-- a comment that stays -->" in text and "<passive_joint" in text and "<virtual_joint" in text


def test_new_file_escapes_names():
    text = srdf_text('r"x', [("a<", "b&", "Never")])
    s = parse_srdf(text)
    assert s.robot == 'r"x' and (s.disabled[0].link1, s.disabled[0].link2) == ("a<", "b&")


@pytest.mark.parametrize("text, message", [
    ("<robot><disable_collisions link1='a' reason='Never'/></robot>", "no 'link2' attribute"),
    ("<robot><group_state name='s' group='g'><joint name='j' value='x'/></group_state></robot>",
     "not a list of finite numbers"),
    ("<robot><group_state name='s' group='g'><joint name='j' value='nan'/></group_state></robot>",
     "not a list of finite numbers"),
    ("<srdf/>", "not <robot>"),
    ("<robot><group name='g'>", "malformed XML"),
    ('<!DOCTYPE r [<!ENTITY e "x">]><robot name="&e;"/>', "entit"),
])
def test_malformed_srdf_is_one_error_with_the_line(tmp_path, text, message):
    path = tmp_path / "bad.srdf"
    path.write_text(text)
    with pytest.raises(ParseError, match=message) as info:
        read_srdf(path)
    assert str(info.value).startswith(str(path))


def test_a_fifo_is_refused(tmp_path):
    import os

    fifo = tmp_path / "pipe.srdf"
    os.mkfifo(fifo)
    with pytest.raises(ParseError, match="not a regular file|FIFO"):
        read_srdf(fifo)


def test_found_by_the_ros_layout(tmp_path):
    (tmp_path / "pkg" / "urdf").mkdir(parents=True)
    (tmp_path / "pkg" / "srdf").mkdir()
    urdf = tmp_path / "pkg" / "urdf" / "arm.urdf.xacro"
    assert find_srdf(urdf) is None
    (tmp_path / "pkg" / "srdf" / "arm.srdf").write_text("<robot/>")
    assert find_srdf(urdf) is not None and find_srdf(urdf).endswith("arm.srdf")
    assert find_srdf(PANDA_URDF) is not None


def test_a_group_state_without_group_is_read():
    """example-robot-data's z1.srdf writes <group_state name="home"> with no group."""
    s = parse_srdf('<robot name="z1"><group_state name="home"><joint name="j" value="0."/></group_state></robot>')
    assert s.state("home").group == "" and s.state("home").values == (("j", (0.0,)),)
