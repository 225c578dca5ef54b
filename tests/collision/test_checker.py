"""Self-collision verdicts: coal (robokin) against FCL (trimesh's CollisionManager), pair by pair."""

from __future__ import annotations

import numpy as np
import pytest

import robokin
from robokin.collision import SelfCollision, adjacent_pairs, collision_geometry, random_configurations

from .conftest import PANDA_URDF, ROBOTS
from .fcl_reference import fcl_colliding_pairs, trimesh_shapes

pytest.importorskip("fcl")


def _every_pair(geometry):
    links = geometry.links
    return [(min(a, b), max(a, b)) for i, a in enumerate(links) for b in links[i + 1:]]


def test_mesh_verdicts_equal_fcl(panda_meshes):
    """The published Panda's meshes: 300 random configurations, every pair (adjacent ones too)."""
    robot, geometry = panda_meshes
    checker = SelfCollision(robot, geometry, _every_pair(geometry))
    shapes = trimesh_shapes(robot, lambda f: str(PANDA_URDF.parents[1] / "meshes" / "collision" / f.rsplit("/", 1)[1]))
    Q = random_configurations(robot.compiled, 0, 300, 7)
    hits = checker.collisions(Q)
    disagree = []
    for q, row in zip(Q, hits):
        ours = {p for p, h in zip(checker.pairs, row) if h}
        theirs = fcl_colliding_pairs(robot, shapes, q, checker.pairs)
        if ours != theirs:
            clear = checker.clearances(q)
            for p in ours ^ theirs:   # only pairs that graze (FCL and coal differ on touching contacts)
                if abs(clear[checker.pairs.index(p)]) > 1e-6:
                    disagree.append((p, q))
    assert hits.sum() > 300, "the sample should hold collisions to compare"
    assert not disagree, disagree[:3]


def test_primitive_verdicts_equal_fcl():
    """robots/panda.urdf (cylinders) and hand5 (boxes): FCL on trimesh's tessellations agrees
    wherever the true shapes are more than 2 mm apart or deeper than 2 mm in each other."""
    for name in ("panda.urdf", "hand5.urdf"):
        robot = robokin.load(ROBOTS / name)
        geometry = collision_geometry(robot)
        checker = SelfCollision(robot, geometry, _every_pair(geometry))
        shapes = trimesh_shapes(robot, None)
        Q = random_configurations(robot.compiled, 0, 200, 3)
        compared = 0
        for q, row in zip(Q, checker.collisions(Q)):
            ours = {p for p, h in zip(checker.pairs, row) if h}
            theirs = fcl_colliding_pairs(robot, shapes, q, checker.pairs)
            clear = checker.clearances(q)
            for p in ours ^ theirs:
                assert abs(clear[checker.pairs.index(p)]) < 2e-3, (name, p, q)
            compared += len(ours)
        assert compared > 50, name


def test_capsules_are_capsules(tmp_path):
    """A capsule is coal's Capsule (not a cylinder, not its box): radius 0.1 m, cylinder part 0.4 m
    along z, so it spans z in [-0.3, 0.3]. A small sphere at (0.07, 0.07, z) is 0.099 m from the
    axis: inside the cylinder part, and outside the rounded cap from z = 0.2 + 0.0141."""
    urdf = tmp_path / "caps.urdf"
    urdf.write_text("""<robot name="caps" version="1.2"><link name="a"><collision><geometry>
      <capsule radius="0.1" length="0.4"/></geometry></collision></link>
      <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
      <link name="b"><collision><origin xyz="0.07 0.07 0"/><geometry><sphere radius="0.0001"/></geometry></collision></link>
    </robot>""")
    robot = robokin.load(urdf)
    geometry = collision_geometry(robot)
    assert [s.kind for s in geometry.shapes] == ["capsule", "sphere"]
    checker = SelfCollision(robot, geometry, [("a", "b")])
    assert checker.collisions([0.19])[0]          # inside the cylinder part
    assert checker.collisions([0.21])[0]          # inside the cap
    assert not checker.collisions([0.225])[0]     # beyond the cap (a cylinder of the full length holds it)
    expected = np.hypot(np.hypot(0.07, 0.07), 0.025) - 0.1 - 0.0001
    assert checker.clearances([0.225])[0] == pytest.approx(expected, abs=1e-6)


def test_meshes_come_through_the_worker(tmp_path, monkeypatch):
    """A collision mesh is read by the mesh worker (not in this process) and scaled by its scale."""
    import trimesh

    import robokin.io.mesh_geometry as mg

    trimesh.creation.box(extents=(1, 1, 1)).export(tmp_path / "cube.stl")
    urdf = tmp_path / "r.urdf"
    urdf.write_text("""<robot name="r"><link name="a"><collision><geometry><mesh filename="cube.stl"
      scale="0.2 0.2 0.2"/></geometry></collision></link><joint name="j" type="prismatic"><parent link="a"/>
      <child link="b"/><axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
      <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link></robot>""")
    asked = []
    real_ask = mg._pool.ask
    monkeypatch.setattr(mg._pool, "ask", lambda real, *a, **request: asked.append(request) or real_ask(real, *a, **request))
    mg._memo.clear()
    robot = robokin.load(urdf)
    geometry = collision_geometry(robot)
    assert asked and asked[0]["triangles"] == mg.MAX_COLLISION_FACES
    checker = SelfCollision(robot, geometry, [("a", "b")])
    assert checker.collisions([0.14])[0] and not checker.collisions([0.16])[0]   # 0.1 half side + 0.05


def test_missing_mesh_is_left_out_with_its_reason(tmp_path):
    urdf = tmp_path / "r.urdf"
    urdf.write_text("""<robot name="r"><link name="a"><collision><geometry><mesh filename="gone.stl"/></geometry>
      </collision></link></robot>""")
    geometry = collision_geometry(robokin.load(urdf))
    assert geometry.shapes == () and "gone.stl" in geometry.skipped[0].reason


def test_adjacent_through_links_without_geometry(panda_meshes):
    """panda_link8 has no geometry: panda_link7 and panda_hand are adjacent through it (as in
    Franka's SRDF), and the fingers are adjacent to the hand but not to each other."""
    robot, geometry = panda_meshes
    adjacent = adjacent_pairs(robot, geometry.links)
    assert ("panda_hand", "panda_link7") in adjacent
    assert ("panda_hand", "panda_leftfinger") in adjacent
    assert ("panda_leftfinger", "panda_rightfinger") not in adjacent
    assert len(adjacent) == 10
