"""IN03's absolute floor for numerically zero tensors, and the IN rules that defer to it."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.checks import check
from robokin.checks.rules._util import INERTIA_ZERO_FLOOR, is_zero_inertia


def _link(tmp_path, entries: dict[str, float]):
    attrs = " ".join(f'{k}="{entries.get(k, 0.0)!r}"' for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"))
    path = tmp_path / "l.urdf"
    path.write_text(f'<robot name="r"><link name="head"><inertial><mass value="1.34"/><inertia {attrs}/>'
                    f'</inertial></link></robot>')
    return path


def _codes(path):
    return sorted({d.code for d in check(path, select=["IN01", "IN02", "IN03", "IN04"])})


@pytest.mark.parametrize("entries", [{"ixy": 2.4e-35}, {"ixx": 1e-20, "iyz": -3e-19}, {"izz": INERTIA_ZERO_FLOOR},
                                     {"ixx": -INERTIA_ZERO_FLOOR / 2, "iyy": INERTIA_ZERO_FLOOR / 2}])
def test_noise_tensors_are_zero_not_ill_conditioned_or_indefinite(tmp_path, entries):
    assert _codes(_link(tmp_path, entries)) == ["IN03"]


@pytest.mark.parametrize("entries, expected", [
    ({"izz": 2 * INERTIA_ZERO_FLOOR}, ["IN01", "IN04"]),               # just above: a (tiny) rod, not noise
    ({"ixx": 1e-9, "iyy": 1e-9, "izz": 1e-9}, []),                       # a deliberate small placeholder
    ({"ixx": 1.5 * INERTIA_ZERO_FLOOR, "iyy": 1.5 * INERTIA_ZERO_FLOOR,  # just above on every axis
      "izz": 1.5 * INERTIA_ZERO_FLOOR}, []),
])
def test_just_above_the_floor_is_a_tensor(tmp_path, entries, expected):
    assert _codes(_link(tmp_path, entries)) == expected


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-1e-3, 1e-3, allow_nan=False), min_size=6, max_size=6), st.floats(1e-16, 1e3))
def test_is_zero_matches_the_spectral_norm(values, scale):
    xx, xy, xz, yy, yz, zz = (v * scale for v in values)
    I = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    spectral = np.max(np.abs(np.linalg.eigvalsh(I)))
    assert is_zero_inertia(I) == (spectral <= INERTIA_ZERO_FLOOR)
