"""The SRDF collision matrix: the algorithm on a robot built for it, and against Franka's SRDF."""

from __future__ import annotations

import pytest

import robokin
from robokin.collision import collision_matrix
from robokin.io.srdf import read_srdf

from .conftest import PANDA_SRDF

# Every link but the arm hangs from "base" (so each is adjacent to base and to nothing else); the
# arm hangs from "shoulder", which has no geometry, so the arm is adjacent to base through it.
# At the default configuration the hand reaches into the roof (Default). The bead slides along x
# between two walls that leave it free only for |x| < 0.02 of its range [-1, 1] (Always: 98 %).
# The far sphere never meets anything (Never); the hand meets the post when the arm swings to
# about -0.8 rad (sometimes: left to check).
_J = '<limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/>'
CRAFTED = f"""<robot name="crafted">
  <link name="base"><collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <link name="walls"><collision><origin xyz="0.53 0 1"/><geometry><box size="1 0.2 0.2"/></geometry></collision>
    <collision><origin xyz="-0.53 0 1"/><geometry><box size="1 0.2 0.2"/></geometry></collision></link>
  <joint name="w" type="fixed"><parent link="base"/><child link="walls"/></joint>
  <link name="roof"><collision><origin xyz="0 0 1.22"/><geometry><box size="0.3 0.3 0.1"/></geometry></collision></link>
  <joint name="r" type="fixed"><parent link="base"/><child link="roof"/></joint>
  <link name="post"><collision><origin xyz="0 0.72 0.85"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <joint name="p" type="fixed"><parent link="base"/><child link="post"/></joint>
  <link name="shoulder"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="shoulder"/><origin xyz="0 0 0.15"/>
    <axis xyz="1 0 0"/>{_J.format(lo=-2.5, hi=2.5)}</joint>
  <link name="arm"><collision><origin xyz="0 0 0.5"/><geometry><cylinder radius="0.05" length="1"/></geometry>
    </collision></link>
  <joint name="s" type="fixed"><parent link="shoulder"/><child link="arm"/></joint>
  <link name="hand"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="h" type="fixed"><parent link="arm"/><child link="hand"/><origin xyz="0 0 1"/></joint>
  <link name="bead"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="jb" type="prismatic"><parent link="base"/><child link="bead"/><origin xyz="0 0 1"/>
    <axis xyz="1 0 0"/>{_J.format(lo=-1, hi=1)}</joint>
  <link name="far"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="jf" type="revolute"><parent link="base"/><child link="far"/><origin xyz="5 0 0"/>
    <axis xyz="0 0 1"/>{_J.format(lo=-1, hi=1)}</joint>
</robot>"""


@pytest.fixture(scope="module")
def crafted():
    return robokin.io.robot_from_urdf_string(CRAFTED)


def test_reasons_on_a_robot_built_for_them(crafted):
    m = collision_matrix(crafted, samples=2000, random_state=1)
    reasons = m.reasons()
    assert reasons[("arm", "base")] == "Adjacent"            # through the shoulder, without geometry
    assert reasons[("base", "walls")] == "Adjacent" and reasons[("arm", "hand")] == "Adjacent"
    assert ("post", "walls") not in reasons or reasons[("post", "walls")] != "Adjacent"
    assert reasons[("hand", "roof")] == "Default"
    assert reasons[("bead", "walls")] == "Always"
    assert reasons[("far", "hand")] == "Never" and reasons[("arm", "roof")] == "Never"
    enabled = {p: (n, k) for p, n, k in m.enabled}
    n, k = enabled[("hand", "post")]
    assert 0 < n < k and k - n > 0.05 * 2000   # settled: checked until it could be neither Never nor Always


def test_always_from_the_share_of_samples(crafted):
    """A pair in collision in a share of the samples of at least ``always`` is Always; below, it
    stays checked."""
    m = collision_matrix(crafted, samples=1000, random_state=0, always=0.01)
    assert m.reasons()[("hand", "post")] == "Always"
    strict = collision_matrix(crafted, samples=1000, random_state=0, always=0.99)
    assert ("bead", "walls") in {p for p, _, _ in strict.enabled}


def test_reproducible_and_seeded(crafted):
    a = collision_matrix(crafted, samples=1500, random_state=5)
    b = collision_matrix(crafted, samples=1500, random_state=5)
    c = collision_matrix(crafted, samples=1500, random_state=6)
    assert a == b
    assert a.enabled != c.enabled   # other samples: other counts


def test_bad_counts_are_refused(crafted):
    with pytest.raises(ValueError, match="samples"):
        collision_matrix(crafted, samples=0)
    with pytest.raises(ValueError, match="random_state"):
        collision_matrix(crafted, samples=10, random_state=-1)


def test_published_panda_matrix(panda_meshes):
    """Franka's SRDF (Setup Assistant, reviewed by its authors), example-robot-data 6.0.0: Adjacent
    must match exactly, Default too (its default configuration is MoveIt's, as robokin's: the
    finger joint at its lower limit 0, the arm at 0), and Never and Always agree on every pair with
    10,000 samples (measured: 22 of 22 Never, 0 Always, 20 pairs left to check by both)."""
    robot, geometry = panda_meshes
    m = collision_matrix(robot, geometry=geometry, samples=10_000, random_state=0)
    theirs = {p: d.reason for p, d in read_srdf(PANDA_SRDF).disabled_pairs().items()}
    ours = m.reasons()
    for reason in ("Adjacent", "Default"):
        assert {p for p, r in ours.items() if r == reason} == {p for p, r in theirs.items() if r == reason}, reason
    never_theirs = {p for p, r in theirs.items() if r == "Never"}
    never_ours = {p for p, r in ours.items() if r == "Never"}
    assert never_ours == never_theirs
    assert not any(r == "Always" for r in ours.values()) and not any(r == "Always" for r in theirs.values())
    assert len(m.enabled) == 20


def test_dask_workers_give_the_local_matrix(crafted):
    pytest.importorskip("distributed")
    from robokin.analysis.distributed import open_client

    local = collision_matrix(crafted, samples=3000, random_state=2)
    with open_client(workers=2) as client:
        spread = collision_matrix(crafted, samples=3000, random_state=2, client=client)
    assert spread == local


def test_meshes_resolve_through_the_package(panda_meshes):
    _, geometry = panda_meshes
    assert not geometry.skipped and sum(s.kind == "mesh" for s in geometry.shapes) == 9


def test_progress_reports_the_samples_done(crafted):
    """The progress bar of robokin srdf is fed (samples done, samples): rising, ending at the total."""
    calls = []
    collision_matrix(crafted, samples=4500, random_state=0, progress=lambda done, total: calls.append((done, total)))
    assert calls and all(total == 4500 for _, total in calls)
    done = [d for d, _ in calls]
    assert done == sorted(done) and done[-1] == 4500 and done[0] < 4500
