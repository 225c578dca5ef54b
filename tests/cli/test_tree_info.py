"""`robokin tree` and `robokin info` against urdf_parser_py (an independent reader) and check_urdf."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from ..references import require_check_urdf
from .conftest import ROBOTS

URDFS = sorted(p for p in ROBOTS.glob("*.urdf"))


def _reference(path):
    from urdf_parser_py.urdf import URDF

    return URDF.from_xml_string(path.read_bytes())


@pytest.mark.parametrize("path", URDFS, ids=lambda p: p.name)
def test_tree_json_matches_urdf_parser_py(run, path):
    r = run("tree", path, "--format", "json")
    assert r.exit_code == 0, r.stderr
    data = r.json()
    ref = _reference(path)
    assert data["robot"] == ref.name
    assert data["root"] == ref.get_root()
    assert sorted(data["links"]) == sorted(link.name for link in ref.links)
    joints = {j["name"]: j for j in data["joints"]}
    assert sorted(joints) == sorted(j.name for j in ref.joints)
    dof = 0
    for rj in ref.joints:
        j = joints[rj.name]
        assert (j["type"], j["parent"], j["child"]) == (rj.type, rj.parent, rj.child)
        if rj.type in ("revolute", "prismatic", "continuous"):
            np.testing.assert_allclose(j["axis"], rj.axis if rj.axis is not None else [1, 0, 0])
        if rj.origin is not None:
            np.testing.assert_allclose(j["origin"]["xyz"], rj.origin.xyz, atol=0)
        if rj.limit is not None:
            assert j["limits"]["effort"] == rj.limit.effort and j["limits"]["velocity"] == rj.limit.velocity
            if rj.type != "continuous":
                assert (j["limits"]["lower"], j["limits"]["upper"]) == (rj.limit.lower, rj.limit.upper)
        else:
            assert j["limits"] is None
        if rj.mimic is not None:
            assert j["mimic"]["joint"] == rj.mimic.joint
        else:
            assert j["mimic"] is None
            dof += {"revolute": 1, "continuous": 1, "prismatic": 1, "planar": 3, "floating": 6}.get(rj.type, 0)
    assert data["dof"] == dof
    # tree order: every joint's parent link appears before its child
    order = {name: i for i, name in enumerate(data["links"])}
    assert all(order[j["parent"]] < order[j["child"]] for j in data["joints"])


@pytest.mark.parametrize("path", URDFS, ids=lambda p: p.name)
def test_urdfdom_format_is_byte_identical_to_check_urdf(run, path):
    check_urdf = require_check_urdf()
    expected = subprocess.run([check_urdf, str(path)], capture_output=True, text=True, check=True).stdout
    assert run("tree", path, "--format", "urdfdom").stdout == expected


def test_urdfdom_format_orders_siblings_by_joint_name(run, tmp_path):
    # joints written z_joint first; check_urdf lists children by joint name (std::map order)
    urdf = tmp_path / "r.urdf"
    urdf.write_text("""<robot name="r"><link name="base"/><link name="b"/><link name="a"/><link name="c"/>
      <joint name="z_joint" type="fixed"><parent link="base"/><child link="a"/></joint>
      <joint name="a_joint" type="fixed"><parent link="base"/><child link="b"/></joint>
      <joint name="m_joint" type="fixed"><parent link="b"/><child link="c"/></joint></robot>""")
    assert run("tree", urdf, "--format", "urdfdom").stdout == (
        "robot name is: r\n---------- Successfully Parsed XML ---------------\n"
        "root Link: base has 2 child(ren)\n    child(1):  b\n        child(1):  c\n    child(2):  a\n")


def test_tree_text_dot_mermaid_name_every_joint(run):
    path = ROBOTS / "gripper_arm.urdf"
    ref = _reference(path)
    for fmt in ("text", "dot", "mermaid"):
        out = run("tree", path, "--format", fmt).stdout
        for j in ref.joints:
            assert j.name in out, (fmt, j.name)
    dot = run("tree", path, "--format", "dot").stdout
    assert dot.startswith('digraph "gripper_arm" {') and dot.count("->") == len(ref.joints)
    mermaid = run("tree", path, "--format", "mermaid").stdout
    assert mermaid.startswith("graph TD") and mermaid.count("-->") == len(ref.joints)


@pytest.mark.parametrize("path", URDFS, ids=lambda p: p.name)
def test_info_json_counts_and_mass(run, path):
    data = run("info", path, "--format", "json").json()
    ref = _reference(path)
    assert data["links"] == len(ref.links) and data["joints"] == len(ref.joints)
    counts: dict[str, int] = {}
    for j in ref.joints:
        counts[j.type] = counts.get(j.type, 0) + 1
    assert data["joints_by_type"] == counts
    mass = sum(link.inertial.mass for link in ref.links if link.inertial is not None)
    assert data["total_mass"] == pytest.approx(mass, rel=1e-12)
    children = {j.parent for j in ref.joints}
    assert sorted(data["leaf_links"]) == sorted(link.name for link in ref.links if link.name not in children)
    assert sorted(m["joint"] for m in data["mimic_joints"]) == sorted(j.name for j in ref.joints if j.mimic)


@pytest.mark.parametrize("name", ["mobile_base.urdf", "gripper_arm.urdf", "floating_base.urdf"])
def test_info_chains_count_variables_root_to_leaf(run, name):
    data = run("info", ROBOTS / name, "--format", "json").json()
    ref = _reference(ROBOTS / name)
    width = {"revolute": 1, "continuous": 1, "prismatic": 1, "planar": 3, "floating": 6}
    joint_to = {j.child: j for j in ref.joints}
    for chain in data["chains"]:
        link, dof, joints = chain["tip"], 0, 0
        while link in joint_to:
            j = joint_to[link]
            dof += 0 if j.mimic is not None else width.get(j.type, 0)
            joints += 1
            link = j.parent
        assert link == data["root"]
        assert (chain["joints"], chain["dof"]) == (joints, dof), chain["tip"]
