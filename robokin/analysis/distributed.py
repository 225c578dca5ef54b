"""Running a batch of independent tasks locally or on a Dask cluster, with the same results.

The pieces every batched command needs (``robokin workspace``, ``robokin ik --input``):

- :func:`open_client` starts a ``distributed.LocalCluster`` (``workers=N``) or connects to a
  scheduler (``address="tcp://host:8786"``), or yields None to run in this process;
- :func:`map_ordered` runs ``fn(*shared, task)`` for every task and yields the results in task
  order. On a cluster the ``shared`` objects (the robot) travel to every worker once, by a
  broadcast scatter, and each task carries only a reference; each worker process keeps the first
  copy it received, so it compiles the robot once; at most a few tasks per worker thread are
  queued, so results never pile up in memory.

Results come back in task order whatever the cluster does, so a reduction over them in that
order is bit-for-bit the local one. ``distributed`` is an optional extra: without it the error
message is the pip line (``pip install "robokin[dask]"``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import threading
import uuid
from collections import OrderedDict, deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Any

from ..errors import MissingDependencyError, RobokinError

__all__ = ["require_distributed", "open_client", "map_ordered", "portable", "worker_threads", "max_workers",
           "WORKER_MEMORY"]

#: what a local worker process costs at least [bytes] (measured: 4 workers took 626 MB)
WORKER_MEMORY = 256 * 2**20


def _available_memory() -> int | None:
    """MemAvailable of /proc/meminfo [bytes], or the free physical pages; None when unknown."""
    import os

    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return int(os.sysconf("SC_AVPHYS_PAGES")) * int(os.sysconf("SC_PAGE_SIZE"))
    except (OSError, ValueError, AttributeError):
        return None


def max_workers() -> int:
    """The most local workers this machine holds: four per CPU this process may run on, and no
    more than the available memory gives :data:`WORKER_MEMORY` each (at least 1)."""
    import os

    try:
        cpus = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cpus = os.cpu_count() or 1
    limit = 4 * cpus
    memory = _available_memory()
    if memory is not None:
        limit = min(limit, memory // WORKER_MEMORY)
    return max(1, int(limit))


def require_distributed(feature: str = "running on a Dask cluster") -> Any:
    """The ``distributed`` module, or MissingDependencyError with the pip line."""
    try:
        import distributed
    except ImportError:
        raise MissingDependencyError("distributed", "dask", feature) from None
    return distributed


@contextlib.contextmanager
def open_client(address: str | None = None, workers: int | None = None, *,
                processes: bool = True, timeout: float = 10.0) -> Iterator[Any]:
    """A ``distributed.Client`` for the duration of the block, or None to run locally.

    Args:
        address: a scheduler to connect to (``tcp://host:8786``); the cluster is left running.
        workers: start a LocalCluster of this many single-threaded workers, closed at the end.
        processes: LocalCluster workers as processes (True) or threads of this process (False).
        timeout: seconds to wait for the connection to ``address``.

    Raises:
        RobokinError: both or a bad value given, no connection to ``address``.
        MissingDependencyError: ``distributed`` is not installed.
    """
    if address is not None and workers is not None:
        raise RobokinError("give either a Dask scheduler address (--dask) or a number of workers (--workers), not both")
    if address is None and workers is None:
        yield None
        return
    feature = "--dask" if address is not None else "--workers"
    distributed = require_distributed(feature)
    if workers is not None:
        if workers < 1:
            raise RobokinError(f"--workers must be at least 1, not {workers}")
        if workers > max_workers():
            raise RobokinError(f"--workers {workers:,} is more than this machine holds: at most {max_workers()} "
                               f"(four per CPU, {WORKER_MEMORY // 2**20} MiB of available memory each)")
        import logging

        import dask

        # no dashboard; the scheduler's small HTTP server on a free port, not on 8787; no active
        # memory manager, which would drop the workers' replicas of the broadcast robot; workers
        # without Dask's MALLOC_TRIM_THRESHOLD_, which returns every freed chunk array to the
        # system and costs a quarter of the CPU time of a task in page faults
        environ = {k: v for k, v in dask.config.get("distributed.nanny.pre-spawn-environ", {}).items()
                   if k != "MALLOC_TRIM_THRESHOLD_"}
        with dask.config.set({"distributed.scheduler.active-memory-manager.start": False,
                              "distributed.nanny.pre-spawn-environ": environ}):
            cluster = distributed.LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=processes, dashboard_address=None,
                silence_logs=logging.ERROR, scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"})
        try:
            with distributed.Client(cluster) as client:
                yield client
        finally:
            cluster.close()
        return
    try:
        client = distributed.Client(address, timeout=f"{timeout}s")
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        raise RobokinError(f"cannot connect to the Dask scheduler at {address!r}: {exc}") from None
    with client:
        yield client


def worker_threads(client: Any) -> int:
    """Worker threads of the cluster (1 when running locally)."""
    if client is None:
        return 1
    return max(1, sum(client.nthreads().values()))


def portable(obj: Any) -> Any:
    """A Robot as a copy without its compiled cache (generated functions do not pickle, and a
    worker compiles faster than a pickle of the code travels); anything else as it is. Each
    worker compiles the robot once, on first use, and keeps it with the scattered object."""
    from ..model import Robot

    return dataclasses.replace(obj) if isinstance(obj, Robot) else obj


def map_ordered(fn: Callable[..., Any], tasks: Iterable[Any], *, client: Any = None,
                shared: Sequence[Any] = (), max_in_flight: int | None = None) -> Iterator[Any]:
    """``fn(*shared, task)`` for every task, yielded in task order.

    Args:
        fn: a module-level function (it is pickled by reference for a cluster).
        tasks: small task descriptions (chunk indices, ranges).
        client: a ``distributed.Client``, or None to run in this process, one task after another.
        shared: objects every task needs (the robot); scattered once to every worker (a Robot
            without its compiled cache, see :func:`portable`).
        max_in_flight: tasks submitted ahead of the one awaited (default 2 per worker thread).

    Raises:
        RobokinError: the cluster lost a worker or a task was cancelled; a task's own
            RobokinError is re-raised as it is.
    """
    if client is None:
        for task in tasks:
            yield fn(*shared, task)
        return
    # each object as one piece (a list of one: a dict or list alone would be scattered item by item)
    refs = [client.scatter([portable(obj)], broadcast=True, hash=False)[0] for obj in shared]
    token = uuid.uuid4().hex
    limit = max_in_flight or 2 * worker_threads(client)
    pending: deque = deque()
    try:
        for task in tasks:
            pending.append(client.submit(_call_shared, fn, token, *refs, task, pure=False))
            if len(pending) >= limit:
                yield _result(pending.popleft())
        while pending:
            yield _result(pending.popleft())
    finally:
        if pending:
            client.cancel(list(pending))


#: per worker process: token of a map_ordered call -> its shared objects as first received
_PROCESS_SHARED: OrderedDict[str, tuple] = OrderedDict()
_PROCESS_SHARED_LOCK = threading.Lock()
_PROCESS_SHARED_SIZE = 8


def _call_shared(fn: Callable[..., Any], token: str, *args: Any) -> Any:
    """Run ``fn(*shared, task)`` on a worker with the shared objects this process received first
    for this call. A scheduler may drop a worker's replica of scattered data and fetch it again
    (Dask's active memory manager does), which would give a second copy of the robot to compile;
    keying on the call's token keeps one per process."""
    *shared, task = args
    with _PROCESS_SHARED_LOCK:
        kept = _PROCESS_SHARED.get(token)
        if kept is None:
            kept = _PROCESS_SHARED[token] = tuple(shared)
            while len(_PROCESS_SHARED) > _PROCESS_SHARED_SIZE:
                _PROCESS_SHARED.popitem(last=False)
        else:
            _PROCESS_SHARED.move_to_end(token)
    return fn(*kept, task)


def _result(future: Any) -> Any:
    distributed = require_distributed()
    try:
        return future.result()
    except RobokinError:
        raise
    except (distributed.client.FutureCancelledError, distributed.scheduler.KilledWorker,
            distributed.comm.CommClosedError, OSError, TimeoutError) as exc:
        raise RobokinError(f"the Dask cluster failed: {type(exc).__name__}: {exc}") from None
