"""Leg closed forms in batches: example-robot-data's solo12 and anymal feet, position targets.

Run: ``python benchmarks/legs.py [--sizes 10000 100000 1000000]``.

For each leg, targets are FK of random in-limit configurations (limits cut to [-pi, pi], the legs' own
are +-10 rad on solo12), solved by ``robokin.ik(..., solver="analytic", position_only=True)``: the whole
verified call (the closed form, the shared verification and the result), the seed's nearest solution per
target, then every solution. The time of the kernels alone is the result's ``time_s``. Target (issue 21):
10^6 targets in under 1 s.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import robokin

ERD = Path(__file__).resolve().parents[1] / "tests" / "corpus" / "example-robot-data"
LEGS = [("solo12", ERD / "solo_description" / "robots" / "solo12.urdf", "FL_FOOT"),
        ("anymal", ERD / "anymal_b_simple_description" / "robots" / "anymal.urdf", "LF_FOOT")]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    args = parser.parse_args()
    for name, path, tip in LEGS:
        if not path.exists():
            print(f"{name}: {path} not found")
            continue
        robot = robokin.load(path)
        chain = robot.compiled.chain(None, tip)
        names = [robot.joint_names[v] for v in chain.variables]
        limits = {n: (-np.pi, np.pi) for n in names}
        lo = np.array([limits[n][0] for n in names])
        hi = np.array([limits[n][1] for n in names])
        rng = np.random.default_rng(0)
        print(f"{name} {tip}: {robokin.ik(robot, np.eye(4), tip=tip, solver='auto', position_only=True).solver}")
        for N in args.sizes:
            Q = np.zeros((N, robot.dof))
            Q[:, chain.variables] = rng.uniform(lo, hi, (N, len(names)))
            T = robot.fk(Q, link=tip)
            kw = dict(tip=tip, solver="analytic", position_only=True, limits=limits)
            robokin.ik(robot, T[:64], **kw)   # load (or compile) the kernels first
            for all_solutions in (False, True):
                start = time.perf_counter()
                res = robokin.ik(robot, T, all_solutions=all_solutions, **kw)
                wall = time.perf_counter() - start
                what = "every solution" if all_solutions else "nearest the seed"
                print(f"  N={N:>9,}  {what:<16}  {wall:7.3f} s whole call ({wall / N * 1e9:7.1f} ns a target), "
                      f"kernels {res.time_s:7.3f} s, success {np.mean(res.success):.4f}")


if __name__ == "__main__":
    main()
