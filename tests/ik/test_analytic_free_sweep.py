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


def _planar4(tmp_path: Path, limit: float) -> Path:
    parts = ['<robot name="p4">', '<link name="l0"/>']
    for i in range(4):
        parts.append(f'<link name="l{i + 1}"/><joint name="j{i}" type="revolute"><parent link="l{i}"/>'
                     f'<child link="l{i + 1}"/><origin xyz="{0.0 if i == 0 else 0.3} 0 0"/><axis xyz="0 0 1"/>'
                     f'<limit lower="{-limit}" upper="{limit}" effort="1" velocity="1"/></joint>')
    parts.append('<link name="tool"/><joint name="t" type="fixed"><parent link="l4"/><child link="tool"/>'
                 '<origin xyz="0.2 0 0"/></joint></robot>')
    path = tmp_path / "p4.urdf"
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
