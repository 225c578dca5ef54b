"""The analytic backend's sweep of a free joint covers one turn, however wide the limits (issue 22,
item 15): a planar arm whose free joint is limited to +-1e6 rad swept 2e7 values (1.7 GB)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from robokin.ik.backends.analytic.backend import free_values

from ..analysis._measured import run_cli


@pytest.mark.parametrize("lower, upper", [(-1e6, 1e6), (-10.0, 10.0), (-2 * math.pi, 2 * math.pi)])
def test_the_sweep_is_one_turn_at_most(lower: float, upper: float) -> None:
    values = free_values(lower, upper, 0.1, 2 * math.pi)
    assert values[0] == lower and values[-1] - values[0] < 2 * math.pi
    assert len(values) == 63   # 0, 0.1, ..., 6.2: the next would be a copy of the first


def test_a_narrow_range_is_swept_as_before() -> None:
    assert len(free_values(-1.0, 1.0, 0.1, 2 * math.pi)) == 21
    assert len(free_values(-math.inf, math.inf, 0.1)) == 63


def _planar4(tmp_path: Path, limit: float, joints: int = 4) -> Path:
    parts = [f'<robot name="p{joints}">', '<link name="l0"/>']
    for i in range(joints):
        parts.append(f'<link name="l{i + 1}"/><joint name="j{i}" type="revolute"><parent link="l{i}"/>'
                     f'<child link="l{i + 1}"/><origin xyz="{0.0 if i == 0 else 0.3} 0 0"/><axis xyz="0 0 1"/>'
                     f'<limit lower="{-limit}" upper="{limit}" effort="1" velocity="1"/></joint>')
    parts.append(f'<link name="tool"/><joint name="t" type="fixed"><parent link="l{joints}"/><child link="tool"/>'
                 '<origin xyz="0.2 0 0"/></joint></robot>')
    path = tmp_path / f"p{joints}.urdf"
    path.write_text("\n".join(parts))
    return path


def test_a_free_joint_limited_to_a_million_radians(tmp_path: Path) -> None:
    res = run_cli("ik", _planar4(tmp_path, 1e6), "--tip", "tool", "--pose", "0.5 0.3 0 0 0 0.5", "--solver",
                  "analytic", "--all", timeout_s=120)
    assert res.holds(), (res.seconds, res.mb)
    assert res.code in (0, 1) and "internal error" not in res.stderr and "MemoryError" not in res.stderr


def test_a_finer_step_than_the_sweep_allows_is_one_line(tmp_path: Path) -> None:
    res = run_cli("ik", _planar4(tmp_path, 3.0), "--tip", "tool", "--pose", "0.5 0.3 0 0 0 0.5", "--solver",
                  "analytic", "--all", "--free-step", "1e-9")
    assert res.holds()
    assert res.code == 2 and res.stderr.count("\n") == 1 and "free_step" in res.stderr, res.stderr


@pytest.mark.parametrize("limit", [1e3, 1e6])
def test_huge_limits_list_at_most_max_copies_nearest_the_seed(tmp_path: Path, limit: float) -> None:
    """+-1000 rad on three joints admit 10^8 copies of each solution (on four, a 35 TiB MemoryError),
    and +-1e6 rad overflowed the count into 'no solution': the copies listed are capped, nearest the
    seed."""
    import numpy as np

    import robokin
    from robokin.ik.backends.analytic._kernel import MAX_COPIES

    robot = robokin.load(_planar4(tmp_path, limit, joints=3))   # planar 3R: a closed form, no free joint
    T = robot.fk([0.3, -0.4, 0.5], link="tool")
    seed = np.array([100.0, -50.0, 3.0])
    res = robokin.ik(robot, T, tip="tool", solver="analytic", all_solutions=True, seed=seed)
    assert res.success
    assert 0 < len(res.solutions) <= 2 * MAX_COPIES   # two elbow branches, no free joint here
    assert np.all(np.abs(res.solutions) <= limit)
    np.testing.assert_allclose(robot.fk(res.solutions, link="tool"), np.broadcast_to(T, (len(res.solutions), 4, 4)),
                               atol=1e-9)
    # the first joint's copies surround the seed's 100 rad, not the lower limit
    assert np.all(np.abs(res.solutions[:, 0] - 100.0) < 2 * math.pi * MAX_COPIES)
    assert np.min(np.abs(res.solutions[:, 0] - 100.0)) < math.pi


@pytest.mark.parametrize("first, second", [((-130.0, 270.0), (-1e3, 1e3)), ((-100.0, 300.0), (-1e3, 1e3)),
                                           ((-700.0, 700.0), (-1e3, 1e3)), ((-7.0, 12.0), (-1e3, -48.0))])
def test_the_copy_budget_goes_joint_by_joint_nearest_the_seed(tmp_path: Path, first: tuple, second: tuple) -> None:
    """Each solution lists its copies joint by joint, around the copy nearest the seed (the ones nearest
    that copy; of two as near, the lower): the first joint's copies within its limits, at most
    MAX_COPIES of them; each later joint as many as the budget left (MAX_COPIES
    divided by the product of the counts listed before it, at least one). The rule written out here
    independently of the kernel; the first joint's limits give about 64 and 223 copies (a budget left
    of 4 or 3, and of 1). The last case leaves a budget of 85 (256 // 3 copies) to a second joint whose
    upper limit sits 2 rad above the seed's -50: its window is the 85 copies below the limit."""
    import numpy as np

    import robokin
    from robokin.ik.backends.analytic._kernel import MAX_COPIES

    robot = robokin.load(_planar4(tmp_path, 1e3, joints=3))
    T = robot.fk([0.3, -0.4, 0.5], link="tool")
    seed = np.array([70.0, -50.0, 3.0])
    limits = {"j0": first, "j1": second, "j2": (-1e3, 1e3)}
    res = robokin.ik(robot, T, tip="tool", solver="analytic", all_solutions=True, seed=seed, limits=limits)
    two_pi = 2 * math.pi
    base = np.round(np.mod(res.solutions, two_pi), 6)
    postures = np.unique(base, axis=0)
    assert len(postures) == 2   # elbow up and down
    bounds = [first, second, (-1e3, 1e3)]
    for posture in postures:
        rows = res.solutions[(base == posture).all(axis=1)]
        budget, expected_rows = MAX_COPIES, 1
        for v in range(3):
            copies = posture[v] + two_pi * np.arange(-400, 401)
            copies = copies[(copies >= bounds[v][0]) & (copies <= bounds[v][1])]
            listed = min(len(copies), budget)
            budget = max(1, budget // listed)
            expected_rows *= listed
            x0 = copies[np.argmin(np.abs(copies - seed[v]))]   # the copy nearest the seed, then those nearest it
            order = np.lexsort((copies, np.round(np.abs(copies - x0), 9)))   # (a tie: the lower one first)
            nearest = np.sort(copies[order[:listed]])
            np.testing.assert_allclose(np.unique(np.round(rows[:, v], 6)), np.round(nearest, 6), atol=2e-6)
        assert len(rows) == expected_rows
