"""The DH table's own FK against values computed by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robokin.dh import DHConvention, DHJointType, DHRow, DHTable, fk_dh

R, P = DHJointType.REVOLUTE, DHJointType.PRISMATIC


def _planar3r(l1: float, l2: float) -> DHTable:
    # the lecture's modified table: a_0 = 0, a_1 = l1, a_2 = l2, all twists and d zero
    return DHTable(convention=DHConvention.MODIFIED,
                   rows=(DHRow(R, 0, 0, 0, 0), DHRow(R, l1, 0, 0, 0), DHRow(R, l2, 0, 0, 0)))


@pytest.mark.parametrize("q", [(0.0, 0.0, 0.0), (0.3, -1.1, 0.7), (math.pi / 2, math.pi / 2, -2.0)])
def test_planar3r_closed_form(q: tuple[float, float, float]) -> None:
    l1, l2 = 0.5, 0.4
    T = fk_dh(_planar3r(l1, l2), np.array(q))
    q1, q2, q3 = q
    assert T[0, 3] == pytest.approx(l1 * math.cos(q1) + l2 * math.cos(q1 + q2), abs=1e-14)
    assert T[1, 3] == pytest.approx(l1 * math.sin(q1) + l2 * math.sin(q1 + q2), abs=1e-14)
    assert T[2, 3] == pytest.approx(0.0, abs=1e-14)
    phi = q1 + q2 + q3
    np.testing.assert_allclose(T[:3, :3], [[math.cos(phi), -math.sin(phi), 0],
                                           [math.sin(phi), math.cos(phi), 0], [0, 0, 1]], atol=1e-14)


def test_standard_row_matches_textbook_matrix() -> None:
    # A_i = [[ct, -st ca, st sa, a ct], [st, ct ca, -ct sa, a st], [0, sa, ca, d], [0, 0, 0, 1]]
    a, alpha, d, theta, q = 0.3, 0.7, -0.2, 0.1, 0.5
    T = fk_dh(DHTable(convention="standard", rows=(DHRow(R, a, alpha, d, theta),)), np.array([q]))
    t, ca, sa = theta + q, math.cos(alpha), math.sin(alpha)
    ct, st = math.cos(t), math.sin(t)
    np.testing.assert_allclose(T, [[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                                   [0, sa, ca, d], [0, 0, 0, 1]], atol=1e-15)


def test_modified_prismatic_row_matches_craig_matrix() -> None:
    # Craig (3.6): [[ct, -st, 0, a], [st ca, ct ca, -sa, -sa d], [st sa, ct sa, ca, ca d]]
    a, alpha, d, theta, q = 0.3, -1.2, 0.25, 0.4, 0.1
    T = fk_dh(DHTable(convention="modified", rows=(DHRow(P, a, alpha, d, theta),)), np.array([q]))
    dd, ca, sa, ct, st = d + q, math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    np.testing.assert_allclose(T[:3], [[ct, -st, 0, a], [st * ca, ct * ca, -sa, -sa * dd],
                                       [st * sa, ct * sa, ca, ca * dd]], atol=1e-15)


def test_base_and_tool_wrap_the_chain_and_batches_agree() -> None:
    base = np.eye(4)
    base[:3, 3] = (1.0, 2.0, 3.0)
    tool = np.eye(4)
    tool[2, 3] = 0.1
    table = DHTable(convention="standard", rows=(DHRow(R, 1.0, 0, 0, 0),), base=base, tool=tool)
    T = fk_dh(table, np.array([math.pi / 2]))
    np.testing.assert_allclose(T[:3, 3], [1.0, 3.0, 3.1], atol=1e-15)
    q = np.array([[0.1], [0.2], [-0.3]])
    batch = fk_dh(table, q)
    assert batch.shape == (3, 4, 4)
    for k in range(3):
        np.testing.assert_array_equal(batch[k], fk_dh(table, q[k]))
