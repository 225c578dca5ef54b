"""What a mesh file gives the rules, kept across runs in the user's cache folder.

One small JSON file per mesh (never pickle: an entry is data, checked field by field when it is
read), named by a hash of the mesh's resolved path and holding that path and the file's stamp
(:class:`FileStamp`): its size, modification time, status-change time (ctime), inode and device.
An entry counts only while all of them still match, so a changed mesh is read again, even one
swapped for a file of the same size with its modification time set back (``touch -d``, ``cp -p``,
an archive), since that changes the ctime or the inode, which no user can set. An entry that is
not what this module writes (truncated, edited, from another version) is ignored. Entries are
written atomically (a temporary file, then ``os.replace``), and a cache that cannot be written
is no error.

Where: ``$ROBOKIN_CACHE_DIR`` if set, else the platform's user cache folder for robokin
(``$XDG_CACHE_HOME/robokin`` or ``~/.cache/robokin`` on Linux, ``~/Library/Caches/robokin`` on
macOS, ``%LOCALAPPDATA%\\robokin\\Cache`` on Windows), below it ``meshes/v2``.
``ROBOKIN_NO_CACHE=1`` (or ``ROBOKIN_CACHE_DIR=""``) turns it off.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

__all__ = ["cache_dir", "load_entry", "store_entry", "valid_info", "FileStamp", "ENV_DIR", "ENV_OFF", "FORMAT"]

ENV_DIR = "ROBOKIN_CACHE_DIR"
ENV_OFF = "ROBOKIN_NO_CACHE"
#: Bumped whenever what an entry holds or means changes (2: keyed on ctime, inode and device too;
#: 3: the convex hull of a mesh that is not watertight).
FORMAT = 3


@dataclass(frozen=True)
class FileStamp:
    """What identifies one version of a file without reading it.

    Attributes:
        size: [bytes].
        mtime_ns: modification time [ns] (anyone who can write the file can set it).
        ctime_ns: status-change time [ns], set by the system on every change (and by no user).
        ino, dev: the inode and the device (a file replaced by another is another inode).
    """

    size: int
    mtime_ns: int
    ctime_ns: int
    ino: int
    dev: int

    @classmethod
    def of(cls, st: os.stat_result) -> FileStamp:
        return cls(st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino, st.st_dev)
_FAILURE_KINDS = frozenset({"unreadable", "empty", "memory", "unsupported"})


def cache_dir() -> Path | None:
    """The folder of the mesh entries, or None when caching is off."""
    if os.environ.get(ENV_OFF, "").strip() not in ("", "0"):
        return None
    base = os.environ.get(ENV_DIR)
    if base is None:
        import platformdirs

        base = platformdirs.user_cache_dir("robokin", appauthor=False)
    if not base.strip():
        return None
    return Path(base).expanduser() / "meshes" / f"v{FORMAT}"


def _entry_path(folder: Path, real: str) -> Path:
    digest = hashlib.sha256(os.fsencode(real)).hexdigest()
    return folder / digest[:2] / f"{digest[2:34]}.json"


def load_entry(real: str, stamp: FileStamp, loader: str) -> dict[str, Any] | None:
    """The cached answer for the mesh at resolved path ``real`` with this stamp, read by
    ``loader`` (trimesh's version): ``{"info": {...}}`` or ``{"failure": {"kind", "message"}}``;
    None on a miss or anything unexpected."""
    folder = cache_dir()
    if folder is None:
        return None
    try:
        with open(_entry_path(folder, real), "rb") as fh:
            data = json.loads(fh.read(1 << 16).decode("utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    if not isinstance(data, dict) or data.get("format") != FORMAT or data.get("path") != real \
            or any(data.get(k) != v for k, v in asdict(stamp).items()) or data.get("loader") != loader:
        return None
    if "info" in data and valid_info(data["info"]):
        return {"info": data["info"]}
    failure = data.get("failure")
    if isinstance(failure, dict) and failure.get("kind") in _FAILURE_KINDS \
            and isinstance(failure.get("message"), str):
        return {"failure": {"kind": failure["kind"], "message": failure["message"][:400]}}
    return None


def store_entry(real: str, stamp: FileStamp, loader: str, answer: dict[str, Any]) -> None:
    """Keep ``answer`` (``{"info": ...}`` or ``{"failure": ...}``) for the mesh; silently nothing
    when caching is off or the folder cannot be written."""
    folder = cache_dir()
    if folder is None:
        return
    entry = {"format": FORMAT, "path": real, **asdict(stamp), "loader": loader, **answer}
    target = _entry_path(folder, real)
    try:
        target.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        fd, tmp = tempfile.mkstemp(prefix=".entry.", suffix=".tmp", dir=target.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(entry, fh, allow_nan=False)
            os.replace(tmp, target)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except (OSError, ValueError):
        return  # a read-only or full cache folder costs a reload next time, nothing else


def _vector(v: Any, n: int) -> bool:
    return isinstance(v, list) and len(v) == n and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v)


def valid_info(info: Any) -> bool:
    """Whether ``info`` has exactly the shape the mesh worker answers (all numbers finite)."""
    if not isinstance(info, dict):
        return False
    bounds = info.get("bounds")
    if not (isinstance(bounds, list) and len(bounds) == 2 and all(_vector(b, 3) for b in bounds)):
        return False
    if not (isinstance(info.get("faces"), int) and info["faces"] > 0
            and isinstance(info.get("watertight"), bool)):
        return False
    hull = info.get("hull")
    if hull is not None and not (isinstance(hull, dict) and hull.get("volume") is not None and _valid_solid(hull)):
        return False
    return _valid_solid(info)


def _valid_solid(info: dict[str, Any]) -> bool:
    volume, center, inertia = info.get("volume"), info.get("center_mass"), info.get("inertia")
    if volume is None:
        return center is None and inertia is None
    return isinstance(volume, (int, float)) and math.isfinite(volume) and _vector(center, 3) \
        and isinstance(inertia, list) and len(inertia) == 3 and all(_vector(r, 3) for r in inertia)
