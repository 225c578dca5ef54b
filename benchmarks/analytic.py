"""Analytic IK: robokin's closed forms against the numeric backends, Pinocchio's FK and EAIK/ur_analytic_ik.

Run: ``python benchmarks/analytic.py`` (after ``pip install -e .[bench]``); ``--help`` for options.

For the PUMA 560 and the UR5 of robots/ (their DH tables, tip ``flange``; Pinocchio reads the URDFs
dh2urdf wrote from the same tables) with the joint limits cut to one turn ([-pi, pi]) so that every
solver counts the same solutions (8 branches at most, no 2 pi copies), it

1. checks: every analytic solution of 200 random reachable targets reaches its target (robokin's
   verification, and Pinocchio's FK to 1e-10); EAIK and ur_analytic_ik, where installed, find the same
   solutions (each of theirs, wrapped into [-pi, pi], is one of ours and the counts agree);
2. times one target, every solution, verified: ``robokin.ik(robot, T, solver="analytic",
   all_solutions=True)`` (median over the targets), and its parts: building the problem, the backend
   (the compiled kernels), the shared verification and result; beside it one ``lm`` solve (one solution),
   EAIK's ``IK(T)``, ur_analytic_ik's ``inverse_kinematics(T)`` and one Pinocchio FK call;
3. times a batch of N targets (default 10,000), every solution: the backend's kernels alone and the
   whole ``robokin.ik`` call (verification included); against Pinocchio's FK of the same chain in a
   Python loop, ``lm`` on a subset (one solution per target), EAIK's ``IK_batched`` (2 threads) and
   ur_analytic_ik in a loop.

Throughputs are targets per second (best of a few runs); "x FK loop" is a throughput divided by that of
Pinocchio's FK loop. Timings on a shared machine vary by tens of percent.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

import robokin
from robokin.ik import build_problem
from robokin.ik.backends.analytic import AnalyticBackend
from robokin.ik.solve import assemble, select_backend

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
CASES = [("puma560", "puma560.dh.yaml", "puma560_dh.urdf"), ("ur5", "ur5.dh.yaml", "ur5_dh.urdf")]
TIP = "flange"
TARGET_SINGLE_US = 50.0
TARGET_BATCH_RATIO = 0.5


def _best(fn, repeats: int = 5) -> float:  # type: ignore[no-untyped-def]
    """Best wall time [s] of fn() over repeats."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _per_call(fn, items: list, budget: float) -> float:  # type: ignore[no-untyped-def]
    """Median time per call [s] of fn(item), cycling through items in blocks for about ``budget`` s."""
    for item in items[:5]:
        fn(item)
    samples = []
    deadline = time.perf_counter() + budget
    k = 0
    while time.perf_counter() < deadline or len(samples) < 5:
        block = [items[(k + j) % len(items)] for j in range(20)]
        k += 20
        t0 = time.perf_counter()
        for item in block:
            fn(item)
        samples.append((time.perf_counter() - t0) / len(block))
    return statistics.median(samples)


def _pin(urdf: Path):  # type: ignore[no-untyped-def]
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    fid = model.getFrameId(TIP)

    def fk(q: np.ndarray) -> np.ndarray:
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, fid)
        return data.oMf[fid]

    return pin, model, fk


def _eaik(table_path: Path):  # type: ignore[no-untyped-def]
    try:
        import yaml
        from eaik.IK_DH import DhRobot
    except ImportError:
        return None
    table = yaml.safe_load(table_path.read_text())
    deg = (table.get("units") or {}).get("angle") == "deg"
    rows = table["joints"]
    alpha = np.array([math.radians(r["alpha"]) if deg else r["alpha"] for r in rows])
    return DhRobot(alpha, np.array([float(r["a"]) for r in rows]), np.array([float(r["d"]) for r in rows]))


def _ur_analytic(name: str):  # type: ignore[no-untyped-def]
    try:
        import ur_analytic_ik
    except ImportError:
        return None
    return getattr(ur_analytic_ik, name, None)


def _wrap(q: np.ndarray) -> np.ndarray:
    return (np.asarray(q) + math.pi) % (2 * math.pi) - math.pi


def _same_sets(ours: np.ndarray, theirs: np.ndarray) -> bool:
    theirs = _wrap(theirs)
    if len(ours) != len(theirs):
        return False
    return all(np.abs(_wrap(ours - t)).max(axis=1).min() < 1e-6 for t in theirs)


def run_case(label: str, table: str, urdf: str, n_batch: int, budget: float, seed: int) -> dict:
    robot = robokin.load(ROBOTS / table)
    names = robot.joint_names
    limits = {n: (-math.pi, math.pi) for n in names}
    rng = np.random.default_rng(seed)
    lo = np.maximum(robot.compiled.lower, -math.pi)
    hi = np.minimum(robot.compiled.upper, math.pi)
    Q = rng.uniform(lo, hi, (n_batch, robot.dof))
    T = robot.fk(Q, link=TIP)
    pin, model, pin_fk = _pin(ROBOTS / urdf)
    out: dict = {"robot": label}
    print(f"\n== {label}: {table} (tip {TIP}), limits cut to [-pi, pi]")

    # 1. the answers
    n_check = 200
    res = robokin.ik(robot, T[:n_check], tip=TIP, solver="analytic", all_solutions=True, limits=limits)
    counts = res.valid.sum(axis=1)
    worst = 0.0
    for i in range(n_check):
        for q in res.solutions[i][res.valid[i]]:
            M = pin_fk(q)
            worst = max(worst, float(np.abs(M.homogeneous - T[i]).max()))
    print(f"  check: {res.success.mean():.0%} of {n_check} targets solved, {counts.mean():.2f} solutions per target "
          f"(min {counts.min()}, max {counts.max()}); worst |FK_pinocchio(q) - T| {worst:.1e}")
    out["solutions_per_target"] = float(counts.mean())
    peers_ik = {}
    eaik = _eaik(ROBOTS / table)
    if eaik is not None:
        if np.abs(eaik.fwdKin(Q[0]) - T[0]).max() > 1e-9:
            print("  EAIK: its DH frames differ from the table's: skipped")
            eaik = None
        else:
            agree = 0
            for i in range(n_check):
                sol = eaik.IK(T[i])
                theirs = np.array(sol.Q)[~np.array(sol.is_LS)] if sol.num_solutions() else np.zeros((0, 6))
                agree += _same_sets(res.solutions[i][res.valid[i]], theirs)
            print(f"  EAIK {_version('eaik')}: the same solutions for {agree} of {n_check} targets")
            peers_ik["EAIK IK"] = eaik
    ur = _ur_analytic(label) if label.startswith("ur") else None
    if ur is not None:
        agree = sum(_same_sets(res.solutions[i][res.valid[i]], np.array(ur.inverse_kinematics(T[i])).reshape(-1, 6))
                    for i in range(n_check))
        print(f"  ur_analytic_ik {_version('ur_analytic_ik')}: the same solutions for {agree} of {n_check} targets")

    # 2. one target
    targets = [T[i] for i in range(min(1000, n_batch))]
    backend = AnalyticBackend()

    def whole(Ti: np.ndarray) -> None:
        robokin.ik(robot, Ti, tip=TIP, solver="analytic", all_solutions=True, limits=limits)

    problems = [build_problem(robot, Ti, tip=TIP, all_solutions=True, limits=limits) for Ti in targets[:200]]
    cands = [backend.solve(p) for p in problems]
    pairs = list(zip(problems, cands))
    single = {
        "robokin.ik analytic, all solutions": _per_call(whole, targets, budget),
        "  build_problem": _per_call(lambda Ti: build_problem(robot, Ti, tip=TIP, all_solutions=True, limits=limits),
                                     targets, budget),
        "  select_backend (applies)": _per_call(lambda p: select_backend("analytic", p), problems, budget),
        "  backend.solve (kernels)": _per_call(backend.solve, problems, budget),
        "  assemble (verification, result)": _per_call(lambda pc: assemble(pc[0], pc[1], "analytic", 0.0), pairs,
                                                       budget),
        "robokin.ik lm (one solution)": _per_call(lambda Ti: robokin.ik(robot, Ti, tip=TIP, solver="lm", limits=limits),
                                                  targets[:100], budget),
        "Pinocchio FK, one call": _per_call(pin_fk, list(Q[:1000]), budget),
    }
    if eaik is not None:
        single["EAIK IK(T)"] = _per_call(eaik.IK, targets, budget)
    if ur is not None:
        single["ur_analytic_ik inverse_kinematics(T)"] = _per_call(ur.inverse_kinematics, targets, budget)
    print("  one target:")
    for k, v in single.items():
        print(f"    {k:<40} {v * 1e6:10.1f} us")
    out["single_us"] = single["robokin.ik analytic, all solutions"] * 1e6
    out["kernel_single_us"] = single["  backend.solve (kernels)"] * 1e6

    # 3. a batch
    big = build_problem(robot, T, tip=TIP, all_solutions=True, limits=limits)
    backend.solve(big)
    rates = {
        "analytic backend (kernels)": n_batch / _best(lambda: backend.solve(big), 3),
        "robokin.ik analytic (verified)": n_batch / _best(lambda: robokin.ik(robot, T, tip=TIP, solver="analytic",
                                                                           all_solutions=True, limits=limits), 1),
    }
    n_lm = min(1000, n_batch)
    rates["robokin.ik lm (one solution)"] = n_lm / _best(lambda: robokin.ik(robot, T[:n_lm], tip=TIP, solver="lm",
                                                                          limits=limits), 1)
    rates["Pinocchio FK loop"] = n_batch / _best(lambda: [pin_fk(q) for q in Q], 3)
    if eaik is not None:
        poses = [T[i] for i in range(n_batch)]
        rates["EAIK IK_batched (2 threads)"] = n_batch / _best(lambda: eaik.IK_batched(poses, 2), 3)
    if ur is not None:
        rates["ur_analytic_ik loop"] = n_batch / _best(lambda: [ur.inverse_kinematics(t) for t in T], 3)
    fk_rate = rates["Pinocchio FK loop"]
    print(f"  batch of {n_batch} targets, every solution:")
    for k, v in rates.items():
        print(f"    {k:<40} {v / 1e3:10.1f} k targets/s   {v / fk_rate:6.2f} x FK loop")
    out["kernel_ratio"] = rates["analytic backend (kernels)"] / fk_rate
    out["verified_ratio"] = rates["robokin.ik analytic (verified)"] / fk_rate
    return out


def _version(module: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(module.replace("_", "-"))
    except PackageNotFoundError:
        return "?"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--batch", type=int, default=10_000, help="targets in the batch (default 10,000)")
    parser.add_argument("--budget", type=float, default=0.4, help="seconds per single-target timing")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    import numba

    print(f"robokin {robokin.__version__}, numba {numba.__version__} ({numba.get_num_threads()} threads), "
          f"python {platform.python_version()}, {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}")
    results = [run_case(*case, args.batch, args.budget, args.seed) for case in CASES]
    print("\n== goals")
    for r in results:
        print(f"  {r['robot']}: one target, all solutions, verified {r['single_us']:.0f} us (goal < "
              f"{TARGET_SINGLE_US:.0f}; kernels {r['kernel_single_us']:.0f} us); batch {r['kernel_ratio']:.2f} x "
              f"Pinocchio's FK loop for the kernels, {r['verified_ratio']:.3f} x verified (goal >= "
              f"{TARGET_BATCH_RATIO})")


if __name__ == "__main__":
    main()
