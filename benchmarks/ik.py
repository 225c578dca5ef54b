"""Inverse kinematics, robokin's backends against the solvers people use, on the same targets in one run.

Run: ``python benchmarks/ik.py`` (after ``pip install -e .[bench]``); ``--help`` for options.

For each arm (robots/ and the real arms of tests/corpus/arms.py, or ``PATH:BASE:TIP`` arguments):

1. targets: full 6-D poses T = FK(q) of random in-limit configurations q, and random in-limit
   seeds; every solver gets the same targets and seeds;
2. every answer is verified here, not trusted: within the joint limits (1e-6) and FK(answer) within
   1e-5 m and 1e-4 rad of the target by robokin's FK; a solver that says "solved" for an answer that
   fails this is counted as a *false success*;
3. single-target time per call (median, p95) and sequential throughput; robokin's batch call solves
   all targets in one call.

Peers: TRAC-IK (pytracik, Speed, 5 ms, eps ``TRACIK_EPS``), the Robotics Toolbox's C++ ``ik_LM`` (Chan
damping, 30 iterations, 100 searches, joint limits on), Pinocchio's documented CLIK loop
(damped least squares, ``log6``, DT 0.1, damping 1e-12, 1,000 iterations) with restarts from random
seeds for up to 20 ms, and ikpy (one call from the seed; it has no restarts). A peer that cannot
read the chain (mimic or planar joints, an unknown link) shows ``n/a``.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import robokin
from robokin.ik.verify import residuals

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ROOT / "robots"
POS_TOL, ROT_TOL = 1e-5, 1e-4
#: slack on the limits: TRAC-IK (KDL) keeps limits as float32, so an answer on a limit exceeds it by up to
#: ~5e-9 rad; that is counted as within, not as a false success
LIMIT_SLACK = 1e-6
#: TRAC-IK's eps bounds each component of the twist error (KDL's Equal), so an answer within eps can be
#: sqrt(3) eps away in norm: eps = POS_TOL / sqrt(3) asks it for what the verification checks (with 1e-5,
#: 3 % of its answers were 1.0-1.4e-5 m off and counted as false successes)
TRACIK_EPS = POS_TOL / 3 ** 0.5
#: the Robotics Toolbox stops at E = e^T e / 2 < tol over the 6-D error e: tol = POS_TOL^2 / 2 asks for |e| <= 1e-5
#: (its default-like 1e-10 left answers 1.0-1.4e-5 m off, counted as false successes)
RTB_TOL = POS_TOL ** 2 / 2
DEFAULT_ARMS = [
    ("robots/panda.urdf", None, "panda_link8"),
    ("robots/puma560.urdf", None, "flange"),
    ("robots/ur5_dh.urdf", None, "flange"),
    ("robots/stanford_dh.urdf", None, "tool"),
    ("robots/gripper_arm.urdf", None, "tcp"),
]


@dataclass
class Arm:
    name: str
    path: Path
    robot: Any
    base: str
    tip: str
    variables: np.ndarray            # robot variable index of each chain variable
    lower: np.ndarray                # where configurations are drawn: the limits, or +-pi where there are none
    upper: np.ndarray
    limit_lower: np.ndarray = field(default_factory=lambda: np.zeros(0))   # the limits (-inf/inf: continuous)
    limit_upper: np.ndarray = field(default_factory=lambda: np.zeros(0))
    targets: np.ndarray = field(default_factory=lambda: np.zeros((0, 4, 4)))
    seeds: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))   # (N, n) chain variables


@dataclass
class Row:
    solver: str
    success: float = float("nan")
    false_successes: int = 0
    median_us: float = float("nan")
    p95_us: float = float("nan")
    throughput: float = float("nan")
    note: str = ""


# --- verification ----------------------------------------------------------------------------------


def verified(arm: Arm, x: np.ndarray | None, k: int) -> bool:
    """Whether chain configuration x solves target k: within limits, FK within POS_TOL / ROT_TOL."""
    if x is None or not np.all(np.isfinite(x)):
        return False
    if np.any(x < arm.limit_lower - LIMIT_SLACK) or np.any(x > arm.limit_upper + LIMIT_SLACK):
        return False
    q = np.zeros(arm.robot.dof)
    q[arm.variables] = x
    T = arm.robot.fk(q, link=arm.tip, base=None if arm.base == arm.robot.root else arm.base)
    pos, rot = residuals(T[None], arm.targets[k][None, :3, :3], arm.targets[k][None, :3, 3], np.ones(6))
    return bool(pos[0] <= POS_TOL and rot[0] <= ROT_TOL)


def measure(arm: Arm, name: str, solve: Callable[[int], tuple[np.ndarray | None, bool]], note: str = "") -> Row:
    """Call solve(k) for every target; solve returns (chain configuration or None, claimed success)."""
    times, ok, false = [], 0, 0
    for k in range(len(arm.targets)):
        t = time.perf_counter()
        x, claimed = solve(k)
        times.append(time.perf_counter() - t)
        good = verified(arm, x, k)
        ok += good
        false += bool(claimed and not good)
    us = np.array(times) * 1e6
    return Row(name, ok / len(times), false, float(np.median(us)), float(np.percentile(us, 95)),
               len(times) / float(np.sum(times)), note)


# --- robokin ---------------------------------------------------------------------------------------


def robokin_rows(arm: Arm) -> list[Row]:
    robot, base = arm.robot, None if arm.base == arm.robot.root else arm.base
    rows = []
    seeds_full = np.zeros((len(arm.targets), robot.dof))
    seeds_full[:, arm.variables] = arm.seeds
    for solver in ("lm", "trac", "newton"):
        opts: dict[str, Any] = {"tol_pos": POS_TOL / 2, "tol_rot": ROT_TOL / 2}
        if solver == "newton":
            opts["max_attempts"] = 1
        robokin.ik(robot, arm.targets[0], tip=arm.tip, base=base, solver=solver, **opts)  # load the kernels

        def solve(k: int, solver: str = solver, opts: dict = opts) -> tuple[np.ndarray | None, bool]:
            res = robokin.ik(robot, arm.targets[k], tip=arm.tip, base=base, solver=solver, seed=seeds_full[k], **opts)
            return res.q[arm.variables], res.success

        note = "KDL NR_JL: one attempt from the seed" if solver == "newton" else ""
        rows.append(measure(arm, f"robokin {solver}", solve, note))
    return rows


# --- peers -----------------------------------------------------------------------------------------


def _urdf_text(arm: Arm) -> str:
    from robokin.io.urdf_writer import urdf_from_robot

    r = arm.robot
    return r.source_text if r.source_format == "urdf" and r.source_text else urdf_from_robot(r)


def _chain_joints(arm: Arm) -> list[Any]:
    cr = arm.robot.compiled
    from robokin.kinematics.chain import path_between

    return [cr.links[i].joint for i in path_between(cr, arm.base, arm.tip)]


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    from robokin.kinematics.transforms import quat_xyzw_from_matrix

    x, y, z, w = quat_xyzw_from_matrix(R)
    return np.array([w, x, y, z])


def tracik_row(arm: Arm) -> Row:
    import pytracik

    solver = pytracik.TRAC_IK(arm.base, arm.tip, _urdf_text(arm), 0.005, TRACIK_EPS, pytracik.SolveType.Speed)
    if pytracik.get_num_joints(solver) != len(arm.variables):
        return Row("TRAC-IK (pytracik)", note="n/a: its chain differs (mimic joints?)")

    def solve(k: int) -> tuple[np.ndarray | None, bool]:
        T = arm.targets[k]
        w, x, y, z = _quat_wxyz(T[:3, :3])
        r = pytracik.ik(solver, arm.seeds[k], T[0, 3], T[1, 3], T[2, 3], x, y, z, w)
        return (np.asarray(r[1:]), True) if r[0] >= 0 else (None, False)

    return measure(arm, "TRAC-IK (pytracik)", solve, f"Speed, 5 ms, eps {TRACIK_EPS:.2g}")


def rtb_row(arm: Arm) -> Row:
    import roboticstoolbox as rtb
    from roboticstoolbox.models.URDF.URDFRobot import URDF_file

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        elinks, name, _ = URDF_file(arm.path.resolve())
        r = rtb.Robot(elinks, name=name)
        ets = r.ets(start=arm.base, end=arm.tip)
    if ets.n != len(arm.variables):
        return Row("RTB ik_LM (C++)", note="n/a: its chain differs")

    def solve(k: int) -> tuple[np.ndarray | None, bool]:
        sol = ets.ik_LM(arm.targets[k], q0=arm.seeds[k], ilimit=30, slimit=100, tol=RTB_TOL, joint_limits=True)
        return np.asarray(sol.q), bool(sol.success)

    return measure(arm, "RTB ik_LM (C++)", solve, f"Chan damping, 30 iterations x 100 searches, tol {RTB_TOL:g}")


def pinocchio_row(arm: Arm) -> Row:
    import pinocchio as pin

    joints = _chain_joints(arm)
    if any(j.type not in ("revolute", "prismatic", "fixed") or j.mimic is not None for j in joints):
        return Row("Pinocchio CLIK", note="n/a: continuous, planar or mimic joints in the chain")
    model = pin.buildModelFromXML(_urdf_text(arm))
    data = model.createData()
    tip, base = model.getFrameId(arm.tip), model.getFrameId(arm.base)
    names = [arm.robot.compiled.joint_names[v] for v in arm.variables]
    iq = [model.joints[model.getJointId(n)].idx_q for n in names]
    iv = [model.joints[model.getJointId(n)].idx_v for n in names]
    rng = np.random.default_rng(0)

    def solve(k: int) -> tuple[np.ndarray | None, bool]:
        oMdes = pin.SE3(arm.targets[k])
        q = pin.neutral(model)
        q[iq] = arm.seeds[k]
        deadline = time.perf_counter() + 0.02
        while True:
            for _ in range(1000):
                pin.framesForwardKinematics(model, data, q)
                bMt = data.oMf[base].actInv(data.oMf[tip])
                iMd = bMt.actInv(oMdes)
                err = pin.log6(iMd).vector
                if np.linalg.norm(err[:3]) < POS_TOL / 2 and np.linalg.norm(err[3:]) < ROT_TOL / 2:
                    return q[iq].copy(), True
                J = pin.computeFrameJacobian(model, data, q, tip, pin.LOCAL)
                J -= bMt.inverse().action @ pin.computeFrameJacobian(model, data, q, base, pin.LOCAL)
                J = -pin.Jlog6(iMd.inverse()) @ J[:, iv]
                v = -J.T @ np.linalg.solve(J @ J.T + 1e-12 * np.eye(6), err)
                q[iq] = np.clip(q[iq] + 0.1 * v, arm.lower, arm.upper)
            if time.perf_counter() > deadline:
                return q[iq].copy(), False
            q[iq] = rng.uniform(arm.lower, arm.upper)

    return measure(arm, "Pinocchio CLIK", solve, "documented loop, restarts for 20 ms")


def ikpy_row(arm: Arm) -> Row:
    import ikpy.chain

    joints = _chain_joints(arm)
    if any(j.type not in ("revolute", "prismatic", "fixed", "continuous") or j.mimic is not None for j in joints):
        return Row("ikpy", note="n/a: planar, floating or mimic joints")
    elements = [arm.base]
    for j in joints:
        elements += [j.name, j.child]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        probe = ikpy.chain.Chain.from_urdf_file(str(arm.path), base_elements=elements)
        mask = [link.joint_type != "fixed" for link in probe.links]
        chain = ikpy.chain.Chain.from_urdf_file(str(arm.path), base_elements=elements, active_links_mask=mask)
    slots = [i for i, m in enumerate(mask) if m]
    if len(slots) != len(arm.variables):
        return Row("ikpy", note="n/a: its chain differs")

    def solve(k: int) -> tuple[np.ndarray | None, bool]:
        full = np.zeros(len(chain.links))
        full[slots] = arm.seeds[k]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out = chain.inverse_kinematics(arm.targets[k][:3, 3], arm.targets[k][:3, :3], orientation_mode="all",
                                           initial_position=full)
        return np.asarray(out)[slots], True   # ikpy always returns a configuration

    return measure(arm, "ikpy", solve, "one call from the seed; no restarts")


PEERS = [("pytracik", tracik_row), ("roboticstoolbox", rtb_row), ("pinocchio", pinocchio_row), ("ikpy", ikpy_row)]


# --- the run ---------------------------------------------------------------------------------------


def make_arm(path: str, base: str | None, tip: str, n: int, rng: np.random.Generator) -> Arm:
    p = (ROOT / path) if not os.path.isabs(path) else Path(path)
    robot = robokin.load(p, problems=[])   # tolerant, as the CLI reads published files
    ch = robot.compiled.chain(base, tip)
    lower = np.where(np.isfinite(ch.lower), ch.lower, -np.pi)
    upper = np.where(np.isfinite(ch.upper), ch.upper, np.pi)
    arm = Arm(f"{p.parent.parent.name + '/' if 'corpus' in str(p) else ''}{p.name}:{tip}", p, robot, ch.base, tip,
              ch.variables, lower, upper, np.asarray(ch.lower, float), np.asarray(ch.upper, float))
    X = rng.uniform(lower, upper, (n, len(lower)))
    q = np.zeros((n, robot.dof))
    q[:, ch.variables] = X
    arm.targets = robot.fk(q, link=tip, base=base)
    arm.seeds = rng.uniform(lower, upper, (n, len(lower)))
    return arm


def corpus_arms() -> list[tuple[str, str | None, str]]:
    try:
        sys.path.insert(0, str(ROOT))
        from tests.corpus.arms import ARMS  # type: ignore[import-not-found]
    except ImportError:
        return []
    return [(str(a.path), a.base, a.tip) for a in ARMS]


def _fmt(x: float, spec: str) -> str:
    return "-" if x != x else format(x, spec)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("arms", nargs="*", help="PATH:BASE:TIP (BASE may be empty for the root)")
    ap.add_argument("--targets", type=int, default=300, help="targets per arm (default 300)")
    ap.add_argument("--batch", type=int, default=1000, help="targets in the batch throughput run (default 1000)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-peers", action="store_true")
    args = ap.parse_args()
    specs = [(a.split(":")[0], a.split(":")[1] or None, a.split(":")[2]) for a in args.arms] or \
        DEFAULT_ARMS + corpus_arms()
    print(f"robokin {robokin.__version__}, Python {platform.python_version()}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}; verified at {POS_TOL:g} m, {ROT_TOL:g} rad within limits")
    rng = np.random.default_rng(args.seed)
    summary: dict[str, list[Row]] = {}
    for path, base, tip in specs:
        arm = make_arm(path, base, tip, args.targets, rng)
        rows = robokin_rows(arm)
        batch_arm = make_arm(path, base, tip, args.batch, np.random.default_rng(args.seed + 1))
        rows.append(robokin_batch_row(batch_arm))
        rows.append(robokin_batch_row(batch_arm, "auto"))
        if not args.no_peers:
            for module, row in PEERS:
                try:
                    __import__(module)
                except ImportError:
                    rows.append(Row(module, note="not installed"))
                    continue
                try:
                    rows.append(row(arm))
                except Exception as exc:  # noqa: BLE001 - a peer that cannot read the arm is reported
                    rows.append(Row(module, note=f"n/a: {type(exc).__name__}: {str(exc)[:60]}"))
        summary[arm.name] = rows
        print(f"\n{arm.name}  ({len(arm.variables)} joints, {args.targets} targets; batch {args.batch})")
        print(f"  {'solver':<28} {'success':>8} {'false':>6} {'median us':>10} {'p95 us':>10} {'targets/s':>10}")
        for r in rows:
            print(f"  {r.solver:<28} {_fmt(100 * r.success, '7.2f')}% {r.false_successes:>6} "
                  f"{_fmt(r.median_us, '10.1f')} {_fmt(r.p95_us, '10.1f')} {_fmt(r.throughput, '10.0f')}  {r.note}")
    _goals(summary)


def robokin_batch_row(arm: Arm, solver: str = "lm") -> Row:
    """Every target of the arm in one robokin.ik call."""
    robot, base = arm.robot, None if arm.base == arm.robot.root else arm.base
    seeds_full = np.zeros((len(arm.targets), robot.dof))
    seeds_full[:, arm.variables] = arm.seeds
    opts = {"tol_pos": POS_TOL / 2, "tol_rot": ROT_TOL / 2}
    opts = {**opts, "solver": solver}
    robokin.ik(robot, arm.targets[:2], tip=arm.tip, base=base, seed=seeds_full[:2], **opts)
    best, res = np.inf, None
    for _ in range(3):
        t = time.perf_counter()
        res = robokin.ik(robot, arm.targets, tip=arm.tip, base=base, seed=seeds_full, **opts)
        best = min(best, time.perf_counter() - t)
    good = [verified(arm, res.q[k, arm.variables], k) for k in range(len(arm.targets))]
    false = int(sum(bool(c) and not g for c, g in zip(res.success, good)))
    note = f"{len(arm.targets)} targets in {best * 1e3:.1f} ms"
    if solver == "auto":
        note += f" ({res.solver})"
    return Row(f"robokin {solver}, one batch call", float(np.mean(good)), false, throughput=len(arm.targets) / best,
               note=note)


def _goals(summary: dict[str, list[Row]]) -> None:
    print("\nGoals (issue 9)")
    lm = [(a, next(r for r in rows if r.solver == "robokin lm")) for a, rows in summary.items()]
    trac = {a: next((r for r in rows if r.solver.startswith("TRAC-IK") and r.success == r.success), None)
            for a, rows in summary.items()}
    batch = {a: next(r for r in rows if r.solver.startswith("robokin lm, one batch")) for a, rows in summary.items()}
    overall = statistics.fmean(r.success for _, r in lm)
    print(f"  verified success >= 99.9 % overall (robokin lm): {100 * overall:.2f} %")
    falses = sum(r.false_successes for rows in summary.values() for r in rows if r.solver.startswith("robokin"))
    print(f"  zero false successes (every robokin row): {falses}")
    for a, r in lm:
        t = trac[a]
        if t is None:
            print(f"  {a}: TRAC-IK n/a")
            continue
        print(f"  {a}: success {100 * r.success:.2f} % vs TRAC-IK {100 * t.success:.2f} %; median "
              f"{r.median_us:.0f} us vs {t.median_us:.0f} us ({t.median_us / r.median_us:.1f}x); batch "
              f"{batch[a].throughput:.0f}/s vs TRAC-IK sequential {t.throughput:.0f}/s "
              f"({batch[a].throughput / t.throughput:.1f}x, goal 10x)")


if __name__ == "__main__":
    main()
