"""The committed robots/<name>_dh.urdf are what dh2urdf makes of robots/<name>.dh.yaml today."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from robokin.dh import fk_dh
from robokin.dh.urdf_text import urdf_text_from_dh
from robokin.io.dh import read_dh_table

ROBOTS = Path(__file__).resolve().parents[2] / "robots"
TABLES = sorted(ROBOTS.glob("*.dh.yaml"))


#: a number in the generated text (attribute values and the table in the comment)
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
#: the generated numbers go through the C library's sin, cos and atan2, whose last bit may differ from one
#: libm (or one of glibc's FMA variants) to another: a few units in the last place, never a stale table
ULPS = 4


def _same_but_last_bits(committed: str, fresh: str) -> bool:
    """The same text, and every number the same to ULPS units in the last place."""
    if _NUMBER.sub("#", committed) != _NUMBER.sub("#", fresh):
        return False
    a = np.array([float(x) for x in _NUMBER.findall(committed)])
    b = np.array([float(x) for x in _NUMBER.findall(fresh)])
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= ULPS * np.spacing(np.maximum(abs(a), abs(b)))))


@pytest.mark.parametrize("path", TABLES, ids=[p.name for p in TABLES])
def test_generated_urdf_is_up_to_date(path: Path) -> None:
    urdf = path.with_name(path.name.replace(".dh.yaml", "_dh.urdf"))
    assert urdf.exists(), f"run: robokin dh2urdf {path.relative_to(ROBOTS.parent)} -o {urdf.relative_to(ROBOTS.parent)}"
    table = read_dh_table(path)
    fresh = urdf_text_from_dh(table, source_path=str(path))
    assert _same_but_last_bits(urdf.read_text(), fresh), (f"{urdf.name} is stale; regenerate it with: robokin "
                                                          f"dh2urdf robots/{path.name} -o robots/{urdf.name}")


def test_the_comparison_sees_a_changed_number_and_forgives_the_last_bits() -> None:
    text = (ROBOTS / "panda_dh.urdf").read_text()
    assert _same_but_last_bits(text, text)
    nudged = text.replace("1.5707963267948966", repr(math.nextafter(math.pi / 2, 4.0)), 1)
    assert nudged != text and _same_but_last_bits(text, nudged)
    assert not _same_but_last_bits(text, text.replace("0.316", "0.3161", 1)), "a changed table is stale"
    assert not _same_but_last_bits(text, text.replace("panda_joint3", "panda_jointC", 1))


def test_ur5_carries_the_published_parameters() -> None:
    t = read_dh_table(ROBOTS / "ur5.dh.yaml")
    assert [r.d for r in t.rows] == [0.089159, 0, 0, 0.10915, 0.09465, 0.0823]
    assert [r.a for r in t.rows] == [0, -0.425, -0.39225, 0, 0, 0]
    # at q = 0 the UR5 flange is at (-(a2 + a3)... ): x = a2 + a3, y = -(d4 + d6), z = d1 - d5
    T = fk_dh(t, np.zeros(6))
    np.testing.assert_allclose(T[:3, 3], [-0.81725, -0.19145, -0.005491], atol=1e-12)


def test_panda_flange_at_zero_matches_franka() -> None:
    # Franka's zero pose: flange at x = a4 + a5... = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107
    t = read_dh_table(ROBOTS / "panda.dh.yaml")
    T = fk_dh(t, np.zeros(7))
    np.testing.assert_allclose(T[:3, 3], [0.088, 0, 0.926], atol=1e-12)
    np.testing.assert_allclose(T[:3, :3], [[1, 0, 0], [0, -1, 0], [0, 0, -1]], atol=1e-12)
    assert t.rows[3].upper == pytest.approx(-0.0698) and math.isclose(t.rows[1].alpha, -math.pi / 2)
