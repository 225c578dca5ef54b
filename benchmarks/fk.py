"""Forward kinematics, robokin against its peers, on the same robots and the same configurations.

Run: ``python benchmarks/fk.py`` (after ``pip install -e .[bench]``); ``--help`` for options.

For each robot (default: robots/panda.urdf, 7 dof, and robots/puma560.urdf, 6 dof) it
1. checks that every peer computes the same thing: the tip pose of each peer equals robokin's to
   1e-9 on a set of random in-limit configurations (a peer that disagrees is reported, not timed);
2. times one FK call to the tip link (median per-call time over blocks of calls, time.perf_counter),
   cycling through the same 1,000 configurations for every peer;
3. times batched FK of every link for 10,000 configurations: robokin's ``robot.fk(Q)`` against
   Pinocchio's ``framesForwardKinematics`` called in a Python loop (after checking both agree).
It ends with the start-up time of ``robokin --help`` (best of 5) and the project's speed targets.
Peers that are not installed print "not installed" and are skipped.

"x robokin" is (peer time) / (robokin time): above 1, robokin is faster.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import robokin

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
VERIFY_TOL = 1e-9
N_CYCLE = 1000      # configurations cycled through by the single-call timings
N_VERIFY = 50       # configurations on which every peer is checked against robokin

#: real arms with fixed links (flange, end-effector frames), vendored in the test corpus
REAL_ARMS = [str(Path(__file__).resolve().parents[1] / "tests" / "corpus" / "drake-models" / p) for p in
             ("iiwa_description/urdf/iiwa14_no_collision.urdf", "franka_description/urdf/panda_arm.urdf")]

TARGET_SINGLE_US = 15.0
TARGET_BATCH_RATIO = 3.0   # issue 9: the compiled kernel, every link, a real arm with fixed links
TARGET_HELP_S = 0.3


@dataclass
class Peer:
    """One way of computing T_root_tip for one configuration.

    Attributes:
        name: shown in the table.
        call: the timed function, taking the peer's own form of q.
        convert: robokin's q (dof,) -> the peer's form of q (done before timing).
        to_matrix: the peer's result -> a (4, 4) array (for the check only, not timed).
        version: the package version.
    """

    name: str
    call: Callable[[Any], Any]
    convert: Callable[[np.ndarray], Any]
    to_matrix: Callable[[Any], np.ndarray]
    version: str


# --- the peers -----------------------------------------------------------------------------------


def _robokin_peers(robot: Any, tip: str) -> list[Peer]:
    return [Peer("robokin  robot.fk(q, link=tip)", lambda q: robot.fk(q, link=tip),
                 lambda q: q, np.asarray, robokin.__version__)]


def _pinocchio_peers(path: Path, robot: Any, tip: str) -> list[Peer]:
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    fid = model.getFrameId(tip, pin.FrameType.BODY)
    order = _reorder(robot.joint_names, list(model.names)[1:])

    def fk_tip(q: np.ndarray) -> Any:
        pin.forwardKinematics(model, data, q)
        return pin.updateFramePlacement(model, data, fid)

    return [Peer("pinocchio  forwardKinematics + updateFramePlacement", fk_tip,
                 lambda q: np.ascontiguousarray(q[order]), lambda M: M.homogeneous,
                 pin.__version__)]


def _rtb_peers(path: Path, robot: Any, tip: str) -> list[Peer]:
    import roboticstoolbox as rtb
    from roboticstoolbox.models.URDF.URDFRobot import URDF_file

    elinks, name, _ = URDF_file(path.resolve())
    r = rtb.Robot(elinks, name=name)
    ets = r.ets(start=robot.root, end=tip)
    joint_of_child = {j.child: j.name for j in robot.joints}
    by_index = sorted((link.jindex, joint_of_child[link.name]) for link in r.links if link.isjoint)
    order = _reorder(robot.joint_names, [name for _, name in by_index])
    convert = lambda q: np.ascontiguousarray(q[order])  # noqa: E731
    return [
        Peer("roboticstoolbox  robot.fkine(q, end=tip)", lambda q: r.fkine(q, end=tip),
             convert, lambda T: T.A, rtb.__version__),
        Peer("roboticstoolbox  ets.eval(q)  (C++)", ets.eval, convert, np.asarray,
             rtb.__version__),
    ]


def _ikpy_peers(path: Path, robot: Any, tip: str) -> list[Peer]:
    import ikpy
    import ikpy.chain

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        probe = ikpy.chain.Chain.from_urdf_file(str(path), base_elements=[robot.root])
        mask = [link.joint_type != "fixed" for link in probe.links]
        chain = ikpy.chain.Chain.from_urdf_file(str(path), base_elements=[robot.root],
                                                active_links_mask=mask)
    names = [link.name for link in chain.links]
    slots = [names.index(v) for v in robot.joint_names]

    def convert(q: np.ndarray) -> np.ndarray:
        full = np.zeros(len(chain.links))
        full[slots] = q
        return full

    return [Peer("ikpy  chain.forward_kinematics(q)", chain.forward_kinematics, convert,
                 np.asarray, getattr(ikpy, "__version__", "?"))]


def _yourdfpy_peers(path: Path, robot: Any, tip: str) -> list[Peer]:
    import yourdfpy

    u = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False,
                           build_collision_scene_graph=False, load_collision_meshes=False)
    order = _reorder(robot.joint_names, list(u.actuated_joint_names))

    def fk_tip(q: np.ndarray) -> np.ndarray:
        u.update_cfg(q)
        return u.get_transform(frame_to=tip, frame_from=robot.root)

    version = getattr(yourdfpy, "__version__", "?")
    return [Peer("yourdfpy  update_cfg + get_transform", fk_tip,
                 lambda q: np.ascontiguousarray(q[order]), np.asarray, version)]


PEER_FACTORIES: list[tuple[str, Callable[..., list[Peer]]]] = [
    ("pinocchio", _pinocchio_peers),
    ("roboticstoolbox", _rtb_peers),
    ("ikpy", _ikpy_peers),
    ("yourdfpy", _yourdfpy_peers),
]


def _reorder(ours: tuple[str, ...] | list[str], theirs: list[str]) -> np.ndarray:
    """Index array ``order`` with ``q_theirs = q_ours[order]``; the peer must have our joints."""
    missing = set(theirs) ^ set(ours)
    if missing:
        raise ValueError(f"the peer's joint variables differ from robokin's: {sorted(missing)}")
    index = {name: i for i, name in enumerate(ours)}
    return np.array([index[name] for name in theirs], dtype=int)


# --- measuring -----------------------------------------------------------------------------------


class _BlockTimer:
    """Per-call times of ``fn(a)`` in blocks of about 5 ms of calls, cycling through ``args``."""

    def __init__(self, fn: Callable[[Any], Any], args: list[Any]) -> None:
        self.fn, self.args, self.start, self.samples = fn, args, 0, []
        for a in args[:20]:          # warm up caches and lazy compilation
            fn(a)
        t0 = time.perf_counter()
        for a in args[:50]:
            fn(a)
        estimate = (time.perf_counter() - t0) / 50
        self.k = int(min(len(args), max(5, 0.005 / max(estimate, 1e-9))))

    def block(self) -> None:
        block = self.args[self.start:self.start + self.k] or self.args[:self.k]
        self.start = (self.start + self.k) % len(self.args)
        fn = self.fn
        t0 = time.perf_counter()
        for a in block:
            fn(a)
        self.samples.append((time.perf_counter() - t0) / len(block))

    @property
    def median(self) -> float:
        """Median per-call time [s]."""
        return statistics.median(self.samples)


def _interleave_blocks(timers: list[_BlockTimer], budget: float) -> None:
    """One block of each timer in turn, for about ``budget`` [s] per timer (at least 7 rounds),
    so that a change in machine load falls on every peer alike."""
    deadline = time.perf_counter() + budget * len(timers)
    rounds = 0
    while rounds < 7 or (time.perf_counter() < deadline and rounds < 400):
        for timer in timers:
            timer.block()
        rounds += 1


def _interleaved_runs(fns: list[Callable[[], Any]], repeats: int) -> list[float]:
    """Median wall time [s] of each ``fn()``, the functions run in alternation after a warm-up."""
    times: list[list[float]] = [[] for _ in fns]
    for fn in fns:
        fn()
    for _ in range(repeats):
        for fn, out in zip(fns, times):
            t0 = time.perf_counter()
            fn()
            out.append(time.perf_counter() - t0)
    return [statistics.median(t) for t in times]


def _max_error(A: np.ndarray, B: np.ndarray) -> float:
    return float(np.max(np.abs(np.asarray(A) - np.asarray(B))))


def _configurations(robot: Any, n: int, seed: int) -> np.ndarray:
    """n random configurations within robot's joint limits, shape (n, dof)."""
    lo, hi = [], []
    for name in robot.joint_names:
        limit = robot.joint(name).limit
        lower = getattr(limit, "lower", None) if limit is not None else None
        upper = getattr(limit, "upper", None) if limit is not None else None
        if lower is None or upper is None or robot.joint(name).type not in ("revolute", "prismatic"):
            raise SystemExit(f"{robot.name}: joint {name!r} needs position limits for this benchmark")
        lo.append(lower)
        hi.append(upper)
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, len(lo)))


# --- the report ----------------------------------------------------------------------------------


def _bench_robot(path: Path, tip: str | None, n_batch: int, budget: float, seed: int) -> dict:
    robot = robokin.load(str(path), problems=[])   # tolerant, as the CLI reads published files
    tip = tip or robot.link_names[-1]
    Q = _configurations(robot, N_CYCLE, seed)
    print(f"\n{robot.name}: {path.name}, {robot.dof} dof, tip {tip!r}")
    print(f"  {'single FK to the tip':<56}{'per call':>12}{'x robokin':>11}   check vs robokin")

    peers = _robokin_peers(robot, tip)
    unavailable: list[str] = []
    for label, factory in PEER_FACTORIES:
        try:
            peers += factory(path, robot, tip)
        except ImportError:
            unavailable.append(f"  {label:<55}{'not installed':>13}")
        except Exception as exc:  # a peer that cannot read the file is reported, not fatal
            unavailable.append(f"  {label:<55}{'failed':>13}   {type(exc).__name__}: {exc}")

    reference = [robot.fk(q, link=tip) for q in Q[:N_VERIFY]]
    checked: list[tuple[Peer, float, _BlockTimer]] = []
    for peer in peers:
        args = [peer.convert(q) for q in Q]
        err = max(_max_error(peer.to_matrix(peer.call(a)), T) for a, T in zip(args, reference))
        if err > VERIFY_TOL:
            unavailable.append(f"  {peer.name:<56}{'-':>12}{'-':>11}   MISMATCH: max error "
                               f"{err:.2e}, not timed")
            continue
        checked.append((peer, err, _BlockTimer(peer.call, args)))
    _interleave_blocks([timer for _, _, timer in checked], budget)
    results: dict[str, float] = {}
    for peer, err, timer in checked:
        seconds = results[peer.name] = timer.median
        ratio = seconds / results[checked[0][0].name]
        print(f"  {peer.name:<56}{seconds * 1e6:>9.2f} us{ratio:>10.2f}x"
              f"   same pose (max error {err:.1e})  [{peer.version}]")
    for line in unavailable:
        print(line)

    batch = _bench_batched(path, robot, n_batch, budget, seed)
    return {"robot": robot.name, "dof": robot.dof, "single": results, **batch}


def _bench_batched(path: Path, robot: Any, n: int, budget: float, seed: int) -> dict:
    Q = _configurations(robot, n, seed + 1)
    print(f"  {f'batched FK, {n:,} configurations, every link':<56}{'total':>12}{'x robokin':>11}"
          f"   throughput")
    repeats = max(5, min(31, int(budget / 0.01)))
    robokin_row = f"  {'robokin  robot.fk(Q)':<56}"
    try:
        import pinocchio as pin
    except ImportError:
        (t_robokin,) = _interleaved_runs([lambda: robot.fk(Q)], repeats)
        print(f"{robokin_row}{t_robokin * 1e3:>9.2f} ms{1.0:>10.2f}x"
              f"   {n / t_robokin / 1e6:.2f} M configurations/s")
        print(f"  {'pinocchio':<55}{'not installed':>13}")
        return {"batch_robokin_s": t_robokin}
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    try:
        order = _reorder(robot.joint_names, list(model.names)[1:])
    except ValueError as exc:   # e.g. mimic joints, which Pinocchio's q holds and robokin's not
        print(f"  {'pinocchio':<55}{'failed':>13}   {exc}")
        return {}
    rows = [np.ascontiguousarray(q[order]) for q in Q]
    fids = {link: model.getFrameId(link, pin.FrameType.BODY) for link in robot.link_names}
    ours = robot.fk(Q[:200], compiled=False)
    err = 0.0
    for i in range(200):
        pin.framesForwardKinematics(model, data, rows[i])
        err = max(err, *(_max_error(data.oMf[f].homogeneous, ours[link][i]) for link, f in fids.items()))

    def loop() -> None:
        for q in rows:
            pin.framesForwardKinematics(model, data, q)

    name = "pinocchio  framesForwardKinematics, Python loop"
    compiled_row = f"  {'robokin  robot.fk(Q, compiled=True)  (numba kernel)':<56}"
    kernel_err = max(_max_error(T, ours[link][:200]) for link, T in robot.fk(Q[:200], compiled=True).items())
    if err > VERIFY_TOL:
        t_robokin, t_kernel = _interleaved_runs([lambda: robot.fk(Q, compiled=False),
                                                 lambda: robot.fk(Q, compiled=True)], repeats)
        t_pin = None
    else:
        t_robokin, t_kernel, t_pin = _interleaved_runs([lambda: robot.fk(Q, compiled=False),
                                                        lambda: robot.fk(Q, compiled=True), loop], repeats)
    print(f"{robokin_row}{t_robokin * 1e3:>9.2f} ms{1.0:>10.2f}x"
          f"   {n / t_robokin / 1e6:.2f} M configurations/s (generated numpy code)")
    print(f"{compiled_row}{t_kernel * 1e3:>9.2f} ms{t_kernel / t_robokin:>10.2f}x"
          f"   {n / t_kernel / 1e6:.2f} M configurations/s (max difference {kernel_err:.1e})")
    if t_pin is None:
        print(f"  {name:<56}{'-':>12}{'-':>11}   MISMATCH: max error {err:.2e}, not timed")
        return {"batch_robokin_s": t_robokin, "batch_kernel_s": t_kernel}
    print(f"  {name:<56}{t_pin * 1e3:>9.2f} ms{t_pin / t_robokin:>10.2f}x"
          f"   {n / t_pin / 1e6:.2f} M configurations/s (every link equal, max error {err:.1e})")
    return {"batch_robokin_s": t_robokin, "batch_kernel_s": t_kernel, "batch_pinocchio_s": t_pin}


def _help_seconds() -> tuple[float, float]:
    """(best of 5 wall time of ``robokin --help``, of a bare ``python -c pass``) [s]."""
    script = shutil.which("robokin", path=str(Path(sys.executable).parent)) or shutil.which("robokin")
    cmd = [script, "--help"] if script else [sys.executable, "-m", "robokin", "--help"]

    def best(argv: list[str]) -> float:
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            subprocess.run(argv, check=True, capture_output=True)
            times.append(time.perf_counter() - t0)
        return min(times)

    return best(cmd), best([sys.executable, "-c", "pass"])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("robots", nargs="*", default=["panda.urdf", "puma560.urdf", *REAL_ARMS],
                        help="URDF files (names in robots/ or paths); default: panda and puma560 of robots/, "
                             "and real arms with fixed links from tests/corpus (Drake's iiwa 14 and Panda)")
    parser.add_argument("--tip", help="tip link (default: the last link of the tree)")
    parser.add_argument("--batch", type=int, default=10_000, help="configurations in the batch")
    parser.add_argument("--budget", type=float, default=0.4,
                        help="seconds spent timing each measurement (default 0.4)")
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args(argv)

    print(f"robokin {robokin.__version__} FK benchmark: Python {platform.python_version()}, "
          f"numpy {np.__version__}, {platform.machine()} {platform.system()}, "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    reports = []
    for name in args.robots:
        path = Path(name) if Path(name).exists() else ROBOTS / name
        reports.append(_bench_robot(path, args.tip, args.batch, args.budget, args.seed))

    t_help, t_python = _help_seconds()
    print(f"\nrobokin --help: {t_help:.3f} s (best of 5; bare Python start-up {t_python:.3f} s)")

    print("\ntargets")
    for r in reports:
        single = r["single"].get("robokin  robot.fk(q, link=tip)")
        if single is not None and r["dof"] == 7:
            _target(f"single FK, {r['robot']} ({r['dof']} dof) <= {TARGET_SINGLE_US:g} us",
                    single * 1e6 <= TARGET_SINGLE_US, f"{single * 1e6:.2f} us")
        if "batch_pinocchio_s" in r:
            ratio = r["batch_pinocchio_s"] / r["batch_kernel_s"]
            _target(f"batched FK (kernel), {r['robot']}, >= {TARGET_BATCH_RATIO:g}x Pinocchio loop",
                    ratio >= TARGET_BATCH_RATIO, f"{ratio:.2f}x (generated code "
                    f"{r['batch_pinocchio_s'] / r['batch_robokin_s']:.2f}x)")
    _target(f"robokin --help < {TARGET_HELP_S:g} s", t_help < TARGET_HELP_S, f"{t_help:.3f} s")
    return 0


def _target(what: str, ok: bool, value: str) -> None:
    print(f"  {'met ' if ok else 'MISS'}  {what:<52} {value}")


if __name__ == "__main__":
    sys.exit(main())
