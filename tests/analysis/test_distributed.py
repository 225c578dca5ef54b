"""Dask: a two-worker LocalCluster gives the grid of a local run, the robot travels once, and a
missing ``distributed`` is a one-line pip hint."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

import robokin
from robokin.analysis.distributed import map_ordered, open_client
from robokin.analysis.workspace import CHUNK_SIZE, CHUNKS_PER_TASK, workspace
from robokin.errors import MissingDependencyError, RobokinError

from ..cli.conftest import ROBOTS

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def cluster_client():
    """Two single-threaded worker processes; they import this test package (for the spy task)."""
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join([str(ROOT), *([old] if old else [])])
    try:
        with open_client(workers=2) as client:
            client.wait_for_workers(2, timeout=60)
            yield client
    finally:
        if old is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = old


def test_cluster_gives_the_local_grid(cluster_client):
    robot = robokin.load(ROBOTS / "ur5_dh.urdf")
    samples = 3 * CHUNKS_PER_TASK * CHUNK_SIZE // 2 + 123  # 2 tasks, the last chunk partial
    kwargs = dict(samples=samples, voxel=0.1, random_state=11, manipulability_share=0.05)
    local = workspace(robot, "flange", **kwargs)
    remote = workspace(robot, "flange", client=cluster_client, **kwargs)
    assert local.counts.sum() == samples
    assert np.array_equal(local.counts, remote.counts)
    assert np.array_equal(local.manipulability_sum, remote.manipulability_sum)  # same order of sums
    assert np.array_equal(local.manipulability_count, remote.manipulability_count)
    assert local.summary() == remote.summary()
    other = workspace(robot, "flange", **{**kwargs, "random_state": 12})
    assert not np.array_equal(local.counts, other.counts)  # the seed matters


def test_robot_travels_to_each_worker_once(cluster_client):
    from ._spy import what_the_worker_sees

    robot = robokin.load(ROBOTS / "puma560.urdf")
    robot.compiled  # noqa: B018  a compiled robot (unpicklable cache) is scattered without it
    seen = list(map_ordered(what_the_worker_sees, range(12), client=cluster_client, shared=(robot,)))
    assert [s[4] for s in seen] == list(range(12))  # in task order
    pids = {s[0] for s in seen}
    assert pids.isdisjoint({os.getpid()})
    objects = {(s[0], s[2]) for s in seen}
    assert len(objects) == len(pids)  # one robot object per worker process, reused by its tasks
    assert sum(not s[3] for s in seen) == len(pids)  # compiled once per worker


def test_threads_share_one_scattered_robot():
    from ._spy import what_the_worker_sees

    robot = robokin.load(ROBOTS / "puma560.urdf")
    with open_client(workers=2, processes=False) as client:
        seen = list(map_ordered(what_the_worker_sees, range(6), client=client, shared=(robot,)))
    assert len({s[2] for s in seen}) <= 2
    assert all(s[2] != id(robot) for s in seen)  # a copy without the compiled cache


def test_local_run_without_a_client():
    assert list(map_ordered(lambda a, t: a + t, range(3), shared=(10,))) == [10, 11, 12]
    with open_client() as client:
        assert client is None


def test_bad_cluster_arguments():
    with pytest.raises(RobokinError, match="not both"):
        with open_client("tcp://127.0.0.1:1", 2):
            pass
    with pytest.raises(RobokinError, match="at least 1"):
        with open_client(workers=0):
            pass
    with pytest.raises(RobokinError, match="cannot connect to the Dask scheduler"):
        with open_client("tcp://127.0.0.1:1", timeout=0.5):
            pass


def test_missing_distributed_says_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    with pytest.raises(MissingDependencyError, match=r'pip install "robokin\[dask\]"') as info:
        with open_client(workers=2):
            pass
    assert info.value.package == "distributed" and info.value.extra == "dask"


def test_missing_distributed_on_the_command_line(run, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)
    r = run("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", "--samples", "1000", "--workers", "2")
    assert r.exit_code == 2
    assert r.stderr.strip().splitlines() == [
        'robokin: error: --workers needs distributed, which is not installed: pip install "robokin[dask]"']


def test_cluster_gives_the_local_reachability_map(cluster_client):
    """The map's IK runs on the workers too; restarts are seeded per target, so the shares agree."""
    from ._robots import three_r

    robot = three_r(0.5, 0.4, 0.1)
    kwargs = dict(samples=50_000, voxel=0.15, dexterous=True, orientations=6, manipulability_share=0.0)
    local = workspace(robot, "tool", **kwargs)
    remote = workspace(robot, "tool", client=cluster_client, **kwargs)
    assert np.isfinite(local.share).sum() > 50 and 0 < np.nanmean(local.share) < 1
    assert np.array_equal(local.share, remote.share, equal_nan=True)
    assert local.summary() == remote.summary()


def test_dask_address_on_the_command_line(run, cluster_client):
    args = ("workspace", ROBOTS / "puma560.urdf", "--tip", "link6", "--samples", "300000", "--voxel", "0.1",
            "--format", "json", "--random-state", "5")
    local = run(*args)
    cluster = run(*args, "--dask", cluster_client.scheduler.address)
    assert local.exit_code == cluster.exit_code == 0, cluster.stderr
    assert local.json() == cluster.json()


def test_batch_ik_on_the_cluster_writes_the_local_answers(run, cluster_client, tmp_path, monkeypatch):
    """``robokin ik --input --output --dask``: the chunks go to the workers and the file written is
    the local one, row for row (restarts are seeded per target)."""
    import robokin.cli._ik_batch as batch

    monkeypatch.setattr(batch, "CHUNK", 7)  # 20 targets in 3 tasks
    robot = robokin.load(ROBOTS / "puma560.urdf")
    cr = robot.compiled
    Q = np.random.default_rng(4).uniform(cr.lower, cr.upper, (20, cr.dof))
    T = robot.fk(Q, link="link6")
    T[3, :3, 3] += 5.0  # one target out of reach
    poses = tmp_path / "poses.npy"
    np.save(poses, T.reshape(20, 16))
    args = ("ik", ROBOTS / "puma560.urdf", "--tip", "link6", "--input", poses, "--max-attempts", "50")
    local = run(*args, "--output", tmp_path / "local.jsonl")
    remote = run(*args, "--output", tmp_path / "remote.jsonl", "--dask", cluster_client.scheduler.address)
    assert local.exit_code == remote.exit_code == 1, remote.stderr  # one target without a solution
    lines = (tmp_path / "local.jsonl").read_text().splitlines()
    assert len(lines) == 20 and (tmp_path / "remote.jsonl").read_text().splitlines() == lines
    assert '"success": false' in lines[3] and sum('"success": true' in line for line in lines) >= 18


def test_cluster_flags_need_a_batch(run):
    r = run("ik", ROBOTS / "puma560.urdf", "--tip", "link6", "--xyz", "0.3 0.1 0.4", "--workers", "2")
    assert r.exit_code == 2
    assert "--dask and --workers run a batch: give the targets with --input" in r.stderr


def test_workers_keep_freed_memory_and_one_thread(cluster_client):
    """LocalCluster workers start without Dask's MALLOC_TRIM_THRESHOLD_ (page faults on every
    chunk array) but keep its one-thread limits for the numeric libraries."""
    seen = cluster_client.run(lambda: (os.environ.get("MALLOC_TRIM_THRESHOLD_"), os.environ.get("OMP_NUM_THREADS")))
    assert set(seen.values()) == {(None, "1")}
