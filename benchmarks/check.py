"""``robokin check`` on a folder of 100 descriptions, cold start included, against ``check_urdf``.

Run: ``python benchmarks/check.py`` (``--help`` for options).

It copies the URDFs of robots/ round-robin into a temporary folder until it holds ``--files``
descriptions (default 100), then times, best of ``--repeat`` runs (wall clock, time.perf_counter):

1. ``robokin check --format concise DIR`` as a subprocess: interpreter start, imports, discovery,
   parsing, every default rule, output. This is what CI pays.
2. ``check_urdf FILE`` once per file (it takes one file per call), where it is installed
   (Debian/Ubuntu: ``apt-get install liburdfdom-tools``); otherwise reported as not installed.
3. ``robokin.checks.check_paths(DIR)`` in-process (no start-up), for the per-file cost.

Target: under 5 s for 100 files of typical size.

``--meshes`` measures what meshes cost instead (issue 8): ``robokin check`` over the URDFs of
example-robot-data with their meshes (``pip install example-robot-data``, in the ``bench`` extra;
69 URDFs and 777 mesh files in 6.0.0), as a subprocess, first with an empty mesh cache (cold:
every collision mesh loaded by the mesh worker), then again with the cache it filled (warm).
Target: at most 2 s warm.

``--deep N`` times ``tree``, ``check`` and ``convert`` on a serial chain of N links (default
16,000; issue 7: each under 5 s), each as a subprocess.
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

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
TARGET_S = 5.0
WARM_TARGET_S = 2.0
DEEP_TARGET_S = 5.0


def _best_of(repeat: int, fn) -> float:  # type: ignore[no-untyped-def]
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def _fill(folder: Path, n: int) -> list[Path]:
    sources = sorted(ROBOTS.glob("*.urdf"))
    if not sources:
        sys.exit(f"no URDF in {ROBOTS}")
    out = []
    for i in range(n):
        src = sources[i % len(sources)]
        dst = folder / f"{i:03d}_{src.name}"
        shutil.copy(src, dst)
        out.append(dst)
    return out


def _robokin_cli(folder: Path) -> subprocess.CompletedProcess[bytes]:
    exe = shutil.which("robokin")
    cmd = [exe] if exe else [sys.executable, "-m", "robokin"]
    return subprocess.run([*cmd, "check", "--format", "concise", str(folder)], capture_output=True,
                          env={**os.environ, "GITHUB_ACTIONS": "false"})


def _check_urdf_all(files: list[Path], exe: str) -> int:
    failures = 0
    for f in files:
        failures += subprocess.run([exe, str(f)], capture_output=True).returncode != 0
    return failures


def _robokin(*args: str, env: dict | None = None) -> subprocess.CompletedProcess[bytes]:
    exe = shutil.which("robokin")
    cmd = [exe] if exe else [sys.executable, "-m", "robokin"]
    return subprocess.run([*cmd, *args], capture_output=True,
                          env={**os.environ, "GITHUB_ACTIONS": "false", **(env or {})})


def _timed(fn) -> tuple[float, object]:  # type: ignore[no-untyped-def]
    start = time.perf_counter()
    out = fn()
    return time.perf_counter() - start, out


def _cpu_timed(fn) -> tuple[float, float, object]:  # type: ignore[no-untyped-def]
    """(wall [s], CPU of the child processes [s], result): on a loaded machine the CPU time is
    what an idle one would take, give or take I/O."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall, out = _timed(fn)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, out


def _example_robot_data() -> Path:
    from importlib import metadata

    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError:
        sys.exit("example-robot-data is not installed (pip install -e .[bench])")
    for candidate in ("cmeel.prefix/share/example-robot-data", "share/example-robot-data"):
        share = Path(dist.locate_file(candidate))
        if (share / "robots").is_dir():
            return share
    sys.exit("example-robot-data is installed, but its robots/ folder was not found")


def _meshes(repeat: int) -> None:
    share = _example_robot_data()
    urdfs = sorted((share / "robots").rglob("*.urdf"))
    n_meshes = sum(1 for p in (share / "robots").rglob("*")
                   if p.suffix.lower() in (".stl", ".dae", ".obj", ".ply", ".glb", ".gltf", ".3mf"))
    print(f"example-robot-data: {len(urdfs)} URDFs, {n_meshes} mesh files under {share}")
    args = ("check", "--format", "concise", "--package-path", str(share.parent), str(share / "robots"))
    colds, warms = [], []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory(prefix="robokin-bench-cache-") as cache:
            env = {"ROBOKIN_CACHE_DIR": cache}
            *t_cold, cold = _cpu_timed(lambda env=env: _robokin(*args, env=env))
            *t_warm, warm = _cpu_timed(lambda env=env: _robokin(*args, env=env))
            entries = sum(1 for _ in Path(cache).rglob("*.json"))
        if cold.returncode not in (0, 1) or warm.stdout != cold.stdout:  # type: ignore[union-attr]
            sys.exit("cold and warm runs disagree, or check failed")
        colds.append(t_cold)
        warms.append(t_warm)
    *t_off, _ = _cpu_timed(lambda: _robokin(*args, env={"ROBOKIN_NO_CACHE": "1"}))
    findings = len(cold.stdout.splitlines())  # type: ignore[union-attr]
    cold_t, warm_t = min(colds), min(warms)
    print(f"robokin check, empty cache (cold):  {cold_t[0]:7.3f} s wall {cold_t[1]:7.3f} s CPU   "
          f"{entries} meshes cached, {findings} findings")
    print(f"robokin check, filled cache (warm): {warm_t[0]:7.3f} s wall {warm_t[1]:7.3f} s CPU   "
          "same findings")
    print(f"robokin check, cache off:           {t_off[0]:7.3f} s wall {t_off[1]:7.3f} s CPU")
    verdict = "met" if min(warm_t) <= WARM_TARGET_S else "MISSED"
    print(f"target: warm run at most {WARM_TARGET_S:g} s (wall, or CPU on a loaded machine): {verdict}")


def _deep(n: int) -> None:
    with tempfile.TemporaryDirectory(prefix="robokin-bench-deep-") as tmp:
        path = Path(tmp) / "chain.urdf"
        parts = ['<robot name="chain">', '<link name="l0"/>']
        for i in range(1, n):
            parts.append(f'<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" '
                         f'ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>')
            parts.append(f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
                         '<origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>'
                         '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')
        path.write_text("\n".join([*parts, "</robot>"]))
        print(f"a serial chain of {n} links ({path.stat().st_size / 1e6:.1f} MB)")
        for args in (("tree", str(path)), ("check", "--format", "concise", str(path)),
                     ("convert", str(path), "-o", str(Path(tmp) / "out.urdf"))):
            t, cpu, proc = _cpu_timed(lambda args=args: _robokin(*args))
            verdict = "met" if min(t, cpu) < DEEP_TARGET_S else "MISSED"
            print(f"robokin {args[0]:8s} {t:7.3f} s wall {cpu:7.3f} s CPU   exit "  # type: ignore[union-attr]
                  f"{proc.returncode}   (target {DEEP_TARGET_S:g} s: {verdict})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--files", type=int, default=100, help="descriptions in the folder (default 100)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per measurement; the best counts")
    parser.add_argument("--meshes", action="store_true",
                        help="cold and warm mesh cache on example-robot-data instead")
    parser.add_argument("--deep", type=int, nargs="?", const=16_000, default=None, metavar="N",
                        help="tree, check and convert on an N-link chain instead (default 16000)")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    if args.meshes:
        _meshes(args.repeat)
        return
    if args.deep is not None:
        _deep(args.deep)
        return

    with tempfile.TemporaryDirectory(prefix="robokin-bench-") as tmp:
        folder = Path(tmp)
        files = _fill(folder, args.files)
        size_kb = sum(f.stat().st_size for f in files) / len(files) / 1024
        print(f"{len(files)} files copied from {ROBOTS.name}/ ({len(set(f.name[4:] for f in files))} "
              f"distinct robots, mean {size_kb:.1f} KiB)")

        proc = _robokin_cli(folder)
        if proc.returncode not in (0, 1):
            sys.exit(f"robokin check failed (exit {proc.returncode}): {proc.stderr.decode()[:500]}")
        findings = len(proc.stdout.splitlines())
        t_cli = _best_of(args.repeat, lambda: _robokin_cli(folder))
        print(f"robokin check DIR (subprocess, cold start): {t_cli:7.3f} s   "
              f"{t_cli / len(files) * 1e3:6.1f} ms/file   exit {proc.returncode}, {findings} findings")

        from robokin.checks import check_paths

        check_paths([folder])  # warm the imports once
        t_lib = _best_of(args.repeat, lambda: check_paths([folder]))
        print(f"check_paths(DIR) (in-process, warm):        {t_lib:7.3f} s   "
              f"{t_lib / len(files) * 1e3:6.1f} ms/file")

        exe = shutil.which("check_urdf")
        if exe is None:
            print("check_urdf: not installed (apt-get install liburdfdom-tools)")
        else:
            failed = _check_urdf_all(files, exe)
            t_ref = _best_of(args.repeat, lambda: _check_urdf_all(files, exe))
            print(f"check_urdf x {len(files)} (one process per file):  {t_ref:7.3f} s   "
                  f"{t_ref / len(files) * 1e3:6.1f} ms/file   {failed} files rejected")
            print(f"ratio robokin / check_urdf: {t_cli / t_ref:.2f}")
        verdict = "met" if t_cli < TARGET_S else "MISSED"
        print(f"target: {len(files)} files in under {TARGET_S:g} s, cold start included: {verdict}")


if __name__ == "__main__":
    main()
