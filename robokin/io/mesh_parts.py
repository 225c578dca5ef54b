"""The triangles of a mesh file for the viewer, one part per geometry and colour.

:func:`mesh_parts` takes the path of :func:`robokin.io.meshes.mesh_info`: a regular file of at most
:data:`~robokin.io.meshes.MAX_MESH_BYTES`, read by trimesh in a limited worker, within the run's
budget. The worker is one of its own, whose answers may be larger (:data:`PARTS_STDOUT_MB`): float32
vertices and uint32 faces, checked on arrival (the worker is not trusted either). Not cached.
"""

from __future__ import annotations

import atexit
import base64
import os
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import meshes
from .meshes import MAX_FACES, MeshFailure

__all__ = ["MeshPart", "mesh_parts", "PARTS_STDOUT_MB", "shutdown"]

#: The largest answer of the triangles' worker [MiB] (base64 of float32 vertices, uint32 faces).
PARTS_STDOUT_MB = 256


@dataclass(frozen=True, eq=False)
class MeshPart:
    """One geometry of a mesh file in one colour, in the file's units and frame.

    Attributes:
        vertices: shape (V, 3) float32.
        faces: shape (F, 3) uint32, indices into ``vertices``.
        color: RGBA 0-255 from the file (its material or face colours), or None.
    """

    vertices: Any
    faces: Any
    color: tuple[int, int, int, int] | None


def mesh_parts(path: str | os.PathLike[str], max_faces: int = MAX_FACES) -> list[MeshPart] | MeshFailure:
    """The triangles of the mesh file ``path`` (one :class:`MeshPart` per geometry and colour), read
    by trimesh in a limited worker like :func:`~robokin.io.meshes.mesh_info`, within the run's budget; or why there
    are none. Not cached."""
    checked = meshes._regular_file(path)
    if isinstance(checked, MeshFailure):
        return checked
    real, st = checked
    budget = meshes._budget   # the run's, which new_run replaces
    refusal = budget.refusal(st.st_size)
    if refusal is not None:
        return MeshFailure("budget", refusal)
    budget.meshes += 1
    budget.bytes += st.st_size
    start = time.monotonic()
    try:
        answer = _parts_pool.ask(real, budget.seconds_left, geometry=True, max_faces=int(max_faces))
    finally:
        budget.seconds += time.monotonic() - start
    if answer.get("ok") is not True:
        return MeshFailure(str(answer.get("kind") or "unreadable"), str(answer.get("message") or "the loader failed"))
    parts: list[MeshPart] = []
    try:
        for part in answer["parts"]:
            vertices = np.frombuffer(base64.b64decode(part["vertices"]), dtype="<f4").reshape(-1, 3)
            faces = np.frombuffer(base64.b64decode(part["faces"]), dtype="<u4").reshape(-1, 3)
            if faces.size and int(faces.max()) >= len(vertices):
                raise ValueError("a face names a vertex that is not there")
            colour = part.get("color")
            parts.append(MeshPart(vertices.astype(np.float32), faces.astype(np.uint32),
                                  None if colour is None else tuple(int(c) for c in colour[:4])))  # type: ignore[arg-type]
    except (KeyError, TypeError, ValueError) as exc:
        return MeshFailure("unreadable", f"a bad answer from the loader: {exc}")
    return parts


_parts_pool = meshes._WorkerPool(stdout_cap=PARTS_STDOUT_MB << 20)


def shutdown() -> None:
    """Stop the triangles' worker (started again when needed)."""
    _parts_pool.shutdown()


atexit.register(shutdown)
