"""Workspace analysis: throughput against batched FK, peak memory, a Dask cluster, a dexterous map.

Run: ``python benchmarks/workspace.py`` (``--help`` for the options; ``--quick`` for a short run).

1. **Samples per second against robokin's own batched FK of the tip.** On the same chunks of
   65,536 configurations: the time of ``robot.fk(Q, link=tip)`` alone, of drawing the
   configurations, of the voxel bookkeeping (indices, counts, bounds, reach) on FK's positions,
   and of a whole ``workspace()`` run. The share of the run that is not FK is what sampling and
   bookkeeping cost; the target is that the bookkeeping costs under 25 %.
2. **Peak memory** of ``workspace()`` for 10^7 and 10^8 samples, each in a fresh process
   (``ru_maxrss``), beside the same process after one sample: the samples stream in chunks, so
   memory does not grow with their number.
3. **A LocalCluster of 2 worker processes against a local run**: the same grid (compared voxel
   by voxel) and the speedup (cluster start-up reported separately).
4. **A dexterous map** of a 6-dof arm at 5 cm voxels with 50 orientations per voxel: the time,
   the IK targets, their rate, and the dexterous volume.

The machine's load average is printed first: on a shared machine the timings vary by tens of
per cent between runs; compare figures from one run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import robokin
from robokin.analysis.workspace import CHUNK_SIZE, workspace
from robokin.analysis.workspace_grid import Accumulator
from robokin.analysis.workspace_sampling import WorkspaceSpec, chain_variables, chunk_configurations, sampling_ranges

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
ARMS = [("ur5_dh.urdf", "flange"), ("panda.urdf", "panda_link8")]
TARGET_BOOKKEEPING = 0.25


def _best(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def _components(robot, tip: str, spec: WorkspaceSpec, chunks: int, acc: Accumulator) -> tuple[float, float, float]:
    """The loop of a workspace run, each step timed: (drawing, FK of the tip, voxel counting) [s]."""
    t_draw = t_fk = t_vox = 0.0
    for i in range(chunks):
        t0 = time.perf_counter()
        Q = chunk_configurations(spec, i)
        t1 = time.perf_counter()
        T = robot.fk(Q, link=tip)
        t2 = time.perf_counter()
        acc.add_points(T[:, 0, 3], T[:, 1, 3], T[:, 2, 3])
        t3 = time.perf_counter()
        t_draw, t_fk, t_vox = t_draw + t1 - t0, t_fk + t2 - t1, t_vox + t3 - t2
    return t_draw, t_fk, t_vox


def _throughput_row(name: str, tip: str, chunks: int, rounds: int) -> None:
    robot = robokin.load(ROBOTS / name)
    cr = robot.compiled
    ws = workspace(robot, tip, samples=CHUNK_SIZE, manipulability_share=0.0)  # warm up, and its grid
    variables = chain_variables(cr, tip, None)
    lo, hi = sampling_ranges(cr, variables)
    n = chunks * CHUNK_SIZE
    spec = WorkspaceSpec(tip, None, cr.dof, variables, tuple(lo), tuple(hi), n, CHUNK_SIZE, 0, ws.grid, 0.0)
    acc = Accumulator(ws.grid)
    # the steps and the whole run in alternation, round after round, so that a change of load falls
    # on both alike; the best round of each
    steps = (np.inf, np.inf, np.inf)
    t_ws = np.inf
    for _ in range(rounds):
        parts = _components(robot, tip, spec, chunks, acc)
        if sum(parts) < sum(steps):
            steps = parts
        t_ws = min(t_ws, _best(lambda: workspace(robot, tip, samples=n, manipulability_share=0.0), 1))
    t_draw, t_fk, t_vox = steps
    rest = max(t_ws - sum(steps), 0.0)
    print(f"   {name:<14} {n / t_fk / 1e6:>7.2f} M/s {n / t_ws / 1e6:>6.2f} M/s {t_fk / t_ws:>5.0%} "
          f"{t_draw / t_ws:>9.0%} {t_vox / t_ws:>7.0%} {rest / t_ws:>6.0%}")


def throughput(samples: int) -> None:
    chunks = max(1, samples // CHUNK_SIZE)
    print(f"\n1. samples per second, {chunks * CHUNK_SIZE:,} samples in chunks of {CHUNK_SIZE:,} "
          "(best of 7 rounds, timed in alternation)")
    print(f"   {'robot':<14} {'FK of tip':>10} {'workspace':>10} {'FK':>5} {'sampling':>9} {'voxels':>7} "
          f"{'rest':>6}")
    for name, tip in ARMS:
        _throughput_row(name, tip, chunks, 7)
    print("   shares of the workspace run: FK of the tip, drawing configurations, counting voxels, and the rest\n"
          "   (pilot sample, merging partial grids, the measure); the bookkeeping (voxels + rest) target is "
          f"< {TARGET_BOOKKEEPING:.0%}")


_CHILD = """
import json, resource, sys, time
import robokin
from robokin.analysis.workspace import workspace
robot = robokin.load(sys.argv[1]); n = int(sys.argv[3])
t = time.perf_counter()
ws = workspace(robot, sys.argv[2], samples=n, manipulability_share=0.0)
dt = time.perf_counter() - t
print(json.dumps({"rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, "seconds": dt,
                  "counted": int(ws.counts.sum()), "voxels": ws.grid.size, "volume": ws.volume}))
"""


def memory(sizes: list[int]) -> None:
    name, tip = ARMS[0]
    print(f"\n2. peak memory (ru_maxrss of a fresh process), {name} tip {tip}, default voxel")
    print(f"   {'samples':>13} {'peak RSS':>9} {'time':>8} {'rate':>10}  grid")
    for n in [1, *sizes]:
        out = subprocess.run([sys.executable, "-c", _CHILD, str(ROBOTS / name), tip, str(n)], capture_output=True,
                             text=True, check=True).stdout
        d = json.loads(out.strip().splitlines()[-1])
        assert d["counted"] == n
        rate = f"{n / d['seconds'] / 1e6:.2f} M/s" if n > 1 else ""
        print(f"   {n:>13,} {d['rss_mb']:>6.0f} MB {d['seconds']:>7.1f}s {rate:>10}  {d['voxels']:,} voxels")


def cluster(samples: int) -> None:
    from robokin.analysis.distributed import open_client

    name, tip = ARMS[0]
    robot = robokin.load(ROBOTS / name)
    print(f"\n3. LocalCluster (2 single-threaded worker processes) against a local run, {name}, {samples:,} samples")
    workspace(robot, tip, samples=CHUNK_SIZE)
    t = time.perf_counter()
    local = workspace(robot, tip, samples=samples)
    t_local = time.perf_counter() - t
    t = time.perf_counter()
    with open_client(workers=2) as client:
        client.wait_for_workers(2)
        t_start = time.perf_counter() - t
        workspace(robot, tip, samples=CHUNK_SIZE, client=client)  # each worker compiles and warms up
        t = time.perf_counter()
        remote = workspace(robot, tip, samples=samples, client=client)
        t_remote = time.perf_counter() - t
    same = (np.array_equal(local.counts, remote.counts) and np.array_equal(local.manipulability_sum,
                                                                             remote.manipulability_sum))
    print(f"   local {t_local:.2f} s, cluster {t_remote:.2f} s (start-up {t_start:.1f} s): speedup "
          f"{t_local / t_remote:.2f}x; same grid: {'yes' if same else 'NO'} "
          f"({int((local.counts > 0).sum()):,} voxels, volume {local.volume:.4f} m^3)")


def dexterous(orientations: int, voxel: float, samples: int) -> None:
    name, tip = ARMS[0]
    robot = robokin.load(ROBOTS / name)
    print(f"\n4. dexterous map, {name} tip {tip}: {voxel:g} m voxels, {orientations} orientations per voxel, "
          f"robokin.ik (auto, 50 attempts a target)")
    small = workspace(robot, tip, samples=CHUNK_SIZE, voxel=0.3, dexterous=True, orientations=2)  # compile IK
    del small
    t = time.perf_counter()
    ws = workspace(robot, tip, samples=samples, voxel=voxel, dexterous=True, orientations=orientations)
    dt = time.perf_counter() - t
    voxels = int((ws.counts > 0).sum())
    targets = voxels * len(ws.orientations)
    share = ws.share[np.isfinite(ws.share)]
    print(f"   {dt:.1f} s for {voxels:,} reachable voxels x {len(ws.orientations)} = {targets:,} IK targets "
          f"({targets / dt:,.0f} targets/s); mean share {share.mean():.3f}; dexterous volume "
          f"{ws.dexterous_volume:.3f} m^3 of {ws.volume:.3f} m^3 reachable")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--samples", type=int, default=16 * CHUNK_SIZE, help="samples for the throughput figures")
    p.add_argument("--memory", type=int, nargs="*", default=[10**7, 10**8], help="sample counts for peak memory")
    p.add_argument("--cluster-samples", type=int, default=10**7)
    p.add_argument("--orientations", type=int, default=50)
    p.add_argument("--voxel", type=float, default=0.05, help="voxel of the dexterous map [m]")
    p.add_argument("--quick", action="store_true", help="small sizes: a smoke run of every section")
    p.add_argument("--skip", nargs="*", default=[], choices=["throughput", "memory", "cluster", "dexterous"])
    args = p.parse_args(argv)
    if args.quick:
        args.samples, args.memory, args.cluster_samples = 4 * CHUNK_SIZE, [10**6], 10**6
        args.orientations, args.voxel = 10, 0.2
    print(f"robokin {robokin.__version__}, numpy {np.__version__}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.2f}")
    if "throughput" not in args.skip:
        throughput(args.samples)
    if "memory" not in args.skip:
        memory(args.memory)
    if "cluster" not in args.skip:
        cluster(args.cluster_samples)
    if "dexterous" not in args.skip:
        dexterous(args.orientations, args.voxel, 10**6)
    return 0


if __name__ == "__main__":
    sys.exit(main())
