"""The URDF reader: the whole element set, exact spans, lenient semantics, strict syntax."""

from __future__ import annotations

from pathlib import Path

import pytest

from robokin.errors import ParseError
from robokin.io import read_urdf, robot_from_urdf_string, urdf_from_robot
from robokin.io.problems import ParseProblem
from robokin.model import Box, Cylinder, Mesh, Sphere

DATA = Path(__file__).parent / "data"
EVERYTHING = DATA / "everything.urdf"


@pytest.fixture(scope="module")
def everything():
    return read_urdf(EVERYTHING)


def _line_col(needle: str, path: Path = EVERYTHING) -> tuple[int, int]:
    """Line and column of the first occurrence of ``needle`` in the file, found by plain search."""
    for i, line in enumerate(path.read_text().splitlines(), start=1):
        if needle in line:
            return i, line.index(needle) + 1
    raise AssertionError(needle)


def test_robot_attributes_and_counts(everything):
    r = everything
    assert (r.name, r.version) == ("everything", "1.0")
    assert [m.name for m in r.materials] == ["red", "wood"]
    assert r.materials[0].color == (1.0, 0.0, 0.0, 1.0)
    assert r.materials[1].texture == "package://everything/textures/wood.png"
    assert len(r.links) == 9 and len(r.joints) == 8
    assert {j.type for j in r.joints} == {"revolute", "prismatic", "continuous", "fixed", "floating", "planar"}
    assert [o.tag for o in r.other] == ["transmission", "gazebo", "sensor", "something_unknown"]
    assert r.namespaces == (("ext", "http://example.com/ext"),)
    assert r.source == str(EVERYTHING) and r.source_format == "urdf"
    assert r.source_text == EVERYTHING.read_text()


def test_link_contents(everything):
    base = everything.link("base_link")
    assert base.inertial.origin.xyz == (0.0, 0.0, 0.05) and base.inertial.mass == 2.5
    inertia = base.inertial.inertia
    assert (inertia.ixx, inertia.iyy, inertia.izz, inertia.ixy) == (0.01, 0.01, 0.02, 0.0)
    (visual,) = base.visuals
    assert visual.name == "base_visual" and visual.origin.rpy == (0.0, 0.0, 1.5707963267948966)
    assert visual.geometry.shapes == (Box(size=(0.2, 0.2, 0.1)),)
    assert visual.material.name == "red" and visual.material.color is None
    assert base.collisions[0].origin.rpy is None  # absent stays absent: no invented default
    arm = everything.link("arm")
    assert arm.inertial.origin is None
    assert arm.inertial.inertia.ixy == -1e-5
    assert arm.visuals[0].geometry.shape == Cylinder(radius=0.03, length=0.4)
    assert arm.visuals[0].material.color == (0.0, 0.0, 0.8, 1.0)
    assert arm.visuals[1].geometry.shape == Sphere(radius=0.04)
    assert arm.collisions[0].geometry.shape == Mesh(filename="package://everything/meshes/arm.stl",
                                                    scale=(0.001, 0.001, 0.001))
    assert everything.link("slider").inertial is None


def test_joint_contents(everything):
    j = everything.joint("shoulder")
    assert (j.type, j.parent, j.child, j.axis) == ("revolute", "base_link", "arm", (0.0, 0.0, 1.0))
    assert (j.limit.lower, j.limit.upper, j.limit.effort, j.limit.velocity) == (-2.79, 2.79, 10.0, 1.5)
    assert (j.dynamics.damping, j.dynamics.friction) == (0.1, 0.05)
    assert (j.calibration.rising, j.calibration.falling, j.calibration.reference_position) == (0.01, -0.01, 0.5)
    sc = j.safety_controller
    assert (sc.soft_lower_limit, sc.soft_upper_limit, sc.k_position, sc.k_velocity) == (-2.7, 2.7, 100.0, 10.0)
    slide = everything.joint("slide")
    assert slide.origin.quat_xyzw == (0.0, 0.0, 0.7071067811865476, 0.7071067811865476)
    assert slide.origin.rpy is None
    m = everything.joint("finger_right_joint").mimic
    assert (m.joint, m.multiplier, m.offset) == ("finger_left_joint", 1.0, 0.0)
    fixed = everything.joint("tool_fixed")
    assert fixed.origin is None and fixed.axis is None and fixed.limit is None


def test_spans_are_exact(everything):
    j = everything.joint("shoulder")
    assert (j.span.line, j.span.column) == _line_col('<joint name="shoulder"')
    assert j.span.element == "joint[@name='shoulder']" and j.span.path == str(EVERYTHING)
    assert (j.parent_span.line, j.parent_span.column) == _line_col('<parent link="base_link"/>')
    assert j.axis_span.element == "joint[@name='shoulder']/axis"
    assert j.axis_span.line == _line_col('<axis xyz="0 0 1"/>')[0]
    assert j.limit.span.line == _line_col("<limit lower=\"-2.79\"")[0]
    base = everything.link("base_link")
    assert base.inertial.mass_span.line == _line_col('<mass value="2.5"/>')[0]
    assert base.inertial.inertia.span.element == "link[@name='base_link']/inertial/inertia"
    red = everything.materials[0]
    assert red.color_span.line == _line_col('<color rgba="1 0 0 1"/>')[0]
    second_visual = everything.link("arm").visuals[1]
    assert second_visual.span.element == "link[@name='arm']/visual[2]"
    assert second_visual.geometry.shape.span.line == _line_col('<sphere radius="0.04"/>')[0]
    gazebo = everything.other[1]
    assert (gazebo.span.line, gazebo.span.column) == _line_col('<gazebo reference="arm">')
    assert everything.span_root.line == _line_col("<robot ")[0]


def test_verbatim_elements_keep_their_xml(everything):
    transmission = everything.other[0]
    assert transmission.xml.startswith('<transmission name="shoulder_trans">')
    assert "<mechanicalReduction>50</mechanicalReduction>" in transmission.xml
    assert "<ext:note>kept verbatim</ext:note>" in everything.other[1].xml
    assert everything.top_order[:3] == ("material:red", "material:wood", "link:base_link")
    assert everything.top_order[-1] == "<something_unknown>"


def test_lenient_about_semantics():
    r = read_urdf(DATA / "oddities.urdf")
    assert [link.name for link in r.links] == ["base", "base", None, "tip", "after_transmission"]
    j1, j2 = r.joints
    assert j1.type == "hinge" and j1.mimic.joint == "ghost"
    assert j2.name is None and j2.parent == "nowhere" and j2.child is None
    assert j2.child_span is not None
    assert r.link("tip").inertial.mass is None
    base = r.links[0]
    assert base.inertial.inertia.ixx == -1.0
    assert ("{http://example.com/ext}id", "7") in base.extra_attrs
    assert ("note", 'a & b <c> "q"') in base.extra_attrs
    assert ("mass/unit", "kg") in base.inertial.extra_attrs
    assert [e.tag for e in base.inertial.extra] == ["inertia", "note", "mass/provenance"]
    assert [type(shape).__name__ for shape in base.visuals[0].geometry.shapes] == ["Box", "Sphere", "Capsule"]
    assert [e.tag for e in j1.extra] == ["extension", "axis", "child/why"]
    assert j1.axis == (0.0, 0.0, 0.0)
    assert r.extra_attrs == (("{http://example.com/ext}vendor", "acme"), ("colour", "green"))


# --- strict syntax: one test per malformed value ---------------------------------------------------

def _doc(body: str) -> str:
    return f'<?xml version="1.0"?>\n<robot name="r">\n  <link name="a">\n{body}\n  </link>\n</robot>\n'


@pytest.mark.parametrize("value, words", [
    ("1_000", "digit separators"), ("0,5", "decimal separator"), ("nan", "not finite"),
    ("1e999", "overflows"),
])
def test_bad_number_raises_with_file_line_column(value, words):
    text = _doc(f'    <inertial>\n      <mass value="{value}"/>\n    </inertial>')
    with pytest.raises(ParseError) as info:
        robot_from_urdf_string(text, "bad.urdf")
    err = info.value
    assert (err.path, err.line, err.column) == ("bad.urdf", 5, 7)
    assert words in err.reason and repr(value) in err.reason and "'value'" in err.reason
    assert str(err).startswith("bad.urdf:5:7: <mass> attribute 'value'")


def test_wrong_vector_count_raises_with_location():
    text = _doc('    <visual>\n      <origin xyz="1 2" rpy="0 0 0"/>\n    </visual>')
    with pytest.raises(ParseError) as info:
        robot_from_urdf_string(text, "v.urdf")
    assert (info.value.line, info.value.column) == (5, 7)
    assert "'xyz'" in info.value.reason and "expected 3" in info.value.reason


def test_bad_values_are_recorded_with_a_problem_list():
    text = _doc('    <inertial>\n      <mass value="1_000"/>\n      <origin xyz="1 2" rpy="0 0 nan"/>\n'
                '      <inertia ixx="0,5" iyy="1"/>\n    </inertial>')
    problems: list[ParseProblem] = []
    r = robot_from_urdf_string(text, "p.urdf", problems=problems)
    inertial = r.links[0].inertial
    assert inertial.mass is None and inertial.origin.xyz is None and inertial.origin.rpy is None
    assert inertial.inertia.ixx is None and inertial.inertia.iyy == 1.0
    assert [(p.kind, p.attribute, p.span.line, p.span.column) for p in problems] == [
        ("number", "value", 5, 7), ("count", "xyz", 6, 7), ("number", "rpy", 6, 7), ("number", "ixx", 7, 7)]


def test_root_must_be_robot():
    with pytest.raises(ParseError) as info:
        robot_from_urdf_string("<?xml version='1.0'?>\n<model name='m'/>", "m.urdf")
    assert "<model>" in info.value.reason and (info.value.line, info.value.column) == (2, 1)


def test_malformed_xml_through_the_reader(tmp_path):
    f = tmp_path / "broken.urdf"
    f.write_text("<robot name='r'>\n  <link name='a'>\n</robot>\n")
    with pytest.raises(ParseError) as info:
        read_urdf(f)
    assert info.value.path == str(f) and info.value.line == 3


def test_missing_file():
    with pytest.raises(ParseError, match="no such file"):
        read_urdf("/nonexistent/robot.urdf")


def test_fifty_megabyte_file_is_refused_quickly(tmp_path):
    f = tmp_path / "huge.urdf"
    with open(f, "wb") as fh:
        fh.write(b"<robot>")
        fh.truncate(50 * 1024 * 1024)
    with pytest.raises(ParseError, match="52,428,800 bytes"):  # how fast: benchmarks/limits.py
        read_urdf(f)


@pytest.mark.parametrize("markup", [
    '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="w" value="1"/>'
    '<link name="a"/></robot>',
    '<robot name="r"><xacro:include filename="x.xacro"/><link name="a"/></robot>',  # undeclared prefix
    '<robot name="r"><link name="${prefix}base"/></robot>',
    '<robot name="r"><link name="a"/>$(arg tail)</robot>',
    '<robot name="r"><link name="a"><visual><geometry><mesh filename="$(find pkg)/m.stl"/>'
    '</geometry></visual></link></robot>',
])
def test_xacro_markup_in_urdf(markup):
    """Real markup is a problem (a refusal without a problem list)."""
    with pytest.raises(ParseError, match=r"\.xacro extension"):
        robot_from_urdf_string(markup, "x.urdf")
    problems: list[ParseProblem] = []
    r = robot_from_urdf_string(markup, "x.urdf", problems=problems)
    assert [p.kind for p in problems if p.kind != "namespace"] == ["xacro-markup"] and r.name == "r"
    assert all(p.scope == "document" for p in problems)
    # the expansion of a xacro file is not checked for markup it may legitimately keep
    robot_from_urdf_string(markup, "x.xacro", source_format="xacro")


def test_xxe_probe_reads_nothing(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET-CONTENT")
    f = tmp_path / "xxe.urdf"
    f.write_text(f'<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY x SYSTEM "file://{secret}">]>\n'
                 '<robot name="r"><link name="a"><visual>&x;</visual></link><gazebo>&x;</gazebo></robot>\n')
    problems: list[ParseProblem] = []
    r = read_urdf(f, problems=problems)
    assert "TOP-SECRET" not in repr(r) and "TOP-SECRET" not in urdf_from_robot(r)
    assert "TOP-SECRET" not in "".join(o.xml for o in r.other)
    assert [(p.kind, p.span.line) for p in problems] == [("doctype", 2)]
    # unresolved references are not carried into the output, which stays well-formed
    assert robot_from_urdf_string(urdf_from_robot(r)) == r
    with pytest.raises(ParseError, match="DOCTYPE with an internal subset declaring entities x"):
        read_urdf(f)


def test_bare_doctype_is_only_recorded():
    text = '<?xml version="1.0"?>\n<!DOCTYPE robot>\n<robot name="r"/>'
    assert robot_from_urdf_string(text).metadata["doctype"] == "<!DOCTYPE robot>"
    problems: list[ParseProblem] = []
    robot_from_urdf_string(text, problems=problems)
    assert [p.kind for p in problems] == ["doctype"]


def test_default_namespace_is_understood():
    r = robot_from_urdf_string('<robot xmlns="http://example.com/urdf" name="r"><link name="a"/>'
                               '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>')
    assert [link.name for link in r.links] == ["a"] and r.joints[0].child == "b"
    assert r.namespaces == ((None, "http://example.com/urdf"),)


@pytest.mark.parametrize("text", [
    # what xacro writes: the declaration stays, the markup is gone
    '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/></robot>',
    # old markup left in comments
    '<robot name="r" xmlns:xacro="http://ros.org/wiki/xacro">\n  <!-- <xacro:include filename="$(find p)/a.xacro"/> -->'
    '\n  <!-- size="${w}" --><link name="a"/></robot>',
    # a dollar sign that opens nothing
    '<robot name="r"><link name="cost$5"><visual><geometry><mesh filename="a$(b.stl"/></geometry></visual></link></robot>',
])
def test_a_declared_xacro_namespace_and_comments_are_not_markup(text):
    problems: list[ParseProblem] = []
    robot_from_urdf_string(text, "x.urdf", problems=problems)
    assert problems == []
    robot_from_urdf_string(text, "x.urdf")  # strict: no refusal either


# --- lenient values: kept as written, with the scope of what they touch ----------------------------

_SCOPED = """<robot name="r" version="1.2">
  <link name="a"><visual><geometry><mesh filename="m.stl" scale="1 1 1 1"/></geometry></visual></link>
  <link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1" acceleration="fast" jerk="200"/>
    <safety_controller k_velocity="x"/><mimic joint="k" multiplier="2,0"/></joint>
</robot>"""


def test_value_problems_carry_the_scope_of_what_they_touch():
    problems: list[ParseProblem] = []
    robot = robot_from_urdf_string(_SCOPED, "s.urdf", problems=problems)
    scopes = {(p.span.element.rpartition("/")[2], p.attribute): p.scope for p in problems}
    assert scopes == {
        ("mesh", "scale"): "description", ("origin", "xyz"): "kinematics",
        ("limit", "acceleration"): "description", ("safety_controller", "k_velocity"): "description",
        ("mimic", "multiplier"): "kinematics",
    }
    j = robot.joints[0]
    assert j.limit.acceleration is None and j.limit.jerk == 200.0 and j.limit.deceleration is None


def test_an_unreadable_value_is_kept_as_written_and_written_back():
    problems: list[ParseProblem] = []
    robot = robot_from_urdf_string(_SCOPED, "s.urdf", problems=problems)
    mesh = robot.links[0].visuals[0].geometry.shape
    assert mesh.scale is None and ("scale", "1 1 1 1") in mesh.extra_attrs
    assert ("acceleration", "fast") in robot.joints[0].limit.extra_attrs
    text = urdf_from_robot(robot)
    assert 'scale="1 1 1 1"' in text and 'acceleration="fast"' in text and 'multiplier="2,0"' in text
    again: list[ParseProblem] = []
    assert robot_from_urdf_string(text, "s.urdf", problems=again) == robot
    assert sorted(p.message for p in again) == sorted(p.message for p in problems)  # the writer orders joint children


def test_urdf_1_2_limits_and_capsules_are_modelled():
    text = ('<robot name="r" version="1.2"><link name="a"><collision><geometry><capsule radius="0.1" length="0.4"/>'
            '</geometry></collision></link><link name="b"/><joint name="j" type="prismatic"><parent link="a"/>'
            '<child link="b"/><limit lower="0" upper="1" acceleration="3" deceleration="4" jerk="50"/></joint></robot>')
    robot = robot_from_urdf_string(text)
    lim = robot.joints[0].limit
    assert (lim.acceleration, lim.deceleration, lim.jerk, lim.extra_attrs) == (3.0, 4.0, 50.0, ())
    capsule = robot.links[0].collisions[0].geometry.shape
    assert (type(capsule).__name__, capsule.radius, capsule.length) == ("Capsule", 0.1, 0.4)
    assert robot_from_urdf_string(urdf_from_robot(robot)) == robot


def test_xml_tolerances_become_document_problems_and_never_raise():
    text = '\n<?xml version="0.0"?>\n<robot name="r"><link name="a"><drake:x/></link></robot>'
    problems: list[ParseProblem] = []
    robot_from_urdf_string(text, "t.urdf", problems=problems)
    assert sorted((p.kind, p.scope) for p in problems) == [
        ("namespace", "document"), ("xml-declaration-position", "document"), ("xml-version", "document")]
    ns = next(p for p in problems if p.kind == "namespace")
    assert (ns.span.line, ns.span.element) == (3, "link[@name='a']/drake:x")
    robot_from_urdf_string(text, "t.urdf")  # strict: they do not raise


def test_strict_errors_carry_their_kind():
    with pytest.raises(ParseError) as info:
        robot_from_urdf_string("<model/>")
    assert info.value.kind == "root"
    with pytest.raises(ParseError) as info:
        robot_from_urdf_string('<robot><link name="a"><inertial><mass value="1_0"/></inertial></link></robot>')
    assert info.value.kind == "number"
    with pytest.raises(ParseError) as info:
        read_urdf("/nonexistent/r.urdf")
    assert info.value.kind == "io"
