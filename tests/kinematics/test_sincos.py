"""The block sin/cos of the compiled FK kernel against libm: within 4.5e-16 everywhere it is used."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.kinematics._sincos import SINCOS_LIMIT, sincos_block


def _block(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    c, s = np.empty_like(x), np.empty_like(x)
    sincos_block(x, c, s, len(x))
    return c, s


def test_dense_grid_and_the_quadrant_boundaries() -> None:
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.uniform(-7, 7, 200_000), rng.uniform(-SINCOS_LIMIT, SINCOS_LIMIT, 50_000),
                        np.arange(-400, 401) * np.pi / 4, np.nextafter(np.arange(-64, 65) * np.pi / 4, np.inf),
                        [0.0, -0.0, 5e-324, 1e-300, -1e-8, np.pi, -np.pi]])
    c, s = _block(x)
    assert np.abs(c - np.cos(x)).max() <= 4.5e-16
    assert np.abs(s - np.sin(x)).max() <= 4.5e-16
    assert np.abs(c * c + s * s - 1).max() <= 1e-15


@settings(max_examples=300)
@given(st.lists(st.floats(-SINCOS_LIMIT, SINCOS_LIMIT, allow_nan=False), min_size=1, max_size=70))
def test_any_block(values) -> None:  # type: ignore[no-untyped-def]
    x = np.array(values)
    c, s = _block(x)
    np.testing.assert_allclose(c, np.cos(x), rtol=0, atol=4.5e-16)
    np.testing.assert_allclose(s, np.sin(x), rtol=0, atol=4.5e-16)
