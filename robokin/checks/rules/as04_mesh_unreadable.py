"""AS04 mesh-file-unreadable."""

from __future__ import annotations

import os
from collections.abc import Iterator

from ...model import Mesh
from ...text import excerpt
from ..rule import CheckContext, Finding, Rule
from ._util import iter_shapes, opt, q, resolve_mesh, span_of

__all__ = ["MeshFileUnreadable"]

#: Failures that say more about robokin's limits than about the file: warnings.
_LIMITS = ("too-large", "timeout", "memory", "budget")
#: Failures that are no finding here: no such file (AS01), a format robokin does not read, a
#: worker that could not start (the environment's problem, not the file's).
_SILENT = ("missing", "unsupported", "worker")


class MeshFileUnreadable(Rule):
    """A collision mesh that robokin cannot load: not a regular file, broken, or over the limits.

    Why: simulators load every collision mesh, and robokin sizes them (IN05). A mesh path that
    is a FIFO or a device (``base.stl -> /dev/zero``) blocks or never ends, a file that no loader
    can read breaks every consumer, and a zip bomb (a 3 MB ``.3mf`` that expands to gigabytes) or
    a glTF whose buffer is a FIFO would stall CI. robokin loads meshes with trimesh in a limited
    worker process: regular files only, at most 100 MiB a file and 400 MiB decompressed, 30 s
    and 2 GiB a mesh, no reads outside the mesh's folder; so such a file costs a finding, never a
    hang. Broken files are errors; a mesh over robokin's own limits is a warning (it may be
    fine, robokin did not look). Formats robokin does not read (such as Ogre ``.mesh``) are not
    reported. What a mesh gave is cached across runs, keyed on its path, size and mtime.

    Fails:
        <collision><geometry><mesh filename="meshes/not_a_mesh.stl"/></geometry></collision>

    Passes:
        <collision><geometry><mesh filename="meshes/cube.stl"/></geometry></collision>

    Fix: none: the mesh itself is broken; no edit of the description repairs it.

    Options: visual (bool, false): load the visual meshes too
    """

    code = "AS04"
    name = "mesh-file-unreadable"
    severity = "error"
    options = {"visual": False}

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        from ...io.meshes import MeshFailure, mesh_info

        visual = bool(opt(self, ctx, "visual"))
        for link, kind, item, shape in iter_shapes(ctx.robot):
            if not isinstance(shape, Mesh) or (kind == "visual" and not visual):
                continue
            try:
                resolved = resolve_mesh(ctx, shape.filename)
            except Exception:  # noqa: BLE001 - resolution problems are AS02 / AS03
                continue
            if resolved is None or resolved.path is None or os.path.isdir(resolved.path):
                continue
            info = mesh_info(resolved.path)
            if not isinstance(info, MeshFailure) or info.kind in _SILENT:
                continue
            yield Finding(f"link {q(link.name)} {kind} mesh {excerpt(shape.filename, 200)} cannot be loaded: "
                          f"{info.reason}", span_of(shape, item, link),
                          severity="warning" if info.kind in _LIMITS else None)
