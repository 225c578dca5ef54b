"""Batch kernels over index ranges, run on a pool of Python threads.

A batch kernel is written serially, ``kernel(lo, hi, *args)`` over items ``lo .. hi-1`` that are
independent of each other (each writes only its own rows of the output arrays). The compiled
kernels release the GIL (``nogil=True``), so :func:`run_ranges` runs chunks of the range on
several threads at once. This replaces numba's ``parallel=True``, whose kernels cost far more to
compile (on the first run of every installation, cold cache, UR5, CPU time: batch FK 23.1 -> 7.4 s,
an lm batch 38.7 -> 29.5 s, an analytic batch 54.0 -> 32.2 s), needed a serial twin for small
batches, and whose default threading layer aborts when two threads launch parallel kernels at once
(a Dask worker's threads do).

Each item is computed by the same code whichever chunk it falls in, so the result does not depend
on the number of threads or on the chunking: it is the same to the bit.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

__all__ = ["kernel_threads", "run_ranges"]

#: chunks per thread: enough for an uneven batch (IK targets that converge at once beside targets
#: that run every restart) to balance, few enough that dispatch stays negligible
_CHUNKS_PER_THREAD = 8

_pool: ThreadPoolExecutor | None = None
_pool_pid = -1
_pool_lock = threading.Lock()


def kernel_threads() -> int:
    """Threads a batch kernel runs on: the CPUs this process may use, at most ``NUMBA_NUM_THREADS``
    (or ``ROBOKIN_THREADS``) when set."""
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not Linux
        n = os.cpu_count() or 1
    for var in ("ROBOKIN_THREADS", "NUMBA_NUM_THREADS"):
        value = os.environ.get(var, "")
        if value.strip().isdigit() and int(value) > 0:
            n = min(n, int(value))
    return max(1, n)


def _executor(threads: int) -> ThreadPoolExecutor:
    """The process's pool (a forked child, as a Dask or multiprocessing worker is, makes its own:
    the parent's threads do not exist in it)."""
    global _pool, _pool_pid
    with _pool_lock:
        if _pool is None or _pool_pid != os.getpid() or _pool._max_workers != threads:
            _pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="robokin-kernel")
            _pool_pid = os.getpid()
        return _pool


def chunks(n: int, threads: int, grain: int) -> list[tuple[int, int]]:
    """[lo, hi) pieces covering 0 .. n-1, each at least ``grain`` items (but the last), at most
    ``_CHUNKS_PER_THREAD * threads`` of them."""
    count = max(1, min(-(-n // max(grain, 1)), _CHUNKS_PER_THREAD * threads))
    bounds = [n * k // count for k in range(count + 1)]
    return [(bounds[k], bounds[k + 1]) for k in range(count) if bounds[k + 1] > bounds[k]]


def run_ranges(kernel: Callable[..., Any], n: int, args: tuple, *, grain: int = 1, threads: bool = True) -> None:
    """``kernel(lo, hi, *args)`` over 0 .. n-1: on the calling thread when ``threads`` is False,
    there is one thread, or the batch is at most ``grain`` items; else in chunks on the pool.
    An exception in a chunk is raised here (after every chunk has ended)."""
    if n <= 0:
        return
    count = kernel_threads() if threads else 1
    if count == 1 or n <= grain:
        kernel(0, n, *args)
        return
    pieces = chunks(n, count, grain)
    pool = _executor(count)
    futures = [pool.submit(kernel, lo, hi, *args) for lo, hi in pieces]
    error: BaseException | None = None
    for future in futures:
        try:
            future.result()
        except BaseException as exc:  # noqa: BLE001 - the first is raised once every chunk has ended
            error = error or exc
    if error is not None:
        raise error
