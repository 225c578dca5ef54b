"""Mesh files as the rules see them: bounds, volume and inertia, or why there are none.

A mesh is untrusted input: a 3 MB zip-bomb ``.3mf`` expands to gigabytes, a glTF may name a FIFO
as its buffer. :func:`mesh_info` therefore

1. resolves the path and opens only a regular file (``stat.S_ISREG`` after resolving symbolic
   links) of at most :data:`MAX_MESH_BYTES`;
2. looks in this process's memo, then in the cache across runs (:mod:`.mesh_cache`, keyed on
   the resolved path and the file's stamp: size, modification and status-change times, inode);
3. otherwise asks the mesh worker (:mod:`._mesh_worker`): one trimesh process for the whole run,
   limited in memory (:data:`WORKER_MEMORY_MB`), time (:data:`LOAD_TIMEOUT_S` a mesh) and output,
   which cannot write files or reach the network. A mesh that kills or stalls it gets a
   :class:`MeshFailure`, and the next mesh gets a new worker.

Each mesh is limited, and so is the run: the meshes the worker loads in one run (from
:func:`new_run`, which ``check`` calls) share a budget of :data:`RUN_MAX_MESHES` meshes,
:data:`RUN_MAX_BYTES` of files and :data:`RUN_MAX_SECONDS` of loading, so that a handful of small
instancing bombs cannot take minutes and gigabytes between them. Past it, a mesh gets the failure
``"budget"``; answers from the cache cost nothing.

:func:`robokin.io.mesh_parts.mesh_parts` gives the viewer the triangles themselves, through the
same checks and budget and a worker of its own whose answers may be larger.

Nothing here raises for a bad mesh: every problem is a :class:`MeshFailure`.
"""

from __future__ import annotations

import atexit
import os
import stat
import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import mesh_cache

__all__ = ["MeshInfo", "MeshFailure", "mesh_info", "mesh_infos", "clear_memo", "new_run", "shutdown",
           "MAX_MESH_BYTES", "MAX_UNZIPPED_BYTES", "LOAD_TIMEOUT_S", "WORKER_MEMORY_MB", "RUN_MAX_MESHES",
           "RUN_MAX_BYTES", "RUN_MAX_SECONDS", "MAX_FACES"]

#: The largest mesh file robokin loads [bytes].
MAX_MESH_BYTES = 100 << 20
#: The most a zip-based mesh (3MF) may decompress to [bytes].
MAX_UNZIPPED_BYTES = 400 << 20
#: The longest one mesh may take to load [s] (the first also pays the worker's start).
LOAD_TIMEOUT_S = 30.0
_START_S = 60.0
#: The worker's address space [MiB].
WORKER_MEMORY_MB = 2048
#: What the worker may load in one run, together: meshes, file bytes, and time [s].
RUN_MAX_MESHES = 2000
RUN_MAX_BYTES = 1 << 30
RUN_MAX_SECONDS = 20.0
#: The most triangles :func:`mesh_parts` returns for one file.
MAX_FACES = 2_000_000
_WORKER = Path(__file__).with_name("_mesh_worker.py")


@dataclass(frozen=True)
class MeshInfo:
    """What a mesh file holds, in its own units and frame.

    Attributes:
        bounds: ((xmin, ymin, zmin), (xmax, ymax, zmax)) of the vertices.
        faces: the number of triangles.
        watertight: whether the surface is closed (then volume and inertia are known).
        volume: enclosed volume, or None when not watertight.
        center_mass: centroid of the solid, shape (3,), or None.
        inertia: inertia tensor of the solid at density 1 about its centroid, axes of the mesh
            frame, shape (3, 3) as nested tuples, or None.
        hull: for a mesh that is not watertight, its convex hull's (volume, center_mass,
            inertia) in the same form, or None.
    """

    bounds: tuple[tuple[float, float, float], tuple[float, float, float]]
    faces: int
    watertight: bool
    volume: float | None = None
    center_mass: tuple[float, float, float] | None = None
    inertia: tuple[tuple[float, float, float], ...] | None = None
    hull: tuple[float, tuple[float, float, float], tuple[tuple[float, float, float], ...]] | None = None

    @property
    def extents(self) -> tuple[float, float, float]:
        """Side lengths of the axis-aligned bounding box."""
        lo, hi = self.bounds
        return (hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2])

    @classmethod
    def from_json(cls, info: dict[str, Any]) -> MeshInfo:
        def vec(v: Any) -> Any:
            return None if v is None else tuple(float(x) for x in v)

        lo, hi = (vec(b) for b in info["bounds"])
        inertia = info.get("inertia")
        hull = info.get("hull")
        return cls((lo, hi), int(info["faces"]), bool(info["watertight"]),
                   None if info.get("volume") is None else float(info["volume"]),
                   vec(info.get("center_mass")),
                   None if inertia is None else tuple(vec(r) for r in inertia),
                   None if not hull else (float(hull["volume"]), vec(hull["center_mass"]),
                                          tuple(vec(r) for r in hull["inertia"])))


@dataclass(frozen=True)
class MeshFailure:
    """Why a mesh gave nothing.

    Attributes:
        kind: ``"missing"``, ``"not-regular"``, ``"too-large"``, ``"unsupported"`` (a format
            robokin does not read: no finding), ``"unreadable"`` (the loader failed on it),
            ``"empty"``, ``"timeout"``, ``"memory"``, ``"budget"`` (the run's meshes used up
            their budget before this one) or ``"worker"`` (the worker could not run).
        reason: one line, without the path.
    """

    kind: str
    reason: str


_memo: dict[tuple[str, mesh_cache.FileStamp], MeshInfo | MeshFailure] = {}
_lock = threading.Lock()


class _Budget:
    """What the worker has spent in this run: meshes, bytes, seconds."""

    def __init__(self) -> None:
        self.meshes, self.bytes, self.seconds = 0, 0, 0.0

    def refusal(self, size: int) -> str | None:
        """Why a mesh of ``size`` bytes may not be loaded any more, or None."""
        if self.meshes >= RUN_MAX_MESHES:
            return f"this run loaded {RUN_MAX_MESHES} meshes already (the run's budget)"
        if self.bytes + size > RUN_MAX_BYTES:
            return f"the meshes of this run would pass {RUN_MAX_BYTES >> 20} MiB together (the run's budget)"
        if self.seconds >= RUN_MAX_SECONDS:
            return f"loading the meshes of this run took {RUN_MAX_SECONDS:g} s already (the run's budget)"
        return None

    @property
    def seconds_left(self) -> float:
        return max(RUN_MAX_SECONDS - self.seconds, 0.0)


_budget = _Budget()


def clear_memo() -> None:
    """Forget this process's answers (the cache across runs stays) and start a new run."""
    with _lock:
        _memo.clear()
    new_run()


def new_run() -> None:
    """Start a new run: the meshes loaded from now on share a fresh budget (the memo stays)."""
    global _budget
    _budget = _Budget()


def _regular_file(path: str | os.PathLike[str]) -> tuple[str, os.stat_result] | MeshFailure:
    """(resolved path, its stat) of a regular file of at most MAX_MESH_BYTES, or why not."""
    try:
        real = os.path.realpath(os.fspath(path))
        st = os.stat(real)
    except FileNotFoundError:
        return MeshFailure("missing", "no such file")
    except (OSError, TypeError, ValueError) as exc:
        return MeshFailure("missing", f"cannot be read: {getattr(exc, 'strerror', None) or exc}")
    if not stat.S_ISREG(st.st_mode):
        what = "a folder" if stat.S_ISDIR(st.st_mode) else "a FIFO" if stat.S_ISFIFO(st.st_mode) \
            else "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode) else "special"
        return MeshFailure("not-regular", f"not a regular file ({what})")
    if st.st_size > MAX_MESH_BYTES:
        return MeshFailure("too-large", f"larger than {MAX_MESH_BYTES >> 20} MiB")
    return real, st


def mesh_info(path: str | os.PathLike[str]) -> MeshInfo | MeshFailure:
    """Bounds, volume and inertia of the mesh file ``path``, or why there are none."""
    checked = _regular_file(path)
    if isinstance(checked, MeshFailure):
        return checked
    real, st = checked
    key = (real, mesh_cache.FileStamp.of(st))
    with _lock:
        found = _memo.get(key)
        if found is None:
            found = _load(real, key[1])
            if found.__class__ is not MeshFailure or found.kind != "budget":
                _memo[key] = found  # a mesh left out for the budget may load in the next run
    return found


def mesh_infos(paths: Iterable[str | os.PathLike[str]]) -> dict[str, MeshInfo | MeshFailure]:
    """:func:`mesh_info` of each path (keyed by the path as given)."""
    return {os.fspath(p): mesh_info(p) for p in paths}


def _loader_version() -> str:
    from importlib import metadata

    try:
        return f"trimesh {metadata.version('trimesh')}"
    except metadata.PackageNotFoundError:
        return "trimesh ?"


def _load(real: str, stamp: mesh_cache.FileStamp) -> MeshInfo | MeshFailure:
    loader = _loader_version()
    cached = mesh_cache.load_entry(real, stamp, loader)
    if cached is not None:
        if "info" in cached:
            return MeshInfo.from_json(cached["info"])
        return MeshFailure(cached["failure"]["kind"], cached["failure"]["message"])
    budget = _budget
    refusal = budget.refusal(stamp.size)
    if refusal is not None:
        return MeshFailure("budget", refusal)
    budget.meshes += 1
    budget.bytes += stamp.size
    start = time.monotonic()
    try:
        answer = _worker_pool.ask(real, budget.seconds_left)
    finally:
        budget.seconds += time.monotonic() - start
    if not _unchanged(real, stamp):  # swapped while it was read: answer for no version of it
        return MeshFailure("unreadable", "the file changed while it was read")
    if answer.get("ok") is True and mesh_cache.valid_info(answer.get("info")):
        mesh_cache.store_entry(real, stamp, loader, {"info": answer["info"]})
        return MeshInfo.from_json(answer["info"])
    kind = str(answer.get("kind") or "unreadable")
    reason = str(answer.get("message") or "the loader failed")
    if kind in ("unreadable", "empty", "memory", "unsupported"):  # the same file fails the same
        mesh_cache.store_entry(real, stamp, loader, {"failure": {"kind": kind, "message": reason}})
    return MeshFailure(kind, reason)


def _unchanged(real: str, stamp: mesh_cache.FileStamp) -> bool:
    try:
        return mesh_cache.FileStamp.of(os.stat(real)) == stamp
    except OSError:
        return False


class _WorkerPool:
    """One mesh worker, started on first use, replaced when a mesh kills it, closed at exit."""

    def __init__(self, stdout_cap: int = 1 << 20) -> None:
        self._worker: Any = None
        self._fresh = False
        self._stdout_cap = stdout_cap

    def ask(self, real: str, seconds_left: float = float("inf"), **request: Any) -> dict[str, Any]:
        """The worker's answer for one mesh, within its own time limit and ``seconds_left`` of
        the run's budget (which also pays for starting the worker); ``request``: more fields
        of the request (``geometry``, ``max_faces``)."""
        from ._worker import WorkerFailure

        started = time.monotonic()
        try:
            worker = self._start()
        except WorkerFailure as exc:
            return {"ok": False, "kind": "worker", "message": str(exc)}
        own = LOAD_TIMEOUT_S + (_START_S if self._fresh else 0.0)
        left = seconds_left - (time.monotonic() - started)
        by_budget = left < own
        deadline = time.monotonic() + max(min(own, left), 0.0)
        try:
            worker.send({"path": real, **request})
            answer = worker.receive(deadline)
        except WorkerFailure as exc:
            self.shutdown()
            if by_budget and (exc.kind == "timeout" or exc.out_of_time):
                return {"ok": False, "kind": "budget", "message": "loading the meshes of this run took "
                        f"{RUN_MAX_SECONDS:g} s (the run's budget ran out on this one)"}
            return _failure_answer(exc)
        self._fresh = False
        return answer if isinstance(answer, dict) else {"ok": False, "kind": "unreadable",
                                                         "message": "no answer"}

    def _start(self) -> Any:
        from ._worker import Limits, Worker

        if self._worker is not None and self._worker.alive:
            return self._worker
        self.shutdown()
        limits = Limits(cpu_s=24 * 3600, memory_mb=WORKER_MEMORY_MB, stdout_cap=self._stdout_cap,
                        stderr_cap=4 << 20, no_processes=False)
        env = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        worker = Worker.start(str(_WORKER), limits, env)
        worker.send({"sys_path": _sys_path(), "max_bytes": MAX_MESH_BYTES,
                     "max_unzipped": MAX_UNZIPPED_BYTES})
        self._worker, self._fresh = worker, True
        return worker

    def shutdown(self) -> None:
        if self._worker is not None:
            worker, self._worker = self._worker, None
            worker.close(grace_s=1.0)


def _failure_answer(exc: Any) -> dict[str, Any]:
    if exc.kind == "timeout" or exc.out_of_time:
        return {"ok": False, "kind": "timeout", "message": f"loading took longer than {LOAD_TIMEOUT_S:g} s"}
    if exc.out_of_memory:
        return {"ok": False, "kind": "memory",
                "message": f"loading needed more than {WORKER_MEMORY_MB} MiB"}
    if exc.kind in ("stderr-cap", "stdout-cap"):
        return {"ok": False, "kind": "unreadable", "message": "the loader wrote too much"}
    if exc.returncode is not None and exc.returncode < 0:
        return {"ok": False, "kind": "unreadable",
                "message": f"the loader crashed (signal {-exc.returncode})"}
    return {"ok": False, "kind": "worker", "message": str(exc)}


def _sys_path() -> list[str]:
    """Where trimesh, numpy and their loaders are installed, for the isolated worker."""
    import importlib.util

    entries: list[str] = []
    for name in ("trimesh", "numpy", "lxml", "networkx", "collada"):
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.origin:
            parent = str(Path(spec.origin).parent.parent)
            if parent not in entries:
                entries.append(parent)
    return entries


_worker_pool = _WorkerPool()


def shutdown() -> None:
    """Stop the mesh worker (it is started again when needed)."""
    _worker_pool.shutdown()


atexit.register(shutdown)
