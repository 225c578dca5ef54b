"""robokin diff on hostile pairs (issue 22, item 13), each run measured in its own process: long chains
and chains whose axis signs differ end within 30 s and 1.5 GB, with the right answer."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

from ._measured import run_cli


def _chain(n: int, axes: tuple[str, ...], flips: set[int] = frozenset(), step: str = "0 0 0",  # type: ignore[assignment]
           rpy: dict[int, str] | None = None, steps: dict[int, str] | None = None) -> str:
    """A serial chain l0 -> ln of revolute joints j0..j(n-1), joint i about axes[i % len(axes)]
    (negated where i is in ``flips``), each origin ``step`` (or steps[i]) from the last, turned by rpy[i]."""
    parts = ['<robot name="c">', '<link name="l0"/>']
    for i in range(n):
        axis = axes[i % len(axes)]
        if i in flips:
            axis = " ".join(repr(-float(v) + 0.0) for v in axis.split())
        parts.append(f'<link name="l{i + 1}"/><joint name="j{i}" type="revolute"><parent link="l{i}"/>'
                     f'<child link="l{i + 1}"/><origin xyz="{(steps or {}).get(i, step)}" rpy="{(rpy or {}).get(i, "0 0 0")}"/>'
                     f'<axis xyz="{axis}"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>')
    return "\n".join([*parts, "</robot>"])


def _pair(tmp_path: Path, a: str, b: str) -> tuple[Path, Path]:
    (tmp_path / "a.urdf").write_text(a)
    (tmp_path / "b.urdf").write_text(b)
    return tmp_path / "a.urdf", tmp_path / "b.urdf"


def test_22_joints_whose_axis_signs_differ(tmp_path: Path) -> None:
    """Consecutive axes perpendicular and meeting: the invariants leave every relative sign free
    (2^22 sign vectors, which the old code built before truncating them: 92 s, 1.47 GB)."""
    axes = ("0 0 1", "0 1 0")
    a, b = _pair(tmp_path, _chain(22, axes), _chain(22, axes, flips=set(range(1, 22, 2))))
    assert len(a.read_bytes()) < 5000
    res = run_cli("diff", a, b, "--format", "json")
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 1, res.stderr
    doc = json.loads(res.stdout)
    assert doc["fk_error"]["raw"]["rotation"] > 3
    assert doc["fk_error"]["after"]["position"] <= 1e-9 and doc["fk_error"]["after"]["rotation"] <= 1e-9


def test_22_joints_with_random_flips_and_a_moved_zero_are_explained(tmp_path: Path) -> None:
    rng = random.Random(1)
    flips = {i for i in range(22) if rng.random() < 0.5}
    axes = ("0 0 1", "0 1 0", "1 0 0")
    # j11's origin turned about y: the frame j10 (about y) turns, so j10's zero moves by 0.3 rad
    a, b = _pair(tmp_path, _chain(22, axes), _chain(22, axes, flips=flips, rpy={11: "0 0.3 0"}))
    res = run_cli("diff", a, b, "--format", "json")
    assert res.holds(), (res.seconds, res.mb)
    doc = json.loads(res.stdout)
    assert doc["fk_error"]["after"]["position"] <= 1e-9 and doc["fk_error"]["after"]["rotation"] <= 1e-9
    moved = [f for f in doc["findings"] if f["kind"] == "zero_offset"]
    assert [(f["joint_b"], round(f["offset"] * f["sign"], 12)) for f in moved] == [("j10", -0.3)]


def test_1000_links_default_tips(tmp_path: Path) -> None:
    """The default tips were found in quadratic time (57 s)."""
    text = _chain(1000, ("0 0 1", "0 1 0"), step="0 0 0.01")
    a, b = _pair(tmp_path, text, text)
    res = run_cli("diff", a, b)
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 0 and "chain l0 -> l1000" in res.stdout and "the same" in res.stdout


def test_1000_links_with_a_tip_and_flipped_axes(tmp_path: Path) -> None:
    """With --tip the fit ended in a 2.9 GiB MemoryError; now the flips are read from the axes."""
    axes = ("0 0 1", "0 1 0")
    flips = set(range(1, 1000, 2))
    a, b = _pair(tmp_path, _chain(1000, axes, step="0 0 0.01"), _chain(1000, axes, flips=flips, step="0 0 0.01"))
    res = run_cli("diff", a, b, "--tip", "l1000", "--format", "json")
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 1
    doc = json.loads(res.stdout)
    flipped = {f["joint_b"] for f in doc["findings"] if f["kind"] == "axis_sign"}
    assert flipped == {f"j{i}" for i in flips}
    assert doc["fk_error"]["after"]["position"] <= 1e-9


def test_1000_links_whose_geometry_differs_name_the_parameter(tmp_path: Path) -> None:
    """j500 (about z) placed 2 cm instead of 1 cm along z from j499 (about y): the offset along j500's
    axis, from where j499's axis meets it to where j501's leaves it, is 3 cm instead of 2."""
    axes = ("0 0 1", "0 1 0")
    a, b = _pair(tmp_path, _chain(1000, axes, step="0 0 0.01"),
                 _chain(1000, axes, step="0 0 0.01", steps={500: "0 0 0.02"}))
    res = run_cli("diff", a, b, "--tip", "l1000", "--format", "json")
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 1
    doc = json.loads(res.stdout)
    (found,) = [f for f in doc["findings"] if f["kind"] == "parameter"]
    assert (found["parameter"], found["row"], found["joint_a"]) == ("d", 501, "j500")
    assert abs(found["a"]) == pytest.approx(0.02) and abs(found["b"]) == pytest.approx(0.03)
