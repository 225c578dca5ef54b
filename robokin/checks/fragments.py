"""Xacro fragments: files checked through the files that include them.

A xacro file is a fragment when another checked file includes it, or when it only defines
macros, properties and arguments (its top-level elements are ``xacro:macro``, ``xacro:property``,
``xacro:arg`` and ``xacro:include``, there is at least one definition, and its expansion has no
link and no joint: a top file that sets properties and includes the robot's body is a robot). A
fragment is not
checked on its own: its links hang from links another file defines, its macros expand to nothing
until they are called. Its findings come from the checks of the files that include it, at its
own lines: the expansion of every xacro file records where each element came from (file, line,
column of the start tag), and a finding on an element that came from another file is reported
in that file, at that place. A file that cannot be expanded because of an included file (a
missing include, broken XML) is reported in the included file too.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from .diagnostic import Diagnostic

__all__ = ["find_fragments", "defines_only", "expansion_facts", "relocate", "display_names"]

_DEFINITIONS = {"macro", "property", "arg"}
_ALLOWED = _DEFINITIONS | {"include"}
#: how much of a xacro file is read to tell whether it only defines [bytes]
_MAX_BYTES = 32 << 20


def defines_only(path: str) -> bool:
    """True when the xacro file's top-level elements are only xacro definitions (macros,
    properties, arguments) and includes, with at least one definition. False when the file
    cannot be read as XML (the expansion reports why)."""
    from lxml import etree

    from ..errors import ParseError
    from ..io.xml import parse_xml

    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return False
        with open(path, "rb") as fh:
            data = fh.read(_MAX_BYTES + 1)
        root = parse_xml(data, path).root
    except (OSError, ParseError):
        return False
    seen: set[str] = set()
    for child in root:
        if not isinstance(child.tag, str):
            continue  # comments, processing instructions
        uri = etree.QName(child).namespace or ""
        if not (child.prefix == "xacro" or "xacro" in uri.lower()):
            return False
        local = etree.QName(child).localname
        if local not in _ALLOWED:
            return False
        seen.add(local)
    return bool(seen & _DEFINITIONS)


def expansion_facts(robot: Any, error: Any) -> tuple[tuple[str, ...], bool | None]:
    """(the files a xacro file's expansion included, also when it failed part way; whether it
    has a link or a joint, None when it failed) from what loading it gave."""
    if robot is None:
        return tuple(getattr(error, "includes", None) or ()), None
    includes = tuple((getattr(robot, "metadata", None) or {}).get("xacro_includes") or ())
    return includes, bool(robot.links or robot.joints)


def find_fragments(xacro_files: Sequence[str], includes: Mapping[str, Sequence[str]],
                   expands_to_parts: Mapping[str, bool | None]) -> dict[str, list[str]]:
    """The fragments among ``xacro_files``: path -> the checked files that include it (empty for a
    file that only defines and that no checked file includes).

    Args:
        xacro_files: the checked xacro files, as displayed.
        includes: checked file -> the absolute paths it included (from its expansion).
        expands_to_parts: checked file -> whether its expansion has a link or a joint (None when
            it could not be expanded).
    """
    by_real = {os.path.realpath(p): p for p in xacro_files}
    out: dict[str, list[str]] = {}
    for includer, included in includes.items():
        me = os.path.realpath(includer)
        for inc in dict.fromkeys(os.path.realpath(i) for i in included):
            if inc != me and inc in by_real:
                out.setdefault(by_real[inc], []).append(includer)
    for path in xacro_files:
        if path not in out and not expands_to_parts.get(path) and defines_only(path):
            out[path] = []
    return out


def display_names(files: Sequence[str]) -> Callable[[str], str]:
    """A function naming an absolute path as the user sees it: as discovered when it is a
    checked file, else relative to the working folder when below it, else absolute."""
    by_real = {os.path.realpath(p): p for p in files}
    cwd = os.getcwd()

    def name(path: str) -> str:
        real = os.path.realpath(path)
        if real in by_real:
            return by_real[real]
        rel = os.path.relpath(path, cwd)
        return path if rel.startswith("..") else rel

    return name


def relocate(diags: Sequence[Diagnostic], path: str, robot: Any, error: Any,
             name: Callable[[str], str]) -> tuple[list[Diagnostic], dict[str, list[Diagnostic]]]:
    """Split a xacro file's findings into those that stay and those that belong to the files its
    elements came from: (kept, {file as displayed: findings there, at its line and column}).

    A finding moves when the element at its line and column was expanded from another file
    (``robot.metadata["source_positions"]``), or, for a file that could not be expanded, when
    the error lies in an included file (``error.origin``) and the finding is the whole-file one.
    """
    positions: Mapping[tuple[int, int], tuple[str, int, int]] = (
        (getattr(robot, "metadata", None) or {}).get("source_positions") or {})
    me = os.path.realpath(path)
    origin = getattr(error, "origin", None) if robot is None else None
    kept: list[Diagnostic] = []
    moved: dict[str, list[Diagnostic]] = {}
    for d in diags:
        where = positions.get((d.line, d.column))
        if where is None and origin is not None and d.line == 0:
            where = (origin[0], origin[1] or 0, origin[2] or 0)
        if where is None or os.path.realpath(where[0]) == me:
            kept.append(d)
            continue
        target = name(where[0])
        moved.setdefault(target, []).append(Diagnostic(
            target, where[1], where[2], d.code, d.name, d.severity, _without_origin(d.message, where[0]),
            d.element, d.fix))
    return kept, moved


def _without_origin(message: str, file: str) -> str:
    """The message without the ``(in FILE...)`` the expansion added for a finding now reported
    in FILE itself."""
    marker = f" (in {file}"
    at = message.find(marker)
    if at < 0:
        return message
    end = message.find(")", at)
    return message[:at] + message[end + 1:] if end >= 0 else message[:at]
