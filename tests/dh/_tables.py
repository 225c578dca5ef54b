"""Shared strategies and helpers for the DH tests."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st

from robokin.dh import DHConvention, DHJointType, DHRow, DHTable
from robokin.kinematics.transforms import matrix_from_xyz_rpy

_len = st.one_of(st.just(0.0), st.floats(-1.0, 1.0, allow_nan=False).filter(lambda x: abs(x) > 1e-6))
# angles either exactly special or clearly not: axes 1e-8 rad from parallel have common normals
# 1e8 times farther away than the axes are apart, which no table means (and no double resolves)
_ang = st.one_of(st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi]),
                 st.floats(-math.pi, math.pi, allow_nan=False).filter(lambda x: abs(x) > 1e-3 and abs(abs(x) - math.pi) > 1e-3))
# twists of the literature's special cases (parallel, perpendicular, anti-parallel) and random ones
_twist = st.one_of(st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi]), _ang)
_length_or_zero = st.one_of(st.just(0.0), _len)


@st.composite
def rows(draw: st.DrawFn) -> DHRow:
    kind = draw(st.sampled_from([DHJointType.REVOLUTE, DHJointType.PRISMATIC]))
    return DHRow(type=kind, a=draw(_length_or_zero), alpha=draw(_twist), d=draw(_length_or_zero),
                 theta=draw(_ang))


@st.composite
def transforms(draw: st.DrawFn) -> np.ndarray:
    if draw(st.booleans()):
        return np.eye(4)
    return matrix_from_xyz_rpy([draw(_len) for _ in range(3)], [draw(_ang) for _ in range(3)])


@st.composite
def tables(draw: st.DrawFn, max_rows: int = 6) -> DHTable:
    return DHTable(convention=draw(st.sampled_from(list(DHConvention))),
                   rows=tuple(draw(st.lists(rows(), min_size=1, max_size=max_rows))),
                   base=draw(transforms()), tool=draw(transforms()))


def configurations(n: int, count: int = 8, seed: int = 0) -> np.ndarray:
    """Shape (count, n): the zero configuration and random ones in [-pi, pi]."""
    q = np.random.default_rng(seed).uniform(-math.pi, math.pi, size=(count, n))
    q[0] = 0.0
    return q
