"""The kernels run two ways (robokin._jit): compiled by numba, or their own source interpreted. A single
target runs interpreted so that it needs no compiled code; the two must give the same answer to the
bit, or which one ran would show in the result."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import robokin
from robokin import _jit

ROOT = Path(__file__).resolve().parents[2]
ERD = ROOT / "tests" / "corpus" / "example-robot-data"
ARMS = {
    "ur5": (ERD / "ur_description" / "urdf" / "ur5_robot.urdf", "tool0"),
    "panda": (ERD / "panda_description" / "urdf" / "panda.urdf", "panda_link8"),
    "kinova": (ERD / "kinova_description" / "robots" / "kinova.urdf", "j2s6s200_end_effector"),
    "puma": (ROOT / "robots" / "puma560.urdf", "flange"),
}


def _robot(name: str) -> robokin.Robot:
    return robokin.load(ARMS[name][0])


def _targets(robot: robokin.Robot, tip: str, n: int, seed: int) -> np.ndarray:
    lo, hi = robot.compiled.lower, robot.compiled.upper
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    return robot.fk(np.random.default_rng(seed).uniform(lo, hi, (n, robot.dof)), link=tip)


def _same(a: robokin.IKResult, b: robokin.IKResult) -> None:
    assert a.success == b.success
    assert np.array_equal(a.q, b.q) and np.array_equal(np.signbit(a.q), np.signbit(b.q))
    assert np.array_equal(a.solutions, b.solutions)
    assert (a.position_error, a.rotation_error) == (b.position_error, b.rotation_error)
    assert (a.iterations, a.restarts, a.reason) == (b.iterations, b.restarts, b.reason)


@pytest.mark.parametrize("arm", sorted(ARMS))
@pytest.mark.parametrize("solver", ["lm", "newton", "analytic"])
def test_interpreted_and_compiled_kernels_give_the_same_bits(arm: str, solver: str) -> None:
    robot, tip = _robot(arm), ARMS[arm][1]
    if solver == "analytic" and robokin.ik(robot, np.eye(4), tip=tip, solver="auto").solver != "analytic":
        pytest.skip(f"{arm} has no closed form")
    for k, T in enumerate(_targets(robot, tip, 3, seed=len(arm))):
        # every solution: 64 attempts or more run to their end, slow interpreted; the time budget
        # must not cut the interpreted run short (that would be another search, not other bits)
        for all_solutions in (False, True) if (k == 0 or solver == "analytic") else (False,):
            kw = dict(tip=tip, solver=solver, all_solutions=all_solutions, timeout=120.0)
            _same(robokin.ik(robot, T, compiled=False, **kw), robokin.ik(robot, T, compiled=True, **kw))


def test_a_search_that_outgrows_its_first_block_ends_as_the_compiled_one() -> None:
    """Unreachable targets run every attempt: interpreted first, then compiled. The attempts are
    the same, so the closest attempt is too."""
    robot, tip = _robot("panda"), ARMS["panda"][1]
    T = np.eye(4)
    T[:3, 3] = [1.5, 0.3, 0.4]   # 1.55 m away: the Panda reaches about 1.2 m
    auto = robokin.ik(robot, T, tip=tip, solver="lm", timeout=30.0)
    compiled = robokin.ik(robot, T, tip=tip, solver="lm", compiled=True, timeout=30.0)
    assert not auto.success and auto.restarts == compiled.restarts == 499
    _same(auto, compiled)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(q=st.lists(st.floats(-6.0, 6.0, allow_nan=False), min_size=6, max_size=6),
       seed=st.lists(st.floats(-6.0, 6.0, allow_nan=False), min_size=6, max_size=6))
def test_random_ur5_targets_and_seeds_give_the_same_bits(q: list[float], seed: list[float]) -> None:
    robot, tip = _robot("ur5"), ARMS["ur5"][1]
    T = robot.fk(np.clip(q, robot.compiled.lower, robot.compiled.upper), link=tip)
    kw = dict(tip=tip, solver="lm", seed=np.clip(seed, robot.compiled.lower, robot.compiled.upper))
    _same(robokin.ik(robot, T, compiled=False, **kw), robokin.ik(robot, T, compiled=True, **kw))


def test_tree_fk_of_a_huge_tree_runs_interpreted_with_the_compiled_bits() -> None:
    from robokin.io.urdf_reader import robot_from_urdf_string
    from robokin.kinematics.fk import kernel_plan

    n = 1200   # above KERNEL_LINKS: FK runs on the tree kernel
    joints = "".join(f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
                     f'<origin xyz="0.01 0 0.002" rpy="0.1 0.2 0.3"/><axis xyz="{i % 3} 1 0"/>'
                     '<limit lower="-3" upper="3" effort="1" velocity="1"/></joint>' for i in range(n))
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    robot = robot_from_urdf_string(f'<robot name="long">{links}{joints}</robot>', None)
    q = np.random.default_rng(3).uniform(-3, 3, robot.dof)
    one = robot.fk(q, link=f"l{n}")   # the interpreted tree_fk_one
    index, needed = kernel_plan(robot.compiled, (robot.compiled.link_index[f"l{n}"],))
    out = np.empty((1, 4, 4))
    _jit.KernelRun(True).call("robokin.kinematics._tree_kernels", "tree_fk_one", q, *robot.compiled.arrays().kernel_args(),
                              index, needed, out)
    assert np.array_equal(one, out[0])


def test_the_result_time_leaves_out_loading(monkeypatch: pytest.MonkeyPatch) -> None:
    """time_s is the solve: a slow load (as numba's first compile is) is not in it."""
    real = _jit.KernelRun._load

    def slow_load(self, module, fn, args):  # type: ignore[no-untyped-def]
        time.sleep(0.3)
        self.load_s += 0.3
        real(self, module, fn, args)

    monkeypatch.setattr(_jit.KernelRun, "_load", slow_load)
    monkeypatch.setattr(_jit, "_ready", set())
    robot, tip = _robot("puma"), ARMS["puma"][1]
    start = time.perf_counter()
    res = robokin.ik(robot, _targets(robot, tip, 1, 0)[0], tip=tip, solver="lm", compiled=True)
    wall = time.perf_counter() - start
    assert res.success and wall > 0.3 and res.time_s < wall - 0.29


_ONE_TARGET = """
import sys, numpy as np, robokin
robot = robokin.load(sys.argv[1])
res = robokin.ik(robot, robot.fk([0.3, -1.0, 1.2, 0.2, 1.4, 0.1], link="tool0"), tip="tool0", solver=sys.argv[2])
assert res.success, res.reason
print("numba" in sys.modules)
"""


@pytest.mark.parametrize("solver", ["lm", "analytic", "auto"])
def test_one_target_in_a_fresh_process_needs_no_compiled_code(tmp_path: Path, solver: str) -> None:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    out = subprocess.run([sys.executable, "-c", _ONE_TARGET, str(ARMS["ur5"][0]), solver], env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False", "numba was imported for one target"
    assert "compiling" not in out.stderr


def _long_chain(path: Path, n: int) -> None:
    joints = "".join(f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
                     f'<origin xyz="0.01 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" '
                     'velocity="1"/></joint>' for i in range(n))
    links = "".join(f'<link name="l{i}"/>' for i in range(n + 1))
    path.write_text(f'<robot name="long">{links}{joints}</robot>')


def test_a_command_that_compiles_from_an_empty_cache_says_so_once(tmp_path: Path) -> None:
    """Batch FK of a 1,001-link tree runs on the compiled tree kernel: from an empty cache the
    command says, once, on stderr, what it compiles; the second run loads it silently."""
    urdf, q = tmp_path / "long.urdf", tmp_path / "q.csv"
    _long_chain(urdf, 1000)
    q.write_text("\n".join(",".join(["0.001"] * 1000) for _ in range(3)) + "\n")
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    cmd = [sys.executable, "-m", "robokin", "fk", str(urdf), "--input", str(q), "--output",
           str(tmp_path / "poses.csv"), "--link", "l1000"]
    first = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
    assert first.returncode == 0, first.stderr
    notices = [line for line in first.stderr.splitlines() if "compiling" in line]
    assert len(notices) == 1, first.stderr
    assert notices[0].startswith("robokin: compiling the FK kernels") and "once per installation" in notices[0]
    again = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
    assert again.returncode == 0 and "compiling" not in again.stderr, again.stderr


_LIBRARY_COMPILE = """
from robokin import _jit
for _ in range(2):
    _jit.KernelRun(True).call("robokin.ik._kernel", "uniform01", 1, 2, 3, 4)
"""


def test_the_library_says_it_compiles_through_logging(tmp_path: Path) -> None:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    first = subprocess.run([sys.executable, "-c", _LIBRARY_COMPILE], env=env, capture_output=True, text=True,
                           timeout=300)
    assert first.returncode == 0, first.stderr
    assert first.stderr.count("compiling the IK kernels with numba: once per installation") == 1, first.stderr
    again = subprocess.run([sys.executable, "-c", _LIBRARY_COMPILE], env=env, capture_output=True, text=True,
                           timeout=300)
    assert again.returncode == 0 and "compiling" not in again.stderr, again.stderr


_FK_BATCH_AFTER_BARRIER = """
import os, sys, time, numpy as np, robokin
from robokin.kinematics import _tree_kernels
robot = robokin.load(sys.argv[1])
Q = np.zeros((4096, robot.dof))   # a batch: the compiled tree kernel (KERNEL_BATCH)
open(sys.argv[2] + "." + str(os.getpid()), "w").close()
while len(os.listdir(os.path.dirname(sys.argv[2]))) < 2:   # released together
    time.sleep(0.005)
robot.fk(Q)
print(sum(_tree_kernels.tree_fk_blocks.stats.cache_misses.values()))
"""


def test_processes_started_together_on_an_empty_cache_compile_a_kernel_once(tmp_path: Path) -> None:
    """Two processes released at the same moment need the same kernel: one compiles it, the other
    waits for the cache and loads it (a miss is a compile, see numba's dispatcher stats)."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    (tmp_path / "barrier").mkdir()
    args = [sys.executable, "-c", _FK_BATCH_AFTER_BARRIER, str(ARMS["panda"][0]), str(tmp_path / "barrier" / "ready")]
    procs = [subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=240) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1] for o in outs]
    assert sorted(int(o[0]) for o in outs) == [0, 1], outs
    notices = [o[1].count("compiling the FK kernels") for o in outs]
    assert notices == [1, 1], "each says once that it compiles, the waiting one too"


def _modules_after_pruning(arms: object, general: object) -> set[str]:
    """The kernel modules _family still refers to once numba has pruned the branches of its None arguments
    (the step before typing, which compiles every function a branch calls)."""
    from numba.core import analysis, ir, types
    from numba.core.compiler import run_frontend

    from robokin.ik.backends.analytic import _kernel

    func_ir = run_frontend(_kernel._family.py_func)
    analysis.dead_branch_prune(func_ir, (arms, general) + (types.int64,) * 11)
    names = {inst.value.name for block in func_ir.blocks.values() for inst in block.body
             if isinstance(inst, ir.Assign) and isinstance(inst.value, ir.Global)}
    return {n for n in names if n.startswith("_")}


def test_a_chain_compiles_only_its_groups_closed_forms() -> None:
    """A UR5 or PUMA batch must not compile the general 6R's eigenvalue solver (two thirds of the compile
    time), nor a general 6R batch the other closed forms: each family reaches the kernel in its group's
    argument, the other None, and numba prunes the None branch before typing."""
    from numba.core import types

    from robokin.ik.backends.analytic.backend import _groups
    from robokin.ik.backends.analytic.detect import GENERAL6R, PARALLEL, PIEPER

    assert _groups(GENERAL6R) == (None, GENERAL6R) and _groups(PIEPER) == (PIEPER, None)
    assert _groups(PARALLEL) == (PARALLEL, None)
    assert _modules_after_pruning(types.int64, types.none) == {"_pieper", "_parallel", "_leg", "_planar"}
    assert _modules_after_pruning(types.none, types.int64) == {"_general"}
