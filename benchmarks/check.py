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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--files", type=int, default=100, help="descriptions in the folder (default 100)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per measurement; the best counts")
    args = parser.parse_args()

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
