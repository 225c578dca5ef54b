"""The analytic backend's solution writer and its bookkeeping of 2 pi copies (issue 23), each against the
rule written out plainly here: which copies of a joint value the limits admit, how many rows each base
solution stands for, and which rows pass 2 of the kernels writes."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from robokin.ik.backends.analytic import _kernel as AK
from tests._kernel_paths import analytic_writer
from tests.ik.conftest import ROBOTS

TWO_PI = 2 * math.pi
SLACK = 1e-10
INF = math.inf


def _admissible(x: float, lo: float, hi: float, period: float) -> list[int]:
    """The k with x + k period within [lo, hi] (the slack of the verification on both sides), by search."""
    return [k for k in range(-40, 41) if lo - SLACK <= x + k * period <= hi + SLACK]


_COPIES = [  # x, lo, hi, period, seed
    (2.0, -4.6, 4.6, TWO_PI, 0.0), (2.0, -4.6, 4.6, TWO_PI, -4.0), (2.0, -4.6, 4.6, TWO_PI, 9.0),
    (0.5, -2 * TWO_PI, 2 * TWO_PI, TWO_PI, 7.0), (0.5, -2 * TWO_PI, 2 * TWO_PI, TWO_PI, -100.0),
    (0.5, -2 * TWO_PI, 2 * TWO_PI, TWO_PI, 100.0), (1.0, -1.0, 1.0, TWO_PI, 0.0),      # exactly on the bound
    (1.0 + 1e-6, -1.0, 1.0, TWO_PI, 0.0), (1.0 + 5e-11, -1.0, 1.0, TWO_PI, 0.0), (-1.0 - 5e-11, -1.0, 1.0, TWO_PI, 3.0),
    (7.5, -1.0, 1.0, TWO_PI, 0.0), (3.0, -1.0, 1.0, TWO_PI, 0.0), (3.0, -1.0, 1.0, TWO_PI, -50.0),
    (3.0, -1.0, 1.0, TWO_PI, 50.0), (0.3, 0.0, 2 * math.pi, math.pi, 2.0),               # a period of pi (mult 2)
    (0.3, -0.5, INF, TWO_PI, 20.0), (0.3, -0.5, INF, TWO_PI, -20.0), (0.3, -INF, 0.5, TWO_PI, -20.0),
    (0.3, -INF, 0.5, TWO_PI, 20.0), (40.0, -INF, INF, TWO_PI, 0.0), (1.0 + 5e-10, -1.0, 1.0, TWO_PI, 0.0),
    (-3.0, 3.5, 3.6, TWO_PI, 3.3), (-3.0, 3.5, 3.6, TWO_PI, 100.0), (-3.0, 3.5, 3.6, TWO_PI, -100.0),
    (3.0, 3.5, 3.6, TWO_PI, 9.0),
]


@pytest.mark.parametrize("x, lo, hi, period, seed", _COPIES)
def test_copies_counts_the_admissible_copies_and_picks_the_one_nearest_the_seed(x, lo, hi, period, seed) -> None:  # type: ignore[no-untyped-def]
    count, k = AK._copies(x, lo, hi, period, seed)
    if not (math.isfinite(lo) or math.isfinite(hi)):
        assert (count, k) == (1, 0.0)      # unbounded: the value itself (the verification wraps it)
        return
    ks = _admissible(x, lo, hi, period)
    near = round((seed - x) / period)
    if not ks:   # none: the nearer to the seed of the copies just outside either end
        below = max(k for k in range(-40, 41) if x + k * period <= hi + SLACK)
        above = min(k for k in range(-40, 41) if x + k * period >= lo - SLACK)
        assert count == 0 and k == (above if abs(above - near) < abs(below - near) else below)
        return
    bounded = math.isfinite(lo) and math.isfinite(hi)
    assert count == (len(ks) if bounded else 1)
    expected = near if near in ks else min(ks, key=lambda j: abs(j - near)) if bounded else None
    if expected is None:   # half-bounded: the nearest k on the admissible side
        expected = max(near, min(ks)) if math.isfinite(lo) else min(near, max(ks))
    assert k == expected


def test_copies_with_none_admissible_still_name_the_nearest_k() -> None:
    """No copy within [-1, 1] of 3.0 with period 2 pi would fit... except 3 - 2 pi = -3.28: none. The raw
    candidate written is then the copy closest to the seed's side of the range."""
    count, k = AK._copies(3.0, -1.0, 1.0, TWO_PI, 0.0)
    assert count == 0 and k in (0, -1)
    count, k = AK._copies(3.0, 3.5, 3.6, TWO_PI, 100.0)   # k_lo = 1 > k_hi = 0
    assert count == 0 and k == 1
    count, k = AK._copies(3.0, 3.5, 3.6, TWO_PI, -100.0)
    assert count == 0 and k == 0


def test_rows_of_counts_the_copies_or_else_the_raw_candidates() -> None:
    counts = np.array([[1, 4, 0, -1, -1], [0, 0, -1, 0, -1], [-1, -1, -1, -1, -1], [2, -1, 3, 0, 1]])
    np.testing.assert_array_equal(AK.rows_of(counts), [5, 3, 0, 6])


def _expected_rows(x, count, code, lower, upper, period):  # type: ignore[no-untyped-def]
    """What pass 2 writes for one target, as a list of (row, code)."""
    good = any(c > 0 for c in count)
    out = []
    for b in range(len(count)):
        if count[b] < 0 or (good and count[b] == 0):
            continue
        if not good or count[b] == 1:
            out.append((tuple(x[b]), code[b] & 7))
            continue
        per_joint = []
        for v in range(len(x[b])):
            if math.isfinite(lower[v]) and math.isfinite(upper[v]):
                per_joint.append([x[b][v] + k * period[v] for k in _admissible(x[b][v], lower[v], upper[v], period[v])])
            else:
                per_joint.append([x[b][v]])
        combos = list(itertools.product(*reversed(per_joint)))   # the first joint turns fastest
        assert len(combos) == count[b]
        out += [(tuple(reversed(c)), code[b] & 7) for c in combos]
    return out


# joints: unbounded (period pi: a multiplier of 2), +-4.6, [-1, 1], +-4 pi, [0.5 - 2 pi, 0.5] (both ends copies
# of 0.5), bounded below only, bounded above only
_LOWER = np.array([-INF, -4.6, -1.0, -2 * TWO_PI, 0.5 - TWO_PI, -0.5, -INF])
_UPPER = np.array([INF, 4.6, 1.0, 2 * TWO_PI, 0.5, INF, 0.5])
_PERIOD = np.array([math.pi, TWO_PI, TWO_PI, TWO_PI, TWO_PI, TWO_PI, TWO_PI])
_BASE = np.array([[[3.0, 2.0, 0.5, 0.5, 0.5, 1.0, -2.0], [-9.0, -3.0, 0.2, 7.0, 0.1, 0.0, 0.0], [0.1] * 7,
                   [0.0, 1.0, -1.0, 12.0, -1.0, 9.0, -9.0]],
                  [[1.0, 0.3, 0.9, -0.5, 0.0, 0.0, 0.0], [9.0] * 7, [0.0] * 7, [0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0]],
                  [[1.0, 0.3, 0.9, -0.5, 0.0, 0.0, 0.0], [2.0, 0.4, 0.8, -0.6, 0.0, 0.0, 0.0], [0.0] * 7, [0.0] * 7]])
_CODE = np.array([[3, 13, 6, 9], [0, 1, 2, 7], [4, 12, 0, 0]])


def _copies_of(x) -> int:  # type: ignore[no-untyped-def]
    out = 1
    for v in range(len(x)):
        if math.isfinite(_LOWER[v]) and math.isfinite(_UPPER[v]):
            out *= len(_admissible(x[v], _LOWER[v], _UPPER[v], _PERIOD[v]))
    return out


# claimed rows per base solution: every copy (2 x 4 x 2 = 16 and 4), one, none (0), a duplicate (-1)
_COUNT = np.array([[_copies_of(_BASE[0, 0]), 1, -1, _copies_of(_BASE[0, 3])], [1, 0, -1, 0], [0, 0, -1, -1]])


def test_the_claims_are_the_copies_the_rule_admits() -> None:
    assert _COUNT[0].tolist() == [16, 1, -1, 4]


def _written(write, n_targets):  # type: ignore[no-untyped-def]
    rows = AK.rows_of(_COUNT[:n_targets])
    width = int(rows.max())
    out_x = np.full((n_targets, width, 7), np.nan)
    out_code = np.full((n_targets, width), 8, dtype=np.int64)
    write(_LOWER, _UPPER, _PERIOD, _BASE[:n_targets].copy(), _CODE[:n_targets].copy(), _COUNT[:n_targets].copy(),
          out_x, out_code)
    return rows, out_x, out_code


def test_write_solutions_writes_every_in_limit_copy_or_else_the_raw_candidates() -> None:
    rows, out_x, out_code = _written(analytic_writer(batch=True), 3)
    for i in range(3):
        expected = _expected_rows(_BASE[i], _COUNT[i], _CODE[i], _LOWER, _UPPER, _PERIOD)
        assert rows[i] == len(expected)
        got = [(tuple(out_x[i, r]), int(out_code[i, r])) for r in range(rows[i])]
        assert len(got) == len(expected)
        for (gx, gc), (ex, ec) in zip(got, expected):
            np.testing.assert_allclose(gx, ex, rtol=0, atol=1e-12)
            assert gc == ec
        assert np.all(np.isnan(out_x[i, rows[i]:])) and np.all(out_code[i, rows[i]:] == 8)


@pytest.mark.parametrize("n_targets", [1, 3])
def test_write_solutions_as_one_range_is_the_batch_in_ranges(n_targets: int) -> None:
    _, batch_x, batch_code = _written(analytic_writer(batch=True), n_targets)
    _, one_x, one_code = _written(analytic_writer(batch=False), n_targets)
    np.testing.assert_array_equal(one_x, batch_x)
    np.testing.assert_array_equal(one_code, batch_code)


# -- pass 1: one base solution per branch, duplicates marked, one copy each without all_solutions -----------------


def _pass1_of(monkeypatch, robot, T, tip, **options):  # type: ignore[no-untyped-def]
    """(the result, pass 1's base solutions, codes and counts) of an analytic solve."""
    from robokin.ik.backends.analytic import backend as AB

    seen = []
    real = AB._pass1

    def spy(*args):  # type: ignore[no-untyped-def]
        seen.append(real(*args))
        return seen[-1]

    monkeypatch.setattr(AB, "_pass1", spy)
    import robokin

    res = robokin.ik(robot, T, tip=tip, solver="analytic", **options)
    return res, seen[0]


@pytest.mark.parametrize("wide", [False, True])
def test_a_double_root_is_one_base_solution(monkeypatch, wide: bool) -> None:  # type: ignore[no-untyped-def]
    """planar3r with its elbow straight: elbow up and elbow down are one configuration; pass 1 marks the
    second a duplicate (-1), and with joint 1 free over two turns its solution stands for its two copies."""
    import robokin

    robot = robokin.load(ROBOTS / "planar3r.urdf")
    limits = {"joint1": (-TWO_PI, TWO_PI)} if wide else None
    for q, counts in (([0.3, 0.0, 0.4], [1, -1]), ([0.3, 0.7, 0.4], [1, 1])):
        T = robot.fk(np.array(q), link="tool")
        res, (base_x, code, count) = _pass1_of(monkeypatch, robot, T, "tool", all_solutions=True, limits=limits)
        copies = 2 if wide else 1
        assert count[0].tolist() == [c * copies if c > 0 else c for c in counts]
        assert len(res.solutions) == copies * counts.count(1)
        np.testing.assert_allclose(base_x[0, 0], q if counts[1] < 0 else base_x[0, 0], atol=1e-12)


def test_without_all_solutions_a_base_solution_is_its_copy_nearest_the_seed(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """The PUMA's joint 6 (+-4.64 rad) admits 2.0 and 2.0 - 2 pi: with every solution both are listed, without
    it each base solution stands for one row, the copy nearest the seed."""
    import robokin

    robot = robokin.load(ROBOTS / "puma560.urdf")
    q = np.array([0.3, -0.5, 1.0, 0.2, 0.6, 2.0])
    T = robot.fk(q, link="flange")
    every, (_, _, count) = _pass1_of(monkeypatch, robot, T, "flange", all_solutions=True, seed=q)
    assert count.max() == 2
    for seed6, expected in ((2.5, 2.0), (-4.0, 2.0 - TWO_PI)):
        seed = np.append(q[:5], seed6)
        res, (base_x, _, count) = _pass1_of(monkeypatch, robot, T, "flange", seed=seed)
        assert set(count[0].tolist()) <= {-1, 0, 1}
        branch = np.flatnonzero(np.abs(base_x[0, :, :5] - q[:5]).max(axis=1) < 1e-9)
        np.testing.assert_allclose(base_x[0, branch, 5], expected, atol=1e-9)
        np.testing.assert_allclose(res.q, np.append(q[:5], expected), atol=1e-9)


def test_a_swept_solution_has_the_branch_label_it_has_at_the_seeds_value(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """srs7 with joint 3 swept: a solution found at a swept value is labelled as the same configuration is
    when the seed holds that value (and no sweep runs)."""
    import robokin

    robot = robokin.load(ROBOTS / "srs7_dh.urdf")
    q = np.array([0.4, 0.7, -0.5, 1.2, 0.3, -0.6, 0.9])
    T = robot.fk(q, link="flange")
    family = robokin.ik(robot, T, tip="flange", solver="analytic", all_solutions=True, seed=q, free_step=0.5)
    swept = [k for k in range(len(family.solutions)) if abs(family.solutions[k, 2] - q[2]) > 1e-6]
    labels = set()
    for k in swept[:: max(1, len(swept) // 6)]:
        s = family.solutions[k]
        one = robokin.ik(robot, T, tip="flange", solver="analytic", seed=s)
        np.testing.assert_allclose(one.q, s, atol=1e-9)
        assert one.branches == (family.branches[k],), k
        labels.add(family.branches[k])
    assert len(labels) >= 2
