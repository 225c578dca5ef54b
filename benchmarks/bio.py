"""The bio backend against the numeric backends, and on problems they cannot state.

    python benchmarks/bio.py [--n 50] [--json out.json]

1. Single-pose problems (random reachable targets, FK of random in-limit configurations, zero seed):
   success rate and median / 90th-percentile time per solve, bio against lm, trac and newton.
2. Multi-goal problems none of the peers can state: a dual-arm reach (Baxter, both grippers' poses),
   a five-fingertip grasp (robots/hand5.urdf, five positions), a four-fingertip grasp (Allegro hand
   from the corpus): success rate and time.
3. The 7-DOF Panda with pose plus joint-centre against pose alone: how far the answer stays from the
   limits (the smallest distance to a limit as a fraction of the joint's half range, mean over
   targets; 1 = every joint at its centre, 0 = some joint on a limit).

Success is robokin's verified success (errors recomputed by its FK, within the limits).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

import robokin
from robokin.ik import goals as G

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests/corpus/example-robot-data"


def _random_q(robot: robokin.Robot, rng: np.random.Generator) -> np.ndarray:
    cr = robot.compiled
    lo = np.where(np.isfinite(cr.lower), cr.lower, -np.pi)
    hi = np.where(np.isfinite(cr.upper), cr.upper, np.pi)
    return rng.uniform(lo, hi)


def _summary(ok: list[bool], times: list[float]) -> dict:
    t = np.array(times) * 1e3
    return {"n": len(ok), "success": float(np.mean(ok)), "median_ms": float(np.median(t)),
            "p90_ms": float(np.percentile(t, 90))}


def single_pose(n: int) -> dict:
    out = {}
    for name, tip in (("panda.urdf", "panda_link8"), ("ur5.urdf", "tool0"), ("puma560.urdf", "flange")):
        robot = robokin.load(ROOT / "robots" / name)
        rng = np.random.default_rng(0)
        targets = [robot.fk(_random_q(robot, rng), link=tip) for _ in range(n)]
        for solver in ("bio", "lm", "trac", "newton"):
            robokin.ik(robot, targets[0], tip=tip, solver=solver)   # compile / warm up
            ok, times = [], []
            for T in targets:
                t0 = time.perf_counter()
                res = robokin.ik(robot, T, tip=tip, solver=solver)
                times.append(time.perf_counter() - t0)
                ok.append(bool(res.success))
            out[f"{name} {solver}"] = _summary(ok, times)
    return out


def _goals_run(robot: robokin.Robot, make, n: int, **options) -> dict:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(1)
    problems = [make(robot, _random_q(robot, rng)) for _ in range(n)]
    robokin.ik(robot, goals=problems[0], solver="bio", **options)   # warm up
    ok, times = [], []
    for goals in problems:
        t0 = time.perf_counter()
        res = robokin.ik(robot, goals=goals, solver="bio", **options)
        times.append(time.perf_counter() - t0)
        ok.append(bool(res.success))
    return _summary(ok, times)


def multi_goal(n: int) -> dict:
    baxter = robokin.load(CORPUS / "baxter_description/urdf/baxter.urdf", problems=[])
    hand5 = robokin.load(ROOT / "robots/hand5.urdf")
    allegro = robokin.load(CORPUS / "allegro_hand_description/urdf/allegro_right_hand.urdf", problems=[])
    five = ["thumb_tip", "index_tip", "middle_tip", "ring_tip", "little_tip"]
    four = ["link_3.0_tip", "link_7.0_tip", "link_11.0_tip", "link_15.0_tip"]

    def arms(robot, q):  # type: ignore[no-untyped-def]
        return [G.Pose(link, robot.fk(q, link=link)) for link in ("left_gripper", "right_gripper")]

    def tips(names):  # type: ignore[no-untyped-def]
        return lambda robot, q: [G.Position(t, robot.fk(q, link=t)[:3, 3]) for t in names]

    return {"baxter dual-arm poses (2 x 6-D, 14 joints)": _goals_run(baxter, arms, n),
            "hand5 five fingertips (5 x 3-D, 16 joints)": _goals_run(hand5, tips(five), n),
            "allegro four fingertips (4 x 3-D, 16 joints)": _goals_run(allegro, tips(four), n)}


def _limit_margin(robot: robokin.Robot, q: np.ndarray) -> float:
    cr = robot.compiled
    half = 0.5 * (cr.upper - cr.lower)
    return float(np.min((half - np.abs(q - 0.5 * (cr.upper + cr.lower))) / half))


def joint_centre(n: int) -> dict:
    robot = robokin.load(ROOT / "robots/panda.urdf")
    rng = np.random.default_rng(2)
    out = {}
    targets = [robot.fk(_random_q(robot, rng), link="panda_link8") for _ in range(n)]
    for label, extra in (("pose alone", []), ("pose + joint_centre(0.1)", [G.JointCentre(weight=0.1)])):
        margins, ok = [], []
        for T in targets:
            res = robokin.ik(robot, goals=[G.Pose("panda_link8", T), *extra], solver="bio")
            ok.append(bool(res.success))
            margins.append(_limit_margin(robot, res.q))
        out[label] = {"success": float(np.mean(ok)), "mean_margin": float(np.mean(margins)),
                      "min_margin": float(np.min(margins))}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=50, help="targets per case")
    parser.add_argument("--json", type=Path, help="write the figures here")
    args = parser.parse_args()
    results = {"single_pose": single_pose(args.n), "multi_goal": multi_goal(max(10, args.n // 2)),
               "joint_centre": joint_centre(max(10, args.n // 2))}
    for section, rows in results.items():
        print(f"\n{section}")
        for name, row in rows.items():
            print(f"  {name:48s} " + "  ".join(f"{k} {v:.3g}" for k, v in row.items()))
    if args.json:
        args.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
