"""What a newcomer meets first, measured the way they meet it: commands in fresh processes.

Run: ``python benchmarks/first_contact.py`` (after ``pip install -e .[bench]``).

1. ``robokin ik`` on two published arms (example-robot-data's UR5 and Panda) from an empty compile
   cache (``NUMBA_CACHE_DIR`` a new folder, as a new install, container or CI runner has), then
   again with the cache that run left: wall time of the whole command, for ``auto`` and ``lm``.
2. ``robokin --help`` and a one-link ``robokin fk``, best of 5, beside ``python -c pass``.
3. ``robokin check`` of a folder of published URDFs against urdfdom's ``check_urdf`` run once per
   file, in the same run (the ratio is what to compare across machines).
4. Sustained batch FK through the public API: ``robot.fk(Q)`` of every link for 10,000
   configurations, repeated, against Pinocchio's ``framesForwardKinematics`` in a Python loop.

Targets (issue 16): first ``ik`` <= 3 s, later <= 0.5 s, ``--help`` <= 0.3 s, one-link ``fk``
<= 0.6 s, ``check`` <= 0.3x ``check_urdf``, sustained FK >= 3x the Pinocchio loop.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
ERD = ROOT / "tests" / "corpus" / "example-robot-data"
ARMS = [("ur5", ERD / "ur_description" / "urdf" / "ur5_robot.urdf", "tool0", "0.4 0.2 0.3 3.14159 0 0.5"),
        ("panda", ERD / "panda_description" / "urdf" / "panda.urdf", "panda_link8", "0.4 0.1 0.5 3.14159 0 0")]


def _robokin() -> list[str]:
    exe = shutil.which("robokin")
    return [exe] if exe else [sys.executable, "-m", "robokin"]


def _wall(cmd: list[str], env: dict[str, str] | None = None) -> tuple[float, subprocess.CompletedProcess]:
    start = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return time.perf_counter() - start, out


def _best(cmd: list[str], runs: int = 5) -> float:
    return min(_wall(cmd)[0] for _ in range(runs))


def first_ik() -> None:
    print("robokin ik from an empty compile cache, then again (wall time of the command)")
    for name, path, tip, pose in ARMS:
        for solver in ("auto", "lm"):
            with tempfile.TemporaryDirectory() as cache:
                env = {**os.environ, "NUMBA_CACHE_DIR": cache}
                cmd = [*_robokin(), "ik", str(path), "--tip", tip, "--pose", pose, "--solver", solver]
                first, out = _wall(cmd, env)
                second, _ = _wall(cmd, env)
                third, _ = _wall(cmd, env)
                said = "compiling" in out.stderr
            print(f"  {name:6} {solver:5} first {first:5.2f} s  later {min(second, third):5.2f} s  "
                  f"exit {out.returncode}{'  (said it compiles)' if said else ''}")


def start_up() -> None:
    python = _best([sys.executable, "-c", "pass"])
    helps = _best([*_robokin(), "--help"])
    fk = _best([*_robokin(), "fk", str(ROOT / "robots" / "panda.urdf"), "0", "0", "0", "-1", "0", "1", "0",
                "--link", "panda_link8"])
    print(f"start-up, best of 5: python -c pass {python:.3f} s, robokin --help {helps:.3f} s, "
          f"one-link robokin fk {fk:.3f} s")


def check_folder(folder: Path) -> None:
    files = sorted(folder.rglob("*.urdf"))
    cmd = [*_robokin(), "check", str(folder)]
    _wall(cmd)   # the mesh cache warm, as in any second run
    robokin_s = min(_wall(cmd)[0] for _ in range(3))
    check_urdf = shutil.which("check_urdf")
    if check_urdf is None:
        print(f"check of {len(files)} URDFs: robokin {robokin_s:.2f} s; check_urdf not installed")
        return
    # the cmeel wheel's check_urdf is a Python script that starts the native program; both are timed
    sys.path.insert(0, str(ROOT))
    from tests.references import _native_check_urdf

    peers = [("check_urdf (the wheel's Python launcher)", check_urdf)]
    native = _native_check_urdf(check_urdf)
    if native:
        peers.append(("the native check_urdf program", native))
    for what, exe in peers:
        start = time.perf_counter()
        for f in files:
            subprocess.run([exe, str(f)], capture_output=True)
        peer = time.perf_counter() - start
        print(f"check of {len(files)} URDFs ({folder.relative_to(ROOT)}): robokin {robokin_s:.2f} s, {what} "
              f"once per file {peer:.2f} s: {robokin_s / peer:.2f}x its time")


def sustained_fk(repeats: int = 15) -> None:
    import robokin

    try:
        import pinocchio as pin
    except ImportError:
        pin = None
    for name, path, _, _ in ARMS:
        robot = robokin.load(path)
        lo, hi = robot.compiled.lower, robot.compiled.upper
        Q = np.random.default_rng(0).uniform(np.maximum(lo, -3), np.minimum(hi, 3), (10_000, robot.dof))
        robot.fk(Q)   # the first call loads (or compiles) the kernel
        step = None
        if pin is not None:
            model = pin.buildModelFromUrdf(str(path))
            data = model.createData()
            qs = list(Q) if model.nq == robot.dof else [pin.neutral(model) for _ in range(len(Q))]

            def step(model=model, data=data, qs=qs) -> None:  # type: ignore[no-untyped-def]
                for q in qs:
                    pin.framesForwardKinematics(model, data, q)
        # the two alternate, best of ``repeats`` each (15: on a shared 2-core machine, 5 left the ratio
        # anywhere from 2.1x to 3.6x between runs), so that a busy spell of the machine hits both
        ours, theirs = [], []
        for _ in range(repeats):
            start = time.perf_counter()
            robot.fk(Q)
            ours.append(time.perf_counter() - start)
            if step is not None:
                start = time.perf_counter()
                step()
                theirs.append(time.perf_counter() - start)
        line = f"  {name:6} robot.fk(Q) of every link, 10,000 configurations: {Q.shape[0] / min(ours) / 1e6:.2f} M/s"
        if theirs:
            line += f", Pinocchio loop {Q.shape[0] / min(theirs) / 1e6:.2f} M/s: {min(theirs) / min(ours):.2f}x"
        print(line)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--folder", type=Path, default=ERD, help="folder for the check comparison")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    first_ik()
    start_up()
    check_folder(args.folder)
    print("sustained batch FK through the public API")
    sustained_fk()


if __name__ == "__main__":
    main()
