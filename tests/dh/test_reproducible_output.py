"""What dh2urdf, urdf2dh and `dh convert` write is the same text on another machine.

"Another machine" is simulated in a child process: numpy's run-time SIMD dispatch switched off
(``NPY_DISABLE_CPU_FEATURES``: the AVX2/AVX-512 kernels of ``arctan2``, ``cos``, ``hypot`` and the
reductions give other last bits than the baseline ones) and OpenBLAS forced to another CPU's
kernels (``OPENBLAS_CORETYPE``). A writer that computes through numpy's linear algebra or its
vectorised transcendental functions gives a different digit there (robots/panda_dh.urdf did, in
the 17th significant digit of one rpy).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"
ERD = ROOT / "tests" / "corpus" / "example-robot-data"
#: URDF chains for urdf2dh: (file, base, tip)
CHAINS = [
    (ERD / "ur_description" / "urdf" / "ur5_robot.urdf", "base_link", "tool0"),
    (ERD / "panda_description" / "urdf" / "panda.urdf", "panda_link0", "panda_link8"),
    (ROBOTS / "puma560.urdf", None, "flange"),
    (ERD / "kinova_description" / "robots" / "kinova.urdf", None, "j2s6s200_end_effector"),
    (ERD / "so_arm_description" / "urdf" / "so101.urdf", None, None),
    (ERD / "xarm_description" / "urdf" / "xarm7.urdf", None, None),
]

_WRITE_ALL = r"""
import json, sys
from pathlib import Path
from robokin.dh.convert import convert_convention
from robokin.dh.from_robot import dh_from_robot
from robokin.dh.urdf_text import urdf_text_from_dh
from robokin.dh.yaml_writer import dh_table_to_yaml
from robokin.io import load
from robokin.io.dh import read_dh_table

tables, chains = json.loads(sys.argv[1])
out = {}
for path in tables:
    t = read_dh_table(path)
    out[path] = urdf_text_from_dh(t, source_path=path, visual=True)
    for to in ("standard", "modified"):
        out[f"{path}:{to}"] = dh_table_to_yaml(convert_convention(t, to), angle_unit="rad")
for path, base, tip in chains:
    robot = load(path)
    for conv in ("standard", "modified"):
        out[f"{path}:{conv}"] = dh_table_to_yaml(dh_from_robot(robot, base, tip, conv), angle_unit="rad")
sys.stdout.write(json.dumps(out))
"""


def _chains() -> list[tuple[str, str, str]]:
    import robokin

    out = []
    for path, base, tip in CHAINS:
        if not path.exists():
            continue
        robot = robokin.load(path)
        tip = tip or max(robot.link_names, key=lambda link: len(robot.compiled.ancestors(robot.compiled.link_names.index(link))))
        out.append((str(path), base or robot.root, tip))
    return out


def _write_all(env: dict[str, str]) -> dict[str, str]:
    tables = [str(p) for p in sorted(ROBOTS.glob("*.dh.yaml"))]
    proc = subprocess.run([sys.executable, "-c", _WRITE_ALL, json.dumps([tables, _chains()])],
                          capture_output=True, text=True, env={**os.environ, **env}, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def _dispatched_features() -> str:
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return " ".join(f for f in __cpu_dispatch__ if __cpu_features__.get(f))


@pytest.mark.skipif(not _dispatched_features(), reason="this CPU has no SIMD level above numpy's baseline")
def test_written_files_do_not_depend_on_simd_or_blas_kernels() -> None:
    here = _write_all({})
    other = _write_all({"NPY_DISABLE_CPU_FEATURES": _dispatched_features(), "OPENBLAS_CORETYPE": "Prescott"})
    assert here.keys() == other.keys() and len(here) >= 3 * 6
    differ = [key for key in here if here[key] != other[key]]
    assert not differ, f"written text depends on the machine: {differ}"


def test_the_simulated_machine_does_change_numpy_results() -> None:
    """The test above can fail: the same numpy expression gives other bits in the child process."""
    if not _dispatched_features():
        pytest.skip("no SIMD level above the baseline")
    script = ("import numpy as np; x = np.linspace(-3, 3, 4001); "
              "print(np.arctan2(np.sin(x), np.cos(x) + 0.5).tobytes().hex())")
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": _dispatched_features()}
    a = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True).stdout
    b = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True, env=env).stdout
    assert a != b
    assert np.allclose(np.frombuffer(bytes.fromhex(a.strip())), np.frombuffer(bytes.fromhex(b.strip())),
                       rtol=0, atol=1e-15)
