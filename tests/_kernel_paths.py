"""How the tests reach the batch kernels' ways of running, in one place.

Most guarantee tests go through robokin's public functions (robokin.ik, robot.fk, verify). Batch kernels
are serial over an index range ``kernel(lo, hi, ...)``, run as one range or in chunks on robokin's
thread pool (robokin/_threads.py). The few tests that must force or call one way (the verification's
one range or chunks on threads, the all-links tree FK's blocks, the analytic backend's solution writer)
do it through this module only, so that a change of how robokin runs a batch is adapted here.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Any, Callable

import numpy as np

#: the ways a batch's verification is run: the candidate count up to which verify runs the kernel as one
#: range (robokin/ik/verify.py's grain), and whether the batch must then have been split into ranges
VERIFY_PATHS = {"one range": (10**9, False), "threads": (1, True)}
_VERIFY = "robokin.ik._verify_kernel"
_CHECK = "check_range"
_THREADS = 3


def force_verify_path(monkeypatch, path: str) -> Callable[[], None]:  # type: ignore[no-untyped-def]
    """Make every batch verification of the test take ``path`` (a key of VERIFY_PATHS: with "threads",
    on three kernel threads whatever the machine has); the returned function asserts that it did: the
    ranges the check kernel ran over cover each batch once, as one range or as several."""
    from robokin import _jit, _threads
    from robokin.ik import verify

    grain, split = VERIFY_PATHS[path]
    monkeypatch.setattr(verify, "_SERIAL_UP_TO", grain)
    monkeypatch.setattr(_threads, "kernel_threads", lambda: _THREADS)
    ranges: dict[int, list[tuple[int, int, int]]] = {}
    alive: list = []   # the batches seen, kept so that no later array takes a freed one's id
    for module in (_jit.kernel_module(_VERIFY, True), _jit.kernel_module(_VERIFY, False)):
        real = getattr(module, _CHECK)

        def wrapped(lo, hi, X, *args, _real=real):  # type: ignore[no-untyped-def]
            if id(X) not in ranges:
                alive.append(X)
            ranges.setdefault(id(X), []).append((lo, hi, X.shape[0]))
            return _real(lo, hi, X, *args)

        monkeypatch.setattr(module, _CHECK, wrapped)

    def ran_it() -> None:
        assert ranges, "no verification ran"
        for calls in ranges.values():
            M = calls[0][2]
            assert sorted((lo, hi) for lo, hi, _ in calls) == _tiling(sorted(calls), M), calls
        counts = [len(calls) for calls in ranges.values()]
        assert (max(counts) > 1) if split else (max(counts) == 1), f"{path}: ranges per batch {counts}"

    return ran_it


def _tiling(calls: list[tuple[int, int, int]], M: int) -> list[tuple[int, int]]:
    """The ranges as they must be: adjacent, from 0 to M."""
    bounds = [0, *(hi for _, hi, _ in calls)]
    assert bounds[-1] == M
    return list(zip(bounds[:-1], bounds[1:]))


def _pieces(n: int, parts: int) -> list[tuple[int, int]]:
    bounds = [n * k // parts for k in range(parts + 1)]
    return [(a, b) for a, b in zip(bounds[:-1], bounds[1:]) if b > a]


def _on_threads(kernel: Callable[..., Any], n: int, args: tuple, parts: int) -> None:
    with ThreadPoolExecutor(max_workers=parts) as pool:
        for future in [pool.submit(kernel, lo, hi, *args) for lo, hi in _pieces(n, parts)]:
            future.result()


def tree_fk_serial(Q: np.ndarray, args: tuple, index: np.ndarray, needed: np.ndarray, out: np.ndarray) -> None:
    """The all-links tree FK kernel over all the blocks of Q (N, dof) as one range: out (K, N, 4, 4);
    ``args`` is the robot's ``compiled.arrays().kernel_args()``, index/needed from kernel_plan."""
    from robokin.kinematics import _tree_kernels as TK

    TK.tree_fk_blocks(0, TK.block_count(Q.shape[0]), Q, *args, index, needed, out)


def tree_fk_parallel(Q: np.ndarray, args: tuple, index: np.ndarray, needed: np.ndarray, out: np.ndarray) -> None:
    """The same with the blocks in three ranges run on three threads at once."""
    from robokin.kinematics import _tree_kernels as TK

    _on_threads(TK.tree_fk_blocks, TK.block_count(Q.shape[0]), (Q, *args, index, needed, out), _THREADS)


def analytic_writer(batch: bool) -> Callable[..., Any]:
    """The analytic backend's pass 2 (the solution writer), called (lower, upper, period, base_x, base_code,
    base_count, out_x, out_code): over the targets in ranges of one on threads (``batch``), or as one range."""
    from robokin.ik.backends.analytic import _kernel as AK

    def write(*args: Any) -> None:
        n = args[3].shape[0]
        if batch:
            _on_threads(AK.write_solutions, n, args, max(n, 1))
        else:
            AK.write_solutions(0, n, *args)

    return write
