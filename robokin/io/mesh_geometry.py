"""The triangles of a mesh file, for collision checking, loaded once through the mesh worker.

:func:`mesh_geometry` first asks :func:`robokin.io.meshes.mesh_info` about the file, so every
limit of that path holds (a regular file, :data:`~robokin.io.meshes.MAX_MESH_BYTES`, the cache,
the worker's memory and time limits, formats it reads); only a mesh that passes, with at most
:data:`MAX_COLLISION_FACES` triangles, is then loaded again in a worker of its own that sends its
vertices and faces back (a larger answer than the info worker allows, still capped). The answer
is kept for the process, keyed on the resolved path, size and modification time.

Nothing here raises for a bad mesh: every problem is a :class:`~robokin.io.meshes.MeshFailure`.
"""

from __future__ import annotations

import atexit
import base64
import os
import threading
from dataclasses import dataclass

import numpy as np

from . import meshes
from .meshes import MeshFailure, MeshInfo

__all__ = ["MeshGeometry", "mesh_geometry", "MAX_COLLISION_FACES", "shutdown"]

#: The most triangles a collision mesh may have (CO03 suggests far fewer).
MAX_COLLISION_FACES = 1_000_000
#: The worker's largest answer [bytes]: base64 of MAX_COLLISION_FACES triangles and their vertices.
_ANSWER_CAP = 96 << 20


@dataclass(frozen=True, eq=False)
class MeshGeometry:
    """A triangle mesh in the file's own units and frame.

    Attributes:
        vertices: shape (V, 3) float64.
        faces: vertex indices, shape (F, 3) int64.
    """

    vertices: np.ndarray
    faces: np.ndarray


_memo: dict[tuple[str, int, int], MeshGeometry | MeshFailure] = {}
_lock = threading.Lock()
_pool = meshes._WorkerPool(stdout_cap=_ANSWER_CAP)


def mesh_geometry(path: str | os.PathLike[str]) -> MeshGeometry | MeshFailure:
    """The vertices and triangles of the mesh file ``path``, or why there are none."""
    info = meshes.mesh_info(path)
    if isinstance(info, MeshFailure):
        return info
    assert isinstance(info, MeshInfo)
    if info.faces > MAX_COLLISION_FACES:
        return MeshFailure("too-large", f"{info.faces:,} triangles, more than the {MAX_COLLISION_FACES:,} "
                                        "collision checking takes")
    real = os.path.realpath(os.fspath(path))
    try:
        st = os.stat(real)
    except OSError as exc:
        return MeshFailure("missing", f"cannot be read: {exc.strerror or exc}")
    key = (real, st.st_size, st.st_mtime_ns)
    with _lock:
        found = _memo.get(key)
        if found is None:
            found = _decode(_pool.ask(real, triangles=MAX_COLLISION_FACES))
            _memo[key] = found
    return found


def _decode(answer: dict) -> MeshGeometry | MeshFailure:
    """The worker's answer as arrays, every field checked (the worker is not trusted either)."""
    if answer.get("ok") is not True:
        return MeshFailure(str(answer.get("kind") or "unreadable"), str(answer.get("message") or "the loader failed"))
    g = answer.get("geometry")
    try:
        nv, nf = int(g["nv"]), int(g["nf"])
        vertices = np.frombuffer(base64.b64decode(g["vertices"], validate=True), dtype="<f8")
        faces = np.frombuffer(base64.b64decode(g["faces"], validate=True), dtype="<i4")
    except (TypeError, KeyError, ValueError):
        return MeshFailure("unreadable", "the loader's answer is malformed")
    if nf < 1 or vertices.size != 3 * nv or faces.size != 3 * nf or not np.all(np.isfinite(vertices)):
        return MeshFailure("unreadable", "the loader's answer is malformed")
    faces = faces.reshape(nf, 3).astype(np.int64)
    if faces.min() < 0 or faces.max() >= nv:
        return MeshFailure("unreadable", "a triangle names a vertex the mesh does not have")
    return MeshGeometry(vertices.reshape(nv, 3).astype(np.float64), faces)


def shutdown() -> None:
    """Stop the geometry worker (started again when needed)."""
    _pool.shutdown()


atexit.register(shutdown)
