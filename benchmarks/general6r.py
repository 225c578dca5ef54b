"""The general 6R closed form against ssik (PyPI; every branch, native C++) and IK-Geo (PyPI ``ik-geo``; its
1D/2D search for a general 6R) on the arms without another closed form: xArm6, PiPER, Jaco 2 j2n6s200 and
CRX-10iA (tests/ik/fixtures, written from ssik's baked geometry, so the joint angles agree).

Run: ``python benchmarks/general6r.py`` (after ``pip install -e .[bench]``; ssik and ik-geo are optional).

For random in-limit configurations (limits cut to [-pi, pi]: one copy of each solution), the target FK(q):

1. solutions: each solver's answers wrapped into [-pi, pi] and deduplicated (1e-4 rad), kept where they
   reach the target to 1e-9 (robokin's FK); which each finds that the others miss; robokin's count
   distribution; whether each solver's answers contain q;
2. times: one target, every solution, verified (``robokin.ik(..., all_solutions=True)``, median), the
   same per target in a batch of N, ssik's ``solve(T)`` (median) and IK-Geo's ``get_ik(R, p)`` (median).

IK-Geo 1.0.3's ``gen_six_dof`` answers place the tip to 1e-9 m but miss the rotation (by about 1 rad, on
these arms even against its own ``forward_kinematics``, with the rotation passed either way round): its
answers then count as misses here.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from pathlib import Path

import numpy as np

import robokin
from robokin.ik.backends.analytic import analyse

FIXTURES = Path(__file__).resolve().parents[1] / "tests" / "ik" / "fixtures"
SSIK = {"xarm6": "ssik.prebuilt.ufactory.xarm6_ik", "piper": "ssik.prebuilt.agilex.piper_ik",
        "jaco2_j2n6s200": "ssik.prebuilt.kinova.jaco2_ik", "crx10ia": "ssik.prebuilt.fanuc.crx10ia_ik"}


def _wrap(q: np.ndarray) -> np.ndarray:
    return (np.asarray(q) + math.pi) % (2 * math.pi) - math.pi


def _distinct(sols) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    out: list[np.ndarray] = []
    for s in sols:
        w = _wrap(s)
        if not any(np.abs(_wrap(w - o)).max() < 1e-4 for o in out):
            out.append(w)
    return out


def _has(sols: list[np.ndarray], q: np.ndarray) -> bool:
    return any(np.abs(_wrap(s - q)).max() < 1e-4 for s in sols)


def _median_us(fn, items) -> float:  # type: ignore[no-untyped-def]
    times = []
    for it in items:
        t0 = time.perf_counter()
        fn(it)
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e6


class _IKGeo:
    """IK-Geo's general 6R on the chain's lines at zero (its convention: R_0T = I at zero, so the target's
    rotation is taken relative to the tip's at zero)."""

    def __init__(self, robot: robokin.Robot, tip: str) -> None:
        import ik_geo

        s = analyse(robot.compiled.chain(None, tip)).screws
        pts = [np.zeros(3), *s.c, s.T_zero[:3, 3]]
        P = np.array([pts[k + 1] - pts[k] for k in range(7)])
        self.Rz = s.T_zero[:3, :3]
        self.robot = ik_geo.Robot.gen_six_dof(s.h.tolist(), P.tolist())

    def __call__(self, T: np.ndarray) -> list[np.ndarray]:
        R = (T[:3, :3] @ self.Rz.T).tolist()
        return [np.array(q) for q, *_ in self.robot.get_ik(R, T[:3, 3].tolist())]


def _run(name: str, module: str, args: argparse.Namespace) -> None:
    """Check and time one arm."""
    robot = robokin.load(FIXTURES / f"{name}.urdf")
    cr = robot.compiled
    tip = cr.links[-1].name
    limits = {n: (max(-math.pi, cr.lower[i]), min(math.pi, cr.upper[i])) for i, n in enumerate(cr.joint_names)}
    lo = np.array([v[0] for v in limits.values()]) + 1e-3
    hi = np.array([v[1] for v in limits.values()]) - 1e-3
    Q = np.random.default_rng(0).uniform(lo, hi, (max(args.targets, args.batch), 6))
    T = np.array([robot.fk(q, tip) for q in Q])

    def ours(Tk: np.ndarray) -> list[np.ndarray]:
        return list(robokin.ik(robot, Tk, tip=tip, solver="analytic", all_solutions=True, limits=limits).solutions)

    peers = {}
    try:
        import importlib

        m = importlib.import_module(module)
        peers["ssik"] = lambda Tk: [s.q for s in m.solve(Tk)]
    except ImportError:
        pass
    try:
        peers["ik-geo"] = _IKGeo(robot, tip)
    except ImportError:
        pass

    def good(sols, Tk: np.ndarray) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
        out = []
        for s in _distinct(sols):
            if np.all(s >= lo - 1e-3 - 1e-9) and np.all(s <= hi + 1e-3 + 1e-9):
                D = robot.fk(s, tip) @ np.linalg.inv(Tk) - np.eye(4)
                if np.abs(D).max() < 1e-9:
                    out.append(s)
        return out

    ours(T[0])
    counts: dict[int, int] = {}
    missed = {p: 0 for p in ["robokin", *peers]}
    contains = {p: 0 for p in ["robokin", *peers]}
    for k in range(args.targets):
        found = {"robokin": good(ours(T[k]), T[k])}
        for p, f in peers.items():
            found[p] = good(f(T[k]), T[k])
        counts[len(found["robokin"])] = counts.get(len(found["robokin"]), 0) + 1
        union = _distinct([s for v in found.values() for s in v])
        for p, v in found.items():
            missed[p] += sum(not _has(v, u) for u in union)
            contains[p] += _has(v, Q[k])
    single = _median_us(ours, list(T[:args.targets]))
    robokin.ik(robot, T[:10], tip=tip, solver="analytic", all_solutions=True, limits=limits)
    t0 = time.perf_counter()
    robokin.ik(robot, T[:args.batch], tip=tip, solver="analytic", all_solutions=True, limits=limits)
    batch = (time.perf_counter() - t0) / args.batch * 1e6
    print(f"{name}: {analyse(cr.chain(None, tip)).family.summary}")
    print(f"  robokin solutions per target: {dict(sorted(counts.items()))}")
    print("  solutions of the union each missed (targets: %d): %s" % (args.targets, missed))
    print(f"  targets whose q each found: {contains}")
    line = f"  time per target [us]: robokin one {single:.0f}, robokin batch of {args.batch} {batch:.0f}"
    for p, f in peers.items():
        us = _median_us(f, list(T[:args.targets]))
        line += f", {p} {us:.0f} (robokin batch / {p}: {batch / us:.2f}x)"
    print(line)



def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=100)
    ap.add_argument("--batch", type=int, default=2000)
    args = ap.parse_args()
    for name, module in SSIK.items():
        _run(name, module, args)

if __name__ == "__main__":
    main()
