"""The command line: robokin srdf, --state, ik --collision-free and --group, workspace
--collision-free, the CO rules, and what happens without the collision extra."""

from __future__ import annotations

import sys

import numpy as np
import pytest

import robokin
from robokin.io.srdf import read_srdf

from .conftest import DATA, PANDA_SRDF, PANDA_URDF, ROBOTS
from .test_matrix import CRAFTED


@pytest.fixture()
def crafted_file(tmp_path):
    path = tmp_path / "crafted.urdf"
    path.write_text(CRAFTED)
    return path


def test_srdf_writes_the_matrix(run, crafted_file, tmp_path):
    out = tmp_path / "crafted.srdf"
    r = run("srdf", crafted_file, "-o", out, "--samples", "2000", "--random-state", "1")
    assert r.exit_code == 0, r.stderr
    s = read_srdf(out)
    reasons = {(d.link1, d.link2): d.reason for d in s.disabled}
    assert reasons[("bead", "walls")] == "Always" and reasons[("hand", "roof")] == "Default"
    assert "2,000 samples, random state 1" in r.stderr and "1 Always" in r.stderr
    again = tmp_path / "again.srdf"
    run("srdf", crafted_file, "-o", again, "--samples", "2000", "--random-state", "1")
    assert again.read_bytes() == out.read_bytes()


def test_srdf_to_stdout_and_json(run, crafted_file, tmp_path):
    r = run("srdf", crafted_file, "-n", "500")
    assert r.exit_code == 0 and r.stdout.startswith("<?xml") and "<disable_collisions" in r.stdout
    r = run("srdf", crafted_file, "-n", "500", "-o", tmp_path / "x.srdf", "-f", "json")
    data = r.json()
    assert data["samples"] == 500 and data["counts"]["Always"] == 1
    assert {"link1": "hand", "link2": "roof", "reason": "Default", "collisions": None} in data["disabled"]


def test_srdf_update_keeps_groups_states_and_effectors(run, tmp_path):
    srdf = tmp_path / "panda.srdf"
    srdf.write_text(PANDA_SRDF.read_text().replace('reason="Never"', 'reason="Stale"'))
    r = run("srdf", PANDA_URDF, "--package-path", DATA, "-n", "300", "--update", srdf)
    assert r.exit_code == 0, r.stderr
    old, new = read_srdf(PANDA_SRDF), read_srdf(srdf)
    assert [g.name for g in new.groups] == [g.name for g in old.groups]
    assert new.group_states[0].values == old.group_states[0].values
    assert new.end_effectors[0].parent_link == old.end_effectors[0].parent_link
    assert "Stale" not in srdf.read_text()
    assert {(d.link1, d.link2) for d in new.disabled if d.reason == "Adjacent"} == \
        {(d.link1, d.link2) for d in old.disabled if d.reason == "Adjacent"}


@pytest.mark.parametrize("args, message", [
    (("-n", "0"), "--samples '0' must be a positive whole number"),
    (("-o", "x.txt"), "expected a .srdf file"),
    (("--update", "missing.srdf"), "missing.srdf"),
])
def test_srdf_usage_errors(run, crafted_file, args, message):
    r = run("srdf", crafted_file, *args)
    assert r.exit_code == 2 and message in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_without_the_extra_the_pip_line(run, crafted_file, monkeypatch):
    monkeypatch.setitem(sys.modules, "coal", None)   # import coal raises ImportError
    r = run("srdf", crafted_file)
    assert r.exit_code == 2 and 'pip install "robokin[collision]"' in r.stderr
    r = run("ik", ROBOTS / "panda.urdf", "--tip", "panda_link8", "--xyz", "0.4 0 0.4", "--collision-free")
    assert r.exit_code == 2 and 'pip install "robokin[collision]"' in r.stderr
    r = run("check", crafted_file)
    assert "CO01, CO04 skipped" in r.stderr and 'robokin[collision]' in r.stderr
    r = run("check", crafted_file, "--select", "CO01")
    assert r.exit_code == 2 and 'pip install "robokin[collision]"' in r.stderr
    r = run("workspace", ROBOTS / "panda.urdf", "--tip", "panda_link8", "-n", "100", "--collision-free")
    assert r.exit_code == 2 and 'pip install "robokin[collision]"' in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


def test_without_the_extra_the_api_says_so(monkeypatch):
    from robokin.errors import MissingDependencyError
    from robokin.ik import goals as G

    monkeypatch.setitem(sys.modules, "coal", None)
    robot = robokin.load(ROBOTS / "panda.urdf")
    with pytest.raises(MissingDependencyError, match=r'pip install "robokin\[collision\]"'):
        robokin.ik(robot, [0.4, 0.0, 0.4], tip="panda_link8", collision_free=True)
    with pytest.raises(MissingDependencyError, match=r'pip install "robokin\[collision\]"'):
        robokin.ik(robot, goals=[G.Position("panda_link8", [0.4, 0, 0.4]), G.AvoidSelfCollision(0.01)], solver="bio")


# The slider's limits [0.3, 0.5] leave zero out: the default configuration is its middle, 0.4 m,
# where the block sits in the lid (at zero it would be 0.4 m away from it).
MIDRANGE = """<robot name="mid">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="lid"><collision><origin xyz="0.4 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="fix" type="fixed"><parent link="base"/><child link="lid"/></joint>
  <link name="block"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="block"/><axis xyz="1 0 0"/>
    <limit lower="0.3" upper="0.5" effort="1" velocity="1"/></joint>
</robot>"""


def test_co01_at_mid_range_where_zero_is_outside_the_limits(run, tmp_path):
    urdf = tmp_path / "mid.urdf"
    urdf.write_text(MIDRANGE)
    r = run("check", urdf, "--select", "CO01", "-f", "json")
    found = [d["message"] for d in r.json()["files"][0]["diagnostics"] if d["code"] == "CO01"]
    assert len(found) == 1 and "'block'" in found[0] and "'lid'" in found[0], found
    from robokin.collision import collision_matrix

    m = collision_matrix(robokin.load(urdf), samples=200)
    assert m.reasons()[("block", "lid")] == "Default"


def test_fk_state_from_the_srdf_beside_the_urdf(run):
    r = run("fk", PANDA_URDF, "--state", "default", "-f", "json")
    assert r.exit_code == 0, r.stderr
    joints = r.json()["joints"]
    assert joints["panda_joint4"] == -2.35619 and joints["panda_finger_joint1"] == 0.001
    r = run("fk", PANDA_URDF, "--state", "default", "--joint", "panda_joint4=-1", "-f", "json")
    assert r.json()["joints"]["panda_joint4"] == -1.0 and r.json()["joints"]["panda_joint2"] == -0.785398


def test_state_errors(run, tmp_path):
    r = run("fk", PANDA_URDF, "--state", "home")
    assert r.exit_code == 2 and "unknown SRDF group state 'home'; valid SRDF group states: default" in r.stderr
    r = run("fk", ROBOTS / "panda.urdf", "--state", "default")
    assert r.exit_code == 2 and "--state default needs an SRDF" in r.stderr
    r = run("fk", PANDA_URDF, "0", "0", "0", "0", "0", "0", "0", "0", "--state", "default")
    assert r.exit_code == 2 and "not both" in r.stderr
    out = tmp_path / "p.png"
    r = run("plot", PANDA_URDF, "--state", "default", "-o", out)
    assert r.exit_code == 0 and out.stat().st_size > 0


def test_ik_group_takes_base_and_tip(run):
    r = run("ik", PANDA_URDF, "--group", "arm", "--xyz", "0.4 0.1 0.5", "-f", "json")
    assert r.exit_code == 0, r.stderr
    assert (r.json()["base"], r.json()["tip"]) == ("panda_link0", "panda_link7")
    r = run("ik", PANDA_URDF, "--group", "arm", "--tip", "panda_hand", "--xyz", "0.4 0.1 0.5")
    assert r.exit_code == 2 and "disagrees with --group arm" in r.stderr
    r = run("ik", PANDA_URDF, "--group", "hand", "--xyz", "0.4 0.1 0.5", "-f", "json")
    assert r.exit_code == 1 and (r.json()["base"], r.json()["tip"]) == ("panda_hand", "panda_leftfinger")


def test_check_co_rules(run, tmp_path):
    (tmp_path / "pkg" / "urdf").mkdir(parents=True)
    urdf = tmp_path / "pkg" / "urdf" / "crafted.urdf"
    urdf.write_text(CRAFTED.replace("</robot>", """
      <link name="flag"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
      <joint name="jflag" type="fixed"><parent link="hand"/><child link="flag"/></joint>
      <link name="label"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
      <joint name="jlabel" type="fixed"><parent link="base"/><child link="label"/></joint></robot>"""))
    r = run("check", urdf, "--select", "CO", "-f", "json")
    found = [(d["code"], d["message"]) for d in r.json()["files"][0]["diagnostics"]]
    codes = [c for c, _ in found]
    assert codes.count("CO01") >= 1 and any("'hand'" in m and "'roof'" in m for c, m in found if c == "CO01")
    assert [m for c, m in found if c == "CO02"] and all("'flag'" in m for c, m in found if c == "CO02")
    # an SRDF by the ROS layout: hand-roof (Default), bead-walls (Always) and hand-bead (never meet)
    # are right; hand-post meets sometimes: CO04
    (tmp_path / "pkg" / "srdf").mkdir()
    (tmp_path / "pkg" / "srdf" / "crafted.srdf").write_text(
        '<robot name="crafted"><disable_collisions link1="hand" link2="roof" reason="Default"/>'
        '<disable_collisions link1="arm" link2="walls" reason="Default"/>'
        '<disable_collisions link1="arm" link2="bead" reason="Default"/>'
        '<disable_collisions link1="hand" link2="bead" reason="Never"/>'
            '<disable_collisions link1="post" link2="hand" reason="Never"/>'
        '<disable_collisions link1="bead" link2="walls" reason="Always"/></robot>')
    r = run("check", urdf, "--select", "CO01,CO04", "-f", "json")
    found = [(d["code"], d["message"]) for d in r.json()["files"][0]["diagnostics"]]
    assert not [m for c, m in found if c == "CO01" and "'roof'" in m]
    co04 = [m for c, m in found if c == "CO04"]
    assert len(co04) == 1 and "'hand', 'post'" in co04[0] and "reason 'Never'" in co04[0], co04


def test_co03_heavy_collision_mesh(run, tmp_path):
    import trimesh

    trimesh.creation.icosphere(subdivisions=6).export(tmp_path / "heavy.stl")   # 81,920 triangles
    trimesh.creation.icosphere(subdivisions=2).export(tmp_path / "light.stl")   # 320
    urdf = tmp_path / "r.urdf"
    urdf.write_text('<robot name="r"><link name="a"><collision><geometry><mesh filename="heavy.stl"/></geometry>'
                    '</collision><collision><geometry><mesh filename="light.stl"/></geometry></collision></link></robot>')
    r = run("check", urdf, "--select", "CO03", "-f", "json")
    found = r.json()["files"][0]["diagnostics"]
    assert len(found) == 1 and "81,920 triangles" in found[0]["message"] and "convex hull" in found[0]["message"]
    (tmp_path / "pyproject.toml").write_text("[tool.robokin.check.options.CO03]\nmax_triangles = 300\n")
    r = run("check", urdf, "--select", "CO03", "-f", "json")
    found = [d["message"] for d in r.json()["files"][0]["diagnostics"]]
    assert len(found) == 2 and any("320 triangles (more than 300)" in m for m in found), found


def test_ik_collision_free_rejects_and_restarts(run):
    """A target near the base whose first LM answer folds the Panda (robots/panda.urdf) into
    itself: with --collision-free the answer is another one, free, and FCL agrees."""
    from robokin.collision import SelfCollision, collision_geometry
    from robokin.ik.collision_step import collision_step

    robot = robokin.load(ROBOTS / "panda.urdf")
    step = collision_step(robot)
    Q = np.random.default_rng(11).uniform(robot.compiled.lower, robot.compiled.upper, (3000, robot.dof))
    Q = Q[step.checker.is_free(Q)]                 # targets a free configuration reaches
    targets = robot.fk(Q, link="panda_link8")
    answers = robokin.ik(robot, targets, tip="panda_link8")
    colliding = np.flatnonzero(answers.success & ~step.checker.is_free(answers.q))
    chosen = targets[colliding[0]] if len(colliding) else None
    plain = robokin.ik(robot, chosen, tip="panda_link8")
    assert step.first_pair(plain.q[None])[0] is not None
    assert chosen is not None
    free = robokin.ik(robot, chosen, tip="panda_link8", collision_free=True)
    assert free.success and step.first_pair(free.q[None])[0] is None
    assert free.restarts > plain.restarts
    geometry = collision_geometry(robot)
    every = SelfCollision.all_pairs(robot, geometry)
    from .fcl_reference import fcl_colliding_pairs, trimesh_shapes

    assert not (fcl_colliding_pairs(robot, trimesh_shapes(robot, None), free.q, step.checker.pairs))
    assert every.pairs  # the checked pairs exist
    pose = " ".join(str(v) for v in chosen.reshape(-1))
    r = run("ik", ROBOTS / "panda.urdf", "--tip", "panda_link8", "--matrix", pose, "--collision-free", "-f", "json")
    assert r.exit_code == 0 and r.json()["success"]


def test_ik_reason_names_the_pair():
    """Every solution of the analytic backend collides for a target folded into the base."""
    robot = robokin.load(ROBOTS / "panda.urdf")
    from robokin.ik.collision_step import collision_step

    step = collision_step(robot)
    q = np.zeros(robot.dof)
    q[[1, 3, 5]] = [1.7, -3.0, 3.7]   # folded down onto the base
    assert step.first_pair(q[None])[0] is not None
    res = robokin.ik(robot, robot.fk(q, link="panda_link8"), tip="panda_link8", collision_free=step,
                     max_attempts=3, seed=q)
    if res.success:   # a free posture may exist: then it is free
        assert step.first_pair(res.q[None])[0] is None
    else:
        assert "collide" in res.reason and "link 'panda_" in res.reason


def test_ik_batch_collision_free():
    robot = robokin.load(ROBOTS / "panda.urdf")
    from robokin.ik.collision_step import collision_step

    step = collision_step(robot)
    Q = np.random.default_rng(4).uniform(robot.compiled.lower, robot.compiled.upper, (60, robot.dof))
    res = robokin.ik(robot, robot.fk(Q, link="panda_link8"), tip="panda_link8", collision_free=step)
    assert res.success.mean() > 0.9
    assert all(p is None for p in step.first_pair(res.q[res.success]))


def test_bio_avoid_self_collision():
    from robokin.ik import goals as G
    from robokin.ik.collision_step import collision_step

    robot = robokin.load(ROBOTS / "panda.urdf")
    step = collision_step(robot, margin=0.01)
    target = [0.15, 0.0, 0.25]
    plain = robokin.ik(robot, goals=[G.Position("panda_link8", target)], solver="bio", random_state=0)
    safe = robokin.ik(robot, goals=[G.Position("panda_link8", target), G.AvoidSelfCollision(0.01)], solver="bio",
                      random_state=0)
    assert plain.success and safe.success, safe.reason
    assert step.checker.clearances(safe.q).min() >= 0.01 - 1e-9
    assert safe.goal_errors[1, 0] == 0.0
    assert step.checker.clearances(plain.q).min() < 0.01   # the target is one where it matters


def test_workspace_collision_free_drops_the_colliding_samples(run):
    r = run("workspace", ROBOTS / "panda.urdf", "--tip", "panda_link8", "-n", "4000", "--collision-free", "-f", "json")
    assert r.exit_code == 0, r.stderr
    data = r.json()
    from robokin.analysis.workspace_sampling import chunk_configurations  # noqa: F401
    from robokin.collision import SelfCollision  # noqa: F401
    from robokin.ik.collision_step import collision_step

    robot = robokin.load(ROBOTS / "panda.urdf")
    step = collision_step(robot)
    from robokin.analysis import workspace as W

    ws = W.workspace(robot, "panda_link8", samples=4000, collision_free=step)
    assert data["colliding_samples"] == ws.colliding_samples > 0
    plain = W.workspace(robot, "panda_link8", samples=4000)
    assert int(plain.counts.sum()) - int(ws.counts.sum()) == ws.colliding_samples


def test_ik_state_seeds_the_search(run):
    """--state gives the seed: a target at the state's own pose is solved at the state, 0 iterations."""
    from robokin.io.srdf_groups import state_configuration

    robot = robokin.load(PANDA_URDF)
    q = state_configuration(robot, read_srdf(PANDA_SRDF), "default")
    T = robot.fk(q, link="panda_link7")
    matrix = " ".join(repr(float(v)) for v in T.reshape(-1))
    r = run("ik", PANDA_URDF, "--group", "arm", "--state", "default", "--matrix", matrix, "-f", "json")
    assert r.exit_code == 0, r.stderr
    assert r.json()["iterations"] == 0
    assert r.json()["solutions"][0]["joints"]["panda_joint4"] == pytest.approx(-2.35619, abs=1e-9)
    r = run("ik", PANDA_URDF, "--group", "arm", "--state", "default", "--seed", "0 0 0 0 0 0 0", "--matrix", matrix)
    assert r.exit_code == 2 and "not both" in r.stderr
