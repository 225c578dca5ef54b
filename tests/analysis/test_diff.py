"""robokin diff: the four cases of the issue, and the relation recovered exactly from descriptions
edited independently here (ElementTree and scipy's rotations, not robokin's reader or transforms)."""

from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import robokin
from robokin.analysis.diff import diff
from robokin.dh.from_robot import dh_from_robot
from robokin.dh.yaml_writer import dh_table_to_yaml

ROBOTS = Path(__file__).resolve().parents[2] / "robots"


def _kinds(report, *kinds):  # type: ignore[no-untyped-def]
    return [f for f in report.findings if f.kind in kinds]


def _rpy(R: np.ndarray) -> list[float]:
    # URDF rpy: fixed axes x, y, z. At pitch +-pi/2 scipy warns that it sets the third angle to zero;
    # the angles it returns still give R, which is all these tests need
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Gimbal lock detected")
        return list(Rotation.from_matrix(R).as_euler("xyz"))


def _R(rpy) -> np.ndarray:  # type: ignore[no-untyped-def]
    return Rotation.from_euler("xyz", rpy).as_matrix()


def _edit(src: Path, dst: Path, *, flip: tuple[str, ...] = (), offsets: dict[str, float] | None = None,
          base: tuple[list[float], list[float]] | None = None, rename: str = "") -> Path:
    """A copy of a URDF with joints' axes flipped, zeros moved (q_B = q_A - offset: the origin turned by
    +offset about the axis), a new root 'world' under which the old root sits at base=(xyz, rpy), or
    every joint renamed with a prefix."""
    tree = ET.parse(src)
    root = tree.getroot()
    for joint in root.iter("joint"):
        name = joint.get("name")
        axis_el = joint.find("axis")
        axis = np.array([float(v) for v in axis_el.get("xyz").split()]) if axis_el is not None else np.array([1.0, 0, 0])
        if name in (offsets or {}):
            origin = joint.find("origin")
            rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()]
            R = _R(rpy) @ Rotation.from_rotvec(axis / np.linalg.norm(axis) * offsets[name]).as_matrix()
            origin.set("rpy", " ".join(repr(float(v)) for v in _rpy(R)))
        if name in flip:
            axis_el.set("xyz", " ".join(repr(float(-v) + 0.0) for v in axis))
        if rename and joint.get("type") != "fixed":
            joint.set("name", rename + name)
    if rename:
        for mimic in root.iter("mimic"):
            mimic.set("joint", rename + mimic.get("joint"))
    if base is not None:
        children = {j.find("child").get("link") for j in root.iter("joint")}
        old_root = next(link.get("name") for link in root.iter("link") if link.get("name") not in children)
        ET.SubElement(root, "link", name="world")
        joint = ET.SubElement(root, "joint", name="world_joint", type="fixed")
        ET.SubElement(joint, "parent", link="world")
        ET.SubElement(joint, "child", link=old_root)
        ET.SubElement(joint, "origin", xyz=" ".join(repr(float(v)) for v in base[0]), rpy=" ".join(repr(float(v)) for v in base[1]))
    tree.write(dst)
    return dst


@pytest.mark.parametrize("name, base, tip", [("panda.urdf", "panda_link0", "panda_link8"),
                                             ("puma560.urdf", None, "flange"), ("ur5.urdf", "base_link", "tool0"),
                                             ("planar3r.urdf", None, None)])
def test_a_urdf_and_its_own_urdf2dh_table_are_the_same(tmp_path: Path, name: str, base, tip) -> None:  # type: ignore[no-untyped-def]
    a = robokin.load(ROBOTS / name)
    base = base or a.root
    tip = tip or a.compiled.links[-1].name
    path = tmp_path / (name.split(".")[0] + ".dh.yaml")
    path.write_text(dh_table_to_yaml(dh_from_robot(a, base, tip, "standard")))
    report = diff(a, robokin.load(path), base=base, tip=tip)
    assert report.same, [f.message for f in report.findings if f.counts]
    assert report.raw_position_error <= 1e-9 and report.raw_rotation_error <= 1e-9
    assert [m.a for m in report.joints] == list(a.compiled.chain(base, tip).names)
    assert not _kinds(report, "axis_sign", "zero_offset", "base_transform", "tool_transform", "limits")


@pytest.mark.parametrize("joint", ["panda_joint2", "panda_joint4", "panda_joint7"])
def test_a_flipped_axis_is_found_on_that_joint_only(tmp_path: Path, joint: str) -> None:
    a = robokin.load(ROBOTS / "panda.urdf")
    b = robokin.load(_edit(ROBOTS / "panda.urdf", tmp_path / "b.urdf", flip=(joint,)))
    report = diff(a, b, tip="panda_link8")
    assert not report.same
    flipped = _kinds(report, "axis_sign")
    assert [f.data["joint_b"] for f in flipped] == [joint]
    assert [m.sign for m in report.joints] == [-1 if m.b == joint else 1 for m in report.joints]
    assert not _kinds(report, "zero_offset", "base_transform", "tool_transform", "fk")
    assert report.position_error <= 1e-9 and report.raw_position_error + report.raw_rotation_error > 1e-3
    # the limits of a flipped joint map to [-upper, -lower], which differ unless they are symmetric
    lim = {m.b: (m.lower_a, m.upper_a) for m in report.joints}[joint]
    assert bool(_kinds(report, "limits")) == (not math.isclose(lim[0], -lim[1]))


def test_a_shifted_base_is_found_as_the_transform_inserted() -> None:
    xyz, rpy = [0.3, -0.2, 0.75], [0.1, -0.4, 2.0]
    a = robokin.load(ROBOTS / "ur5.urdf")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        b = robokin.load(_edit(ROBOTS / "ur5.urdf", Path(tmp) / "b.urdf", base=(xyz, rpy)))
    report = diff(a, b, tip="tool0")
    assert report.base_b == "world" and report.base_a == "base_link"
    (found,) = _kinds(report, "base_transform")
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = _R(rpy), xyz
    assert np.abs(np.array(found.data["matrix"]) - T).max() < 1e-9
    assert not _kinds(report, "axis_sign", "zero_offset", "tool_transform", "fk")
    assert not report.same
    assert diff(a, b, tip="tool0", allow_base_offset=True).same


def test_the_ur5_dh_table_against_the_ur5_urdf_names_the_known_differences() -> None:
    """ur_description's base_link is the DH base turned by pi about z; its tool0 is DH frame 6 (the
    table's flange), its ee_link is tool0 turned to x forward; its elbow is limited to +-pi where UR's
    table says +-360 deg. Joints 2..6 have the same zeros and signs."""
    a, b = robokin.load(ROBOTS / "ur5.dh.yaml"), robokin.load(ROBOTS / "ur5.urdf")
    report = diff(a, b, tip="flange", tip_b="tool0")
    (base,) = _kinds(report, "base_transform")
    Rz_pi = np.diag([-1.0, -1.0, 1.0, 1.0])
    assert np.abs(np.array(base.data["matrix"]) - Rz_pi).max() < 1e-9
    assert base.data["equivalent_zero_offset"]["joint_b"] == "shoulder_pan_joint"
    assert abs(abs(base.data["equivalent_zero_offset"]["offset"]) - math.pi) < 1e-9
    assert "shoulder_pan_joint" in base.message
    assert not _kinds(report, "tool_transform", "axis_sign", "zero_offset", "fk")
    assert [f.data["joint_b"] for f in _kinds(report, "limits")] == ["elbow_joint"]
    assert [m.b for m in report.joints] == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                            "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    # with ee_link the tool differs by Rx(pi/2) Rz(pi/2) (T_tool0_ee from the two fixed joints' origins)
    report = diff(a, b, tip="flange", tip_b="ee_link")
    (tool,) = _kinds(report, "tool_transform")
    expected = _R([-math.pi / 2, 0, 0]).T @ _R([0, 0, math.pi / 2])
    assert np.abs(np.array(tool.data["matrix"])[:3, :3] - expected).max() < 1e-9
    assert np.abs(np.array(tool.data["matrix"])[:3, 3]).max() < 1e-9


@settings(max_examples=6, deadline=None)
@given(signs=st.lists(st.sampled_from([1, -1]), min_size=7, max_size=7),
       offsets=st.lists(st.sampled_from([0.0, 0.0, 0.3, -1.2, math.pi / 2, math.pi]), min_size=5, max_size=5),
       shift=st.lists(st.floats(-1, 1), min_size=6, max_size=6))
def test_random_signs_offsets_and_base_are_explained_no_less_simply(signs, offsets, shift) -> None:  # type: ignore[no-untyped-def]
    """Flips, moved zeros and a base shift applied at random are explained exactly, and by no more
    differences than were applied (a wrist can be explained otherwise: turning q4 by pi and flipping q5
    is the same motion), checked here at fresh configurations with the reported numbers."""
    import tempfile

    names = [f"panda_joint{i}" for i in range(1, 8)]
    flip = tuple(n for n, s in zip(names, signs) if s < 0)
    moved = dict(zip(names[1:6], offsets))
    with tempfile.TemporaryDirectory() as tmp:
        b = robokin.load(_edit(ROBOTS / "panda.urdf", Path(tmp) / "b.urdf", flip=flip, offsets=moved,
                               base=(shift[:3], shift[3:])))
    a = robokin.load(ROBOTS / "panda.urdf")
    report = diff(a, b, tip="panda_link8")
    assert not _kinds(report, "fk", "geometry")
    applied = len(flip) + sum(1 for o in offsets if o) + (1 if any(shift) else 0)
    reported = len(_kinds(report, "axis_sign", "zero_offset", "base_transform", "tool_transform"))
    assert reported <= applied and report.same == (applied == 0)
    q = np.random.default_rng(7).uniform(-2.5, 2.5, (20, 7))
    s = np.array([m.sign for m in report.joints])
    o = np.array([m.offset for m in report.joints])
    T_B = b.fk(q * s + o, link="panda_link8", base="world")
    T_A = report.X @ a.fk(q, link="panda_link8") @ report.Y
    assert np.abs(T_B - T_A).max() < 1e-9


def test_a_zero_offset_on_a_middle_joint_is_found_with_its_value(tmp_path: Path) -> None:
    a = robokin.load(ROBOTS / "ur5.urdf")
    b = robokin.load(_edit(ROBOTS / "ur5.urdf", tmp_path / "b.urdf", offsets={"wrist_1_joint": math.pi / 2}))
    report = diff(a, b, tip="tool0")
    (found,) = _kinds(report, "zero_offset")
    assert found.data["joint_b"] == "wrist_1_joint" and abs(found.data["offset"] + math.pi / 2) < 1e-12
    assert not _kinds(report, "axis_sign", "base_transform", "tool_transform")


def test_different_link_lengths_are_named_by_the_distance_between_the_axes(tmp_path: Path) -> None:
    text = (ROBOTS / "ur5.dh.yaml").read_text().replace("a: -0.39225", "a: -0.4")
    (tmp_path / "b.dh.yaml").write_text(text)
    report = diff(robokin.load(ROBOTS / "ur5.dh.yaml"), robokin.load(tmp_path / "b.dh.yaml"))
    assert not report.same
    (geo,) = _kinds(report, "parameter")
    assert (geo.data["parameter"], geo.data["row"], geo.data["joint_b"]) == ("a", 3, "elbow_joint")
    assert [geo.data["a"], geo.data["b"]] == pytest.approx([0.39225, 0.4], abs=1e-12)
    assert _kinds(report, "fk")


def test_renamed_joints_match_by_order_only(tmp_path: Path) -> None:
    a = robokin.load(ROBOTS / "puma560.urdf")
    b = robokin.load(_edit(ROBOTS / "puma560.urdf", tmp_path / "b.urdf", rename="r_"))
    by_name = diff(a, b, tip="flange")
    assert not by_name.same and by_name.joints == ()
    assert any(f.counts for f in _kinds(by_name, "joint_only_in"))
    by_order = diff(a, b, tip="flange", by_order=True)
    assert by_order.same, [f.message for f in by_order.findings if f.counts]
    assert [m.b for m in by_order.joints] == ["r_" + m.a for m in by_order.joints]


@settings(max_examples=6, deadline=None)
@given(signs=st.lists(st.sampled_from([1, -1]), min_size=6, max_size=6),
       offsets=st.lists(st.sampled_from([0.0, 0.0, 0.4, -1.1, math.pi / 2]), min_size=4, max_size=4),
       shift=st.lists(st.floats(-1, 1), min_size=6, max_size=6))
def test_ur5_flips_offsets_and_base_are_explained_with_its_parallel_axes(signs, offsets, shift) -> None:  # type: ignore[no-untyped-def]
    """The UR5's three parallel axes carry their offsets along the axes to the next one: what the
    parameter table calls invariant must stay so under flips, moved zeros and a base shift, or the
    fit would be skipped and FK called different."""
    import tempfile

    names = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
             "wrist_3_joint"]
    flip = tuple(n for n, s in zip(names, signs) if s < 0)
    with tempfile.TemporaryDirectory() as tmp:
        b = robokin.load(_edit(ROBOTS / "ur5.urdf", Path(tmp) / "b.urdf", flip=flip,
                               offsets=dict(zip(names[1:5], offsets)), base=(shift[:3], shift[3:])))
    a = robokin.load(ROBOTS / "ur5.urdf")
    report = diff(a, b, tip="tool0")
    assert not _kinds(report, "fk", "parameter"), [f.message for f in report.findings]
    q = np.random.default_rng(5).uniform(-2.5, 2.5, (20, 6))
    s = np.array([m.sign for m in report.joints])
    o = np.array([m.offset for m in report.joints])
    T_B = b.fk(q * s + o, link="tool0", base="world")
    assert np.abs(T_B - report.X @ a.fk(q, link="tool0") @ report.Y).max() < 1e-9
