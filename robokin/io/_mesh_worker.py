"""Loads mesh files with trimesh in a limited process, run as ``python -I -S _mesh_worker.py`` by
:mod:`robokin.io.meshes` (through :mod:`robokin.io._worker`: CPU, memory, no writes, capped pipes).

Protocol, one JSON object a line. The first line on stdin sets the worker up::

    {"sys_path": [...], "max_bytes": N, "max_unzipped": N}

then each line asks for one mesh, and the worker answers each on stdout, in order::

    {"path": REALPATH}
    ->  {"ok": true, "info": {"bounds": [[x, y, z], [x, y, z]], "faces": n, "watertight": bool,
                              "volume": v | null, "center_mass": [...] | null,
                              "inertia": [[...] x3] | null,
                              "hull": {"volume", "center_mass", "inertia"} | null}}
      | {"ok": false, "kind": "unsupported|unreadable|empty|too-large|memory", "message": "..."}
    {"path": REALPATH, "triangles": MAX_FACES}   (the merged triangles, for collision checking)
    ->  {"ok": true, "geometry": {"vertices": BASE64, "faces": BASE64, "nv": n, "nf": m}}
        (little-endian float64 (nv, 3) and int32 (nf, 3); over MAX_FACES triangles: "too-large")

    {"path": REALPATH, "geometry": true, "max_faces": N}      (the viewer's request: the triangles)
    ->  {"ok": true, "parts": [{"vertices": B64, "faces": B64, "color": [r, g, b, a] | null}, ...]}

where ``vertices`` is float32 (V, 3) and ``faces`` uint32 (F, 3), little-endian, base64; one part
per geometry of the file (transforms applied) and colour (its material's or face colours' RGBA in
0-255, null where the file gives none); more than ``max_faces`` triangles in all is ``too-large``.

Until stdin ends. Besides the parent's limits, an audit hook refuses (after the imports) process
creation, sockets, file writes, and reading anything but regular files below the mesh's own
folder and the folders Python imports from; a zip-based format (3MF) is refused when its central
directory adds up to more than ``max_unzipped`` bytes before anything is decompressed, and a
COLLADA file when its node instancing expands to more than :data:`MAX_INSTANCES` copies of
geometry (a 2 KB file of nodes that each instance the one before ten times is a million copies,
minutes and gigabytes in the loader) before the loader builds its scene.

Standalone: it imports nothing from robokin.
"""

from __future__ import annotations

import json
import os
import stat
import sys

#: Formats trimesh reads without a network or a compiler (extension -> trimesh file type).
SUPPORTED = {"stl": "stl", "obj": "obj", "ply": "ply", "off": "off", "glb": "glb", "gltf": "gltf",
             "dae": "dae", "3mf": "3mf"}
_ZIPPED = ("3mf",)
#: The most geometry instances a COLLADA scene may expand to.
MAX_INSTANCES = 100_000
_BLOCKED_EVENTS = (
    "os.system", "os.exec", "os.spawn", "os.posix_spawn", "os.fork", "os.forkpty", "os.kill",
    "os.killpg", "subprocess.Popen", "socket.", "os.remove", "os.rename", "os.rmdir",
    "os.mkdir", "os.symlink", "os.link", "os.chmod", "os.chown", "os.truncate", "os.utime",
    "os.chdir", "shutil.", "urllib.", "http.", "ftplib.", "smtplib.", "webbrowser.", "pty.",
    "os.putenv", "resource.setrlimit", "_posixsubprocess.",
)


class _Refused(Exception):
    pass


def _one_line(text: object, limit: int = 300) -> str:
    line = " ".join(str(text).split())
    return line if len(line) <= limit else line[:limit] + "..."


def _install_audit_hook(state: dict) -> None:
    """Reads only of regular files, below the current mesh's folder or an import folder."""
    import_roots = [os.path.realpath(p) for p in sys.path if p]

    def inside(real: str, roots: list[str]) -> bool:
        return any(real == r or real.startswith(r.rstrip(os.sep) + os.sep) for r in roots)

    def audit(event: str, args: tuple) -> None:
        if event == "open":
            path, mode, flags = (list(args) + [None, None])[:3]
            if isinstance(path, int):
                return
            writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
                isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT
                                                    | os.O_TRUNC | os.O_APPEND))
            if writing:
                raise RuntimeError("mesh worker: writing refused")
            try:
                real = os.path.realpath(os.fsdecode(path))
            except TypeError:
                raise RuntimeError("mesh worker: a path that is not text") from None
            if not inside(real, [state["folder"], *import_roots]):
                raise RuntimeError("mesh worker: reading outside the mesh's folder refused")
            try:
                st = os.stat(real)
            except OSError:
                return
            if stat.S_ISDIR(st.st_mode):
                return
            if not stat.S_ISREG(st.st_mode):
                raise RuntimeError("mesh worker: reading a file that is not a regular file refused")
            if st.st_size > state["max_bytes"] and real != state["mesh"]:
                raise RuntimeError("mesh worker: a referenced file over the size cap refused")
        elif event.startswith(_BLOCKED_EVENTS):
            raise RuntimeError(f"mesh worker: {event} refused")

    sys.addaudithook(audit)


def _unzipped_size(path: str) -> int:
    import zipfile

    with zipfile.ZipFile(path) as archive:
        return sum(max(0, info.file_size) for info in archive.infolist())


def _collada_instances(path: str, cap: int) -> int:
    """How many copies of geometry the visual scenes of a COLLADA file instance (counting each
    ``instance_geometry`` reached through ``instance_node`` as often as it is reached), stopping
    past ``cap``. A node that instances itself counts as past the cap."""
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False)
    root = etree.parse(path, parser).getroot()

    def local(e) -> str:  # type: ignore[no-untyped-def]
        return etree.QName(e).localname if isinstance(e.tag, str) else ""

    nodes = {n.get("id"): n for n in root.iter() if local(n) == "node" and n.get("id")}
    copies: dict[str, int] = {}  # node id -> copies one instance of it makes
    busy: set[str] = set()

    def count(element) -> int:  # type: ignore[no-untyped-def]
        total = 0
        for e in element.iter():
            kind = local(e)
            if kind == "instance_geometry":
                total += 1
            elif kind == "instance_node":
                target = (e.get("url") or "").lstrip("#")
                if target in busy:
                    return cap + 1  # a cycle
                if target not in copies and target in nodes:
                    busy.add(target)
                    copies[target] = count(nodes[target])
                    busy.discard(target)
                total += copies.get(target, 0)
            if total > cap:
                return cap + 1
        return total

    total = 0
    for scene in (e for e in root.iter() if local(e) == "visual_scene"):
        total += count(scene)
        if total > cap:
            return cap + 1
    return total


def _info(mesh) -> dict:  # type: ignore[no-untyped-def]
    import numpy as np

    bounds = np.asarray(mesh.bounds, dtype=float)
    info: dict = {"bounds": bounds.tolist(), "faces": int(len(mesh.faces)),
                  "watertight": False, "volume": None, "center_mass": None, "inertia": None, "hull": None}
    if mesh.is_watertight:
        info["watertight"] = True
        solid = _solid(mesh)
        if solid is not None:
            info.update(solid)
    else:
        try:
            info["hull"] = _solid(mesh.convex_hull)  # what a fix may use for a surface that is not closed
        except Exception:  # noqa: BLE001 - a flat or degenerate mesh has no hull volume
            info["hull"] = None
    return info


def _solid(mesh) -> dict | None:  # type: ignore[no-untyped-def]
    """Volume, centroid and inertia at density 1 about the centroid (mesh axes), or None."""
    import numpy as np

    volume = float(mesh.volume)
    center = np.asarray(mesh.center_mass, dtype=float)
    inertia = np.asarray(mesh.moment_inertia, dtype=float)
    if volume > 0 and np.isfinite(volume) and np.all(np.isfinite(center)) and np.all(np.isfinite(inertia)):
        return {"volume": volume, "center_mass": center.tolist(), "inertia": inertia.tolist()}
    return None


#: distinct face colours of one geometry above which it is drawn in their mean colour
_MAX_COLOURS = 16


def _b64(array) -> str:  # type: ignore[no-untyped-def]
    import base64

    return base64.b64encode(array.astype(array.dtype.newbyteorder("<")).tobytes()).decode("ascii")


def _colour_groups(mesh) -> list:  # type: ignore[no-untyped-def]
    """(face indices or None for all, RGBA 0-255 or None) for one geometry."""
    import numpy as np

    visual = getattr(mesh, "visual", None)
    kind = getattr(visual, "kind", None)
    if kind == "texture":
        colour = getattr(getattr(visual, "material", None), "main_color", None)
        return [(None, None if colour is None else [int(c) for c in np.asarray(colour).ravel()[:4]])]
    if kind in ("face", "vertex"):
        colours = np.asarray(visual.face_colors, dtype=np.uint8)
        unique, inverse = np.unique(colours, axis=0, return_inverse=True)
        inverse = np.asarray(inverse).ravel()
        if len(unique) > _MAX_COLOURS:
            return [(None, [int(c) for c in colours.mean(axis=0).round()])]
        return [(np.flatnonzero(inverse == i), [int(c) for c in unique[i]]) for i in range(len(unique))]
    return [(None, None)]


def _parts(path: str, file_type: str, max_faces: int) -> dict:
    import numpy as np
    import trimesh

    loaded = trimesh.load(path, file_type=file_type, force="scene", process=True)  # merged vertices
    meshes = [m for m in loaded.dump() if isinstance(m, trimesh.Trimesh) and len(m.faces)]
    total = sum(len(m.faces) for m in meshes)
    if total == 0:
        return {"ok": False, "kind": "empty", "message": "no triangles in it"}
    if total > max_faces:
        return {"ok": False, "kind": "too-large", "message": f"{total} triangles, more than {max_faces}"}
    parts = []
    for mesh in meshes:
        vertices = np.asarray(mesh.vertices, dtype=np.float32)
        if not np.all(np.isfinite(vertices)):
            return {"ok": False, "kind": "unreadable", "message": "non-finite vertex coordinates"}
        faces = np.asarray(mesh.faces, dtype=np.uint32)
        for rows, colour in _colour_groups(mesh):
            sub_vertices, sub = vertices, faces
            if rows is not None:  # only the vertices this colour's faces use
                used, sub = np.unique(faces[rows], return_inverse=True)
                sub_vertices, sub = vertices[used], sub.reshape(-1, 3).astype(np.uint32)
            parts.append({"vertices": _b64(sub_vertices), "faces": _b64(sub), "color": colour})
    return {"ok": True, "parts": parts}


def _geometry(mesh, max_faces: int) -> dict:  # type: ignore[no-untyped-def]
    import base64

    import numpy as np

    vertices = np.ascontiguousarray(mesh.vertices, dtype="<f8")
    faces = np.ascontiguousarray(mesh.faces, dtype="<i4")
    if len(faces) > max_faces:
        return {"ok": False, "kind": "too-large",
                "message": f"{len(faces):,} triangles, more than the {max_faces:,} collision checking takes"}
    if not np.all(np.isfinite(vertices)):
        return {"ok": False, "kind": "unreadable", "message": "non-finite vertex coordinates"}
    return {"ok": True, "geometry": {"vertices": base64.b64encode(vertices.tobytes()).decode("ascii"),
                                     "faces": base64.b64encode(faces.tobytes()).decode("ascii"),
                                     "nv": int(len(vertices)), "nf": int(len(faces))}}


def load(path: str, max_bytes: int, max_unzipped: int, max_faces: int | None = None,
         triangles: int | None = None) -> dict:
    """The answer for one mesh (never raises but for MemoryError): its info, with ``max_faces``
    its triangles in parts (the viewer), or with ``triangles`` its merged triangles, at most that
    many (collision checking; see the module docstring)."""
    ext = os.path.basename(path).rsplit(".", 1)[-1].lower() if "." in os.path.basename(path) else ""
    file_type = SUPPORTED.get(ext)
    if file_type is None:
        what = f".{ext} meshes" if ext else "mesh files without an extension"
        return {"ok": False, "kind": "unsupported", "message": f"robokin does not read {what}"}
    try:
        size = os.stat(path).st_size
        if size > max_bytes:
            return {"ok": False, "kind": "too-large", "message": f"larger than {max_bytes >> 20} MiB"}
        if ext in _ZIPPED:
            unzipped = _unzipped_size(path)
            if unzipped > max_unzipped:
                return {"ok": False, "kind": "too-large",
                        "message": f"it decompresses to {unzipped >> 20} MiB, more than "
                                   f"{max_unzipped >> 20} MiB (a zip bomb?)"}
        if ext == "dae" and _collada_instances(path, MAX_INSTANCES) > MAX_INSTANCES:
            return {"ok": False, "kind": "too-large",
                    "message": f"its nodes instance more than {MAX_INSTANCES:,} copies of geometry "
                               "(an instancing bomb?)"}
        if max_faces is not None:
            return _parts(path, file_type, max_faces)
        import trimesh

        mesh = trimesh.load(path, file_type=file_type, force="mesh", process=True)
        if getattr(mesh, "faces", None) is None or len(mesh.faces) == 0:
            return {"ok": False, "kind": "empty", "message": "no triangles in it"}
        if triangles is not None:
            return _geometry(mesh, triangles)
        info = _info(mesh)
    except MemoryError:
        raise
    except ImportError as exc:
        return {"ok": False, "kind": "unsupported", "message": f"no loader: {_one_line(exc)}"}
    except BaseException as exc:  # noqa: BLE001 - a broken file is an answer, not a crash
        return {"ok": False, "kind": "unreadable", "message": _one_line(f"{type(exc).__name__}: {exc}")}
    import numpy as np

    if not np.all(np.isfinite(np.asarray(info["bounds"], dtype=float))):
        return {"ok": False, "kind": "unreadable", "message": "non-finite vertex coordinates"}
    return {"ok": True, "info": info}


def main() -> None:
    out = sys.stdout
    sys.stdout = sys.stderr  # loaders' prints go to the capped message pipe
    setup = json.loads(sys.stdin.readline() or "{}")
    for entry in setup.get("sys_path", []):
        if entry not in sys.path:
            sys.path.append(entry)
    import numpy  # noqa: F401 - imported before the hook, like trimesh and its usual loaders
    import trimesh  # noqa: F401
    import trimesh.exchange.load  # noqa: F401

    state = {"folder": os.getcwd(), "mesh": "", "max_bytes": int(setup.get("max_bytes", 1 << 26))}
    _install_audit_hook(state)
    max_unzipped = int(setup.get("max_unzipped", 1 << 28))
    for line in sys.stdin:
        try:
            request = json.loads(line)
            path = os.path.realpath(str(request["path"]))
            max_faces = int(request["max_faces"]) if request.get("geometry") else None
            triangles = None if request.get("triangles") is None else int(request["triangles"])
        except (ValueError, KeyError, TypeError, AttributeError):
            answer = {"ok": False, "kind": "unreadable", "message": "bad request"}
        else:
            state.update(folder=os.path.dirname(path), mesh=path)
            try:
                answer = load(path, state["max_bytes"], max_unzipped, max_faces, triangles)
            except MemoryError:
                answer = {"ok": False, "kind": "memory", "message": "memory limit exceeded"}
        out.write(json.dumps(answer) + "\n")
        out.flush()


if __name__ == "__main__":
    main()
