"""robokin._threads: batch kernels over index ranges on a pool of threads."""

from __future__ import annotations

import multiprocessing
import threading
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import robokin
from robokin import _threads

ROBOTS = Path(__file__).resolve().parents[1] / "robots"


@given(n=st.integers(1, 5000), threads=st.integers(1, 16), grain=st.integers(1, 600))
@settings(max_examples=300, deadline=None)
def test_chunks_cover_the_range_once_in_order(n, threads, grain):
    pieces = _threads.chunks(n, threads, grain)
    assert pieces[0][0] == 0 and pieces[-1][1] == n
    assert all(a[1] == b[0] for a, b in zip(pieces, pieces[1:]))
    assert all(hi > lo for lo, hi in pieces)
    assert len(pieces) <= _threads._CHUNKS_PER_THREAD * threads
    if len(pieces) > 1:   # no piece below the grain, but for rounding of an even split
        assert min(hi - lo for lo, hi in pieces) >= min(grain, n // len(pieces))


def _record(lo, hi, seen, names):
    for i in range(lo, hi):
        seen[i] += 1
    names.add(threading.current_thread().name)


def test_every_item_runs_once_on_the_pool(monkeypatch):
    monkeypatch.setenv("ROBOKIN_THREADS", "4")
    seen, names = np.zeros(1000, dtype=int), set()
    _threads.run_ranges(_record, 1000, (seen, names), grain=10)
    assert (seen == 1).all()
    assert any(name.startswith("robokin-kernel") for name in names)


def test_a_small_batch_and_one_thread_stay_on_the_caller(monkeypatch):
    seen, names = np.zeros(50, dtype=int), set()
    _threads.run_ranges(_record, 50, (seen, names), grain=64)
    assert (seen == 1).all() and names == {threading.current_thread().name}
    monkeypatch.setenv("ROBOKIN_THREADS", "1")
    seen, names = np.zeros(5000, dtype=int), set()
    _threads.run_ranges(_record, 5000, (seen, names), grain=1)
    assert (seen == 1).all() and names == {threading.current_thread().name}


def test_an_error_in_a_chunk_is_raised_after_every_chunk_ended(monkeypatch):
    monkeypatch.setenv("ROBOKIN_THREADS", "2")
    seen = np.zeros(400, dtype=int)

    def kernel(lo, hi):
        for i in range(lo, hi):
            seen[i] += 1
        if lo == 0:
            raise ValueError("chunk 0")

    with pytest.raises(ValueError, match="chunk 0"):
        _threads.run_ranges(kernel, 400, (), grain=10)
    assert (seen == 1).all()


def _child(queue):
    seen, names = np.zeros(300, dtype=int), set()
    _threads.run_ranges(_record, 300, (seen, names), grain=1)
    queue.put(int(seen.sum()))


def test_a_forked_child_gets_its_own_pool(monkeypatch):
    """The parent's pool threads do not exist in a fork: reusing its executor would hang."""
    monkeypatch.setenv("ROBOKIN_THREADS", "2")
    _threads.run_ranges(_record, 300, (np.zeros(300, dtype=int), set()), grain=1)   # the parent's pool
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(queue,))
    proc.start()
    proc.join(60)
    assert proc.exitcode == 0
    assert queue.get(timeout=5) == 300


def test_batch_fk_and_ik_are_bit_identical_on_one_thread_and_on_many(monkeypatch):
    """Each item is computed by the same code whichever chunk holds it."""
    from robokin.ik import ik

    robot = robokin.load(ROBOTS / "ur5.urdf")
    Q = np.random.default_rng(3).uniform(-3, 3, (3000, robot.dof))
    results = []
    for threads in ("1", "2", "3"):
        monkeypatch.setenv("ROBOKIN_THREADS", threads)
        poses = robot.fk(Q, link="tool0", compiled=True)
        answer = ik(robot, poses[:200], tip="tool0", solver="lm")
        closed = ik(robot, poses[:200], tip="tool0", solver="analytic", all_solutions=True)
        results.append((poses, answer.q, closed.solutions, closed.valid))
    for other in results[1:]:
        for a, b in zip(results[0], other):
            np.testing.assert_array_equal(a, b)
    assert results[0][3].sum() >= 200 * 8   # every UR5 target has its 8 solutions and copies
