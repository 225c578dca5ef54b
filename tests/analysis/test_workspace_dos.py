"""robokin workspace and plot on hostile input (issue 22, items 14 and 19), each run measured in its
own process: a 16,000-link chain and absurd option values end within 30 s and 1.5 GB, with an
answer or one clear line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.cli.conftest import ROBOTS

from ._measured import run_cli


@pytest.fixture(scope="module")
def long_chain(tmp_path_factory) -> Path:  # type: ignore[no-untyped-def]
    """A 16,000-link serial chain (3.5 MB), alternating z and y axes 1 mm apart."""
    parts = ['<robot name="c">', '<link name="l0"/>']
    for i in range(16_000):
        axis = "0 0 1" if i % 2 == 0 else "0 1 0"
        parts.append(f'<link name="l{i + 1}"/><joint name="j{i}" type="revolute"><parent link="l{i}"/>'
                     f'<child link="l{i + 1}"/><origin xyz="0 0 0.001"/><axis xyz="{axis}"/>'
                     '<limit lower="-3" upper="3" effort="1" velocity="1"/></joint>')
    path = tmp_path_factory.mktemp("long") / "chain16k.urdf"
    path.write_text("\n".join([*parts, "</robot>"]))
    return path


def test_workspace_of_a_16000_link_chain(long_chain: Path) -> None:
    """It raised MemoryError at 2.5 GB: (65,536, 16,000) configuration chunks and Jacobians."""
    res = run_cli("workspace", long_chain, "--tip", "l16000", "--format", "json")
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert 1_000 <= doc["samples"] < 1_000_000
    assert 0.1 < doc["reach"]["max"] <= 16.0   # at most 16,000 x 1 mm


def test_plot_of_a_16000_link_chain(long_chain: Path, tmp_path: Path) -> None:
    """58 s: a matplotlib line per segment."""
    res = run_cli("plot", long_chain, "-o", tmp_path / "chain.png")
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 0, res.stderr
    assert (tmp_path / "chain.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("args, words", [
    (["--samples", "1e15"], "--samples 1e+15 is more than robokin samples: at most 1e+10"),
    (["--dexterous", "--orientations", "10000000"], "--orientations 10,000,000 is more than the map can use"),
    (["--dexterous", "--ik-attempts", "100000000"], "--ik-attempts 100,000,000 is more than the map can use"),
    (["--workers", "100000"], "--workers 100,000 is more than this machine holds: at most"),
])
def test_absurd_counts_are_one_line(args: list[str], words: str) -> None:
    """--samples 1e15 built every task up front (MemoryError); -k 1e7 built 1e7 orientations and their
    targets (MemoryError); --workers had no maximum."""
    res = run_cli("workspace", ROBOTS / "planar3r.urdf", "--tip", "tool", *args)
    assert res.holds(), (res.seconds, res.mb)
    assert res.code == 2 and res.stderr.count("\n") == 1 and words in res.stderr, res.stderr
