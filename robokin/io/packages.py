"""Finding ROS packages without ROS, and resolving ``package://`` and ``file://`` URIs.

A folder is package ``NAME`` when it is named ``NAME`` or holds a ``package.xml`` whose ``<name>``
is ``NAME``. :func:`find_package` looks, in this order,

1. below each ``package_paths`` root (``--package-path``), like an entry of ``ROS_PACKAGE_PATH``:
   the root itself, then folders below it, breadth first, at most :data:`MAX_DEPTH` levels deep;
2. upward from ``start``: at each ancestor, the ancestor itself and its direct children (so a
   sibling package of the file's package is found); here a folder must hold a ``package.xml``
   (whose ``<name>`` is ``NAME``, or in a folder named ``NAME``): a folder that merely has the
   name, such as ``~/robot`` seen from ``~/src/x.xacro``, is no package;
3. below each entry of ``ROS_PACKAGE_PATH``, like 1.

The walk below a root skips hidden folders, folders marked ``CATKIN_IGNORE``, ``COLCON_IGNORE`` or
``AMENT_IGNORE``, and (as rospack does) does not descend into a folder that is itself a package.

A description names its packages, so it chooses how many lookups there are: 20,000 distinct
names, each searched afresh, took minutes. So each root is walked once per run into an index of
the packages it holds (at most :data:`MAX_INDEX_FOLDERS` folders), each ancestor's children are
read once, every answer (a miss too) is kept for the whole run, and at most
:data:`MAX_PACKAGES` distinct names are looked up: a later one is reported as not searched.
:func:`clear_cache` starts a new run (tests, long-lived servers).

This module imports nothing from robokin, so the sandboxed xacro worker can load it on its own.
"""

from __future__ import annotations

import functools
import os
import re
import stat as _stat
from collections import deque
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal
from urllib.parse import unquote, urlsplit

__all__ = [
    "MAX_DEPTH",
    "MAX_INDEX_FOLDERS",
    "MAX_PACKAGES",
    "ResolvedUri",
    "clear_cache",
    "find_package",
    "package_xml_name",
    "resolve_uri",
    "ros_package_path",
]

#: How many folder levels below a package-path root are searched.
MAX_DEPTH = 4
#: How many folders the walk below one root looks at.
MAX_INDEX_FOLDERS = 50_000
#: How many distinct package names one run looks up.
MAX_PACKAGES = 1000
#: At most this many entries of one folder are looked at (a guard against huge folders).
_MAX_ENTRIES = 10_000
#: A package.xml larger than this is not read [bytes].
_MAX_PACKAGE_XML = 1 << 20
_IGNORE_MARKERS = ("CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE")
_REMOTE_SCHEMES = frozenset({"http", "https", "ftp", "ftps", "sftp", "s3", "gs", "ssh"})
_SCHEME = re.compile(r"^([A-Za-z][A-Za-z0-9+.\-]*):")


def ros_package_path() -> tuple[str, ...]:
    """The entries of the ``ROS_PACKAGE_PATH`` environment variable (empty ones dropped)."""
    return tuple(p for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p)


def clear_cache() -> None:
    """Forget every cached package lookup, index and package.xml name: a new run."""
    _find_cached.cache_clear()
    _package_xml_name_cached.cache_clear()
    _resolve_cached.cache_clear()
    _below_index.cache_clear()
    _children_index.cache_clear()
    _names_asked.clear()


#: the distinct names looked up in this run (at most MAX_PACKAGES)
_names_asked: set[str] = set()


def _over_the_cap(name: str) -> bool:
    """Whether ``name`` is a new name past :data:`MAX_PACKAGES` in this run (then not searched)."""
    if name in _names_asked:
        return False
    if len(_names_asked) >= MAX_PACKAGES:
        return True
    _names_asked.add(name)
    return False


def find_package(name: str, start: str | Path | None, package_paths: Sequence[str | Path] = (),
                 *, ros_paths: Sequence[str | Path] | None = None) -> Path | None:
    """The folder of package ``name``, or None when it is nowhere to be found.

    Args:
        name: the package name, as in ``package://NAME/...`` or ``$(find NAME)``.
        start: the folder (or a file in it) to search upward from; None skips the upward search.
        package_paths: roots searched first, each like an entry of ``ROS_PACKAGE_PATH``.
        ros_paths: the ``ROS_PACKAGE_PATH`` entries; None reads the environment variable.

    Returns:
        The package folder as an absolute path (symlinks kept), or None (also for a new name past
        :data:`MAX_PACKAGES` in this run).
    """
    if not _is_valid_package_name(name) or _over_the_cap(name):
        return None
    roots = tuple(_absolute(p) for p in package_paths)
    ros = tuple(_absolute(p) for p in (ros_package_path() if ros_paths is None else ros_paths))
    start_dir = None
    if start is not None:
        start_dir = _absolute(start)
        if not os.path.isdir(start_dir):
            start_dir = os.path.dirname(start_dir)
    found = _find_cached(name, roots, start_dir, ros)
    return None if found is None else Path(found)


@functools.lru_cache(maxsize=1 << 16)
def _find_cached(name: str, roots: tuple[str, ...], start_dir: str | None,
                 ros: tuple[str, ...]) -> str | None:
    for root in roots:
        if (found := _below_index(root).get(name)) is not None:
            return found
    if start_dir is not None and (found := _search_upward(start_dir, name)) is not None:
        return found
    for root in ros:
        if (found := _below_index(root).get(name)) is not None:
            return found
    return None


def _absolute(path: str | Path) -> str:
    return os.path.abspath(os.path.expanduser(os.fspath(path)))


def _is_valid_package_name(name: str) -> bool:
    return bool(name) and name not in (".", "..") and "/" not in name and "\\" not in name \
        and "\0" not in name


def _subfolders(folder: str) -> Iterator[str]:
    """The non-hidden subfolders of ``folder``, sorted by name (symlinked folders included)."""
    try:
        with os.scandir(folder) as it:
            entries = []
            for i, entry in enumerate(it):
                if i >= _MAX_ENTRIES:
                    break
                if entry.name.startswith("."):
                    continue
                try:
                    if entry.is_dir():
                        entries.append(entry.name)
                except OSError:
                    continue
    except OSError:
        return
    for entry_name in sorted(entries):
        yield os.path.join(folder, entry_name)


def _is_ignored(folder: str) -> bool:
    return any(os.path.exists(os.path.join(folder, m)) for m in _IGNORE_MARKERS)


@functools.lru_cache(maxsize=256)
def _below_index(root: str, max_depth: int = MAX_DEPTH) -> dict[str, str]:
    """Package name -> folder for ``root`` and the folders below it, ``max_depth`` levels at
    most: the first folder breadth first that is named so or whose package.xml says so (what a
    search for each name would find), from one walk of at most :data:`MAX_INDEX_FOLDERS`."""
    index: dict[str, str] = {}
    if not os.path.isdir(root):
        return index
    queue: deque[tuple[str, int]] = deque([(root, 0)])
    seen: set[str] = set()
    while queue and len(seen) < MAX_INDEX_FOLDERS:
        folder, depth = queue.popleft()
        real = os.path.realpath(folder)
        if real in seen or _is_ignored(folder):
            continue
        seen.add(real)
        declared = package_xml_name(folder)
        for key in (os.path.basename(folder), declared):
            if key:
                index.setdefault(key, folder)
        if depth >= max_depth or (depth > 0 and declared is not None):
            continue  # like rospack: no packages inside packages
        queue.extend((child, depth + 1) for child in _subfolders(folder))
    return index


def _is_declared_package(folder: str, name: str) -> bool:
    """Whether ``folder`` holds a package.xml and is package ``name`` (by that file's ``<name>``
    or by the folder's name): what the upward search asks for."""
    declared = package_xml_name(folder)
    return declared is not None and (declared == name or os.path.basename(folder) == name)


@functools.lru_cache(maxsize=4096)
def _children_index(folder: str) -> dict[str, str]:
    """Package name -> child of ``folder`` for its children with a package.xml (by that file's
    ``<name>`` and by the child's name; the first child by name wins), read once a run."""
    index: dict[str, str] = {}
    for child in _subfolders(folder):
        declared = package_xml_name(child)
        if declared is not None and not _is_ignored(child):
            index.setdefault(declared, child)
            index.setdefault(os.path.basename(child), child)
    return index


def _search_upward(start_dir: str, name: str) -> str | None:
    """At each ancestor of ``start_dir`` (itself included): the ancestor, then its children;
    only folders with a package.xml count."""
    folder = start_dir
    while True:
        if _is_declared_package(folder, name):
            return folder
        if (child := _children_index(folder).get(name)) is not None:
            return child
        parent = os.path.dirname(folder)
        if parent == folder:
            return None
        folder = parent


def package_xml_name(folder: str | Path) -> str | None:
    """The ``<name>`` in ``folder/package.xml``, or None (no file, unreadable, not a package.xml).

    The file is parsed by lxml with entities, DTDs and the network disabled.
    """
    path = os.path.join(os.fspath(folder), "package.xml")
    try:
        st = os.stat(path)
    except OSError:
        return None
    if not _stat.S_ISREG(st.st_mode):
        return None  # a FIFO or a device named package.xml would block the search
    return _package_xml_name_cached(path, st.st_mtime_ns, st.st_size)


@functools.lru_cache(maxsize=4096)
def _package_xml_name_cached(path: str, _mtime_ns: int, size: int) -> str | None:
    if size > _MAX_PACKAGE_XML:
        return None
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False,
                             dtd_validation=False, huge_tree=False, recover=False)
    try:
        with open(path, "rb") as f:
            root = etree.fromstring(f.read(_MAX_PACKAGE_XML + 1), parser)
    except (OSError, etree.XMLSyntaxError, ValueError):
        return None
    if not isinstance(root.tag, str) or etree.QName(root).localname != "package":
        return None
    for child in root:
        if isinstance(child.tag, str) and etree.QName(child).localname == "name":
            text = (child.text or "").strip()
            return text or None
    return None


UriKind = Literal["package", "file", "relative", "remote", "unsupported"]
ProblemKind = Literal["malformed", "not-found", "remote", "unsupported"]


@dataclass(frozen=True)
class ResolvedUri:
    """Where a ``filename`` attribute (mesh, texture, include) points.

    Attributes:
        uri: the text as written.
        kind: ``"package"`` (``package://``), ``"file"`` (``file://`` or an absolute path),
            ``"relative"`` (resolved against the base folder), ``"remote"`` (``http://`` and the
            like, never fetched) or ``"unsupported"`` (another scheme, such as ``model://``).
        path: the absolute local path, or None when there is none. Whether the file exists is
            not checked here.
        problem: why there is no path, in one line, or None.
        problem_kind: ``"malformed"`` (a URI that breaks the grammar), ``"not-found"`` (a
            well-formed ``package://`` URI whose package is nowhere), ``"remote"``,
            ``"unsupported"``, or None.
        package: the package name of a ``package://`` URI, or None.
    """

    uri: str
    kind: UriKind
    path: Path | None
    problem: str | None = None
    problem_kind: ProblemKind | None = None
    package: str | None = None

    @property
    def ok(self) -> bool:
        """True when the URI resolved to a local path."""
        return self.problem is None


def resolve_uri(uri: str, base_dir: str | Path, package_paths: Sequence[str | Path] = (),
                *, ros_paths: Sequence[str | Path] | None = None) -> ResolvedUri:
    """Resolve a ``package://``, ``file://``, absolute or relative reference to a local path.

    Args:
        uri: the reference as written in the description.
        base_dir: the folder of the file holding the reference; relative paths are resolved
            against it, and the upward package search starts there.
        package_paths: ``--package-path`` roots, searched before the upward search.
        ros_paths: the ``ROS_PACKAGE_PATH`` entries; None reads the environment variable.

    Answers are cached per process like the package lookups (the rules resolve each mesh
    several times); :func:`clear_cache` forgets them.
    """
    ros = tuple(ros_package_path() if ros_paths is None else (os.fspath(p) for p in ros_paths))
    return _resolve_cached(uri, os.fspath(base_dir), tuple(os.fspath(p) for p in package_paths), ros)


@functools.lru_cache(maxsize=1 << 16)
def _resolve_cached(uri: str, base_dir: str, package_paths: tuple[str, ...],
                    ros_paths: tuple[str, ...]) -> ResolvedUri:
    base = _absolute(base_dir)
    text = uri.strip()
    m = _SCHEME.match(text)
    scheme = m.group(1).lower() if m and len(m.group(1)) > 1 else None  # "C:" is a drive
    if scheme == "package":
        return _resolve_package(uri, text, base, package_paths, ros_paths)
    if scheme == "file":
        return _resolve_file(uri, text, base)
    if scheme in _REMOTE_SCHEMES:
        return ResolvedUri(uri, "remote", None, f"remote URIs are not fetched: {uri!r}", "remote")
    if scheme is not None and text[m.end():].startswith("//"):
        return ResolvedUri(uri, "unsupported", None,
                           f"unsupported URI scheme {scheme!r} in {uri!r}", "unsupported")
    if not text:
        return ResolvedUri(uri, "relative", None, "empty file name", "malformed")
    if os.path.isabs(text):
        return ResolvedUri(uri, "file", Path(os.path.normpath(text)))
    return ResolvedUri(uri, "relative", Path(os.path.normpath(os.path.join(base, text))))


def _resolve_package(uri: str, text: str, base: str, package_paths: Sequence[str | Path],
                     ros_paths: Sequence[str | Path] | None) -> ResolvedUri:
    def malformed(why: str) -> ResolvedUri:
        return ResolvedUri(uri, "package", None, f"malformed package:// URI {uri!r}: {why}",
                           "malformed")

    rest = text[len("package:"):]
    if not rest.startswith("//"):
        return malformed("expected package://NAME/PATH")
    name, _, inner = rest[2:].partition("/")
    if not name:
        return malformed("no package name")
    if not _is_valid_package_name(name) or any(c.isspace() for c in name):
        return malformed(f"invalid package name {name!r}")
    inner_norm = os.path.normpath(inner) if inner else ""
    if inner_norm.startswith("..") or os.path.isabs(inner_norm):
        return malformed("the path leaves the package")
    folder = find_package(name, base, package_paths, ros_paths=ros_paths)
    if folder is None and name not in _names_asked:
        return ResolvedUri(uri, "package", None,
                           f"package {name!r} not searched: this run already looked up {MAX_PACKAGES:,} "
                           "distinct packages", "not-found", name)
    if folder is None:
        hint = "searched --package-path" if package_paths else "no --package-path given"
        return ResolvedUri(uri, "package", None,
                           f"package {name!r} not found ({hint}, upward from {base}, "
                           "and ROS_PACKAGE_PATH)", "not-found", name)
    path = folder / inner_norm if inner_norm not in ("", ".") else folder
    return ResolvedUri(uri, "package", path, package=name)


def _resolve_file(uri: str, text: str, base: str) -> ResolvedUri:
    parts = urlsplit(text)
    if parts.netloc not in ("", "localhost"):
        return ResolvedUri(uri, "file", None,
                           f"malformed file:// URI {uri!r}: host {parts.netloc!r} is not local",
                           "malformed")
    path = unquote(parts.path)
    if not path:
        return ResolvedUri(uri, "file", None, f"malformed file:// URI {uri!r}: no path",
                           "malformed")
    if text[len("file:"):].startswith("//") or os.path.isabs(path):
        return ResolvedUri(uri, "file", Path(os.path.normpath(path)))
    return ResolvedUri(uri, "relative", Path(os.path.normpath(os.path.join(base, path))))
